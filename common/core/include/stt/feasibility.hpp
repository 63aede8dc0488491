// Offline feasibility check: Lemma lem:STT_bound, Lemma lemm:a_r, eqn:v_bar_feas, eqn:tau_bar_feas
// and the side conditions the guarantees rest on. docs/CERTIFICATE.md derives every bound used
// here and lists where it departs from the paper.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stt/controller.hpp"
#include "stt/enum_names.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"

namespace stt {

// What the designer knows about the unknown plant (Assumptions 1-3).
struct PlantBounds {
  Vec tau_max;         // \bar tau (N or N m)
  double m_lower = 0;  // \underline m: M^{-1} \bar tau >= m_lower \bar tau
  double m_i = 0;      // \underline m_i: |M^{-1} d| <= m_i \bar d
  Vec d_max;           // \bar d
  Vec vm_max;          // V_M^max
  // The configurations where the bounds above hold (bounds.domain_lower / domain_upper, units per
  // axis): the certificate then requires every tube ball to stay inside this box (domain[i]).
  // Empty: the bounds hold everywhere.
  Vec domain_lower;
  Vec domain_upper;
};

// The spacecraft's Euler-angle model (common/plant), which the certificate can bound V_M of: with
// it, vm_max[i] rows compare bounds.vm_max with SpacecraftVmBound over the domain's attitudes.
struct SpacecraftModel {
  double damping_max = 0.0;  // N m s: body damping torque <= damping_max ||omega|| (plant.damping)
};

struct DesignInputs {
  TubeParameters tube;
  ControllerParameters controller;
  PlantBounds bounds;
  double speed_bound = 0.0;  // v_o (units/s)
  Ball initial_set;          // S
  Ball target_set;           // T
  PlantState initial_state;  // x(0), v(0) at t = 0
  // The unsafe sets at t = 0 with their velocities (the scenario's). Empty means no unsafe sets:
  // it skips the start-clearance check, and the tube enclosure is the goal branch's alone.
  std::vector<Obstacle> initial_obstacles;
  // s: the controller computes tau at t_k = k sample_period and the plant holds it until t_k+1
  // (sim.dt in every run). Used by TimeModel::kSampled; must be > 0 there.
  double sample_period = 0.0;
  // N m, spacecraft only: the actuators' body-torque limit per axis (plant.body_torque_max); empty
  // = no body_torque[i] rows. The allocator applies J T(q) J^-1 tau (common/plant).
  Vec body_torque_max;
  // s: the run's length (sim.duration). The tube enclosure sweeps moving unsafe sets over it.
  double horizon = 0.0;
  // Spacecraft only (plant.model spacecraft); empty otherwise.
  std::optional<SpacecraftModel> spacecraft;
};

// Where the tube can be over [0, horizon] (docs/CERTIFICATE.md, "Where the tube can go"): an axis-
// aligned box holding every tube ball B(c(t), r(t)). The goal branch of eqn:cen_dyn moves each
// c_i monotonically towards eta_i (eqn:gamma is a per-axis cube root); the avoid branch acts only
// inside an acting region ||c - o_j(t)|| <= r_o,j + r_min + r_a. So c stays in the union of the
// boxes spanned by eta and s or a point of an acting region the centre can enter (swept over the
// horizon); r <= r_max.
// Unsafe sets are the true ones, as in the rest of the certificate (estimation is outside it).
struct TubeEnclosure {
  Vec lower;                                 // units; -inf when not bounded
  Vec upper;                                 // units; +inf when not bounded
  std::vector<std::int32_t> reachable_sets;  // ids of the sets whose acting region is included
  bool bounded = false;                      // false: a moving set with no finite horizon
};
// step_margin (units): how far one step of the centre may go, c_bar dt (discrete time).
TubeEnclosure ComputeTubeEnclosure(const TubeParameters& tube,
                                   const std::vector<Obstacle>& unsafe_at_start, double horizon_s,
                                   double step_margin);

// A bound on |V_M,i| of the spacecraft (q_ddot = J^-1 tau + V_M, Euler angles R = Rx(phi)
// Rz(psi) Ry(theta), common/plant) for principal inertias in [j_low, j_high] (kg m^2), body
// damping <= damping_max ||omega||, ||q_dot|| <= speed (rad/s) and |psi| <= psi_limit (rad) < pi/2
// (docs/CERTIFICATE.md, "Spacecraft V_M"). +inf per axis when psi_limit >= pi/2 (V_M is unbounded
// at the singularity).
Vec SpacecraftVmBound(double j_low, double j_high, double damping_max, double speed,
                      double psi_limit);

// The largest body torque |(J T(q) J^-1 tau)_i| of the spacecraft's allocation over every attitude
// q (psi unrestricted: the certificate does not keep psi away from +-pi/2) and every principal
// inertia with J_i / J_k <= inertia_ratio, for |tau_k| <= tau_bar_k (docs/CERTIFICATE.md,
// "Spacecraft body torque"):
//   axis 0: sqrt(tau_bar_0^2 + (rho tau_bar_2)^2)
//   axis 1: tau_bar_1 + rho tau_bar_0
//   axis 2: sqrt(tau_bar_2^2 + (rho tau_bar_0)^2)
// The designer's bounds give rho = m_i / m_lower (1/m_i <= J_k <= 1/m_lower).
Vec SpacecraftBodyTorqueBound(const Vec& tau_bar, double inertia_ratio);

// How the command reaches the plant (docs/CERTIFICATE.md, "Sampled-data execution").
enum class TimeModel : std::uint8_t {
  // Every run: tau held for DesignInputs::sample_period. Adds the sampled_funnel[i] rows. The
  // default.
  kSampled = 0,
  // The paper's continuous-time statement (no sampled_funnel rows). For comparison only: a design
  // accepted this way can leave the velocity funnel when run.
  kContinuous = 1,
};
inline constexpr EnumName<TimeModel> kTimeModelNames[] = {
    {TimeModel::kSampled, "sampled"},
    {TimeModel::kContinuous, "continuous"},
};
inline const char* ToString(TimeModel model) { return NameOf(kTimeModelNames, model); }

// Which bound on ||d v_r / dt|| (Lemma lemm:a_r) enters eqn:tau_bar_feas.
enum class AccelerationBound : std::uint8_t {
  // The bound the proof of Lemma lemm:a_r derives: the factor v_bar of eqn:dot_v_r kept and the
  // radius bounded below by the guaranteed radius of Theorem 1 (iii). The default.
  kSound = 0,
  // The bound as the lemma states it (no v_bar, divided by r_min): not an upper bound when
  // v_bar > 1 units/s. Kept for comparison only.
  kPaper = 1,
};
inline constexpr EnumName<AccelerationBound> kAccelerationBoundNames[] = {
    {AccelerationBound::kSound, "sound"},
    {AccelerationBound::kPaper, "paper"},
};
inline const char* ToString(AccelerationBound bound) {
  return NameOf(kAccelerationBoundNames, bound);
}

// Lemma lem:STT_bound.
struct TubeRateBounds {
  double center_rate = 0.0;  // \bar c = max(k1, sqrt(k2^2 + k3^2))
  double radius_rate = 0.0;  // \bar r = \bar c + v_o
};
TubeRateBounds ComputeTubeRateBounds(double k1, double k2, double k3, double speed_bound);

// Theorem 1 (iii): r(t) >= -(1/nu) ln(e^{-nu r_max} + e^{-nu r_min}) whenever d1(t) >= r_min,
// evaluated in log-sum-exp form (SmoothMinRadius), so it neither underflows nor overflows.
double GuaranteedTubeRadius(double r_max, double r_min, double nu);

// The sound bound on ||d v_r / dt|| (units/s^2), docs/CERTIFICATE.md:
//   a_r = v_bar ((alpha + theta) (v_bar + ||p_v|| + c_bar) + beta r_bar) / r_lo
// with r_lo = GuaranteedTubeRadius(...). +inf unless r_lo > 0 (no finite bound exists then).
double SoundReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
                                       double p_v_norm, const TubeRateBounds& rates,
                                       double guaranteed_radius);
