#include "sampler.hpp"

#include "stt/bounded_transform.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace stt::campaign {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, as the quadrotor plant (common/plant)
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxAttempts = 100000;
constexpr int kMaxObstacleDraws = 1000;
constexpr double kPlaceholderTau = 1e12;  // N or N m

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform draws from std::mt19937_64 mapped to doubles here, so a seed gives the same numbers
// with every standard library.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : rng_(seed) {}
  double Unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double In(const Range& r) { return r.lo + (r.hi - r.lo) * Unit(); }
  int Integer(int lo, int hi) {  // [lo, hi]
    const auto span = static_cast<std::uint64_t>(hi - lo + 1);
    return lo + static_cast<int>(rng_() % span);
  }
  std::uint64_t Seed() { return rng_(); }
  Vec Direction(int n) {
    Vec d(n);
    if (n == 2) {
      const double angle = 2.0 * kPi * Unit();
      d << std::cos(angle), std::sin(angle);
    } else {  // Archimedes: z uniform in [-1, 1] and a uniform azimuth
      const double z = 2.0 * Unit() - 1.0;
      const double azimuth = 2.0 * kPi * Unit();
      const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
      d << ring * std::cos(azimuth), ring * std::sin(azimuth), z;
    }
    return d;
  }
  // Uniform in the ball of `radius` around the origin.
  Vec InBall(int n, double radius) {
    return Direction(n) * (radius * std::pow(Unit(), 1.0 / static_cast<double>(n)));
  }

 private:
  std::mt19937_64 rng_;
};

SamplerRanges PlanarRanges() {
  SamplerRanges r;
  r.unit = "m";
  r.start_coordinate = {-3.0, 3.0};
  r.distance = {2.0, 5.0};
  r.set_radius_factor = {1.0, 2.0};
  r.x0_offset_factor = {0.0, 0.5};
  r.v0_factor = {-0.5, 0.5};
  r.acting_radius = {0.3, 0.8};
  r.r_max_factor = {0.6, 1.0};
  r.r_min_factor = {0.5, 1.0};
  r.nu = {10.0, 100.0};
  r.epsilon = {0.05, 0.5};
  r.k1 = {0.1, 0.5};
  r.k2_excess = {0.02, 0.3};
  r.k3 = {0.02, 0.3};
  r.obstacle_speed = {0.0, 0.15};
  r.p_v = {0.05, 0.3};
  r.q_v_factor = {0.05, 0.8};
  r.mu_v = {0.1, 2.0};
  r.psi_a = {0.5, 2.5};
  r.v_bar_factor = {0.9, 1.5};
  r.mass_low = {0.5, 5.0};
  r.mass_spread = {1.0, 2.0};
  r.damping_bound = {0.0, 1.0};
  r.disturbance_bound = {0.0, 0.5};
  r.tau_margin = {0.95, 4.0};
  r.obstacles_max = 6;
  r.obstacle_radius = {0.05, 0.4};
  r.region_margin = 1.0;
  r.default_duration_cap = 90.0;
  return r;
}

SamplerRanges QuadrotorRanges() {
  SamplerRanges r = PlanarRanges();
  r.mass_low = {0.1, 2.0};
  return r;
}

SamplerRanges SpacecraftRanges() {
  SamplerRanges r;
  r.unit = "rad";
  r.start_coordinate = {-1.0, 1.0};
  r.start_psi = {-0.4, 0.4};
  r.distance = {0.8, 1.5};
  r.set_radius_factor = {1.0, 2.0};
  r.x0_offset_factor = {0.0, 0.5};
  r.v0_factor = {-0.5, 0.5};
  // Smaller than the other plants' so that obstacles fit beside the path with their acting
  // regions inside the |psi| <= psi_limit domain the certificate requires (DrawObstacles).
  r.acting_radius = {0.2, 0.45};
  r.r_max_factor = {0.6, 1.0};
  r.r_min_factor = {0.5, 1.0};
  r.nu = {10.0, 100.0};
  r.epsilon = {0.05, 0.5};
  r.k1 = {0.02, 0.08};
  r.k2_excess = {0.005, 0.03};
  r.k3 = {0.005, 0.03};
  r.obstacle_speed = {0.0, 0.01};
  r.p_v = {0.005, 0.03};
  r.q_v_factor = {0.05, 0.8};
  r.mu_v = {0.1, 1.0};
  r.psi_a = {0.5, 2.5};
  r.v_bar_factor = {0.9, 1.5};
  r.mass_low = {0.5, 2.0};
  // At most 2: any J_i in [J_low, 2 J_low] satisfies the triangle inequality of a rigid body
  // (J_i <= J_j + J_k), which the plant requires.
  r.mass_spread = {1.0, 2.0};
  r.damping_bound = {0.0, 0.05};
  r.disturbance_bound = {0.0, 0.01};
  r.tau_margin = {0.95, 4.0};
  r.obstacles_max = 3;
  r.obstacle_radius = {0.05, 0.3};
  r.region_margin = 0.8;
  r.psi_limit = 1.4;
  r.default_duration_cap = 150.0;
  return r;
}

