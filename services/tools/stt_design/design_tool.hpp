// stt-design's command (the search, the re-check of the best candidates in the closed loop, the
// header and the file written) and its text forms; the main holds the command line. The search
// itself is design.hpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "design.hpp"
#include "stt/run.hpp"

namespace stt::design {

// Exit codes (the run's table, stt/run.hpp).
inline constexpr int kWritten = ExitCode(RunOutcome::kTaskMet);
inline constexpr int kRefused = ExitCode(RunOutcome::kInfeasible);  // no candidate passed
inline constexpr int kBadInput = ExitCode(RunOutcome::kBadInput);
inline constexpr int kFault = ExitCode(RunOutcome::kFault);  // the output could not be written

struct ToolOptions {
  std::string path;      // the input scenario
  std::string out_path;  // --out
  std::string name;      // --name ("" = the input's)
  std::string log_path;  // --log CSV ("" = none)
  SearchOptions search;
  int verify = 5;
  bool quiet = false;
};

// Searches, re-checks, and writes the design as the options say; the exit code.
int RunDesignTool(const ToolOptions& options);

// "tau_bar[0]: required 12.9, available 13 (margin 0.1, 0.77 %)" (the name alone when absent).
std::string ConditionText(const FeasibilityReport& report, const std::string& name);
// The tuned keys and their values as written ("tube.k1" -> "0.5", "controller.p_v" ->
// "[1.0, 2.0]").
std::vector<std::pair<std::string, std::string>> TuningRows(const Tuning& t);
// The --log CSV: its header line and one row per evaluation (both end with a newline).
std::string EvaluationCsvHeader();
std::string EvaluationCsvRow(const char* phase, const Candidate& c, double objective);
// The command line that made the file, as the header shows it ("stt-design IN --out OUT ...").
std::string RerunCommand(const ToolOptions& options, const Scenario& input);
// The input keeps its keys when it met the task within the limits and no candidate did, or the
// chosen one reaches later in the closed loop.
bool InputWins(const Verification& before, bool input_within_limits, bool have_candidate,
               const Verification& after);

}  // namespace stt::design
