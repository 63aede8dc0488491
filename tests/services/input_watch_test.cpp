// The realtime stages' input supervision (services/lib/dds, no middleware).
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
  signal.notify();  // generation 1, seen: nothing new arrives during the wait
  const auto timeout = std::chrono::milliseconds(50);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(signal.wait(1, timeout), 1u);
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, timeout);
  EXPECT_LT(waited, std::chrono::seconds(5));  // bounded: it did time out, not hang
}

TEST(InputSignal, WakesAWaiterFromAnotherThread) {
  InputSignal signal;
  std::thread listener([&] { signal.notify(); });
  EXPECT_EQ(signal.wait(0, std::chrono::hours(1)), 1u);
  listener.join();
}

TEST(StepOnArrival, TheListenerRunsTheStepItselfWhenTheLoopDoesNotHoldIt) {
  StepOnArrival step;
  int runs = 0;
  step.set([&] { return ++runs > 0; });
  EXPECT_TRUE(step.try_run());
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(step.listener_runs(), 1u);
}

TEST(StepOnArrival, TheListenerNeitherRunsNorWaitsWhileTheLoopHoldsTheStep) {
  StepOnArrival step;
  int runs = 0;
  step.set([&] { return ++runs > 0; });
  bool listener_ran = true;
  // Inside run(), the lock is held: a listener's try_run returns at once (a waiting one would
  // never be joined: the test would hang until ctest's timeout).
  step.run([&] {
    std::thread listener([&] { listener_ran = step.try_run(); });
    listener.join();
    return true;
  });
  EXPECT_FALSE(listener_ran);
  EXPECT_EQ(runs, 1);  // the loop's own run only
  EXPECT_EQ(step.listener_runs(), 0u);
}

TEST(StepOnArrival, AClearedOrUnsetStepRunsNothing) {
  StepOnArrival step;
  EXPECT_FALSE(step.try_run());
  int runs = 0;
  step.set([&] { return ++runs > 0; });
  step.clear();
  EXPECT_FALSE(step.try_run());
  step.run();
  EXPECT_EQ(runs, 0);
}

TEST(StepOnArrival, SkipsTheStepWhenTheLoopsBookkeepingSaysSo) {
  StepOnArrival step;
  int runs = 0;
  step.set([&] { return ++runs > 0; });
  EXPECT_FALSE(step.run([] { return false; }));
  EXPECT_EQ(runs, 0);
  EXPECT_TRUE(step.run([] { return true; }));
  EXPECT_EQ(runs, 1);
}

TEST(StepOnArrival, AnExceptionOnTheListenerThreadIsThrownByTheLoopsNextRunAndStopsTheStep) {
  StepOnArrival step;
  int runs = 0;
  step.set([&]() -> bool {
    ++runs;
    throw std::runtime_error("state 42 unusable");
  });
  EXPECT_FALSE(step.try_run());  // caught: the listener then wakes the loop
  EXPECT_FALSE(step.try_run());  // the step is gone
  EXPECT_EQ(runs, 1);
  try {
    step.run();
    FAIL() << "run() did not throw the listener's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("state 42 unusable"), std::string::npos) << e.what();
  }
}

TEST(StepOnArrival, AStepThatFinishesTheStageRunsNoMoreAndEndsTheLoop) {
  StepOnArrival step;
  int runs = 0;
  step.set([&] { return ++runs < 2; });  // the second run is a fault
  EXPECT_TRUE(step.try_run());
  EXPECT_FALSE(step.try_run());  // finished: the listener wakes the loop
  EXPECT_FALSE(step.try_run());
  EXPECT_FALSE(step.run());  // the loop ends without running it again
  EXPECT_EQ(runs, 2);
}

TEST(StepOnArrival, AScopeClearsTheStepWhenItEnds) {
  StepOnArrival step;
  int runs = 0;
  {
    StepScope scope(step, [&] { return ++runs > 0; });
    EXPECT_TRUE(step.try_run());
  }
  EXPECT_FALSE(step.try_run());
  EXPECT_EQ(runs, 1);
}

TEST(StepOnArrival, RunsTheStepOnOneThreadAtATime) {
  StepOnArrival step;
  int inside = 0, overlaps = 0, runs = 0;  // plain ints: the step's lock is their only guard
  step.set([&] {
    if (++inside != 1) ++overlaps;
    ++runs;
    --inside;
    return true;
  });
  constexpr int kEach = 20000;
  int listener_runs = 0;
  std::thread listener([&] {
    for (int i = 0; i < kEach; ++i) listener_runs += step.try_run() ? 1 : 0;
  });
  for (int i = 0; i < kEach; ++i) step.run();
  listener.join();
  step.clear();
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(runs, kEach + listener_runs);
  EXPECT_EQ(step.listener_runs(), static_cast<std::uint64_t>(listener_runs));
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
