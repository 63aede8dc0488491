// The parameter table's ranges, rules and messages, and the core constructors that check them
// under the scenario key's name.
#include "stt/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "../enum_names_check.hpp"
#include "../test_vec.hpp"
#include "stt/controller.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/rt_stt.hpp"
#include "stt/tube.hpp"

namespace stt {
namespace {

using test::V2;

TubeParameters Tube2D() {
  TubeParameters p;
  p.start = V2(0.0, -0.3);
  p.target = V2(3.0, 3.0);
  p.target_radius = 0.8;
  p.k1 = 0.06;
  p.k2 = 0.03;
  p.k3 = 0.03;
  p.epsilon = 0.1;
  p.acting_radius = 0.5;
  p.r_max = 0.45;
  p.r_min = 0.4;
  p.nu = 50.0;
  return p;
}

const Vec kTauMax2D = V2(13.0, 13.0);

ControllerParameters Controller2D() {
  ControllerParameters p;
  p.v_max = 0.25;
  p.mu_v = 0.5;
  p.p_v = V2(0.05, 0.05);
  p.q_v = V2(0.005, 0.005);
  p.psi_a = 1.0;
  return p;
}

template <typename Make>
std::string MessageOf(Make make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<accepted>";
}

TEST(TheComparisonAndLengthTexts, NameEachValueOnce) {
  EXPECT_TRUE(test::NamesEachValueOnce(params::kCompareTexts, params::Compare::kLess,
                                       params::Compare::kGreaterEqual));
  EXPECT_TRUE(test::NamesEachValueOnce(params::kLengthTexts, params::Length::kNone,
                                       params::Length::kThree));
  params::Parameter p;
  p.length = params::Length::kDefinesDimension;
  EXPECT_EQ(params::LengthText(p), "2 or 3 (= n)");
  p.length = params::Length::kNone;
  EXPECT_EQ(params::LengthText(p), "");
}

TEST(TheParameterTable, HasOneEntryPerKeyAndRefusesToNameAnUnknownOne) {
  EXPECT_STREQ(params::Get("tube.k3").key, "tube.k3");
  EXPECT_THROW(params::Get("controller.tau_max"), std::logic_error);
  EXPECT_THROW(params::Get("tube.start"), std::logic_error);
}

TEST(TheParameterTable, ListsASectionsKeysInTheLoadersOrder) {
  const std::vector<std::string> tube = {"k1",    "k2",    "k3", "epsilon", "acting_radius",
                                         "r_max", "r_min", "nu"};
  EXPECT_EQ(params::ChildNames("tube"), tube);
  const std::vector<std::string> entry = {"center", "radius", "velocity"};
  EXPECT_EQ(params::ChildNames("obstacles.list[]"), entry);
  EXPECT_EQ(params::ChildNames("")[0], "name");
}

TEST(ARange, RefusesAnExclusiveBoundAndAcceptsAnInclusiveOne) {
  const params::Parameter& k3 = params::Get("tube.k3");  // > 0
  EXPECT_FALSE(params::InRange(k3, 0.0));
  EXPECT_TRUE(params::InRange(k3, std::numeric_limits<double>::denorm_min()));
  const params::Parameter& damping = params::Get("plant.damping");  // >= 0
  EXPECT_TRUE(params::InRange(damping, 0.0));
  EXPECT_FALSE(params::InRange(damping, -std::numeric_limits<double>::denorm_min()));
  const params::Parameter& dt = params::Get("sim.dt");  // (0, 0.1]
  EXPECT_TRUE(params::InRange(dt, 0.1));
  EXPECT_FALSE(params::InRange(dt, std::nextafter(0.1, 1.0)));
  EXPECT_FALSE(params::InRange(dt, 0.0));
  const params::Parameter& x0 = params::Get("plant.x0");  // any finite number
  EXPECT_TRUE(params::InRange(x0, -1e300));
  for (const params::Parameter* p : {&k3, &damping, &dt, &x0}) {
    EXPECT_FALSE(params::InRange(*p, std::nan(""))) << p->key;
    EXPECT_FALSE(params::InRange(*p, std::numeric_limits<double>::infinity())) << p->key;
  }
}

TEST(ARange, IsWrittenWithItsBoundsAndTheUnitOfANonZeroBound) {
  EXPECT_EQ(params::RangeRequirement(params::Get("tube.k3")), "must be > 0");
  EXPECT_EQ(params::RangeRequirement(params::Get("plant.damping")), "must be >= 0");
  EXPECT_EQ(params::RangeRequirement(params::Get("sim.dt")), "must be in (0, 0.1] s");
  EXPECT_EQ(params::RangeRequirement(params::Get("obstacles.random.count")),
            "must be a whole number in [0, 100000]");
  EXPECT_EQ(params::OutOfRangeMessage(params::Get("tube.k1"), "-1"),
            "-1 is out of range: must be > 0");
  EXPECT_TRUE(params::InWholeRange(params::Get("obstacles.random.count"), 100000));
  EXPECT_FALSE(params::InWholeRange(params::Get("obstacles.random.count"), 100001));
}

TEST(ACrossKeyRule, ComparesWithTheOtherKeyOrAFunctionOfIt) {
  const params::Parameter& r_min = params::Get("tube.r_min");  // <= tube.r_max
  EXPECT_TRUE(params::RelationHolds(r_min, 0.45, 0.45));
  EXPECT_FALSE(params::RelationHolds(r_min, std::nextafter(0.45, 1.0), 0.45));
  EXPECT_EQ(params::RelationRequirement(r_min, 0.45), "must be <= tube.r_max = 0.45");

  const params::Parameter& nu = params::Get("tube.nu");  // > ln(2)/r_min
  const double nu_min = std::log(2.0) / 0.4;
  EXPECT_DOUBLE_EQ(params::RelationBound(nu, 0.4), nu_min);
  EXPECT_FALSE(params::RelationHolds(nu, params::RelationBound(nu, 0.4), 0.4));
  EXPECT_TRUE(params::RelationHolds(nu, std::nextafter(nu_min, 10.0), 0.4));
  EXPECT_EQ(params::RelationRequirement(nu, 0.4),
            "must be > ln(2)/r_min = 1.733 (Theorem 1 remark: otherwise the radius can reach 0)");

  const params::Parameter& q_v = params::Get("controller.q_v");  // < p_v[i]
  EXPECT_FALSE(params::RelationHolds(q_v, 0.05, 0.05));
  EXPECT_EQ(params::RelationRequirement(q_v, 0.05, 1),
            "must be < controller.p_v[1] = 0.05 (0 < q_v < p_v)");

  const params::Parameter& speed = params::Get("obstacles.list[].velocity");  // norm <= v_o
  EXPECT_TRUE(params::RelationHolds(speed, 0.025 * (1.0 + 0.5e-9), 0.025));
  EXPECT_FALSE(params::RelationHolds(speed, 0.025 * (1.0 + 2e-9), 0.025));
  EXPECT_EQ(params::RelationText(speed), "norm <= obstacles.speed_bound (relative slack 1e-09)");
}

TEST(TubeGenerator, RefusesAZeroTangentialGainLikeTheLoader) {
  TubeParameters p = Tube2D();
  p.k3 = 0.0;
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }), "tube.k3 = 0 is out of range: must be > 0");
}

