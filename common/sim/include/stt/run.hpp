// What a run is, defined once for the in-process runner (stt-sim) and the distributed stack
// (stt-plant-sim): the step record, the aggregates of summary.json, the termination rule, the
// task verdict and the exit-code table. docs/RUN.md describes the contract.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stt/certificate_monitor.hpp"
#include "stt/controller.hpp"
#include "stt/exit_codes.hpp"
#include "stt/feasibility.hpp"
#include "stt/input_bound.hpp"
#include "stt/scenario.hpp"
#include "stt/tube.hpp"

namespace stt {

// How a run ended, and the process exit code of every tool that runs one (stt-sim,
// stt-plant-sim and therefore deploy/launch.sh): the codes 0 to 4 of the one exit-code table
// (stt/exit_codes.hpp). RunOutcomeTable() names them for summary.json.
enum class RunOutcome : int {
  kTaskMet = Code(ToolExit::kOk),  // reached T, never left the tube, no collision, |tau| in bound
  kInfeasible = Code(ToolExit::kRefused),  // the feasibility check refused the design; nothing ran
  kBadInput = Code(ToolExit::kBadInput),   // malformed scenario, option or DDS profile; nothing ran
  kTaskNotMet = Code(ToolExit::kNotMet),   // the run finished without meeting the task
  kFault = Code(ToolExit::kFault),  // aborted: a stage stopped answering, DDS or I/O error, signal
};

struct RunOutcomeInfo {
  RunOutcome outcome;
  const char* name;         // the "outcome" value in summary.json
  const char* description;  // one line for --help texts and docs
};
const std::vector<RunOutcomeInfo>& RunOutcomeTable();
const char* ToString(RunOutcome outcome);
constexpr int ExitCode(RunOutcome outcome) { return static_cast<int>(outcome); }

// The ControlFlag bits that say a command is not the control law's output: an unusable input
// (ZeroControlOutput or the brake) or the stale brake (as opposed to the informative
// outside-tube/outside-funnel flags).
inline constexpr std::uint32_t kControlErrorFlags =
    kControlNonFiniteState | kControlNonFiniteTube | kControlDimensionMismatch | kControlStaleInput;

// One lockstep step, everything the trace needs.
struct StepRecord {
  std::int64_t k = 0;
  PlantState state;        // x_k, v_k
  TubeSample tube;         // Gamma(t_k)
  ControlOutput control;   // tau_k
  double clearance = 0.0;  // min_j ||x - o_j|| - r_o_j over the TRUE obstacles (units)
  bool contact = false;    // Bullet contact test against the true obstacles
};

// The aggregates of summary.json (docs/RUN.md), the verdict included.
struct RunSummary {
  std::string scenario;
  bool feasible = false;
  double required_v = 0.0;
  double v_max = 0.0;
  Vec required_tau;
  Vec tau_max;
  bool reached = false;
  double reach_time = -1.0;  // s; -1 when not reached
  double max_tau_ratio = 0.0;
  std::int64_t tube_exits = 0;
  double min_clearance = 0.0;
  std::int64_t collisions = 0;
  double max_funnel_ratio = 0.0;
  std::int64_t steps = 0;
  double sim_time = 0.0;
  double wall_time = 0.0;
  // Beyond the contract (extra keys are allowed):
  std::int64_t obstacle_merges = 0;
  std::int64_t flagged_commands = 0;
  std::int64_t contact_steps = 0;  // steps in Bullet contact
  double min_radius = 0.0;
  std::string method;
  // Steps outside what the feasibility certificate covers (Assumption 4, docs/CERTIFICATE.md):
  std::int64_t merged_steps = 0;   // a merge of overlapping acting sets
  std::int64_t crowded_steps = 0;  // acting sets closer than 2 r_a, not merged
  std::int64_t clamped_steps = 0;  // lambda clamped: centre inside the r_min margin
  // What the certificate bounds, measured, beside each bound (stt/certificate_monitor.hpp).
  CertificateReport certificate;
  // The verdict (JudgeRun):
  RunOutcome outcome = RunOutcome::kTaskNotMet;
  std::vector<std::string> unmet;  // the task criteria the run missed, or the fault
};

// The task's criteria of a finished run, each judged here only (the one verdict: stt-sim, the
// plant simulator, the diff-drive bridge and stt-campaign read it).
struct TaskCriteria {
  bool reached = false;             // ends in T ("not reached")
  bool stayed_in_tube = false;      // tube_exits == 0 ("left the tube")
  bool collision_free = false;      // collisions == 0 ("collision")
  bool within_input_bound = false;  // WithinInputBound(max_tau_ratio) ("|tau| > tau_max")
  // "certificate exceeded: <name>" for every bound of a certified run the monitor saw exceeded
  // (CertificateReport::exceeded).
  std::vector<std::string> certificate_exceeded;
};
TaskCriteria JudgeTask(const RunSummary& summary);
// The names of the criteria a finished run missed, in the order above: "not reached", "left the
// tube", "collision", "|tau| > tau_max", then the certificate's. Empty when the task was met.
std::vector<std::string> UnmetCriteria(const RunSummary& summary);
// Sets summary.outcome and summary.unmet: kFault with the fault when `fault` is not empty,
// otherwise kTaskMet or kTaskNotMet from UnmetCriteria.
void JudgeRun(RunSummary& summary, const std::string& fault);

// The input bound a plant enforces on the commands it receives (stt-plant-sim in both clock
// modes: a command beyond it is dropped, counted and replaced by the bounded brake):
// bounds.tau_max, or none for the RT-STT baseline, which has no input bound by design and whose
// excess the run measures and judges (the comparison's point; stt-sim applies it as well).
std::optional<Vec> PlantInputBound(const Scenario& scenario);

// The index of the last step: ceil(duration / dt).
std::int64_t LastStep(const Scenario& scenario);

// Accumulates the summary from step records.
class SummaryAccumulator {
 public:
  SummaryAccumulator(const Scenario& scenario, const FeasibilityReport& report);
  void add(const StepRecord& record);
  // The aggregates so far, not yet judged.
  RunSummary finish(double wall_time_s) const;

