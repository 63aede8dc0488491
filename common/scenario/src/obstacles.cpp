// The unsafe sets at t = 0: the scenario's explicit obstacles and its seeded random ones.
//
// Random draws use std::mt19937_64, whose output sequence the C++ standard fixes, and map the raw
// 64-bit words to doubles here (std::uniform_real_distribution is implementation-defined), so a
// seed gives the same obstacles with every standard library.
//
// Per obstacle, in this order: radius, then the n centre coordinates; a draw that touches an
// excluded ball, or comes within obstacles.random.min_gap of an obstacle already placed (2 r_a
// makes Assumption 4 hold at t = 0), is redrawn
// (radius and centre again), at most 10000 times per obstacle. Once placed, its velocity is drawn:
// direction (2-D: one angle; 3-D: z and azimuth, uniform on the sphere), then speed. With
// obstacles.random.gap_horizon > 0 the velocity is drawn inside each attempt instead, and the
// attempt also fails when the closest approach to an obstacle already placed within
// [0, gap_horizon] (constant velocities) is below min_gap: Assumption 4 over the whole run.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "stt/scenario.hpp"

namespace stt {
namespace {

constexpr int kMaxDrawsPerObstacle = 10000;
constexpr double kTwoPi = 6.28318530717958647692;

// Uniform on [0, 1): the top 53 bits of one draw, exactly representable as a double.
double UnitDraw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform on [lo, hi).
double UniformDraw(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * UnitDraw(rng);
}

// A unit vector of uniformly random direction in n = 2 or 3 dimensions.
Vec RandomDirection(std::mt19937_64& rng, int n) {
  Vec direction(n);
  if (n == 2) {
    const double angle = kTwoPi * UnitDraw(rng);
    direction << std::cos(angle), std::sin(angle);
  } else {
    // Archimedes: z uniform on [-1, 1] and an independent uniform azimuth give a uniform point on
    // the sphere.
    const double z = UniformDraw(rng, -1.0, 1.0);
    const double azimuth = kTwoPi * UnitDraw(rng);
    const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
    direction << ring * std::cos(azimuth), ring * std::sin(azimuth), z;
  }
  return direction;
}

// Velocity with |v| <= speed_bound exactly: rounding in speed * direction can overshoot by an
// ulp, so shrink until the computed norm is within the bound.
Vec RandomVelocity(std::mt19937_64& rng, int n, double speed_bound) {
  const Vec direction = RandomDirection(rng, n);
  const double speed = speed_bound * UnitDraw(rng);
  Vec velocity = speed * direction;
  for (int i = 0; i < 8 && velocity.norm() > speed_bound; ++i) velocity *= 1.0 - 4.0 * 0x1.0p-53;
  // Subnormal bounds may not move under that factor; halving always ends (at worst at zero).
  while (velocity.norm() > speed_bound) velocity *= 0.5;
  return velocity;
}

// True when B(center, radius) touches B(keep_out_center, keep_out_radius).
bool Touches(const Vec& center, double radius, const Vec& keep_out_center, double keep_out_radius) {
  return (center - keep_out_center).norm() <= radius + keep_out_radius;
}

// Smallest surface gap ||(p_a - p_b) + (v_a - v_b) t|| - r_a - r_b over t in [0, horizon].
double ClosestGap(const Obstacle& a, const Obstacle& b, double horizon) {
  const Vec dp = a.center - b.center;
  const Vec dv = a.velocity - b.velocity;
  const double speed2 = dv.squaredNorm();
  const double t = speed2 > 0.0 ? std::clamp(-dp.dot(dv) / speed2, 0.0, horizon) : 0.0;
  return (dp + t * dv).norm() - a.radius - b.radius;
}

}  // namespace

std::vector<Obstacle> InitialObstacles(const Scenario& scenario) {
  const ObstacleConfig& config = scenario.obstacles;
  std::vector<Obstacle> obstacles;
  std::int32_t next_id = 0;
  for (const ExplicitObstacle& e : config.list) {
    Obstacle o;
    o.id = next_id++;
    o.center = e.center;
    o.velocity = e.velocity;
    o.radius = e.radius;
    o.members = 1;
    obstacles.push_back(o);
  }
  if (!config.random || config.random->count <= 0) return obstacles;

  const RandomObstacles& r = *config.random;
  const int n = scenario.dimension;
  // A loaded scenario always passes these; a hand-built one might not, and drawing from it would
  // loop forever or index out of range.
  if (n != 2 && n != 3) {
    throw ScenarioError("task.initial.center",
                        "dimension " + std::to_string(n) + " is out of range: must be 2 or 3");
  }
  if (!(config.speed_bound >= 0.0) || !std::isfinite(config.speed_bound)) {
    throw ScenarioError("obstacles.speed_bound", std::to_string(config.speed_bound) +
                                                     " is out of range: must be finite and >= 0");
  }
  if (r.region_min.size() != n || r.region_max.size() != n ||
      !(r.region_min.array() < r.region_max.array()).all() || !AllFinite(r.region_min) ||
      !AllFinite(r.region_max)) {
    throw ScenarioError("obstacles.random.region", "must hold finite min and max of dimension " +
                                                       std::to_string(n) + " with min < max");
  }
  if (!(r.radius_min > 0.0) || !(r.radius_min <= r.radius_max) || !std::isfinite(r.radius_max)) {
    throw ScenarioError("obstacles.random.radius",
                        "[" + std::to_string(r.radius_min) + ", " + std::to_string(r.radius_max) +
                            "] is out of range: must satisfy 0 < min <= max");
  }
  // The tube starts as B(s, r_max) and ends in B(eta, r_max), and its centre keeps r_min from
  // every unsafe set: an obstacle within r_max + r_min of s or eta would make the task
  // infeasible at t = 0 by construction.
  const double keep_out = scenario.tube.r_max + scenario.tube.r_min;
  const double separation = r.min_gap;
  const Vec& start = scenario.initial_set.center;
  const Vec& target = scenario.target_set.center;
  std::mt19937_64 rng(r.seed);
  obstacles.reserve(obstacles.size() + static_cast<std::size_t>(r.count));
  for (int k = 0; k < r.count; ++k) {
    Obstacle o;
    o.id = next_id++;
    o.members = 1;
    o.center = Vec(n);
    bool placed = false;
    for (int attempt = 0; attempt < kMaxDrawsPerObstacle && !placed; ++attempt) {
      o.radius = UniformDraw(rng, r.radius_min, r.radius_max);
      for (int i = 0; i < n; ++i) o.center(i) = UniformDraw(rng, r.region_min(i), r.region_max(i));
      placed = !Touches(o.center, o.radius, start, keep_out) &&
               !Touches(o.center, o.radius, target, keep_out) &&
               (separation <= 0.0 ||
                std::none_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& other) {
                  return Touches(o.center, o.radius + separation, other.center, other.radius);
                }));
      if (placed && r.gap_horizon > 0.0) {
        o.velocity = RandomVelocity(rng, n, config.speed_bound);
        placed = std::none_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& other) {
          return ClosestGap(o, other, r.gap_horizon) < separation;
        });
      }
    }
    if (!placed) {
      throw ScenarioError("obstacles.random",
                          "could not place random obstacle " + std::to_string(k) + " of " +
                              std::to_string(r.count) + " in " +
                              std::to_string(kMaxDrawsPerObstacle) +
                              " draws: every draw touched B(s, r_max + r_min), "
                              "B(eta, r_max + r_min) or came within min_gap of another obstacle "
                              "(within gap_horizon); "
                              "enlarge obstacles.random.region or lower the count");
    }
    if (!(r.gap_horizon > 0.0)) o.velocity = RandomVelocity(rng, n, config.speed_bound);
    obstacles.push_back(o);
  }
  return obstacles;
}

}  // namespace stt
