// The certificate's sampled_funnel rows (docs/CERTIFICATE.md, "Sampled-data execution") on a
// design the continuous-time certificate accepts and whose sampled run leaves the velocity funnel.
#include <gtest/gtest.h>

#include <string>

#include "stt/closed_loop.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

const std::string kFunnelExit = std::string(STT_SOURCE_DIR) +
                                "/tests/common/sim/data/continuous_time_funnel_exit_quadrotor.yaml";

TEST(TheSampledCertificate,
     RefusesADesignTheContinuousTimeCertificateAcceptsAndWhoseRunLeavesTheFunnel) {
  Scenario s = LoadScenario(kFunnelExit);
  const FeasibilityReport continuous = CheckScenarioFeasibility(s, TimeModel::kContinuous);
  ASSERT_TRUE(continuous.feasible()) << continuous.failure_message();
  const FeasibilityReport sampled = CheckScenarioFeasibility(s);
  EXPECT_EQ(sampled.time_model, TimeModel::kSampled);
  ASSERT_FALSE(sampled.feasible());
  EXPECT_EQ(sampled.first_failure()->name.rfind("sampled_funnel[", 0), 0u)
      << sampled.failure_message();
  EXPECT_GT(sampled.sampled.index.maxCoeff(), 1.0);
  // The report keeps the paper's (continuous-time) verdict beside it.
  EXPECT_TRUE(sampled.sound.feasible);
  EXPECT_FALSE(sampled.sampled.holds);

  // And the refusal is right: run anyway, the sampled loop leaves the funnel.
  s.sim.duration = 10.0;
  RunRecorder recorder(s, continuous, "");
  const RunSummary summary = RunClosedLoop(s, recorder);
  EXPECT_GE(summary.max_funnel_ratio, 1.0);
}

TEST(TheSampledCertificate, AcceptsTheSameDesignSampledFineEnough) {
  // The index scales with dt: a tenth of the step brings this design under the condition, which
  // is what makes it a sampled-data condition and not a refusal of the design as such.
  Scenario s = LoadScenario(kFunnelExit);
  const double index = CheckScenarioFeasibility(s).sampled.index.maxCoeff();
  s.sim.dt /= 1.5 * index;
  const FeasibilityReport fine = CheckScenarioFeasibility(s);
  EXPECT_TRUE(fine.feasible()) << fine.failure_message();
  s.sim.duration = 10.0;
  RunRecorder recorder(s, fine, "");
  const RunSummary summary = RunClosedLoop(s, recorder);
  EXPECT_LT(summary.max_funnel_ratio, 1.0);
}

}  // namespace
}  // namespace stt
