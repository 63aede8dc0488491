// stt-campaign --plant {planar,quadrotor,spacecraft} --runs N --seed S --out DIR [--jobs J]
//              [--duration-cap T]
// A certification campaign (docs/CAMPAIGN.md): N random designs, plants and tasks that the sound
// certificate accepts (refused draws are redrawn and counted), each run in-process with
// RunClosedLoop on a pool of J threads, deterministic per (S, run index). Writes DIR/runs.csv,
// DIR/report.json, DIR/report.md and DIR/failures/<index>.yaml for every run with a violation.
// Exit codes: 0 no violation, 3 some run left its tube or funnel, collided, exceeded tau_max or
// faulted, 2 bad options or output folder, 4 the campaign itself failed (a draw or a write).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include "campaign.hpp"
#include "stt/exit_codes.hpp"

namespace {

using stt::campaign::CampaignOptions;
using stt::campaign::RunResult;

constexpr int kExitClean = stt::Code(stt::ToolExit::kOk);
constexpr int kExitBadOptions = stt::Code(stt::ToolExit::kBadInput);
constexpr int kExitViolations = stt::Code(stt::ToolExit::kNotMet);
constexpr int kExitError = stt::Code(stt::ToolExit::kFault);

std::string Duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  }
  return text;
}

// Shared progress of the workers.
struct Progress {
  std::atomic<std::int64_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::atomic<std::int64_t> violations{0};
  std::atomic<std::int64_t> refused{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::string error;  // first exception of the campaign itself (draw or write), under the mutex
};

void Worker(const CampaignOptions& options, std::vector<RunResult>& results, Progress& progress) {
  for (;;) {
    const std::int64_t index = progress.next.fetch_add(1);
    if (index >= options.runs) return;
    try {
      RunResult r = stt::campaign::RunOne(options, index);
      if (r.failed()) stt::campaign::WriteFailure(options, r);
      std::int64_t refused = 0;
      for (const auto& [reason, count] : r.draw.refusals) refused += count;
      progress.refused += refused;
      progress.violations += r.violation() ? 1 : 0;
      results[static_cast<std::size_t>(index)] = std::move(r);
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(progress.error_mutex);
      if (progress.error.empty()) {
        progress.error = "run " + std::to_string(index) + ": " + e.what();
      }
      progress.failed = true;
      progress.next = options.runs;  // stop handing out work
    }
    ++progress.done;
  }
}

void ShowProgress(const CampaignOptions& o, const Progress& p, double elapsed, bool terminal,
                  bool final_line) {
  const std::int64_t done = p.done;
  const double eta =
      done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(o.runs - done) : -1.0;
  std::fprintf(stderr, "%s[%s] %lld/%lld runs, violations %lld, refused draws %lld, %s elapsed%s%s",
               terminal ? "\r" : "", stt::campaign::ToString(o.plant), static_cast<long long>(done),
               static_cast<long long>(o.runs), static_cast<long long>(p.violations.load()),
               static_cast<long long>(p.refused.load()), Duration(elapsed).c_str(),
               final_line ? "" : ", ETA ", final_line ? "" : Duration(eta).c_str());
  std::fprintf(stderr, terminal && !final_line ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Certification campaign: random certified designs run through the closed loop"};
  app.footer(
      "Exit codes:\n  0  no violation in any run\n  2  bad options or output folder\n"
      "  3  some run left its tube or velocity funnel, collided, exceeded tau_max or faulted\n"
      "  4  the campaign itself failed (no certified draw, a write failed)");
  CampaignOptions options;
  std::string plant_name;
  double duration_cap = 0.0;
  bool quiet = false;
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  options.jobs = static_cast<int>(hardware);
  app.add_option("--plant", plant_name, "planar (planar_body, n = 2), quadrotor or spacecraft")
      ->required()
      ->check(CLI::IsMember({"planar", "quadrotor", "spacecraft"}));
  app.add_option("--runs", options.runs, "number of runs N")
      ->required()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  app.add_option("--seed", options.seed, "campaign seed S (run i is a function of S and i)")
      ->required();
  app.add_option("--out", options.out_dir, "output folder (created if missing)")->required();
  app.add_option("--jobs", options.jobs, "worker threads (default: hardware concurrency)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--duration-cap", duration_cap,
                 "sim.duration of every run in s (default: 90 planar and quadrotor, 150 "
                 "spacecraft); Assumption 4 is kept over the whole of it")
      ->check(CLI::Range(0.01, 1e6));
  app.add_option("--mass-factor", options.mass_factor,
                 "TESTING ONLY: multiply every plant's mass (inertia) by this after the "
                 "certificate accepted it, breaking the stated bounds (default 1)")
      ->check(CLI::Range(1e-3, 1e3));
  app.add_flag_callback(
      "--continuous-time", [&options] { options.time_model = stt::TimeModel::kContinuous; },
      "certify with the paper's continuous-time certificate (no sampled_funnel rows): its "
      "designs can leave the funnel when run; for comparison only (docs/CAMPAIGN.md)");
  app.add_flag("--keep-scenarios", options.keep_scenarios,
               "also write DIR/scenarios/<index>.yaml for every run");
  app.add_flag("--quiet", quiet, "no progress display");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitClean : kExitBadOptions;
  }
  options.plant = *stt::campaign::PlantFromString(plant_name);
  options.duration_cap = duration_cap > 0.0
                             ? duration_cap
                             : stt::campaign::RangesFor(options.plant).default_duration_cap;
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
  options.command_line.replace(0, std::string(argv[0]).size(), "stt-campaign");

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(options.out_dir) / "failures", ec);
  if (!ec && options.keep_scenarios) {
    fs::create_directories(fs::path(options.out_dir) / "scenarios", ec);
  }
  if (ec) {
    std::cerr << "stt-campaign: --out " << options.out_dir << ": " << ec.message() << "\n";
    return kExitBadOptions;
  }

