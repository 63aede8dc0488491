// The plant of stt-plant-sim (main.cpp): the simulated "unknown" plant (stt::plant, Bullet), one
// plant of the contract (docs/BRIDGE.md), and the owner of the run's outputs through the one
// stt::RunRecorder that stt-sim uses too. Publishes the plant state of step k, applies the command
// for step k, reports Bullet contacts as sim events and the run's start, faults and end as run
// control. The obstacles' measurements are stt-world's; the simulator computes the same true
// obstacles (the world is a deterministic function of the scenario and t) for its record and
// contact test. Lockstep: the plant steps only once the command (and the tube) for step k arrived;
// a stage that does not answer within --timeout is a fault, not a hang. Realtime: steps at 1/dt on
// wall time; a missing or stale command is replaced by the bounded brake; sense-to-act latency and
// deadline misses go to stack_report.json. Exit codes: stt::RunOutcome, the same table as stt-sim's
// (docs/RUN.md).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plant_io.hpp"
#include "stt/closed_loop.hpp"

namespace stt::dds {

// The plant simulator's own options.
struct PlantOptions {
  bool allow_infeasible = false;
  stt::OutputOptions outputs;
};

class PlantSimulator {
 public:
  PlantSimulator(const stt::Scenario& s, const ServiceOptions& o, const PlantOptions& opt,
                 const stt::FeasibilityReport& feasibility, spdlog::logger& log);
  // The run: the match, the run's start, the steps of its clock mode, its end (the outputs,
  // stack_report.json, run control's end acknowledged). The run's exit code (stt::RunOutcome).
  int run();

 private:
  // Read the plant, write state k; returns the true obstacles at t_k (stt-world measures them).
  std::vector<stt::Obstacle> sense(stt::PlantState& state);

  // Record step k, then apply its command unless the run ends here.
  bool act(const stt::PlantState& state, const stt::TubeSample& tube,
           const stt::ControlOutput& control, const std::vector<stt::Obstacle>& truth);

  // Lockstep: step k once its command and tube arrived (a fault after --timeout).
  void run_lockstep();
  // Realtime: steps at 1/dt on wall time, the bounded brake for a missing or stale command.
  void run_realtime();
  // A fault of the run: logged, published as run control, kept for the summary.
  void fault(const std::string& what);

  const stt::Scenario& s_;
  const ServiceOptions& o_;
  spdlog::logger& log_;
  PlantIo io_;
  const stt::ControllerStage brake_;           // its bounded brake stands in for stale commands
  const std::optional<stt::Vec> input_bound_;  // commands beyond it are refused (both modes)
  std::unique_ptr<stt::plant::Plant> plant_;
  const std::vector<stt::Obstacle> initial_;
  stt::RunRecorder recorder_;
  HealthReport health_;
  StackReport stack_;
  stt::TubeSample last_tube_;
  std::int64_t k_ = 0, stamp_ = 0;
  std::string fault_;
  bool in_contact_ = false, command_stale_ = false, tube_stale_ = false;
  bool late_1ms_ = false, late_4ms_ = false;  // the previous realtime step woke that late
};

}  // namespace stt::dds
