// stt-check SCENARIO [--bound sound|paper] [--continuous-time]: the offline feasibility report of
// the paper (Section IV-B) as a table, with Lemma lemm:a_r's bound as derived (sound, the default)
// and as the paper states it side by side, and the sampled-data funnel condition at sim.dt (on by
// default; the paper's certificate is continuous-time) beside the continuous-time verdict
// (docs/CERTIFICATE.md).
// Exit 0 feasible, 1 infeasible (the failing condition and its numbers on stderr), 2 malformed
// (stt/exit_codes.hpp).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "stt/exit_codes.hpp"
#include "stt/feasibility.hpp"
#include "stt/scenario.hpp"

namespace {

const char* Verdict(bool feasible) { return feasible ? "FEASIBLE" : "INFEASIBLE"; }

// a_r and required tau with both bounds, so a reader sees where the paper's verdict differs.
void PrintBounds(const stt::FeasibilityReport& r, const stt::Vec& tau_max) {
  const stt::AccelerationBoundFigures& s = r.sound;
  const stt::AccelerationBoundFigures& p = r.paper;
  std::printf("Lemma 3 (a_r)            %14s %14s %14s\n", "sound", "paper", "available");
  std::printf("%-24s %14.6g %14.6g %14s\n", "r(t) >= (divides a_r)", s.radius, p.radius, "");
  std::printf("%-24s %14.6g %14.6g %14s\n", "a_r (units/s^2)", s.reference_acceleration,
              p.reference_acceleration, "");
  for (Eigen::Index i = 0; i < tau_max.size(); ++i) {
    const std::string name = "required tau[" + std::to_string(i) + "]";
    std::printf("%-24s %14.6g %14.6g %14.6g\n", name.c_str(), s.required_tau[i], p.required_tau[i],
                tau_max[i]);
  }
  std::printf("%-24s %14s %14s\n", "verdict", Verdict(s.feasible), Verdict(p.feasible));
  if (s.feasible != p.feasible) {
    std::printf("the two bounds disagree: the paper's statement of Lemma 3 %s this design\n",
                p.feasible ? "would certify" : "would refuse");
  }
  std::printf("this report uses: %s (--bound %s)\n\n", stt::ToString(r.bound),
              stt::ToString(r.bound));
}

// The spacecraft's torque allocator applies the body torque J T(q) J^-1 tau (plant.hpp): the
// largest over every attitude, for the designer's inertia bounds (what the certificate's
// body_torque[i] rows use) and, for information, for this plant's J.
void PrintSpacecraftAllocation(const stt::Scenario& scenario, const stt::FeasibilityReport& r) {
  if (scenario.plant.model != stt::PlantModel::kSpacecraft) return;
  const stt::Vec& tau = scenario.bounds.tau_max;
  const stt::Vec& j = scenario.plant.inertia;
  const double plant_ratio = j.maxCoeff() / j.minCoeff();
  const double designer_ratio = scenario.bounds.m_i / scenario.bounds.m_lower;
  const stt::Vec designer = stt::SpacecraftBodyTorqueBound(tau, designer_ratio);
  const stt::Vec plant = stt::SpacecraftBodyTorqueBound(tau, plant_ratio);
  std::printf(
      "spacecraft allocation J T(q) J^-1 tau over every attitude: body torque <= [%.4g, %.4g, "
      "%.4g] N m for J_i/J_k <= m_i/m_lower = %.4g (this plant's J: [%.4g, %.4g, %.4g] N m)\n",
      designer[0], designer[1], designer[2], designer_ratio, plant[0], plant[1], plant[2]);
  if (r.body_torque_bound.size() == 0) {
    std::printf("no plant.body_torque_max: the body torque is not a condition of this report\n");
  }
  std::printf("\n");
}

// The sampled-data funnel per axis and the two verdicts, continuous-time (the paper's statement,
// with this report's a_r) and sampled at dt (what every run does).
void PrintSampledData(const stt::FeasibilityReport& r) {
  const stt::SampledDataFunnelFigures& f = r.sampled;
  std::printf("Sampled-data funnel (dt = %g s, tau held for a step; a_r,step = %.6g units/s^2)\n",
              f.sample_period, f.reference_acceleration_step);
  std::printf("%-8s %12s %12s %12s %12s %12s\n", "axis", "overshoot", "undershoot", "drift", "grid",
              "index (< 1)");
  for (Eigen::Index i = 0; i < f.index.size(); ++i) {
    std::printf("%-8ld %12.6g %12.6g %12.6g %12.3g %12.6g\n", static_cast<long>(i), f.overshoot[i],
                f.undershoot[i], f.drift[i], f.grid[i], f.index[i]);
  }
  const bool continuous =
      r.bound == stt::AccelerationBound::kSound ? r.sound.feasible : r.paper.feasible;
  std::printf("%-24s %14s %14s\n", "verdict", "continuous", "sampled at dt");
  std::printf("%-24s %14s %14s\n", "", Verdict(continuous), Verdict(continuous && f.holds));
  if (continuous && !f.holds) {
    std::printf(
        "the continuous-time certificate (the paper's) accepts this design, but sampled at dt the "
        "held command can carry eps_v out of the funnel in one step\n");
  }
  std::printf("this report uses: %s time (%s)\n\n", stt::ToString(r.time_model),
              r.time_model == stt::TimeModel::kSampled ? "the default"
                                                       : "--continuous-time, comparison only");
}

void PrintReport(const stt::Scenario& scenario, const stt::FeasibilityReport& r) {
  std::printf("scenario   %s (%s, n = %d, method %s)\n", scenario.name.c_str(),
              scenario.source_path.c_str(), scenario.dimension, stt::ToString(scenario.method));
  std::printf("Psi (a = %g): alpha = %.4f  beta = %.4f  theta = %.4f\n", scenario.controller.psi_a,
              r.psi.alpha, r.psi.beta, r.psi.theta);
  std::printf("Lemma 2: c_bar = %.6g  r_bar = %.6g   Theorem 1 (iii): r(t) >= %.6g   r(0) = %.6g\n",
              r.rates.center_rate, r.rates.radius_rate, r.minimum_radius, r.initial_radius);
  PrintBounds(r, scenario.bounds.tau_max);
  PrintSampledData(r);
  PrintSpacecraftAllocation(scenario, r);
  std::printf("%-18s %14s %14s %14s  %-6s %s\n", "condition", "required", "available", "margin",
              "holds", "source");
  for (const auto& c : r.conditions) {
    std::printf("%-18s %14.6g %14.6g %14.6g  %-6s %s\n", c.name.c_str(), c.required, c.available,
                c.margin, c.holds ? "yes" : "NO", c.description.c_str());
  }
  std::printf("\n%s\n", r.feasible() ? "FEASIBLE: every condition holds"
                                     : "INFEASIBLE: at least one condition fails");
}

}  // namespace

