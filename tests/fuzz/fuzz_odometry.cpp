// Fuzz target: bytes of rt/odom (nav_msgs/Odometry, the robot's side of stt-diffdrive-bridge,
// docs/BRIDGE.md) -> OdometryFromMsg -> stt::CheckOdometry against no previous sample and against
// an accepted one, as the bridge judges each sample -> the control point the bridge publishes as
// the plant state. An accepted sample must yield a finite pose, twist and control point; a
// rejected one never reaches the stack (the bridge counts it).
#include <optional>

#include "message_harness.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace {

// The robot of the shipped diff-drive scenario (its bridge section: limits, control point offset,
// odometry jump bound).
const stt::DiffDriveParameters& Robot() {
  static const stt::Scenario scenario =
      stt::LoadScenario(STT_SOURCE_DIR "/deploy/scenarios/mobile_robot_2d_diffdrive.yaml");
  if (!scenario.bridge) stt::fuzz::Finding("fuzz_odometry", "the scenario has no bridge section");
  return scenario.bridge->robot;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stt::fuzz;
  static const char* const kTarget = "fuzz_odometry";
  nav_msgs::msg::Odometry m;
  if (!Deserialize<nav_msgs::msg::OdometryPubSubType>(data, size, m)) return 0;
  const stt::DiffDriveParameters& robot = Robot();
  const stt::OdometrySample sample = stt::dds::OdometryFromMsg(m);
  const stt::OdometrySample previous{sample.t - 0.01, sample.pose, {0.0, 0.0}};
  for (const std::optional<stt::OdometrySample>& prev :
       {std::optional<stt::OdometrySample>(), std::optional<stt::OdometrySample>(previous)}) {
    if (stt::CheckOdometry(sample, prev, robot) != stt::OdometryCheck::kOk) continue;
    Expect(std::isfinite(sample.t) && std::isfinite(sample.pose.x) &&
               std::isfinite(sample.pose.y) && std::isfinite(sample.pose.theta) &&
               std::isfinite(sample.twist.v) && std::isfinite(sample.twist.omega),
           kTarget, "accepted an odometry sample with a non-finite field");
    Expect(!prev || sample.t > prev->t, kTarget, "accepted a sample not after the previous one");
    const stt::ControlPoint point = stt::ControlPointOf(sample.pose, sample.twist, robot.offset);
    Expect(FiniteOfLength(point.position, 2) && FiniteOfLength(point.velocity, 2), kTarget,
           "an accepted sample gave a non-finite control point");
  }
  return 0;
}