 private:
  RunSummary s_;
  CertificateMonitor monitor_;
  Ball target_;
  bool in_target_ = false;
  double entered_target_at_ = -1.0;
};

// Termination rule: true once the state has stayed in T, with the tube inside T, for
// scenario.sim.settle_time seconds.
class SettleDetector {
 public:
  explicit SettleDetector(const Scenario& scenario);
  bool update(const StepRecord& record);

 private:
  Ball target_;
  double settle_time_;
  double since_ = -1.0;
};

struct OutputOptions {
  std::int64_t trace_every = 1;        // write every N-th step to trace.csv (1 = every step)
  std::int64_t obstacles_every = 100;  // write true obstacles every N-th step to obstacles.csv
};

class RunOutputWriter;

// The one recorder of a run: aggregates every step, decides when the run ends, writes
// trace.csv / obstacles.csv as it goes and summary.json with the verdict at the end.
class RunRecorder {
 public:
  // `out_dir` empty: no files. Throws std::runtime_error naming the path when the output files
  // cannot be created.
  RunRecorder(const Scenario& scenario, const FeasibilityReport& report, const std::string& out_dir,
              OutputOptions options = {});
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // Records step `record` (with the true obstacles of its instant); true when the run ends after
  // it (settled, or the last step). Throws std::runtime_error when a write fails.
  bool Record(const StepRecord& record, const std::vector<Obstacle>& truth);
  std::int64_t last_step() const { return last_step_; }
  // The judged summary (JudgeRun with `fault`); writes summary.json when there is an output
  // folder (whole or not at all). Throws std::runtime_error when a write fails.
  RunSummary Finish(double wall_time_s, const std::string& fault = "");

 private:
  SummaryAccumulator summary_;
  SettleDetector settle_;
  std::int64_t last_step_;
  OutputOptions options_;
  std::unique_ptr<RunOutputWriter> writer_;
};

}  // namespace stt
