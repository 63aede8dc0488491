// The one exit-code table (stt/exit_codes.hpp) against what else states the codes: the run's
// outcomes (stt/run.hpp), the scripts' EXIT_* constants (deploy/lib/processes.sh) and the table
// in docs/RUN.md, which must be the one printed here on a mismatch.
#include "stt/exit_codes.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "stt/run.hpp"

namespace stt {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summary.json outcome of a code the run can end with, "-" for the others.
std::string OutcomeName(ToolExit exit) {
  for (const RunOutcomeInfo& row : RunOutcomeTable()) {
    if (ExitCode(row.outcome) == Code(exit)) return std::string("`") + row.name + "`";
  }
  return "-";
}

// docs/RUN.md's table as it must read.
std::string MarkdownTable() {
  std::string md =
      "| code | script constant | outcome (`summary.json` `outcome`) | meaning |\n"
      "| --- | --- | --- | --- |\n";
  for (const ToolExitInfo& row : kToolExitTable) {
    md += "| " + std::to_string(Code(row.exit)) + " | `" + row.shell_name + "` | " +
          OutcomeName(row.exit) + " | " + row.meaning + " |\n";
  }
  return md;
}

TEST(TheExitCodeTable, HasEachCodeAndEachScriptNameOnce) {
  std::set<int> codes;
  std::set<std::string> names;
  for (const ToolExitInfo& row : kToolExitTable) {
    EXPECT_TRUE(codes.insert(Code(row.exit)).second) << Code(row.exit);
    EXPECT_TRUE(names.insert(row.shell_name).second) << row.shell_name;
  }
}

TEST(TheExitCodeTable, GivesTheRunOutcomesTheirCodes) {
  EXPECT_EQ(ExitCode(RunOutcome::kTaskMet), Code(ToolExit::kOk));
  EXPECT_EQ(ExitCode(RunOutcome::kInfeasible), Code(ToolExit::kRefused));
  EXPECT_EQ(ExitCode(RunOutcome::kBadInput), Code(ToolExit::kBadInput));
  EXPECT_EQ(ExitCode(RunOutcome::kTaskNotMet), Code(ToolExit::kNotMet));
  EXPECT_EQ(ExitCode(RunOutcome::kFault), Code(ToolExit::kFault));
  for (const RunOutcomeInfo& row : RunOutcomeTable()) {
    EXPECT_NE(OutcomeName(static_cast<ToolExit>(ExitCode(row.outcome))), "-") << row.name;
  }
}

// Every EXIT_NAME=N in processes.sh is a row of the table with that code, and every row is there.
TEST(TheExitCodeTable, IsTheOneTheScriptsUse) {
  const std::string text = Slurp(std::string(STT_SOURCE_DIR) + "/deploy/lib/processes.sh");
  std::map<std::string, int> shell;
  const std::regex assignment(R"(^(EXIT_[A-Z_]+)=([0-9]+)\b)", std::regex::multiline);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), assignment);
       it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(shell.emplace((*it)[1].str(), std::stoi((*it)[2].str())).second)
        << (*it)[1].str() << " defined twice";
  }
  std::map<std::string, int> table;
  for (const ToolExitInfo& row : kToolExitTable) table[row.shell_name] = Code(row.exit);
  EXPECT_EQ(shell, table);
}

TEST(TheExitCodeTable, IsTheOneDocsRunMdLists) {
  const std::string doc = Slurp(std::string(STT_SOURCE_DIR) + "/docs/RUN.md");
  const std::string expected = MarkdownTable();
  EXPECT_NE(doc.find("## Exit codes\n\n" + expected + "\n"), std::string::npos)
      << "docs/RUN.md, section \"Exit codes\", must hold this table:\n"
      << expected;
}

}  // namespace
}  // namespace stt
