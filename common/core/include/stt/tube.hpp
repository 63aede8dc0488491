// The spatiotemporal tube Gamma(t) = B(c(t), r(t)): centre dynamics (eqn:cen_dyn, eqn:gamma),
// radius (eqn:rad_sol) and their rates.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "stt/types.hpp"

namespace stt {

struct TubeParameters {
  Vec start;                   // s = c(0), centre of the initial set's ball (configuration units)
  Vec target;                  // eta, centre of the target ball
  double target_radius = 0.0;  // radius of T, only used for the "reached" flag
  double k1 = 0.0;             // goal gain (units/s)
  double k2 = 0.0;             // radial avoidance gain, must be >= v_o (units/s)
  double k3 = 0.0;             // tangential avoidance gain (units/s)
  double epsilon = 0.0;        // smoothing of gamma near the target (units^(1/3))
  double acting_radius = 0.0;  // r_a (units)
  double r_max = 0.0;          // maximum tube radius (units)
  double r_min = 0.0;          // minimum clearance of the centre from an unsafe set (units)
  double nu = 0.0;             // smoothing of the min in eqn:rad_sol (1/units)
};

// Which branch of eqn:cen_dyn acted.
enum class TubeMode : std::uint8_t { kGoal = 0, kAvoid = 1 };

// Explicit state of the tube generator: only the centre is integrated; the radius is algebraic.
struct TubeState {
  double t = 0.0;  // s
  Vec center;      // c(t)
};

// Everything a controller and a logger need about the tube at one instant.
struct TubeSample {
  double t = 0.0;            // s
  Vec center;                // c(t)
  Vec center_rate;           // dc/dt (units/s)
  double radius = 0.0;       // r(t) (units)
  double radius_rate = 0.0;  // dr/dt (units/s)
  TubeMode mode = TubeMode::kGoal;
  std::int32_t nearest_obstacle = -1;  // id of the unsafe set with the smallest d1, -1 if none
  double nearest_distance = 0.0;       // d1 = ||c - o|| - r_o of that set (units), +inf if none
  bool reached = false;                // Gamma(t) is inside the target ball
  std::int32_t merges = 0;             // obstacle merges performed for this sample (Assumption 4)
  // Diagnostics of the certificate's assumptions (docs/CERTIFICATE.md): a sample with
  // merges > 0, crowded > 0 or lambda_clamped is outside what stt-check certifies.
  std::int32_t acting_sets = 0;  // unsafe sets in the acting region after merging (informative:
                                 // several far-apart ones are covered when r_a > r_min)
  std::int32_t crowded = 0;      // acting sets closer than 2 r_a to the one driving the centre
                                 // without overlapping it: Assumption 4 violated
  bool lambda_clamped = false;   // d^(j) < 0: the centre is inside the r_min margin of the set
                                 // driving it (Theorem 1 (ii) violated); lambda held at 0
};

// Interface shared by the paper's tube and the Real-Time STT baseline so runners can swap them.
class TubeLaw {
 public:
  virtual ~TubeLaw() = default;
  virtual TubeState initial_state() const = 0;
  // Tube at state.t given the unsafe sets at that instant. const: no hidden state.
  virtual TubeSample evaluate(const TubeState& state,
                              const std::vector<Obstacle>& obstacles) const = 0;
  // Explicit Euler step of the centre with the rate in `sample` (the lockstep protocol's order).
  TubeState advance(const TubeState& state, const TubeSample& sample, double dt) const {
    return TubeState{state.t + dt, state.center + dt * sample.center_rate};
  }
};

// --- closed-form pieces (free functions, unit-tested against hand-computed values) ---

// Component-wise signed cube root.
Vec SignedCubeRoot(const Vec& z);
// gamma(c, eta) = -(c - eta)^(1/3) / sqrt(||(c - eta)^(1/3)||^2 + epsilon^2), eqn:gamma.
Vec Gamma(const Vec& center, const Vec& target, double epsilon);
// A unit vector orthogonal to the unit vector m. 2-D: m rotated by +90 degrees (counter-
// clockwise), continuous everywhere. 3-D: normalize(e_z x m), the same rule lifted to 3-D; it is
// continuous except at m = +-e_z, where (hairy-ball theorem) no continuous choice exists and
// normalize(e_x x m) is used instead.
Vec TangentDirection(const Vec& m);

struct RadiusResult {
  double radius = 0.0;  // r = -(1/nu) ln(e^{-nu r_max} + e^{-nu d1})
  double weight = 0.0;  // e^{-nu d1} / (e^{-nu r_max} + e^{-nu d1}), so dr/dt = weight * dd1/dt
};
// eqn:rad_sol in log-sum-exp form, min(r_max, d1) - ln(1 + e^{-nu |r_max - d1|}) / nu: no
// exponential of a large argument is formed, so it neither underflows nor overflows for any nu
// and d1 (d1 = +inf gives r_max, d1 = NaN gives NaN, which the controller treats as unusable).
RadiusResult SmoothMinRadius(double r_max, double d1, double nu);

struct MergeResult {
  std::vector<Obstacle> obstacles;
  std::int32_t merges = 0;  // number of pairwise merges performed
};
// Assumption 4: repeatedly replaces any two unsafe sets whose surfaces are closer than
// 2 * acting_radius by the smallest ball enclosing both, until none are. The merged velocity is
// the radius-weighted mean of the members' (used only for diagnostics).
MergeResult MergeCloseObstacles(const std::vector<Obstacle>& obstacles, double acting_radius);

// The unsafe set that acts on a tube centre c: the one with the smallest d1 = ||c - o|| - r_o.
// Acting sets (d = d1 - r_min <= r_a) that overlap it are merged into the smallest ball enclosing
// them, so one connected unsafe region acts as one set. Departures from a literal reading of the
// Remark after Assumption 4 ("merge sets closer than 2 r_a"), each measured on the 2-D case study:
//  - Merging every pair closer than 2 r_a cascades (each merged ball is bigger and reaches further
//    neighbours): it swallowed the tube within 0.54 s.
//  - Merging only the acting sets closer than 2 r_a still makes d1 jump down the instant a second
//    set enters the acting region (the enclosing ball bulges towards c), so r(t) jumps and the
//    state leaves the tube (thousands of tube exits per run; min radius < 0).
//  - The paper says Assumption 4 leaves at most one set in the acting region; that needs a
//    separation of 2 (r_a + r_min), not 2 r_a. With the NEAREST set driving eqn:cen_dyn the
//    boundary argument of Theorem 1 (ii) still holds (at d^(j) = 0, set j is the nearest) and the
//    radius min(.) stays continuous. Acting sets closer than 2 r_a that do not overlap are
//    counted in `crowded` instead of merged.
struct ActingUnsafeSet {
  bool any = false;                                     // false when there are no unsafe sets
  Obstacle set;                                         // the nearest, or the merged ball
  double d1 = std::numeric_limits<double>::infinity();  // ||c - o|| - r_o of `set`
  std::int32_t merges = 0;       // how many sets were folded into `set` (0: none)
  std::int32_t acting_sets = 0;  // sets with d1 - r_min <= r_a after merging (`set` counts once)
  std::int32_t crowded = 0;      // acting sets within 2 r_a of `set` but not merged (Assumption 4)
  Vec normal;  // m^(j) = (c - o) / ||c - o|| of `set` (any unit vector when c = o); empty if none
};
ActingUnsafeSet FindActingUnsafeSet(const Vec& center, const std::vector<Obstacle>& obstacles,
                                    double r_min, double acting_radius);
// The acting region of an unsafe set of radius `set_radius` (units): the centres with
// d1 - r_min <= r_a, i.e. ||c - o|| <= set_radius + r_min + r_a (the avoid branch acts only there).
inline double ActingRegionRadius(const TubeParameters& tube, double set_radius) {
  return set_radius + tube.r_min + tube.acting_radius;
}

// The parts of a tube sample both tube laws share: the acting set's identification before the
// centre rate is chosen (BeginTubeSample), and the radius eqn:rad_sol, its rate
// eqn:radius_dynamics and the reached flag after it (FinishTubeSample).
TubeSample BeginTubeSample(const TubeState& state, const ActingUnsafeSet& acting);
void FinishTubeSample(const TubeParameters& p, const ActingUnsafeSet& acting, TubeSample& sample);

// The paper's tube (Section III).
class TubeGenerator final : public TubeLaw {
 public:
  // Throws std::invalid_argument naming the scenario key (task.initial.center for start, ...)
  // when a parameter breaks its rule in the parameter table (docs/SCENARIO.md).
  explicit TubeGenerator(TubeParameters parameters);
  const TubeParameters& parameters() const { return p_; }
  TubeState initial_state() const override;
  TubeSample evaluate(const TubeState& state,
                      const std::vector<Obstacle>& obstacles) const override;

 private:
  TubeParameters p_;
};

}  // namespace stt
