#include "stt/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace stt {
namespace {

constexpr double kPi = 3.14159265358979323846;

DiffDriveParameters Params() {
  DiffDriveParameters p;
  p.offset = 0.2;
  p.virtual_mass = 4.0;
  p.limits = DiffDriveLimits{0.5, 2.0, 1.0, 4.0};
  p.watchdog_time = 0.1;
  p.tracking_error_bound = 0.05;
  p.odom_jump = 0.05;
  return p;
}

Vec Vec2(double a, double b) {
  Vec v = Vec::Zero(2);
  v[0] = a;
  v[1] = b;
  return v;
}

TEST(DiffDrive, TheControlPointLiesOffsetAheadOfTheAxleAlongTheHeading) {
  const ControlPoint cp = ControlPointOf(UnicyclePose{1.0, 2.0, kPi / 2}, UnicycleTwist{}, 0.2);
  EXPECT_NEAR(cp.position[0], 1.0, 1e-12);
  EXPECT_NEAR(cp.position[1], 2.2, 1e-12);
  EXPECT_NEAR(cp.velocity.norm(), 0.0, 1e-12);
}

TEST(DiffDrive, TurningInPlaceMovesThePointSidewaysAtOffsetTimesOmega) {
  const ControlPoint cp = ControlPointOf(UnicyclePose{0, 0, 0}, UnicycleTwist{0.0, 1.5}, 0.2);
  EXPECT_NEAR(cp.velocity[0], 0.0, 1e-12);
  EXPECT_NEAR(cp.velocity[1], 0.3, 1e-12);
}

TEST(DiffDrive, TheTwistForAPointVelocityReproducesItForEveryHeading) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> any(-3.0, 3.0), heading(-kPi, kPi);
  for (int i = 0; i < 1000; ++i) {
    const Vec u = Vec2(any(rng), any(rng));
    const double theta = heading(rng);
    const UnicycleTwist tw = TwistForPointVelocity(u, theta, 0.2);
    const ControlPoint cp = ControlPointOf(UnicyclePose{0, 0, theta}, tw, 0.2);
    EXPECT_NEAR((cp.velocity - u).norm(), 0.0, 1e-12);
  }
}

TEST(DiffDrive, PointVelocitiesWithinTheMaxPointSpeedMapIntoTheSpeedLimits) {
  const DiffDriveParameters p = Params();
  const double s_max = MaxPointSpeed(p.limits, p.offset);
  EXPECT_DOUBLE_EQ(s_max, 0.4);  // min(0.5, 0.2 * 2.0)
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(-kPi, kPi), frac(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double a = angle(rng);
    const Vec u = Vec2(std::cos(a), std::sin(a)) * (s_max * frac(rng));
    const UnicycleTwist tw = TwistForPointVelocity(u, angle(rng), p.offset);
    EXPECT_LE(std::abs(tw.v), p.limits.v_max * (1 + 1e-12));
    EXPECT_LE(std::abs(tw.omega), p.limits.omega_max * (1 + 1e-12));
  }
}

TEST(DiffDrive, TheVirtualMassIntegratesTauOverMassAndNeverExceedsTheMaxSpeed) {
  const Vec u = IntegrateVirtualMass(Vec2(0.1, 0.0), Vec2(4.0, -8.0), 4.0, 0.01, 1.0);
  EXPECT_NEAR(u[0], 0.11, 1e-12);
  EXPECT_NEAR(u[1], -0.02, 1e-12);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  Vec w = Vec2(0, 0);
  for (int i = 0; i < 1000; ++i) {
    w = IntegrateVirtualMass(w, Vec2(any(rng), any(rng)), 4.0, 0.01, 0.4);
    EXPECT_LE(w.norm(), 0.4 * (1 + 1e-12));
  }
}

