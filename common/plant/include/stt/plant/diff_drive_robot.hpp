// A differential-drive robot simulated with Bullet (double precision): a box chassis on a
// frictionless caster ball, two driven wheels with friction on a ground plane, each turned by a
// velocity controller (hinge motor) whose torque and acceleration are limited, like a real base's
// motor drivers. The interface is a base driver's: wheel targets from a commanded (v, omega), the
// pose and body twist out (ground-truth odometry), and Bullet's contact test of the chassis
// against balls. No Bullet type in this header (pimpl).
#pragma once

#include <memory>
#include <vector>

#include "stt/diff_drive.hpp"
#include "stt/types.hpp"

namespace stt::plant {

struct DiffDriveRobotParameters {
  double wheel_radius = 0.05;     // m
  double track_width = 0.24;      // m, distance between the wheels' contact points
  double chassis_mass = 4.0;      // kg
  double wheel_mass = 0.3;        // kg, each
  double chassis_length = 0.26;   // m (x, forward)
  double chassis_width = 0.18;    // m (y), between the wheels
  double chassis_height = 0.06;   // m
  double wheel_friction = 1.0;    // 1, Coulomb coefficient on the ground
  double wheel_torque_max = 2.0;  // N m, each wheel motor
  double wheel_accel_max = 40.0;  // rad/s^2, each wheel's velocity target ramp
  double physics_dt = 0.001;      // s, Bullet's step
};

class DiffDriveRobot {
 public:
  // Starts at rest at `pose` on the ground.
  DiffDriveRobot(const DiffDriveRobotParameters& p, const UnicyclePose& pose);
  ~DiffDriveRobot();
  DiffDriveRobot(const DiffDriveRobot&) = delete;
  DiffDriveRobot& operator=(const DiffDriveRobot&) = delete;

  // Advances by `duration_s` (whole physics steps) with wheel-rate targets for (v, omega).
  void step(const UnicycleTwist& command, double duration_s);
  UnicyclePose pose() const;
  UnicycleTwist twist() const;  // body frame
  // The chassis (box) touches one of the balls (2-D centres at the chassis height).
  bool chassis_touches(const std::vector<Ball>& balls) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stt::plant
