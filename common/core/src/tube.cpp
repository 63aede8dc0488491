#include "stt/tube.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "checks.hpp"
#include "stt/demand.hpp"

namespace stt {
namespace {

double SurfaceGap(const Obstacle& a, const Obstacle& b) {
  return (a.center - b.center).norm() - a.radius - b.radius;
}

// Smallest ball enclosing two balls; velocity is the radius-weighted mean (diagnostic only).
Obstacle EnclosingBall(const Obstacle& a, const Obstacle& b) {
  const Vec diff = b.center - a.center;
  const double dist = diff.norm();
  Obstacle out;
  out.id = std::min(a.id, b.id);
  // Saturates instead of overflowing: members comes from the wire (an adapter bounds the batch's
  // total to int32, so the exact sum fits there) and is a diagnostic count.
  const std::int64_t members = std::int64_t{a.members} + std::int64_t{b.members};
  out.members = static_cast<std::int32_t>(
      std::min<std::int64_t>(members, std::numeric_limits<std::int32_t>::max()));
  const double wa = a.radius / (a.radius + b.radius);
  out.velocity = wa * a.velocity + (1.0 - wa) * b.velocity;
  if (dist + b.radius <= a.radius) {  // b inside a
    out.center = a.center;
    out.radius = a.radius;
  } else if (dist + a.radius <= b.radius) {  // a inside b
    out.center = b.center;
    out.radius = b.radius;
  } else {
    out.radius = 0.5 * (dist + a.radius + b.radius);
    out.center = a.center + ((out.radius - a.radius) / dist) * diff;
  }
  return out;
}

// Sweep along axis 0: true when some pair's surfaces are closer than `gap` (O(N log N + K)).
bool HasClosePair(const std::vector<Obstacle>& obstacles, double gap) {
  if (obstacles.size() < 2) return false;
  std::vector<std::size_t> order(obstacles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto lower = [&](std::size_t i) { return obstacles[i].center[0] - obstacles[i].radius; };
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return lower(i) < lower(j); });
  for (std::size_t a = 0; a < order.size(); ++a) {
    const Obstacle& oa = obstacles[order[a]];
    const double reach = oa.center[0] + oa.radius + gap;
    for (std::size_t b = a + 1; b < order.size() && lower(order[b]) < reach; ++b) {
      if (SurfaceGap(oa, obstacles[order[b]]) < gap) return true;
    }
  }
  return false;
}

}  // namespace

Vec SignedCubeRoot(const Vec& z) {
  Vec out(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) out[i] = std::cbrt(z[i]);
  return out;
}

Vec Gamma(const Vec& center, const Vec& target, double epsilon) {
  const Vec w = SignedCubeRoot(center - target);
  return -w / std::sqrt(w.squaredNorm() + epsilon * epsilon);
}

Vec TangentDirection(const Vec& m) {
  Vec v(m.size());
  if (m.size() == 2) {
    v << -m[1], m[0];
    return v;
  }
  STT_DEMAND(m.size() == 3);
  // e_z x m = [-m_y, m_x, 0].
  const double planar = std::hypot(m[0], m[1]);
  if (planar > 1e-12) {
    v << -m[1] / planar, m[0] / planar, 0.0;
    return v;
  }
  // m = +-e_z: e_x x m = [0, -m_z, m_y].
  const double norm = std::hypot(m[2], m[1]);
  v << 0.0, -m[2] / norm, m[1] / norm;
  return v;
}

RadiusResult SmoothMinRadius(double r_max, double d1, double nu) {
  if (d1 == std::numeric_limits<double>::infinity()) return {r_max, 0.0};
  if (std::isnan(d1)) {  // std::min / std::max would silently drop it
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double lo = std::min(r_max, d1);
  const double hi = std::max(r_max, d1);
  RadiusResult out;
  out.radius = lo - std::log1p(std::exp(-nu * (hi - lo))) / nu;
  // weight = 1 / (1 + e^{nu (d1 - r_max)}), evaluated on the side that cannot overflow.
  const double x = nu * (d1 - r_max);
  out.weight = x > 0.0 ? std::exp(-x) / (1.0 + std::exp(-x)) : 1.0 / (1.0 + std::exp(x));
  return out;
}

MergeResult MergeCloseObstacles(const std::vector<Obstacle>& obstacles, double acting_radius) {
  MergeResult out{obstacles, 0};
  const double gap = 2.0 * acting_radius;
  if (!HasClosePair(out.obstacles, gap)) return out;
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < out.obstacles.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < out.obstacles.size(); ++j) {
        if (SurfaceGap(out.obstacles[i], out.obstacles[j]) < gap) {
          out.obstacles[i] = EnclosingBall(out.obstacles[i], out.obstacles[j]);
          out.obstacles.erase(out.obstacles.begin() + static_cast<std::ptrdiff_t>(j));
          ++out.merges;
          merged = true;
          break;
        }
      }
    }
  }
  return out;
}

TubeGenerator::TubeGenerator(TubeParameters p) : p_(std::move(p)) {
  // Named by their scenario keys: start, target and target_radius are task.initial.center,
  // task.target.center and task.target.radius (docs/SCENARIO.md).
  using namespace detail;
  const Eigen::Index n = RequireDimensionVector("task.initial.center", p_.start);
  RequireVector("task.target.center", p_.target, n);
  Require("task.target.radius", p_.target_radius);
  Require("tube.k1", p_.k1);
  Require("tube.k2", p_.k2);
  Require("tube.k3", p_.k3);
  Require("tube.epsilon", p_.epsilon);
  Require("tube.acting_radius", p_.acting_radius);
  Require("tube.r_max", p_.r_max);
  Require("tube.r_min", p_.r_min);
  RequireRelation("tube.r_min", p_.r_min, p_.r_max);
  Require("tube.nu", p_.nu);
  RequireRelation("tube.nu", p_.nu, p_.r_min);
}

