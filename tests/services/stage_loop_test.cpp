// The loop every stage runs (stt/dds/stage_loop.hpp), driven by a fake stage without middleware:
// the run's end, the lockstep idle watchdog and lost writer, the realtime stale guard.
#include "stt/dds/stage_loop.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace stt::dds {
namespace {

using Clock = std::chrono::steady_clock;

// A stage whose inputs are a script: `steps` lockstep steps (one per call), then none; its
// realtime inputs are fresh or stale for `why`; its writer is lost once `lost` is set.
class FakeStage final : public StageInterface {
 public:
  int steps = 0;
  const char* why = "";
  const char* lost = nullptr;
  int lockstep_calls = 0, realtime_calls = 0, made = 0;

  int lockstep_step() override {
    ++lockstep_calls;
    if (made >= steps) return 0;
    ++made;
    return 1;
  }
  const char* realtime_step(SteadyTime /*now*/) override {
    ++realtime_calls;
    return why;
  }
  const char* lost_writer() override { return made > 0 ? lost : nullptr; }
  void fill_health(HealthReport& report) const override {
    report.processed = static_cast<std::uint64_t>(made);
  }
  double input_age_s() const override { return 0.5; }
  std::string input_ages() const override { return "fake age 0.500 s"; }
  OutputStamp last_output() const override { return {1000, made}; }
  Texts texts() const override { return {"the fake upstream", "fake brake", "fake fresh again"}; }
};

// The loop under test with its hooks: run control says "ended" from `end_after` calls on (0:
// never); every health message is kept; the log goes to a string. A stop request after
// `stop_after_s` keeps a broken loop from hanging a test (it then ends kStopped, which only the
// stop request's test expects).
struct Harness {
  FakeStage stage;
  HealthReport report;
  std::vector<HealthReport> health;
  std::vector<bool> forced;
  int run_ended_calls = 0, end_after = 0;
  double stop_after_s = 5.0;
  std::ostringstream log_text;
  std::shared_ptr<spdlog::logger> log = std::make_shared<spdlog::logger>(
      "stage_loop_test", std::make_shared<spdlog::sinks::ostream_sink_st>(log_text));
  StageLoop::Limits limits;

  Harness() {
    limits.stale_s = 0.01;  // realtime passes every 5 ms
    limits.idle_timeout_s = 0.1;
    limits.stale_fault_s = 0.1;
    limits.lockstep_supervise = std::chrono::milliseconds(5);
  }

  StageEnd run() {
    StageLoop::Hooks hooks{[this] { return end_after > 0 && ++run_ended_calls >= end_after; },
                           [this](const HealthReport& r, OutputStamp, bool force) {
                             health.push_back(r);
                             forced.push_back(force);
                           }};
    StageLoop loop(stage, limits, std::move(hooks), report, *log);
    StepOnArrival on_arrival;
    InputSignal wake;
    std::atomic<bool> stop{false};
    std::thread safety([&stop, this] {
      const auto limit = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(stop_after_s));
      while (!stop.load() && Clock::now() < limit) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      stop.store(true);
    });
    const StageEnd end = loop.run(on_arrival, wake, stop);
    stop.store(true);
    safety.join();
    log->flush();
    return end;
  }
  bool logged(const std::string& text) const {
    return log_text.str().find(text) != std::string::npos;
  }
};

TEST(StageLoopLockstep, StepsEveryInputAndEndsNormallyAtTheRunsEnd) {
  Harness h;
  h.stage.steps = 3;
  h.end_after = 20;  // 20 supervision passes, ~100 ms: well below the idle limit after the steps
  h.limits.idle_timeout_s = 5.0;
  EXPECT_EQ(h.run(), StageEnd::kRunEnded) << h.log_text.str();
  EXPECT_EQ(h.stage.made, 3);
  ASSERT_FALSE(h.health.empty());
  EXPECT_EQ(h.health.back().state, HealthState::kRunning);
  EXPECT_EQ(h.health.back().processed, 3u);
  EXPECT_FALSE(h.logged("fault"));
}

