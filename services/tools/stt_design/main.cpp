// stt-design SCENARIO --out DESIGN.yaml [--evaluations N] [--seed S] [--max-speed V]: searches
// the tube and controller keys for the shortest reach time that the sound feasibility
// certificate accepts, at the scenario's tau_max, plant bounds, task and obstacles, and writes
// the scenario with the tuned keys replaced (docs/DESIGN.md). Every candidate is re-checked by the
// certificate and by the in-process closed loop at the scenario's dt; nothing that fails is
// written. Exit codes: 0 written, 1 refused (no candidate passed; the failing condition on
// stderr), 2 malformed scenario or options, 4 the output could not be written.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "design.hpp"
#include "stt/exit_codes.hpp"

namespace {

constexpr int kWritten = stt::Code(stt::ToolExit::kOk);
constexpr int kRefused = stt::Code(stt::ToolExit::kRefused);  // no certified design found
constexpr int kBadInput = stt::Code(stt::ToolExit::kBadInput);
constexpr int kFault = stt::Code(stt::ToolExit::kFault);

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string VecText(const stt::Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "") + stt::design::ShortestText(v[i]);
  }
  return out + "]";
}

std::string Join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::string ReachText(const stt::RunSummary& run) {
  return run.reached ? Fixed(run.reach_time, 3) + " s" : "not reached";
}

// "tau_bar[0]: required 12.9, available 13 (margin 0.1, 0.77 %)"
std::string ConditionText(const stt::FeasibilityReport& report, const std::string& name) {
  for (const stt::FeasibilityCondition& c : report.conditions) {
    if (c.name != name) continue;
    std::ostringstream out;
    out.precision(6);
    const double scale = std::max(std::fabs(c.required), std::fabs(c.available));
    out << c.name << ": required " << c.required << ", available " << c.available << " (margin "
        << c.margin << ", " << 100.0 * c.margin / (scale > 0.0 ? scale : 1.0) << " %)";
    return out.str();
  }
  return name;
}

std::vector<std::pair<std::string, std::string>> TuningRows(const stt::design::Tuning& t) {
  using stt::design::ShortestText;
  return {{"tube.k1", ShortestText(t.k1)},           {"tube.k2", ShortestText(t.k2)},
          {"tube.k3", ShortestText(t.k3)},           {"tube.epsilon", ShortestText(t.epsilon)},
          {"tube.nu", ShortestText(t.nu)},           {"controller.v_max", ShortestText(t.v_max)},
          {"controller.mu_v", ShortestText(t.mu_v)}, {"controller.p_v", VecText(t.p_v)},
          {"controller.q_v", VecText(t.q_v)},        {"controller.psi_a", ShortestText(t.psi_a)}};
}

