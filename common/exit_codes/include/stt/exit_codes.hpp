// The exit codes of every tool and process of the project (stt-sim, the stack's processes,
// deploy/launch.sh, stt-check, stt-design, stt-campaign, stt-topic, stt-record, stt-bag,
// stt-replay, stt-plant-check), defined once. The run's outcomes (stt/run.hpp RunOutcome) are
// the codes 0 to 4; deploy/lib/processes.sh names each code for the scripts (EXIT_*) and
// docs/RUN.md lists them: tests/common/exit_codes/exit_codes_test.cpp checks both against this
// table.
#pragma once

namespace stt {

enum class ToolExit : int {
  kOk = 0,
  kRefused = 1,
  kBadInput = 2,
  kNotMet = 3,
  kFault = 4,
  kBadBag = 5,
  kInterrupted = 130,
};

struct ToolExitInfo {
  ToolExit exit;
  const char* shell_name;  // its constant in deploy/lib/processes.sh
  const char* meaning;     // one line per tool family, for docs/RUN.md and --help texts
};

inline constexpr ToolExitInfo kToolExitTable[] = {
    {ToolExit::kOk, "EXIT_TASK_MET",
     "success: the run met the task; stt-check: feasible; stt-design: design written; "
     "stt-campaign: no violation; stt-replay --lockstep: equal; stt-plant-check: every item "
     "passed"},
    {ToolExit::kRefused, "EXIT_INFEASIBLE",
     "refused: the feasibility check refused the design, nothing ran; stt-design: no certified "
     "design found; stt-topic: no such topic"},
    {ToolExit::kBadInput, "EXIT_CONFIG",
     "bad input: malformed scenario, option or DDS profile; nothing ran"},
    {ToolExit::kNotMet, "EXIT_TASK_NOT_MET",
     "not met: the run finished without meeting the task; stt-campaign: some run violated the "
     "certificate; stt-replay --lockstep: the runs differ; stt-plant-check: an item failed"},
    {ToolExit::kFault, "EXIT_FAULT",
     "fault: a stage stopped answering, a DDS or I/O error, a signal, an unexpected error"},
    {ToolExit::kBadBag, "EXIT_BAD_BAG", "bad bag: stt-bag, stt-replay cannot read the bag"},
    {ToolExit::kInterrupted, "EXIT_INTERRUPTED",
     "interrupted: deploy/launch.sh stopped by SIGINT or SIGTERM (128 + SIGINT)"},
};

constexpr int Code(ToolExit exit) { return static_cast<int>(exit); }

}  // namespace stt
