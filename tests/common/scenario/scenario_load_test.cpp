// Valid scenario files load with every field as written, and absent optional keys take their
// documented defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "../test_vec.hpp"
#include "scenario_test_data.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

using test::V;

// Exact comparison: the values were written as decimal literals and parse to the same doubles.
void ExpectVec(const Vec& actual, const Vec& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (Eigen::Index i = 0; i < actual.size(); ++i)
    EXPECT_EQ(actual(i), expected(i)) << "[" << i << "]";
}

TEST(ACompleteScenarioFile, LoadsWithEveryFieldAsWritten) {
  const Scenario s = ParseScenario(test::kValid2d, "valid2d");
  EXPECT_EQ(s.name, "mobile_robot_2d");
  EXPECT_EQ(s.source_path, "");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.method, Method::kInputConstrained);

  EXPECT_EQ(s.plant.model, PlantModel::kPlanarBody);
  EXPECT_EQ(s.plant.mass, 4.0);
  EXPECT_EQ(s.plant.inertia.size(), 0);
  EXPECT_EQ(s.plant.damping, 0.2);
  ExpectVec(s.plant.disturbance.bound, V(0.1, 0.1));
  EXPECT_EQ(s.plant.disturbance.seed, 7u);
  ExpectVec(s.plant.x0, V(0.0, -0.3));
  ExpectVec(s.plant.v0, V(0.01, 0.02));

  ExpectVec(s.bounds.tau_max, V(13.0, 13.0));
  EXPECT_EQ(s.bounds.m_lower, 0.25);
  EXPECT_EQ(s.bounds.m_i, 0.25);
  ExpectVec(s.bounds.d_max, V(0.1, 0.1));
  ExpectVec(s.bounds.vm_max, V(0.05, 0.05));

  ExpectVec(s.initial_set.center, V(0.0, -0.3));
  EXPECT_EQ(s.initial_set.radius, 0.8);
  ExpectVec(s.target_set.center, V(3.0, 3.0));
  EXPECT_EQ(s.target_set.radius, 0.8);

  ExpectVec(s.tube.start, V(0.0, -0.3));
  ExpectVec(s.tube.target, V(3.0, 3.0));
  EXPECT_EQ(s.tube.target_radius, 0.8);
  EXPECT_EQ(s.tube.k1, 0.06);
  EXPECT_EQ(s.tube.k2, 0.03);
  EXPECT_EQ(s.tube.k3, 0.03);
  EXPECT_EQ(s.tube.epsilon, 0.1);
  EXPECT_EQ(s.tube.acting_radius, 0.5);
  EXPECT_EQ(s.tube.r_max, 0.45);
  EXPECT_EQ(s.tube.r_min, 0.4);
  EXPECT_EQ(s.tube.nu, 50.0);

  EXPECT_EQ(s.controller.v_max, 0.25);
  EXPECT_EQ(s.controller.mu_v, 0.5);
  ExpectVec(s.controller.p_v, V(0.05, 0.05));
  ExpectVec(s.controller.q_v, V(0.005, 0.005));
  EXPECT_EQ(s.controller.psi_a, 1.0);
  EXPECT_FALSE(s.rt_stt.has_value());

  EXPECT_EQ(s.obstacles.speed_bound, 0.025);
  EXPECT_EQ(s.obstacles.measurement_noise, 0.002);
  EXPECT_EQ(s.obstacles.measurement_seed, 11u);
  ASSERT_EQ(s.obstacles.list.size(), 2u);
  ExpectVec(s.obstacles.list[0].center, V(1.0, 1.2));
  EXPECT_EQ(s.obstacles.list[0].radius, 0.2);
  ExpectVec(s.obstacles.list[0].velocity, V(0.01, -0.02));
  ExpectVec(s.obstacles.list[1].center, V(2.0, 0.5));
  EXPECT_EQ(s.obstacles.list[1].radius, 0.3);
  ExpectVec(s.obstacles.list[1].velocity, V(0.0, 0.0));
  ASSERT_TRUE(s.obstacles.random.has_value());
  EXPECT_EQ(s.obstacles.random->count, 20);
  EXPECT_EQ(s.obstacles.random->seed, 3u);
  EXPECT_EQ(s.obstacles.random->radius_min, 0.1);
  EXPECT_EQ(s.obstacles.random->radius_max, 0.25);
  ExpectVec(s.obstacles.random->region_min, V(-1.0, -1.0));
  ExpectVec(s.obstacles.random->region_max, V(4.0, 4.0));

  EXPECT_EQ(s.sim.dt, 0.001);
  EXPECT_EQ(s.sim.duration, 400.0);
  EXPECT_EQ(s.sim.clock, ClockMode::kRealtime);
  EXPECT_EQ(s.sim.settle_time, 2.5);
}

