#include "stt/closed_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "stt/scenario.hpp"

namespace stt {
namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(STT_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

FeasibilityReport Check(const Scenario& s) { return CheckScenarioFeasibility(s); }

// The guarantees as properties, checked at EVERY step of many short randomized runs of the 2-D
// case study (random obstacle fields and disturbances): |tau_i| <= tau_max_i, x(t) in Gamma(t),
// r(t) > 0 and no collision with the true obstacles.
TEST(ClosedLoop, KeepsEveryGuaranteeAtEveryStepOverRandomObstacleFields) {
  Scenario base = LoadScenario(ScenarioPath("mobile_robot_2d.yaml"));
  base.sim.duration = 40.0;
  base.sim.dt = 0.002;
  int runs = 0;
  for (std::uint64_t seed = 100; runs < 12 && seed < 200; ++seed) {
    Scenario s = base;
    s.obstacles.random->seed = seed;
    s.obstacles.random->count = 8;
    s.obstacles.random->region_min << -1.0, -1.0;
    s.obstacles.random->region_max << 4.0, 4.0;
    s.plant.disturbance.seed = seed;
    const FeasibilityReport report = Check(s);
    if (!report.feasible()) continue;  // a draw too close to the start: not a valid task
    ++runs;
    std::int64_t steps = 0;
    ClosedLoopCallbacks callbacks;
    callbacks.on_step = [&](const StepRecord& r, const std::vector<Obstacle>&) {
      ++steps;
      for (Eigen::Index i = 0; i < r.control.tau.size(); ++i) {
        ASSERT_LE(std::fabs(r.control.tau[i]), s.bounds.tau_max[i]) << "seed " << seed;
      }
      ASSERT_GT(r.tube.radius, 0.0) << "seed " << seed << " t " << r.state.t;
      ASSERT_LE((r.state.x - r.tube.center).norm(), r.tube.radius)
          << "seed " << seed << " t " << r.state.t;
      ASSERT_GT(r.clearance, 0.0) << "seed " << seed << " t " << r.state.t;
      ASSERT_FALSE(r.contact) << "seed " << seed << " t " << r.state.t;
      ASSERT_LT(r.control.eps_v.cwiseAbs().maxCoeff(), 1.0) << "seed " << seed;
    };
    RunRecorder recorder(s, report, "");
    const RunSummary summary = RunClosedLoop(s, recorder, callbacks);
    EXPECT_EQ(summary.steps, steps);
    EXPECT_EQ(summary.tube_exits, 0);
    EXPECT_EQ(summary.collisions, 0);
    EXPECT_LE(summary.max_tau_ratio, 1.0);
    EXPECT_LT(summary.max_funnel_ratio, 1.0);
  }
  EXPECT_GE(runs, 10);
}

// Every bound the certificate states, measured by the run's certificate monitor, over many
// short runs of the shipped 2-D and quadrotor case studies with random obstacle fields and
// disturbances: nothing observed beyond its bound, inside or outside Assumption 4.
void ExpectCertificateHeld(const RunSummary& summary, std::uint64_t seed) {
  const CertificateReport& c = summary.certificate;
  EXPECT_TRUE(c.certified) << "seed " << seed;
  EXPECT_GT(c.tube_pairs, 0) << "seed " << seed;
  EXPECT_EQ(c.reference_pairs, summary.steps - 1) << "seed " << seed;
  for (const CertificateEntry& e : c.entries) {
    EXPECT_EQ(e.inside.exceedances, 0)
        << summary.scenario << " seed " << seed << ": " << ToString(e.quantity) << " observed "
        << e.inside.observed << " at t " << e.inside.t << ", bound " << e.bound;
    EXPECT_EQ(e.outside.exceedances, 0)
        << summary.scenario << " seed " << seed << ": " << ToString(e.quantity)
        << " outside Assumption 4, observed " << e.outside.observed << " at t " << e.outside.t
        << ", bound " << e.bound;
    EXPECT_GT(e.inside.samples + e.outside.samples, 0) << ToString(e.quantity);
  }
  EXPECT_TRUE(c.exceeded().empty()) << "seed " << seed;
}

// One obstacle in the tube's way: `ahead` units from the start along the line to the target,
// shifted sideways by up to its radius, coming at the tube at the speed bound v_o from within
// 1 rad of head-on (random per seed), so every run works the avoidance branch.
ExplicitObstacle InTheWay(const Scenario& s, double ahead, double radius, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec line = (s.target_set.center - s.initial_set.center).normalized();
  Vec side = line;  // horizontal, perpendicular to the line
  side[0] = -line[1];
  side[1] = line[0];
  if (s.dimension == 3) side[2] = 0.0;
  side /= std::hypot(line[0], line[1]);
  ExplicitObstacle o;
  o.radius = radius;
  o.center = s.initial_set.center + ahead * line + unit(rng) * radius * side;
  const double angle = unit(rng);
  o.velocity = (-std::cos(angle) * line + std::sin(angle) * side) * s.obstacles.speed_bound;
  return o;
}

// Short runs of a shipped case study (`duration` s) with an obstacle in the way (InTheWay(ahead,
// radius)) and the random obstacles and disturbance reseeded per run from `first_seed` (`count`
// random obstacles, or the file's), until `wanted` feasible runs or 100 seeds; each must hold the
// certificate. The feasible runs (a draw too close to the start is not a valid task).
int CertifiedRandomRuns(const std::string& file, double duration, double ahead, double radius,
                        std::optional<int> count, std::uint64_t first_seed, int wanted) {
  Scenario base = LoadScenario(ScenarioPath(file));
  base.sim.duration = duration;
  int runs = 0;
  for (std::uint64_t seed = first_seed; runs < wanted && seed < first_seed + 100; ++seed) {
    Scenario s = base;
    s.obstacles.list = {InTheWay(s, ahead, radius, seed)};
    s.obstacles.random->seed = seed;
    if (count) s.obstacles.random->count = *count;
    s.plant.disturbance.seed = seed;
    const FeasibilityReport report = Check(s);
    if (!report.feasible()) continue;
    ++runs;
    RunRecorder recorder(s, report, "");
    ExpectCertificateHeld(RunClosedLoop(s, recorder), seed);
  }
  return runs;
}

TEST(CertificateMonitor, SeesEveryBoundHoldOverManyShortRandom2dRuns) {
  EXPECT_GE(CertifiedRandomRuns("mobile_robot_2d.yaml", 30.0, 1.4, 0.2, 8, 300, 12), 10);
}

TEST(CertificateMonitor, SeesEveryBoundHoldOverManyShortRandomQuadrotorRuns) {
  EXPECT_GE(CertifiedRandomRuns("quadrotor_3d.yaml", 15.0, 2.5, 0.4, std::nullopt, 500, 8), 6);
}

TEST(ClosedLoop, IsDeterministicForAScenario) {
  Scenario s = LoadScenario(ScenarioPath("mobile_robot_2d.yaml"));
  s.sim.duration = 5.0;
  s.obstacles.measurement_noise = 0.01;
  const FeasibilityReport report = Check(s);
  std::vector<double> first, second;
  ClosedLoopCallbacks a, b;
  a.on_step = [&](const StepRecord& r, const std::vector<Obstacle>&) {
    first.push_back(r.state.x[0] + r.control.tau[1] + r.tube.radius);
  };
  b.on_step = [&](const StepRecord& r, const std::vector<Obstacle>&) {
    second.push_back(r.state.x[0] + r.control.tau[1] + r.tube.radius);
  };
  RunRecorder first_recorder(s, report, "");
  RunRecorder second_recorder(s, report, "");
  RunClosedLoop(s, first_recorder, a);
  RunClosedLoop(s, second_recorder, b);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "step " << i;
}

TEST(ClosedLoop, StepTimeIsAWholeNumberOfNanosecondsTimesK) {
  EXPECT_EQ(StepStampNs(3, 0.001), 3000000);
  EXPECT_EQ(StepTime(1000, 0.001), 1.0);
  EXPECT_EQ(StepStampNs(7, 0.0025), 17500000);
}

TEST(MeasureObstacles, IsExactWithoutNoiseAndReproducibleWithIt) {
  Obstacle o;
  o.id = 4;
  o.center = Vec::Zero(2);
  o.velocity = Vec::Zero(2);
  o.radius = 0.3;
  const auto exact = MeasureObstacles({o}, 1.0, 10, 0.0, 1);
  EXPECT_EQ(exact[0].position, o.center);
  const auto a = MeasureObstacles({o}, 1.0, 10, 0.1, 1);
  const auto b = MeasureObstacles({o}, 1.0, 10, 0.1, 1);
  const auto c = MeasureObstacles({o}, 1.0, 11, 0.1, 1);
  EXPECT_EQ(a[0].position, b[0].position);
  EXPECT_NE(a[0].position, c[0].position);
  // The noise has the requested standard deviation.
  double sum2 = 0.0;
  const int draws = 20000;
  for (int k = 0; k < draws; ++k)
    sum2 += MeasureObstacles({o}, 0.0, k, 0.1, 9)[0].position.squaredNorm();
  EXPECT_NEAR(std::sqrt(sum2 / (2.0 * draws)), 0.1, 0.003);
}

TEST(SummaryAccumulator, CountsTubeExitsCollisionsAndTheFirstTimeFromWhichTheStateStaysInT) {
  Scenario s = LoadScenario(ScenarioPath("mobile_robot_2d.yaml"));
  const FeasibilityReport report = Check(s);
  SummaryAccumulator acc(s, report);
  auto record = [&](double t, double x0, double r, double tau0, double clearance) {
    StepRecord rec;
    rec.state.t = t;
    rec.state.x = Vec::Zero(2);
    rec.state.x << x0, 3.0;
    rec.state.v = Vec::Zero(2);
    rec.tube.center = rec.state.x;
    rec.tube.center[0] = 3.0;
    rec.tube.radius = r;
    rec.control.tau = Vec::Zero(2);
    rec.control.tau[0] = tau0;
    rec.control.eps_v = Vec::Zero(2);
    rec.clearance = clearance;
    acc.add(rec);
  };
  record(0.0, 0.0, 0.4, 1.0, 1.0);    // outside T, outside the tube (|x - c| = 3 > 0.4)
  record(1.0, 3.5, 0.6, 6.5, 0.5);    // in T
  record(2.0, 4.0, 0.6, 13.0, -0.1);  // left T again; a collision
  record(3.0, 3.2, 0.6, 2.0, 0.2);    // back in T for good
  record(4.0, 3.0, 0.6, 2.0, 0.2);
  const RunSummary out = acc.finish(0.5);
  EXPECT_EQ(out.steps, 5);
  EXPECT_EQ(out.tube_exits, 2);
  EXPECT_EQ(out.collisions, 1);
  EXPECT_DOUBLE_EQ(out.min_clearance, -0.1);
  EXPECT_DOUBLE_EQ(out.max_tau_ratio, 1.0);
  EXPECT_TRUE(out.reached);
  EXPECT_DOUBLE_EQ(out.reach_time, 3.0);
}

// A NaN command anywhere in the run makes the run's ratio NaN (std::max dropped it when the NaN
// came first), and the verdict counts it beyond the bound.
TEST(SummaryAccumulator, KeepsANaNCommandInTheInputRatio) {
  Scenario s = LoadScenario(ScenarioPath("mobile_robot_2d.yaml"));
  const FeasibilityReport report = Check(s);
  SummaryAccumulator acc(s, report);
  for (const double tau0 : {1.0, std::nan(""), 2.0}) {
    StepRecord rec;
    rec.state.x = Vec::Zero(2);
    rec.state.v = Vec::Zero(2);
    rec.tube.center = Vec::Zero(2);
    rec.tube.radius = 0.4;
    rec.control.tau = Vec::Zero(2);
    rec.control.tau[0] = tau0;
    rec.control.eps_v = Vec::Zero(2);
    rec.clearance = 1.0;
    acc.add(rec);
  }
  RunSummary out = acc.finish(0.1);
  EXPECT_TRUE(std::isnan(out.max_tau_ratio));
  JudgeRun(out, "");
  EXPECT_NE(std::find(out.unmet.begin(), out.unmet.end(), "|tau| > tau_max"), out.unmet.end());
}

}  // namespace
}  // namespace stt
