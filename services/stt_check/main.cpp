// stt-check SCENARIO: the offline feasibility report of the paper (Section IV-B) as a table.
// Exit 0 feasible, 1 infeasible (the failing condition and its numbers on stderr), 2 malformed.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "stt/feasibility.hpp"
#include "stt/scenario.hpp"

namespace {

void PrintReport(const stt::Scenario& scenario, const stt::FeasibilityReport& r) {
  std::printf("scenario   %s (%s, n = %d, method %s)\n", scenario.name.c_str(),
              scenario.source_path.c_str(), scenario.dimension, stt::ToString(scenario.method));
  std::printf("Psi (a = %g): alpha = %.4f  beta = %.4f  theta = %.4f\n", scenario.controller.psi_a,
              r.psi.alpha, r.psi.beta, r.psi.theta);
  std::printf("Lemma 2: c_bar = %.6g  r_bar = %.6g   Lemma 3: a_r = %.6g   r(t) >= %.6g\n\n",
              r.rates.center_rate, r.rates.radius_rate, r.reference_acceleration, r.minimum_radius);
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
  app.add_option("scenario", path, "scenario YAML file")->required();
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
  } catch (const std::exception& e) {  // ScenarioError names the key, value and range
    std::cerr << "stt-check: " << path << ": " << e.what() << "\n";
    return 2;
  }
  PrintReport(scenario, report);
  if (!report.feasible()) {
    std::cerr << "stt-check: infeasible design: " << report.failure_message() << "\n";
    return 1;
  }
  return 0;
}
