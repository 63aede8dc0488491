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

}  // namespace
}  // namespace stt::dds
