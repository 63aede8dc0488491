#include "design_tool.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace stt::design {
namespace {

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string VecText(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "") + ShortestText(v[i]);
  }
  return out + "]";
}

std::string Join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::string ReachText(const RunSummary& run) {
  return run.reached ? Fixed(run.reach_time, 3) + " s" : "not reached";
}

void DrawProgress(const Progress& p) {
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

std::string ConditionText(const FeasibilityReport& report, const std::string& name) {
  for (const FeasibilityCondition& c : report.conditions) {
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

std::vector<std::pair<std::string, std::string>> TuningRows(const Tuning& t) {
  return {{"tube.k1", ShortestText(t.k1)},           {"tube.k2", ShortestText(t.k2)},
          {"tube.k3", ShortestText(t.k3)},           {"tube.epsilon", ShortestText(t.epsilon)},
          {"tube.nu", ShortestText(t.nu)},           {"controller.v_max", ShortestText(t.v_max)},
          {"controller.mu_v", ShortestText(t.mu_v)}, {"controller.p_v", VecText(t.p_v)},
          {"controller.q_v", VecText(t.q_v)},        {"controller.psi_a", ShortestText(t.psi_a)}};
}

std::string EvaluationCsvHeader() {
  return "phase,k1,k2,k3,epsilon,nu,v_max,mu_v,p_v0,q_v0,psi_a,certified,within_limits,"
         "reach_estimate,tube_reach_time,objective,binding,binding_margin\n";
}

std::string EvaluationCsvRow(const char* phase, const Candidate& c, double objective) {
  const Tuning& t = c.tuning;
  std::ostringstream row;
  row << phase << ',' << ShortestText(t.k1) << ',' << ShortestText(t.k2) << ','
      << ShortestText(t.k3) << ',' << ShortestText(t.epsilon) << ',' << ShortestText(t.nu) << ','
      << ShortestText(t.v_max) << ',' << ShortestText(t.mu_v) << ',' << ShortestText(t.p_v[0])
      << ',' << ShortestText(t.q_v[0]) << ',' << ShortestText(t.psi_a) << ','
      << c.certificate.feasible << ',' << c.within_limits << ',' << c.reach_estimate << ','
      << c.tube_reach_time << ',' << objective << ',' << c.certificate.binding << ','
      << c.certificate.binding_margin << '\n';
  return row.str();
}

std::string RerunCommand(const ToolOptions& o, const Scenario& input) {
  const SearchOptions& search = o.search;
  return "stt-design " + BaseName(o.path) + " --out " + BaseName(o.out_path) + " --evaluations " +
         std::to_string(search.evaluations) + " --seed " + std::to_string(search.seed) +
         (search.limits.max_speed > 0 ? " --max-speed " + ShortestText(search.limits.max_speed)
                                      : "") +
         " --search-dt " + ShortestText(SearchDt(input, search)) +
         (search.global_fraction != 0.5
              ? " --global-fraction " + ShortestText(search.global_fraction)
              : "") +
         (search.global_algorithm != "isres" ? " --global-algorithm " + search.global_algorithm
                                             : "") +
         (search.spread != 100.0 ? " --spread " + ShortestText(search.spread) : "") +
         (o.name.empty() ? "" : " --name " + o.name);
}

bool InputWins(const Verification& before, bool input_within_limits, bool have_candidate,
               const Verification& after) {
  return before.passed && input_within_limits &&
         (!have_candidate || after.run.reach_time > before.run.reach_time);
}

int RunDesignTool(const ToolOptions& o) {
  SearchOptions search = o.search;
  Scenario input;
  try {
    input = LoadScenario(o.path);
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << o.path << ": " << e.what() << "\n";
    return kBadInput;
  }
  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  if (progress) search.on_progress = DrawProgress;
  std::ofstream log;
  if (!o.log_path.empty()) {
    log.open(o.log_path);
    if (!log) {
      std::cerr << "stt-design: --log " << o.log_path << ": cannot create the file\n";
      return kBadInput;
    }
    log << EvaluationCsvHeader();
    search.on_evaluation = [&log](const char* phase, const Candidate& c, double objective) {
      log << EvaluationCsvRow(phase, c, objective);
    };
  }

  SearchResult result;
  try {
    result = SearchDesign(input, search);
  } catch (const std::invalid_argument& e) {
    if (progress) std::fprintf(stderr, "\n");
    std::cerr << "stt-design: " << o.path << ": " << e.what() << "\n";
    return kBadInput;
  }
  if (progress) std::fprintf(stderr, "\n");
  std::printf(
      "widest certified tube (LN_COBYLA, %s): c_bar = %s units/s (input %s)\n",
      result.widest_status.c_str(),
      result.widest.x.empty() ? "none" : ShortestText(result.widest.tuning.k1).c_str(),
      ShortestText(std::max(input.tube.k1, std::hypot(input.tube.k2, input.tube.k3))).c_str());
  std::printf(
      "fastest tube: %d tube runs (%s: %s; LN_COBYLA: %s), %d certificate "
      "evaluations in all, %zu certified candidates\n",
      result.evaluations, search.global_algorithm == "direct" ? "GN_ORIG_DIRECT_L" : "GN_ISRES",
      result.global_status.c_str(), result.local_status.c_str(), result.certificate_evaluations,
      result.candidates.size());

  // The input, as it is: the "before" of the header.
  Verification before;
  try {
    before = VerifyDesign(input, DesignLimits{});
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << o.path << ": " << e.what() << "\n";
    return kBadInput;
  }
  std::printf("input: reach estimate %s, stt-sim %s (%s)\n",
              result.input.reach_estimate < 0
                  ? "not reached"
                  : (Fixed(result.input.reach_estimate, 3) + " s").c_str(),
              ReachText(before.run).c_str(), before.passed ? "task met" : before.failure.c_str());

  // Re-check the best candidates, best first, until one passes the certificate and the loop.
  const Candidate* chosen = nullptr;
  Verification after;
  std::string first_failure;
  int tried = 0;
  double last_time = -1.0;
  for (const Candidate& c : result.candidates) {
    if (tried >= o.verify) break;
    if (c.reach_estimate == last_time) continue;  // the same tube, most likely the same point
    last_time = c.reach_estimate;
    ++tried;
    Verification v = VerifyDesign(WithTuning(input, c.tuning), search.limits);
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
  const bool input_wins = InputWins(before, result.input.within_limits, chosen != nullptr, after);
  if (input_wins) {
    chosen = &result.input;
    after = before;
    std::printf("no candidate is faster than the input in the closed loop: keeping its keys\n");
  }
  if (chosen == nullptr || !after.passed) {
    std::cerr << "stt-design: refusing to write " << o.out_path << ": "
              << (tried == 0
                      ? "no certified candidate found in " + std::to_string(result.evaluations) +
                            " evaluations; the input: " + result.input.certificate.failure
                      : "no candidate passed; the best failed: " + first_failure)
              << "\n";
    return kRefused;
  }

  // The header: what made this file, before and after, and the binding constraint.
  const Tuning& t = chosen->tuning;
  const double speed = CertifiedSpeed(t);
  std::string binding = ConditionText(after.certificate.report, after.certificate.binding);
  std::vector<std::string> limits_at_edge;
  for (const FeasibilityCondition& c : after.limits) {
    const double scale = std::max(std::fabs(c.required), std::fabs(c.available));
    if (c.margin < kActiveMargin * scale) limits_at_edge.push_back(c.name);
  }
  std::vector<std::string> header = {
      "GENERATED by stt-design from " + BaseName(o.path) + " (docs/DESIGN.md); edit the input and",
      "re-run instead of editing this file:",
      "  " + RerunCommand(o, input),
      "Search (NLopt, log space; constraints: the sound certificate's conditions" +
          std::string(search.limits.max_speed > 0 ? ", v_max + ||p_v|| <= --max-speed" : "") +
          ", sampled_funnel in the certificate):",
      "  LN_COBYLA, the widest certified tube rate c_bar over nu and the controller keys (" +
          std::to_string(result.widest_evaluations) + " certificate evaluations);",
      std::string("  ") + (search.global_algorithm == "direct" ? "GN_ORIG_DIRECT_L" : "GN_ISRES") +
          " then LN_COBYLA, the earliest entry of the tube's centre into T over k1, k2, k3,",
      "  epsilon (" + std::to_string(result.evaluations) +
          " tube runs). bounds.*, task, obstacles and sim are the input's.",
      "Reach time (stt-sim, dt = " + ShortestText(input.sim.dt) + " s): before " +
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
      "Within " + ShortestText(100.0 * kActiveMargin) + " % of the edge: " +
          (after.certificate.active.empty() ? std::string("none")
                                            : Join(after.certificate.active, ", ")) +
          "; design limits: " + (limits_at_edge.empty() ? "none" : Join(limits_at_edge, ", ")) +
          ".",
      "Largest certified speed v_max + ||p_v|| = " + Fixed(speed, 4) + " units/s" +
          (search.limits.max_speed > 0
               ? " (limit " + ShortestText(search.limits.max_speed) + ")."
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
    text = DesignYaml(o.path, t, header, o.name);
    const Scenario written = ParseScenario(text, o.out_path);
    const Tuning read_back = TuningOf(written);
    if (TuningRows(read_back) != rows_after) {
      std::cerr << "stt-design: internal error: the emitted YAML does not read back as the "
                   "verified keys\n";
      return kFault;
    }
    const CertificateFigures again = Certify(written);
    if (!again.feasible) {
      std::cerr << "stt-design: refusing to write " << o.out_path
                << ": the emitted design fails the certificate: " << again.failure << "\n";
      return kRefused;
    }
  } catch (const std::exception& e) {
    std::cerr << "stt-design: " << o.path << ": " << e.what() << "\n";
    return kBadInput;
  }
  std::ofstream out(o.out_path);
  out << text;
  out.close();
  if (!out) {
    std::cerr << "stt-design: --out " << o.out_path << ": cannot write the file\n";
    return kFault;
  }
  std::printf("wrote %s: reach time %s -> %s, peak |tau|/tau_max %.4f, binding %s\n",
              o.out_path.c_str(), ReachText(before.run).c_str(), ReachText(after.run).c_str(),
              after.run.max_tau_ratio, binding.c_str());
  return kWritten;
}

}  // namespace stt::design
