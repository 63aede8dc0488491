#include "stt/tube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stt/controller.hpp"
#include "stt/feasibility.hpp"
#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MakeObstacle;
using test::MobileRobot2DTube;
using test::V2;
using test::V3;

Vec RandomUnit(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = g(rng);
  return v / v.norm();
}

TEST(SignedCubeRoot, KeepsTheSignOfEachComponent) {
  const Vec r = SignedCubeRoot(V3(8.0, -27.0, 0.0));
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_DOUBLE_EQ(r[1], -3.0);
  EXPECT_DOUBLE_EQ(r[2], 0.0);
}

TEST(Gamma, MatchesAHandComputedValue) {
  // c - eta = [8, -1]: cube roots [2, -1], norm^2 5, eps 1: gamma = -[2, -1] / sqrt(6).
  const Vec g = Gamma(V2(9.0, 0.0), V2(1.0, 1.0), 1.0);
  EXPECT_NEAR(g[0], -2.0 / std::sqrt(6.0), 1e-15);
  EXPECT_NEAR(g[1], 1.0 / std::sqrt(6.0), 1e-15);
}

TEST(Gamma, HasNormBelowOneAndPointsAtTheTargetForRandomInputs) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 100000; ++i) {
    const int n = 2 + i % 2;
    Vec c(n), eta(n);
    for (int k = 0; k < n; ++k) {
      c[k] = u(rng);
      eta[k] = u(rng);
    }
    const Vec g = Gamma(c, eta, 0.1);
    ASSERT_LT(g.norm(), 1.0);
    ASSERT_LE(g.dot(c - eta), 0.0);
  }
}

TEST(TangentDirection, IsAUnitVectorOrthogonalToMForRandomDirections) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100000; ++i) {
    const int n = 2 + i % 2;
    Vec m = RandomUnit(rng, n);
    if (i % 1000 == 0 && n == 3) m = V3(0.0, 0.0, (i % 2000) ? 1.0 : -1.0);  // the poles too
    const Vec v = TangentDirection(m);
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    ASSERT_NEAR(v.dot(m), 0.0, 1e-12);
  }
}

TEST(TangentDirection, RotatesCounterClockwiseInTwoDimensionsAndIsContinuous) {
  const Vec v = TangentDirection(V2(1.0, 0.0));
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 10000; ++i) {
    const Vec m = RandomUnit(rng, 2);
    const Vec m2 = (m + 1e-6 * RandomUnit(rng, 2)).normalized();
    ASSERT_LT((TangentDirection(m) - TangentDirection(m2)).norm(), 1e-5);
  }
}

TEST(TangentDirection, IsContinuousInThreeDimensionsAwayFromTheVerticalAxis) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 10000; ++i) {
    const Vec m = RandomUnit(rng, 3);
    if (std::hypot(m[0], m[1]) < 0.1) continue;
    const Vec m2 = (m + 1e-6 * RandomUnit(rng, 3)).normalized();
    ASSERT_LT((TangentDirection(m) - TangentDirection(m2)).norm(), 1e-4);
  }
}

TEST(SmoothMinRadius, MatchesEquationRadSolAtHandPickedValues) {
  // r = -(1/nu) ln(e^{-nu r_max} + e^{-nu d1}); with d1 = r_max: r = r_max - ln 2 / nu.
  EXPECT_NEAR(SmoothMinRadius(0.45, 0.45, 50.0).radius, 0.45 - std::log(2.0) / 50.0, 1e-15);
  EXPECT_NEAR(SmoothMinRadius(0.45, 0.45, 50.0).weight, 0.5, 1e-15);
  const double literal = -std::log(std::exp(-50.0 * 0.45) + std::exp(-50.0 * 0.6)) / 50.0;
  EXPECT_NEAR(SmoothMinRadius(0.45, 0.6, 50.0).radius, literal, 1e-15);
  EXPECT_EQ(SmoothMinRadius(0.45, std::numeric_limits<double>::infinity(), 50.0).radius, 0.45);
}

