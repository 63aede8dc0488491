// stt-controller: tube + plant state -> stt::ControllerStage -> command (tau and diagnostics).
// Lockstep: for each step k (state k and tube k both in), compute and publish with seq k, on the
// listener thread of the input that completed the pair (stt::dds::StepOnArrival, as in realtime).
// Realtime: event-driven. The input readers' listener threads run the realtime step themselves
// on each new plant state or tube (stt::dds::StepOnArrival: no hand-off to another thread on the
// sense-to-act path); when another thread holds the step, the listener wakes the loop instead
// (stt::dds::InputSignal), which runs it. The step evaluates the newest tube sample at that
// state's time (stt::ExtrapolateTube: c + (t_x - t_s) dc/dt, r likewise, within --tube-age) and
// publishes the command of that state. An input that is not fresh (state or tube arrival older than
// --stale, tube sample older than --tube-age in the state's time, or its writer's liveliness
// lost) is replaced by the bounded brake (|tau_i| <= tau_max_i), flagged kControlStaleInput,
// counted and reported as health DEGRADED; inputs stale continuously for --stale-fault end the
// controller with a fault. Without a new state there is nothing to command (the plant applies
// its own bounded brake to a stale command); the loop then wakes at --stale / 2 to supervise.
// In both modes the command's header carries the seq and stamp of the plant state it was
// computed from (the plant simulator matches them to measure sense-to-act latency). The funnel
// is a function of the time since the run's start (stt::RunTimeBase: any epoch).
#include <algorithm>
#include <chrono>
#include <cstring>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/feasibility.hpp"
#include "stt/stages.hpp"
#include "stt/tube_extrapolation.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

