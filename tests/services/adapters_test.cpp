// Adapters: every topic round-trips bit-exactly, and malformed or non-finite incoming messages
// are dropped and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "../common/enum_names_check.hpp"
#include "stt/dds/adapters.hpp"
#include "stt/dds/topics.hpp"

namespace {

using namespace stt::dds;
using stt::Vec;

Vec V(std::initializer_list<double> values) {
  Vec v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

const Meta kMeta{1234567890, 42, "test"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Adapters, PlantStateRoundTrip) {
  stt::PlantState s{0.1 + 0.2, V({1.0 / 3.0, -2.5e-300}), V({std::nextafter(1.0, 2.0), -0.0})};
  DropCounter drops;
  auto r = FromMsg(ToMsg(s, kMeta), 2, drops);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->meta.seq, 42);
  EXPECT_EQ(r->meta.stamp_ns, 1234567890);
  EXPECT_EQ(r->meta.source, "test");
  EXPECT_EQ(r->value.t, s.t);
  EXPECT_EQ(r->value.x, s.x);
  EXPECT_EQ(r->value.v, s.v);
  EXPECT_EQ(drops.total(), 0u);
}

TEST(Adapters, PlantStateDropsNonFiniteAndWrongDimension) {
  DropCounter drops;
  stt::PlantState s{1.0, V({1.0, kNaN}), V({0.0, 0.0})};
  EXPECT_FALSE(FromMsg(ToMsg(s, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 1u);
  EXPECT_NE(drops.last_reason().find("x[1]"), std::string::npos) << drops.last_reason();
  s = {1.0, V({1.0, 2.0, 3.0}), V({0.0, 0.0, 0.0})};
  EXPECT_FALSE(FromMsg(ToMsg(s, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 2u);
  s = {kInf, V({1.0, 2.0}), V({0.0, 0.0})};
  EXPECT_FALSE(FromMsg(ToMsg(s, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 3u);
  stt_msgs::msg::PlantState m = ToMsg(stt::PlantState{1.0, V({1, 2}), V({0, 0})}, kMeta);
  m.seq(-1);
  EXPECT_FALSE(FromMsg(m, 2, drops));
  EXPECT_EQ(drops.total(), 4u);
}

TEST(Adapters, MeasurementsRoundTripAndDrop) {
  MeasurementBatch b;
  b.t = 0.25;
  b.measurements.push_back({3, 0.25, V({1.0, 2.0, 3.0}), 0.2});
  b.measurements.push_back({7, 0.25, V({-1.0, 0.5, 1e-9}), 0.1});
  DropCounter drops;
  auto r = FromMsg(ToMsg(b, kMeta), 3, drops);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->value.measurements.size(), 2u);
  EXPECT_EQ(r->value.t, 0.25);
  EXPECT_EQ(r->value.measurements[1].id, 7);
  EXPECT_EQ(r->value.measurements[1].position, b.measurements[1].position);
  EXPECT_EQ(r->value.measurements[1].radius, 0.1);
  b.measurements[1].radius = -1.0;
  EXPECT_FALSE(FromMsg(ToMsg(b, kMeta), 3, drops));
  b.measurements[1].radius = 0.1;
  b.measurements[0].position[2] = kInf;
  EXPECT_FALSE(FromMsg(ToMsg(b, kMeta), 3, drops));
  EXPECT_FALSE(
      FromMsg(ToMsg(MeasurementBatch{0.0, {{1, 0.0, V({1.0, 2.0}), 0.2}}}, kMeta), 3, drops));
  EXPECT_EQ(drops.total(), 3u);
  EXPECT_TRUE(FromMsg(ToMsg(MeasurementBatch{0.5, {}}, kMeta), 3, drops));  // empty is fine
}

TEST(Adapters, EstimatesRoundTripAndDrop) {
  EstimateBatch b;
  b.t = 2.0;
  b.output.merges = 2;
  stt::Obstacle o;
  o.id = 4;
  o.center = V({1.0, 1.2});
  o.velocity = V({0.01, -0.02});
  o.radius = 0.31;
  o.members = 3;
  b.output.estimates = {o};
  DropCounter drops;
  auto r = FromMsg(ToMsg(b, kMeta), 2, drops);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value.output.merges, 2);
  ASSERT_EQ(r->value.output.estimates.size(), 1u);
  const stt::Obstacle& e = r->value.output.estimates[0];
  EXPECT_EQ(e.id, 4);
  EXPECT_EQ(e.center, o.center);
  EXPECT_EQ(e.velocity, o.velocity);
  EXPECT_EQ(e.radius, o.radius);
  EXPECT_EQ(e.members, 3);
  b.output.estimates[0].velocity[0] = kNaN;
  EXPECT_FALSE(FromMsg(ToMsg(b, kMeta), 2, drops));
  b.output.estimates[0].velocity[0] = 0.0;
  b.output.estimates[0].members = 0;
  EXPECT_FALSE(FromMsg(ToMsg(b, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 2u);
  // The members of a batch count original obstacles: their total must fit in int32 (the tube
  // law's merges sum them).
  b.output.estimates[0].members = std::numeric_limits<std::int32_t>::max();
  b.output.estimates.push_back(b.output.estimates[0]);
  EXPECT_FALSE(FromMsg(ToMsg(b, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 3u);
  EXPECT_NE(drops.last_reason().find("members total"), std::string::npos) << drops.last_reason();
  b.output.estimates[0].members = std::numeric_limits<std::int32_t>::max() - 1;
  b.output.estimates[1].members = 1;
  EXPECT_TRUE(FromMsg(ToMsg(b, kMeta), 2, drops));
}

TEST(Adapters, MeasurementsBeyondTheTrackersMagnitudeBoundAreDropped) {
  const double big = 2.0 * stt::kTrackerMaxMagnitude;
  DropCounter drops;
  const auto one = [](double t, double x, double radius) {
    return MeasurementBatch{0.0, {{1, t, V({x, 0.0}), radius}}};
  };
  EXPECT_TRUE(FromMsg(ToMsg(one(0.0, stt::kTrackerMaxMagnitude, 0.2), kMeta), 2, drops));
  EXPECT_FALSE(FromMsg(ToMsg(one(big, 0.0, 0.2), kMeta), 2, drops));
  EXPECT_FALSE(FromMsg(ToMsg(one(0.0, -big, 0.2), kMeta), 2, drops));
  EXPECT_FALSE(FromMsg(ToMsg(one(0.0, 0.0, big), kMeta), 2, drops));
  EXPECT_FALSE(FromMsg(ToMsg(MeasurementBatch{big, {}}, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 4u);
  EXPECT_NE(drops.last_reason().find("beyond"), std::string::npos) << drops.last_reason();
}

TEST(Adapters, TubeRoundTripAndDrop) {
  stt::TubeSample s;
  s.t = 1.5;
  s.center = V({0.1, 0.2});
  s.center_rate = V({0.03, -0.04});
  s.radius = 0.45;
  s.radius_rate = -0.001;
  s.mode = stt::TubeMode::kAvoid;
  s.nearest_obstacle = 5;
  s.nearest_distance = kInf;  // allowed: no obstacle
  s.reached = true;
  s.merges = 1;
  DropCounter drops;
  auto r = FromMsg(ToMsg(s, kMeta), 2, drops);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value.center, s.center);
  EXPECT_EQ(r->value.center_rate, s.center_rate);
  EXPECT_EQ(r->value.radius, s.radius);
  EXPECT_EQ(r->value.radius_rate, s.radius_rate);
  EXPECT_EQ(r->value.mode, stt::TubeMode::kAvoid);
  EXPECT_EQ(r->value.nearest_obstacle, 5);
  EXPECT_EQ(r->value.nearest_distance, kInf);
  EXPECT_TRUE(r->value.reached);
  EXPECT_EQ(r->value.merges, 1);
  s.radius = -0.5;  // passed on: the controller brakes on r <= 0 itself
  EXPECT_TRUE(FromMsg(ToMsg(s, kMeta), 2, drops));
  s.radius = kNaN;
  EXPECT_FALSE(FromMsg(ToMsg(s, kMeta), 2, drops));
  s.radius = 0.45;
  s.center_rate[1] = kNaN;
  EXPECT_FALSE(FromMsg(ToMsg(s, kMeta), 2, drops));
  s.center_rate[1] = 0.0;
  stt_msgs::msg::Tube m = ToMsg(s, kMeta);
  m.mode(7);
  EXPECT_FALSE(FromMsg(m, 2, drops));
  EXPECT_EQ(drops.total(), 3u);
}

TEST(Adapters, CommandRoundTripAndDrop) {
  CommandSample c;
  c.t = 3.0;
  c.control.tau = V({12.9, -13.0});
  c.control.e1 = 0.7;
  c.control.v_r = V({0.1, 0.2});
  c.control.e_v = V({0.01, 0.02});
  c.control.rho_v = V({0.05, 0.05});
  c.control.eps_v = V({0.2, 0.4});
  c.control.flags = stt::kControlOutsideFunnel | stt::kControlStaleInput;
  DropCounter drops;
  auto r = FromMsg(ToMsg(c, kMeta), 2, drops);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value.t, 3.0);
  EXPECT_EQ(r->value.control.tau, c.control.tau);
  EXPECT_EQ(r->value.control.e1, 0.7);
  EXPECT_EQ(r->value.control.eps_v, c.control.eps_v);
  EXPECT_EQ(r->value.control.rho_v, c.control.rho_v);
  EXPECT_EQ(r->value.control.flags, c.control.flags);
  c.control.tau[0] = kInf;
  EXPECT_FALSE(FromMsg(ToMsg(c, kMeta), 2, drops));
  c.control.tau = V({1.0});
  EXPECT_FALSE(FromMsg(ToMsg(c, kMeta), 2, drops));
  EXPECT_EQ(drops.total(), 2u);
}

TEST(Adapters, EventsAndHealth) {
  DropCounter drops;
  SimEvent e{1.0, SimEventKind::kRunFinished, -1, 0.0, "done"};
  auto r = FromMsg(ToMsg(e, kMeta), drops);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value.kind, SimEventKind::kRunFinished);
  EXPECT_EQ(r->value.detail, "done");
  stt_msgs::msg::SimEvent bad = ToMsg(e, kMeta);
  bad.kind(99);
  EXPECT_FALSE(FromMsg(bad, drops));

  HealthReport h;
  h.node = "stt-controller";
  h.state = HealthState::kDegraded;
  h.stale = 17;
  h.dropped = 3;
  h.input_age = kInf;
  auto hr = FromMsg(ToMsg(h, kMeta), drops);
  ASSERT_TRUE(hr);
  EXPECT_EQ(hr->value.state, HealthState::kDegraded);
  EXPECT_EQ(hr->value.stale, 17u);
  EXPECT_EQ(hr->value.dropped, 3u);
  h.input_age = kNaN;
  EXPECT_FALSE(FromMsg(ToMsg(h, kMeta), drops));
  EXPECT_EQ(drops.total(), 2u);
}

TEST(HealthStateNames, NameEachStateOnceAndAValueOffTheWireUnknown) {
  EXPECT_TRUE(stt::test::NamesEachValueOnce(kHealthStateNames, HealthState::kStarting,
                                            HealthState::kStopping));
  EXPECT_STREQ(ToString(HealthState::kDegraded), "degraded");
  EXPECT_STREQ(ToString(static_cast<HealthState>(99)), "unknown");
}

TEST(Adapters, HeaderCarriesStampFrameSeqAndSource) {
  const stt_msgs::msg::PlantState m = ToMsg(stt::PlantState{1.0, V({1, 2}), V({0, 0})}, kMeta);
  EXPECT_EQ(m.header().stamp().sec(), 1);
  EXPECT_EQ(m.header().stamp().nanosec(), 234567890u);
  EXPECT_EQ(m.header().frame_id(), kWorldFrame);
  EXPECT_EQ(m.seq(), 42);
  EXPECT_EQ(m.source_id(), "test");
  EXPECT_EQ(ToMsg(HealthReport{}, kMeta).header().frame_id(), kNoFrame);
}

TEST(Adapters, MessagesInAnotherFrameOrWithABadStampAreDropped) {
  DropCounter drops;
  stt_msgs::msg::PlantState m = ToMsg(stt::PlantState{1.0, V({1, 2}), V({0, 0})}, kMeta);
  m.header().frame_id(kBodyFrame);
  EXPECT_FALSE(FromMsg(m, 2, drops));
  EXPECT_NE(drops.last_reason().find("frame_id"), std::string::npos) << drops.last_reason();
  m.header().frame_id(kWorldFrame);
  m.header().stamp().nanosec(1000000000u);
  EXPECT_FALSE(FromMsg(m, 2, drops));
  m.header().stamp().nanosec(0u);
  m.header().stamp().sec(-1);
  EXPECT_FALSE(FromMsg(m, 2, drops));
  EXPECT_NE(drops.last_reason().find("header.stamp"), std::string::npos) << drops.last_reason();
  EXPECT_EQ(drops.total(), 3u);
}

TEST(Stamps, NanosecondsRoundTripThroughTheStampUpToItsLastSecond) {
  for (std::int64_t ns :
       {std::int64_t{0}, std::int64_t{1}, std::int64_t{999999999}, std::int64_t{1000000000},
        std::int64_t{1234567890123}, kMaxStampSeconds * 1000000000 + 999999999}) {
    const builtin_interfaces::msg::Time stamp = StampFromNs(ns);
    EXPECT_LT(stamp.nanosec(), 1000000000u);
    EXPECT_EQ(NsFromStamp(stamp), ns);
  }
  const builtin_interfaces::msg::Time last = StampFromNs(kMaxStampSeconds * 1000000000);
  EXPECT_EQ(last.sec(), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(last.nanosec(), 0u);
}

TEST(Stamps, NegativeOrTooLargeTimesThrowInsteadOfWrapping) {
  EXPECT_THROW(StampFromNs(-1), std::out_of_range);
  EXPECT_THROW(StampFromNs((kMaxStampSeconds + 1) * 1000000000), std::out_of_range);
  EXPECT_THROW(StampFromNs(std::numeric_limits<std::int64_t>::max()), std::out_of_range);
  EXPECT_THROW(StampFromNs(std::numeric_limits<std::int64_t>::min()), std::out_of_range);
  builtin_interfaces::msg::Time bad;
  bad.sec(-1);
  EXPECT_THROW(NsFromStamp(bad), std::out_of_range);
  bad.sec(0);
  bad.nanosec(1000000000u);
  EXPECT_THROW(NsFromStamp(bad), std::out_of_range);
  bad.sec(std::numeric_limits<std::int32_t>::max());
  bad.nanosec(999999999u);
  EXPECT_EQ(NsFromStamp(bad), kMaxStampSeconds * 1000000000 + 999999999);
}

TEST(Stamps, SecondsConvertToTheNearestNanosecondAndBadSecondsThrow) {
  EXPECT_EQ(TimeToNs(0.0), 0);
  EXPECT_EQ(TimeToNs(1.2345678904), 1234567890);
  EXPECT_EQ(TimeToNs(1.2345678906), 1234567891);
  EXPECT_EQ(TimeToNs(0.001 * 3), 3000000);
  EXPECT_NO_THROW(StampFromNs(TimeToNs(std::nextafter(2147483648.0, 0.0))));
  EXPECT_THROW(TimeToNs(-1e-9), std::out_of_range);
  EXPECT_THROW(TimeToNs(2147483648.0), std::out_of_range);
  EXPECT_THROW(TimeToNs(1e300), std::out_of_range);
  EXPECT_THROW(TimeToNs(kNaN), std::out_of_range);
  EXPECT_THROW(TimeToNs(kInf), std::out_of_range);
  EXPECT_THROW(TimeToNs(-kInf), std::out_of_range);
}

}  // namespace
