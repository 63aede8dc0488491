// The realtime stages' input supervision (services/dds_common, no middleware).
#include "stt/dds/input_watch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace stt::dds {
namespace {

using State = StaleGuard::State;

TEST(StaleGuard, IsStaleUntilTheFirstFreshInputAndFreshAfterIt) {
  StaleGuard guard({10.0}, 0.0);
  EXPECT_EQ(guard.update(0.1, false).state, State::kStale);
  const StaleGuard::Update u = guard.update(0.2, true);
  EXPECT_EQ(u.state, State::kFresh);
  EXPECT_TRUE(u.changed);
  EXPECT_FALSE(guard.update(0.3, true).changed);
  EXPECT_EQ(guard.stale_episodes(), 1u);
  EXPECT_EQ(guard.stale_updates(), 1u);
}

TEST(StaleGuard, CountsEveryStalePassAndEveryEpisode) {
  StaleGuard guard({10.0}, 0.0);
  guard.update(0.0, true);
  for (int i = 0; i < 5; ++i) guard.update(1.0 + i, false);
  guard.update(6.0, true);
  guard.update(7.0, false);
  EXPECT_EQ(guard.stale_updates(), 6u);
  EXPECT_EQ(guard.stale_episodes(), 2u);
}

TEST(StaleGuard, FaultsOnceTheInputsWereStaleLongerThanTheLimitAndStaysFaulted) {
  StaleGuard guard({2.0}, 0.0);
  guard.update(1.0, true);
  EXPECT_EQ(guard.update(3.0, false).state, State::kStale);  // 2.0 s: at the limit, not beyond
  const StaleGuard::Update u = guard.update(3.01, false);
  EXPECT_EQ(u.state, State::kFault);
  EXPECT_TRUE(u.changed);
  EXPECT_EQ(guard.update(3.02, true).state, State::kFault);  // fresh again does not undo it
}

TEST(StaleGuard, FaultsWhenTheInputsNeverCome) {
  StaleGuard guard({1.0}, 5.0);
  EXPECT_EQ(guard.update(5.5, false).state, State::kStale);
  EXPECT_EQ(guard.update(6.5, false).state, State::kFault);
}

TEST(StaleGuard, AFreshInputRestartsTheFaultLimit) {
  StaleGuard guard({1.0}, 0.0);
  guard.update(0.9, false);
  guard.update(0.95, true);
  EXPECT_EQ(guard.update(1.9, false).state, State::kStale);
  EXPECT_DOUBLE_EQ(guard.stale_for_s(1.9), 1.9 - 0.95);
}

TEST(StaleGuard, RejectsANonPositiveLimit) {
  EXPECT_THROW(StaleGuard({0.0}, 0.0), std::invalid_argument);
}

TEST(InputSignal, ReturnsAtOnceWhenANewerGenerationIsThere) {
  InputSignal signal;
  signal.notify();
  // No wait: a generation other than the seen one is already there (a timeout of an hour would
  // hang the test if wait() waited).
  EXPECT_EQ(signal.wait(0, std::chrono::hours(1)), 1u);
}

TEST(InputSignal, TimesOutWithTheSameGenerationWhenNothingArrives) {
  InputSignal signal;
  signal.notify();
  EXPECT_EQ(signal.wait(1, std::chrono::steady_clock::duration::zero()), 1u);
}

TEST(InputSignal, WakesAWaiterFromAnotherThread) {
  InputSignal signal;
  std::thread listener([&] { signal.notify(); });
  EXPECT_EQ(signal.wait(0, std::chrono::hours(1)), 1u);
  listener.join();
}

struct FakeSample {
  std::chrono::steady_clock::time_point arrival;
};

TEST(InputAge, BeforeTheFirstSampleIsHowLongTheStageHasWaitedNeverASentinel) {
  const auto start = std::chrono::steady_clock::time_point{} + std::chrono::seconds(100);
  const InputAge none = AgeOf<FakeSample>(nullptr, start + std::chrono::milliseconds(123), start);
  EXPECT_FALSE(none.received);
  EXPECT_NEAR(none.s, 0.123, 1e-9);
  EXPECT_FALSE(none.fresh(1.0));  // no sample is never fresh, however short the wait
  EXPECT_EQ(none.text(), "none yet (waited 0.123 s)");
  EXPECT_EQ(none.health_s(), std::numeric_limits<double>::infinity());
}

TEST(InputAge, OfASampleIsTheTimeSinceItsArrival) {
  const auto start = std::chrono::steady_clock::time_point{} + std::chrono::seconds(100);
  const FakeSample sample{start + std::chrono::milliseconds(500)};
  const InputAge age = AgeOf(&sample, start + std::chrono::milliseconds(556), start);
  EXPECT_TRUE(age.received);
  EXPECT_NEAR(age.s, 0.056, 1e-9);
  EXPECT_EQ(age.text(), "0.056 s");
  EXPECT_TRUE(age.fresh(0.06));
  EXPECT_FALSE(age.fresh(0.05));
  EXPECT_NEAR(age.health_s(), 0.056, 1e-9);
  EXPECT_EQ(OldestHealthAge(age, InputAge{}), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(OldestHealthAge(age, InputAge{true, 0.01}), 0.056, 1e-9);
}

}  // namespace
}  // namespace stt::dds
