#include "stt/diff_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stt/demand.hpp"

namespace stt {
namespace {

void RequirePositive(double value, const char* key) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(key) + ": " + std::to_string(value) +
                                " must be a finite number > 0");
  }
}

double Clamp(double value, double bound) { return std::clamp(value, -bound, bound); }

// `value` moved towards `target` by at most `step`.
double Toward(double value, double target, double step) {
  return value + std::clamp(target - value, -step, step);
}

}  // namespace

void ValidateDiffDriveParameters(const DiffDriveParameters& p) {
  RequirePositive(p.offset, "bridge.offset");
  RequirePositive(p.virtual_mass, "bridge.virtual_mass");
  RequirePositive(p.limits.v_max, "bridge.v_max");
  RequirePositive(p.limits.omega_max, "bridge.omega_max");
  RequirePositive(p.limits.a_max, "bridge.a_max");
  RequirePositive(p.limits.alpha_max, "bridge.alpha_max");
  RequirePositive(p.watchdog_time, "bridge.watchdog_time");
  RequirePositive(p.tracking_error_bound, "bridge.tracking_error_bound");
  RequirePositive(p.odom_jump, "bridge.odom_jump");
}

ControlPoint ControlPointOf(const UnicyclePose& pose, const UnicycleTwist& twist, double offset) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  ControlPoint out{Vec::Zero(2), Vec::Zero(2)};
  out.position[0] = pose.x + offset * c;
  out.position[1] = pose.y + offset * s;
  out.velocity[0] = c * twist.v - offset * s * twist.omega;
  out.velocity[1] = s * twist.v + offset * c * twist.omega;
  return out;
}

UnicycleTwist TwistForPointVelocity(const Vec& u, double theta, double offset) {
  STT_DEMAND(u.size() == 2 && offset > 0.0);
  const double c = std::cos(theta), s = std::sin(theta);
  return UnicycleTwist{c * u[0] + s * u[1], (-s * u[0] + c * u[1]) / offset};
}

double MaxPointSpeed(const DiffDriveLimits& limits, double offset) {
  return std::min(limits.v_max, offset * limits.omega_max);
}

Vec IntegrateVirtualMass(const Vec& u, const Vec& tau, double mass, double dt, double max_speed) {
  STT_DEMAND(u.size() == tau.size() && mass > 0.0 && dt >= 0.0 && max_speed >= 0.0);
  Vec next = u + tau * (dt / mass);
  const double speed = next.norm();
  if (speed > max_speed) next *= max_speed / speed;
  return next;
}

UnicycleTwist LimitTwist(const UnicycleTwist& desired, const UnicycleTwist& previous, double dt,
                         const DiffDriveLimits& limits) {
  STT_DEMAND(dt >= 0.0);
  return UnicycleTwist{
      Clamp(Toward(previous.v, desired.v, limits.a_max * dt), limits.v_max),
      Clamp(Toward(previous.omega, desired.omega, limits.alpha_max * dt), limits.omega_max)};
}

bool CommandStale(std::optional<double> last_command_s, double now_s, double watchdog_time_s) {
  return !last_command_s || now_s - *last_command_s > watchdog_time_s;
}

UnicycleTwist BrakeTwist(const UnicycleTwist& previous, double dt, const DiffDriveLimits& limits) {
  return LimitTwist(UnicycleTwist{}, previous, dt, limits);
}

double BrakingDistance(double v, const DiffDriveLimits& limits) {
  return v * v / (2.0 * limits.a_max);
}

OdometryCheck CheckOdometry(const OdometrySample& sample,
                            const std::optional<OdometrySample>& previous,
                            const DiffDriveParameters& p) {
  const double values[] = {sample.t,          sample.pose.x,  sample.pose.y,
                           sample.pose.theta, sample.twist.v, sample.twist.omega};
  for (double v : values) {
    if (!std::isfinite(v)) return OdometryCheck::kNonFinite;
  }
  if (!previous) return OdometryCheck::kOk;
  const double dt = sample.t - previous->t;
  if (!(dt > 0.0)) return OdometryCheck::kNotAfterPrevious;
  const double moved =
      std::hypot(sample.pose.x - previous->pose.x, sample.pose.y - previous->pose.y);
  if (moved > p.limits.v_max * dt + p.odom_jump) return OdometryCheck::kJump;
  return OdometryCheck::kOk;
}

const char* ToString(OdometryCheck c) {
  switch (c) {
    case OdometryCheck::kOk:
      return "ok";
    case OdometryCheck::kNonFinite:
      return "non-finite";
    case OdometryCheck::kNotAfterPrevious:
      return "time not after the previous sample";
    case OdometryCheck::kJump:
      return "position jump";
  }
  return "?";
}

}  // namespace stt