bool Touches(const Vec& center, double radius, const Vec& other, double other_radius) {
  return (center - other).norm() <= radius + other_radius;
}

// The obstacles of one draw: radius, centre in the region, velocity of uniform direction and
// speed in [0, v_o]; each redrawn (up to kMaxObstacleDraws times) while it touches the keep-out
// balls B(s, r_max + r_min), B(eta, r_max + r_min) at t = 0 (as obstacles.random does: a set
// there makes the task infeasible at t = 0 by construction) or comes within 2 r_a of an earlier
// one during [0, duration] (Assumption 4 over the whole run). Empty optional: not placeable.
std::optional<std::vector<ExplicitObstacle>> DrawObstacles(Draws& draws, const SamplerRanges& r,
                                                           const Scenario& s, double duration,
                                                           std::int64_t& redraws) {
  const int n = s.dimension;
  const int count = draws.Integer(0, r.obstacles_max);
  Vec lo = s.initial_set.center.cwiseMin(s.target_set.center).array() - r.region_margin;
  Vec hi = s.initial_set.center.cwiseMax(s.target_set.center).array() + r.region_margin;
  const double keep_out = s.tube.r_max + s.tube.r_min;
  const double gap = 2.0 * s.tube.acting_radius;
  std::vector<ExplicitObstacle> placed;
  for (int k = 0; k < count; ++k) {
    bool ok = false;
    for (int attempt = 0; attempt < kMaxObstacleDraws && !ok; ++attempt) {
      ExplicitObstacle o;
      o.radius = draws.In(r.obstacle_radius);
      o.center = Vec(n);
      for (int i = 0; i < n; ++i) o.center(i) = draws.In({lo(i), hi(i)});
      o.velocity = draws.Direction(n) * (s.obstacles.speed_bound * draws.Unit());
      // Rounding in speed * direction can overshoot the bound by an ulp.
      while (o.velocity.norm() > s.obstacles.speed_bound) o.velocity *= 1.0 - 1e-15;
      // Where the scenario states a domain (the spacecraft's |psi| window), the set's acting
      // region, swept over the run, and a tube ball around it stay inside: otherwise the
      // certificate refuses the draw (domain[i], docs/CERTIFICATE.md) and most multi-set draws go.
      if (s.bounds.domain_lower.size() == n && s.bounds.domain_upper.size() == n) {
        const Vec end = o.center + duration * o.velocity;
        const double reach = ActingRegionRadius(s.tube, o.radius) + s.tube.r_max;
        const bool inside =
            (o.center.cwiseMin(end).array() - reach >= s.bounds.domain_lower.array()).all() &&
            (o.center.cwiseMax(end).array() + reach <= s.bounds.domain_upper.array()).all();
        if (!inside) {
          ++redraws;
          continue;
        }
      }
      ok = !Touches(o.center, o.radius, s.initial_set.center, keep_out) &&
           !Touches(o.center, o.radius, s.target_set.center, keep_out) &&
           std::all_of(placed.begin(), placed.end(), [&](const ExplicitObstacle& other) {
             return MinimumGapOverRun(o, other, duration) >= gap;
           });
      if (ok) {
        placed.push_back(o);
      } else {
        ++redraws;
      }
    }
    if (!ok) return std::nullopt;
  }
  return placed;
}

