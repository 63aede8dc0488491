// A certification campaign (docs/CAMPAIGN.md): certified random draws (sampler.hpp) run through
// the in-process closed loop, classified, and written as runs.csv, report.json, report.md and
// failures/<index>.yaml.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sampler.hpp"
#include "stt/run.hpp"

namespace stt::campaign {

struct CampaignOptions {
  CampaignPlant plant = CampaignPlant::kPlanar;
  std::int64_t runs = 0;
  std::uint64_t seed = 1;
  std::string out_dir;
  int jobs = 1;
  double duration_cap = 0.0;  // s, sim.duration of every run
  // Multiplies every drawn plant's mass (inertia) after the certificate accepted the draw, so the
  // plant breaks the stated bounds: for testing the failure path only (1 = a real campaign).
  double mass_factor = 1.0;
  // kSampled (default): the certificate with its sampled_funnel rows at sim.dt. kContinuous: the
  // paper's continuous-time certificate, whose designs can leave the funnel (comparison only).
  TimeModel time_model = TimeModel::kSampled;
  bool keep_scenarios = false;  // also write scenarios/<index>.yaml for every run
  std::string command_line;     // for the report
};

// One run and how it is judged.
struct RunResult {
  CampaignDraw draw;  // the scenario as run (mass_factor applied)
  RunSummary summary;
  std::string fault;         // an exception from the run; "" when it ran to its end
  double max_abs_psi = 0.0;  // rad, spacecraft: max |x_2| over the run (premise |psi| <= limit)
  double final_center_distance = 0.0;  // u, ||c - eta|| at the last step
  double final_center_speed = 0.0;     // u/s, ||dc/dt|| at the last step
  double sampled_data_index = 0.0;     // max_i of the certificate's sampled_funnel index
  // Certificate violations: any of these makes the campaign fail.
  bool tube_exit = false;       // ||x - c|| > r in some step
  bool collision = false;       // clearance <= 0 in some step
  bool input_excess = false;    // !WithinInputBound(max |tau_i| / tau_max_i)
  bool funnel_exit = false;     // max |e_v,i| / rho_v,i >= 1 (Theorem 2's second invariant)
  bool premise_breach = false;  // the plant left the set where the stated V_M^max holds
  bool violation() const {
    return tube_exit || collision || input_excess || funnel_exit || !fault.empty();
  }
  // Not reached when the duration cap ended the run, and nothing else went wrong.
  bool duration_capped() const { return !violation() && !summary.reached; }
  // The tube had come to rest outside T: the goal and avoidance terms of eqn:cen_dyn balance
  // (Assumption 5 does not hold within the cap), as opposed to a tube still on its way.
  bool stalled() const {
    return final_center_speed < 0.01 * draw.scenario.tube.k1 &&
           final_center_distance > draw.scenario.target_set.radius;
  }
  bool failed() const { return violation(); }
  // Set for written failures: re-loading failures/<index>.yaml and running it again gave the
  // same summary (steps, exits, collisions, reach time, tau and funnel peaks, clearance, bit for
  // bit).
  bool reproduced = false;
  std::string failure_file;  // relative to the output folder, "" when none
};

// Draws, runs and judges run `index` (deterministic in (options.seed, index)). Never throws:
// a fault of the run is recorded in RunResult::fault; a draw that cannot be made rethrows.
RunResult RunOne(const CampaignOptions& options, std::int64_t index);

// Writes failures/<index>.yaml for a failed run and checks that the written file reproduces it
// (sets failure_file and reproduced). Throws std::runtime_error when the file cannot be written.
void WriteFailure(const CampaignOptions& options, RunResult& result);

// The aggregates of a campaign.
struct CampaignTotals {
  std::int64_t runs = 0;
  std::int64_t attempts = 0;  // designs drawn, accepted ones included
  std::map<std::string, std::int64_t> refusals;
  std::int64_t obstacle_redraws = 0;
  std::int64_t task_met = 0;
  std::int64_t duration_capped = 0;
  std::int64_t stalled = 0;  // duration-capped runs whose tube had come to rest outside T
  std::int64_t tube_exit_runs = 0, collision_runs = 0, input_excess_runs = 0, funnel_exit_runs = 0,
               fault_runs = 0, violation_runs = 0, premise_breach_runs = 0;
  std::map<std::string, std::int64_t> unmet;  // by criterion (RunSummary::unmet)
  std::int64_t crowded_runs = 0, merged_runs = 0, clamped_runs = 0;
  std::int64_t total_steps = 0;
  double max_tau_ratio = 0.0, max_funnel_ratio = 0.0, min_clearance = 0.0, min_radius = 0.0;
  double max_abs_psi = 0.0;
  std::vector<double> reach_times;  // s, reached runs, sorted
  double run_wall_time = 0.0;       // s, sum over runs
};
CampaignTotals Summarize(const std::vector<RunResult>& results);

// Quantile q in [0, 1] of sorted values (linear interpolation); NaN when empty.
double Quantile(const std::vector<double>& sorted, double q);

// The output files (folder created by the caller).
void WriteRunsCsv(const CampaignOptions& options, const std::vector<RunResult>& results);
void WriteReports(const CampaignOptions& options, const std::vector<RunResult>& results,
                  const CampaignTotals& totals, double wall_time_s);

}  // namespace stt::campaign