// The log-sum-exp form: for nu d1 beyond ~745 the literal e^{-nu d1} underflows to 0 (and ln 0).
TEST(SmoothMinRadius, NeitherUnderflowsForALargeNuNorHidesANaN) {
  EXPECT_DOUBLE_EQ(SmoothMinRadius(0.45, 0.4, 2000.0).radius,
                   0.4 - std::log1p(std::exp(-100.0)) / 2000.0);
  EXPECT_DOUBLE_EQ(SmoothMinRadius(0.45, 0.4, 1e9).radius, 0.4);
  EXPECT_DOUBLE_EQ(SmoothMinRadius(0.45, 0.4, 1e9).weight, 1.0);
  EXPECT_DOUBLE_EQ(SmoothMinRadius(0.45, 0.5, 1e9).weight, 0.0);
  EXPECT_TRUE(std::isnan(SmoothMinRadius(0.45, std::nan(""), 50.0).radius));
}

TEST(SmoothMinRadius, StaysBelowMinOfRMaxAndD1AndAboveZeroForRandomInputs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double r_min = 0.05 + 0.5 * u(rng);
    const double r_max = r_min + 0.5 * u(rng);
    const double nu = std::log(2.0) / r_min * (1.0 + 1e-3 + 100.0 * u(rng));
    const double d1 = r_min + 5.0 * u(rng) * u(rng);  // Theorem 1 (ii): d1 >= r_min
    const RadiusResult r = SmoothMinRadius(r_max, d1, nu);
    ASSERT_LE(r.radius, std::min(r_max, d1));
    ASSERT_GT(r.radius, 0.0) << "r_min " << r_min << " r_max " << r_max << " nu " << nu;
    ASSERT_GE(r.weight, 0.0);
    ASSERT_LE(r.weight, 1.0);
    // dr/dd1 = weight (eqn:radius_dynamics), checked by central differences.
    const double h = 1e-7;
    const double fd =
        (SmoothMinRadius(r_max, d1 + h, nu).radius - SmoothMinRadius(r_max, d1 - h, nu).radius) /
        (2 * h);
    ASSERT_NEAR(fd, r.weight, 1e-5);
  }
}

TEST(TubeGenerator, FollowsGammaWhenNoUnsafeSetIsWithinTheActingRadius) {
  const TubeGenerator tube(MobileRobot2DTube());
  const TubeState s = tube.initial_state();
  const std::vector<Obstacle> far = {MakeObstacle(0, V2(10.0, 10.0), 0.2, V2(0.0, 0.0))};
  const TubeSample out = tube.evaluate(s, far);
  EXPECT_EQ(out.mode, TubeMode::kGoal);
  const Vec expected = 0.06 * Gamma(V2(0.0, -0.3), V2(3.0, 3.0), 0.1);
  EXPECT_NEAR((out.center_rate - expected).norm(), 0.0, 1e-15);
  EXPECT_EQ(out.nearest_obstacle, 0);
}

TEST(TubeGenerator, BlendsGoalAndAvoidanceTermsInsideTheActingRadius) {
  const TubeGenerator tube(MobileRobot2DTube());
  // Obstacle 0.9 m to the right of c: d1 = 0.9 - 0.2 = 0.7, d = 0.3, lambda = 0.6.
  const TubeState s{0.0, V2(1.0, 1.0)};
  const std::vector<Obstacle> near = {MakeObstacle(4, V2(1.9, 1.0), 0.2, V2(-0.01, 0.0))};
  const TubeSample out = tube.evaluate(s, near);
  ASSERT_EQ(out.mode, TubeMode::kAvoid);
  const double lambda = 0.6;
  const Vec m = V2(-1.0, 0.0);
  const Vec v = V2(0.0, -1.0);  // m rotated +90 degrees
  const Vec expected =
      lambda * 0.06 * Gamma(s.center, V2(3.0, 3.0), 0.1) + (1 - lambda) * (0.03 * m + 0.03 * v);
  EXPECT_NEAR((out.center_rate - expected).norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.nearest_distance, 0.7, 1e-15);
  const RadiusResult r = SmoothMinRadius(0.45, 0.7, 50.0);
  EXPECT_DOUBLE_EQ(out.radius, r.radius);
  EXPECT_NEAR(out.radius_rate, r.weight * m.dot(out.center_rate - V2(-0.01, 0.0)), 1e-15);
}

