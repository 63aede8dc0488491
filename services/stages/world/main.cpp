// stt-world: the obstacle source of a simulated setup (docs/BRIDGE.md): the scenario's true moving
// obstacles and their noisy measurements (stt/world.hpp, the same numbers as stt-sim), published
// on rt/stt/obstacle_measurements on the plant's clock. A robot setup replaces it by motion
// capture or perception on the same topic.
// Lockstep: one batch per plant state, with the state's seq and stamp (the lockstep join of the
// stack includes this step: the tracker, hence the tube of step k, waits for it). Realtime: one
// batch for each new plant state. Both event-driven, on the state's arrival, made on the state
// reader's listener thread (stt::dds::StepOnArrival; the loop's thread only when it held the step);
// a state its adapter refuses never reaches the mailbox, so a writer of garbage on
// rt/stt/plant_state neither displaces the plant's newest state nor runs a step.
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

using WorldOptions = StageOptions;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const WorldOptions& opt,
        spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  Participant participant(kWorldNode, o.domain);
  InputSignal wake;        // wakes the loop when the listener could not step
  StepOnArrival on_state;  // the state listener measures on arrival (set below)
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader),
                     rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue, &wake,
                     AcceptedByAdapter<msg::PlantState>(n), &on_state);
  Writer<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType> measurements(
      participant, kObstacleMeasurementsTopic,
      QosProfileName(kObstacleMeasurementsTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kWorldNode, o);
  if (!common.join({{&states, 1}, {&measurements, 1}}, "plant state, measurements (tracker)", log))
    return common.failed_start_code();

  const std::vector<stt::Obstacle> initial = stt::InitialObstacles(scenario);
  const double sigma = scenario.obstacles.measurement_noise;
  const std::uint64_t seed = scenario.obstacles.measurement_seed;
  stt::RunTimeBase time_base;
  IdleWatchdog idle(opt.idle_timeout_s);
  std::uint64_t last_count = 0;
  std::int64_t stamp = 0, seq = 0;
  // Without states the loop still wakes this often to see the run's end and a stop request.
  constexpr auto kIdleWake = std::chrono::milliseconds(50);

  // Step: the true obstacles at the state's run time, measured; write with the state's header.
  auto process = [&](const msg::PlantState& m) {
    const auto in = FromMsg(m, n, common.drops);
    if (!in) {
      log.warn("dropped a plant state: {}", common.drops.last_reason());
      return;
    }
    const double t_plant = in->value.t;
    const double t = time_base.relative(t_plant);
    const std::vector<stt::Obstacle> truth = stt::TrueObstaclesAt(initial, t);
    std::vector<stt::ObstacleMeasurement> batch =
        stt::MeasureObstacles(truth, t, in->meta.seq, sigma, seed);
    for (stt::ObstacleMeasurement& z : batch) z.t = t_plant;
    msg::ObstacleMeasurements out = ToMsg(MeasurementBatch{t_plant, std::move(batch)},
                                          Meta{in->meta.stamp_ns, in->meta.seq, kWorldNode});
    if (!measurements.write(out)) log.warn("measurements for step {} not written", in->meta.seq);
    stamp = in->meta.stamp_ns;
    seq = in->meta.seq;
    ++common.report.processed;
    idle.fed();
  };

  auto report_health = [&] {
    common.report.state = HealthState::kRunning;
    common.report.dropped = common.drops.total();
    common.report.deadline_missed = states.deadline_missed();
    common.report.input_age = idle.idle_s();
    common.health.update(common.report, stamp, seq);
  };
  // Realtime: the newest state's batch, if it is new; run under on_state's lock by the state
  // listener on arrival or by the loop (a wake-up, every kIdleWake).
  auto realtime_step = [&]() -> bool {
    const Latest<msg::PlantState>* latest = states.latest();
    if (latest && latest->count != last_count) {
      last_count = latest->count;
      process(latest->msg);
    }
    report_health();
    return true;
  };

  int code = kExitOk;
  if (rt) {
    RunStepOnArrival(on_state, wake, kIdleWake, realtime_step,
                     [&] { return !TakeRunEnded(common.events, common.drops, log, &time_base); });
  }
  // Lockstep: every state in order, run under on_state's lock by the listener on arrival or by
  // the loop.
  msg::PlantState queued;  // lockstep: the state taken from the queue
  auto lockstep_step = [&]() -> bool {
    while (states.take(queued)) process(queued);
    return true;
  };
  // Lockstep supervision, by the loop (a wake-up, every kIdleWake) under the same lock before the
  // step: the run's end, the idle watchdog, the health report. False ends the loop.
  auto lockstep_supervise = [&]() -> bool {
    if (TakeRunEnded(common.events, common.drops, log, &time_base)) return false;
    lockstep_step();  // what arrived while the loop held the step
    if (idle.expired()) {
      log.error("fault: no plant state for {:.1f} s (plant gone?)", idle.idle_s());
      code = kExitFault;
      return false;
    }
    report_health();
    return true;
  };
  if (!rt) RunStepOnArrival(on_state, wake, kIdleWake, lockstep_step, lockstep_supervise);
  common.health.finish(common.report, code, stamp, seq);
  log.info("published {} measurement batches, dropped {}", common.report.processed,
           common.drops.total());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<WorldOptions>(
      argc, argv, kWorldNode,
      "Obstacle source of the STT stack (Fast DDS): the scenario's moving obstacles, measured",
      ServiceEndpoints{{kObstacleMeasurementsTopic, kHealthTopic},
                       {kPlantStateTopic, kRunControlTopic}},
      [](CLI::App& app, WorldOptions& o) {
        AddStageOptions(app, o,
                        "unused: the realtime world measures on each plant state's arrival");
      },
      Run);
}
