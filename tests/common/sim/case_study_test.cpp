// The paper's case studies and its comparison, run to the end through the in-process loop.
#include <gtest/gtest.h>

#include <string>
#include <vector>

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
  // The run stays within every bound the certificate states (the monitor's block), Assumption 4
  // violations included (the 2-D case crowds, docs/CERTIFICATE.md).
  EXPECT_TRUE(s.certificate.certified) << s.scenario;
  for (const CertificateEntry& e : s.certificate.entries) {
    EXPECT_EQ(e.inside.exceedances, 0)
        << s.scenario << ": " << ToString(e.quantity) << " observed " << e.inside.observed
        << " at t " << e.inside.t << ", bound " << e.bound;
    EXPECT_EQ(e.outside.exceedances, 0)
        << s.scenario << ": " << ToString(e.quantity) << " outside Assumption 4, observed "
        << e.outside.observed << " at t " << e.outside.t << ", bound " << e.bound;
  }
  EXPECT_TRUE(s.unmet.empty()) << s.scenario;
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
  // The certificate is the proposed method's: the baseline's run is reported against it, not
  // judged by it (its tube moves faster than c_bar, its input exceeds tau_max).
  EXPECT_FALSE(baseline.certificate.certified);
  EXPECT_FALSE(baseline.certificate.entry(CertifiedQuantity::kInput).holds());
  EXPECT_EQ(baseline.unmet, std::vector<std::string>{"|tau| > tau_max"});
}

}  // namespace
}  // namespace stt