TEST(AScenarioWithOnlyRequiredKeys, TakesTheDocumentedDefaults) {
  const Scenario s = ParseScenario(test::kMinimal2d);
  EXPECT_EQ(s.method, Method::kInputConstrained);
  EXPECT_EQ(s.plant.model, PlantModel::kQuadrotor);
  EXPECT_EQ(s.plant.mass, 1.2);
  EXPECT_EQ(s.plant.disturbance.bound.size(), 0);  // no disturbance
  ExpectVec(s.plant.v0, V(0.0, 0.0));
  EXPECT_FALSE(s.rt_stt.has_value());
  EXPECT_TRUE(s.obstacles.list.empty());
  EXPECT_FALSE(s.obstacles.random.has_value());
  EXPECT_EQ(s.obstacles.measurement_noise, 0.0);
  EXPECT_EQ(s.obstacles.measurement_seed, 1u);
  EXPECT_EQ(s.sim.clock, ClockMode::kLockstep);
  EXPECT_EQ(s.sim.settle_time, 5.0);
  EXPECT_EQ(s.sim.dt, 0.01);
  EXPECT_EQ(s.sim.duration, 100.0);
  EXPECT_TRUE(InitialObstacles(s).empty());
}

TEST(A3dSpacecraftScenarioWithTheRtSttBaseline, LoadsItsInertiaAndRtSttParameters) {
  const Scenario s = ParseScenario(test::kValid3dRtStt);
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.method, Method::kRtStt);
  EXPECT_EQ(s.plant.model, PlantModel::kSpacecraft);
  ExpectVec(s.plant.inertia, V(1.5, 1.2, 1.0));
  EXPECT_EQ(s.plant.mass, 0.0);
  ExpectVec(s.plant.v0, V(0.0, 0.0, 0.0));
  ExpectVec(s.controller.p_v, V(0.05, 0.06, 0.07));
  EXPECT_EQ(s.controller.psi_a, 2.0);
  ASSERT_TRUE(s.rt_stt.has_value());
  EXPECT_EQ(s.rt_stt->t_c, 200.0);
  EXPECT_EQ(s.rt_stt->gain, 10.0);
  ASSERT_TRUE(s.obstacles.random.has_value());
  EXPECT_EQ(s.obstacles.random->radius_min, s.obstacles.random->radius_max);
  EXPECT_EQ(s.sim.clock, ClockMode::kLockstep);
}

TEST(AnInfeasibleButWellFormedDesign, LoadsBecauseFeasibilityIsAReportNotAnError) {
  std::string text = test::kValid2d;
  // k2 < v_o, r_max > r_a, x0 outside S and outside Gamma(0), v_max tiny: all paper conditions.
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("  k2: 0.03", "  k2: 0.001");
  replace("  acting_radius: 0.5", "  acting_radius: 0.1");
  replace("  x0: [0.0, -0.3]", "  x0: [10.0, -10.0]");
  replace("  v_max: 0.25", "  v_max: 0.0001");
  replace("  tau_max: [13.0, 13.0]", "  tau_max: [0.001, 0.001]");
  EXPECT_NO_THROW(ParseScenario(text));
}

