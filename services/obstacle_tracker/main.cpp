// stt-obstacle-tracker: obstacle measurements -> stt::ObstacleTracker -> obstacle estimates.
// Lockstep: one estimate batch per measurement batch, carrying its step k. Realtime: the newest
// measurement batch is processed as soon as it arrives (polled at --rate-hz).
#include <chrono>
#include <thread>

#include "stt/closed_loop.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/SimEventsPubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

double g_rate_hz = 1000.0;
double g_idle_timeout = 60.0;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  Participant participant(kObstacleTrackerNode, o.domain);
  using MeasReader = Reader<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType>;
  MeasReader measurements(participant, kObstacleMeasurementsTopic,
                          QosProfileName(kObstacleMeasurementsTopic, rt, Endpoint::kReader),
                          rt ? MeasReader::Mode::kMailbox : MeasReader::Mode::kQueue);
  Writer<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType> estimates(
      participant, kObstacleEstimatesTopic,
      QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kWriter));
  SimEventReader events(participant, kSimEventsTopic,
                        QosProfileName(kSimEventsTopic, rt, Endpoint::kReader),
                        SimEventReader::Mode::kQueue);
  HealthPublisher health(participant, kObstacleTrackerNode, o.health_period);
  DropCounter drops;
  HealthReport report;

  health.update(report, 0, 0, true);
  const std::string unmatched = WaitForMatches({{&measurements, 1}, {&estimates, 1}, {&events, 1}},
                                               o.match_timeout, StopFlag());
  if (!unmatched.empty()) {
    log.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kObstacleTrackerNode, o.out, "matched");
  log.info("matched: measurements, estimates, sim events");

  const stt::ObstacleTracker tracker(n, stt::TrackerParametersFromScenario(scenario));
  stt::TrackerState tracks;
  std::uint64_t last_count = 0;
  auto last_input = std::chrono::steady_clock::now();
  bool started = false;
  std::int64_t stamp = 0, seq = 0;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / g_rate_hz));
  auto next_tick = std::chrono::steady_clock::now();

  auto process = [&](const msg::ObstacleMeasurements& m) {
    auto in = FromMsg(m, n, drops);
    if (!in) {
      log.warn("dropped a measurement batch: {}", drops.last_reason());
      return;
    }
    tracks = tracker.update(tracks, in->value.measurements);
    EstimateBatch batch{in->value.t, tracker.estimates(tracks, in->value.t)};
    msg::ObstacleEstimates out =
        ToMsg(batch, Meta{in->meta.stamp_ns, in->meta.seq, kObstacleTrackerNode});
    if (!estimates.write(out)) log.warn("estimates for step {} not written", in->meta.seq);
    stamp = in->meta.stamp_ns;
    seq = in->meta.seq;
    ++report.processed;
    started = true;
    last_input = std::chrono::steady_clock::now();
  };

  int code = kExitOk;
  while (!StopRequested()) {
    // Read: end-of-run events first.
    if (TakeRunEnded(events, drops, log)) break;
    // Update + publish.
    if (rt) {
      std::this_thread::sleep_until(next_tick);
      next_tick += period;
      if (auto latest = measurements.latest(); latest && latest->count != last_count) {
        last_count = latest->count;
        process(latest->msg);
      }
    } else if (measurements.wait(0.05)) {
      msg::ObstacleMeasurements m;
      while (measurements.take(m)) process(m);
    }
    const double idle =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_input).count();
    if (!rt && started && idle > g_idle_timeout) {
      log.error("fault: no measurements for {:.1f} s (plant simulator gone?)", idle);
      report.state = HealthState::kFault;
      code = kExitFault;
      break;
    }
    report.state = HealthState::kRunning;
    report.dropped = drops.total();
    report.deadline_missed = measurements.deadline_missed();
    report.input_age = idle;
    report.detail = "tracks " + std::to_string(tracks.tracks.size());
    health.update(report, stamp, seq);
  }
  report.state = code == kExitOk ? HealthState::kStopping : HealthState::kFault;
  health.update(report, stamp, seq, true);
  log.info("processed {} batches, dropped {}", report.processed, drops.total());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService(
      argc, argv, kObstacleTrackerNode, "Obstacle tracker of the STT stack (Fast DDS)",
      ServiceEndpoints{{kObstacleEstimatesTopic, kHealthTopic},
                       {kObstacleMeasurementsTopic, kSimEventsTopic}},
      [](CLI::App& app) {
        app.add_option("--rate-hz", g_rate_hz, "realtime: polling rate of the measurements")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--idle-timeout", g_idle_timeout,
                       "lockstep: s without measurements after the start before giving up")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      Run);
}
