#include "stt/controller.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"
#include "stt/demand.hpp"

namespace stt {

ControlOutput ZeroControlOutput(const ControllerParameters& p) {
  const Eigen::Index n = p.p_v.size();
  ControlOutput out;
  out.tau = Vec::Zero(n);
  out.v_r = Vec::Zero(n);
  out.e_v = Vec::Zero(n);
  out.eps_v = Vec::Zero(n);
  out.rho_v = p.p_v;
  return out;
}

Vec FunnelWidth(double t, double mu_v, const Vec& p_v, const Vec& q_v) {
  return std::exp(-mu_v * t) * (p_v - q_v) + q_v;
}

namespace {

// Checked before the transformation is built from psi_a, so that a bad exponent is reported under
// its scenario key.
ControllerParameters Checked(ControllerParameters p, const Vec& tau_max) {
  using namespace detail;
  const Eigen::Index n = RequireDimensionVector("bounds.tau_max", tau_max);
  Require("controller.v_max", p.v_max);
  Require("controller.mu_v", p.mu_v);
  RequireVector("controller.p_v", p.p_v, n);
  RequireVector("controller.q_v", p.q_v, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    RequireRelation("controller.q_v", p.q_v[i], p.p_v[i], static_cast<int>(i));
  }
  Require("controller.psi_a", p.psi_a);
  return p;
}

}  // namespace

InputConstrainedController::InputConstrainedController(ControllerParameters p, Vec tau_max)
    : p_(Checked(std::move(p), tau_max)), tau_max_(std::move(tau_max)), psi_(p_.psi_a) {}

Vec InputConstrainedController::brake(const Vec& v) const {
  const Eigen::Index n = tau_max_.size();
  Vec tau = Vec::Zero(n);
  if (v.size() != n || !v.allFinite()) return tau;
  for (Eigen::Index i = 0; i < n; ++i) {
    tau[i] = -psi_.value(v[i] / p_.p_v[i]) * tau_max_[i];
    STT_DEMAND(std::fabs(tau[i]) <= tau_max_[i]);  // |Psi| <= 1
  }
  return tau;
}

ControlOutput InputConstrainedController::compute(const PlantState& state,
                                                  const TubeSample& tube) const {
  const Eigen::Index n = tau_max_.size();
  ControlOutput out = ZeroControlOutput(p_);

  if (state.x.size() != n || state.v.size() != n) {
    out.flags |= kControlDimensionMismatch;
    return out;
  }
  if (!state.x.allFinite() || !state.v.allFinite() || !std::isfinite(state.t)) {
    out.flags |= kControlNonFiniteState;
    return out;
  }
  if (tube.center.size() != n || !tube.center.allFinite() || !std::isfinite(tube.radius) ||
      tube.radius <= 0.0) {
    out.flags |= kControlNonFiniteTube;
    out.tau = brake(state.v);
    return out;
  }

  // Stage 1: v_r = -v_bar Psi(e1) e1_hat (eqn:r2).
  const Vec diff = state.x - tube.center;
  const double dist = diff.norm();
  out.e1 = dist / tube.radius;
  if (dist > 0.0) out.v_r = (-p_.v_max * psi_.value(out.e1) / dist) * diff;
  if (out.e1 >= 1.0) out.flags |= kControlOutsideTube;

  // Stage 2: tau = -diag(Psi(eps_v)) tau_bar with eps_v = e_v / rho_v(t) (eqn:control_law).
  // The funnel starts at t = 0; a negative time (clock skew) is held at the initial width.
  out.rho_v = FunnelWidth(std::max(state.t, 0.0), p_.mu_v, p_.p_v, p_.q_v);
  // rho_v >= q_v > 0 for t >= 0 (the constructor checked 0 < q_v < p_v and mu_v > 0).
  STT_DEMAND((out.rho_v.array() > 0.0).all());
  out.e_v = state.v - out.v_r;
  out.eps_v = out.e_v.cwiseQuotient(out.rho_v);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.tau[i] = -psi_.value(out.eps_v[i]) * tau_max_[i];
    // The input bound is the method's point: |Psi| <= 1 everywhere (NaN maps to 0).
    STT_DEMAND(std::fabs(out.tau[i]) <= tau_max_[i]);
    if (std::fabs(out.eps_v[i]) >= 1.0) out.flags |= kControlOutsideFunnel;
  }
  return out;
}

}  // namespace stt