// One design, plant and task (not yet checked by the certificate). Empty: obstacles not placeable.
std::optional<Scenario> DrawScenario(Draws& draws, CampaignPlant plant, const SamplerRanges& r,
                                     double duration, std::int64_t& obstacle_redraws,
                                     CampaignDraw& family) {
  const bool spacecraft = plant == CampaignPlant::kSpacecraft;
  const int n = plant == CampaignPlant::kPlanar ? 2 : 3;
  Scenario s;
  s.dimension = n;
  s.method = Method::kInputConstrained;

  // Tube (first: the task's radii are multiples of r_max).
  TubeParameters& t = s.tube;
  t.acting_radius = draws.In(r.acting_radius);
  t.r_max = t.acting_radius * draws.In(r.r_max_factor);
  t.r_min = t.r_max * draws.In(r.r_min_factor);
  t.nu = draws.In(r.nu);
  t.epsilon = draws.In(r.epsilon);
  s.obstacles.speed_bound = draws.In(r.obstacle_speed);
  t.k1 = draws.In(r.k1);
  t.k2 = s.obstacles.speed_bound + draws.In(r.k2_excess);
  t.k3 = draws.In(r.k3);

  // Task.
  Vec start(n);
  Vec target(n);
  // Geometry only, redrawn until it holds (not a refusal): S and T disjoint (a task that starts in
  // T has nothing to reach) and, for the spacecraft, psi of s and eta in its window.
  for (;;) {
    for (int i = 0; i < n; ++i) start(i) = draws.In(r.start_coordinate);
    if (spacecraft) start(2) = draws.In(r.start_psi);
    target = start + draws.Direction(n) * draws.In(r.distance);
    s.initial_set = Ball{start, t.r_max * draws.In(r.set_radius_factor)};
    s.target_set = Ball{target, t.r_max * draws.In(r.set_radius_factor)};
    const bool disjoint = (target - start).norm() > s.initial_set.radius + s.target_set.radius;
    const bool psi_inside =
        !spacecraft || (target(2) >= r.start_psi.lo && target(2) <= r.start_psi.hi);
    if (disjoint && psi_inside) break;
  }
  t.start = start;
  t.target = target;
  t.target_radius = s.target_set.radius;

  // Controller.
  ControllerParameters& c = s.controller;
  c.p_v = Vec(n);
  c.q_v = Vec(n);
  for (int i = 0; i < n; ++i) {
    c.p_v(i) = draws.In(r.p_v);
    c.q_v(i) = c.p_v(i) * draws.In(r.q_v_factor);
  }
  c.mu_v = draws.In(r.mu_v);
  c.psi_a = draws.In(r.psi_a);
  const TubeRateBounds rates = ComputeTubeRateBounds(t.k1, t.k2, t.k3, s.obstacles.speed_bound);
  c.v_max = (c.p_v.norm() + rates.center_rate + rates.radius_rate) * draws.In(r.v_bar_factor);

  // Designer's bounds, then the plant inside them.
  PlantBounds& b = s.bounds;
  PlantConfig& p = s.plant;
  const double mass_low = draws.In(r.mass_low);
  const double mass_high = mass_low * draws.In(r.mass_spread);
  const double damping_high = draws.In(r.damping_bound);
  family.mass_low = mass_low;
  family.mass_high = mass_high;
  family.damping_high = damping_high;
  b.m_lower = 1.0 / mass_high;  // M^-1 tau_bar >= tau_bar / m_high
  b.m_i = 1.0 / mass_low;       // |M^-1 d| <= d_bar / m_low
  // tau_max is set from the certificate's requirement once the design is complete
  // (DrawCertifiedScenario); until then it is a bound every requirement meets.
  b.tau_max = Vec::Constant(n, kPlaceholderTau);
  b.d_max = Vec(n);
  family.tau_margin = Vec(n);
  for (int i = 0; i < n; ++i) {
    b.d_max(i) = draws.In(r.disturbance_bound);
    family.tau_margin(i) = draws.In(r.tau_margin);
  }
  if (spacecraft) {
    // The certificate's own V_M bound (stt/feasibility.hpp) over the attitudes the domain allows;
    // phi and theta do not enter it, so their range is left wide open.
    b.vm_max =
        SpacecraftVmBound(mass_low, mass_high, damping_high, c.v_max + c.p_v.norm(), r.psi_limit);
    constexpr double kUnrestrictedAngle = 1000.0;  // rad
    b.domain_lower = Vec::Constant(3, -kUnrestrictedAngle);
    b.domain_upper = Vec::Constant(3, kUnrestrictedAngle);
    b.domain_lower(2) = -r.psi_limit;
    b.domain_upper(2) = r.psi_limit;
  } else {
    // V_M = -(damping v + m g e_z) / m and |v_i| <= v_bar + p_v,i inside the funnel.
    b.vm_max = Vec(n);
    for (int i = 0; i < n; ++i) {
      b.vm_max(i) = damping_high * (c.v_max + c.p_v(i)) / mass_low;
      if (plant == CampaignPlant::kQuadrotor && i == 2) b.vm_max(i) += kGravity;
    }
  }

  p.model = spacecraft ? PlantModel::kSpacecraft
                       : (plant == CampaignPlant::kPlanar ? PlantModel::kPlanarBody
                                                          : PlantModel::kQuadrotor);
  if (spacecraft) {
    p.inertia.resize(3);
    for (int i = 0; i < 3; ++i) p.inertia(i) = draws.In({mass_low, mass_high});
  } else {
    p.mass = draws.In({mass_low, mass_high});
  }
  p.damping = draws.In({0.0, damping_high});
  p.disturbance.bound = Vec(n);
  for (int i = 0; i < n; ++i) p.disturbance.bound(i) = b.d_max(i) * draws.Unit();
  p.disturbance.seed = draws.Seed();
  p.x0 = start + draws.InBall(n, t.r_max * draws.In(r.x0_offset_factor));
  p.v0 = Vec(n);
  for (int i = 0; i < n; ++i) p.v0(i) = c.p_v(i) * draws.In(r.v0_factor);

  s.sim.dt = 0.001;
  s.sim.duration = duration;
  s.sim.clock = ClockMode::kLockstep;
  s.sim.settle_time = 5.0;
  s.obstacles.measurement_noise = 0.0;
  s.obstacles.measurement_seed = 1;

  std::optional<std::vector<ExplicitObstacle>> obstacles =
      DrawObstacles(draws, r, s, duration, obstacle_redraws);
  if (!obstacles) return std::nullopt;
  s.obstacles.list = std::move(*obstacles);
  return s;
}

}  // namespace

