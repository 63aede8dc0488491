#include "stt/dds/stage_loop.hpp"

#include <cstring>
#include <utility>

namespace stt::dds {

void RunStepOnArrival(StepOnArrival& on_arrival, InputSignal& wake,
                      std::chrono::steady_clock::duration supervise_period,
                      StepOnArrival::Step step, const std::function<bool()>& keep_going,
                      const std::atomic<bool>& stop) {
  const StepScope scope(on_arrival, std::move(step));
  // From generation 0: inputs that arrived before the step was set found no step and notified
  // `wake` (their listener could not step them), so the first wait returns at once for them.
  std::uint64_t seen = 0;
  while (!stop.load()) {
    seen = wake.wait(seen, supervise_period);
    if (!on_arrival.run(keep_going)) break;
  }
}

StageLoop::StageLoop(StageInterface& stage, Limits limits, Hooks hooks, HealthReport& report,
                     spdlog::logger& log)
    : stage_(stage),
      limits_(limits),
      hooks_(std::move(hooks)),
      report_(report),
      log_(log),
      idle_(limits.idle_timeout_s),
      guard_({limits.stale_fault_s}, Seconds(std::chrono::steady_clock::now().time_since_epoch())) {
}

StageEnd StageLoop::run(StepOnArrival& on_arrival, InputSignal& wake,
                        const std::atomic<bool>& stop) {
  bool ended = false;
  if (limits_.realtime) {
    const auto supervise_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(limits_.stale_s / 2.0));
    RunStepOnArrival(
        on_arrival, wake, supervise_period, [this] { return realtime_pass(); },
        [this, &ended] { return !(ended = hooks_.run_ended()); }, stop);
  } else {
    RunStepOnArrival(
        on_arrival, wake, limits_.lockstep_supervise, [this] { return lockstep_pass(); },
        [this] { return lockstep_supervise(); }, stop);
    ended = !fault_ && !stop.load();
  }
  log_.info("{} steps run by an input's listener on arrival: {}",
            limits_.realtime ? "realtime" : "lockstep", on_arrival.listener_runs());
  if (fault_) return StageEnd::kFault;
  return ended ? StageEnd::kRunEnded : StageEnd::kStopped;
}

bool StageLoop::lockstep_pass() {
  if (stage_.lockstep_step() > 0) idle_.fed();
  return true;
}

bool StageLoop::lockstep_supervise() {
  if (hooks_.run_ended()) return false;
  lockstep_pass();  // what arrived while the loop held the step
  if (idle_.expired()) {
    log_.error("fault: no input for {:.1f} s ({} gone?)", idle_.idle_s(), stage_.texts().upstream);
    fault_ = true;
    return false;
  }
  if (const char* lost = stage_.lost_writer()) {
    // A writer gone after the run's end event is the normal end, not a fault.
    if (hooks_.run_ended()) return false;
    log_.error("fault: {} lost its liveliness (process gone)", lost);
    fault_ = true;
    return false;
  }
  report_.input_age = idle_.idle_s();
  report_.state = HealthState::kRunning;
  stage_.fill_health(report_);
  hooks_.publish_health(report_, stage_.last_output(), false);
  return true;
}

bool StageLoop::realtime_pass() {
  const auto now = std::chrono::steady_clock::now();
  const char* why = stage_.realtime_step(now);
  const double now_s = Seconds(now.time_since_epoch());
  const StaleGuard::Update g = guard_.update(now_s, *why == '\0');
  const StageInterface::Texts texts = stage_.texts();
  // Logged on entering the stale state and whenever its reason changes (a second input dying
  // during an outage is reported too), and announced in health at once.
  if (g.state == StaleGuard::State::kStale && (g.changed || std::strcmp(why, stale_reason_) != 0)) {
    if (g.changed) episode_reason_ = why;
    stale_reason_ = why;
    log_.warn("stale input ({}; {}, limit {:.3f} s): {}", why, stage_.input_ages(), limits_.stale_s,
              texts.stale_action);
    stage_.log_stale_inputs(log_);
    report_.detail = std::string("stale input: ") + texts.stale_action + " (" + why + ")";
    report_.state = HealthState::kDegraded;
    hooks_.publish_health(report_, stage_.last_output(), true);
  } else if (g.changed && g.state == StaleGuard::State::kFresh) {
    log_.info("{}", texts.fresh_again);
  }
  if (g.state == StaleGuard::State::kFault) {
    // Both the reason now and the one that began the episode (a plant-state gap at the end of
    // a tracker outage must not hide the outage).
    log_.error("fault: inputs stale for {:.1f} s (> --stale-fault {:.1f} s): {} (stale since: {})",
               guard_.stale_for_s(now_s), limits_.stale_fault_s, why, episode_reason_);
    fault_ = true;
    return false;  // the loop ends the run
  }
  if (g.state == StaleGuard::State::kStale) ++report_.stale;
  if (g.state == StaleGuard::State::kFresh) {
    stale_reason_ = "";
    report_.detail.clear();
  }
  report_.state =
      g.state == StaleGuard::State::kFresh ? HealthState::kRunning : HealthState::kDegraded;
  report_.input_age = stage_.input_age_s();
  stage_.fill_health(report_);
  hooks_.publish_health(report_, stage_.last_output(), false);
  return true;
}

}  // namespace stt::dds
