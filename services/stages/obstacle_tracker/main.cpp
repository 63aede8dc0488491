// stt-obstacle-tracker: obstacle measurements -> stt::TrackerStage -> obstacle estimates.
// Lockstep: one estimate batch per measurement batch, carrying its step k. Realtime: the newest
// measurement batch, when it arrived within --stale from a live writer; without one no estimates
// are published (the tube generator, then the controller, hold their safe behaviour), and
// continuously for --stale-fault is a fault. Both on its arrival, on the reader's listener thread
// (stt::dds::StepOnArrival; by the loop's thread only when it held the step). The loop and its
// supervision are the stages' (stt::dds::RunStage).
#include <chrono>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

class Tracker final : public ServiceStage {
  using MeasReader = Reader<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType>;

 public:
  Tracker(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& logger)
      : ServiceStage(kObstacleTrackerNode, o, logger),
        n_(scenario.dimension),
        measurements_(participant, kObstacleMeasurementsTopic,
                      QosProfileName(kObstacleMeasurementsTopic, rt, Endpoint::kReader),
                      rt ? MeasReader::Mode::kMailbox : MeasReader::Mode::kQueue, &wake, nullptr,
                      &on_arrival),
        estimates_(participant, kObstacleEstimatesTopic,
                   QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kWriter)),
        stage_(scenario) {}

  std::vector<MatchRequirement> endpoints() const override {
    return {{&measurements_, 1}, {&estimates_, 1}};
  }
  const char* endpoints_text() const override { return "measurements, estimates"; }
  void on_matched() override { started_ = std::chrono::steady_clock::now(); }

  // Lockstep: every batch in order.
  int lockstep_step() override {
    int steps = 0;
    while (measurements_.take(queued_)) steps += process(queued_);
    return steps;
  }
  // Realtime: the newest batch, if it is new and fresh.
  const char* realtime_step(SteadyTime now) override {
    const Latest<msg::ObstacleMeasurements>* latest = measurements_.latest();
    age_ = AgeOf(latest, now, started_);
    if (measurements_.writer_lost()) return "measurements: writer liveliness lost";
    if (!age_.fresh(options.stale)) return "measurements stale or missing";
    if (latest->count != last_count_) {
      last_count_ = latest->count;
      process(latest->msg);
    }
    return "";
  }
  const char* lost_writer() override {
    return measurements_.writer_lost() ? "the measurements' writer (stt-world, the obstacle source)"
                                       : nullptr;
  }
  void fill_health(HealthReport& report) const override {
    report.processed = processed_;
    report.dropped = common.drops.total() + measurements_.rejected();
    report.deadline_missed = measurements_.deadline_missed();
    if (report.state == HealthState::kRunning) {
      report.detail = "tracks " + std::to_string(tracks_.tracks.size());
    }
  }
  double input_age_s() const override { return age_.health_s(); }
  std::string input_ages() const override { return "measurements age " + age_.text(); }
  OutputStamp last_output() const override { return last_; }
  Texts texts() const override {
    return {"stt-world, the obstacle source,", "no estimates", "inputs fresh: estimates published"};
  }
  void log_summary() const override {
    log.info("processed {} batches, dropped {}", processed_, common.drops.total());
  }

 private:
  // Step one batch and write its estimates with the batch's header.
  int process(const msg::ObstacleMeasurements& m) {
    const auto in = FromMsg(m, n_, common.drops);
    if (!in) {
      log.warn("dropped a measurement batch: {}", common.drops.last_reason());
      return 0;
    }
    stt::TrackerStage::Result result = stage_.Step(tracks_, in->value.measurements, in->value.t);
    tracks_ = std::move(result.tracks);
    msg::ObstacleEstimates out = ToMsg(EstimateBatch{in->value.t, std::move(result.estimates)},
                                       Meta{in->meta.stamp_ns, in->meta.seq, kObstacleTrackerNode});
    if (!estimates_.write(out)) log.warn("estimates for step {} not written", in->meta.seq);
    last_ = {in->meta.stamp_ns, in->meta.seq};
    ++processed_;
    return 1;
  }

  const int n_;
  MeasReader measurements_;
  Writer<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType> estimates_;
  const stt::TrackerStage stage_;
  stt::TrackerState tracks_;
  SteadyTime started_ = std::chrono::steady_clock::now();
  InputAge age_;  // realtime: the measurements' at the last pass
  std::uint64_t last_count_ = 0;
  std::uint64_t processed_ = 0;
  OutputStamp last_;
  msg::ObstacleMeasurements queued_;  // lockstep: the batch taken from the queue
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const StageOptions& opt,
        spdlog::logger& log) {
  Tracker tracker(scenario, o, log);
  return RunStage(tracker, opt);
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<StageOptions>(argc, argv, kObstacleTrackerNode,
                                  "Obstacle tracker of the STT stack (Fast DDS)",
                                  ServiceEndpoints{{kObstacleEstimatesTopic, kHealthTopic},
                                                   {kObstacleMeasurementsTopic, kRunControlTopic}},
                                  AddStageOptions, Run);
}
