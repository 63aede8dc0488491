#include "stt/plant/diff_drive_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stt::plant {
namespace {

struct PoseAndTwist {
  UnicyclePose pose;
  UnicycleTwist twist;
};

// Where a default robot starting at rest at `start` is after `command` held for `seconds`.
PoseAndTwist After(UnicyclePose start, UnicycleTwist command, double seconds) {
  DiffDriveRobot robot(DiffDriveRobotParameters{}, start);
  robot.step(command, seconds);
  return {robot.pose(), robot.twist()};
}

TEST(DiffDriveRobot, DrivesForwardAtTheCommandedSpeed) {
  const PoseAndTwist end = After(UnicyclePose{1.0, 2.0, 0.0}, UnicycleTwist{0.3, 0.0}, 2.0);
  EXPECT_NEAR(end.twist.v, 0.3, 0.02);
  EXPECT_NEAR(end.twist.omega, 0.0, 0.02);
  EXPECT_GT(end.pose.x, 1.3);
  EXPECT_NEAR(end.pose.y, 2.0, 0.02);
  EXPECT_NEAR(end.pose.theta, 0.0, 0.02);
}

TEST(DiffDriveRobot, TurnsInPlaceAtTheCommandedYawRate) {
  const PoseAndTwist end = After(UnicyclePose{0.0, 0.0, 0.5}, UnicycleTwist{0.0, 1.0}, 1.0);
  EXPECT_NEAR(end.twist.omega, 1.0, 0.05);
  EXPECT_NEAR(end.pose.x, 0.0, 0.02);
  EXPECT_GT(end.pose.theta, 1.2);
}

TEST(DiffDriveRobot, StopsWhenCommandedZero) {
  DiffDriveRobot robot(DiffDriveRobotParameters{}, UnicyclePose{});
  robot.step(UnicycleTwist{0.4, 0.5}, 1.0);
  robot.step(UnicycleTwist{}, 1.0);
  EXPECT_NEAR(robot.twist().v, 0.0, 0.01);
  EXPECT_NEAR(robot.twist().omega, 0.0, 0.02);
}

TEST(DiffDriveRobot, ItsChassisTouchesABallOnlyWhenItOverlaps) {
  DiffDriveRobot robot(DiffDriveRobotParameters{}, UnicyclePose{});
  Vec c = Vec::Zero(2);
  c[0] = 0.25;  // the chassis front is at x = 0.13: radius 0.15 reaches 0.10, 0.1 only 0.15
  EXPECT_TRUE(robot.chassis_touches({Ball{c, 0.15}}));
  EXPECT_FALSE(robot.chassis_touches({Ball{c, 0.1}}));
}

}  // namespace
}  // namespace stt::plant
