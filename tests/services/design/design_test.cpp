// stt-design's library: the search space, the tube-only run, the limits, the re-check and the
// YAML it writes. The end-to-end test of the tool is design_tool.sh.
#include "design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "stt/closed_loop.hpp"
#include "stt/scenario.hpp"

namespace stt::design {
namespace {

const std::string kSmall = std::string(STT_SOURCE_DIR) + "/tests/services/design/small_2d.yaml";
std::string Shipped(const std::string& name) {
  return std::string(STT_SOURCE_DIR) + "/deploy/scenarios/" + name;
}

const FeasibilityCondition* Row(const std::vector<FeasibilityCondition>& rows,
                                const std::string& name) {
  for (const FeasibilityCondition& c : rows) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TEST(ShortestText, ReadsBackAsTheSameDoubleInItsShortestForm) {
  EXPECT_EQ(ShortestText(0.25), "0.25");
  EXPECT_EQ(ShortestText(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(ShortestText(1.0), "1.0");
  EXPECT_EQ(ShortestText(50.0), "50.0");
  for (const double v : {0.1, 1.0 / 3.0, 2.5e-7, 123456.789, 1e-300, 0.0105}) {
    EXPECT_EQ(std::stod(ShortestText(v)), v) << ShortestText(v);
  }
}

TEST(DesignYaml, ReplacesTheTunedKeysAndKeepsEveryOtherKey) {
  const Scenario input = LoadScenario(kSmall);
  Tuning t = TuningOf(input);
  t.k1 = 0.1 + 0.2;
  t.k2 = 0.07;
  t.k3 = 0.011;
  t.epsilon = 0.02;
  t.nu = 77.5;
  t.v_max = 1.0 / 3.0;
  t.mu_v = 0.125;
  t.p_v = 2.0 * t.p_v;
  t.q_v = 0.5 * t.q_v;
  t.psi_a = 0.75;
  const std::string text = DesignYaml(kSmall, t, {"generated", "", "by a test"}, "renamed");
  EXPECT_EQ(text.rfind("# generated\n#\n# by a test\n", 0), 0u) << text;
  const Scenario out = ParseScenario(text, "designed");
  const Tuning back = TuningOf(out);
  EXPECT_EQ(back.k1, t.k1);
  EXPECT_EQ(back.k2, t.k2);
  EXPECT_EQ(back.k3, t.k3);
  EXPECT_EQ(back.epsilon, t.epsilon);
  EXPECT_EQ(back.nu, t.nu);
  EXPECT_EQ(back.v_max, t.v_max);
  EXPECT_EQ(back.mu_v, t.mu_v);
  EXPECT_EQ(back.p_v, t.p_v);
  EXPECT_EQ(back.q_v, t.q_v);
  EXPECT_EQ(back.psi_a, t.psi_a);
  EXPECT_EQ(out.name, "renamed");
  // Untouched: the bounds, the task, the obstacles, the plant, the rest of the tube, sim.
  EXPECT_EQ(out.bounds.tau_max, input.bounds.tau_max);
  EXPECT_EQ(out.bounds.m_lower, input.bounds.m_lower);
  EXPECT_EQ(out.bounds.vm_max, input.bounds.vm_max);
  EXPECT_EQ(out.target_set.center, input.target_set.center);
  EXPECT_EQ(out.tube.r_max, input.tube.r_max);
  EXPECT_EQ(out.tube.acting_radius, input.tube.acting_radius);
  ASSERT_EQ(out.obstacles.list.size(), input.obstacles.list.size());
  EXPECT_EQ(out.obstacles.list[1].velocity, input.obstacles.list[1].velocity);
  EXPECT_EQ(out.plant.mass, input.plant.mass);
  EXPECT_EQ(out.sim.dt, input.sim.dt);
  // Untouched keys keep their text and their flow style.
  EXPECT_NE(text.find("initial: {center: [0.0, 0.0], radius: 0.6}"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  k1: 0.30000000000000004\n"), std::string::npos) << text;
}

TEST(SearchSpace, StartsAtTheInputAndKeepsNuAboveTheTablesRelation) {
  const Scenario input = LoadScenario(kSmall);
  const SearchSpace space = MakeSearchSpace(input, 100.0);
  ASSERT_EQ(space.coordinates.size(), 10u);
  const Tuning at_start = space.TuningAt(space.Start());
  EXPECT_DOUBLE_EQ(at_start.k1, input.tube.k1);
  EXPECT_DOUBLE_EQ(at_start.v_max, input.controller.v_max);
  EXPECT_EQ(at_start.p_v, input.controller.p_v);
  EXPECT_EQ(space.coordinates[4].key, "tube.nu");
  // nu / 100 = 0.5 would be below ln 2 / r_min = 1.65: the box starts above it.
  EXPECT_GT(std::exp(space.coordinates[4].lower), std::log(2.0) / input.tube.r_min);
  EXPECT_DOUBLE_EQ(std::exp(space.coordinates[0].lower), input.tube.k1 / 100.0);
  EXPECT_DOUBLE_EQ(std::exp(space.coordinates[9].upper), input.controller.psi_a * 10.0);
  EXPECT_THROW(MakeSearchSpace(input, 1.0), std::invalid_argument);
}

TEST(RunTube, IsTheClosedLoopsTubeAtTheScenariosDt) {
  const Scenario s = LoadScenario(kSmall);
  const TubeRun tube = RunTube(s, s.sim.dt, s.sim.duration);
  ASSERT_TRUE(tube.reached);
  // The first step at which the closed loop's tube lies inside T, and the state's entry.
  double loop_reached = -1.0;
  ClosedLoopCallbacks callbacks;
  callbacks.on_step = [&loop_reached](const StepRecord& r, const std::vector<Obstacle>&) {
    if (r.tube.reached && loop_reached < 0.0) loop_reached = r.state.t;
  };
  RunRecorder recorder(s, CheckScenarioFeasibility(s), "");
  const RunSummary run = RunClosedLoop(s, recorder, callbacks);
  EXPECT_EQ(tube.reach_time, loop_reached);
  ASSERT_TRUE(tube.center_in_target);
  ASSERT_TRUE(run.reached);
  // The centre's entry estimates the state's, which follows it inside the tube.
  EXPECT_NEAR(tube.center_entry_time, run.reach_time, 0.05 * run.reach_time);
}

TEST(RunTube, StopsAtTheCapWithTheDistanceLeft) {
  const Scenario s = LoadScenario(kSmall);
  const TubeRun tube = RunTube(s, 0.01, 5.0);
  EXPECT_FALSE(tube.reached);
  EXPECT_FALSE(tube.center_in_target);
  EXPECT_EQ(tube.steps, 501);
  const double start = (s.tube.start - s.tube.target).norm();
  EXPECT_LT(tube.distance_left, start);
  EXPECT_GT(tube.distance_left, start - 5.0 * s.tube.k1 - 1e-9);  // ||c_dot|| < k1 in goal mode
}

TEST(CheckLimits, NamesTheSpeedLimitAndLeavesTheSampledFunnelToTheCertificate) {
  Scenario s = LoadScenario(kSmall);
  const FeasibilityReport report = CheckScenarioFeasibility(s);
  DesignLimits limits;
  limits.max_speed = 0.2;
  std::vector<FeasibilityCondition> rows = CheckLimits(s, report, limits);
  ASSERT_EQ(rows.size(), 1u);
  const FeasibilityCondition* speed = Row(rows, "max_speed");
  ASSERT_NE(speed, nullptr);
  EXPECT_DOUBLE_EQ(speed->required, s.controller.v_max + s.controller.p_v.norm());
  EXPECT_FALSE(speed->holds);  // 0.2 + 0.057 > 0.2
  EXPECT_TRUE(CheckLimits(s, report, DesignLimits{}).empty());
  // The sampled-data funnel is one of the certificate's own rows (one definition): a funnel
  // too narrow for sim.dt makes Certify refuse the design, naming it.
  s.controller.q_v[1] = 1e-4;
  const CertificateFigures narrow = Certify(s);
  EXPECT_FALSE(narrow.feasible);
  EXPECT_NE(narrow.failure.find("sampled_funnel[1]"), std::string::npos) << narrow.failure;
}

TEST(VerifyDesign, RefusesADesignTheCertificateRefusesNamingTheCondition) {
  Scenario s = LoadScenario(Shipped("quadrotor_3d_paper_gains.yaml"));
  s.sim.duration = 1.0;  // the verdict needs no more
  const Verification v = VerifyDesign(s);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(v.certificate.feasible);
  EXPECT_NE(v.failure.find("certificate: condition tau_bar[0] fails"), std::string::npos)
      << v.failure;
}

TEST(VerifyDesign, RefusesACertifiedDesignWhoseClosedLoopMissesTheTask) {
  Scenario s = LoadScenario(kSmall);
  s.plant.mass = 1e5;  // bounds.m_lower = 1 misstates it: certified, but far too weak
  const Verification v = VerifyDesign(s);
  EXPECT_TRUE(v.certificate.feasible);
  EXPECT_TRUE(v.ran);
  EXPECT_FALSE(v.passed);
  EXPECT_NE(v.failure.find("left the tube"), std::string::npos) << v.failure;
}

TEST(Certify, NamesTheConditionWithTheSmallestRelativeMargin) {
  const Scenario s = LoadScenario(kSmall);
  const CertificateFigures f = Certify(s);
  ASSERT_TRUE(f.feasible);
  double smallest = std::numeric_limits<double>::infinity();
  for (const FeasibilityCondition& c : f.report.conditions) {
    smallest =
        std::min(smallest, c.margin / std::max(std::fabs(c.required), std::fabs(c.available)));
  }
  EXPECT_DOUBLE_EQ(f.binding_margin, smallest);
  EXPECT_EQ(f.binding, "r_max<=r_a");  // 0.05 of 0.5 (v_bar: 0.0234 of 0.2)
  EXPECT_TRUE(f.active.empty());       // the hand-tuned design is far from every edge
}

TEST(SearchDesign, ReturnsOnlyCertifiedCandidatesFasterThanTheInputFirst) {
  const Scenario input = LoadScenario(kSmall);
  SearchOptions options;
  options.evaluations = 12;
  options.certificate_evaluations = 80;
  const SearchResult result = SearchDesign(input, options);
  EXPECT_GT(result.widest.tuning.k1, input.tube.k1);  // the hand-tuned tube is far from the edge
  ASSERT_FALSE(result.candidates.empty());
  EXPECT_LT(result.candidates.front().reach_estimate, result.input.reach_estimate);
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    const Candidate& c = result.candidates[i];
    const Scenario s = WithTuning(input, c.tuning);
    EXPECT_TRUE(CheckScenarioFeasibility(s).feasible()) << "candidate " << i;
    EXPECT_TRUE(c.within_limits) << "candidate " << i;
    if (i > 0) {
      EXPECT_LE(result.candidates[i - 1].reach_estimate, c.reach_estimate);
    }
    // Every gain within the widest certified c_bar.
    EXPECT_LE(std::hypot(c.tuning.k2, c.tuning.k3), result.widest.tuning.k1 * (1 + 1e-9));
  }
}

TEST(SearchDesign, RejectsWhatItCannotDesign) {
  EXPECT_THROW(SearchDesign(LoadScenario(Shipped("comparison_rt_stt.yaml")), {}),
               std::invalid_argument);
  Scenario small_s = LoadScenario(kSmall);
  small_s.initial_set.radius = 0.3;  // r_max = 0.45 > d_S: no tuned key moves it
  try {
    SearchDesign(small_s, {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("r_max<=d_S"), std::string::npos) << e.what();
  }
  SearchOptions one;
  one.evaluations = 1;
  EXPECT_THROW(SearchDesign(LoadScenario(kSmall), one), std::invalid_argument);
}

}  // namespace
}  // namespace stt::design