void DrawProgress(const stt::design::Progress& p) {
  if (std::string(p.phase) == "widest") {
    std::fprintf(stderr, "\r%-6s %5d / %d certificate evaluations, widest certified c_bar %s   ",
                 p.phase, p.evaluations, p.budget,
                 p.widest_k1 < 0.0 ? "none yet" : (Fixed(p.widest_k1, 6) + " units/s").c_str());
  } else {
    std::fprintf(stderr, "\r%-6s %5d / %d tube runs, best certified reach estimate %s          ",
                 p.phase, p.evaluations, p.budget,
                 p.best_reach_estimate < 0.0 ? "none yet"
                                             : (Fixed(p.best_reach_estimate, 3) + " s").c_str());
  }
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Searches the tube and controller keys for the fastest design the sound feasibility "
      "certificate accepts (NLopt: LN_COBYLA for the widest certified tube, then GN_ISRES and "
      "LN_COBYLA for the earliest arrival) and writes it as a scenario (docs/DESIGN.md)"};
  app.footer(
      "Exit codes:\n  0  design written (certified, and the closed loop met the task)\n"
      "  1  refused: no candidate passed the certificate and the closed loop (nothing written)\n"
      "  2  malformed scenario or options (nothing written)\n"
      "  4  the output file could not be written");
  std::string path;
  std::string out_path;
  std::string name;
  stt::design::SearchOptions options;
  int verify = 5;
  bool quiet = false;
  app.add_option("scenario", path, "scenario YAML file (method input_constrained)")->required();
  app.add_option("--out", out_path, "the designed scenario (YAML) to write")->required();
  app.add_option("--evaluations", options.evaluations,
                 "tube runs (objective evaluations) of the global and the local phase")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  app.add_option("--certificate-evaluations", options.certificate_evaluations,
                 "budget of the first phase (the widest certified tube; no tube runs)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "random seed of the global phase")->capture_default_str();
  app.add_option("--max-speed", options.limits.max_speed,
                 "extra constraint v_max + ||p_v|| <= V (units/s): the speed the scenario's "
                 "bounds.vm_max was derived for (default: none)")
      ->check(CLI::PositiveNumber);
  app.add_option("--search-dt", options.search_dt,
                 "dt (s) of the tube runs during the search (default: 10 sim.dt, at most 0.01, "
                 "never finer than sim.dt); the result is always verified at sim.dt")
      ->check(CLI::Range(1e-6, 0.1));
  app.add_option("--global-fraction", options.global_fraction,
                 "share of the evaluations for the global phase (GN_ISRES); 0: local only")
      ->check(CLI::Range(0.0, 0.95))
      ->capture_default_str();
  app.add_option("--global-algorithm", options.global_algorithm,
                 "isres (GN_ISRES, seeded) or direct (GN_ORIG_DIRECT_L, deterministic)")
      ->check(CLI::IsMember({"isres", "direct"}))
      ->capture_default_str();
  app.add_option("--spread", options.spread,
                 "the search box reaches this factor either side of the input's values "
                 "(psi_a: its square root)")
      ->check(CLI::Range(1.01, 1e6))
      ->capture_default_str();
  app.add_option("--verify", verify,
                 "how many of the best certified candidates to try in the closed loop, best "
                 "first, until one meets the task")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--name", name, "the designed scenario's name (default: the input's)");
  app.add_flag("--quiet", quiet, "no progress line");
  std::string log_path;
  app.add_option("--log", log_path, "write every evaluation of the search to this CSV file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kWritten : kBadInput;
  }

  stt::Scenario input;
  try {
    input = stt::LoadScenario(path);
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << path << ": " << e.what() << "\n";
    return kBadInput;
  }
  const bool progress = !quiet && isatty(STDERR_FILENO);
  if (progress) options.on_progress = DrawProgress;
  std::ofstream log;
  if (!log_path.empty()) {
    log.open(log_path);
    if (!log) {
      std::cerr << "stt-design: --log " << log_path << ": cannot create the file\n";
      return kBadInput;
    }
    log << "phase,k1,k2,k3,epsilon,nu,v_max,mu_v,p_v0,q_v0,psi_a,certified,within_limits,"
           "reach_estimate,tube_reach_time,objective,binding,binding_margin\n";
    options.on_evaluation = [&log](const char* phase, const stt::design::Candidate& c,
                                   double objective) {
      using stt::design::ShortestText;
      const stt::design::Tuning& t = c.tuning;
      log << phase << ',' << ShortestText(t.k1) << ',' << ShortestText(t.k2) << ','
          << ShortestText(t.k3) << ',' << ShortestText(t.epsilon) << ',' << ShortestText(t.nu)
          << ',' << ShortestText(t.v_max) << ',' << ShortestText(t.mu_v) << ','
          << ShortestText(t.p_v[0]) << ',' << ShortestText(t.q_v[0]) << ',' << ShortestText(t.psi_a)
          << ',' << c.certificate.feasible << ',' << c.within_limits << ',' << c.reach_estimate
          << ',' << c.tube_reach_time << ',' << objective << ',' << c.certificate.binding << ','
          << c.certificate.binding_margin << '\n';
    };
  }

  stt::design::SearchResult result;
  try {
    result = stt::design::SearchDesign(input, options);
  } catch (const std::invalid_argument& e) {
    if (progress) std::fprintf(stderr, "\n");
    std::cerr << "stt-design: " << path << ": " << e.what() << "\n";
    return kBadInput;
  }
  if (progress) std::fprintf(stderr, "\n");
  std::printf(
      "widest certified tube (LN_COBYLA, %s): c_bar = %s units/s (input %s)\n",
      result.widest_status.c_str(),
      result.widest.x.empty() ? "none" : stt::design::ShortestText(result.widest.tuning.k1).c_str(),
      stt::design::ShortestText(std::max(input.tube.k1, std::hypot(input.tube.k2, input.tube.k3)))
          .c_str());
  std::printf(
      "fastest tube: %d tube runs (%s: %s; LN_COBYLA: %s), %d certificate "
      "evaluations in all, %zu certified candidates\n",
      result.evaluations, options.global_algorithm == "direct" ? "GN_ORIG_DIRECT_L" : "GN_ISRES",
      result.global_status.c_str(), result.local_status.c_str(), result.certificate_evaluations,
      result.candidates.size());

  // The input, as it is: the "before" of the header.
  stt::design::Verification before;
  try {
    before = stt::design::VerifyDesign(input, stt::design::DesignLimits{});
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << path << ": " << e.what() << "\n";
    return kBadInput;
  }
  std::printf("input: reach estimate %s, stt-sim %s (%s)\n",
              result.input.reach_estimate < 0
                  ? "not reached"
                  : (Fixed(result.input.reach_estimate, 3) + " s").c_str(),
              ReachText(before.run).c_str(), before.passed ? "task met" : before.failure.c_str());

  // Re-check the best candidates, best first, until one passes the certificate and the loop.
  const stt::design::Candidate* chosen = nullptr;
  stt::design::Verification after;
  std::string first_failure;
  int tried = 0;
  double last_time = -1.0;
  for (const stt::design::Candidate& c : result.candidates) {
    if (tried >= verify) break;
    if (c.reach_estimate == last_time) continue;  // the same tube, most likely the same point
    last_time = c.reach_estimate;
    ++tried;
    stt::design::Verification v =
        stt::design::VerifyDesign(stt::design::WithTuning(input, c.tuning), options.limits);
    std::printf("candidate %d: reach estimate %.3f s, stt-sim %s: %s\n", tried, c.reach_estimate,
                ReachText(v.run).c_str(), v.passed ? "certified, task met" : v.failure.c_str());
    if (v.passed) {
      chosen = &c;
      after = std::move(v);
      break;
    }
    if (first_failure.empty()) first_failure = v.failure;
  }
  // A candidate the closed loop finds slower than the input is no design: keep the input's keys.
  const bool input_wins = before.passed && result.input.within_limits &&
                          (chosen == nullptr || after.run.reach_time > before.run.reach_time);
  if (input_wins) {
    chosen = &result.input;
    after = before;
    std::printf("no candidate is faster than the input in the closed loop: keeping its keys\n");
  }
  if (chosen == nullptr || !after.passed) {
    std::cerr << "stt-design: refusing to write " << out_path << ": "
              << (tried == 0
                      ? "no certified candidate found in " + std::to_string(result.evaluations) +
                            " evaluations; the input: " + result.input.certificate.failure
                      : "no candidate passed; the best failed: " + first_failure)
              << "\n";
    return kRefused;
  }

  // The header: what made this file, before and after, and the binding constraint.
  const stt::design::Tuning& t = chosen->tuning;
  const double speed = stt::design::CertifiedSpeed(t);
  std::string binding = ConditionText(after.certificate.report, after.certificate.binding);
  std::vector<std::string> limits_at_edge;
  for (const stt::FeasibilityCondition& c : after.limits) {
    const double scale = std::max(std::fabs(c.required), std::fabs(c.available));
    if (c.margin < stt::design::kActiveMargin * scale) limits_at_edge.push_back(c.name);
  }
  std::vector<std::string> header = {
      "GENERATED by stt-design from " + BaseName(path) + " (docs/DESIGN.md); edit the input and",
      "re-run instead of editing this file:",
      "  stt-design " + BaseName(path) + " --out " + BaseName(out_path) + " --evaluations " +
          std::to_string(options.evaluations) + " --seed " + std::to_string(options.seed) +
          (options.limits.max_speed > 0
               ? " --max-speed " + stt::design::ShortestText(options.limits.max_speed)
               : "") +
          " --search-dt " + stt::design::ShortestText(stt::design::SearchDt(input, options)) +
          (options.global_fraction != 0.5
               ? " --global-fraction " + stt::design::ShortestText(options.global_fraction)
               : "") +
          (options.global_algorithm != "isres" ? " --global-algorithm " + options.global_algorithm
                                               : "") +
          (options.spread != 100.0 ? " --spread " + stt::design::ShortestText(options.spread)
                                   : "") +
          (name.empty() ? "" : " --name " + name),
      "Search (NLopt, log space; constraints: the sound certificate's conditions" +
          std::string(options.limits.max_speed > 0 ? ", v_max + ||p_v|| <= --max-speed" : "") +
          ", sampled_funnel in the certificate):",
      "  LN_COBYLA, the widest certified tube rate c_bar over nu and the controller keys (" +
          std::to_string(result.widest_evaluations) + " certificate evaluations);",
      std::string("  ") + (options.global_algorithm == "direct" ? "GN_ORIG_DIRECT_L" : "GN_ISRES") +
          " then LN_COBYLA, the earliest entry of the tube's centre into T over k1, k2, k3,",
      "  epsilon (" + std::to_string(result.evaluations) +
          " tube runs). bounds.*, task, obstacles and sim are the input's.",
      "Reach time (stt-sim, dt = " + stt::design::ShortestText(input.sim.dt) + " s): before " +
          ReachText(before.run) + ", after " + ReachText(after.run) + "; peak |tau|/tau_max " +
          Fixed(before.run.max_tau_ratio, 4) + " before, " + Fixed(after.run.max_tau_ratio, 4) +
          " after.",
      "After: certified (sound), task met, tube exits " + std::to_string(after.run.tube_exits) +
          ", collisions " + std::to_string(after.run.collisions) +
          ", samples crowded / merged / "
          "clamped " +
          std::to_string(after.run.crowded_steps) + " / " + std::to_string(after.run.merged_steps) +
          " / " + std::to_string(after.run.clamped_steps) + " of " +
          std::to_string(after.run.steps) + ".",
      "Binding constraint (smallest relative margin): " + binding + ".",
      "Within " + stt::design::ShortestText(100.0 * stt::design::kActiveMargin) +
          " % of the edge: " +
          (after.certificate.active.empty() ? std::string("none")
                                            : Join(after.certificate.active, ", ")) +
          "; design limits: " + (limits_at_edge.empty() ? "none" : Join(limits_at_edge, ", ")) +
          ".",
      "Largest certified speed v_max + ||p_v|| = " + Fixed(speed, 4) + " units/s" +
          (options.limits.max_speed > 0
               ? " (limit " + stt::design::ShortestText(options.limits.max_speed) + ")."
               : " (no --max-speed: check that bounds.vm_max still holds at this speed)."),
      "Tuned keys (input -> designed):"};
  const auto rows_before = TuningRows(result.space.input);
  const auto rows_after = TuningRows(t);
  for (std::size_t i = 0; i < rows_after.size(); ++i) {
    header.push_back("  " + rows_after[i].first + ": " + rows_before[i].second + " -> " +
                     rows_after[i].second);
  }
  // What is written is what was verified: the text must read back as the chosen keys, and the
  // certificate must still accept it (a rounding in the emitter would show here).
  std::string text;
  try {
    text = stt::design::DesignYaml(path, t, header, name);
    const stt::Scenario written = stt::ParseScenario(text, out_path);
    const stt::design::Tuning read_back = stt::design::TuningOf(written);
    if (TuningRows(read_back) != rows_after) {
      std::cerr << "stt-design: internal error: the emitted YAML does not read back as the "
                   "verified keys\n";
      return kFault;
    }
    const stt::design::CertificateFigures again = stt::design::Certify(written);
    if (!again.feasible) {
      std::cerr << "stt-design: refusing to write " << out_path
                << ": the emitted design fails the certificate: " << again.failure << "\n";
      return kRefused;
    }
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << path << ": " << e.what() << "\n";
    return kBadInput;
  }
  std::ofstream out(out_path);
  out << text;
  out.close();
  if (!out) {
    std::cerr << "stt-design: --out " << out_path << ": cannot write the file\n";
    return kFault;
  }
  std::printf("wrote %s: reach time %s -> %s, peak |tau|/tau_max %.4f, binding %s\n",
              out_path.c_str(), ReachText(before.run).c_str(), ReachText(after.run).c_str(),
              after.run.max_tau_ratio, binding.c_str());
  return kWritten;
}
