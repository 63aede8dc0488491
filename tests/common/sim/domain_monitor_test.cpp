// The certificate monitor's domain check (docs/CERTIFICATE.md, "Where the tube can go"): every run
// of a scenario with bounds.domain measures its tube balls against the certificate's enclosure and
// its state against the domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "stt/certificate_monitor.hpp"
#include "stt/closed_loop.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

Scenario Spacecraft() {
  return LoadScenario(std::string(STT_SOURCE_DIR) + "/deploy/scenarios/spacecraft_attitude.yaml");
}

TEST(DomainMonitor, MeasuresTheTubeInsideTheEnclosureAndTheStateInsideTheDomainAtEveryStep) {
  Scenario s = Spacecraft();
  s.sim.duration = 20.0;
  const FeasibilityReport report = CheckScenarioFeasibility(s);
  ASSERT_TRUE(report.feasible()) << report.failure_message();
  RunRecorder recorder(s, report, "");
  const RunSummary summary = RunClosedLoop(s, recorder);
  const DomainCheck& d = summary.certificate.domain;
  ASSERT_TRUE(d.present);
  EXPECT_TRUE(d.holds());
  EXPECT_EQ(d.samples, summary.steps);
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_GE(d.tube_lower[i], d.enclosure_lower[i]);
    EXPECT_LE(d.tube_upper[i], d.enclosure_upper[i]);
    EXPECT_LE(d.tube_lower[i], d.state_lower[i]);  // the state is inside its tube
    EXPECT_GE(d.tube_upper[i], d.state_upper[i]);
  }
  EXPECT_DOUBLE_EQ(d.domain_upper[2], 1.555);
  EXPECT_DOUBLE_EQ(d.enclosure_upper[2], report.enclosure.upper[2]);
}

TEST(DomainMonitor, FailsACertifiedRunWhoseTubeLeavesTheEnclosure) {
  // An enclosure the run leaves (as if the derivation were wrong): the monitor must say so.
  Scenario s = Spacecraft();
  s.sim.duration = 20.0;
  FeasibilityReport report = CheckScenarioFeasibility(s);
  ASSERT_TRUE(report.feasible());
  report.enclosure.upper[0] = 0.0;  // the tube ball around c(0) = 0 already reaches r_max > 0
  RunRecorder recorder(s, report, "");
  const RunSummary summary = RunClosedLoop(s, recorder);
  EXPECT_GT(summary.certificate.domain.exceedances, 0);
  EXPECT_DOUBLE_EQ(summary.certificate.domain.t, 0.0);
  const std::vector<std::string> exceeded = summary.certificate.exceeded();
  EXPECT_NE(std::find(exceeded.begin(), exceeded.end(), "certificate exceeded: domain"),
            exceeded.end());
  // No bounds.domain: no entry.
  s.bounds.domain_lower = Vec();
  s.bounds.domain_upper = Vec();
  s.bounds.vm_max = Vec::Constant(3, 1.0);  // (refused without a domain; the check is reported)
  RunRecorder plain(s, CheckScenarioFeasibility(s), "");
  EXPECT_FALSE(RunClosedLoop(s, plain).certificate.domain.present);
}

}  // namespace
}  // namespace stt
