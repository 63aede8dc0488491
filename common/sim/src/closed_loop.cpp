#include "stt/closed_loop.hpp"

#include <chrono>
#include <memory>

namespace stt {

StepRecord MakeStepRecord(std::int64_t k, const PlantState& state, const TubeSample& tube,
                          const ControlOutput& control, const std::vector<Obstacle>& truth,
                          const plant::Plant& plant) {
  StepRecord record;
  record.k = k;
  record.state = state;
  record.tube = tube;
  record.control = control;
  record.clearance = Clearance(state.x, truth);
  std::vector<Ball> balls;
  balls.reserve(truth.size());
  for (const Obstacle& o : truth) balls.push_back(Ball{o.center, o.radius});
  record.contact = plant.in_contact(balls);
  return record;
}

TubeChain::TubeChain(const Scenario& scenario)
    : scenario_(scenario),
      tracker_(scenario),
      tube_(scenario),
      initial_(InitialObstacles(scenario)),
      tube_state_(tube_.InitialState()) {}

TubeChain::Step TubeChain::evaluate(std::int64_t k, double dt_s) {
  Step out;
  out.t = StepTime(k, dt_s);
  out.truth = TrueObstaclesAt(initial_, out.t);
  TrackerStage::Result tracked =
      tracker_.Step(tracks_,
                    MeasureObstacles(out.truth, out.t, k, scenario_.obstacles.measurement_noise,
                                     scenario_.obstacles.measurement_seed),
                    out.t);
  tracks_ = std::move(tracked.tracks);
  out.tube = tube_.Evaluate(tube_state_, out.t, tracked.estimates);
  return out;
}

void TubeChain::advance(const TubeSample& sample, double dt_s) {
  tube_state_ = tube_.Advance(tube_state_, sample, dt_s);
}

RunSummary RunClosedLoop(const Scenario& scenario, RunRecorder& recorder,
                         const ClosedLoopCallbacks& callbacks) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = scenario.sim.dt;
  const std::int64_t progress_every = std::max<std::int64_t>(1, recorder.last_step() / 100);

  TubeChain chain(scenario);
  const ControllerStage controller(scenario);
  const std::unique_ptr<plant::Plant> plant = plant::MakePlant(scenario.plant, scenario.dimension);

  for (std::int64_t k = 0;; ++k) {
    const TubeChain::Step step = chain.evaluate(k, dt);
    const std::vector<Obstacle>& truth = step.truth;
    const TubeSample& sample = step.tube;
    PlantState state = plant->state();
    state.t = step.t;
    const ControlOutput control = controller.Step(state, sample);
    const StepRecord record = MakeStepRecord(k, state, sample, control, truth, *plant);

    const bool done = recorder.Record(record, truth);
    if (callbacks.on_step) callbacks.on_step(record, truth);
    if (callbacks.on_progress && k % progress_every == 0) {
      callbacks.on_progress(static_cast<double>(k) / static_cast<double>(std::max<std::int64_t>(
                                                         1, recorder.last_step())),
                            record);
    }
    if (done) break;

    plant->step(control.tau, dt);
    chain.advance(sample, dt);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return recorder.Finish(wall);
}

}  // namespace stt