struct ControllerOptions : StageOptions {
  double tube_age_s = 0.05;  // realtime: largest |t_state - t_tube| the tube is extrapolated over
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const ControllerOptions& opt,
        spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using TubeReader = Reader<msg::Tube, msg::TubePubSubType>;
  const auto mode = rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue;
  Participant participant(kControllerNode, o.domain);
  // Realtime: each new state (and a liveliness change of either input) wakes the loop. Only
  // samples the adapters accept reach the mailboxes (a writer flooding garbage on a topic cannot
  // displace the newest valid sample); the refused ones count as dropped.
  InputSignal wake;
  StepOnArrival on_state;  // the inputs' listeners run the step (set below)
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader), mode, &wake,
                     AcceptedByAdapter<msg::PlantState>(n), &on_state);
  TubeReader tubes(participant, kTubeTopic, QosProfileName(kTubeTopic, rt, Endpoint::kReader),
                   rt ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue, &wake,
                   AcceptedByAdapter<msg::Tube>(n), &on_state);
  Writer<msg::Command, msg::CommandPubSubType> commands(
      participant, kCommandTopic, QosProfileName(kCommandTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kControllerNode, o);
  if (!common.join({{&states, 1}, {&tubes, 1}, {&commands, 1}}, "plant state, tube, command", log))
    return common.failed_start_code();

  const stt::ControllerStage stage(scenario);
  LockstepInputs<StateReader, TubeReader> lockstep(states, tubes, n, common.drops, log);
  IdleWatchdog idle(opt.idle_timeout_s);
  std::int64_t next_k = 0, stamp = 0;
  bool was_stale = false;
  stt::RunTimeBase time_base;
  // The state on the run's time (the funnel rho_v(t) starts at the run's start).
  auto relative = [&time_base](stt::PlantState s) {
    s.t = time_base.relative(s.t);
    return s;
  };
  const char* stale_reason = "";  // string literals only: the loop never allocates
  // Realtime supervision: the fault limit counts from here until the first fresh inputs.
  const auto started = Clock::now();  // realtime: inputs missing since then have no age yet
  StaleGuard guard({opt.stale_fault_s}, Seconds(started.time_since_epoch()));
  std::uint64_t last_state_count = 0;
  const auto supervise_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.stale / 2.0));
  // The radius floor of the extrapolation: the guaranteed radius r_lo (Theorem 1 (iii)) when the
  // sample is above it, otherwise half the sample's own radius (kept > 0).
  const double r_lo =
      stt::GuaranteedTubeRadius(scenario.tube.r_max, scenario.tube.r_min, scenario.tube.nu);

  // Write: the command of the state, with its seq and header stamp.
  auto publish = [&](const stt::ControlOutput& u, double t, std::int64_t seq, std::int64_t ns) {
    msg::Command m = ToMsg(CommandSample{t, u}, Meta{ns, seq, kControllerNode});
    if (!commands.write(m)) log.warn("command for step {} not written", seq);
    ++common.report.processed;
    common.report.flags = u.flags;
    stamp = ns;
  };

  int code = kExitOk;
  // Realtime: one pass of supervision and, for a new state, its command; run under on_state's
  // lock by an input's listener (on arrival) or by the loop (a wake-up or every supervise_period).
  // It returns false on a fault, which ends the loop.
  auto realtime_step = [&]() -> bool {
    const auto now = Clock::now();
    const Latest<msg::PlantState>* state = states.latest();
    const Latest<msg::Tube>* tube = tubes.latest();
    const bool new_state = state != nullptr && state->count != last_state_count;
    if (new_state) last_state_count = state->count;
    const InputAge state_age = AgeOf(state, now, started);
    const InputAge tube_arrival_age = AgeOf(tube, now, started);
    const bool plant_lost = states.writer_lost(), tube_lost = tubes.writer_lost();
    const char* why = "";
    if (!state_age.fresh(o.stale) || plant_lost) {
      why = plant_lost ? "plant state: writer liveliness lost" : "plant state stale or missing";
    } else if (!tube_arrival_age.fresh(o.stale) || tube_lost) {
      why = tube_lost ? "tube: writer liveliness lost" : "tube stale or missing";
    }
    bool fresh = *why == '\0';
    common.report.input_age = OldestHealthAge(state_age, tube_arrival_age);
    if (new_state) {
      const auto s = FromMsg(state->msg, n, common.drops);
      const auto t = tube ? FromMsg(tube->msg, n, common.drops) : std::nullopt;
      if (s && fresh && !t) fresh = false, why = "tube sample unusable";
      if (s) {
        stt::ControlOutput u;
        if (fresh) {
          // Step: the tube evaluated at the state's time, then the control law.
          const stt::TubeSample& held = t->value;
          const double floor = r_lo > 0.0 && held.radius >= r_lo ? r_lo : 0.5 * held.radius;
          const stt::TubeAtTime at = stt::ExtrapolateTube(held, s->value.t, opt.tube_age_s, floor);
          if (at.fresh) {
            u = stage.Step(relative(s->value), at.sample);
          } else {
            fresh = false;
            why = "tube sample older than --tube-age in the state's time";
          }
        }
        if (!fresh) u = stage.BrakeOutput(s->value.v);  // the bounded brake, flagged stale
        publish(u, s->value.t, s->meta.seq, s->meta.stamp_ns);
      } else {
        fresh = false;
        why = "plant state unusable";
      }
    }
    const double now_s = Seconds(now.time_since_epoch());
    const StaleGuard::Update g = guard.update(now_s, fresh);
    if (g.state == StaleGuard::State::kStale) ++common.report.stale;
    // Logged on entering the stale state and whenever its reason changes (a second input dying
    // during an outage is reported too).
    if (g.state == StaleGuard::State::kStale &&
        (g.changed || std::strcmp(why, stale_reason) != 0)) {
      stale_reason = why;
      log.warn(
          "stale input ({}; state age {}, tube age {}, limit {:.3f} s): "
          "commanding the bounded brake",
          why, state_age.text(), tube_arrival_age.text(), o.stale);
      const auto ls = states.liveliness();
      const auto lt = tubes.liveliness();
      log.info("liveliness: plant state writers {} alive / {} not (lease {:.3f} s), tube {} / {}",
               ls.alive, ls.not_alive, ls.lease_s, lt.alive, lt.not_alive);
      common.report.detail = std::string("stale input: bounded brake (") + why + ")";
      common.report.state = HealthState::kDegraded;
      common.health.update(common.report, stamp, next_k, true);
    } else if (g.changed && g.state == StaleGuard::State::kFresh && was_stale) {
      log.info("inputs fresh again: nominal control resumed");
    }
    if (g.state == StaleGuard::State::kFault) {
      log.error("fault: inputs stale for {:.1f} s (> --stale-fault {:.1f} s): {}",
                guard.stale_for_s(now_s), opt.stale_fault_s, why);
      code = kExitFault;
      return false;  // the loop ends the run
    }
    was_stale = g.state != StaleGuard::State::kFresh;
    if (!was_stale) stale_reason = "";
    common.report.state = was_stale ? HealthState::kDegraded : HealthState::kRunning;
    if (!was_stale) common.report.detail.clear();
    common.report.dropped = common.drops.total() + states.rejected() + tubes.rejected();
    common.report.deadline_missed = states.deadline_missed() + tubes.deadline_missed();
    common.health.update(common.report, stamp, next_k);
    return true;
  };

  if (rt) {
    RunStepOnArrival(on_state, wake, supervise_period, realtime_step,
                     [&] { return !TakeRunEnded(common.events, common.drops, log, &time_base); });
    log.info("realtime steps run by an input's listener on arrival: {}", on_state.listener_runs());
  }
  // Lockstep: read -> step -> write for every complete (state k, tube k), in order; run under
  // on_state's lock by an input's listener on arrival or by the loop.
  auto lockstep_step = [&]() -> bool {
    while (auto in = lockstep.take_ready(next_k)) {
      const stt::PlantState& s = in->first.value;
      publish(stage.Step(relative(s), in->second.value), s.t, next_k, TimeToNs(s.t));
      ++next_k;
      idle.fed();
    }
    return true;
  };
  // Lockstep supervision, by the loop (a wake-up, every 50 ms) under the same lock before the
  // step: the run's end, the idle watchdog, a lost writer, the health report. False ends the loop.
  auto lockstep_supervise = [&]() -> bool {
    if (TakeRunEnded(common.events, common.drops, log, &time_base)) return false;
    lockstep_step();  // what arrived while the loop held the step
    if (idle.expired()) {
      log.error("fault: no input for {:.1f} s (plant simulator or tube generator gone?)",
                idle.idle_s());
      code = kExitFault;
      return false;
    }
    // A writer gone after the run's end event is the normal end, not a fault.
    if (states.writer_lost() || tubes.writer_lost()) {
      if (TakeRunEnded(common.events, common.drops, log)) return false;
      log.error("fault: {} lost its liveliness (process gone)",
                states.writer_lost() ? "the plant state's writer" : "the tube's writer");
      code = kExitFault;
      return false;
    }
    common.report.input_age = idle.idle_s();
    common.report.state = HealthState::kRunning;
    common.report.dropped = common.drops.total() + states.rejected() + tubes.rejected();
    common.report.deadline_missed = states.deadline_missed() + tubes.deadline_missed();
    common.health.update(common.report, stamp, next_k);
    return true;
  };
  if (!rt) {
    RunStepOnArrival(on_state, wake, std::chrono::milliseconds(50), lockstep_step,
                     lockstep_supervise);
    log.info("lockstep steps run by an input's listener on arrival: {}", on_state.listener_runs());
  }
  common.health.finish(common.report, code, stamp, next_k);
  log.info(
      "published {} commands ({} with the stale brake), dropped {} messages; requested-deadline "
      "misses: plant state {}, tube {}",
      common.report.processed, common.report.stale, common.report.dropped, states.deadline_missed(),
      tubes.deadline_missed());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<ControllerOptions>(
      argc, argv, kControllerNode, "Input-constrained controller of the STT stack (Fast DDS)",
      ServiceEndpoints{{kCommandTopic, kHealthTopic},
                       {kPlantStateTopic, kTubeTopic, kRunControlTopic}},
      [](CLI::App& app, ControllerOptions& o) {
        AddStageOptions(app, o,
                        "unused: the realtime controller computes on each plant state's arrival");
        app.add_option("--tube-age", o.tube_age_s,
                       "realtime: largest |t_state - t_tube| in s over which the tube sample is "
                       "extrapolated to the state's time (beyond: the bounded brake)")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      Run);
}