// Lemma lemm:a_r as the paper states it:
//   a_r = (alpha + theta) (v_bar + ||p_v|| + c_bar) / r_min + beta r_bar / r_min.
double PaperReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
                                       double p_v_norm, const TubeRateBounds& rates, double r_min);

// One line of the report: holds when `available` >= `required` (margin = available - required).
struct FeasibilityCondition {
  std::string name;         // short identifier, e.g. "tau_bar[1]"
  std::string description;  // what the condition is and where it comes from
  double required = 0.0;
  double available = 0.0;
  double margin = 0.0;
  bool holds = false;
};
// The row `available` against `required`: holds iff available > required (strict) or >=; the
// margin is available - required. NaN anywhere fails.
FeasibilityCondition MakeCondition(std::string name, std::string description, double required,
                                   double available, bool strict = false);

// eqn:tau_bar_feas evaluated with one acceleration bound, for the side-by-side comparison.
struct AccelerationBoundFigures {
  AccelerationBound bound = AccelerationBound::kSound;
  double radius = 0.0;                  // the lower bound on r(t) a_r divides by (units)
  double reference_acceleration = 0.0;  // a_r (units/s^2)
  Vec required_tau;                     // right-hand side of eqn:tau_bar_feas per axis
  bool tau_holds = false;               // tau_bar >= required_tau on every axis
  bool feasible = false;                // the verdict with this bound: tau_holds and the rest
};

