// stt-diffdrive-bridge: a ROS 2 differential-drive robot (geometry_msgs/Twist on rt/cmd_vel,
// nav_msgs/Odometry on rt/odom, the standard ROS 2 type names) as a plant of the contract
// (docs/BRIDGE.md). The 2-D point the stack controls is the virtual control point L ahead of the
// axle (stt/diff_drive.hpp): per odometry sample, its position and velocity go out as the plant
// state; per cycle (bridge.command_rate), the controller's tau is integrated through the virtual
// mass into a point velocity u, mapped to (v, omega) within the robot's limits and written to
// rt/cmd_vel. Safety, each counted in health: the watchdog brakes (within the acceleration
// limits) when no valid command came for bridge.watchdog_time; commands that are non-finite, of
// the wrong length, beyond tau_max or not from stt-controller are rejected; odometry that goes
// back in time or jumps is rejected. The velocity-tracking error |dp/dt - u| is measured and
// every exceedance of bridge.tracking_error_bound reported (the guarantee rests on it).
// It also reads the tube (optional) to count the control point's tube exits. Realtime only. The
// run ends (RUN_FINISHED, then a stop within the limits) once the point and the tube have been in
// the target for sim.settle_time, or sim.duration after the first odometry sample (reached when
// the point is then inside the target, as stt-sim judges it); the counts and the verdict go
// to <out>/stt-diffdrive-bridge.json. The verdict is the run's (stt/run.hpp JudgeRun: reached, no
// tube exit, |tau| within tau_max): exit 0 when met, 3 otherwise.
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/diff_drive.hpp"
#include "stt/input_bound.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
using Clock = std::chrono::steady_clock;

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

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const BridgeOptions& opt,
        spdlog::logger& log) {
  if (!scenario.bridge) {
    log.error("scenario '{}' has no bridge section (docs/SCENARIO.md: bridge.*)", scenario.name);
    return kExitConfig;
  }
  const stt::DiffDriveParameters robot = scenario.bridge->robot;
  try {
    stt::ValidateDiffDriveParameters(robot);
  } catch (const std::invalid_argument& e) {
    log.error("{}", e.what());
    return kExitConfig;
  }
  const stt::Vec tau_max = scenario.bounds.tau_max;
  const double dt = 1.0 / scenario.bridge->command_rate_hz;
  const double max_point_speed = stt::MaxPointSpeed(robot.limits, robot.offset);

  using OdomReader = Reader<nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType>;
  using CommandReader = Reader<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType>;
  using TubeReader = Reader<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType>;
  Participant participant(kDiffDriveBridgeNode, o.domain);
  // The robot side in the default partition, where a ROS 2 base driver publishes (ROS 2 uses no
  // partitions); the stack side in the run's partition.
  Participant robot_side(kDiffDriveBridgeNode, o.domain, "");
  OdomReader odom(robot_side, kOdomTopic, QosProfileName(kOdomTopic, true, Endpoint::kReader),
                  OdomReader::Mode::kMailbox);
  CommandReader commands(participant, kCommandTopic,
                         QosProfileName(kCommandTopic, true, Endpoint::kReader),
                         CommandReader::Mode::kMailbox);
  TubeReader tubes(participant, kTubeTopic, QosProfileName(kTubeTopic, true, Endpoint::kReader),
                   TubeReader::Mode::kMailbox);
  Writer<geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType> cmd_vel(
      robot_side, kCmdVelTopic, QosProfileName(kCmdVelTopic, true, Endpoint::kWriter));
  Writer<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType> states(
      participant, kPlantStateTopic, QosProfileName(kPlantStateTopic, true, Endpoint::kWriter));
  Writer<stt_msgs::msg::RunControl, stt_msgs::msg::RunControlPubSubType> run_control(
      participant, kRunControlTopic, QosProfileName(kRunControlTopic, true, Endpoint::kWriter));
  HealthPublisher health(participant, kDiffDriveBridgeNode, o.health_period);
  HealthReport report;
  DropCounter drops;
  health.update(report, 0, 0, true);
  // The robot (odometry, cmd_vel) and the stack (tube generator and controller read the state).
  if (const std::string unmatched = WaitForMatches(
          {{&odom, 1}, {&cmd_vel, 1}, {&states, 2}, {&commands, 1}}, o.match_timeout, StopFlag());
      !unmatched.empty()) {
    log.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kDiffDriveBridgeNode, o.out, "matched");

  BridgeCounters n;
  std::optional<stt::OdometrySample> last_odom;
  bool started = false;
  double first_t = 0.0;  // s, odometry time of the first accepted sample
  stt::ControlPoint point;
  std::uint64_t odom_count = 0, command_count = 0, tube_count = 0;
  // The recent published points by seq, to check each tube sample against its own state.
  std::array<std::pair<std::int64_t, stt::Vec>, 256> recent{};
  bool settled = false;          // the point and the tube are in the target since settled_since_t
  double settled_since_t = 0.0;  // s, odometry time
  // A watchdog brake in progress: when it began (wall s since start) and the point's position.
  bool brake_active = false;
  double brake_began_s = 0.0;                   // wall s since start of the last valid command
  stt::Vec brake_began_at = stt::Vec::Zero(2);  // m, the point when the brake began
  double brake_speed = 0.0;  // m/s, the robot's forward speed when the brake began
  double brake_turn = 0.0;   // rad/s, its turn rate then (the brake stops both at their limits)
  std::optional<Clock::time_point> last_valid_command;
  stt::Vec tau = stt::Vec::Zero(2), u = stt::Vec::Zero(2);
  stt::UnicycleTwist twist;
  std::int64_t seq = 0, stamp = 0;
  bool braking = true, tracking_exceeded = false;
  const auto start = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  auto next_tick = start;

  auto announce = [&](RunControlKind kind, double t, const std::string& detail) {
    stt_msgs::msg::RunControl m =
        ToMsg(RunControlEvent{t, kind, detail}, Meta{TimeToNs(t), seq, kDiffDriveBridgeNode});
    if (!run_control.write(m)) log.warn("run control '{}' not written", detail);
  };

  int code = kExitOk;
  while (!StopRequested()) {
    std::this_thread::sleep_until(next_tick);
    next_tick += period;
    const auto now = Clock::now();

    // Read: the newest odometry -> the control point's state.
    if (const auto* latest = odom.latest(); latest && latest->count != odom_count) {
      odom_count = latest->count;
      const stt::OdometrySample sample = OdometryFromMsg(latest->msg);
      const stt::OdometryCheck check = stt::CheckOdometry(sample, last_odom, robot);
      if (check != stt::OdometryCheck::kOk) {
        ++n.odom_rejected;
        drops.drop(kOdomTopic, stt::ToString(check));
        log.warn("odometry rejected ({}) at t = {:.6f} s", stt::ToString(check), sample.t);
      } else {
        if (!started) {
          started = true;
          first_t = sample.t;
          announce(RunControlKind::kStarted, sample.t, "first odometry");
        }
        last_odom = sample;
        point = stt::ControlPointOf(sample.pose, sample.twist, robot.offset);
        stt_msgs::msg::PlantState m =
            ToMsg(stt::PlantState{sample.t, point.position, point.velocity},
                  Meta{TimeToNs(sample.t), seq, kDiffDriveBridgeNode});
        stamp = NsFromStamp(m.header().stamp());
        if (!states.write(m)) log.warn("plant state {} not written", seq);
        recent[static_cast<std::size_t>(seq) % recent.size()] = {seq, point.position};
        ++seq;
        ++report.processed;
        // The guarantee rests on the tracking error staying within its bound.
        if (!braking) {
          const double error = (point.velocity - u).norm();
          n.max_tracking_error = std::max(n.max_tracking_error, error);
          const bool exceeded = error > robot.tracking_error_bound;
          if (exceeded && !tracking_exceeded) {
            ++n.tracking_exceedances;
            const std::string what = "velocity-tracking error " + std::to_string(error) +
                                     " m/s beyond bridge.tracking_error_bound " +
                                     std::to_string(robot.tracking_error_bound) + " m/s";
            log.warn("{} at t = {:.3f} s", what, sample.t);
            announce(RunControlKind::kFault, sample.t, what);
          }
          tracking_exceeded = exceeded;
        }
      }
    }

    // Read: the newest tube; the point of the same seq must be inside it.
    if (const auto* latest = tubes.latest(); latest && latest->count != tube_count) {
      tube_count = latest->count;
      if (const auto in = FromMsg(latest->msg, 2, drops)) {
        const auto& [s, p] = recent[static_cast<std::size_t>(in->meta.seq) % recent.size()];
        if (s == in->meta.seq && p.size() == 2) {
          const double e1 = (p - in->value.center).norm() / in->value.radius;
          n.max_e1 = std::max(n.max_e1, e1);
          ++n.tubes_checked;
          if (e1 >= 1.0) {
            ++n.tube_exits;
            log.warn("control point outside the tube (e1 = {:.3f}) at seq {}", e1, s);
          }
        }
        const bool in_target = last_odom && (point.position - scenario.target_set.center).norm() <=
                                                scenario.target_set.radius;
        if (in->value.reached && in_target) {
          if (!settled) settled_since_t = last_odom->t;
          settled = true;
        } else {
          settled = false;
        }
      }
    }

    // Read: the newest command, checked once.
    if (const auto* latest = commands.latest(); latest && latest->count != command_count) {
      command_count = latest->count;
      const auto in = FromMsg(latest->msg, 2, drops);
      if (!in) {
        ++n.commands_rejected;
        log.warn("command rejected: {}", drops.last_reason());
      } else if (in->meta.source != opt.controller) {
        ++n.foreign_commands;
        drops.drop(kCommandTopic, "from '" + in->meta.source + "', not " + opt.controller);
        log.warn("command from an unexpected writer '{}' rejected", in->meta.source);
      } else {
        const stt::Vec& commanded = in->value.control.tau;
        n.max_tau_ratio = stt::WorseTauRatio(n.max_tau_ratio, stt::TauRatio(commanded, tau_max));
        if (const stt::CommandCheck c = stt::CheckCommand(commanded, tau_max);
            c != stt::CommandCheck::kOk) {
          ++n.commands_rejected;
          drops.drop(kCommandTopic, stt::ToString(c));
          log.warn("command rejected: {}", stt::ToString(c));
        } else {
          tau = commanded;
          last_valid_command = latest->arrival;
        }
      }
    }

    // Step: the watchdog's brake, or tau through the virtual mass into (v, omega).
    const std::optional<double> last_s =
        last_valid_command ? std::optional<double>(Seconds(*last_valid_command - start))
                           : std::nullopt;
    const bool stale = stt::CommandStale(last_s, Seconds(now - start), robot.watchdog_time);
    if (stale) {
      if (!braking && last_valid_command) {
        ++n.watchdog_brakes;
        log.warn("no valid command for {:.3f} s: braking to a stop", robot.watchdog_time);
        if (last_odom) announce(RunControlKind::kFault, last_odom->t, "command watchdog: braking");
      }
      ++n.watchdog_cycles;
      if (!braking && last_valid_command && last_odom) {
        brake_active = true;
        brake_began_s = Seconds(*last_valid_command - start);
        brake_began_at = point.position;
        brake_speed = std::abs(last_odom->twist.v);
        brake_turn = std::abs(last_odom->twist.omega);
      }
      if (brake_active && last_odom && std::abs(last_odom->twist.v) < 1e-3 &&
          std::abs(last_odom->twist.omega) < 1e-2) {
        // Measured from odometry: how long and how far since the last valid command. The brake
        // takes max(v / a_max, |omega| / alpha_max); the point travels at most the axle's
        // braking distance plus L omega^2 / (2 alpha_max) of its turn about the axle.
        const double brake_time =
            std::max(brake_speed / robot.limits.a_max, brake_turn / robot.limits.alpha_max);
        const double brake_distance =
            stt::BrakingDistance(brake_speed, robot.limits) +
            robot.offset * brake_turn * brake_turn / (2.0 * robot.limits.alpha_max);
        log.warn(
            "watchdog: robot stopped {:.3f} s after the last valid command, {:.4f} m from where "
            "the brake began (limits: watchdog {:.3f} s + brake {:.3f} s; braking distance "
            "{:.4f} m)",
            Seconds(now - start) - brake_began_s, (point.position - brake_began_at).norm(),
            robot.watchdog_time, brake_time, brake_distance);
        brake_active = false;
      }
      twist = stt::BrakeTwist(twist, dt, robot.limits);
      // Resume from the point's measured velocity (no wind-up of u during the brake).
      if (last_odom) u = point.velocity;
    } else {
      if (braking) log.info("valid commands: driving");
      u = stt::IntegrateVirtualMass(u, tau, robot.virtual_mass, dt, max_point_speed);
      const double theta = last_odom ? last_odom->pose.theta : 0.0;
      twist = stt::LimitTwist(stt::TwistForPointVelocity(u, theta, robot.offset), twist, dt,
                              robot.limits);
    }
    braking = stale;

    // Write: cmd_vel.
    geometry_msgs::msg::Twist m = ToMsg(twist);
    if (!cmd_vel.write(m)) log.warn("cmd_vel not written");

    report.state = stale ? HealthState::kDegraded : HealthState::kRunning;
    report.dropped = drops.total();
    report.stale = n.watchdog_cycles;
    report.deadline_missed = odom.deadline_missed() + commands.deadline_missed();
    report.input_age = last_valid_command ? Seconds(now - *last_valid_command) : 1e300;
    report.detail = "odom rejected " + std::to_string(n.odom_rejected) + ", commands rejected " +
                    std::to_string(n.commands_rejected) + ", foreign commands " +
                    std::to_string(n.foreign_commands) + ", watchdog brakes " +
                    std::to_string(n.watchdog_brakes) + ", tracking exceedances " +
                    std::to_string(n.tracking_exceedances);
    health.update(report, stamp, seq);

    if (settled && last_odom && last_odom->t - settled_since_t >= scenario.sim.settle_time) {
      n.reached = true;
      log.info("run finished: in the target for sim.settle_time {} s", scenario.sim.settle_time);
      announce(RunControlKind::kFinished, last_odom->t, "reached");
      break;
    }
    if (started && last_odom && last_odom->t - first_t >= scenario.sim.duration) {
      // As stt-sim and the simulator judge it: reached when the point ends inside the target.
      n.reached =
          (point.position - scenario.target_set.center).norm() <= scenario.target_set.radius;
      log.info("run finished: sim.duration {} s after the first odometry", scenario.sim.duration);
      announce(RunControlKind::kFinished, last_odom->t, "duration reached");
      break;
    }
  }
  // Stop the robot within its limits before leaving.
  for (int i = 0; i < 100000 && (twist.v != 0.0 || twist.omega != 0.0); ++i) {
    twist = stt::BrakeTwist(twist, dt, robot.limits);
    geometry_msgs::msg::Twist m = ToMsg(twist);
    static_cast<void>(cmd_vel.write(m));
    std::this_thread::sleep_for(period);
  }
  static_cast<void>(run_control.wait_for_acknowledgments(2.0));
  report.state = HealthState::kStopping;
  health.update(report, stamp, seq, true);
  log.info(
      "{}; max tracking error {:.4f} m/s; reached {}, tube exits {} of {} checked samples "
      "(max e1 {:.3f})",
      report.detail, n.max_tracking_error, n.reached, n.tube_exits, n.tubes_checked, n.max_e1);
  // The one verdict (stt/run.hpp JudgeRun) on what the bridge measures: reached, the control
  // point's tube exits, the controller's |tau|/tau_max; no collision test here (the robot's).
  stt::RunSummary verdict;
  verdict.reached = n.reached;
  verdict.tube_exits = static_cast<std::int64_t>(n.tube_exits);
  verdict.max_tau_ratio = n.max_tau_ratio;
  stt::JudgeRun(verdict, "");
  if (!o.out.empty()) {
    nlohmann::ordered_json j;
    j["reached"] = n.reached;
    j["tube_exits"] = n.tube_exits;
    j["tubes_checked"] = n.tubes_checked;
    j["max_e1"] = n.max_e1;
    j["max_tau_ratio"] = n.max_tau_ratio;  // NaN is written as null
    j["tracking_exceedances"] = n.tracking_exceedances;
    j["max_tracking_error"] = n.max_tracking_error;
    j["watchdog_brakes"] = n.watchdog_brakes;
    j["odom_rejected"] = n.odom_rejected;
    j["commands_rejected"] = n.commands_rejected;
    j["foreign_commands"] = n.foreign_commands;
    j["outcome"] = stt::ToString(verdict.outcome);
    j["unmet"] = verdict.unmet;
    std::ofstream(o.out + "/stt-diffdrive-bridge.json") << j.dump(2) << "\n";
  }
  if (StopRequested()) return code;
  return stt::ExitCode(verdict.outcome);
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<BridgeOptions>(
      argc, argv, kDiffDriveBridgeNode,
      "Differential-drive bridge of the STT stack: rt/stt/command -> rt/cmd_vel, rt/odom -> "
      "rt/stt/plant_state (docs/BRIDGE.md)",
      ServiceEndpoints{{kPlantStateTopic, kRunControlTopic, kHealthTopic, kCmdVelTopic},
                       {kCommandTopic, kOdomTopic, kTubeTopic}},
      [](CLI::App& app, BridgeOptions& o) {
        app.add_option("--controller", o.controller,
                       "the only accepted writer of rt/stt/command (its header source_id)")
            ->capture_default_str();
      },
      Run);
}
