// stt-sim SCENARIO --out DIR: the in-process closed loop, in the lockstep order of the
// distributed stack, writing summary.json, trace.csv and obstacles.csv (docs/RUN.md).
// Exit codes: stt::RunOutcome (0 task met, 1 infeasible design refused, 2 malformed scenario or
// options, 3 run finished without meeting the task, 4 fault: an output write failed).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "stt/certificate_monitor.hpp"
#include "stt/closed_loop.hpp"
#include "stt/feasibility.hpp"
#include "stt/run.hpp"
#include "stt/scenario.hpp"

namespace {

void DrawProgress(double fraction, const stt::StepRecord& r) {
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kWidth));
  std::fprintf(stderr, "\r[%-*.*s] %5.1f%%  t = %8.2f s  e1 = %.3f  r = %.3f", kWidth, filled,
               "########################################", 100.0 * fraction, r.state.t,
               r.control.e1, r.tube.radius);
  std::fflush(stderr);
}

std::string ExitCodeHelp() {
  std::string text = "Exit codes:";
  for (const stt::RunOutcomeInfo& row : stt::RunOutcomeTable()) {
    text += "\n  " + std::to_string(stt::ExitCode(row.outcome)) + "  " + row.description;
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using stt::ExitCode;
  using stt::RunOutcome;
  CLI::App app{"In-process closed loop of the input-constrained STT method"};
  app.footer(ExitCodeHelp());
  std::string path;
  std::string out_dir;
  bool allow_infeasible = false;
  bool quiet = false;
  stt::OutputOptions outputs;
  app.add_option("scenario", path, "scenario YAML file")->required();
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_flag("--allow-infeasible", allow_infeasible, "run even when the feasibility check fails");
  app.add_option("--trace-every", outputs.trace_every, "write every N-th step to trace.csv")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  app.add_option("--obstacles-every", outputs.obstacles_every,
                 "write the true obstacles every N-th step to obstacles.csv")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  app.add_flag("--quiet", quiet, "no progress bar");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? ExitCode(RunOutcome::kTaskMet) : ExitCode(RunOutcome::kBadInput);
  }

  stt::Scenario scenario;
  stt::FeasibilityReport report;
  try {
    scenario = stt::LoadScenario(path);
    report = stt::CheckScenarioFeasibility(scenario);
  } catch (const std::exception& e) {
    std::cerr << "stt-sim: " << path << ": " << e.what() << "\n";
    return ExitCode(RunOutcome::kBadInput);
  }
  if (!report.feasible()) {
    std::cerr << "stt-sim: infeasible design: " << report.failure_message() << "\n";
    if (!allow_infeasible) {
      std::cerr << "stt-sim: refusing to run (use --allow-infeasible to run anyway)\n";
      return ExitCode(RunOutcome::kInfeasible);
    }
  }

  std::unique_ptr<stt::RunRecorder> recorder;
  try {  // an output folder that cannot be created is a bad option: nothing ran
    recorder = std::make_unique<stt::RunRecorder>(scenario, report, out_dir, outputs);
  } catch (const std::exception& e) {
    std::cerr << "stt-sim: --out " << out_dir << ": " << e.what() << "\n";
    return ExitCode(RunOutcome::kBadInput);
  }
  try {
    stt::ClosedLoopCallbacks callbacks;
    const bool progress = !quiet && isatty(STDERR_FILENO);
    if (progress) callbacks.on_progress = DrawProgress;
    const stt::RunSummary summary = stt::RunClosedLoop(scenario, *recorder, callbacks);
    if (progress) std::fprintf(stderr, "\n");
    std::printf(
        "%s: %s; reached %s at %.3f s, max |tau|/tau_max %.4f, tube exits %lld, "
        "collisions %lld, min clearance %.4f, %lld steps in %.2f s wall (%.1fx real time); %s\n",
        scenario.name.c_str(), stt::ToString(summary.outcome), summary.reached ? "yes" : "no",
        summary.reach_time, summary.max_tau_ratio, static_cast<long long>(summary.tube_exits),
        static_cast<long long>(summary.collisions), summary.min_clearance,
        static_cast<long long>(summary.steps), summary.wall_time,
        summary.sim_time / std::max(summary.wall_time, 1e-9),
        stt::CertificateOneLine(summary.certificate).c_str());
    return ExitCode(summary.outcome);
  } catch (const std::invalid_argument& e) {
    std::cerr << "stt-sim: " << path << ": " << e.what() << "\n";
    return ExitCode(RunOutcome::kBadInput);
  } catch (const std::exception& e) {
    std::cerr << "stt-sim: fault: " << e.what() << "\n";
    return ExitCode(RunOutcome::kFault);
  }
}