TEST(TubeGenerator, RejectsParametersOutOfRangeNamingThem) {
  TubeParameters p = MobileRobot2DTube();
  p.nu = -1.0;
  try {
    TubeGenerator tube(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tube.nu = -1"), std::string::npos) << e.what();
  }
}

// Lemma lem:STT_bound over random tube/obstacle configurations in 2-D and 3-D.
TEST(TubeGenerator, RatesStayWithinLemmaSttBoundForRandomConfigurations) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const int n = 2 + i % 2;
    TubeParameters p;
    p.start = Vec::Zero(n);
    p.target = 5.0 * RandomUnit(rng, n);
    p.target_radius = 1.0;
    p.k1 = 0.01 + u(rng);
    p.k2 = 0.01 + u(rng);
    p.k3 = u(rng);
    p.epsilon = 0.01 + u(rng);
    p.acting_radius = 0.1 + u(rng);
    p.r_min = 0.05 + 0.5 * u(rng);
    p.r_max = p.r_min + 0.3 * u(rng);
    p.nu = std::log(2.0) / p.r_min + 100 * u(rng);
    const TubeGenerator tube(p);
    const double v_o = 0.5 * p.k2 * u(rng);
    const TubeRateBounds bound = ComputeTubeRateBounds(p.k1, p.k2, p.k3, v_o);
    const TubeState s{0.0, 3.0 * u(rng) * RandomUnit(rng, n)};
    // One unsafe set somewhere with d >= 0 (Theorem 1 (ii) keeps the centre there).
    const double r_o = 0.05 + 0.5 * u(rng);
    const double dist = r_o + p.r_min + 1.5 * p.acting_radius * u(rng);
    const std::vector<Obstacle> obs = {MakeObstacle(1, s.center + dist * RandomUnit(rng, n), r_o,
                                                    v_o * u(rng) * RandomUnit(rng, n))};
    const TubeSample out = tube.evaluate(s, obs);
    ASSERT_LE(out.center_rate.norm(), bound.center_rate * (1 + 1e-12));
    ASSERT_LE(std::fabs(out.radius_rate), bound.radius_rate * (1 + 1e-12));
    ASSERT_GT(out.radius, 0.0);
    ASSERT_LE(out.radius, std::min(p.r_max, out.nearest_distance));
  }
}

TEST(MergeCloseObstacles, ReplacesTwoCloseBallsByTheSmallestBallEnclosingBoth) {
  const std::vector<Obstacle> obs = {MakeObstacle(3, V2(0.0, 0.0), 0.2, V2(0.0, 0.0)),
                                     MakeObstacle(1, V2(1.0, 0.0), 0.3, V2(0.0, 0.0)),
                                     MakeObstacle(7, V2(10.0, 0.0), 0.3, V2(0.0, 0.0))};
  // Gap between the first two: 1.0 - 0.5 = 0.5 < 2 r_a = 1.0: merged; the third is far.
  const MergeResult m = MergeCloseObstacles(obs, 0.5);
  ASSERT_EQ(m.merges, 1);
  ASSERT_EQ(m.obstacles.size(), 2u);
  const Obstacle& merged = m.obstacles[0];
  EXPECT_EQ(merged.id, 1);
  EXPECT_EQ(merged.members, 2);
  EXPECT_NEAR(merged.radius, 0.75, 1e-15);  // (1.0 + 0.2 + 0.3) / 2
  EXPECT_NEAR(merged.center[0], 0.55, 1e-15);
  EXPECT_EQ(MergeCloseObstacles(obs, 0.2).merges, 0);  // 2 r_a = 0.4 < 0.5: separate
}

