// stt-world: the obstacle source of a simulated setup (docs/BRIDGE.md): the scenario's true moving
// obstacles and their noisy measurements (stt/world.hpp, the same numbers as stt-sim), published
// on rt/stt/obstacle_measurements on the plant's clock. A robot setup replaces it by motion
// capture or perception on the same topic.
// Lockstep: one batch per plant state, with the state's seq and stamp (the lockstep join of the
// stack includes this step: the tracker, hence the tube of step k, waits for it). Realtime: one
// batch for each new plant state. Both event-driven, on the state's arrival, made on the state
// reader's listener thread (stt::dds::StepOnArrival; the loop's thread only when it held the step);
// a state its adapter refuses never reaches the mailbox, so a writer of garbage on
// rt/stt/plant_state neither displaces the plant's newest state nor runs a step. The loop and its
// supervision are the stages' (stt::dds::RunStage).
// The obstacles move from the run's time origin (stt::RunTimeBase: any epoch of the plant's
// clock); the noise of a batch is keyed by its seq, as stt-sim keys it by the step k.
#include <chrono>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/world.hpp"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

class World final : public ServiceStage {
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;

 public:
  World(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& logger)
      : ServiceStage(kWorldNode, o, logger),
        n_(scenario.dimension),
        states_(participant, kPlantStateTopic,
                QosProfileName(kPlantStateTopic, rt, Endpoint::kReader),
                rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue, &wake,
                AcceptedByAdapter<msg::PlantState>(n_), &on_arrival),
        measurements_(participant, kObstacleMeasurementsTopic,
                      QosProfileName(kObstacleMeasurementsTopic, rt, Endpoint::kWriter)),
        initial_(stt::InitialObstacles(scenario)),
        sigma_(scenario.obstacles.measurement_noise),
        seed_(scenario.obstacles.measurement_seed) {}

  std::vector<MatchRequirement> endpoints() const override {
    return {{&states_, 1}, {&measurements_, 1}};
  }
  const char* endpoints_text() const override { return "plant state, measurements (tracker)"; }
  void on_matched() override { started_ = std::chrono::steady_clock::now(); }
  stt::RunTimeBase* time_base() override { return &time_base_; }

  // Lockstep: every state in order.
  int lockstep_step() override {
    int steps = 0;
    while (states_.take(queued_)) steps += process(queued_);
    return steps;
  }
  // Realtime: the newest state's batch, if it is new, whatever the supervision says (a state
  // that arrived is measured even while its writer's liveliness is reported lost: the world
  // has no safe behaviour to hold, and a batch withheld would starve the tracker).
  const char* realtime_step(SteadyTime now) override {
    const Latest<msg::PlantState>* latest = states_.latest();
    if (latest && latest->count != last_count_) {
      last_count_ = latest->count;
      process(latest->msg);
    }
    age_ = AgeOf(latest, now, started_);
    if (states_.writer_lost()) return "plant state: writer liveliness lost";
    return age_.fresh(options.stale) ? "" : "plant state stale or missing";
  }
  const char* lost_writer() override {
    return states_.writer_lost() ? "the plant state's writer" : nullptr;
  }
  void fill_health(HealthReport& report) const override {
    report.processed = processed_;
    report.dropped = common.drops.total() + states_.rejected();
    report.deadline_missed = states_.deadline_missed();
  }
  double input_age_s() const override { return age_.health_s(); }
  std::string input_ages() const override { return "state age " + age_.text(); }
  OutputStamp last_output() const override { return last_; }
  Texts texts() const override {
    return {"the plant", "measuring each state that arrives", "inputs fresh"};
  }
  void log_summary() const override {
    log.info("published {} measurement batches, dropped {}", processed_, common.drops.total());
  }

 private:
  // Step: the true obstacles at the state's run time, measured; write with the state's header.
  int process(const msg::PlantState& m) {
    const auto in = FromMsg(m, n_, common.drops);
    if (!in) {
      log.warn("dropped a plant state: {}", common.drops.last_reason());
      return 0;
    }
    const double t_plant = in->value.t;
    const double t = time_base_.relative(t_plant);
    const std::vector<stt::Obstacle> truth = stt::TrueObstaclesAt(initial_, t);
    std::vector<stt::ObstacleMeasurement> batch =
        stt::MeasureObstacles(truth, t, in->meta.seq, sigma_, seed_);
    for (stt::ObstacleMeasurement& z : batch) z.t = t_plant;
    msg::ObstacleMeasurements out = ToMsg(MeasurementBatch{t_plant, std::move(batch)},
                                          Meta{in->meta.stamp_ns, in->meta.seq, kWorldNode});
    if (!measurements_.write(out)) log.warn("measurements for step {} not written", in->meta.seq);
    last_ = {in->meta.stamp_ns, in->meta.seq};
    ++processed_;
    return 1;
  }

  const int n_;
  StateReader states_;
  Writer<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType> measurements_;
  const std::vector<stt::Obstacle> initial_;
  const double sigma_;
  const std::uint64_t seed_;
  stt::RunTimeBase time_base_;
  SteadyTime started_ = std::chrono::steady_clock::now();
  InputAge age_;  // realtime: the state's at the last pass
  std::uint64_t last_count_ = 0;
  std::uint64_t processed_ = 0;
  OutputStamp last_;
  msg::PlantState queued_;  // lockstep: the state taken from the queue
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const StageOptions& opt,
        spdlog::logger& log) {
  World world(scenario, o, log);
  return RunStage(world, opt);
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<StageOptions>(
      argc, argv, kWorldNode,
      "Obstacle source of the STT stack (Fast DDS): the scenario's moving obstacles, measured",
      ServiceEndpoints{{kObstacleMeasurementsTopic, kHealthTopic},
                       {kPlantStateTopic, kRunControlTopic}},
      AddStageOptions, Run);
}
