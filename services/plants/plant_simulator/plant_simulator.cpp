#include "plant_simulator.hpp"

#include <chrono>
#include <thread>

#include "stt/dds/topics.hpp"

namespace stt::dds {

using Clock = std::chrono::steady_clock;

PlantSimulator::PlantSimulator(const stt::Scenario& s, const ServiceOptions& o,
                               const PlantOptions& opt, const stt::FeasibilityReport& feasibility,
                               spdlog::logger& log)
    : s_(s),
      o_(o),
      log_(log),
      io_(o, log),
      brake_(s),
      input_bound_(stt::PlantInputBound(s)),
      plant_(stt::plant::MakePlant(s.plant, s.dimension)),
      initial_(stt::InitialObstacles(s)),
      recorder_(s, feasibility, o.out, opt.outputs) {
  stack_.realtime = o.realtime;
  io_.latency.set_period(s.sim.dt);
}

int PlantSimulator::run() {
  io_.health_tick(health_, 0, 0, true);
  if (const std::string unmatched = io_.wait_for_stack(o_.match_timeout, o_.extra_readers);
      !unmatched.empty()) {
    log_.error("{}", unmatched);
    return kExitFault;
  }
  AnnounceReady(kPlantSimNode, o_.out, "matched");
  io_.publish_run_control(RunControlKind::kStarted, 0, 0.0, "run started");
  const auto wall_start = Clock::now();
  o_.realtime ? run_realtime() : run_lockstep();
  const stt::RunSummary summary = recorder_.Finish(Seconds(Clock::now() - wall_start), fault_);
  if (!io_.end_run(summary, stack_, o_.out, k_, 2.0)) {
    log_.warn("the end of the run was not acknowledged by every stage within 2 s");
  }
  log_.info(
      "{}: reached {} at {:.3f} s, max |tau|/tau_max {:.4f}, tube exits {}, collisions {}, "
      "min clearance {:.4f}, {} steps, {:.2f} s wall; dropped {}, stale commands {}",
      stt::ToString(summary.outcome), summary.reached ? "yes" : "no", summary.reach_time,
      summary.max_tau_ratio, summary.tube_exits, summary.collisions, summary.min_clearance,
      summary.steps, summary.wall_time, io_.drops.total(), stack_.stale_commands);
  health_.state = HealthState::kStopping;
  io_.health_tick(health_, stamp_, k_, true);
  return stt::ExitCode(summary.outcome);
}

std::vector<stt::Obstacle> PlantSimulator::sense(stt::PlantState& state) {
  state = plant_->state();
  state.t = stt::StepTime(k_, s_.sim.dt);
  std::vector<stt::Obstacle> truth = stt::TrueObstaclesAt(initial_, state.t);
  stamp_ = stt::StepStampNs(k_, s_.sim.dt);
  io_.publish_step(k_, stamp_, state);
  return truth;
}

bool PlantSimulator::act(const stt::PlantState& state, const stt::TubeSample& tube,
                         const stt::ControlOutput& control,
                         const std::vector<stt::Obstacle>& truth) {
  const stt::StepRecord r = stt::MakeStepRecord(k_, state, tube, control, truth, *plant_);
  if (r.contact && !in_contact_) {
    io_.publish_event(SimEventKind::kContact, k_, state.t, r.clearance,
                      "plant body in contact with an obstacle (Bullet)");
    log_.warn("contact at t = {:.3f} s (clearance {:.4f})", state.t, r.clearance);
  }
  in_contact_ = r.contact;
  ++health_.processed;
  io_.health_tick(health_, stamp_, k_);
  if (recorder_.Record(r, truth)) return false;
  plant_->step(control.tau, s_.sim.dt);
  return true;
}

void PlantSimulator::run_lockstep() {
  LockstepInputs<PlantIo::CommandReader, PlantIo::TubeReader> inputs(io_.commands, io_.tubes,
                                                                     s_.dimension, io_.drops, log_);
  for (k_ = 0;; ++k_) {
    stt::PlantState state;
    const std::vector<stt::Obstacle> truth = sense(state);
    const auto asked = Clock::now();
    auto in = inputs.next(k_, 0.01);
    for (; !in; in = inputs.next(k_, 0.01)) {
      if (StopRequested()) return fault("stopped by a signal at step " + std::to_string(k_));
      if (Seconds(Clock::now() - asked) > o_.timeout) {
        return fault("stage timeout at step " + std::to_string(k_) +
                     " (t = " + std::to_string(state.t) + " s): " +
                     (inputs.has_second(k_) ? "controller: no command"
                                            : "tube generator (or obstacle tracker): no tube") +
                     " within " + std::to_string(o_.timeout) + " s");
      }
    }
    // As in realtime (fresh_command): a command beyond the input bound is dropped, counted and
    // replaced by the bounded brake for this step (stale_commands); the run goes on.
    stt::ControlOutput control = in->first.value.control;
    if (io_.refuses(control, input_bound_, in->first.meta.seq)) {
      control = brake_.BrakeOutput(state.v);
      ++stack_.stale_commands;
    }
    if (!act(state, in->second.value, control, truth)) return;
  }
}

void PlantSimulator::run_realtime() {
  // Hold step 0 until the stack answers once, so the record never starts without a tube.
  const auto wait_start = Clock::now();
  for (stt::PlantState state;; std::this_thread::sleep_for(std::chrono::milliseconds(1))) {
    sense(state);
    const bool have_tube = io_.tubes.latest() != nullptr;
    if (io_.commands.latest() && have_tube) break;
    if (StopRequested()) return fault("stopped by a signal before the start");
    if (Seconds(Clock::now() - wait_start) > o_.timeout) {
      return fault(std::string("no ") + (have_tube ? "command" : "tube") + " within " +
                   std::to_string(o_.timeout) + " s of the start");
    }
  }
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s_.sim.dt));
  const auto start = Clock::now();
  for (k_ = 0;; ++k_) {
    if (StopRequested()) return fault("stopped by a signal at step " + std::to_string(k_));
    const auto scheduled = start + k_ * period;
    std::this_thread::sleep_until(scheduled);
    const auto woke = Clock::now();
    const auto late = woke - scheduled;
    stack_.loop_wake_late.add(late);
    stack_.loop_stalls_1ms += late >= std::chrono::milliseconds(1) && !late_1ms_;
    stack_.loop_stalls_4ms += late >= std::chrono::milliseconds(4) && !late_4ms_;
    late_1ms_ = late >= std::chrono::milliseconds(1);
    late_4ms_ = late >= std::chrono::milliseconds(4);
    stt::PlantState state;
    const std::vector<stt::Obstacle> truth = sense(state);
    // Read the newest command and tube (zero-order hold; never blocks).
    std::optional<stt::ControlOutput> control =
        io_.fresh_command(o_.stale, s_.dimension, input_bound_);
    io_.note_staleness(stack_, command_stale_, !control, "command",
                       "plant applies the bounded brake", o_.stale, k_, state.t);
    if (!control) {
      control = brake_.BrakeOutput(state.v);
      ++stack_.stale_commands;
    }
    if (const auto stale = io_.tube_stale(o_.stale, s_.dimension, last_tube_)) {
      io_.note_staleness(stack_, tube_stale_, *stale, "tube", "tube generator not answering",
                         o_.stale, k_, state.t);
    }
    health_.stale = stack_.stale_commands;
    health_.state = command_stale_ || tube_stale_ ? HealthState::kDegraded : HealthState::kRunning;
    if (!act(state, last_tube_, *control, truth)) return;
    const auto done = Clock::now();
    stack_.loop_work.add(done - woke);
    if (done > scheduled + period) ++stack_.loop_overruns;
  }
}

void PlantSimulator::fault(const std::string& what) {
  fault_ = what;
  io_.fault(stack_, k_, stt::StepTime(k_, s_.sim.dt), what);
  health_.state = HealthState::kFault;
  health_.detail = what;
}

}  // namespace stt::dds
