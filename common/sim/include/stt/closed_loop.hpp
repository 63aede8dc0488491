// The in-process closed loop (what stt-sim runs): the same core stages as the distributed stack,
// wired directly, in the lockstep order of ARCHITECTURE.md.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stt/controller.hpp"
#include "stt/feasibility.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/scenario.hpp"
#include "stt/step_clock.hpp"
#include "stt/tube.hpp"

namespace stt {

// One lockstep step, everything the trace needs.
struct StepRecord {
  std::int64_t k = 0;
  PlantState state;        // x_k, v_k
  TubeSample tube;         // Gamma(t_k)
  ControlOutput control;   // tau_k
  double clearance = 0.0;  // min_j ||x - o_j|| - r_o_j over the TRUE obstacles (units)
  bool contact = false;    // Bullet contact test against the true obstacles
};

// Running aggregates of a run; ARCHITECTURE.md's summary.json contract.
struct RunSummary {
  std::string scenario;
  bool feasible = false;
  double required_v = 0.0;
  double v_max = 0.0;
  Vec required_tau;
  Vec tau_max;
  bool reached = false;
  double reach_time = -1.0;  // s; -1 when not reached
  double max_tau_ratio = 0.0;
  std::int64_t tube_exits = 0;
  double min_clearance = 0.0;
  std::int64_t collisions = 0;
  double max_funnel_ratio = 0.0;
  std::int64_t steps = 0;
  double sim_time = 0.0;
  double wall_time = 0.0;
  // Beyond the contract (extra keys are allowed):
  std::int64_t obstacle_merges = 0;
  std::int64_t flagged_commands = 0;
  std::int64_t contact_steps = 0;  // steps in Bullet contact
  double min_radius = 0.0;
  std::string method;
};

// Accumulates the summary from step records, so the in-process loop and the distributed stack's
// recorder compute it identically.
class SummaryAccumulator {
 public:
  SummaryAccumulator(const Scenario& scenario, const FeasibilityReport& report);
  void add(const StepRecord& record);
  RunSummary finish(double wall_time_s) const;

 private:
  RunSummary s_;
  Ball target_;
  double dt_;
  bool in_target_ = false;
  double entered_target_at_ = -1.0;
};

// Termination rule: true once the state has stayed in T, with the tube inside T, for
// scenario.sim.settle_time seconds.
class SettleDetector {
 public:
  explicit SettleDetector(const Scenario& scenario);
  bool update(const StepRecord& record);

 private:
  Ball target_;
  double settle_time_;
  double since_ = -1.0;
};

// Builds the configured tube law and controller (paper or baseline).
std::unique_ptr<TubeLaw> MakeTubeLaw(const Scenario& scenario);
std::unique_ptr<ControlLaw> MakeControlLaw(const Scenario& scenario);
TrackerParameters TrackerParametersFromScenario(const Scenario& scenario);

// True obstacle positions at time t (constant velocity from t = 0).
std::vector<Obstacle> TrueObstaclesAt(const std::vector<Obstacle>& initial, double t);
// Noisy measurements of them: N(0, sigma^2) per axis from a counter-based stream keyed by
// (seed, step k, obstacle id), so every process draws the same numbers.
std::vector<ObstacleMeasurement> MeasureObstacles(const std::vector<Obstacle>& truth, double t,
                                                  std::int64_t k, double sigma, std::uint64_t seed);
// min_j ||x - o_j|| - r_o_j (+inf when there are none).
double Clearance(const Vec& x, const std::vector<Obstacle>& truth);

struct ClosedLoopCallbacks {
  // Called for every step (decimate in the sink if needed). May be empty.
  std::function<void(const StepRecord&, const std::vector<Obstacle>& truth)> on_step;
  // Called about every 1 % of the duration with the fraction done. May be empty.
  std::function<void(double fraction, const StepRecord&)> on_progress;
};

// Runs the scenario to its end (duration or settled). Throws std::invalid_argument on an unusable
// scenario; does not check feasibility (the caller decides).
RunSummary RunClosedLoop(const Scenario& scenario, const FeasibilityReport& report,
                         const ClosedLoopCallbacks& callbacks);

}  // namespace stt
