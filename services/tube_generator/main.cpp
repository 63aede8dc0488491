// stt-tube-generator: obstacle estimates + plant state (time base) -> stt::TubeStage -> tube.
// Lockstep: for each step k (state k and estimates k both in), evaluate the tube at the state's
// time, publish it with seq k, then advance the tube state by dt: exactly stt::RunClosedLoop's
// order. Realtime: event-driven, on each new plant state (the state reader's listener wakes the
// loop, no polling): evaluate at that state's time with the newest estimates, after advancing the
// centre by the time elapsed since the last sample.
#include <chrono>
#include <optional>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

struct TubeGeneratorOptions : StageOptions {
  double resume_after_s = 0.1;  // realtime: a first state later than this (s) is a restart
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const TubeGeneratorOptions& opt,
        spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  const double dt = scenario.sim.dt;
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using EstReader = Reader<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType>;
  const auto mode = rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue;
  Participant participant(kTubeGeneratorNode, o.domain);
  // Realtime: each new plant state wakes the loop; only samples the adapters accept reach the
  // mailboxes (as in the controller).
  InputSignal wake;
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader), mode, &wake,
                     AcceptedByAdapter<msg::PlantState>(n));
  EstReader estimates(participant, kObstacleEstimatesTopic,
                      QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kReader),
                      rt ? EstReader::Mode::kMailbox : EstReader::Mode::kQueue, nullptr,
                      AcceptedByAdapter<msg::ObstacleEstimates>(n));
  Writer<msg::Tube, msg::TubePubSubType> tubes(participant, kTubeTopic,
                                               QosProfileName(kTubeTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kTubeGeneratorNode, o);
  if (!common.join({{&states, 1}, {&estimates, 1}, {&tubes, 2}},
                   "plant state, estimates, tube (controller and plant simulator)", log))
    return common.failed_start_code();

  const stt::TubeStage stage(scenario);
  stt::TubeState tube_state = stage.InitialState();
  LockstepInputs<StateReader, EstReader> lockstep(states, estimates, n, common.drops, log);
  IdleWatchdog idle(opt.idle_timeout_s);
  std::int64_t next_k = 0, stamp = 0;
  std::uint64_t last_state_count = 0;
  std::optional<stt::TubeSample> last_sample;
  std::uint64_t seen_wake = 0;
  StaleGuard guard({opt.stale_fault_s}, Seconds(Clock::now().time_since_epoch()));
  const auto supervise_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.stale / 2.0));

  auto publish = [&](const stt::TubeSample& sample, std::int64_t seq, std::int64_t ns) {
    msg::Tube m = ToMsg(sample, Meta{ns, seq, kTubeGeneratorNode});
    if (!tubes.write(m)) log.warn("tube for step {} not written", seq);
    ++common.report.processed;
    stamp = ns;
  };

  int code = kExitOk;
  while (!StopRequested()) {
    if (TakeRunEnded(common.events, common.drops, log)) break;
    if (!rt) {
      // Read -> step -> write, one step at a time, in order.
      while (auto in = lockstep.next(next_k, 0.05)) {
        const double t = in->first.value.t;
        const stt::TubeSample sample = stage.Evaluate(tube_state, t, in->second.value.output);
        publish(sample, next_k, TimeToNs(t));
        tube_state.t = t;
        tube_state = stage.Advance(tube_state, sample, dt);
        ++next_k;
        idle.fed();
      }
      if (idle.expired()) {
        log.error("fault: no input for {:.1f} s (plant simulator or tracker gone?)", idle.idle_s());
        code = kExitFault;
        break;
      }
      // A writer gone after the run's end event is the normal end, not a fault.
      if (states.writer_lost() || estimates.writer_lost()) {
        if (TakeRunEnded(common.events, common.drops, log)) break;
        log.error("fault: {} lost its liveliness (process gone)",
                  states.writer_lost() ? "the plant state's writer" : "the estimates' writer");
        code = kExitFault;
        break;
      }
      common.report.input_age = idle.idle_s();
      common.report.state = HealthState::kRunning;
    } else {
      seen_wake = wake.wait(seen_wake, supervise_period);
      const auto now = Clock::now();
      const Latest<msg::PlantState>* state = states.latest();
      const Latest<msg::ObstacleEstimates>* est = estimates.latest();
      // Fresh inputs: a state and estimates that arrived within --stale from live writers.
      // Without them no tube is published (the controller's bounded brake is the safe
      // behaviour); continuously for --stale-fault is a fault.
      const double state_age = state ? Seconds(now - state->arrival) : 1e300;
      const double est_age = est ? Seconds(now - est->arrival) : 1e300;
      const bool fresh = state_age <= o.stale && est_age <= o.stale && !states.writer_lost() &&
                         !estimates.writer_lost();
      const double now_s = Seconds(now.time_since_epoch());
      const StaleGuard::Update g = guard.update(now_s, fresh);
      if (g.changed && g.state == StaleGuard::State::kStale) {
        log.warn(
            "stale input (state age {:.3f} s, estimates age {:.3f} s, limit {:.3f} s): no tube",
            state_age, est_age, o.stale);
      } else if (g.changed && g.state == StaleGuard::State::kFresh) {
        log.info("inputs fresh: tube published");
      }
      if (g.state == StaleGuard::State::kFault) {
        log.error("fault: inputs stale for {:.1f} s (> --stale-fault {:.1f} s)",
                  guard.stale_for_s(now_s), opt.stale_fault_s);
        code = kExitFault;
        break;
      }
      if (g.state == StaleGuard::State::kStale) ++common.report.stale;
      common.report.state =
          g.state == StaleGuard::State::kFresh ? HealthState::kRunning : HealthState::kDegraded;
      if (fresh && state->count != last_state_count) {
        last_state_count = state->count;
        const auto s = FromMsg(state->msg, n, common.drops);
        const auto e = FromMsg(est->msg, n, common.drops);
        if (s && e) {
          const double t = s->value.t;
          if (!last_sample && t > opt.resume_after_s) {
            // A (re)start in the middle of a run has lost the tube's state: resume with the
            // centre on the plant's configuration (e1 = 0) at the plant's time.
            tube_state = stt::TubeState{t, s->value.x};
            log.warn("resuming a run in progress at t = {:.3f} s: tube centre set to x", t);
          } else if (last_sample && t > tube_state.t) {
            tube_state = stage.Advance(tube_state, *last_sample, t - tube_state.t);
          }
          tube_state.t = t;
          const stt::TubeSample sample = stage.Evaluate(tube_state, t, e->value.output);
          publish(sample, s->meta.seq, s->meta.stamp_ns);
          last_sample = sample;
        }
      }
      common.report.input_age = std::max(state_age, est_age);
    }
    common.report.dropped = common.drops.total() + states.rejected() + estimates.rejected();
    common.report.deadline_missed = states.deadline_missed() + estimates.deadline_missed();
    common.health.update(common.report, stamp, next_k);
  }
  common.health.finish(common.report, code, stamp, next_k);
  log.info("published {} tube samples, dropped {} messages", common.report.processed,
           common.drops.total());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<TubeGeneratorOptions>(
      argc, argv, kTubeGeneratorNode, "Spatiotemporal tube generator of the STT stack (Fast DDS)",
      ServiceEndpoints{{kTubeTopic, kHealthTopic},
                       {kPlantStateTopic, kObstacleEstimatesTopic, kSimEventsTopic}},
      [](CLI::App& app, TubeGeneratorOptions& o) {
        AddStageOptions(app, o, "unused: the realtime tube generator computes on each state");
        app.add_option("--resume-after", o.resume_after_s,
                       "realtime: a first plant state later than this (s) means a restart in a "
                       "running run; the tube then resumes on the plant's configuration")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
      },
      Run);
}
