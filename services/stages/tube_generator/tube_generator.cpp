#include "tube_generator.hpp"

#include <algorithm>

#include "stt/dds/topics.hpp"
#include "stt/tube_resume.hpp"

namespace stt::dds {
namespace {

namespace msg = stt_msgs::msg;

// Realtime: run control's RUN_STARTED reaches a restarted generator from the plant writer's
// transient-local history, which Fast DDS resends on the writer's heartbeat (3 s by default):
// measured 1.4 s after the match, later than the first states (another writer). Taking a state's
// time as the origin then restarts the tube at t = 0 instead of resuming the run. So while the
// run-control writer is matched and its start not yet heard, no state sets the origin (no tube:
// the controller brakes), for at most this long; then the first state's time, as for a plant
// without run control. A first start never waits: the plant writes RUN_STARTED to matched
// readers before its first state.
constexpr double kRunStartWaitS = 5.0;

}  // namespace

TubeGenerator::TubeGenerator(const stt::Scenario& scenario, const ServiceOptions& o,
                             const TubeGeneratorOptions& opt, spdlog::logger& logger)
    : ServiceStage(kTubeGeneratorNode, o, logger),
      scenario_(scenario),
      n_(scenario.dimension),
      opt_(opt),
      states_(participant, kPlantStateTopic,
              QosProfileName(kPlantStateTopic, rt, Endpoint::kReader),
              rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue, &wake,
              AcceptedByAdapter<msg::PlantState>(n_), &on_arrival),
      // Realtime steps on the state only (the estimates' mailbox is read with it); lockstep on
      // whichever input completes the pair of step k.
      estimates_(participant, kObstacleEstimatesTopic,
                 QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kReader),
                 rt ? EstReader::Mode::kMailbox : EstReader::Mode::kQueue, rt ? nullptr : &wake,
                 AcceptedByAdapter<msg::ObstacleEstimates>(n_), rt ? nullptr : &on_arrival),
      tubes_(participant, kTubeTopic, QosProfileName(kTubeTopic, rt, Endpoint::kWriter)),
      stage_(scenario),
      tube_state_(stage_.InitialState()),
      lockstep_(states_, estimates_, n_, common.drops, log) {}

void TubeGenerator::on_matched() {
  checkpoint_ = StartTubeCheckpoint(participant, rt, options.out, opt_.checkpoint,
                                    options.partition + "/" + scenario_.name, n_, restored_, log);
  started_ = std::chrono::steady_clock::now();
}

int TubeGenerator::lockstep_step() {
  int steps = 0;
  while (auto in = lockstep_.take_ready(next_k_)) {
    const double t_plant = in->first.value.t;
    const double t = time_base_.relative(t_plant);
    const stt::TubeSample sample = stage_.Evaluate(tube_state_, t, in->second.value.output);
    publish(sample, t_plant, next_k_, TimeToNs(t_plant));
    tube_state_.t = t;
    tube_state_ = stage_.Advance(tube_state_, sample, scenario_.sim.dt);
    ++next_k_;
    ++steps;
  }
  return steps;
}

const char* TubeGenerator::realtime_step(SteadyTime now) {
  const Latest<msg::PlantState>* state = states_.latest();
  const Latest<msg::ObstacleEstimates>* est = estimates_.latest();
  state_age_ = AgeOf(state, now, started_);
  est_age_ = AgeOf(est, now, started_);
  const bool plant_lost = states_.writer_lost(), tracker_lost = estimates_.writer_lost();
  if (!state_age_.fresh(options.stale) || plant_lost) {
    return plant_lost ? "plant state: writer liveliness lost" : "plant state stale or missing";
  }
  if (!est_age_.fresh(options.stale) || tracker_lost) {
    return tracker_lost ? "obstacle estimates: writer liveliness lost (tracker gone)"
                        : "obstacle estimates stale or missing (tracker silent)";
  }
  if (!origin_known(state->msg.t(), now)) return "";
  if (state->count != last_state_count_) {
    last_state_count_ = state->count;
    const auto s = FromMsg(state->msg, n_, common.drops);
    const auto e = FromMsg(est->msg, n_, common.drops);
    if (s && e) step(s->value, s->meta, e->value);
  }
  // The last state's verdict on the estimates' age holds until the next state.
  return estimates_too_old_ ? "obstacle estimates older than --estimates-age in the state's time"
                            : "";
}

