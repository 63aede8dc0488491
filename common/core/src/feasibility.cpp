#include "stt/feasibility.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "stt/bounded_transform.hpp"

namespace stt {
namespace {

std::string Indexed(const char* name, Eigen::Index i) {
  std::ostringstream out;
  out << name << "[" << i << "]";
  return out.str();
}

void Add(FeasibilityReport& report, std::string name, std::string description, double required,
         double available, bool strict) {
  FeasibilityCondition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.required = required;
  c.available = available;
  c.margin = available - required;
  // NaN anywhere makes a condition fail rather than pass silently.
  c.holds = strict ? (available > required) : (available >= required);
  report.conditions.push_back(std::move(c));
}

}  // namespace

TubeRateBounds ComputeTubeRateBounds(double k1, double k2, double k3, double speed_bound) {
  TubeRateBounds b;
  b.center_rate = std::max(k1, std::hypot(k2, k3));
  b.radius_rate = b.center_rate + speed_bound;
  return b;
}

double ReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
                                  double p_v_norm, const TubeRateBounds& rates, double r_min) {
  const double speed = v_max + p_v_norm + rates.center_rate;
  return psi.alpha * speed / r_min + psi.beta * rates.radius_rate / r_min +
         psi.theta * speed / r_min;
}

bool FeasibilityReport::feasible() const { return first_failure() == nullptr; }

const FeasibilityCondition* FeasibilityReport::first_failure() const {
  for (const auto& c : conditions) {
    if (!c.holds) return &c;
  }
  return nullptr;
}

std::string FeasibilityReport::failure_message() const {
  const FeasibilityCondition* c = first_failure();
  if (c == nullptr) return "";
  std::ostringstream out;
  out << "condition " << c->name << " fails: required " << c->required << ", available "
      << c->available << " (margin " << c->margin << "); " << c->description;
  return out.str();
}

FeasibilityReport CheckFeasibility(const DesignInputs& design) {
  const TubeParameters& tube = design.tube;
  const ControllerParameters& ctl = design.controller;
  const PlantBounds& bounds = design.bounds;
  const Eigen::Index n = ctl.tau_max.size();

  FeasibilityReport r;
  r.psi = ComputeBoundedTransformConstants(ctl.psi_a);
  r.rates = ComputeTubeRateBounds(tube.k1, tube.k2, tube.k3, design.speed_bound);
  const double p_v_norm = ctl.p_v.norm();
  r.reference_acceleration =
      ReferenceAccelerationBound(r.psi, ctl.v_max, p_v_norm, r.rates, tube.r_min);
  r.required_v = p_v_norm + r.rates.center_rate + r.rates.radius_rate;
  r.minimum_radius =
      -std::log(std::exp(-tube.nu * tube.r_max) + std::exp(-tube.nu * tube.r_min)) / tube.nu;

  Add(r, "v_bar", "eqn:v_bar_feas: v_bar >= ||p_v|| + c_bar + r_bar", r.required_v, ctl.v_max,
      false);
  r.required_tau = Vec::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    r.required_tau[i] = (bounds.vm_max[i] + bounds.m_i * bounds.d_max[i] +
                         ctl.mu_v * (ctl.p_v[i] - ctl.q_v[i]) + r.reference_acceleration) /
                        bounds.m_lower;
    Add(r, Indexed("tau_bar", i),
        "eqn:tau_bar_feas: tau_bar >= (V_M^max + m_i d_bar + mu_v (p_v - q_v) + a_r) / m",
        r.required_tau[i], ctl.tau_max[i], false);
  }
  Add(r, "nu", "Theorem 1 remark: nu > ln 2 / r_min keeps r(t) > 0", std::log(2.0) / tube.r_min,
      tube.nu, true);
  Add(r, "r_max<=d_S", "eqn:rad_max: r_max <= d_S (radius of the initial set)", tube.r_max,
      design.initial_set.radius, false);
  Add(r, "r_max<=d_T", "eqn:rad_max: r_max <= d_T (radius of the target set)", tube.r_max,
      design.target_set.radius, false);
  Add(r, "r_max<=r_a", "eqn:rad_max: r_max <= r_a (acting radius)", tube.r_max, tube.acting_radius,
      false);
  Add(r, "k2>=v_o", "Theorem 1 (ii): k2 >= v_o so the centre outruns every unsafe set",
      design.speed_bound, tube.k2, false);
  for (Eigen::Index i = 0; i < n; ++i) {
    Add(r, Indexed("q_v<p_v", i), "eqn:funnel: 0 < q_v < p_v", ctl.q_v[i], ctl.p_v[i], true);
  }

  // x(0) in Gamma(0): checked against the smallest radius the tube can ever have, so it holds
  // whatever the unsafe sets do (the radius at t = 0 is at least that when d1 >= r_min).
  const Vec& x0 = design.initial_state.x;
  const double offset = (x0 - tube.start).norm();
  Add(r, "x(0)_in_Gamma(0)", "Theorem 2: ||x(0) - c(0)|| < r_min_tube (guaranteed radius)", offset,
      r.minimum_radius, true);
  Add(r, "x(0)_in_S", "Definition 1: x(0) in the initial set S", offset, design.initial_set.radius,
      false);
  // |e_v(0)| < p_v: the velocity error must start inside the funnel (eqn:funnel at t = 0), with
  // v_r(0) evaluated at the guaranteed radius (the largest |v_r| the start can produce).
  const BoundedTransform psi(ctl.psi_a);
  Vec v_r0 = Vec::Zero(n);
  if (offset > 0.0)
    v_r0 = (-ctl.v_max * psi.value(offset / r.minimum_radius) / offset) * (x0 - tube.start);
  const Vec e_v0 = design.initial_state.v - v_r0;
  for (Eigen::Index i = 0; i < n; ++i) {
    Add(r, Indexed("|e_v(0)|<p_v", i), "eqn:funnel: the velocity error starts inside the funnel",
        std::fabs(e_v0[i]), ctl.p_v[i], true);
  }
  if (!design.initial_obstacles.empty()) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : design.initial_obstacles) {
      clearance = std::min(clearance, (tube.start - o.center).norm() - o.radius);
    }
    Add(r, "start_clear", "Theorem 1 (ii): every unsafe set starts >= r_min from c(0)", tube.r_min,
        clearance, false);
  }
  return r;
}

}  // namespace stt