// The sampled-data funnel condition (docs/CERTIFICATE.md, "Sampled-data execution"), per axis i,
// in units of the narrowest funnel half-width q_v,i:
//   overshoot_i  = sup_{0<=s<=1} (K_hi,i Psi(s) - s),  K_hi,i = dt m_i tau_bar_i / q_v,i
//   undershoot_i = sup_{0<=s<=1} (s - K_lo,i Psi(s)),  K_lo,i = dt m_lower tau_bar_i / q_v,i
//   drift_i      = dt (V_M^max_i + m_i d_bar_i + mu_v (p_v,i - q_v,i) + a_r,step) / q_v,i
//   index_i      = max(overshoot_i, undershoot_i) + drift_i + grid_i
// with a_r,step = a_r + v_bar (alpha + theta) dt A / r_lo (the one-step difference of v_r, which
// also sees the velocity change within the step, A = ||m_i tau_bar + V_M^max + m_i d_bar||) and
// grid_i what bounding the suprema from above costs over their values on a grid of 4001 points
// (cell by cell, from the monotonicity of Psi). index_i < 1 keeps
// |eps_v,i| < 1 from one sample to the next (held command, diagonal M with m_lower <= 1/M_ii <=
// m_i); the continuous-time certificate has no such condition.
struct SampledDataFunnelFigures {
  double sample_period = 0.0;                // s (dt)
  double reference_acceleration_step = 0.0;  // a_r,step (units/s^2)
  Vec overshoot;                             // on the grid
  Vec undershoot;                            // on the grid
  Vec drift;
  Vec grid;            // index - max(overshoot, undershoot) - drift
  Vec index;           // NaN when it cannot be computed (dt <= 0, bad psi_a, ...)
  bool holds = false;  // index_i < 1 on every axis
};
SampledDataFunnelFigures ComputeSampledDataFunnel(const DesignInputs& design,
                                                  const BoundedTransformConstants& psi,
                                                  double reference_acceleration,
                                                  double guaranteed_radius);

struct FeasibilityReport {
  AccelerationBound bound = AccelerationBound::kSound;  // what `conditions` and the verdict use
  TimeModel time_model = TimeModel::kSampled;  // kSampled: `conditions` has sampled_funnel rows
  TubeRateBounds rates;
  BoundedTransformConstants psi;
  double reference_acceleration = 0.0;  // a_r of `bound`
  double minimum_radius = 0.0;          // guaranteed radius, Theorem 1 (iii)
  double initial_radius = 0.0;          // r(0) of the tube at t = 0 (the start the run has)
  double required_v = 0.0;              // right-hand side of eqn:v_bar_feas
  Vec required_tau;                     // right-hand side of eqn:tau_bar_feas per axis (`bound`)
  // Both bounds, whichever `bound` is; their `feasible` is the continuous-time verdict (every
  // condition but the sampled_funnel rows), as the paper states it.
  AccelerationBoundFigures sound;
  AccelerationBoundFigures paper;
  // Computed with `bound`'s a_r whatever `time_model` is, so the report can show both verdicts.
  SampledDataFunnelFigures sampled;
  // SpacecraftBodyTorqueBound(tau_bar, m_i / m_lower) when DesignInputs::body_torque_max is given
  // (N m, per body axis; the body_torque[i] rows compare it with the limit); empty otherwise.
  Vec body_torque_bound;
  // The box the tube stays in (always computed; domain[i] rows when bounds.domain is given).
  TubeEnclosure enclosure;
  // SpacecraftVmBound over the domain's attitudes when DesignInputs::spacecraft is given (the
  // vm_max[i] rows compare bounds.vm_max with it); empty otherwise.
  Vec spacecraft_vm_bound;
  std::vector<FeasibilityCondition> conditions;
  bool feasible() const;
  // The first failing condition, or nullptr.
  const FeasibilityCondition* first_failure() const;
  // "condition NAME fails: required R, available A (margin M); DESCRIPTION" for the first
  // failing condition, "" when feasible: the refusal message of every tool.
  std::string failure_message() const;
};

// Evaluates every condition with the given acceleration bound; never throws on an infeasible
// design (that is a report, not an error). Parameters the tube or the controller would refuse
// make the start conditions fail, naming the parameter.
FeasibilityReport CheckFeasibility(const DesignInputs& design,
                                   AccelerationBound bound = AccelerationBound::kSound,
                                   TimeModel time_model = TimeModel::kSampled);

}  // namespace stt