void TubeGenerator::log_summary() const {
  log.info("published {} tube samples, dropped {} messages", processed_, common.drops.total());
  if (!rt) return;
  log.info(
      "estimates age at use: max {:.4f} s (limit --estimates-age {:.3f} s; balls grown by "
      "obstacles.speed_bound {} x the limit); {} states refused, largest refused age {:.4f} s",
      estimates_age_used_, opt_.estimates_age_s, scenario_.obstacles.speed_bound,
      estimates_refused_, estimates_age_refused_);
}

bool TubeGenerator::origin_known(double t_plant, SteadyTime now) {
  if (!time_base_.has_origin() && restored_.origin_s) {
    const double t_checkpoint = *restored_.origin_s + restored_.state->t;  // plant time
    if (t_plant >= t_checkpoint && t_plant - t_checkpoint <= opt_.checkpoint.max_age_s) {
      time_base_.announce_start(*restored_.origin_s);
      log.info(
          "run started at plant time {:.3f} s (from the checkpoint; run control's start "
          "not heard)",
          *restored_.origin_s);
    }
  }
  const bool pending = !time_base_.has_origin() && common.events.matched() > 0 &&
                       Seconds(now - started_) < kRunStartWaitS;
  if (pending && !origin_wait_logged_) {
    origin_wait_logged_ = true;
    log.info("a state before run control's start ({} run-control writer matched): waiting",
             common.events.matched());
  }
  return !pending;
}

void TubeGenerator::step(const stt::PlantState& s, const Meta& meta, const EstimateBatch& e) {
  const double t_plant = s.t;
  const double t = time_base_.relative(t_plant);
  // Estimates are predicted to the time of the measurements they came from; at the state's
  // time every obstacle may have moved speed_bound * |age| since: each ball is grown by
  // speed_bound * --estimates-age (constant per batch, stt::EstimatesAt).
  const stt::EstimatesAtTime at = stt::EstimatesAt(e.output, e.t, t_plant, opt_.estimates_age_s,
                                                   scenario_.obstacles.speed_bound);
  estimates_too_old_ = !at.fresh;
  if (estimates_too_old_) {
    ++estimates_refused_;
    estimates_age_refused_ = std::max(estimates_age_refused_, at.age_s);
    return;
  }
  if (!last_sample_ && t > opt_.resume_after_s) {
    // A restart in the middle of a run (its start announced by run control earlier than the
    // first state; t is the time since that start): the checkpoint advanced to the plant's
    // time, or (none, refused) the centre on the plant's configuration (e1 = 0). Once per run.
    const stt::TubeResume r = stt::ResumeTube(stage_, restored_.state, t, s.x, at.estimates,
                                              scenario_.sim.dt, opt_.checkpoint.max_age_s);
    tube_state_ = r.state;
    LogResume(log, r, restored_, t);
  } else if (last_sample_ && t > tube_state_.t) {
    tube_state_ = stage_.Advance(tube_state_, *last_sample_, t - tube_state_.t);
  }
  tube_state_.t = t;
  const stt::TubeSample sample = stage_.Evaluate(tube_state_, t, at.estimates);
  publish(sample, t_plant, meta.seq, meta.stamp_ns);
  // The checkpoint holds the tube law's time (since the run's start), as ResumeTube takes it,
  // stamped with the plant's time: the two give a restart the run's origin.
  if (checkpoint_) checkpoint_->offer(sample, meta.seq, TimeToNs(t_plant));
  last_sample_ = sample;
  estimates_age_used_ = std::max(estimates_age_used_, at.age_s);
}

void TubeGenerator::publish(stt::TubeSample sample, double t_plant, std::int64_t seq,
                            std::int64_t ns) {
  sample.t = t_plant;
  msg::Tube m = ToMsg(sample, Meta{ns, seq, kTubeGeneratorNode});
  if (!tubes_.write(m)) log.warn("tube for step {} not written", seq);
  ++processed_;
  stamp_ = ns;
}

}  // namespace stt::dds
