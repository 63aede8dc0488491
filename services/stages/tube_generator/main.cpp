// stt-tube-generator: obstacle estimates + plant state (time base) -> stt::TubeStage -> tube.
// Lockstep: for each step k (state k and estimates k both in), evaluate the tube at the state's
// time, publish it with seq k, then advance the tube state by dt: exactly stt::RunClosedLoop's
// order; on the listener thread of the input that completed the pair (stt::dds::StepOnArrival).
// Realtime: event-driven, on each new plant state (the state reader's listener wakes the loop, no
// polling): evaluate at that state's time with the newest estimates, after advancing the centre by
// the time elapsed since the last sample. The tube is a function of the time since the run's start
// (stt::RunTimeBase: any epoch of the plant's clock); the samples carry the plant's time. The
// estimates are supervised like the controller supervises the tube: arrival within --stale from a
// live tracker, and made within
// --estimates-age of the state's time, their balls grown by obstacles.speed_bound times that
// limit (stt::EstimatesAt); otherwise no tube (the controller's bounded brake), health DEGRADED,
// and a fault after --stale-fault (docs/FAULTS.md).
#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>

#include "checkpoint.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/stages.hpp"
#include "stt/tube_resume.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

struct TubeGeneratorOptions : StageOptions {
  double resume_after_s = 0.1;  // realtime: a first state later than this (s) is a restart
  int tube_readers = 2;         // the controller and the plant (see --tube-readers)
  // Realtime: largest |t_state - t_estimates| (s) a tube is made with. Not the wall-time stale
  // limit (--stale catches a dead tracker): a plant catching up after a stall publishes states
  // faster than wall time, and the newest estimates then lag by tens of ms of sim time.
  double estimates_age_s = 0.25;
  CheckpointOptions checkpoint;  // realtime: the persisted last tube a restart resumes from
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
  // Realtime: each new plant state runs the step on the state listener's thread (the loop's
  // thread when it held the step: the listener then wakes it); only samples the adapters accept
  // reach the mailboxes (as in the controller).
  InputSignal wake;
  StepOnArrival on_state;  // set below
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader), mode, &wake,
                     AcceptedByAdapter<msg::PlantState>(n), &on_state);
  // Realtime steps on the state only (the estimates' mailbox is read with it); lockstep on
  // whichever input completes the pair of step k.
  EstReader estimates(participant, kObstacleEstimatesTopic,
                      QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kReader),
                      rt ? EstReader::Mode::kMailbox : EstReader::Mode::kQueue,
                      rt ? nullptr : &wake, AcceptedByAdapter<msg::ObstacleEstimates>(n),
                      rt ? nullptr : &on_state);
  Writer<msg::Tube, msg::TubePubSubType> tubes(participant, kTubeTopic,
                                               QosProfileName(kTubeTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kTubeGeneratorNode, o);
  // The tube's readers: the controller and, by default, the plant (the simulator and the
  // diff-drive bridge read it). A plant that does not (docs/BRIDGE.md) runs with --tube-readers 1.
  // Waiting for just one when the plant reads it too would be a race in lockstep: the first
  // tube, written once the plant's reader matched, is lost for a controller matched later.
  if (!common.join({{&states, 1}, {&estimates, 1}, {&tubes, opt.tube_readers}},
                   "plant state, estimates, tube", log))
    return common.failed_start_code();
  // The run: its partition (launch.sh: one per launch) and scenario; a checkpoint of another
  // run in the same out folder is refused (checkpoint.hpp).
  ReadBackCheckpoint restored;
  const auto checkpoint = StartTubeCheckpoint(participant, rt, o.out, opt.checkpoint,
                                              o.partition + "/" + scenario.name, n, restored, log);

  const stt::TubeStage stage(scenario);
  stt::TubeState tube_state = stage.InitialState();
  LockstepInputs<StateReader, EstReader> lockstep(states, estimates, n, common.drops, log);
  IdleWatchdog idle(opt.idle_timeout_s);
  std::int64_t next_k = 0, stamp = 0;
  std::uint64_t last_state_count = 0;
  std::optional<stt::TubeSample> last_sample;
  stt::RunTimeBase time_base;
  const auto started = Clock::now();  // realtime: inputs missing since then have no age yet
  StaleGuard guard({opt.stale_fault_s}, Seconds(started.time_since_epoch()));
  // Realtime: run control's RUN_STARTED reaches a restarted generator from the plant writer's
  // transient-local history, which Fast DDS resends on the writer's heartbeat (3 s by default):
  // measured 1.4 s after the match, later than the first states (another writer). Taking a
  // state's time as the origin then restarts the tube at t = 0 instead of resuming the run. So
  // while the run-control writer is matched and its start not yet heard, no state sets the
  // origin (no tube: the controller brakes), for at most this long; then the first state's time,
  // as for a plant without run control. A first start never waits: the plant writes RUN_STARTED
  // to matched readers before its first state.
  constexpr double kRunStartWaitS = 5.0;
  bool origin_wait_logged = false;
  const double speed_bound = scenario.obstacles.speed_bound;
  static constexpr const char* kEstimatesTooOld =
      "obstacle estimates older than --estimates-age in the state's time";
  const char* stale_reason = "";    // string literals only: the loop never allocates for it
  const char* episode_reason = "";  // the reason that began the current stale episode
  bool estimates_too_old = false;
  double estimates_age_used = 0.0;      // largest |t_state - t_estimates| a tube was made with (s)
  double estimates_age_refused = 0.0;   // largest one refused (> --estimates-age), 0 if none
  std::uint64_t estimates_refused = 0;  // states left without a tube for it
  const auto supervise_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.stale / 2.0));

  // Write: the sample of relative time sample.t, stamped with the plant's time `t_plant`.
  auto publish = [&](stt::TubeSample sample, double t_plant, std::int64_t seq, std::int64_t ns) {
    sample.t = t_plant;
    msg::Tube m = ToMsg(sample, Meta{ns, seq, kTubeGeneratorNode});
    if (!tubes.write(m)) log.warn("tube for step {} not written", seq);
    ++common.report.processed;
    stamp = ns;
  };

  int code = kExitOk;
  // Realtime: supervision and, for a new state with fresh estimates, its tube; run under
  // on_state's lock by the state listener on arrival or by the loop (a wake-up, every
  // supervise_period).
  auto realtime_step = [&]() -> bool {
    const auto now = Clock::now();
    const Latest<msg::PlantState>* state = states.latest();
    const Latest<msg::ObstacleEstimates>* est = estimates.latest();
    const InputAge state_age = AgeOf(state, now, started);
    const InputAge est_age = AgeOf(est, now, started);
    const bool plant_lost = states.writer_lost(), tracker_lost = estimates.writer_lost();
    // Fresh inputs: a state and estimates that arrived within --stale from live writers, and
    // (checked on each new state) estimates made within --estimates-age of the state's time.
    // Without them no tube is published (the controller's bounded brake is the safe
    // behaviour: no tube, hence no avoidance claim, rests on stale estimates); continuously
    // for --stale-fault is a fault.
    const char* why = "";
    if (!state_age.fresh(o.stale) || plant_lost) {
      why = plant_lost ? "plant state: writer liveliness lost" : "plant state stale or missing";
    } else if (!est_age.fresh(o.stale) || tracker_lost) {
      why = tracker_lost ? "obstacle estimates: writer liveliness lost (tracker gone)"
                         : "obstacle estimates stale or missing (tracker silent)";
    }
    // A restart that has not heard run control's start (it reaches a restarted reader from the
    // writer's history late, and in about 1 kill in 3 not at all) takes the run's origin from
    // this run's checkpoint, when the state is at most --checkpoint-max-age after it.
    if (!time_base.has_origin() && restored.origin_s && *why == '\0') {
      const double t_plant = state->msg.t();
      const double t_checkpoint = *restored.origin_s + restored.state->t;  // plant time
      if (t_plant >= t_checkpoint && t_plant - t_checkpoint <= opt.checkpoint.max_age_s) {
        time_base.announce_start(*restored.origin_s);
        log.info(
            "run started at plant time {:.3f} s (from the checkpoint; run control's start "
            "not heard)",
            *restored.origin_s);
      }
    }
    const bool origin_pending = !time_base.has_origin() && common.events.matched() > 0 &&
                                Seconds(now - started) < kRunStartWaitS;
    if (origin_pending && *why == '\0' && !origin_wait_logged) {
      origin_wait_logged = true;
      log.info("a state before run control's start ({} run-control writer matched): waiting",
               common.events.matched());
    }
    if (*why == '\0' && !origin_pending && state->count != last_state_count) {
      last_state_count = state->count;
      const auto s = FromMsg(state->msg, n, common.drops);
      const auto e = FromMsg(est->msg, n, common.drops);
      if (s && e) {
        const double t_plant = s->value.t;
        const double t = time_base.relative(t_plant);
        // Estimates are predicted to the time of the measurements they came from; at the
        // state's time every obstacle may have moved speed_bound * |age| since: each ball is
        // grown by speed_bound * --estimates-age (constant per batch, stt::EstimatesAt).
        const stt::EstimatesAtTime at = stt::EstimatesAt(e->value.output, e->value.t, t_plant,
                                                         opt.estimates_age_s, speed_bound);
        estimates_too_old = !at.fresh;
        if (estimates_too_old) {
          ++estimates_refused;
          estimates_age_refused = std::max(estimates_age_refused, at.age_s);
        } else {
          if (!last_sample && t > opt.resume_after_s) {
            // A restart in the middle of a run (its start announced by run control earlier than
            // the first state; t is the time since that start): the checkpoint advanced to the
            // plant's time, or (none, refused) the centre on the plant's configuration (e1 = 0).
            // Once per run.
            const stt::TubeResume r = stt::ResumeTube(stage, restored.state, t, s->value.x,
                                                      at.estimates, dt, opt.checkpoint.max_age_s);
            tube_state = r.state;
            LogResume(log, r, restored, t);
          } else if (last_sample && t > tube_state.t) {
            tube_state = stage.Advance(tube_state, *last_sample, t - tube_state.t);
          }
          tube_state.t = t;
          const stt::TubeSample sample = stage.Evaluate(tube_state, t, at.estimates);
          publish(sample, t_plant, s->meta.seq, s->meta.stamp_ns);
          // The checkpoint holds the tube law's time (since the run's start), as ResumeTube
          // takes it (publish() stamps its own copy with the plant's time), and is stamped with
          // the plant's time: the two give a restart the run's origin.
          if (checkpoint) checkpoint->offer(sample, s->meta.seq, TimeToNs(t_plant));
          last_sample = sample;
          estimates_age_used = std::max(estimates_age_used, at.age_s);
        }
      }
    }
    // The last state's verdict on the estimates' age holds until the next state.
    if (*why == '\0' && estimates_too_old) why = kEstimatesTooOld;
    const bool fresh = *why == '\0';
    const double now_s = Seconds(now.time_since_epoch());
    const StaleGuard::Update g = guard.update(now_s, fresh);
    // Logged on entering the stale state and whenever its reason changes (the tracker dying
    // during a plant-state gap is reported too), and announced in health at once.
    if (g.state == StaleGuard::State::kStale &&
        (g.changed || std::strcmp(why, stale_reason) != 0)) {
      if (g.changed) episode_reason = why;
      stale_reason = why;
      log.warn("stale input ({}; state age {}, estimates age {}, limit {:.3f} s): no tube", why,
               state_age.text(), est_age.text(), o.stale);
      common.report.detail = std::string("stale input: no tube (") + why + ")";
      common.report.state = HealthState::kDegraded;
      common.health.update(common.report, stamp, next_k, true);
    } else if (g.changed && g.state == StaleGuard::State::kFresh) {
      log.info("inputs fresh: tube published");
    }
    if (g.state == StaleGuard::State::kFault) {
      // Both the reason now and the one that began the episode (a plant-state gap at the end
      // of a tracker outage must not hide the outage).
      log.error("fault: inputs stale for {:.1f} s (> --stale-fault {:.1f} s): {} (stale since: {})",
                guard.stale_for_s(now_s), opt.stale_fault_s, why, episode_reason);
      code = kExitFault;
      return false;  // the loop ends the run
    }
    if (g.state == StaleGuard::State::kStale) ++common.report.stale;
    if (g.state == StaleGuard::State::kFresh) {
      stale_reason = "";
      common.report.detail.clear();
    }
    common.report.state =
        g.state == StaleGuard::State::kFresh ? HealthState::kRunning : HealthState::kDegraded;
    common.report.input_age = OldestHealthAge(state_age, est_age);
    common.report.dropped = common.drops.total() + states.rejected() + estimates.rejected();
    common.report.deadline_missed = states.deadline_missed() + estimates.deadline_missed();
    common.health.update(common.report, stamp, next_k);
    return true;
  };
  if (rt) {
    RunStepOnArrival(on_state, wake, supervise_period, realtime_step,
                     [&] { return !TakeRunEnded(common.events, common.drops, log, &time_base); });
  }
  // Lockstep: read -> step -> write for every complete (state k, estimates k), in order; run
  // under on_state's lock by an input's listener on arrival or by the loop.
  auto lockstep_step = [&]() -> bool {
    while (auto in = lockstep.take_ready(next_k)) {
      const double t_plant = in->first.value.t;
      const double t = time_base.relative(t_plant);
      const stt::TubeSample sample = stage.Evaluate(tube_state, t, in->second.value.output);
      publish(sample, t_plant, next_k, TimeToNs(t_plant));
      tube_state.t = t;
      tube_state = stage.Advance(tube_state, sample, dt);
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
      log.error("fault: no input for {:.1f} s (plant or tracker gone?)", idle.idle_s());
      code = kExitFault;
      return false;
    }
    // A writer gone after the run's end event is the normal end, not a fault.
    if (states.writer_lost() || estimates.writer_lost()) {
      if (TakeRunEnded(common.events, common.drops, log)) return false;
      log.error("fault: {} lost its liveliness (process gone)",
                states.writer_lost() ? "the plant state's writer" : "the estimates' writer");
      code = kExitFault;
      return false;
    }
    common.report.input_age = idle.idle_s();
    common.report.state = HealthState::kRunning;
    common.report.dropped = common.drops.total() + states.rejected() + estimates.rejected();
    common.report.deadline_missed = states.deadline_missed() + estimates.deadline_missed();
    common.health.update(common.report, stamp, next_k);
    return true;
  };
  if (!rt) {
    RunStepOnArrival(on_state, wake, std::chrono::milliseconds(50), lockstep_step,
                     lockstep_supervise);
    log.info("lockstep steps run by an input's listener on arrival: {}", on_state.listener_runs());
  }
  common.health.finish(common.report, code, stamp, next_k);
  log.info("published {} tube samples, dropped {} messages", common.report.processed,
           common.drops.total());
  if (rt) {
    log.info(
        "estimates age at use: max {:.4f} s (limit --estimates-age {:.3f} s; balls grown by "
        "obstacles.speed_bound {} x the limit); {} states refused, largest refused age {:.4f} s",
        estimates_age_used, opt.estimates_age_s, speed_bound, estimates_refused,
        estimates_age_refused);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<TubeGeneratorOptions>(
      argc, argv, kTubeGeneratorNode, "Spatiotemporal tube generator of the STT stack (Fast DDS)",
      ServiceEndpoints{
          {kTubeTopic, kHealthTopic, kTubeCheckpointTopic},
          {kPlantStateTopic, kObstacleEstimatesTopic, kRunControlTopic, kTubeCheckpointTopic}},
      [](CLI::App& app, TubeGeneratorOptions& o) {
        AddStageOptions(app, o, "unused: the realtime tube generator computes on each state");
        app.add_option("--resume-after", o.resume_after_s,
                       "realtime: a first plant state later than this (s after the run's start "
                       "announced by run control) means a restart in a running run; the tube then "
                       "resumes from its checkpoint, else on the plant's configuration")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
        app.add_option("--tube-readers", o.tube_readers,
                       "readers of rt/stt/tube to wait for before the first tube: the controller "
                       "and the plant (1: a plant that ignores the tube; deploy/launch.sh passes 1 "
                       "with --plant none or CMD)")
            ->check(CLI::Range(1, 100))
            ->capture_default_str();
        app.add_option("--estimates-age", o.estimates_age_s,
                       "realtime: largest |t_state - t_estimates| in s of the obstacle estimates "
                       "a tube is made with (their balls grown by obstacles.speed_bound x this "
                       "limit); beyond: no tube (the controller brakes), a fault after "
                       "--stale-fault")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        AddCheckpointOptions(app, o.checkpoint);
      },
      Run);
}