TubeState TubeGenerator::initial_state() const { return TubeState{0.0, p_.start}; }

namespace {

ActingUnsafeSet WithNormal(const Vec& center, ActingUnsafeSet acting) {
  if (!acting.any) return acting;
  const Vec diff = center - acting.set.center;
  const double dist = diff.norm();
  acting.normal = Vec::Zero(center.size());
  if (dist > 0.0) {
    acting.normal = diff / dist;
  } else {
    acting.normal[0] = 1.0;  // centre on the obstacle's centre: any direction is as good
  }
  return acting;
}

ActingUnsafeSet FindNearestAndMerge(const Vec& center, const std::vector<Obstacle>& obstacles,
                                    double r_min, double acting_radius) {
  ActingUnsafeSet out;
  const double separation = 2.0 * acting_radius;
  std::vector<const Obstacle*> acting;
  for (const Obstacle& o : obstacles) {
    const double d1 = (center - o.center).norm() - o.radius;
    if (d1 - r_min <= acting_radius) acting.push_back(&o);
    if (d1 < out.d1) {
      out.set = o;
      out.d1 = d1;
      out.any = true;
    }
  }
  // The nearest acting set absorbs every other acting set that overlaps it, repeatedly, since each
  // merge enlarges it (see the header for why sets merely closer than 2 r_a are not merged).
  out.acting_sets = static_cast<std::int32_t>(acting.size());
  if (acting.size() < 2) return out;
  std::vector<bool> absorbed(acting.size(), false);
  for (std::size_t i = 0; i < acting.size(); ++i) absorbed[i] = acting[i]->id == out.set.id;
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < acting.size(); ++i) {
      if (absorbed[i] || SurfaceGap(out.set, *acting[i]) >= 0.0) continue;
      out.set = EnclosingBall(out.set, *acting[i]);
      absorbed[i] = true;
      ++out.merges;
      grew = true;
    }
  }
  // Counted once the merged ball is final (counting inside the loop counted a set once per pass).
  for (std::size_t i = 0; i < acting.size(); ++i) {
    if (!absorbed[i] && SurfaceGap(out.set, *acting[i]) < separation) ++out.crowded;
  }
  out.acting_sets -= out.merges;
  out.d1 = (center - out.set.center).norm() - out.set.radius;
  return out;
}

}  // namespace

ActingUnsafeSet FindActingUnsafeSet(const Vec& center, const std::vector<Obstacle>& obstacles,
                                    double r_min, double acting_radius) {
  return WithNormal(center, FindNearestAndMerge(center, obstacles, r_min, acting_radius));
}

TubeSample BeginTubeSample(const TubeState& state, const ActingUnsafeSet& acting) {
  TubeSample out;
  out.t = state.t;
  out.center = state.center;
  out.merges = acting.merges;
  out.acting_sets = acting.acting_sets;
  out.crowded = acting.crowded;
  out.nearest_distance = acting.d1;
  if (acting.any) out.nearest_obstacle = acting.set.id;
  return out;
}

void FinishTubeSample(const TubeParameters& p, const ActingUnsafeSet& acting, TubeSample& out) {
  const RadiusResult radius = SmoothMinRadius(p.r_max, acting.d1, p.nu);
  out.radius = radius.radius;
  // dr/dt = weight * dd1/dt with dd1/dt = m . (c_dot - o_dot).
  if (acting.any)
    out.radius_rate = radius.weight * acting.normal.dot(out.center_rate - acting.set.velocity);
  out.reached = (out.center - p.target).norm() + out.radius <= p.target_radius;
}

TubeSample TubeGenerator::evaluate(const TubeState& state,
                                   const std::vector<Obstacle>& obstacles) const {
  const ActingUnsafeSet acting =
      FindActingUnsafeSet(state.center, obstacles, p_.r_min, p_.acting_radius);
  TubeSample out = BeginTubeSample(state, acting);
  const Vec goal = Gamma(state.center, p_.target, p_.epsilon);
  const double d = acting.d1 - p_.r_min;  // d^(j) of eqn:cen_dyn
  if (!acting.any || d > p_.acting_radius) {
    out.mode = TubeMode::kGoal;
    out.center_rate = p_.k1 * goal;
  } else {
    out.mode = TubeMode::kAvoid;
    // lambda = d / r_a lies in [0, 1] in continuous time (Theorem 1 (ii)); the clamp keeps
    // ||c_dot|| within Lemma lem:STT_bound's bound when it does not (a merge that swallows the
    // margin, an unsafe set faster than k2), and the sample says so.
    out.lambda_clamped = d < 0.0;
    const double lambda = std::clamp(d / p_.acting_radius, 0.0, 1.0);
    const Vec& m = acting.normal;
    out.center_rate =
        lambda * p_.k1 * goal + (1.0 - lambda) * (p_.k2 * m + p_.k3 * TangentDirection(m));
  }
  FinishTubeSample(p_, acting, out);
  return out;
}

}  // namespace stt