  std::vector<RunResult> results(static_cast<std::size_t>(options.runs));
  Progress progress;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const int jobs = static_cast<int>(std::min<std::int64_t>(options.jobs, options.runs));
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(jobs));
  for (int k = 0; k < jobs; ++k) {
    workers.emplace_back(Worker, std::cref(options), std::ref(results), std::ref(progress));
  }
  const bool terminal = !quiet && isatty(STDERR_FILENO);
  // Without a terminal, a line about every 10 %.
  std::int64_t next_report = std::max<std::int64_t>(1, options.runs / 10);
  while (progress.done < options.runs && !progress.failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    if (terminal) {
      ShowProgress(options, progress, elapsed(), true, false);
    } else if (!quiet && progress.done >= next_report && progress.done < options.runs) {
      ShowProgress(options, progress, elapsed(), false, false);
      next_report += std::max<std::int64_t>(1, options.runs / 10);
    }
  }
  for (std::thread& w : workers) w.join();
  const double wall = elapsed();
  if (!quiet) ShowProgress(options, progress, wall, terminal, true);
  if (progress.failed) {
    std::cerr << "stt-campaign: " << progress.error << "\n";
    return kExitError;
  }

  const stt::campaign::CampaignTotals totals = stt::campaign::Summarize(results);
  try {
    stt::campaign::WriteRunsCsv(options, results);
    stt::campaign::WriteReports(options, results, totals, wall);
  } catch (const std::exception& e) {
    std::cerr << "stt-campaign: " << e.what() << "\n";
    return kExitError;
  }
  const std::vector<double>& rt = totals.reach_times;
  std::int64_t refused = 0;
  for (const auto& [reason, count] : totals.refusals) refused += count;
  std::printf(
      "%s: %lld runs (%lld draws refused by the certificate or unplaceable), task met %lld, "
      "not reached by the %.0f s cap %lld; violations %lld (tube exits %lld, collisions %lld, "
      "input %lld, funnel %lld, faults %lld); reach time min %.2f / median %.2f / p90 %.2f / "
      "max %.2f s; %s\n",
      stt::campaign::ToString(options.plant), static_cast<long long>(totals.runs),
      static_cast<long long>(refused), static_cast<long long>(totals.task_met),
      options.duration_cap, static_cast<long long>(totals.duration_capped),
      static_cast<long long>(totals.violation_runs), static_cast<long long>(totals.tube_exit_runs),
      static_cast<long long>(totals.collision_runs),
      static_cast<long long>(totals.input_excess_runs),
      static_cast<long long>(totals.funnel_exit_runs), static_cast<long long>(totals.fault_runs),
      stt::campaign::Quantile(rt, 0.0), stt::campaign::Quantile(rt, 0.5),
      stt::campaign::Quantile(rt, 0.9), stt::campaign::Quantile(rt, 1.0),
      (options.out_dir + "/report.md").c_str());
  return totals.violation_runs == 0 ? kExitClean : kExitViolations;
}
