// The paper's case studies and its comparison, run to the end through the in-process loop.
#include <gtest/gtest.h>

#include <string>

#include "stt/closed_loop.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

RunSummary RunCase(const std::string& name) {
  const Scenario s = LoadScenario(std::string(STT_SOURCE_DIR) + "/deploy/scenarios/" + name);
  const FeasibilityReport report = CheckScenarioFeasibility(s);
  EXPECT_TRUE(report.feasible()) << name << ": " << report.first_failure()->name;
  RunRecorder recorder(s, report, "");
  return RunClosedLoop(s, recorder);
}

void ExpectTaskMet(const RunSummary& s) {
  EXPECT_TRUE(s.reached) << s.scenario;
  EXPECT_EQ(s.tube_exits, 0) << s.scenario;
  EXPECT_EQ(s.collisions, 0) << s.scenario;
  EXPECT_EQ(s.contact_steps, 0) << s.scenario;
  EXPECT_LE(s.max_tau_ratio, 1.0) << s.scenario;
  EXPECT_LT(s.max_funnel_ratio, 1.0) << s.scenario;
  EXPECT_EQ(s.flagged_commands, 0) << s.scenario;
}

TEST(CaseStudy, MobileRobot2dReachesTheTargetInsideItsTubeWithinTheInputBound) {
  ExpectTaskMet(RunCase("mobile_robot_2d.yaml"));
}

TEST(CaseStudy, Quadrotor3dReachesTheTargetInsideItsTubeWithinTheInputBound) {
  ExpectTaskMet(RunCase("quadrotor_3d.yaml"));
}

TEST(CaseStudy, SpacecraftReachesTheDesiredAttitudeInsideItsTubeWithinTheInputBound) {
  ExpectTaskMet(RunCase("spacecraft_attitude.yaml"));
}

// Section VII-A: the baseline exceeds tau_max while the proposed method, on the same task and
// parameters, stays within it.
TEST(CaseStudy, ComparisonBaselineExceedsTauMaxWhileTheProposedMethodDoesNot) {
  const RunSummary proposed = RunCase("comparison_input_constrained.yaml");
  ExpectTaskMet(proposed);
  const RunSummary baseline = RunCase("comparison_rt_stt.yaml");
  EXPECT_GT(baseline.max_tau_ratio, 1.0);
  EXPECT_EQ(baseline.collisions, 0);
}

}  // namespace
}  // namespace stt
