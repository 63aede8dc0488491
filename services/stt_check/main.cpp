// stt-check SCENARIO [--bound sound|paper]: the offline feasibility report of the paper
// (Section IV-B) as a table, with Lemma lemm:a_r's bound as derived (sound, the default) and as
// the paper states it side by side (docs/CERTIFICATE.md).
// Exit 0 feasible, 1 infeasible (the failing condition and its numbers on stderr), 2 malformed.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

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

// The spacecraft's torque allocator applies the body torque J T(q) J^-1 tau (plant.hpp), so
// |tau_k| <= tau_bar_k bounds the body torque on axis i by sum_k |J_i T_ik(q) / J_k| tau_bar_k.
// With T = [c_th c_ps, 0, -s_th; -s_ps, 1, 0; s_th c_ps, 0, c_th], its supremum over every
// attitude is closed-form (docs/CERTIFICATE.md, "Spacecraft body torque"):
//   axis 0: sqrt(tau_0^2 + (J_0 tau_2 / J_2)^2)   (psi = 0, tan th = J_0 tau_2 / (J_2 tau_0))
//   axis 1: tau_1 + J_1 tau_0 / J_0               (psi -> +-pi/2, the Euler singularity)
//   axis 2: sqrt(tau_2^2 + (J_2 tau_0 / J_0)^2)
stt::Vec SpacecraftBodyTorqueBound(const stt::Vec& inertia, const stt::Vec& tau_max) {
  stt::Vec out(3);
  out << std::hypot(tau_max[0], inertia[0] * tau_max[2] / inertia[2]),
      tau_max[1] + inertia[1] * tau_max[0] / inertia[0],
      std::hypot(tau_max[2], inertia[2] * tau_max[0] / inertia[0]);
  return out;
}

void PrintSpacecraftAllocation(const stt::Scenario& scenario) {
  if (scenario.plant.model != stt::PlantModel::kSpacecraft) return;
  const stt::Vec& tau = scenario.controller.tau_max;
  const stt::Vec body = SpacecraftBodyTorqueBound(scenario.plant.inertia, tau);
  std::printf(
      "spacecraft allocation J T(q) J^-1 tau: over every attitude, |tau| <= tau_bar gives "
      "a body torque of at most [%.4g, %.4g, %.4g] N m (x %.4g of tau_bar)\n\n",
      body[0], body[1], body[2], body.cwiseQuotient(tau).maxCoeff());
}

void PrintReport(const stt::Scenario& scenario, const stt::FeasibilityReport& r) {
  std::printf("scenario   %s (%s, n = %d, method %s)\n", scenario.name.c_str(),
              scenario.source_path.c_str(), scenario.dimension, stt::ToString(scenario.method));
  std::printf("Psi (a = %g): alpha = %.4f  beta = %.4f  theta = %.4f\n", scenario.controller.psi_a,
              r.psi.alpha, r.psi.beta, r.psi.theta);
  std::printf("Lemma 2: c_bar = %.6g  r_bar = %.6g   Theorem 1 (iii): r(t) >= %.6g   r(0) = %.6g\n",
              r.rates.center_rate, r.rates.radius_rate, r.minimum_radius, r.initial_radius);
  PrintBounds(r, scenario.controller.tau_max);
  PrintSpacecraftAllocation(scenario);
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
  CLI::App app{"Offline feasibility check of an input-constrained STT design"};
  std::string path;
  std::string bound_name = "sound";
  app.add_option("scenario", path, "scenario YAML file")->required();
  app.add_option("--bound", bound_name,
                 "bound on the reference acceleration in eqn:tau_bar_feas: sound (Lemma 3 as "
                 "derived, default) or paper (as stated; for comparison only)")
      ->check(CLI::IsMember({"sound", "paper"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  stt::Scenario scenario;
  stt::FeasibilityReport report;
  try {
    scenario = stt::LoadScenario(path);
    const stt::AccelerationBound bound =
        bound_name == "paper" ? stt::AccelerationBound::kPaper : stt::AccelerationBound::kSound;
    report = stt::CheckFeasibility(stt::DesignFromScenario(scenario), bound);
  } catch (const std::exception& e) {  // ScenarioError names the key, value and range
    std::cerr << "stt-check: " << path << ": " << e.what() << "\n";
    return 2;
  }
  PrintReport(scenario, report);
  if (!report.feasible()) {
    std::cerr << "stt-check: infeasible design (" << stt::ToString(report.bound)
              << " bound): " << report.failure_message() << "\n";
    return 1;
  }
  return 0;
}
