// stt-sim SCENARIO --out DIR: the in-process closed loop, in the lockstep order of the
// distributed stack, writing summary.json, trace.csv and obstacles.csv.
// Exit 0 task met, 1 infeasible design refused, 2 malformed scenario or options, 3 run finished
// without meeting the task (not reached, tube exit, collision, or |tau_i| > tau_max_i).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "stt/closed_loop.hpp"
#include "stt/feasibility.hpp"
#include "stt/run_outputs.hpp"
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

bool TaskMet(const stt::RunSummary& s) {
  return s.reached && s.tube_exits == 0 && s.collisions == 0 && s.max_tau_ratio <= 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"In-process closed loop of the input-constrained STT method"};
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
    return app.exit(e) == 0 ? 0 : 2;
  }

  stt::Scenario scenario;
  stt::FeasibilityReport report;
  try {
    scenario = stt::LoadScenario(path);
    report = stt::CheckScenarioFeasibility(scenario);
  } catch (const std::exception& e) {
    std::cerr << "stt-sim: " << path << ": " << e.what() << "\n";
    return 2;
  }
  if (!report.feasible()) {
    std::cerr << "stt-sim: infeasible design: " << report.failure_message() << "\n";
    if (!allow_infeasible) {
      std::cerr << "stt-sim: refusing to run (use --allow-infeasible to run anyway)\n";
      return 1;
    }
  }

  try {
    stt::RunOutputWriter writer(out_dir, scenario.dimension, outputs);
    stt::ClosedLoopCallbacks callbacks;
    callbacks.on_step = [&writer](const stt::StepRecord& r,
                                  const std::vector<stt::Obstacle>& truth) {
      writer.write_step(r, truth);
    };
    const bool progress = !quiet && isatty(STDERR_FILENO);
    if (progress) callbacks.on_progress = DrawProgress;
    const stt::RunSummary summary = stt::RunClosedLoop(scenario, report, callbacks);
    if (progress) std::fprintf(stderr, "\n");
    writer.write_summary(summary);
    std::printf(
        "%s: reached %s at %.3f s, max |tau|/tau_max %.4f, tube exits %lld, "
        "collisions %lld, min clearance %.4f, %lld steps in %.2f s wall (%.1fx real time)\n",
        scenario.name.c_str(), summary.reached ? "yes" : "no", summary.reach_time,
        summary.max_tau_ratio, static_cast<long long>(summary.tube_exits),
        static_cast<long long>(summary.collisions), summary.min_clearance,
        static_cast<long long>(summary.steps), summary.wall_time,
        summary.sim_time / std::max(summary.wall_time, 1e-9));
    return TaskMet(summary) ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "stt-sim: " << e.what() << "\n";
    return 2;
  }
}