int main(int argc, char** argv) {
  using stt::Code;
  using stt::ToolExit;
  CLI::App app{"Offline feasibility check of an input-constrained STT design"};
  std::string path;
  std::string bound_name = "sound";
  app.add_option("scenario", path, "scenario YAML file")->required();
  app.add_option("--bound", bound_name,
                 "bound on the reference acceleration in eqn:tau_bar_feas: sound (Lemma 3 as "
                 "derived, default) or paper (as stated; for comparison only)")
      ->check(CLI::IsMember({"sound", "paper"}));
  bool continuous_time = false;
  app.add_flag("--continuous-time", continuous_time,
               "drop the sampled-data funnel rows (the paper's continuous-time statement; for "
               "comparison only: a run holds each command for sim.dt)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? Code(ToolExit::kOk) : Code(ToolExit::kBadInput);
  }
  stt::Scenario scenario;
  stt::FeasibilityReport report;
  try {
    scenario = stt::LoadScenario(path);
    const stt::AccelerationBound bound =
        bound_name == "paper" ? stt::AccelerationBound::kPaper : stt::AccelerationBound::kSound;
    report = stt::CheckFeasibility(
        stt::DesignFromScenario(scenario), bound,
        continuous_time ? stt::TimeModel::kContinuous : stt::TimeModel::kSampled);
  } catch (const std::exception& e) {  // ScenarioError names the key, value and range
    std::cerr << "stt-check: " << path << ": " << e.what() << "\n";
    return Code(ToolExit::kBadInput);
  }
  PrintReport(scenario, report);
  if (!report.feasible()) {
    std::cerr << "stt-check: infeasible design (" << stt::ToString(report.bound) << " bound, "
              << stt::ToString(report.time_model) << " time): " << report.failure_message() << "\n";
    return Code(ToolExit::kRefused);
  }
  return Code(ToolExit::kOk);
}
