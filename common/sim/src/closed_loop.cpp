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

RunSummary RunClosedLoop(const Scenario& scenario, RunRecorder& recorder,
                         const ClosedLoopCallbacks& callbacks) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = scenario.sim.dt;
  const std::int64_t progress_every = std::max<std::int64_t>(1, recorder.last_step() / 100);

  const TrackerStage tracker(scenario);
  const TubeStage tube(scenario);
  const ControllerStage controller(scenario);
  const std::unique_ptr<plant::Plant> plant = plant::MakePlant(scenario.plant, scenario.dimension);
  const std::vector<Obstacle> initial = InitialObstacles(scenario);

  TrackerState tracks;
  TubeState tube_state = tube.InitialState();
  for (std::int64_t k = 0;; ++k) {
    const double t = StepTime(k, dt);
    const std::vector<Obstacle> truth = TrueObstaclesAt(initial, t);
    TrackerStage::Result tracked =
        tracker.Step(tracks,
                     MeasureObstacles(truth, t, k, scenario.obstacles.measurement_noise,
                                      scenario.obstacles.measurement_seed),
                     t);
    tracks = std::move(tracked.tracks);
    const TubeSample sample = tube.Evaluate(tube_state, t, tracked.estimates);
    PlantState state = plant->state();
    state.t = t;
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
    tube_state = tube.Advance(tube_state, sample, dt);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return recorder.Finish(wall);
}

}  // namespace stt
