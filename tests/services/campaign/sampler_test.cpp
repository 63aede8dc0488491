// The campaign's draws: certified, deterministic per (seed, index), the plant inside the stated
// bounds (the spacecraft's V_M^max checked against the Bullet plant), obstacles 2 r_a apart over
// the whole run, and the sampled-data index as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sampler.hpp"
#include "stt/plant/plant.hpp"
#include "stt/scenario_writer.hpp"

namespace stt::campaign {
namespace {

constexpr CampaignPlant kPlants[] = {CampaignPlant::kPlanar, CampaignPlant::kQuadrotor,
                                     CampaignPlant::kSpacecraft};
constexpr double kDuration = 60.0;

TEST(CampaignDraws, AreCertifiedAndAFunctionOfSeedAndIndexOnly) {
  for (const CampaignPlant plant : kPlants) {
    SCOPED_TRACE(ToString(plant));
    for (std::int64_t index = 0; index < 4; ++index) {
      const CampaignDraw a = DrawCertifiedScenario(plant, 5, index, kDuration);
      const CampaignDraw b = DrawCertifiedScenario(plant, 5, index, kDuration);
      EXPECT_TRUE(CheckScenarioFeasibility(a.scenario).feasible());
      EXPECT_TRUE(a.report.feasible());
      EXPECT_GE(a.attempts, 1);
      EXPECT_EQ(ScenarioToYaml(a.scenario), ScenarioToYaml(b.scenario));
      EXPECT_EQ(a.scenario.sim.duration, kDuration);
      const CampaignDraw other_index = DrawCertifiedScenario(plant, 5, index + 100, kDuration);
      const CampaignDraw other_seed = DrawCertifiedScenario(plant, 6, index, kDuration);
      EXPECT_NE(ScenarioToYaml(a.scenario), ScenarioToYaml(other_index.scenario));
      EXPECT_NE(ScenarioToYaml(a.scenario), ScenarioToYaml(other_seed.scenario));
    }
  }
}

TEST(CampaignDraws, ReadBackFromTheirWrittenFormAsTheSameScenario) {
  for (const CampaignPlant plant : kPlants) {
    const CampaignDraw d = DrawCertifiedScenario(plant, 9, 3, kDuration);
    const std::string text = ScenarioToYaml(d.scenario);
    EXPECT_EQ(ScenarioToYaml(ParseScenario(text)), text) << ToString(plant);
  }
}

TEST(CampaignDraws, PutThePlantInsideTheStatedBounds) {
  constexpr double kGravity = 9.81;
  for (const CampaignPlant plant : kPlants) {
    SCOPED_TRACE(ToString(plant));
    for (std::int64_t index = 0; index < 10; ++index) {
      const Scenario s = DrawCertifiedScenario(plant, 17, index, kDuration).scenario;
      const PlantConfig& p = s.plant;
      const PlantBounds& b = s.bounds;
      const int n = s.dimension;
      // Assumptions 1 and 2 for a diagonal M: m_lower <= 1 / M_ii <= m_i.
      for (int i = 0; i < n; ++i) {
        const double m_ii = p.model == PlantModel::kSpacecraft ? p.inertia(i) : p.mass;
        EXPECT_LE(b.m_lower, 1.0 / m_ii);
        EXPECT_GE(b.m_i, 1.0 / m_ii);
        EXPECT_LE(p.disturbance.bound(i), b.d_max(i));
        EXPECT_GE(p.disturbance.bound(i), 0.0);
      }
      // Assumption 3 for the point-mass plants: |V_M,i| = |damping v_i / m (+ g on z)| with
      // |v_i| <= v_bar + p_v,i inside the funnel.
      if (p.model != PlantModel::kSpacecraft) {
        for (int i = 0; i < n; ++i) {
          double vm = p.damping * (s.controller.v_max + s.controller.p_v(i)) / p.mass;
          if (p.model == PlantModel::kQuadrotor && i == 2) vm += kGravity;
          EXPECT_GE(b.vm_max(i), vm) << "axis " << i;
        }
      }
      // A plant the simulator builds (the spacecraft's inertia is a rigid body's).
      EXPECT_NO_THROW(plant::MakePlant(p, n));
      EXPECT_EQ(s.tube.start, s.initial_set.center);
      EXPECT_EQ(s.tube.target, s.target_set.center);
      EXPECT_GT((s.target_set.center - s.initial_set.center).norm(),
                s.initial_set.radius + s.target_set.radius);
    }
  }
}

// V_M(q, q_dot) of the spacecraft plant, from the formula the bound is derived from:
// q_ddot = J^-1 tau + V_M, V_M = -T^-1 (J^-1 (w x J w) + T_dot q_dot + J^-1 b w), w = T q_dot.
Eigen::Vector3d SpacecraftVm(const Eigen::Vector3d& j, double damping, const Vec& q,
                             const Eigen::Vector3d& q_dot) {
  const Eigen::Matrix3d t = plant::EulerRateMatrix(q);
  constexpr double kH = 1e-7;
  const Vec q_ahead = q + kH * Vec(q_dot);
  const Vec q_behind = q - kH * Vec(q_dot);
  const Eigen::Matrix3d t_dot =
      (plant::EulerRateMatrix(q_ahead) - plant::EulerRateMatrix(q_behind)) / (2.0 * kH);
  const Eigen::Vector3d w = t * q_dot;
  const Eigen::Vector3d g =
      (w.cross(j.cwiseProduct(w))).cwiseQuotient(j) + t_dot * q_dot + damping * w.cwiseQuotient(j);
  return -plant::InverseEulerRateMatrix(q) * g;
}

TEST(TheSpacecraftVmFormula, IsWhatTheBulletPlantDoes) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    PlantConfig c;
    c.model = PlantModel::kSpacecraft;
    c.inertia.resize(3);
    c.inertia << 1.0 + 0.2 * unit(rng), 1.2 + 0.2 * unit(rng), 0.9 + 0.2 * unit(rng);
    c.damping = 0.05 * (1.0 + unit(rng));
    c.x0.resize(3);
    c.x0 << unit(rng), unit(rng), 1.1 * unit(rng);
    c.v0.resize(3);
    c.v0 << 0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng);
    const auto plant = plant::MakePlant(c, 3);
    constexpr double kDt = 1e-4;
    const PlantState before = plant->state();
    plant->step(Vec::Zero(3), kDt);
    const PlantState after = plant->state();
    const Eigen::Vector3d measured = (after.v - before.v) / kDt;
    const Eigen::Vector3d predicted =
        SpacecraftVm(Eigen::Vector3d(c.inertia), c.damping, before.x, Eigen::Vector3d(before.v));
    // One implicit-gyroscopic step of Bullet against the continuous formula: O(dt) apart.
    EXPECT_LT((measured - predicted).norm(), 2e-3 * (1.0 + predicted.norm()))
        << "measured " << measured.transpose() << " predicted " << predicted.transpose();
  }
}