TEST(StageLoopLockstep, FaultsWhenNoInputCameForTheIdleLimitAfterTheFirst) {
  Harness h;
  h.stage.steps = 1;
  const auto start = Clock::now();
  EXPECT_EQ(h.run(), StageEnd::kFault) << h.log_text.str();
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - start).count(), 0.1);
  EXPECT_TRUE(h.logged("fault: no input for")) << h.log_text.str();
  EXPECT_TRUE(h.logged("(the fake upstream gone?)")) << h.log_text.str();
}

TEST(StageLoopLockstep, WaitsForTheFirstInputWithoutAnIdleFault) {
  Harness h;  // no input ever; the run ends after ~60 passes (~0.3 s, 3 idle limits)
  h.end_after = 60;
  EXPECT_EQ(h.run(), StageEnd::kRunEnded) << h.log_text.str();
  EXPECT_FALSE(h.logged("fault")) << h.log_text.str();
}

// A stage that stepped once and whose input's writer is lost since.
void LoseTheWriter(Harness& h) {
  h.stage.steps = 1;
  h.stage.lost = "the fake's writer";
  h.limits.idle_timeout_s = 5.0;
}

TEST(StageLoopLockstep, FaultsWhenAnInputsWriterIsLost) {
  Harness h;
  LoseTheWriter(h);
  EXPECT_EQ(h.run(), StageEnd::kFault) << h.log_text.str();
  EXPECT_TRUE(h.logged("fault: the fake's writer lost its liveliness")) << h.log_text.str();
}

TEST(StageLoopLockstep, AWriterLostAfterTheRunsEndIsTheNormalEnd) {
  Harness h;
  LoseTheWriter(h);
  h.end_after = 2;  // the first pass sees no end; the lost writer's second look does
  EXPECT_EQ(h.run(), StageEnd::kRunEnded) << h.log_text.str();
  EXPECT_FALSE(h.logged("fault")) << h.log_text.str();
}

TEST(StageLoopRealtime, FreshInputsRunUntilTheRunsEnd) {
  Harness h;
  h.limits.realtime = true;
  h.end_after = 30;
  EXPECT_EQ(h.run(), StageEnd::kRunEnded) << h.log_text.str();
  EXPECT_GE(h.stage.realtime_calls, 29);
  EXPECT_EQ(h.stage.lockstep_calls, 0);
  EXPECT_TRUE(h.logged("fake fresh again"));
  ASSERT_FALSE(h.health.empty());
  EXPECT_EQ(h.health.back().state, HealthState::kRunning);
  EXPECT_EQ(h.health.back().input_age, 0.5);
  EXPECT_EQ(h.report.stale, 0u);
}

TEST(StageLoopRealtime, StaleInputsAreReportedThenAFaultAfterTheLimit) {
  Harness h;
  h.limits.realtime = true;
  h.stage.why = "fake input stale";
  const auto start = Clock::now();
  EXPECT_EQ(h.run(), StageEnd::kFault) << h.log_text.str();
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - start).count(), 0.1);
  EXPECT_TRUE(
      h.logged("stale input (fake input stale; fake age 0.500 s, limit 0.010 s): fake "
               "brake"))
      << h.log_text.str();
  EXPECT_TRUE(h.logged("fault: inputs stale for")) << h.log_text.str();
  EXPECT_TRUE(h.logged("(stale since: fake input stale)")) << h.log_text.str();
  EXPECT_GT(h.report.stale, 0u);
  ASSERT_FALSE(h.health.empty());
  EXPECT_TRUE(h.forced.front());  // the stale episode is announced at once
  EXPECT_EQ(h.health.front().state, HealthState::kDegraded);
  EXPECT_EQ(h.health.front().detail, "stale input: fake brake (fake input stale)");
}

TEST(StageLoop, AStopRequestEndsTheLoopWithoutAFault) {
  Harness h;  // nothing ends the run: the harness's stop request does
  h.stop_after_s = 0.3;
  h.limits.idle_timeout_s = 100.0;
  h.limits.stale_fault_s = 100.0;
  h.limits.realtime = true;
  h.stage.why = "fake input stale";
  EXPECT_EQ(h.run(), StageEnd::kStopped) << h.log_text.str();
}

}  // namespace
}  // namespace stt::dds