TEST(MergeCloseObstacles, LeavesBallsSeparatedByTwoActingRadiiAndEnclosesEveryOriginal) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + trial % 2;
    std::vector<Obstacle> obs;
    const int count = 1 + trial % 30;
    for (int j = 0; j < count; ++j) {
      Vec c(n);
      for (int k = 0; k < n; ++k) c[k] = 10.0 * u(rng);
      obs.push_back(MakeObstacle(j, c, 0.05 + 0.3 * u(rng), Vec::Zero(n)));
    }
    const double r_a = 0.6 * u(rng);
    const MergeResult m = MergeCloseObstacles(obs, r_a);
    for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
      for (std::size_t j = i + 1; j < m.obstacles.size(); ++j) {
        const double gap = (m.obstacles[i].center - m.obstacles[j].center).norm() -
                           m.obstacles[i].radius - m.obstacles[j].radius;
        ASSERT_GE(gap, 2.0 * r_a);
      }
    }
    int members = 0;
    for (const Obstacle& merged : m.obstacles) members += merged.members;
    ASSERT_EQ(members, count);
    ASSERT_EQ(static_cast<int>(m.obstacles.size()) + m.merges, count);
    for (const Obstacle& o : obs) {
      bool enclosed = false;
      for (const Obstacle& merged : m.obstacles) {
        enclosed |= (o.center - merged.center).norm() + o.radius <= merged.radius + 1e-9;
      }
      ASSERT_TRUE(enclosed) << "obstacle " << o.id << " lost by the merge";
    }
  }
}

// Theorem 1 (ii)-(iii) in discrete time: integrating the centre with Euler steps while an unsafe
// set moves at up to v_o <= k2, often straight at the tube, keeps the centre r_min away (up to
// one step of motion) and the radius positive.
TEST(TubeGenerator, KeepsTheCentreClearOfAMovingUnsafeSetAndTheRadiusPositive) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 2;
    TubeParameters p = MobileRobot2DTube();
    p.start = Vec::Zero(n);
    p.target = Vec::Constant(n, 3.0);
    p.k1 = 0.2;
    p.k2 = 0.1;
    p.k3 = 0.1;
    const double v_o = 0.1 * u(rng);
    const TubeGenerator tube(p);
    const Vec on_path = (1.2 + 1.5 * u(rng)) * Vec::Constant(n, 1.0 / std::sqrt(n));
    const Vec heading = (-on_path.normalized() + 0.5 * RandomUnit(rng, n)).normalized();
    const Obstacle initial =
        MakeObstacle(0, on_path + 0.2 * RandomUnit(rng, n), 0.1 + 0.2 * u(rng), v_o * heading);
    TubeState s = tube.initial_state();
    const double dt = 0.01;
    const double tolerance =
        2 * dt * (ComputeTubeRateBounds(p.k1, p.k2, p.k3, v_o).center_rate + v_o);
    for (int k = 0; k < 4000; ++k) {
      Obstacle now = initial;
      now.center += s.t * now.velocity;
      const TubeSample out = tube.evaluate(s, {now});
      ASSERT_GT(out.radius, 0.0);
      ASSERT_LE(out.radius, out.nearest_distance);
      ASSERT_GE((s.center - now.center).norm() - now.radius, p.r_min - tolerance)
          << "trial " << trial << " t " << s.t;
      s = tube.advance(s, out, dt);
    }
  }
}

}  // namespace
}  // namespace stt

