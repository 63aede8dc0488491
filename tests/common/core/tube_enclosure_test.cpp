// The tube enclosure (stt/feasibility.hpp, docs/CERTIFICATE.md "Where the tube can go") and the
// certificate rows built on it: domain[i] and the spacecraft's vm_max[i].
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "stt/feasibility.hpp"
#include "stt/tube.hpp"

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MobileRobot2DDesign;
using test::V2;
using test::V3;

const FeasibilityCondition* FindRow(const FeasibilityReport& r, const std::string& name) {
  for (const auto& c : r.conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

Vec RandomVec(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// Random tubes among random unsafe sets moving at constant velocity (slower than k2, as the
// certificate requires), integrated as every runner does (explicit Euler at dt): every tube ball
// must lie in the enclosure at every step. Not vacuous: many runs must leave the box the goal
// branch alone would span (s, eta and r_max), i.e. need the acting regions the enclosure adds.
TEST(TubeEnclosure, HoldsEveryTubeBallOfRandomTubesAmongMovingUnsafeSets) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dt = 0.01;
  int runs_needing_acting_regions = 0;
  int avoid_samples = 0;
  const int kRuns = 300;
  for (int run = 0; run < kRuns; ++run) {
    const int n = 2 + run % 2;
    TubeParameters t;
    t.start = RandomVec(rng, n, -1.0, 1.0);
    t.target = t.start + RandomVec(rng, n, -4.0, 4.0);
    t.k1 = 0.2 + 0.3 * u(rng);
    t.k2 = 0.1 + 0.3 * u(rng);
    t.k3 = 0.3 * u(rng);
    t.epsilon = 0.05 + 0.2 * u(rng);
    t.acting_radius = 0.2 + 0.4 * u(rng);
    t.r_min = t.acting_radius * (0.3 + 0.6 * u(rng));
    t.r_max = t.r_min * (1.05 + 0.5 * u(rng));
    t.nu = 200.0;
    t.target_radius = t.r_max;
    const double speed_bound = 0.8 * t.k2 * u(rng);
    std::vector<Obstacle> sets;
    const int count = static_cast<int>(4.0 * u(rng));
    for (int j = 0; j < count; ++j) {
      Obstacle o;
      o.id = j;
      // Near the straight path, clear of the start by more than r_min.
      for (int attempt = 0; attempt < 20; ++attempt) {
        o.center = t.start + u(rng) * (t.target - t.start) + RandomVec(rng, n, -0.5, 0.5);
        o.radius = 0.1 + 0.3 * u(rng);
        if ((o.center - t.start).norm() - o.radius > t.r_min + 0.05) break;
      }
      if ((o.center - t.start).norm() - o.radius <= t.r_min + 0.05) continue;
      o.velocity = RandomVec(rng, n, -1.0, 1.0).normalized() * speed_bound * u(rng);
      sets.push_back(o);
    }
    const double horizon = 1.5 * (t.target - t.start).norm() / t.k1 + 10.0;
    const TubeRateBounds rates = ComputeTubeRateBounds(t.k1, t.k2, t.k3, speed_bound);
    const TubeEnclosure e = ComputeTubeEnclosure(t, sets, horizon, rates.center_rate * dt);
    ASSERT_TRUE(e.bounded);
    const Vec goal_lo = t.start.cwiseMin(t.target).array() - t.r_max;
    const Vec goal_hi = t.start.cwiseMax(t.target).array() + t.r_max;
    const TubeGenerator law(t);
    TubeState state = law.initial_state();
    bool needed = false;
    for (double time = 0.0; time <= horizon; time += dt) {
      std::vector<Obstacle> now = sets;
      for (Obstacle& o : now) o.center += time * o.velocity;
      const TubeSample s = law.evaluate(state, now);
      if (s.merges > 0) break;  // Assumption 4 violated: outside what the enclosure bounds
      if (s.mode == TubeMode::kAvoid) ++avoid_samples;
      for (int i = 0; i < n; ++i) {
        ASSERT_GE(s.center[i] - s.radius, e.lower[i]) << "run " << run << " axis " << i << " t "
                                                      << time << " centre " << s.center.transpose();
        ASSERT_LE(s.center[i] + s.radius, e.upper[i]) << "run " << run << " axis " << i << " t "
                                                      << time << " centre " << s.center.transpose();
        needed = needed || s.center[i] - s.radius < goal_lo[i] - 1e-9 ||
                 s.center[i] + s.radius > goal_hi[i] + 1e-9;
      }
      state = law.advance(state, s, dt);
    }
    if (needed) ++runs_needing_acting_regions;
  }
  EXPECT_GT(avoid_samples, 1000);
  EXPECT_GT(runs_needing_acting_regions, kRuns / 10)
      << "too few runs left the goal branch's box: the test would not notice a missing region";
}

TEST(TubeEnclosure, LeavesOutAnActingRegionTheCentreCannotReachAndIsUnboundedWithoutAHorizon) {
  TubeParameters t = test::MobileRobot2DTube();  // s = (0, -0.3), eta = (3, 3)
  Obstacle far;
  far.id = 7;
  far.center = V2(10.0, -10.0);
  far.radius = 0.5;
  far.velocity = V2(0.0, 0.0);
  const TubeEnclosure e = ComputeTubeEnclosure(t, {far}, 100.0, 0.0);
  EXPECT_TRUE(e.reachable_sets.empty());
  EXPECT_NEAR(e.lower[0], 0.0 - t.r_max, 1e-12);
  EXPECT_NEAR(e.upper[1], 3.0 + t.r_max, 1e-12);
  Obstacle near = far;
  near.id = 3;
  near.center = V2(1.5, 1.0);  // on the way: its acting region is included
  const TubeEnclosure with_near = ComputeTubeEnclosure(t, {far, near}, 100.0, 0.0);
  ASSERT_EQ(with_near.reachable_sets.size(), 1u);
  EXPECT_EQ(with_near.reachable_sets[0], 3);
  EXPECT_NEAR(with_near.lower[1], 1.0 - (0.5 + t.r_min + t.acting_radius) - t.r_max, 1e-12);
  near.velocity = V2(0.01, 0.0);
  EXPECT_FALSE(
      ComputeTubeEnclosure(t, {near}, std::numeric_limits<double>::infinity(), 0.0).bounded);
}

TEST(CheckFeasibility, RefusesADomainTheTubeCanLeaveNamingTheAxisAndTheReach) {
  DesignInputs d = MobileRobot2DDesign();
  d.horizon = 400.0;
  d.bounds.domain_lower = V2(-5.0, -5.0);
  d.bounds.domain_upper = V2(5.0, 5.0);
  const FeasibilityReport wide = CheckFeasibility(d);
  ASSERT_NE(FindRow(wide, "domain[1]"), nullptr);
  EXPECT_TRUE(FindRow(wide, "domain[1]")->holds);
  EXPECT_TRUE(wide.feasible()) << wide.failure_message();
  d.bounds.domain_upper = V2(5.0, 3.2);  // eta_1 = 3 plus r_max = 0.45 reaches past 3.2
  const FeasibilityReport narrow = CheckFeasibility(d);
  const FeasibilityCondition* row = FindRow(narrow, "domain[1]");
  ASSERT_NE(row, nullptr);
  EXPECT_FALSE(row->holds);
  EXPECT_NEAR(row->required, narrow.enclosure.upper[1] - 3.2, 1e-12);
  EXPECT_GE(row->required, 0.25);
  EXPECT_NE(row->description.find("axis 1"), std::string::npos) << row->description;
  EXPECT_NE(row->description.find("3.2"), std::string::npos) << row->description;
  EXPECT_FALSE(narrow.feasible());
  // No domain: no rows (the bounds hold everywhere).
  d.bounds.domain_lower.resize(0);
  d.bounds.domain_upper.resize(0);
  EXPECT_EQ(FindRow(CheckFeasibility(d), "domain[0]"), nullptr);
}

TEST(SpacecraftVmBound, IsInfiniteAtTheEulerSingularityAndGrowsAsOneOverCosPsi) {
  const Vec at_0 = SpacecraftVmBound(1.0, 2.0, 0.001, 0.01, 0.0);
  const Vec at_1 = SpacecraftVmBound(1.0, 2.0, 0.001, 0.01, 1.0);
  EXPECT_TRUE(at_0.allFinite());
  EXPECT_GT(at_1[0], at_0[0] / std::cos(1.0));  // g grows with sin psi too
  EXPECT_FALSE(std::isfinite(SpacecraftVmBound(1.0, 2.0, 0.001, 0.01, 1.5707963267948966)[0]));
  EXPECT_FALSE(std::isfinite(SpacecraftVmBound(1.0, 2.0, 0.001, 0.01, 2.0)[1]));
}

// The soundness hole this closes: a spacecraft design certified with V_M^max stated for attitudes
// its tube can leave (its run met the singularity at t = 2012.75 s). Without a domain that keeps
// |psi| < pi/2 the vm_max rows are infinite; with one, the tube must stay inside it.
TEST(CheckFeasibility, RefusesASpacecraftWhoseTubeCanReachTheEulerSingularity) {
  const DesignInputs d = test::SpacecraftAttitudeDesign();
  const FeasibilityReport thin = CheckFeasibility(d);  // the shipped spacecraft_attitude.yaml
  EXPECT_TRUE(thin.feasible()) << thin.failure_message();
  EXPECT_LT(thin.enclosure.upper[2], 1.555);
  // The paper's tube around q_d (r_max 0.54, r_a 0.6, r_min 0.5): past pi/2.
  DesignInputs wide = d;
  wide.tube.r_max = 0.54;
  wide.tube.acting_radius = 0.6;
  wide.tube.r_min = 0.5;
  const FeasibilityReport paper_tube = CheckFeasibility(wide);
  ASSERT_NE(FindRow(paper_tube, "domain[2]"), nullptr);
  EXPECT_FALSE(FindRow(paper_tube, "domain[2]")->holds);
  EXPECT_GT(paper_tube.enclosure.upper[2], 1.5707963267948966);
  // No domain: V_M cannot be bounded, whatever vm_max says.
  DesignInputs open = d;
  open.bounds.domain_lower.resize(0);
  open.bounds.domain_upper.resize(0);
  const FeasibilityReport no_domain = CheckFeasibility(open);
  ASSERT_NE(FindRow(no_domain, "vm_max[0]"), nullptr);
  EXPECT_FALSE(FindRow(no_domain, "vm_max[0]")->holds);
  EXPECT_FALSE(std::isfinite(FindRow(no_domain, "vm_max[0]")->required));
  // A vm_max below the bound over the domain is refused with the bound's number.
  DesignInputs low = d;
  low.bounds.vm_max = V3(0.002, 0.002, 0.002);  // what the unsound design stated
  const FeasibilityReport low_vm = CheckFeasibility(low);
  const FeasibilityCondition* row = FindRow(low_vm, "vm_max[0]");
  ASSERT_NE(row, nullptr);
  EXPECT_FALSE(row->holds);
  EXPECT_NEAR(row->required, SpacecraftVmBound(1.0, 2.0, 0.001, 0.009732, 1.555)[0], 1e-5);
}

}  // namespace
}  // namespace stt