// Property: from a twist within the limits, any desired twist (random, huge, of any sign) gives
// one within the speed limits and within the acceleration limits over dt.
TEST(DiffDrive, LimitedTwistsStayWithinSpeedAndAccelerationLimitsForRandomInputs) {
  const DiffDriveLimits lim = Params().limits;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> any(-50.0, 50.0), step(1e-4, 0.1);
  UnicycleTwist prev;
  for (int i = 0; i < 10000; ++i) {
    const double dt = step(rng);
    const UnicycleTwist out = LimitTwist(UnicycleTwist{any(rng), any(rng)}, prev, dt, lim);
    ASSERT_LE(std::abs(out.v), lim.v_max);
    ASSERT_LE(std::abs(out.omega), lim.omega_max);
    ASSERT_LE(std::abs(out.v - prev.v), lim.a_max * dt * (1 + 1e-12) + 1e-15);
    ASSERT_LE(std::abs(out.omega - prev.omega), lim.alpha_max * dt * (1 + 1e-12) + 1e-15);
    prev = out;
  }
}

TEST(DiffDrive, AReachableTwistIsPassedUnchanged) {
  const DiffDriveLimits lim = Params().limits;
  const UnicycleTwist out =
      LimitTwist(UnicycleTwist{0.3, 1.0}, UnicycleTwist{0.295, 1.0}, 0.01, lim);
  EXPECT_DOUBLE_EQ(out.v, 0.3);
  EXPECT_DOUBLE_EQ(out.omega, 1.0);
}

TEST(DiffDrive, TheWatchdogIsStaleWithoutACommandOrWhenTheNewestIsTooOld) {
  EXPECT_TRUE(CommandStale(std::nullopt, 5.0, 0.1));
  EXPECT_FALSE(CommandStale(4.95, 5.0, 0.1));
  EXPECT_TRUE(CommandStale(4.85, 5.0, 0.1));
}

TEST(DiffDrive, TheBrakeStopsFromFullSpeedWithinTheBrakingDistanceAtTheLimits) {
  const DiffDriveLimits lim = Params().limits;
  UnicycleTwist tw{lim.v_max, -lim.omega_max};
  const double dt = 0.001;
  double travelled = 0.0, t = 0.0;
  while (tw.v != 0.0 || tw.omega != 0.0) {
    const UnicycleTwist next = BrakeTwist(tw, dt, lim);
    ASSERT_LE(std::abs(next.v - tw.v), lim.a_max * dt * (1 + 1e-12));
    ASSERT_LE(std::abs(next.omega - tw.omega), lim.alpha_max * dt * (1 + 1e-12));
    ASSERT_LE(std::abs(next.v), std::abs(tw.v));
    travelled += 0.5 * (tw.v + next.v) * dt;
    tw = next;
    t += dt;
    ASSERT_LT(t, 10.0);
  }
  EXPECT_NEAR(t, lim.v_max / lim.a_max, 2 * dt);
  EXPECT_LE(travelled, BrakingDistance(lim.v_max, lim) + 1e-9);
  EXPECT_NEAR(BrakingDistance(0.5, lim), 0.125, 1e-12);
}

TEST(DiffDrive, OdometryGoingBackInTimeOrJumpingIsRejected) {
  const DiffDriveParameters p = Params();
  const OdometrySample first{10.0, UnicyclePose{0, 0, 0}, UnicycleTwist{}};
  EXPECT_EQ(CheckOdometry(first, std::nullopt, p), OdometryCheck::kOk);
  OdometrySample next = first;
  next.t = 10.1;
  next.pose.x = 0.09;  // within v_max * 0.1 + odom_jump = 0.1
  EXPECT_EQ(CheckOdometry(next, first, p), OdometryCheck::kOk);
  next.pose.x = 0.2;
  EXPECT_EQ(CheckOdometry(next, first, p), OdometryCheck::kJump);
  next.pose.x = 0.0;
  next.t = 10.0;
  EXPECT_EQ(CheckOdometry(next, first, p), OdometryCheck::kNotAfterPrevious);
  next.t = 9.0;
  EXPECT_EQ(CheckOdometry(next, first, p), OdometryCheck::kNotAfterPrevious);
  next.t = 11.0;
  next.twist.v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckOdometry(next, first, p), OdometryCheck::kNonFinite);
}

TEST(DiffDrive, ParametersOutsideTheirRangeAreRefusedNamingTheKey) {
  DiffDriveParameters p = Params();
  EXPECT_NO_THROW(ValidateDiffDriveParameters(p));
  p.offset = 0.0;
  try {
    ValidateDiffDriveParameters(p);
    FAIL() << "offset 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bridge.offset"), std::string::npos);
  }
}

}  // namespace
}  // namespace stt
