// A differential-drive (unicycle) robot seen as the 2-D point mass of the case study: the
// virtual control point a distance L ahead of the axle (the classic output-feedback
// linearization of the unicycle), the virtual mass that turns the controller's force into a
// point velocity, the robot's speed and acceleration limits, the command watchdog's brake, and
// the checks a bridge applies to commands and odometry (docs/BRIDGE.md). Plain math on Eigen:
// no middleware, no clock, no I/O.
#pragma once

#include <optional>

#include "stt/types.hpp"

namespace stt {

// The robot's limits on its body-frame twist (v forward, omega yaw rate).
struct DiffDriveLimits {
  double v_max = 0.0;      // m/s, |v| <= v_max
  double omega_max = 0.0;  // rad/s, |omega| <= omega_max
  double a_max = 0.0;      // m/s^2, |dv/dt| <= a_max
  double alpha_max = 0.0;  // rad/s^2, |domega/dt| <= alpha_max
};

struct DiffDriveParameters {
  double offset = 0.0;                // m, L > 0: control point ahead of the axle midpoint
  double virtual_mass = 0.0;          // kg, m > 0: the point mass the stack controls
  DiffDriveLimits limits;             // the robot's
  double watchdog_time = 0.0;         // s, no fresh command this long: brake
  double tracking_error_bound = 0.0;  // m/s, bound on |dp/dt - u| the scenario's d_max covers
  double odom_jump = 0.0;  // m, an odometry position change beyond v_max dt + this is a jump
};
// Throws std::invalid_argument naming the scenario key (bridge.*), the value and the range.
void ValidateDiffDriveParameters(const DiffDriveParameters& p);

struct UnicyclePose {
  double x = 0.0, y = 0.0;  // m, axle midpoint in the world frame
  double theta = 0.0;       // rad, heading
};
struct UnicycleTwist {
  double v = 0.0;      // m/s, forward speed (body frame)
  double omega = 0.0;  // rad/s, yaw rate
};

// The control point p = (x + L cos theta, y + L sin theta) and its velocity
// dp/dt = [cos -L sin; sin L cos] [v; omega], both in the world frame (2-vectors).
struct ControlPoint {
  Vec position;
  Vec velocity;
};
ControlPoint ControlPointOf(const UnicyclePose& pose, const UnicycleTwist& twist, double offset);

// The exact inverse of that velocity map: the twist whose control point moves with u (world
// frame): v = e1 . u, omega = e2 . u / L with e1 = (cos, sin), e2 = (-sin, cos).
UnicycleTwist TwistForPointVelocity(const Vec& u, double theta, double offset);

// The largest point speed every heading allows within the speed limits: |u| <= this gives
// |v| <= v_max and |omega| <= omega_max (min(v_max, L omega_max)).
double MaxPointSpeed(const DiffDriveLimits& limits, double offset);

// The virtual mass: u + tau / m * dt, its norm clamped to `max_speed` (no wind-up beyond what
// the robot can follow).
Vec IntegrateVirtualMass(const Vec& u, const Vec& tau, double mass, double dt, double max_speed);

// `desired` within the limits: each component first moved at most a_max dt (alpha_max dt) from
// `previous`, then clamped to the speed limits. When `previous` is within the speed limits the
// result is within both the speed and the acceleration limits.
UnicycleTwist LimitTwist(const UnicycleTwist& desired, const UnicycleTwist& previous, double dt,
                         const DiffDriveLimits& limits);

// The watchdog: stale when no command ever came or the newest is older than watchdog_time
// (times in s on one clock).
bool CommandStale(std::optional<double> last_command_s, double now_s, double watchdog_time_s);
// One step of the brake: (v, omega) towards zero at the acceleration limits.
UnicycleTwist BrakeTwist(const UnicycleTwist& previous, double dt, const DiffDriveLimits& limits);
// m: the distance the brake needs from forward speed v (v^2 / (2 a_max)).
double BrakingDistance(double v, const DiffDriveLimits& limits);

struct OdometrySample {
  double t = 0.0;  // s, robot clock
  UnicyclePose pose;
  UnicycleTwist twist;
};
enum class OdometryCheck { kOk, kNonFinite, kNotAfterPrevious, kJump };
// A sample against the previous accepted one (none: only finiteness): its time must increase,
// its position change stay within v_max (t - t_prev) + odom_jump.
OdometryCheck CheckOdometry(const OdometrySample& sample,
                            const std::optional<OdometrySample>& previous,
                            const DiffDriveParameters& p);
const char* ToString(OdometryCheck c);

}  // namespace stt