const char* ToString(CampaignPlant plant) {
  switch (plant) {
    case CampaignPlant::kPlanar:
      return "planar";
    case CampaignPlant::kQuadrotor:
      return "quadrotor";
    case CampaignPlant::kSpacecraft:
      return "spacecraft";
  }
  return "?";
}

std::optional<CampaignPlant> PlantFromString(const std::string& name) {
  for (const CampaignPlant p :
       {CampaignPlant::kPlanar, CampaignPlant::kQuadrotor, CampaignPlant::kSpacecraft}) {
    if (name == ToString(p)) return p;
  }
  return std::nullopt;
}

const SamplerRanges& RangesFor(CampaignPlant plant) {
  static const SamplerRanges kPlanar = PlanarRanges();
  static const SamplerRanges kQuadrotor = QuadrotorRanges();
  static const SamplerRanges kSpacecraft = SpacecraftRanges();
  switch (plant) {
    case CampaignPlant::kPlanar:
      return kPlanar;
    case CampaignPlant::kQuadrotor:
      return kQuadrotor;
    case CampaignPlant::kSpacecraft:
      return kSpacecraft;
  }
  throw std::logic_error("unknown campaign plant");
}

double MinimumGapOverRun(const ExplicitObstacle& a, const ExplicitObstacle& b, double duration_s) {
  const Vec p = a.center - b.center;
  const Vec v = a.velocity - b.velocity;
  const double vv = v.squaredNorm();
  const double t = vv > 0.0 ? std::clamp(-p.dot(v) / vv, 0.0, duration_s) : 0.0;
  return (p + t * v).norm() - a.radius - b.radius;
}

CampaignDraw DrawCertifiedScenario(CampaignPlant plant, std::uint64_t campaign_seed,
                                   std::int64_t index, double duration_s, TimeModel time_model) {
  const SamplerRanges& r = RangesFor(plant);
  CampaignDraw draw;
  draw.index = index;
  draw.draw_seed = SplitMix64(SplitMix64(campaign_seed) ^ static_cast<std::uint64_t>(index));
  Draws draws(draw.draw_seed);
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    std::optional<Scenario> s =
        DrawScenario(draws, plant, r, duration_s, draw.obstacle_redraws, draw);
    if (!s) {
      ++draw.refusals["obstacles: not placeable"];
      continue;
    }
    s->name = std::string("campaign_") + ToString(plant) + "_" + std::to_string(campaign_seed) +
              "_" + std::to_string(index);
    // First pass with the placeholder tau_max: every condition but tau_bar and the sampled-data
    // rows (both depend on tau_max), and the required tau (which does not). Second pass: the
    // verdict on the drawn tau_max.
    const FeasibilityReport first = CheckScenarioFeasibility(*s, TimeModel::kContinuous);
    if (!first.feasible()) {
      ++draw.refusals["certificate: " + first.first_failure()->name];
      continue;
    }
    s->bounds.tau_max = first.required_tau.cwiseProduct(draw.tau_margin);
    FeasibilityReport report = CheckScenarioFeasibility(*s, time_model);
    if (!report.feasible()) {
      ++draw.refusals["certificate: " + report.first_failure()->name];
      continue;
    }
    draw.scenario = std::move(*s);
    draw.report = std::move(report);
    draw.attempts = attempt;
    return draw;
  }
  throw std::runtime_error("no certified draw in " + std::to_string(kMaxAttempts) +
                           " attempts for run " + std::to_string(index));
}

}  // namespace stt::campaign