TEST(TheSpacecraftVmBound, DominatesVmEverywhereItsPremiseHolds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double tightest = 0.0;  // largest |V_M,i| / bound_i seen
  for (int k = 0; k < 20000; ++k) {
    const double j_low = 0.5 + 1.5 * unit(rng);
    const double j_high = j_low * (1.0 + unit(rng));
    const double damping_high = 0.05 * unit(rng);
    const double speed = 0.2 * unit(rng) + 1e-3;
    const double psi_limit = 1.2;
    const Vec bound = SpacecraftVmBound(j_low, j_high, damping_high, speed, psi_limit);
    Eigen::Vector3d j;
    for (int i = 0; i < 3; ++i) j(i) = j_low + (j_high - j_low) * unit(rng);
    // Corners of the premise often give the worst case: extreme J and psi, full speed.
    if (k % 2 == 0) j << j_low, j_high, j_low;
    Vec q(3);
    q << 6.0 * unit(rng) - 3.0, 6.0 * unit(rng) - 3.0, psi_limit * (2.0 * unit(rng) - 1.0);
    if (k % 3 == 0) q(2) = psi_limit * (unit(rng) < 0.5 ? -1.0 : 1.0);
    Eigen::Vector3d direction(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    const Eigen::Vector3d q_dot = direction.normalized() * speed * (k % 2 ? unit(rng) : 1.0);
    const Eigen::Vector3d vm = SpacecraftVm(j, damping_high * unit(rng), q, q_dot);
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::fabs(vm(i)), bound(i) * (1.0 + 1e-9))
          << "axis " << i << " q " << q.transpose() << " q_dot " << q_dot.transpose();
      tightest = std::max(tightest, std::fabs(vm(i)) / bound(i));
    }
  }
  // Not vacuous: the bound is within a small factor of what the formula reaches.
  EXPECT_GT(tightest, 0.25);
}