TEST(TubeGenerator, NamesTheTaskKeysItsStartAndTargetComeFrom) {
  TubeParameters p = Tube2D();
  p.start = Vec::Zero(1);
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }).rfind("task.initial.center = [0]", 0), 0u);
  p = Tube2D();
  p.target(1) = std::nan("");
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }),
            "task.target.center[1] = nan is not a finite number");
  p = Tube2D();
  p.target_radius = 0.0;
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }),
            "task.target.radius = 0 is out of range: must be > 0");
}

TEST(TubeGenerator, ChecksTheCrossKeyRulesOfTheTable) {
  TubeParameters p = Tube2D();
  p.r_min = 0.5;
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }),
            "tube.r_min = 0.5 is out of range: must be <= tube.r_max = 0.45");
  p = Tube2D();
  p.nu = 1.7;
  EXPECT_EQ(MessageOf([&] { TubeGenerator tube(p); }),
            "tube.nu = 1.7 is out of range: must be > ln(2)/r_min = 1.733 (Theorem 1 remark: "
            "otherwise the radius can reach 0)");
}

TEST(InputConstrainedController, NamesTheInputBoundBoundsTauMax) {
  const ControllerParameters p = Controller2D();
  EXPECT_EQ(MessageOf([&] { InputConstrainedController c(p, V2(13.0, 0.0)); }),
            "bounds.tau_max[1] = 0 is out of range: must be > 0");
  EXPECT_EQ(MessageOf([&] {
              InputConstrainedController c(p, Vec::Zero(1));
            }).rfind("bounds.tau_max = ", 0),
            0u);
}

TEST(InputConstrainedController, RefusesABadExponentUnderItsScenarioKey) {
  ControllerParameters p = Controller2D();
  p.psi_a = 0.0;
  EXPECT_EQ(MessageOf([&] { InputConstrainedController c(p, kTauMax2D); }),
            "controller.psi_a = 0 is out of range: must be > 0");
}

TEST(RtSttLaws, RefuseTheirParametersUnderTheirScenarioKeys) {
  EXPECT_EQ(MessageOf([] {
              RtSttTubeGenerator tube(Tube2D(), RtSttParameters{0.0, 1.0});
            }),
            "rt_stt.t_c = 0 is out of range: must be > 0");
  EXPECT_EQ(MessageOf([] {
              RtSttController c(Controller2D(), kTauMax2D, RtSttParameters{200.0, -1.0});
            }),
            "rt_stt.gain = -1 is out of range: must be > 0");
}

TEST(ObstacleTracker, TakesAZeroActingRadiusAsNoMergingButRefusesANegativeOne) {
  TrackerParameters p;
  p.acting_radius = 0.0;
  EXPECT_EQ(MessageOf([&] { ObstacleTracker tracker(2, p); }), "<accepted>");
  p.acting_radius = -0.5;
  EXPECT_EQ(MessageOf([&] { ObstacleTracker tracker(2, p); }),
            "tube.acting_radius = -0.5 is out of range: must be > 0");
  p.acting_radius = 0.0;
  p.speed_bound = -0.01;
  EXPECT_EQ(MessageOf([&] { ObstacleTracker tracker(2, p); }),
            "obstacles.speed_bound = -0.01 is out of range: must be >= 0");
}

}  // namespace
}  // namespace stt
