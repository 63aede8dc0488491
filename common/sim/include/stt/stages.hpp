// The stack's three computing stages as pure steps: what the obstacle tracker, the tube generator
// and the controller compute for one input. RunClosedLoop chains them in-process in the lockstep
// order, the DDS services call the same steps, so both produce the same numbers by construction.
// No middleware, no plant, no I/O: links the core and the scenario only (never Bullet).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "stt/controller.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/scenario.hpp"
#include "stt/tube.hpp"

namespace stt {

// The configured tube law and control law (the paper's or the RT-STT baseline's). Throw
// std::invalid_argument when the scenario asks for the baseline without its rt_stt block.
std::unique_ptr<TubeLaw> MakeTubeLaw(const Scenario& scenario);
std::unique_ptr<ControlLaw> MakeControlLaw(const Scenario& scenario);
// The obstacle tracker's parameters for a scenario's obstacles.
TrackerParameters TrackerParametersFromScenario(const Scenario& scenario);

// Obstacle measurements of one instant -> tracks and the estimates predicted to that instant.
class TrackerStage {
 public:
  explicit TrackerStage(const Scenario& scenario);
  struct Result {
    TrackerState tracks;
    TrackerOutput estimates;
  };
  Result Step(const TrackerState& tracks, const std::vector<ObstacleMeasurement>& measurements,
              double t_s) const;

 private:
  ObstacleTracker tracker_;
};

// Tube state + obstacle estimates -> tube sample at time t (with the tracker's merges added).
class TubeStage {
 public:
  explicit TubeStage(const Scenario& scenario);
  TubeState InitialState() const { return law_->initial_state(); }
  // Gamma(t_s) for the centre in `state` (its time is taken as t_s).
  TubeSample Evaluate(const TubeState& state, double t_s, const TrackerOutput& estimates) const;
  // Explicit Euler step of the centre by dt_s with the rate of `sample`.
  TubeState Advance(const TubeState& state, const TubeSample& sample, double dt_s) const {
    return law_->advance(state, sample, dt_s);
  }

 private:
  std::unique_ptr<TubeLaw> law_;
};

// Plant state + tube sample -> command.
class ControllerStage {
 public:
  explicit ControllerStage(const Scenario& scenario);
  ControlOutput Step(const PlantState& state, const TubeSample& tube) const {
    return law_->compute(state, tube);
  }
  // The command for `state` from `held`, a tube sample of another instant (realtime: the newest
  // tube when the state arrives): the sample extrapolated to `t_state_s`, the state's time on
  // the sample's clock (ExtrapolateTube within `max_age_s`, the radius kept >= TubeRadiusFloor),
  // then Step. nullopt when the sample is not usable at that time (older than max_age_s, or not
  // finite): the caller commands BrakeOutput.
  std::optional<ControlOutput> StepOnHeldTube(const PlantState& state, const TubeSample& held,
                                              double t_state_s, double max_age_s) const;
  // The radius floor of that extrapolation: the guaranteed radius r_lo (Theorem 1 (iii)) when
  // the sample is at or above it, otherwise half the sample's own radius (> 0 for a sample of
  // positive radius), so that the floor never raises the radius above what the sample holds.
  double TubeRadiusFloor(const TubeSample& held) const {
    return r_lo_ > 0.0 && held.radius >= r_lo_ ? r_lo_ : 0.5 * held.radius;
  }
  // The bounded brake InputConstrainedController::brake(v) (|tau_i| <= tau_max_i whatever the
  // method) that replaces a command computed from stale or missing inputs.
  Vec BrakeTau(const Vec& v) const { return brake_.brake(v); }
  // A whole command of the brake alone: zero diagnostics, kControlStaleInput.
  ControlOutput BrakeOutput(const Vec& v) const;

 private:
  std::unique_ptr<ControlLaw> law_;
  InputConstrainedController brake_;
  double r_lo_;  // GuaranteedTubeRadius of the scenario's tube
};

}  // namespace stt