namespace stt {
namespace {

TEST(FindActingUnsafeSet, MergesOnlyTheSetsInsideTheActingRegion) {
  Vec c = Vec::Zero(2);
  auto ball = [](int id, double x, double y, double r) {
    return test::MakeObstacle(id, V2(x, y), r, V2(0.0, 0.0));
  };
  // r_min 0.4, r_a 0.5: a set acts when ||c - o|| - r_o <= 0.9. Sets 5 and 2 both act and
  // overlap, so the nearest (2) absorbs 5; set 1 acts too but stays 1.6 away.
  const std::vector<Obstacle> obs = {ball(5, 1.0, 0.0, 0.2), ball(2, 0.9, 0.3, 0.2),
                                     ball(9, 0.0, 3.0, 0.2), ball(4, 3.0, 3.0, 0.2),
                                     ball(1, -1.0, -0.3, 0.2)};
  const ActingUnsafeSet a = FindActingUnsafeSet(c, obs, 0.4, 0.5);
  ASSERT_TRUE(a.any);
  EXPECT_EQ(a.merges, 1);
  EXPECT_EQ(a.set.members, 2);
  EXPECT_EQ(a.set.id, 2);
  const double gap = std::hypot(0.1, 0.3);
  EXPECT_NEAR(a.set.radius, (gap + 0.4) / 2, 1e-15);  // encloses both
  EXPECT_EQ(a.crowded, 0);
  // Acting sets 2 r_a apart are left alone: the nearest one drives the centre.
  const ActingUnsafeSet apart = FindActingUnsafeSet(c, {obs[0], obs[4]}, 0.4, 0.5);
  EXPECT_EQ(apart.merges, 0);
  // ... and counted when they are closer than 2 r_a (here 0.6 apart, surfaces 0.2 apart).
  const ActingUnsafeSet crowded =
      FindActingUnsafeSet(c, {ball(5, 0.6, 0.0, 0.2), ball(2, 0.6, 0.6, 0.2)}, 0.4, 0.5);
  EXPECT_EQ(crowded.merges, 0);
  EXPECT_EQ(crowded.crowded, 1);
  EXPECT_EQ(apart.set.id, 5);
  EXPECT_NEAR(apart.d1, 0.8, 1e-15);
  EXPECT_EQ(apart.crowded, 0);
  EXPECT_EQ(a.acting_sets, 2);  // the merged pair and set 1
  EXPECT_EQ(apart.acting_sets, 2);
  EXPECT_EQ(crowded.acting_sets, 2);
  // A merge makes the absorbing loop pass twice; the crowded set is still counted once, and the
  // tube's sample carries the counts.
  const std::vector<Obstacle> three = {ball(6, 0.0, 0.9, 0.2), ball(3, 0.7, 0.0, 0.2),
                                       ball(8, 1.0, 0.0, 0.2)};
  const ActingUnsafeSet once = FindActingUnsafeSet(c, three, 0.4, 0.5);
  EXPECT_EQ(once.merges, 1);
  EXPECT_EQ(once.crowded, 1);
  EXPECT_EQ(once.acting_sets, 2);
  TubeParameters p = MobileRobot2DTube();
  p.start = c;
  const TubeGenerator tube(p);
  const TubeSample sample = tube.evaluate(tube.initial_state(), three);
  EXPECT_EQ(sample.merges, 1);
  EXPECT_EQ(sample.crowded, 1);
  EXPECT_EQ(sample.acting_sets, 2);
  EXPECT_FALSE(sample.lambda_clamped);
  // Nothing acting: the nearest set, unmerged.
  const ActingUnsafeSet far = FindActingUnsafeSet(c, {obs[2], obs[3]}, 0.4, 0.5);
  EXPECT_EQ(far.merges, 0);
  EXPECT_EQ(far.set.id, 9);
  EXPECT_NEAR(far.d1, 2.8, 1e-15);
  EXPECT_FALSE(FindActingUnsafeSet(c, {}, 0.4, 0.5).any);
  EXPECT_EQ(far.acting_sets, 0);
  EXPECT_EQ(FindActingUnsafeSet(c, {obs[0]}, 0.4, 0.5).acting_sets, 1);
}

}  // namespace
}  // namespace stt

