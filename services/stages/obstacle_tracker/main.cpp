// stt-obstacle-tracker: obstacle measurements -> stt::TrackerStage -> obstacle estimates.
// Lockstep: one estimate batch per measurement batch, carrying its step k. Realtime: the newest
// measurement batch. Both on its arrival, on the reader's listener thread
// (stt::dds::StepOnArrival; by the loop's thread only when it held the step).
#include <chrono>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

using TrackerOptions = StageOptions;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const TrackerOptions& opt,
        spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  using MeasReader = Reader<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType>;
  Participant participant(kObstacleTrackerNode, o.domain);
  InputSignal wake;          // wakes the loop when the listener could not step
  StepOnArrival on_arrival;  // the listener steps each new batch (set below)
  MeasReader measurements(participant, kObstacleMeasurementsTopic,
                          QosProfileName(kObstacleMeasurementsTopic, rt, Endpoint::kReader),
                          rt ? MeasReader::Mode::kMailbox : MeasReader::Mode::kQueue, &wake,
                          nullptr, &on_arrival);
  Writer<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType> estimates(
      participant, kObstacleEstimatesTopic,
      QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kObstacleTrackerNode, o);
  if (!common.join({{&measurements, 1}, {&estimates, 1}}, "measurements, estimates", log))
    return common.failed_start_code();

  const stt::TrackerStage stage(scenario);
  stt::TrackerState tracks;
  IdleWatchdog idle(opt.idle_timeout_s);
  std::uint64_t last_count = 0;
  std::int64_t stamp = 0, seq = 0;
  const auto started = std::chrono::steady_clock::now();  // no input has an age before its first
  StaleGuard guard({opt.stale_fault_s}, Seconds(started.time_since_epoch()));
  const auto supervise_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(o.stale / 2.0));

  // Step one batch and write its estimates with the batch's header.
  auto process = [&](const msg::ObstacleMeasurements& m) {
    const auto in = FromMsg(m, n, common.drops);
    if (!in) {
      log.warn("dropped a measurement batch: {}", common.drops.last_reason());
      return;
    }
    stt::TrackerStage::Result result = stage.Step(tracks, in->value.measurements, in->value.t);
    tracks = std::move(result.tracks);
    msg::ObstacleEstimates out = ToMsg(EstimateBatch{in->value.t, std::move(result.estimates)},
                                       Meta{in->meta.stamp_ns, in->meta.seq, kObstacleTrackerNode});
    if (!estimates.write(out)) log.warn("estimates for step {} not written", in->meta.seq);
    stamp = in->meta.stamp_ns;
    seq = in->meta.seq;
    ++common.report.processed;
    idle.fed();
  };

  auto report_health = [&] {
    common.report.state = !rt || guard.state() == StaleGuard::State::kFresh
                              ? HealthState::kRunning
                              : HealthState::kDegraded;
    common.report.dropped = common.drops.total();
    common.report.deadline_missed = measurements.deadline_missed();
    common.report.input_age = idle.idle_s();
    common.report.detail = "tracks " + std::to_string(tracks.tracks.size());
    common.health.update(common.report, stamp, seq);
  };

  int code = kExitOk;
  // Realtime: supervision and, for a new fresh batch, its estimates; run under on_arrival's lock
  // by the listener on arrival or by the loop (a wake-up, every supervise_period).
  auto realtime_step = [&]() -> bool {
    const auto now = std::chrono::steady_clock::now();
    const Latest<msg::ObstacleMeasurements>* latest = measurements.latest();
    // Fresh: a batch that arrived within --stale from a live writer; without one no estimates
    // are published (the tube generator, then the controller, hold their safe behaviour);
    // continuously for --stale-fault is a fault.
    const InputAge age = AgeOf(latest, now, started);
    const bool fresh = age.fresh(o.stale) && !measurements.writer_lost();
    const double now_s = Seconds(now.time_since_epoch());
    const StaleGuard::Update g = guard.update(now_s, fresh);
    if (g.changed && g.state == StaleGuard::State::kStale) {
      log.warn("stale input (measurements age {}, limit {:.3f} s): no estimates", age.text(),
               o.stale);
    }
    if (g.state == StaleGuard::State::kFault) {
      log.error("fault: measurements stale for {:.1f} s (> --stale-fault {:.1f} s)",
                guard.stale_for_s(now_s), opt.stale_fault_s);
      code = kExitFault;
      return false;  // the loop ends the run
    }
    if (g.state == StaleGuard::State::kStale) ++common.report.stale;
    if (fresh && latest->count != last_count) {
      last_count = latest->count;
      process(latest->msg);
    }
    report_health();
    return true;
  };
  if (rt) {
    RunStepOnArrival(on_arrival, wake, supervise_period, realtime_step,
                     [&] { return !TakeRunEnded(common.events, common.drops, log); });
  }
  // Lockstep: every batch in order, run under on_arrival's lock by the listener on arrival or by
  // the loop.
  msg::ObstacleMeasurements queued;  // lockstep: the batch taken from the queue
  auto lockstep_step = [&]() -> bool {
    while (measurements.take(queued)) process(queued);
    return true;
  };
  // Lockstep supervision, by the loop (a wake-up, every 50 ms) under the same lock before the
  // step: the run's end, the idle watchdog, a lost writer, the health report. False ends the loop.
  auto lockstep_supervise = [&]() -> bool {
    if (TakeRunEnded(common.events, common.drops, log)) return false;
    lockstep_step();  // what arrived while the loop held the step
    if (idle.expired()) {
      log.error("fault: no measurements for {:.1f} s (stt-world, the obstacle source, gone?)",
                idle.idle_s());
      code = kExitFault;
      return false;
    }
    if (measurements.writer_lost()) {
      if (TakeRunEnded(common.events, common.drops, log)) return false;  // the run ended
      log.error(
          "fault: the measurements' writer lost its liveliness (stt-world, the obstacle source, "
          "gone)");
      code = kExitFault;
      return false;
    }
    report_health();
    return true;
  };
  if (!rt) {
    RunStepOnArrival(on_arrival, wake, std::chrono::milliseconds(50), lockstep_step,
                     lockstep_supervise);
  }
  common.health.finish(common.report, code, stamp, seq);
  log.info("processed {} batches, dropped {}", common.report.processed, common.drops.total());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<TrackerOptions>(
      argc, argv, kObstacleTrackerNode, "Obstacle tracker of the STT stack (Fast DDS)",
      ServiceEndpoints{{kObstacleEstimatesTopic, kHealthTopic},
                       {kObstacleMeasurementsTopic, kRunControlTopic}},
      [](CLI::App& app, TrackerOptions& o) {
        AddStageOptions(app, o, "unused: the realtime tracker computes on each measurement batch");
      },
      Run);
}
