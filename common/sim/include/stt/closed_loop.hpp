// The in-process closed loop (what stt-sim runs): the stack's stages (stt/stages.hpp) and the
// simulated plant, wired directly in the lockstep order of the distributed stack
// (docs/ARCHITECTURE.md): measure -> track -> tube -> control -> record -> step the plant.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "stt/feasibility.hpp"
#include "stt/plant/plant.hpp"
#include "stt/run.hpp"
#include "stt/scenario.hpp"
#include "stt/stages.hpp"
#include "stt/step_clock.hpp"
#include "stt/world.hpp"

namespace stt {

// The record of step k: state, tube and command, with the clearance and Bullet's contact test
// against the true obstacles of that instant (the plant simulator builds its records here too).
StepRecord MakeStepRecord(std::int64_t k, const PlantState& state, const TubeSample& tube,
                          const ControlOutput& control, const std::vector<Obstacle>& truth,
                          const plant::Plant& plant);

// The stages upstream of the controller, in the lockstep order of one step: the true obstacles
// at t_k, measured (the scenario's noise and seed), tracked, and the tube evaluated at t_k. The
// tracks and the tube's state are this chain's; RunClosedLoop and stt-design's tube-only runs
// (RunTube) both step it.
class TubeChain {
 public:
  explicit TubeChain(const Scenario& scenario);
  struct Step {
    double t = 0.0;               // s, StepTime(k, dt)
    std::vector<Obstacle> truth;  // the true obstacles at t
    TubeSample tube;              // Gamma(t)
  };
  // Step k at step size dt_s (the tracks move on to t_k).
  Step evaluate(std::int64_t k, double dt_s);
  // After step k: the tube's centre advanced by dt_s with the rate of `sample`.
  void advance(const TubeSample& sample, double dt_s);

 private:
  const Scenario& scenario_;
  TrackerStage tracker_;
  TubeStage tube_;
  std::vector<Obstacle> initial_;
  TrackerState tracks_;
  TubeState tube_state_;
};

struct ClosedLoopCallbacks {
  // Called for every step after it was recorded. May be empty.
  std::function<void(const StepRecord&, const std::vector<Obstacle>& truth)> on_step;
  // Called about every 1 % of the duration with the fraction done. May be empty.
  std::function<void(double fraction, const StepRecord&)> on_progress;
};

// Runs the scenario to its end (duration or settled), recording every step in `recorder`, and
// returns recorder.Finish(). Throws std::invalid_argument on an unusable scenario; does not
// check feasibility (the caller decides).
RunSummary RunClosedLoop(const Scenario& scenario, RunRecorder& recorder,
                         const ClosedLoopCallbacks& callbacks = {});

}  // namespace stt
