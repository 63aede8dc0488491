// A scenario file (YAML, schema in docs/SCENARIO.md) as plain structs, and its loader.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stt/controller.hpp"
#include "stt/diff_drive.hpp"
#include "stt/enum_names.hpp"
#include "stt/feasibility.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/plant/plant_config.hpp"
#include "stt/rt_stt.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"

namespace stt {

enum class Method { kInputConstrained, kRtStt };
enum class ClockMode { kLockstep, kRealtime };

// method and sim.clock: the YAML spelling of each value (PlantModel's is kPlantModelNames).
inline constexpr EnumName<Method> kMethodNames[] = {
    {Method::kInputConstrained, "input_constrained"},
    {Method::kRtStt, "rt_stt"},
};
inline constexpr EnumName<ClockMode> kClockModeNames[] = {
    {ClockMode::kLockstep, "lockstep"},
    {ClockMode::kRealtime, "realtime"},
};

struct ExplicitObstacle {
  Vec center;  // at t = 0
  double radius = 0.0;
  Vec velocity;  // constant
};

struct RandomObstacles {
  int count = 0;
  std::uint64_t seed = 0;
  double radius_min = 0.0;
  double radius_max = 0.0;
  Vec region_min;
  Vec region_max;
  double min_gap = 0.0;      // m: minimum surface gap between random obstacles at t = 0 (optional)
  double gap_horizon = 0.0;  // s: min_gap holds over [0, gap_horizon] (0: at t = 0 only)
};

struct ObstacleConfig {
  double speed_bound = 0.0;               // v_o
  std::vector<ExplicitObstacle> list;     // optional
  std::optional<RandomObstacles> random;  // optional
  double measurement_noise = 0.0;         // std dev of measured centres (units), optional, 0
  std::uint64_t measurement_seed = 1;     // optional
};

struct SimConfig {
  double dt = 0.001;      // s
  double duration = 0.0;  // s, upper limit
  ClockMode clock = ClockMode::kLockstep;
  double settle_time = 5.0;  // s the state must stay in T (with the tube inside T) to end early
};

struct Scenario {
  std::string name;
  std::string source_path;  // file it was read from ("" for in-memory)
  int dimension = 0;        // n, from the length of task.initial.center
  Method method = Method::kInputConstrained;
  PlantConfig plant;
  PlantBounds bounds;
  Ball initial_set;     // S
  Ball target_set;      // T
  TubeParameters tube;  // start = S centre, target = T centre
  ControllerParameters controller;
  std::optional<RtSttParameters> rt_stt;
  ObstacleConfig obstacles;
  SimConfig sim;
  // The differential-drive robot behind stt-diffdrive-bridge (scenario section `bridge`).
  struct Bridge {
    DiffDriveParameters robot;
    double command_rate_hz = 100.0;
  };
  std::optional<Bridge> bridge;
};

// A malformed scenario. what() names the key, the offending value and the allowed range.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string key, const std::string& message)
      : std::runtime_error(key + ": " + message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Parses and validates; throws ScenarioError (also for unreadable files and YAML syntax errors).
Scenario LoadScenario(const std::string& path);
Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name = "<string>");

// The unsafe sets at t = 0: the explicit list first (ids 0..), then the seeded random ones.
// Random ones are drawn uniformly in the region with radius in [min, max] and a velocity of
// uniformly random direction and speed in [0, v_o]; a draw whose ball would touch
// B(s, r_max + r_min) or B(eta, r_max + r_min) at t = 0 is redrawn.
// Throws ScenarioError if 10000 draws cannot place them.
std::vector<Obstacle> InitialObstacles(const Scenario& scenario);

// Everything CheckFeasibility needs, taken from the scenario, including InitialObstacles(scenario)
// (so it throws ScenarioError when the random obstacles cannot be placed).
DesignInputs DesignFromScenario(const Scenario& scenario);

// The offline feasibility report of the scenario's design (CheckFeasibility of
// DesignFromScenario, which includes the unsafe sets at t = 0 and sample_period = sim.dt), with
// the sound bound; sampled at sim.dt unless told otherwise (kContinuous: for comparison only).
FeasibilityReport CheckScenarioFeasibility(const Scenario& scenario,
                                           TimeModel time_model = TimeModel::kSampled);

// The YAML spelling (ToString(PlantModel) is in stt/plant/plant_config.hpp).
const char* ToString(Method m);
const char* ToString(ClockMode m);

}  // namespace stt