TEST(NumbersInAScenario, AcceptTheUsualYamlSpellings) {
  std::string text = test::kMinimal2d;
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("  mass: 1.2", "  mass: +1.2");
  replace("  k1: 0.06", "  k1: 6e-2");
  replace("  k2: 0.03", "  k2: .03");
  replace("  nu: 50.0", "  nu: 50");
  replace("  duration: 100.0", "  duration: 100.");
  text += "  settle_time: 1E1\n";
  replace("  speed_bound: 0.0\n", "  speed_bound: 0.0\n  measurement_seed: 18446744073709551615\n");
  const Scenario s = ParseScenario(text);
  EXPECT_EQ(s.plant.mass, 1.2);
  EXPECT_EQ(s.tube.k1, 0.06);
  EXPECT_EQ(s.tube.k2, 0.03);
  EXPECT_EQ(s.tube.nu, 50.0);
  EXPECT_EQ(s.sim.duration, 100.0);
  EXPECT_EQ(s.sim.settle_time, 10.0);
  EXPECT_EQ(s.obstacles.measurement_seed, 18446744073709551615u);
}

TEST(LoadScenario, ReadsAFileAndRemembersItsPath) {
  const std::string path = std::string(STT_BINARY_DIR) + "/scenario_load_test_valid.yaml";
  {
    std::ofstream out(path);
    out << test::kValid2d;
  }
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.source_path, path);
  EXPECT_EQ(s.name, "mobile_robot_2d");
}

TEST(DesignFromScenario, CopiesTheDesignersKnowledgeAndTheInitialState) {
  const Scenario s = ParseScenario(test::kValid2d);
  const DesignInputs d = DesignFromScenario(s);
  ExpectVec(d.tube.start, s.initial_set.center);
  ExpectVec(d.tube.target, s.target_set.center);
  EXPECT_EQ(d.tube.nu, s.tube.nu);
  EXPECT_EQ(d.tube.r_min, s.tube.r_min);
  ExpectVec(d.controller.q_v, s.controller.q_v);
  EXPECT_EQ(d.controller.psi_a, 1.0);
  ExpectVec(d.bounds.tau_max, V(13.0, 13.0));
  ExpectVec(d.bounds.vm_max, V(0.05, 0.05));
  EXPECT_EQ(d.bounds.m_lower, 0.25);
  EXPECT_EQ(d.speed_bound, 0.025);
  EXPECT_EQ(d.initial_set.radius, 0.8);
  ExpectVec(d.target_set.center, V(3.0, 3.0));
  EXPECT_EQ(d.initial_state.t, 0.0);
  ExpectVec(d.initial_state.x, V(0.0, -0.3));
  ExpectVec(d.initial_state.v, V(0.01, 0.02));
  const std::vector<Obstacle> obstacles = InitialObstacles(s);
  ASSERT_EQ(d.initial_obstacles.size(), obstacles.size());
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    EXPECT_EQ(d.initial_obstacles[k].id, obstacles[k].id);
    ExpectVec(d.initial_obstacles[k].center, obstacles[k].center);
    EXPECT_EQ(d.initial_obstacles[k].radius, obstacles[k].radius);
  }
}

TEST(ToString, GivesTheYamlSpellingOfEachEnum) {
  EXPECT_STREQ(ToString(Method::kInputConstrained), "input_constrained");
  EXPECT_STREQ(ToString(Method::kRtStt), "rt_stt");
  EXPECT_STREQ(ToString(PlantModel::kPlanarBody), "planar_body");
  EXPECT_STREQ(ToString(PlantModel::kQuadrotor), "quadrotor");
  EXPECT_STREQ(ToString(PlantModel::kSpacecraft), "spacecraft");
  EXPECT_STREQ(ToString(ClockMode::kLockstep), "lockstep");
  EXPECT_STREQ(ToString(ClockMode::kRealtime), "realtime");
}

}  // namespace
}  // namespace stt
