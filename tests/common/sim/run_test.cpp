// The one definition of a run: verdict, exit codes and checked output files.
#include "stt/run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "stt/run_outputs.hpp"

namespace stt {
namespace {

RunSummary MetSummary() {
  RunSummary s;
  s.reached = true;
  s.reach_time = 10.0;
  s.max_tau_ratio = 0.5;
  return s;
}

TEST(RunVerdict, IsTaskMetOnlyWhenReachedInsideTheTubeWithoutCollisionWithinTheInputBound) {
  RunSummary s = MetSummary();
  JudgeRun(s, "");
  EXPECT_EQ(s.outcome, RunOutcome::kTaskMet);
  EXPECT_TRUE(s.unmet.empty());
  EXPECT_EQ(ExitCode(s.outcome), 0);
}

TEST(RunVerdict, NamesEveryMissedCriterion) {
  RunSummary s = MetSummary();
  s.reached = false;
  s.tube_exits = 2;
  s.collisions = 1;
  s.max_tau_ratio = 11.3;
  JudgeRun(s, "");
  EXPECT_EQ(s.outcome, RunOutcome::kTaskNotMet);
  EXPECT_EQ(s.unmet, (std::vector<std::string>{"not reached", "left the tube", "collision",
                                               "|tau| > tau_max"}));
  EXPECT_EQ(ExitCode(s.outcome), 3);
}

TEST(RunVerdict, FailsTheBaselineWhoseInputExceedsTheBoundWhateverTheMethod) {
  RunSummary s = MetSummary();
  s.method = "rt_stt";
  s.max_tau_ratio = 1.0000001;
  JudgeRun(s, "");
  EXPECT_EQ(s.outcome, RunOutcome::kTaskNotMet);
  s.max_tau_ratio = 1.0;  // at the bound is within it
  JudgeRun(s, "");
  EXPECT_EQ(s.outcome, RunOutcome::kTaskMet);
}

// The verdict's input criterion is the plant's (stt/input_bound.hpp): the same relative
// tolerance, and a NaN ratio (a NaN command somewhere in the run) is beyond the bound.
TEST(RunVerdict, JudgesTheInputBoundWithThePlantsToleranceAndNaNAsBeyondIt) {
  RunSummary s = MetSummary();
  s.max_tau_ratio = 1.0 + 0.5 * kInputBoundTolerance;
  EXPECT_TRUE(JudgeTask(s).within_input_bound);
  JudgeRun(s, "");
  EXPECT_EQ(s.outcome, RunOutcome::kTaskMet);
  s.max_tau_ratio = 1.0 + 2.0 * kInputBoundTolerance;
  EXPECT_FALSE(JudgeTask(s).within_input_bound);
  JudgeRun(s, "");
  EXPECT_EQ(s.unmet, std::vector<std::string>{"|tau| > tau_max"});
  s.max_tau_ratio = std::numeric_limits<double>::quiet_NaN();
  JudgeRun(s, "");
  EXPECT_EQ(s.unmet, std::vector<std::string>{"|tau| > tau_max"});
}

TEST(PlantInputBound, IsTheScenariosBoundButNoneForTheUnboundedBaseline) {
  Scenario s;
  s.method = Method::kInputConstrained;
  s.bounds.tau_max = Vec::Constant(2, 13.0);
  ASSERT_TRUE(PlantInputBound(s).has_value());
  EXPECT_EQ(*PlantInputBound(s), s.bounds.tau_max);
  s.method = Method::kRtStt;
  EXPECT_FALSE(PlantInputBound(s).has_value());
}

TEST(RunVerdict, IsAFaultWhenTheRunWasAbortedEvenIfTheNumbersLookFine) {
  RunSummary s = MetSummary();
  JudgeRun(s, "stage timeout at step 12");
  EXPECT_EQ(s.outcome, RunOutcome::kFault);
  EXPECT_EQ(s.unmet, (std::vector<std::string>{"stage timeout at step 12"}));
  EXPECT_EQ(ExitCode(s.outcome), 4);
}

TEST(RunOutcomeTable, GivesEveryOutcomeItsOwnExitCodeAndName) {
  std::set<int> codes;
  std::set<std::string> names;
  for (const RunOutcomeInfo& row : RunOutcomeTable()) {
    codes.insert(ExitCode(row.outcome));
    names.insert(row.name);
    EXPECT_EQ(std::string(ToString(row.outcome)), row.name);
  }
  EXPECT_EQ(codes, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(names.size(), 5u);
  EXPECT_EQ(ExitCode(RunOutcome::kInfeasible), 1);
  EXPECT_EQ(ExitCode(RunOutcome::kBadInput), 2);
}

TEST(OutputFile, ReportsAFullDiskInsteadOfLeavingAShortFile) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  OutputFile f("/dev/full");
  const std::string row(1 << 16, 'x');  // larger than the stdio buffer: the write itself fails
  EXPECT_THROW(
      {
        f.write(row);
        f.close();
      },
      std::runtime_error);
}

TEST(OutputFile, ReportsAFullDiskAtCloseForASmallWrite) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  OutputFile f("/dev/full");
  f.write("a short line\n");  // buffered: the error shows at the flush
  try {
    f.close();
    FAIL() << "close() on a full disk did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, NamesThePathItCannotOpen) {
  try {
    OutputFile f("/nonexistent-folder-of-stt/trace.csv");
    FAIL() << "opened a file in a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder-of-stt/trace.csv"),
              std::string::npos);
  }
}

TEST(WriteFileWhole, ReplacesTheDocumentAndLeavesNoPartialFile) {
  const auto dir = std::filesystem::temp_directory_path() / "stt_write_file_whole_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  WriteFileWhole(dir / "summary.json", "{\"a\": 1}\n");
  WriteFileWhole(dir / "summary.json", "{\"a\": 2}\n");
  std::ifstream in(dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"a\": 2}\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.partial"));
  EXPECT_THROW(WriteFileWhole(dir / "missing" / "summary.json", "x"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(SummaryToJson, WritesNonFiniteNumbersAsNullAndTheVerdict) {
  RunSummary s = MetSummary();
  s.required_tau = Vec::Zero(2);
  s.tau_max = Vec::Constant(2, 13.0);
  s.min_clearance = std::numeric_limits<double>::infinity();  // no obstacles at all
  s.scenario = "quote \" and backslash \\";
  JudgeRun(s, "");
  const nlohmann::ordered_json j = SummaryToJson(s, OutputOptions{});
  EXPECT_TRUE(j["min_clearance"].is_null());
  EXPECT_EQ(j["outcome"], "task_met");
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_EQ(j["task_met"], true);
  // The text parses back to the same document (the escaping is the library's).
  EXPECT_EQ(nlohmann::ordered_json::parse(j.dump(2)), j);
  EXPECT_EQ(nlohmann::ordered_json::parse(j.dump(2))["scenario"], s.scenario);
}

}  // namespace
}  // namespace stt
