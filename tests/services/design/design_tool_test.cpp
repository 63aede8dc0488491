// stt-design's command parts without a search: the texts of the header (the condition, the tuned
// keys, the command that re-makes the file), the --log CSV, and when the input keeps its keys.
// The search and the file written: design_test.cpp and design_tool.sh.
#include "design_tool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace stt::design {
namespace {

Tuning SomeTuning() {
  Tuning t;
  t.k1 = 0.5;
  t.k2 = 0.25;
  t.k3 = 2.0;
  t.epsilon = 0.1;
  t.nu = 3.0;
  t.v_max = 1.5;
  t.mu_v = 4.0;
  t.p_v = (Vec(2) << 1.0, 0.125).finished();
  t.q_v = (Vec(2) << 2.0, 3.0).finished();
  t.psi_a = 0.75;
  return t;
}

TEST(DesignToolText, TheConditionLineGivesRequiredAvailableAndTheRelativeMargin) {
  FeasibilityReport report;
  FeasibilityCondition c;
  c.name = "tau_bar[0]";
  c.required = 12.9;
  c.available = 13.0;
  c.margin = 0.1;
  report.conditions.push_back(c);
  EXPECT_EQ(ConditionText(report, "tau_bar[0]"),
            "tau_bar[0]: required 12.9, available 13 (margin 0.1, 0.769231 %)");
  EXPECT_EQ(ConditionText(report, "absent"), "absent");
}

TEST(DesignToolText, TheTunedKeysReadAsTheyAreWritten) {
  const auto rows = TuningRows(SomeTuning());
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0], (std::pair<std::string, std::string>{"tube.k1", "0.5"}));
  EXPECT_EQ(rows[2], (std::pair<std::string, std::string>{"tube.k3", "2.0"}));
  EXPECT_EQ(rows[7], (std::pair<std::string, std::string>{"controller.p_v", "[1.0, 0.125]"}));
  EXPECT_EQ(rows[9], (std::pair<std::string, std::string>{"controller.psi_a", "0.75"}));
}

TEST(DesignToolText, TheLogRowHasOneFieldPerHeaderColumn) {
  Candidate c;
  c.tuning = SomeTuning();
  c.certificate.feasible = true;
  c.certificate.binding = "tau_bar[1]";
  c.certificate.binding_margin = 0.02;
  c.reach_estimate = 7.25;
  c.tube_reach_time = 8.5;
  const std::string row = EvaluationCsvRow("local", c, 7.25);
  EXPECT_EQ(row,
            "local,0.5,0.25,2.0,0.1,3.0,1.5,4.0,1.0,2.0,0.75,1,1,7.25,8.5,7.25,tau_bar[1],0.02\n");
  const std::string header = EvaluationCsvHeader();
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(DesignToolText, TheRerunCommandNamesOnlyTheOptionsThatDifferFromTheDefaults) {
  Scenario input;
  input.sim.dt = 0.001;
  ToolOptions o;
  o.path = "some/dir/in.yaml";
  o.out_path = "/elsewhere/out.yaml";
  o.search.search_dt = 0.005;
  EXPECT_EQ(RerunCommand(o, input),
            "stt-design in.yaml --out out.yaml --evaluations 300 --seed 1 --search-dt 0.005");
  o.search.limits.max_speed = 2.0;
  o.search.global_algorithm = "direct";
  o.search.spread = 10.0;
  o.search.global_fraction = 0.25;
  o.name = "fast";
  EXPECT_EQ(RerunCommand(o, input),
            "stt-design in.yaml --out out.yaml --evaluations 300 --seed 1 --max-speed 2.0 "
            "--search-dt 0.005 --global-fraction 0.25 --global-algorithm direct --spread 10.0 "
            "--name fast");
}

TEST(DesignToolChoice, TheInputKeepsItsKeysOnlyWhenItPassedAndNoCandidateIsFaster) {
  Verification before, after;
  before.passed = true;
  before.run.reach_time = 10.0;
  after.passed = true;
  after.run.reach_time = 8.0;
  EXPECT_FALSE(InputWins(before, true, true, after));  // the candidate is faster
  EXPECT_TRUE(InputWins(before, true, false, after));  // no candidate
  after.run.reach_time = 11.0;
  EXPECT_TRUE(InputWins(before, true, true, after));    // the candidate is slower
  EXPECT_FALSE(InputWins(before, false, true, after));  // the input is beyond the limits
  before.passed = false;
  EXPECT_FALSE(InputWins(before, true, false, after));
}

}  // namespace
}  // namespace stt::design
