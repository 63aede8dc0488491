#include "stt/rt_stt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "checks.hpp"
#include "stt/demand.hpp"

namespace stt {
namespace {

// Closest approach to the barrier used when an error reaches or crosses it: keeps the log finite.
constexpr double kBarrierLimit = 1.0 - 1e-12;

double LogBarrier(double e) {
  const double clamped = std::clamp(e, -kBarrierLimit, kBarrierLimit);
  return std::log((1.0 + clamped) / (1.0 - clamped));
}

}  // namespace

RtSttTubeGenerator::RtSttTubeGenerator(TubeParameters tube, RtSttParameters rt)
    : p_(std::move(tube)), rt_(rt) {
  // Reuse the paper tube's parameter validation: the parameters mean the same things.
  TubeGenerator validate(p_);
  detail::Require("rt_stt.t_c", rt_.t_c);
  detail::Require("rt_stt.gain", rt_.gain);
}

TubeState RtSttTubeGenerator::initial_state() const { return TubeState{0.0, p_.start}; }

TubeSample RtSttTubeGenerator::evaluate(const TubeState& state,
                                        const std::vector<Obstacle>& obstacles) const {
  const ActingUnsafeSet acting =
      FindActingUnsafeSet(state.center, obstacles, p_.r_min, p_.acting_radius);
  TubeSample out = BeginTubeSample(state, acting);
  // Prescribed-time attraction: gain k1 t_c / (t_c - t), held once t_c - t < 1 ms.
  const double time_gain = rt_.t_c / std::max(rt_.t_c - state.t, 1e-3);
  const Vec goal = p_.k1 * time_gain * (p_.target - state.center);
  const double d = acting.d1 - p_.r_min;
  if (!acting.any || d > p_.acting_radius) {
    out.mode = TubeMode::kGoal;
    out.center_rate = goal;
  } else {
    out.mode = TubeMode::kAvoid;
    const double lambda = std::clamp(d / p_.acting_radius, 0.0, 1.0);
    // The push grows like r_a / d as the distance shrinks (capped at 100 k2).
    const double push = p_.k2 * p_.acting_radius / std::max(d, 0.01 * p_.acting_radius);
    const Vec& m = acting.normal;
    out.center_rate = lambda * goal + (1.0 - lambda) * (push * m + p_.k3 * TangentDirection(m));
  }
  FinishTubeSample(p_, acting, out);
  return out;
}

RtSttController::RtSttController(ControllerParameters parameters, const Vec& tau_max,
                                 RtSttParameters rt)
    : p_(std::move(parameters)), rt_(rt) {
  InputConstrainedController validate(p_, tau_max);
  detail::Require("rt_stt.gain", rt_.gain);
}

ControlOutput RtSttController::compute(const PlantState& state, const TubeSample& tube) const {
  const Eigen::Index n = p_.p_v.size();
  ControlOutput out = ZeroControlOutput(p_);
  if (state.x.size() != n || state.v.size() != n) {
    out.flags |= kControlDimensionMismatch;
    return out;
  }
  if (!state.x.allFinite() || !state.v.allFinite() || !std::isfinite(state.t) ||
      tube.center.size() != n || !tube.center.allFinite() || !(tube.radius > 0.0) ||
      !std::isfinite(tube.radius)) {
    out.flags |= kControlNonFiniteState;
    return out;
  }
  const Vec diff = state.x - tube.center;
  const double dist = diff.norm();
  out.e1 = dist / tube.radius;
  if (out.e1 >= 1.0) out.flags |= kControlOutsideTube;
  if (dist > 0.0) out.v_r = (-rt_.gain * LogBarrier(out.e1) / dist) * diff;
  out.rho_v = FunnelWidth(std::max(state.t, 0.0), p_.mu_v, p_.p_v, p_.q_v);
  STT_DEMAND((out.rho_v.array() > 0.0).all());  // validated 0 < q_v < p_v, t >= 0
  out.e_v = state.v - out.v_r;
  out.eps_v = out.e_v.cwiseQuotient(out.rho_v);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.tau[i] = -rt_.gain * LogBarrier(out.eps_v[i]);
    if (std::fabs(out.eps_v[i]) >= 1.0) out.flags |= kControlOutsideFunnel;
  }
  return out;
}

}  // namespace stt
