// The campaign's draws: certified, deterministic per (seed, index), the plant inside the stated
// bounds (the spacecraft's V_M^max checked against the Bullet plant), obstacles 2 r_a apart over
// the whole run, and the runs of the sampled certificate's designs in their funnel.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "campaign.hpp"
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

TEST(CampaignDraws, CarryTheSampledFunnelRowsUnlessTheContinuousTimeCertificateIsAsked) {
  for (const CampaignPlant plant : kPlants) {
    SCOPED_TRACE(ToString(plant));
    const CampaignDraw sampled = DrawCertifiedScenario(plant, 2, 0, kDuration);
    EXPECT_TRUE(sampled.report.sampled.holds);
    EXPECT_LT(sampled.report.sampled.index.maxCoeff(), 1.0);
    int rows = 0;
    for (const FeasibilityCondition& c : sampled.report.conditions) {
      rows += c.name.rfind("sampled_funnel[", 0) == 0 ? 1 : 0;
    }
    EXPECT_EQ(rows, sampled.scenario.dimension);
    const CampaignDraw continuous =
        DrawCertifiedScenario(plant, 2, 0, kDuration, TimeModel::kContinuous);
    for (const FeasibilityCondition& c : continuous.report.conditions) {
      EXPECT_NE(c.name.rfind("sampled_funnel[", 0), 0u) << c.name;
    }
  }
}

// The property the sampled_funnel rows exist for, over random draws run in-process (the
// campaign's own runner, short runs): every run of a design the certificate accepts stays in its
// velocity funnel. Without the rows (the continuous-time certificate) most quadrotor draws of
// these ranges leave it within the first seconds (docs/CAMPAIGN.md: 706 of 1000).
TEST(RunsOfDesignsTheSampledCertificateAccepts, StayInTheVelocityFunnel) {
  for (const CampaignPlant plant : kPlants) {
    SCOPED_TRACE(ToString(plant));
    CampaignOptions options;
    options.plant = plant;
    options.seed = 11;
    options.duration_cap = 3.0;
    for (std::int64_t index = 0; index < 8; ++index) {
      const RunResult r = RunOne(options, index);
      EXPECT_LT(r.summary.max_funnel_ratio, 1.0) << "run " << index;
      EXPECT_FALSE(r.violation()) << "run " << index;
    }
  }
}

TEST(RunsOfDesignsOnlyTheContinuousTimeCertificateAccepts, LeaveTheFunnelWhenTheirIndexIsAboveOne) {
  CampaignOptions options;
  options.plant = CampaignPlant::kQuadrotor;
  options.seed = 11;
  options.duration_cap = 3.0;
  options.time_model = TimeModel::kContinuous;
  int refused_by_sampled = 0;
  int exits = 0;
  for (std::int64_t index = 0; index < 8; ++index) {
    const RunResult r = RunOne(options, index);
    const bool sampled_ok =
        CheckScenarioFeasibility(r.draw.scenario, TimeModel::kSampled).feasible();
    refused_by_sampled += sampled_ok ? 0 : 1;
    if (r.funnel_exit) {
      ++exits;
      EXPECT_FALSE(sampled_ok) << "run " << index << " left the funnel, yet the sampled "
                               << "certificate accepts it";
    }
  }
  // The comparison is not empty: the continuous-time certificate lets funnel exits through.
  EXPECT_GT(exits, 0);
  EXPECT_GE(refused_by_sampled, exits);
}

}  // namespace
}  // namespace stt::campaign
