// stt-diffdrive-sim: the robot behind stt-diffdrive-bridge, as a real base driver would be: a
// Bullet differential-drive robot (stt/plant/diff_drive_robot.hpp) that takes
// geometry_msgs/Twist on rt/cmd_vel and publishes nav_msgs/Odometry on rt/odom at its own rate
// (--odom-rate), on its own clock (epoch --clock-epoch, to show the stack needs none). Like a
// base driver it stops the wheels when cmd_vel stops for --cmd-timeout. It knows the scenario's
// true obstacles (the world is a deterministic function of the scenario and the run's time) only
// to test the chassis against them with Bullet; every contact is logged and counted in
// <out>/stt-diffdrive-sim.json. Realtime only; runs until stopped.
// Tests: --odom-faults P injects, in every period of P s of robot time, an odometry dropout of
// 100 ms (from P/4), one sample stamped 0.3 s in the past (at P/2) and one sample with the pose
// shifted by 0.5 m (at 3P/4), counted in the JSON; the bridge must ride through the dropout and
// reject the other two (docs/BRIDGE.md, "What a plant must do", item 4).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/plant/diff_drive_robot.hpp"
#include "stt/world.hpp"

namespace {

using namespace stt::dds;
using Clock = std::chrono::steady_clock;

struct SimOptions {
  double odom_rate_hz = 50.0;
  double clock_epoch_s = 1000.0;
  double cmd_timeout_s = 0.5;
  double contact_period_s = 0.01;
  double odom_faults_period_s = 0.0;  // 0: no injected odometry faults
};

// The odometry fault injected at robot time t_run (s) for --odom-faults.
enum class OdomFault { kNone, kDropout, kBackInTime, kJump };
OdomFault InjectedFault(double t_run, double period_s, double odom_period_s) {
  if (period_s <= 0.0 || t_run < period_s) return OdomFault::kNone;  // a clean first period
  const double phase = std::fmod(t_run, period_s);
  constexpr double kDropout = 0.1;  // s
  if (phase >= period_s / 4 && phase < period_s / 4 + kDropout) return OdomFault::kDropout;
  // One odometry sample each: the first at or after the phase.
  if (phase >= period_s / 2 && phase < period_s / 2 + odom_period_s) return OdomFault::kBackInTime;
  if (phase >= 3 * period_s / 4 && phase < 3 * period_s / 4 + odom_period_s)
    return OdomFault::kJump;
  return OdomFault::kNone;
}

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const SimOptions& opt,
        spdlog::logger& log) {
  if (!scenario.bridge || scenario.dimension != 2) {
    log.error("scenario '{}' has no bridge section (the control point offset)", scenario.name);
    return kExitConfig;
  }
  const double offset = scenario.bridge->robot.offset;
  const stt::Vec p0 = scenario.plant.x0;
  const stt::Vec to_target = scenario.target_set.center - p0;
  const double heading = std::atan2(to_target[1], to_target[0]);
  const stt::UnicyclePose start_pose{p0[0] - offset * std::cos(heading),
                                     p0[1] - offset * std::sin(heading), heading};
  stt::plant::DiffDriveRobotParameters robot_params;
  stt::plant::DiffDriveRobot robot(robot_params, start_pose);
  const std::vector<stt::Obstacle> initial = stt::InitialObstacles(scenario);

  using TwistReader = Reader<geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType>;
  // The default partition, as a ROS 2 base driver (ROS 2 uses no partitions): the bridge must
  // reach the robot there whatever the run's --partition.
  Participant participant(kDiffDriveSimNode, o.domain, "");
  TwistReader cmd_vel(participant, kCmdVelTopic,
                      QosProfileName(kCmdVelTopic, true, Endpoint::kReader),
                      TwistReader::Mode::kMailbox);
  Writer<nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType> odom(
      participant, kOdomTopic, QosProfileName(kOdomTopic, true, Endpoint::kWriter));
  HealthPublisher health(participant, kDiffDriveSimNode, o.health_period);
  HealthReport report;
  if (const std::string unmatched =
          WaitForMatches({{&cmd_vel, 1}, {&odom, 1}}, o.match_timeout, StopFlag());
      !unmatched.empty()) {
    log.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kDiffDriveSimNode, o.out, "matched");

  const double dt = robot_params.physics_dt;
  const auto odom_every = std::max<long>(1, std::lround(1.0 / (opt.odom_rate_hz * dt)));
  const auto contact_every = std::max<long>(1, std::lround(opt.contact_period_s / dt));
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const auto start = Clock::now();
  std::uint64_t contacts = 0, commands = 0, timeouts = 0;
  std::uint64_t dropouts = 0, back_in_time = 0, jumps = 0;  // injected (--odom-faults)
  OdomFault previous_fault = OdomFault::kNone;
  bool in_contact = false, timed_out = true;
  double min_clearance = 1e300;
  for (long k = 0; !StopRequested(); ++k) {
    std::this_thread::sleep_until(start + k * period);
    const double t_run = static_cast<double>(k) * dt;
    stt::UnicycleTwist command;
    const auto* latest = cmd_vel.latest();
    if (latest && Seconds(Clock::now() - latest->arrival) <= opt.cmd_timeout_s) {
      command = TwistFromMsg(latest->msg);
      if (!std::isfinite(command.v) || !std::isfinite(command.omega)) command = {};
      if (latest->count != commands) commands = latest->count;
      timed_out = false;
    } else if (!timed_out) {
      timed_out = true;
      ++timeouts;
      log.warn("no cmd_vel for {:.3f} s: wheels stopped", opt.cmd_timeout_s);
    }
    robot.step(command, dt);
    if (k % odom_every == 0) {
      const OdomFault fault =
          InjectedFault(t_run, opt.odom_faults_period_s, static_cast<double>(odom_every) * dt);
      double stamp_s = opt.clock_epoch_s + t_run;
      stt::UnicyclePose pose = robot.pose();
      if (fault == OdomFault::kDropout && previous_fault != OdomFault::kDropout) ++dropouts;
      if (fault == OdomFault::kBackInTime) {
        stamp_s -= 0.3;
        ++back_in_time;
      }
      if (fault == OdomFault::kJump) {
        pose.x += 0.5;
        ++jumps;
      }
      previous_fault = fault;
      if (fault != OdomFault::kDropout) {
        nav_msgs::msg::Odometry m = ToMsg(stt::OdometrySample{stamp_s, pose, robot.twist()});
        if (!odom.write(m)) log.warn("odometry not written");
        ++report.processed;
      }
    }
    if (k % contact_every == 0) {
      std::vector<stt::Ball> balls;
      for (const stt::Obstacle& ob : stt::TrueObstaclesAt(initial, t_run)) {
        balls.push_back(stt::Ball{ob.center, ob.radius});
      }
      const stt::UnicyclePose pose = robot.pose();
      stt::Vec axle = stt::Vec::Zero(2);
      axle[0] = pose.x;
      axle[1] = pose.y;
      min_clearance =
          std::min(min_clearance, stt::Clearance(axle, stt::TrueObstaclesAt(initial, t_run)));
      const bool touching = robot.chassis_touches(balls);
      if (touching && !in_contact) {
        ++contacts;
        log.warn("chassis in contact with an obstacle at t = {:.3f} s (Bullet)", t_run);
      }
      in_contact = touching;
    }
    report.state = timed_out ? HealthState::kDegraded : HealthState::kRunning;
    report.detail = "contacts " + std::to_string(contacts);
    health.update(report, 0, k);
  }
  if (!o.out.empty()) {
    std::ofstream(o.out + "/stt-diffdrive-sim.json")
        << "{\"contacts\": " << contacts << ", \"cmd_vel_timeouts\": " << timeouts
        << ", \"min_axle_clearance\": " << min_clearance
        << ", \"injected_odom_dropouts\": " << dropouts
        << ", \"injected_odom_back_in_time\": " << back_in_time
        << ", \"injected_odom_jumps\": " << jumps << "}\n";
  }
  log.info("stopped: {} chassis contacts, {} cmd_vel timeouts", contacts, timeouts);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<SimOptions>(
      argc, argv, kDiffDriveSimNode,
      "Bullet differential-drive robot: rt/cmd_vel in, rt/odom out (a base driver stand-in)",
      ServiceEndpoints{{kOdomTopic, kHealthTopic}, {kCmdVelTopic}},
      [](CLI::App& app, SimOptions& o) {
        app.add_option("--odom-rate", o.odom_rate_hz, "Hz of rt/odom")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--clock-epoch", o.clock_epoch_s, "s, the robot clock at the start")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
        app.add_option("--cmd-timeout", o.cmd_timeout_s, "s without cmd_vel before the wheels stop")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--odom-faults", o.odom_faults_period_s,
                       "tests: s between injected odometry faults (a 100 ms dropout, a sample "
                       "back in time, a jump); 0 = none")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
      },
      Run);
}
