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
// the point is then inside the target, as stt-sim judges it); the counts go
// to <out>/stt-diffdrive-bridge.json. Exit 0 when reached without a tube exit, 3 otherwise.
// The bridge itself is bridge.hpp's DiffDriveBridge; this is its command line.
#include <stdexcept>

#include "bridge.hpp"
#include "stt/dds/topics.hpp"

namespace {

using namespace stt::dds;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const BridgeOptions& opt,
        spdlog::logger& log) {
  if (!scenario.bridge) {
    log.error("scenario '{}' has no bridge section (docs/SCENARIO.md: bridge.*)", scenario.name);
    return kExitConfig;
  }
  try {
    stt::ValidateDiffDriveParameters(scenario.bridge->robot);
  } catch (const std::invalid_argument& e) {
    log.error("{}", e.what());
    return kExitConfig;
  }
  return DiffDriveBridge(scenario, o, opt, log).run();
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