TEST(CampaignObstacles, KeepTwoActingRadiiApartOverTheWholeRunAndMoveWithinTheSpeedBound) {
  for (const CampaignPlant plant : kPlants) {
    SCOPED_TRACE(ToString(plant));
    int pairs = 0;
    for (std::int64_t index = 0; index < 10; ++index) {
      const Scenario s = DrawCertifiedScenario(plant, 23, index, kDuration).scenario;
      const std::vector<ExplicitObstacle>& list = s.obstacles.list;
      EXPECT_FALSE(s.obstacles.random.has_value());
      for (const ExplicitObstacle& o : list) {
        EXPECT_LE(o.velocity.norm(), s.obstacles.speed_bound);
      }
      for (std::size_t a = 0; a < list.size(); ++a) {
        for (std::size_t b = a + 1; b < list.size(); ++b) {
          ++pairs;
          for (double t = 0.0; t <= kDuration; t += 0.05) {
            const double gap =
                (list[a].center + t * list[a].velocity - list[b].center - t * list[b].velocity)
                    .norm() -
                list[a].radius - list[b].radius;
            ASSERT_GE(gap, 2.0 * s.tube.acting_radius) << "t = " << t;
          }
        }
      }
    }
    EXPECT_GT(pairs, 5);  // the check above saw obstacles to check
  }
}

TEST(MinimumGapOverRun, IsTheClosestApproachWithinTheWindow) {
  ExplicitObstacle a{Vec::Zero(2), 0.5, Vec::Zero(2)};
  ExplicitObstacle b{Vec::Zero(2), 0.25, Vec::Zero(2)};
  b.center << 10.0, 1.0;
  b.velocity << -1.0, 0.0;
  // Closest at t = 10: centres 1 apart.
  EXPECT_NEAR(MinimumGapOverRun(a, b, 20.0), 1.0 - 0.75, 1e-12);
  // Window ends at t = 4: centres sqrt(36 + 1) apart.
  EXPECT_NEAR(MinimumGapOverRun(a, b, 4.0), std::sqrt(37.0) - 0.75, 1e-12);
  // Moving apart: closest at t = 0.
  b.velocity << 1.0, 0.0;
  EXPECT_NEAR(MinimumGapOverRun(a, b, 20.0), std::sqrt(101.0) - 0.75, 1e-12);
}

// Psi of Appendix A, written out here: tanh((B - A) / 2), A = (1 + s)^-a, B = (1 - s)^-a.
double Psi(double s, double a) {
  if (s >= 1.0) return 1.0;
  return std::tanh((std::pow(1.0 - s, -a) - std::pow(1.0 + s, -a)) / 2.0);
}

TEST(TheSampledDataIndex, IsTheLargestOneStepJumpPlusTheDriftInFunnelWidths) {
  Scenario s = DrawCertifiedScenario(CampaignPlant::kPlanar, 1, 0, kDuration).scenario;
  s.sim.dt = 0.001;
  s.bounds.m_i = 0.5;
  s.bounds.m_lower = 0.25;
  s.controller.psi_a = 1.5;
  s.bounds.tau_max = Vec::Constant(2, 40.0);
  s.controller.q_v << 0.01, 0.02;
  Vec required(2);
  required << 2.0, 30.0;
  // Axis 0: K = 0.001 * 0.5 * 40 / 0.01 = 2, D = 0.001 * 0.25 * 2 / 0.01 = 0.05.
  // Axis 1: K = 1, D = 0.001 * 0.25 * 30 / 0.02 = 0.375.
  auto jump = [](double k, double a) {
    double best = 0.0;
    for (int g = 0; g <= 100000; ++g) best = std::max(best, k * Psi(g / 100000.0, a) - g / 1e5);
    return best;
  };
  const double expected = std::max(jump(2.0, 1.5) + 0.05, jump(1.0, 1.5) + 0.375);
  EXPECT_NEAR(SampledDataIndex(s, required), expected, 1e-3);
  EXPECT_GT(jump(2.0, 1.5), 0.5);  // the case is not degenerate: the jump term matters
  // A weak command (K Psi(s) <= s everywhere) leaves the drift alone.
  s.bounds.tau_max = Vec::Constant(2, 1.0);
  EXPECT_NEAR(SampledDataIndex(s, required), 0.375, 1e-12);
}

TEST(DrawsUnderTheSampledDataCondition, AllHaveAnIndexBelowOne) {
  for (const CampaignPlant plant : kPlants) {
    for (std::int64_t index = 0; index < 5; ++index) {
      const CampaignDraw d = DrawCertifiedScenario(plant, 2, index, kDuration, true);
      EXPECT_LT(SampledDataIndex(d.scenario, d.report.required_tau), 1.0)
          << ToString(plant) << " run " << index;
    }
  }
}

}  // namespace
}  // namespace stt::campaign
