// The diff-drive bridge as a class (stt-diffdrive-bridge, main.cpp): a ROS 2 differential-drive
// robot (geometry_msgs/Twist on rt/cmd_vel, nav_msgs/Odometry on rt/odom) as a plant of the
// contract (docs/BRIDGE.md). One cycle per bridge.command_rate (run()): read the newest odometry
// (the control point's state, published), tube (the point of the same seq checked inside it) and
// command (checked once), step (the watchdog's brake, or tau through the virtual mass into
// (v, omega) within the robot's limits), write rt/cmd_vel and health. Realtime only.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/diff_drive.hpp"
#include "stt/input_bound.hpp"
#include "stt/run.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::dds {

struct BridgeOptions {
  std::string controller = kControllerNode;  // the expected writer of rt/stt/command
};

// What the bridge rejected or did, for health and the final log line.
struct BridgeCounters {
  std::uint64_t odom_rejected = 0, commands_rejected = 0, foreign_commands = 0;
  std::uint64_t watchdog_cycles = 0, watchdog_brakes = 0, tracking_exceedances = 0;
  std::uint64_t tube_exits = 0, tubes_checked = 0;
  double max_tracking_error = 0.0;  // m/s
  double max_e1 = 0.0;              // 1, max ||p - c|| / r over the checked tube samples
  double max_tau_ratio = 0.0;       // TauRatio of the controller's commands, refused ones too
  bool reached = false;
};

class DiffDriveBridge {
  using Clock = std::chrono::steady_clock;

 public:
  // `scenario` has a bridge section with valid robot parameters (checked by the caller).
  DiffDriveBridge(const Scenario& scenario, const ServiceOptions& o, const BridgeOptions& opt,
                  spdlog::logger& log);
  // The run: the match, the cycles until the run ends or a stop request, the robot stopped
  // within its limits, the counts (log, <out>/stt-diffdrive-bridge.json). The exit code.
  int run();

 private:
  void read_odometry();
  void read_tube();
  void read_command();
  // The watchdog's brake when no valid command came for bridge.watchdog_time; true then.
  bool step(Clock::time_point now);
  void report_health(bool stale, Clock::time_point now);
  // Whether the run ends after this cycle (settled in the target, or sim.duration), announced.
  bool finished();
  void stop_robot();
  // The counts and the verdict to <out>/stt-diffdrive-bridge.json (nlohmann-json).
  void write_counts(const RunSummary& verdict) const;
  void announce(RunControlKind kind, double t, const std::string& detail);

  const Scenario& scenario_;
  const ServiceOptions& o_;
  const BridgeOptions& opt_;
  spdlog::logger& log_;
  const DiffDriveParameters robot_;
  const Vec tau_max_;
  const double dt_;  // s, 1 / bridge.command_rate
  const double max_point_speed_;

  Participant participant_;
  // The robot side in the default partition, where a ROS 2 base driver publishes (ROS 2 uses no
  // partitions); the stack side in the run's partition.
  Participant robot_side_;
  Reader<nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType> odom_;
  Reader<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType> commands_;
  Reader<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType> tubes_;
  Writer<geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType> cmd_vel_;
  Writer<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType> states_;
  Writer<stt_msgs::msg::RunControl, stt_msgs::msg::RunControlPubSubType> run_control_;
  HealthPublisher health_;
  HealthReport report_;
  DropCounter drops_;

  BridgeCounters n_;
  std::optional<OdometrySample> last_odom_;
  bool started_ = false;
  double first_t_ = 0.0;  // s, odometry time of the first accepted sample
  ControlPoint point_;
  std::uint64_t odom_count_ = 0, command_count_ = 0, tube_count_ = 0;
  // The recent published points by seq, to check each tube sample against its own state.
  std::array<std::pair<std::int64_t, Vec>, 256> recent_{};
  bool settled_ = false;          // the point and the tube are in the target since settled_since_t_
  double settled_since_t_ = 0.0;  // s, odometry time
  // A watchdog brake in progress: when it began (wall s since start) and the point's position.
  bool brake_active_ = false;
  double brake_began_s_ = 0.0;         // wall s since start of the last valid command
  Vec brake_began_at_ = Vec::Zero(2);  // m, the point when the brake began
  double brake_speed_ = 0.0;           // m/s, the robot's forward speed when the brake began
  double brake_turn_ = 0.0;  // rad/s, its turn rate then (the brake stops both at their limits)
  std::optional<Clock::time_point> last_valid_command_;
  Vec tau_ = Vec::Zero(2), u_ = Vec::Zero(2);
  UnicycleTwist twist_;
  std::int64_t seq_ = 0, stamp_ = 0;
  bool braking_ = true, tracking_exceeded_ = false;
  Clock::time_point start_;
};

}  // namespace stt::dds
