#include "campaign.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "stt/closed_loop.hpp"
#include "stt/run_outputs.hpp"
#include "stt/scenario_writer.hpp"

namespace stt::campaign {
namespace {

namespace fs = std::filesystem;

// Shortest text that reads back as the same double ("nan", "inf" for the non-finite).
std::string Num(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

// Fixed decimals for the Markdown report.
std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return std::isnan(value) ? "-" : Num(value);
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

std::string Join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

// The smallest ratio tau_max_i / required_tau_i over the axes (>= 1 for an accepted draw).
double TauMargin(const CampaignDraw& d) {
  double margin = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < d.report.required_tau.size(); ++i) {
    margin = std::min(margin, d.scenario.bounds.tau_max(i) / d.report.required_tau(i));
  }
  return margin;
}

// max_i dt (M^-1)_ii tau_max_i / q_v_i: the velocity change a full command makes in one step of
// the plant's true M, in steady-state funnel widths (a discretisation figure the continuous-time
// certificate does not check; docs/CAMPAIGN.md).
double StepRatio(const Scenario& s) {
  double ratio = 0.0;
  for (int i = 0; i < s.dimension; ++i) {
    const double m_inverse =
        s.plant.model == PlantModel::kSpacecraft ? 1.0 / s.plant.inertia(i) : 1.0 / s.plant.mass;
    ratio = std::max(ratio, s.sim.dt * m_inverse * s.bounds.tau_max(i) / s.controller.q_v(i));
  }
  return ratio;
}

// Same run, bit for bit: what a re-run of the written file must give back.
bool SameSummary(const RunSummary& a, const RunSummary& b) {
  auto same = [](double x, double y) {
    return (std::isnan(x) && std::isnan(y)) || std::memcmp(&x, &y, sizeof x) == 0;
  };
  return a.steps == b.steps && a.tube_exits == b.tube_exits && a.collisions == b.collisions &&
         a.reached == b.reached && same(a.reach_time, b.reach_time) &&
         same(a.max_tau_ratio, b.max_tau_ratio) && same(a.max_funnel_ratio, b.max_funnel_ratio) &&
         same(a.min_clearance, b.min_clearance) && a.outcome == b.outcome;
}

struct Executed {
  RunSummary summary;
  std::string fault;
  double max_abs_psi = 0.0;
  double final_center_distance = 0.0;  // ||c - eta|| at the last step
  double final_center_speed = 0.0;     // ||dc/dt|| at the last step
};

Executed Execute(const Scenario& scenario, const FeasibilityReport& report) {
  Executed out;
  RunRecorder recorder(scenario, report, "");
  ClosedLoopCallbacks callbacks;
  const bool spacecraft = scenario.plant.model == PlantModel::kSpacecraft;
  const Vec target = scenario.target_set.center;
  callbacks.on_step = [&out, spacecraft, &target](const StepRecord& r,
                                                  const std::vector<Obstacle>&) {
    if (spacecraft) out.max_abs_psi = std::max(out.max_abs_psi, std::fabs(r.state.x(2)));
    out.final_center_distance = (r.tube.center - target).norm();
    out.final_center_speed = r.tube.center_rate.norm();
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    out.summary = RunClosedLoop(scenario, recorder, callbacks);
  } catch (const std::exception& e) {
    out.fault = e.what();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.summary = recorder.Finish(wall, out.fault);
  }
  return out;
}

std::string FailureComment(const CampaignOptions& o, const RunResult& r) {
  std::string why = Join(r.summary.unmet, ", ");
  if (r.funnel_exit) why += (why.empty() ? "" : ", ") + std::string("left the velocity funnel");
  std::string text = std::string("stt-campaign --plant ") + ToString(o.plant) + " --seed " +
                     std::to_string(o.seed) + ", run " + std::to_string(r.draw.index) + ": " + why +
                     ".\n";
  if (o.time_model == TimeModel::kContinuous) {
    text +=
        "Certified by stt-check --continuous-time only (the sampled-data funnel rows dropped); "
        "stt-check refuses it by default. Reproduce with: stt-sim THIS_FILE --out DIR "
        "--allow-infeasible\n";
  } else {
    text += "Certified by stt-check (sound bound); reproduce with: stt-sim THIS_FILE --out DIR\n";
  }
  if (o.mass_factor != 1.0) {
    text += "NOT a certificate hole: --mass-factor " + Num(o.mass_factor) +
            " put the plant's mass outside the stated bounds (failure-path test).\n";
  }
  return text;
}

}  // namespace

RunResult RunOne(const CampaignOptions& options, std::int64_t index) {
  RunResult r;
  r.draw = DrawCertifiedScenario(options.plant, options.seed, index, options.duration_cap,
                                 options.time_model);
  PlantConfig& plant = r.draw.scenario.plant;
  if (options.mass_factor != 1.0) {
    plant.mass *= options.mass_factor;
    plant.inertia *= options.mass_factor;
  }
  r.sampled_data_index = r.draw.report.sampled.index.maxCoeff();
  const Executed run = Execute(r.draw.scenario, r.draw.report);
  r.summary = run.summary;
  r.fault = run.fault;
  r.max_abs_psi = run.max_abs_psi;
  r.final_center_distance = run.final_center_distance;
  r.final_center_speed = run.final_center_speed;
  // The task's own criteria (stt/run.hpp JudgeTask); the funnel is the campaign's addition.
  const TaskCriteria task = JudgeTask(r.summary);
  r.tube_exit = !task.stayed_in_tube;
  r.collision = !task.collision_free;
  r.input_excess = !task.within_input_bound;
  r.funnel_exit = !(r.summary.max_funnel_ratio < 1.0);
  const double psi_limit = RangesFor(options.plant).psi_limit;
  r.premise_breach = psi_limit > 0.0 && r.max_abs_psi > psi_limit;
  if (options.keep_scenarios) {
    SaveScenario(
        r.draw.scenario,
        (fs::path(options.out_dir) / "scenarios" / (std::to_string(index) + ".yaml")).string(),
        std::string("stt-campaign --plant ") + ToString(options.plant) + " --seed " +
            std::to_string(options.seed) + ", run " + std::to_string(index));
  }
  return r;
}

void WriteFailure(const CampaignOptions& options, RunResult& r) {
  const std::string relative = "failures/" + std::to_string(r.draw.index) + ".yaml";
  const fs::path path = fs::path(options.out_dir) / relative;
  SaveScenario(r.draw.scenario, path.string(), FailureComment(options, r));
  r.failure_file = relative;
  // The file alone must give the same run: load it as stt-sim does and run it again.
  const Scenario loaded = LoadScenario(path.string());
  const FeasibilityReport report = CheckScenarioFeasibility(loaded, options.time_model);
  const Executed again = Execute(loaded, report);
  r.reproduced =
      report.feasible() && again.fault == r.fault && SameSummary(again.summary, r.summary);
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

CampaignTotals Summarize(const std::vector<RunResult>& results) {
  CampaignTotals t;
  t.min_clearance = std::numeric_limits<double>::infinity();
  t.min_radius = std::numeric_limits<double>::infinity();
  for (const RunResult& r : results) {
    ++t.runs;
    t.attempts += r.draw.attempts;
    for (const auto& [reason, count] : r.draw.refusals) t.refusals[reason] += count;
    t.obstacle_redraws += r.draw.obstacle_redraws;
    if (r.summary.outcome == RunOutcome::kTaskMet && !r.violation()) ++t.task_met;
    if (r.duration_capped()) {
      ++t.duration_capped;
      if (r.stalled()) ++t.stalled;
    }
    t.tube_exit_runs += r.tube_exit;
    t.collision_runs += r.collision;
    t.input_excess_runs += r.input_excess;
    t.funnel_exit_runs += r.funnel_exit;
    t.fault_runs += !r.fault.empty();
    t.violation_runs += r.violation();
    t.premise_breach_runs += r.premise_breach;
    for (const std::string& reason : r.summary.unmet) ++t.unmet[reason];
    t.crowded_runs += r.summary.crowded_steps > 0;
    t.merged_runs += r.summary.merged_steps > 0;
    t.clamped_runs += r.summary.clamped_steps > 0;
    t.total_steps += r.summary.steps;
    t.max_tau_ratio = WorseTauRatio(t.max_tau_ratio, r.summary.max_tau_ratio);
    t.max_funnel_ratio = std::max(t.max_funnel_ratio, r.summary.max_funnel_ratio);
    t.min_clearance = std::min(t.min_clearance, r.summary.min_clearance);
    t.min_radius = std::min(t.min_radius, r.summary.min_radius);
    t.max_abs_psi = std::max(t.max_abs_psi, r.max_abs_psi);
    if (r.summary.reached) t.reach_times.push_back(r.summary.reach_time);
    t.run_wall_time += r.summary.wall_time;
  }
  std::sort(t.reach_times.begin(), t.reach_times.end());
  return t;
}

void WriteRunsCsv(const CampaignOptions& options, const std::vector<RunResult>& results) {
  std::string text =
      "index,draw_seed,attempts,obstacles,distance,v_o,k1,k2,k3,r_a,r_max,r_min,nu,epsilon,v_bar,"
      "required_v,mu_v,psi_a,p_v_norm,mass_or_max_inertia,tau_margin,step_ratio,sampled_data_index,"
      "outcome,unmet,reached,"
      "reach_time,max_tau_ratio,max_funnel_ratio,tube_exits,collisions,min_clearance,min_radius,"
      "crowded_steps,merged_steps,clamped_steps,steps,sim_time,max_abs_psi,final_center_distance,"
      "final_center_speed,violation,"
      "failure_file,wall_time\n";
  for (const RunResult& r : results) {
    const Scenario& s = r.draw.scenario;
    const RunSummary& m = r.summary;
    const double mass =
        s.plant.model == PlantModel::kSpacecraft ? s.plant.inertia.maxCoeff() : s.plant.mass;
    std::vector<std::string> unmet = m.unmet;
    if (r.funnel_exit) unmet.push_back("left the funnel");
    const std::vector<std::string> cells = {
        std::to_string(r.draw.index),
        std::to_string(r.draw.draw_seed),
        std::to_string(r.draw.attempts),
        std::to_string(s.obstacles.list.size()),
        Num((s.target_set.center - s.initial_set.center).norm()),
        Num(s.obstacles.speed_bound),
        Num(s.tube.k1),
        Num(s.tube.k2),
        Num(s.tube.k3),
        Num(s.tube.acting_radius),
        Num(s.tube.r_max),
        Num(s.tube.r_min),
        Num(s.tube.nu),
        Num(s.tube.epsilon),
        Num(s.controller.v_max),
        Num(r.draw.report.required_v),
        Num(s.controller.mu_v),
        Num(s.controller.psi_a),
        Num(s.controller.p_v.norm()),
        Num(mass),
        Num(TauMargin(r.draw)),
        Num(StepRatio(s)),
        Num(r.sampled_data_index),
        ToString(m.outcome),
        Join(unmet, ";"),
        m.reached ? "1" : "0",
        Num(m.reach_time),
        Num(m.max_tau_ratio),
        Num(m.max_funnel_ratio),
        std::to_string(m.tube_exits),
        std::to_string(m.collisions),
        Num(m.min_clearance),
        Num(m.min_radius),
        std::to_string(m.crowded_steps),
        std::to_string(m.merged_steps),
        std::to_string(m.clamped_steps),
        std::to_string(m.steps),
        Num(m.sim_time),
        Num(r.max_abs_psi),
        Num(r.final_center_distance),
        Num(r.final_center_speed),
        r.violation() ? "1" : "0",
        r.failure_file,
        Num(m.wall_time),
    };
    text += Join(cells, ",") + "\n";
  }
  WriteFileWhole(fs::path(options.out_dir) / "runs.csv", text);
}

namespace {

nlohmann::ordered_json RangeJson(const Range& r) { return {r.lo, r.hi}; }

nlohmann::ordered_json RangesJson(const SamplerRanges& r, CampaignPlant plant) {
  nlohmann::ordered_json j;
  j["unit"] = r.unit;
  j["start_coordinate"] = RangeJson(r.start_coordinate);
  if (plant == CampaignPlant::kSpacecraft) j["start_and_target_psi"] = RangeJson(r.start_psi);
  j["distance"] = RangeJson(r.distance);
  j["set_radius_over_r_max"] = RangeJson(r.set_radius_factor);
  j["x0_offset_over_r_max"] = RangeJson(r.x0_offset_factor);
  j["v0_over_p_v"] = RangeJson(r.v0_factor);
  j["acting_radius"] = RangeJson(r.acting_radius);
  j["r_max_over_r_a"] = RangeJson(r.r_max_factor);
  j["r_min_over_r_max"] = RangeJson(r.r_min_factor);
  j["nu"] = RangeJson(r.nu);
  j["epsilon"] = RangeJson(r.epsilon);
  j["k1"] = RangeJson(r.k1);
  j["k2_minus_v_o"] = RangeJson(r.k2_excess);
  j["k3"] = RangeJson(r.k3);
  j["v_o"] = RangeJson(r.obstacle_speed);
  j["p_v"] = RangeJson(r.p_v);
  j["q_v_over_p_v"] = RangeJson(r.q_v_factor);
  j["mu_v"] = RangeJson(r.mu_v);
  j["psi_a"] = RangeJson(r.psi_a);
  j["v_bar_over_required"] = RangeJson(r.v_bar_factor);
  j[plant == CampaignPlant::kSpacecraft ? "inertia_low" : "mass_low"] = RangeJson(r.mass_low);
  j["mass_high_over_low"] = RangeJson(r.mass_spread);
  j["damping_bound"] = RangeJson(r.damping_bound);
  j["d_bar"] = RangeJson(r.disturbance_bound);
  j["tau_max_over_required"] = RangeJson(r.tau_margin);
  j["obstacles_max"] = r.obstacles_max;
  j["obstacle_radius"] = RangeJson(r.obstacle_radius);
  j["region_margin"] = r.region_margin;
  if (plant == CampaignPlant::kSpacecraft) j["psi_limit"] = r.psi_limit;
  return j;
}

nlohmann::ordered_json OrNull(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

}  // namespace

void WriteReports(const CampaignOptions& o, const std::vector<RunResult>& results,
                  const CampaignTotals& t, double wall_time_s) {
  std::int64_t refused = 0;
  for (const auto& [reason, count] : t.refusals) refused += count;
  const std::vector<double>& rt = t.reach_times;
  nlohmann::ordered_json j;
  j["plant"] = ToString(o.plant);
  j["runs"] = t.runs;
  j["seed"] = o.seed;
  j["jobs"] = o.jobs;
  j["duration_cap"] = o.duration_cap;
  j["mass_factor"] = o.mass_factor;
  j["time_model"] = ToString(o.time_model);
  j["sampled_data_condition"] = o.time_model == TimeModel::kSampled;
  j["command"] = o.command_line;
  j["draws"] = {{"attempts", t.attempts},
                {"refused", refused},
                {"refusals", t.refusals},
                {"obstacle_redraws", t.obstacle_redraws}};
  j["outcomes"] = {{"task_met", t.task_met},
                   {"not_reached_by_duration_cap", t.duration_capped},
                   {"of_which_tube_at_rest", t.stalled},
                   {"violation_runs", t.violation_runs}};
  j["violations"] = {{"tube_exit_runs", t.tube_exit_runs},
                     {"collision_runs", t.collision_runs},
                     {"input_violation_runs", t.input_excess_runs},
                     {"funnel_exit_runs", t.funnel_exit_runs},
                     {"fault_runs", t.fault_runs}};
  j["unmet_by_reason"] = t.unmet;
  j["reach_time"] = {{"reached_runs", rt.size()},
                     {"min", OrNull(Quantile(rt, 0.0))},
                     {"median", OrNull(Quantile(rt, 0.5))},
                     {"p90", OrNull(Quantile(rt, 0.9))},
                     {"max", OrNull(Quantile(rt, 1.0))}};
  j["peaks"] = {{"max_tau_ratio", OrNull(t.max_tau_ratio)},
                {"max_funnel_ratio", OrNull(t.max_funnel_ratio)},
                {"min_clearance", OrNull(t.min_clearance)},
                {"min_radius", OrNull(t.min_radius)}};
  j["assumption_4_diagnostics"] = {{"crowded_runs", t.crowded_runs},
                                   {"merged_runs", t.merged_runs},
                                   {"clamped_runs", t.clamped_runs}};
  if (o.plant == CampaignPlant::kSpacecraft) {
    j["premise"] = {{"psi_limit", RangesFor(o.plant).psi_limit},
                    {"max_abs_psi", t.max_abs_psi},
                    {"breach_runs", t.premise_breach_runs}};
  }
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const RunResult& r : results) {
    if (!r.failed()) continue;
    std::vector<std::string> why = r.summary.unmet;
    if (r.funnel_exit) why.push_back("left the funnel");
    failures.push_back({{"index", r.draw.index},
                        {"file", r.failure_file},
                        {"reproduced", r.reproduced},
                        {"why", why}});
  }
  j["failures"] = failures;
  j["steps"] = t.total_steps;
  j["run_wall_time_s"] = t.run_wall_time;
  j["wall_time_s"] = wall_time_s;
  j["ranges"] = RangesJson(RangesFor(o.plant), o.plant);
  WriteFileWhole(fs::path(o.out_dir) / "report.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# stt-campaign: " << ToString(o.plant) << ", " << t.runs << " runs, seed " << o.seed
     << "\n\n";
  md << "`" << o.command_line << "`\n\n";
  if (o.mass_factor != 1.0) {
    md << "**Failure-path test, not a certification:** `--mass-factor " << Num(o.mass_factor)
       << "` puts every plant's mass outside the stated bounds.\n\n";
  }
  md << "Every run's design was accepted by the sound certificate (`stt-check`); sim.duration = "
     << Num(o.duration_cap) << " s, dt = 1 ms, lockstep.\n\n";
  md << "## Draws\n\n";
  md << "| | count |\n| --- | --- |\n";
  md << "| designs drawn | " << t.attempts << " |\n";
  md << "| accepted (= runs) | " << t.runs << " |\n";
  md << "| refused, redrawn | " << refused << " |\n";
  for (const auto& [reason, count] : t.refusals) md << "| - " << reason << " | " << count << " |\n";
  md << "| obstacle draws redrawn (keep-out at t = 0, Assumption 4 over the run) | "
     << t.obstacle_redraws << " |\n\n";
  md << "## Outcomes\n\n";
  md << "| | runs |\n| --- | --- |\n";
  md << "| task met | " << t.task_met << " |\n";
  md << "| not reached by the duration cap (no violation) | " << t.duration_capped << " |\n";
  md << "| - of which the tube centre was at rest outside T at the end (abs(dc/dt) < k1 / 100) | "
     << t.stalled << " |\n";
  md << "| **violations** (any of the below) | **" << t.violation_runs << "** |\n";
  md << "| - left the tube | " << t.tube_exit_runs << " |\n";
  md << "| - collision | " << t.collision_runs << " |\n";
  md << "| - input violation (max abs(tau_i)/tau_max_i > 1 + 1e-9) | " << t.input_excess_runs
     << " |\n";
  md << "| - left the velocity funnel | " << t.funnel_exit_runs << " |\n";
  md << "| - fault | " << t.fault_runs << " |\n\n";
  md << "Unmet task criteria by reason:";
  if (t.unmet.empty()) md << " none.";
  md << "\n\n";
  for (const auto& [reason, count] : t.unmet) md << "- " << reason << ": " << count << "\n";
  md << "\n## Reach time (reached runs: " << rt.size() << ")\n\n";
  md << "| min | median | p90 | max |\n| --- | --- | --- | --- |\n";
  md << "| " << Fixed(Quantile(rt, 0.0), 2) << " s | " << Fixed(Quantile(rt, 0.5), 2) << " s | "
     << Fixed(Quantile(rt, 0.9), 2) << " s | " << Fixed(Quantile(rt, 1.0), 2) << " s |\n\n";
  md << "Histogram: `/usr/bin/python3 deploy/plot_campaign.py " << o.out_dir
     << "` writes reach_times.png here.\n\n";
  md << "## Peaks over all runs\n\n";
  md << "- max abs(tau_i)/tau_max_i: " << Fixed(t.max_tau_ratio, 4) << "\n";
  md << "- max abs(e_v,i)/rho_v,i: " << Fixed(t.max_funnel_ratio, 4) << "\n";
  md << "- min clearance: " << Fixed(t.min_clearance, 4) << " " << RangesFor(o.plant).unit << "\n";
  md << "- min tube radius: " << Fixed(t.min_radius, 4) << " " << RangesFor(o.plant).unit << "\n";
  md << "- runs with samples outside Assumption 4 (tube diagnostics): crowded " << t.crowded_runs
     << ", merged " << t.merged_runs << ", clamped " << t.clamped_runs << "\n";
  if (o.plant == CampaignPlant::kSpacecraft) {
    md << "- max abs(psi): " << Fixed(t.max_abs_psi, 3)
       << " rad (V_M^max premise: <= " << Num(RangesFor(o.plant).psi_limit)
       << "; runs beyond it: " << t.premise_breach_runs << ")\n";
  }
  md << "- steps simulated: " << t.total_steps << "; wall time " << Fixed(wall_time_s, 1)
     << " s on " << o.jobs << " threads\n\n";
  md << "## Failures\n\n";
  if (failures.empty()) md << "None.\n";
  for (const RunResult& r : results) {
    if (!r.failed()) continue;
    std::vector<std::string> why = r.summary.unmet;
    if (r.funnel_exit) why.push_back("left the funnel");
    if (!r.fault.empty()) why = {"fault: " + r.fault};
    md << "- run " << r.draw.index << ": " << Join(why, ", ") << "; `" << r.failure_file
       << "` (re-run from the file " << (r.reproduced ? "reproduces it" : "DOES NOT reproduce it")
       << "): `stt-sim " << o.out_dir << "/" << r.failure_file << " --out DIR`\n";
  }
  WriteFileWhole(fs::path(o.out_dir) / "report.md", md.str());
}

}  // namespace stt::campaign
