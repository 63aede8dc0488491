#include "stt/stages.hpp"

#include <stdexcept>

#include "stt/feasibility.hpp"
#include "stt/rt_stt.hpp"
#include "stt/tube_extrapolation.hpp"

namespace stt {

std::unique_ptr<TubeLaw> MakeTubeLaw(const Scenario& s) {
  if (s.method == Method::kRtStt) {
    if (!s.rt_stt) throw std::invalid_argument("rt_stt: required with method rt_stt");
    return std::make_unique<RtSttTubeGenerator>(s.tube, *s.rt_stt);
  }
  return std::make_unique<TubeGenerator>(s.tube);
}

std::unique_ptr<ControlLaw> MakeControlLaw(const Scenario& s) {
  if (s.method == Method::kRtStt) {
    if (!s.rt_stt) throw std::invalid_argument("rt_stt: required with method rt_stt");
    return std::make_unique<RtSttController>(s.controller, s.bounds.tau_max, *s.rt_stt);
  }
  return std::make_unique<InputConstrainedController>(s.controller, s.bounds.tau_max);
}

TrackerParameters TrackerParametersFromScenario(const Scenario& s) {
  TrackerParameters p;
  p.position_noise = s.obstacles.measurement_noise;
  // Obstacles move at constant velocity; a small process noise keeps the filter responsive to
  // the bounded accelerations a real obstacle may have.
  p.acceleration_noise = 0.01;
  p.sigma_inflation = 3.0;
  p.speed_bound = s.obstacles.speed_bound;
  // No merging in the tracker: the tube generator merges the sets acting on its centre, and a
  // global merge of every pair closer than 2 r_a cascades (see FindActingUnsafeSet).
  p.acting_radius = 0.0;
  return p;
}

TrackerStage::TrackerStage(const Scenario& scenario)
    : tracker_(scenario.dimension, TrackerParametersFromScenario(scenario)) {}

TrackerStage::Result TrackerStage::Step(const TrackerState& tracks,
                                        const std::vector<ObstacleMeasurement>& measurements,
                                        double t_s) const {
  Result out;
  out.tracks = tracker_.update(tracks, measurements);
  out.estimates = tracker_.estimates(out.tracks, t_s);
  return out;
}

TubeStage::TubeStage(const Scenario& scenario) : law_(MakeTubeLaw(scenario)) {}

TubeSample TubeStage::Evaluate(const TubeState& state, double t_s,
                               const TrackerOutput& estimates) const {
  TubeState at = state;
  at.t = t_s;
  TubeSample sample = law_->evaluate(at, estimates.estimates);
  sample.merges += estimates.merges;
  return sample;
}

ControllerStage::ControllerStage(const Scenario& scenario)
    : law_(MakeControlLaw(scenario)),
      brake_(scenario.controller, scenario.bounds.tau_max),
      r_lo_(GuaranteedTubeRadius(scenario.tube.r_max, scenario.tube.r_min, scenario.tube.nu)) {}

std::optional<ControlOutput> ControllerStage::StepOnHeldTube(const PlantState& state,
                                                             const TubeSample& held,
                                                             double t_state_s,
                                                             double max_age_s) const {
  const TubeAtTime at = ExtrapolateTube(held, t_state_s, max_age_s, TubeRadiusFloor(held));
  if (!at.fresh) return std::nullopt;
  return Step(state, at.sample);
}

ControlOutput ControllerStage::BrakeOutput(const Vec& v) const {
  const Eigen::Index n = v.size();
  ControlOutput out;
  out.tau = brake_.brake(v);
  out.flags = kControlStaleInput;
  out.v_r = out.e_v = out.rho_v = out.eps_v = Vec::Zero(n);
  return out;
}

}  // namespace stt
