// stt-plant-sim: the simulated "unknown" plant (Bullet); the plant and its loops are
// plant_simulator.hpp's PlantSimulator, this is its command line and the feasibility check.
// Exit codes: stt::RunOutcome, the same table as stt-sim's (docs/RUN.md).
#include "plant_simulator.hpp"
#include "stt/dds/topics.hpp"

namespace {

using namespace stt::dds;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const PlantOptions& opt,
        spdlog::logger& log) {
  const stt::FeasibilityReport report = stt::CheckScenarioFeasibility(scenario);
  if (!report.feasible()) {
    log.error("infeasible design: {}", report.failure_message());
    if (!opt.allow_infeasible) {
      log.error("refusing to run (use --allow-infeasible to run anyway)");
      return stt::ExitCode(stt::RunOutcome::kInfeasible);
    }
  }
  return PlantSimulator(scenario, o, opt, report, log).run();
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<PlantOptions>(
      argc, argv, kPlantSimNode,
      "Plant simulator (Bullet) of the STT stack (Fast DDS); writes the run outputs",
      ServiceEndpoints{{kPlantStateTopic, kSimEventsTopic, kRunControlTopic, kHealthTopic},
                       {kCommandTopic, kTubeTopic, kHealthTopic}},
      [](CLI::App& app, PlantOptions& o) {
        app.add_flag("--allow-infeasible", o.allow_infeasible,
                     "run even when the feasibility check fails");
        app.add_option("--trace-every", o.outputs.trace_every, "write every N-th step to trace.csv")
            ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
        app.add_option("--obstacles-every", o.outputs.obstacles_every,
                       "write the true obstacles every N-th step to obstacles.csv")
            ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
      },
      Run);
}