// Assumption 4 in the closed loop: the tube, the controller and a unit-mass double integrator
// (x_dot = v, v_dot = tau), integrated with the lockstep order of the runners (tube, control,
// then one semi-implicit Euler step of dt), among static unsafe sets.
namespace stt {
namespace {

struct LoopStats {
  int steps = 0;
  int two_acting = 0;            // samples with acting_sets >= 2
  int crowded = 0;               // samples with crowded > 0
  int merged = 0;                // samples with merges > 0
  int clamped = 0;               // samples with lambda_clamped
  int tube_exits = 0;            // samples with ||x - c|| > r
  double max_eps = 0.0;          // max |eps_v|
  double max_tau = 0.0;          // max |tau_i| / tau_max_i
  double min_margin = 1e9;       // min over sets and samples of ||c - o|| - r_o - r_min
  double max_radius_drop = 0.0;  // largest r(t_k) - r(t_{k+1})
  bool reached = false;
};

DesignInputs Assumption4Design() {
  DesignInputs d;
  d.tube.start = V2(0.0, 0.0);
  d.tube.target = V2(4.0, 0.0);
  d.tube.target_radius = 0.5;
  d.tube.k1 = 0.2;
  d.tube.k2 = 0.1;
  d.tube.k3 = 0.1;
  d.tube.epsilon = 0.1;
  d.tube.acting_radius = 0.5;
  d.tube.r_max = 0.45;
  d.tube.r_min = 0.4;
  d.tube.nu = 50.0;
  d.controller.v_max = 0.5;
  d.controller.mu_v = 0.5;
  d.controller.p_v = V2(0.05, 0.05);
  d.controller.q_v = V2(0.01, 0.01);
  d.controller.psi_a = 1.0;
  d.bounds.tau_max = V2(4.0, 4.0);
  d.bounds.m_lower = 1.0;
  d.bounds.m_i = 1.0;
  d.bounds.d_max = V2(0.0, 0.0);
  d.bounds.vm_max = V2(0.0, 0.0);
  d.speed_bound = 0.0;
  d.initial_set = Ball{V2(0.0, 0.0), 0.5};
  d.target_set = Ball{V2(4.0, 0.0), 0.5};
  d.initial_state = PlantState{0.0, V2(0.0, 0.0), V2(0.0, 0.0)};
  d.sample_period = 1e-3;  // the loop below steps at dt = 1e-3 s
  return d;
}

LoopStats RunDoubleIntegrator(const DesignInputs& d, const std::vector<Obstacle>& obstacles,
                              double duration) {
  const TubeGenerator tube(d.tube);
  const InputConstrainedController controller(d.controller, d.bounds.tau_max);
  const double dt = 1e-3;
  TubeState s = tube.initial_state();
  PlantState x = d.initial_state;
  LoopStats out;
  double previous_radius = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k * dt <= duration; ++k) {
    s.t = x.t = k * dt;
    std::vector<Obstacle> now = obstacles;
    for (Obstacle& o : now) o.center += s.t * o.velocity;
    const TubeSample sample = tube.evaluate(s, now);
    const ControlOutput u = controller.compute(x, sample);
    ++out.steps;
    out.two_acting += sample.acting_sets >= 2;
    out.crowded += sample.crowded > 0;
    out.merged += sample.merges > 0;
    out.clamped += sample.lambda_clamped;
    out.tube_exits += (x.x - sample.center).norm() > sample.radius;
    out.max_eps = std::max(out.max_eps, u.eps_v.cwiseAbs().maxCoeff());
    out.max_tau =
        std::max(out.max_tau, u.tau.cwiseQuotient(d.bounds.tau_max).cwiseAbs().maxCoeff());
    for (const Obstacle& o : now) {
      out.min_margin =
          std::min(out.min_margin, (sample.center - o.center).norm() - o.radius - d.tube.r_min);
    }
    if (k > 0) out.max_radius_drop = std::max(out.max_radius_drop, previous_radius - sample.radius);
    previous_radius = sample.radius;
    out.reached = (x.x - d.target_set.center).norm() <= d.target_set.radius && sample.reached;
    x.v += dt * u.tau;
    x.x += dt * x.v;
    s = tube.advance(s, sample, dt);
  }
  return out;
}

// Lemma lem:STT_bound per step: |r(t_k) - r(t_{k+1})| <= r_bar dt, up to the Euler step's
// second-order term.
double RadiusStepBound(const DesignInputs& d) {
  const TubeRateBounds rates =
      ComputeTubeRateBounds(d.tube.k1, d.tube.k2, d.tube.k3, d.speed_bound);
  return rates.radius_rate * 1e-3 * 1.01;
}

// Two sets 2 r_a apart (Assumption 4 holds) on either side of the path: both act at once (the
// paper's text excludes it; the nearest one drives the centre, which the certificate covers since
// r_a > r_min), nothing is crowded, merged or clamped, and the certified loop stays in its tube.
TEST(TubeClosedLoop, TwoSetsTwoActingRadiiApartActAtOnceAndTheCertifiedLoopStaysInItsTube) {
  const DesignInputs d = Assumption4Design();
  ASSERT_TRUE(CheckFeasibility(d).feasible()) << CheckFeasibility(d).failure_message();
  const Vec z = Vec::Zero(2);
  const LoopStats s = RunDoubleIntegrator(
      d, {MakeObstacle(0, V2(2.0, 0.85), 0.3, z), MakeObstacle(1, V2(2.0, -0.85), 0.3, z)}, 40.0);
  EXPECT_GT(s.two_acting, 1000);
  EXPECT_EQ(s.crowded, 0);
  EXPECT_EQ(s.merged, 0);
  EXPECT_EQ(s.clamped, 0);
  EXPECT_EQ(s.tube_exits, 0);
  EXPECT_LT(s.max_eps, 1.0);
  EXPECT_LE(s.max_tau, 1.0);
  EXPECT_GE(s.min_margin, 0.0);
  EXPECT_LE(s.max_radius_drop, RadiusStepBound(d));
  EXPECT_TRUE(s.reached);
}

// Surfaces 0.9 apart < 2 r_a = 1.0 (Assumption 4 violated, not overlapping, so not merged): every
// sample in which both act says so.
TEST(TubeClosedLoop, SetsCloserThanTwoActingRadiiAreReportedCrowdedWhileBothAct) {
  const DesignInputs d = Assumption4Design();
  const Vec z = Vec::Zero(2);
  const LoopStats s = RunDoubleIntegrator(
      d, {MakeObstacle(0, V2(2.0, 0.75), 0.3, z), MakeObstacle(1, V2(2.0, -0.75), 0.3, z)}, 40.0);
  EXPECT_GT(s.crowded, 1000);
  EXPECT_EQ(s.crowded, s.two_acting);
  EXPECT_EQ(s.merged, 0);
}

// Two overlapping sets: the second one's entry into the acting region merges it with the first,
// the enclosing ball bulges towards the centre, d1 and so r(t) jump: the radius falls faster than
// Lemma lem:STT_bound allows, which is why a sample with merges > 0 is outside the certificate.
TEST(TubeClosedLoop, AMergeIsReportedAndMakesTheRadiusFallFasterThanLemma2Allows) {
  const DesignInputs d = Assumption4Design();
  const Vec z = Vec::Zero(2);
  const LoopStats s = RunDoubleIntegrator(
      d, {MakeObstacle(0, V2(2.0, 0.6), 0.25, z), MakeObstacle(1, V2(2.6, 0.6), 0.4, z)}, 40.0);
  EXPECT_GT(s.merged, 1000);
  EXPECT_GT(s.max_radius_drop, 5.0 * RadiusStepBound(d));
}

// An unsafe set faster than k2 heading at the tube (k2 > v_o fails, stt-check refuses): the
// centre is pushed inside the r_min margin, lambda is clamped, and the samples say so.
TEST(TubeClosedLoop, AnUnsafeSetFasterThanK2PushesTheCentreIntoTheMarginAndIsReportedClamped) {
  DesignInputs d = Assumption4Design();
  const LoopStats slow =
      RunDoubleIntegrator(d, {MakeObstacle(0, V2(3.0, 0.05), 0.3, V2(-0.08, 0.0))}, 40.0);
  EXPECT_EQ(slow.clamped, 0);
  EXPECT_GE(slow.min_margin, 0.0);
  const LoopStats fast =
      RunDoubleIntegrator(d, {MakeObstacle(0, V2(3.0, 0.05), 0.3, V2(-0.15, 0.0))}, 40.0);
  EXPECT_GT(fast.clamped, 100);
  EXPECT_LT(fast.min_margin, 0.0);
  d.speed_bound = 0.15;
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.first_failure()->name, "v_bar");  // r_bar grows with v_o
  bool k2_refused = false;
  for (const FeasibilityCondition& c : r.conditions) k2_refused |= c.name == "k2>v_o" && !c.holds;
  EXPECT_TRUE(k2_refused);
}

// members comes from the wire; a sum beyond int32 used to overflow (UBSan: signed overflow).
TEST(MergeCloseObstacles, SaturatesTheMembersCountInsteadOfOverflowing) {
  Obstacle a = MakeObstacle(0, V2(0.0, 0.0), 0.4, V2(0.0, 0.0));
  Obstacle b = MakeObstacle(1, V2(0.1, 0.0), 0.4, V2(0.0, 0.0));
  a.members = b.members = std::numeric_limits<std::int32_t>::max();
  const MergeResult merged = MergeCloseObstacles({a, b}, 0.5);
  ASSERT_EQ(merged.obstacles.size(), 1u);
  EXPECT_EQ(merged.obstacles[0].members, std::numeric_limits<std::int32_t>::max());
  a.members = 2;
  b.members = 3;
  EXPECT_EQ(MergeCloseObstacles({a, b}, 0.5).obstacles[0].members, 5);
}

}  // namespace
}  // namespace stt
