// Offline feasibility check: Lemma lem:STT_bound, Lemma lemm:a_r, eqn:v_bar_feas, eqn:tau_bar_feas
// and the side conditions the guarantees rest on.
#pragma once

#include <string>
#include <vector>

#include "stt/controller.hpp"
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
};

struct DesignInputs {
  TubeParameters tube;
  ControllerParameters controller;
  PlantBounds bounds;
  double speed_bound = 0.0;  // v_o (units/s)
  Ball initial_set;          // S
  Ball target_set;           // T
  PlantState initial_state;  // x(0), v(0) at t = 0
  // The unsafe sets at t = 0, when known (the scenario's); empty skips the start-clearance check.
  std::vector<Obstacle> initial_obstacles;
};

// Lemma lem:STT_bound.
struct TubeRateBounds {
  double center_rate = 0.0;  // \bar c = max(k1, sqrt(k2^2 + k3^2))
  double radius_rate = 0.0;  // \bar r = \bar c + v_o
};
TubeRateBounds ComputeTubeRateBounds(double k1, double k2, double k3, double speed_bound);

// Lemma lemm:a_r: a_r = (alpha + theta) (v_bar + ||p_v|| + c_bar) / r_min + beta r_bar / r_min.
double ReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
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

struct FeasibilityReport {
  TubeRateBounds rates;
  BoundedTransformConstants psi;
  double reference_acceleration = 0.0;  // a_r
  double minimum_radius = 0.0;  // -(1/nu) ln(e^{-nu r_max} + e^{-nu r_min}), Theorem 1 (iii)
  double required_v = 0.0;      // right-hand side of eqn:v_bar_feas
  Vec required_tau;             // right-hand side of eqn:tau_bar_feas per axis
  std::vector<FeasibilityCondition> conditions;
  bool feasible() const;
  // The first failing condition, or nullptr.
  const FeasibilityCondition* first_failure() const;
  // "condition NAME fails: required R, available A (margin M); DESCRIPTION" for the first
  // failing condition, "" when feasible: the refusal message of every tool.
  std::string failure_message() const;
};

// Evaluates every condition; never throws on an infeasible design (that is a report, not an error).
FeasibilityReport CheckFeasibility(const DesignInputs& design);

}  // namespace stt
