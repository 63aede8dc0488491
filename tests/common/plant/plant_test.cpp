// The Bullet plants against analytic solutions.
//
// Bullet integrates semi-implicitly (v_{k+1} = v_k + a_k dt, x_{k+1} = x_k + v_{k+1} dt), so
// under constant acceleration velocities are exact and positions are ahead by a t dt / 2, a
// relative error of dt / t. Tolerances below are stated against that.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "../test_vec.hpp"
#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

using test::V;

constexpr double kG = 9.81;   // m/s^2
constexpr double kDt = 1e-3;  // s

PlantConfig Planar(double mass, double damping = 0.0) {
  PlantConfig c;
  c.model = PlantModel::kPlanarBody;
  c.mass = mass;
  c.damping = damping;
  c.x0 = V(0.0, 0.0);
  c.v0 = V(0.0, 0.0);
  return c;
}

PlantConfig Quadrotor(double mass) {
  PlantConfig c;
  c.model = PlantModel::kQuadrotor;
  c.mass = mass;
  c.x0 = V(1.0, 2.0, 3.0);
  c.v0 = V(0.0, 0.0, 0.0);
  return c;
}

PlantConfig Spacecraft(const Vec& q0, const Vec& q_dot0, double damping = 0.0) {
  PlantConfig c;
  c.model = PlantModel::kSpacecraft;
  c.inertia = V(1.5, 1.2, 1.0);  // kg m^2, the paper's J
  c.damping = damping;
  c.x0 = q0;
  c.v0 = q_dot0;
  return c;
}

void StepFor(Plant& plant, const Vec& tau, int steps) {
  for (int k = 0; k < steps; ++k) plant.step(tau, kDt);
}

std::string MessageOf(const PlantConfig& config, int dimension) {
  try {
    MakePlant(config, dimension);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<accepted>";
}

// ---------------------------------------------------------------------------------------------
// planar_body

TEST(PlanarBody, ConstantForceFromRestMovesAsHalfATSquared) {
  const double m = 4.0;  // kg
  auto plant = MakePlant(Planar(m), 2);
  const Vec force = V(2.0, -1.0);  // N
  const int steps = 2000;          // t = 2 s
  StepFor(*plant, force, steps);
  const PlantState s = plant->state();
  const double t = steps * kDt;
  ASSERT_NEAR(s.t, t, 1e-12);
  for (int i = 0; i < 2; ++i) {
    const double a = force(i) / m;
    // Relative tolerance 1e-3 > dt / t = 5e-4 (the semi-implicit Euler offset).
    EXPECT_NEAR(s.x(i), a * t * t / 2.0, 1e-3 * std::abs(a * t * t / 2.0));
    // The discrete solution itself, to rounding: x_N = a dt^2 N (N + 1) / 2.
    EXPECT_NEAR(s.x(i), a * kDt * kDt * steps * (steps + 1) / 2.0, 1e-10);
    EXPECT_NEAR(s.v(i), a * t, 1e-10);
  }
}

TEST(PlanarBody, ViscousDampingMatchesTheExactExponentialSolution) {
  const double m = 4.0, c = 0.8;  // kg, N s/m: time constant m / c = 5 s
  auto plant = MakePlant(Planar(m, c), 2);
  const Vec force = V(1.0, 0.5);
  const int steps = 10000;  // t = 10 s
  StepFor(*plant, force, steps);
  const PlantState s = plant->state();
  const double t = steps * kDt;
  const double decay = 1.0 - std::exp(-c * t / m);
  for (int i = 0; i < 2; ++i) {
    const double v = force(i) / c * decay;
    const double x = force(i) / c * (t - m / c * decay);
    // Explicit damping plus semi-implicit position: O(dt) errors, 1e-3 relative is ~10x margin.
    EXPECT_NEAR(s.v(i), v, 1e-3 * std::abs(v));
    EXPECT_NEAR(s.x(i), x, 1e-3 * std::abs(x));
  }
}

TEST(PlanarBody, CoastsAtItsInitialVelocityWithoutForce) {
  PlantConfig config = Planar(2.0);
  config.x0 = V(0.5, -0.3);
  config.v0 = V(0.2, 0.1);
  auto plant = MakePlant(config, 2);
  EXPECT_EQ(plant->state().x, config.x0);
  EXPECT_EQ(plant->state().v, config.v0);
  StepFor(*plant, V(0.0, 0.0), 3000);
  EXPECT_LT((plant->state().x - (config.x0 + 3.0 * config.v0)).norm(), 1e-12);
  EXPECT_LT((plant->state().v - config.v0).norm(), 1e-15);
}

TEST(PlanarBody, AddsTheSeededDisturbanceAsAForceAtTheStepStart) {
  PlantConfig config = Planar(4.0);
  config.disturbance.bound = V(0.1, 0.2);
  config.disturbance.seed = 7;
  auto plant = MakePlant(config, 2);
  const Disturbance d(config.disturbance.bound, 7);
  plant->step(V(0.0, 0.0), kDt);
  EXPECT_LT((plant->state().v - d(0.0) * kDt / 4.0).norm(), 1e-16);
  const Vec v1 = plant->state().v;
  plant->step(V(0.0, 0.0), kDt);
  EXPECT_LT((plant->state().v - v1 - d(kDt) * kDt / 4.0).norm(), 1e-16);
}

TEST(PlanarBody, CountsAndIgnoresNonFiniteOrWrongSizeCommands) {
  auto plant = MakePlant(Planar(1.0), 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  plant->step(V(nan, 1.0), kDt);
  plant->step(V(1.0, -inf), kDt);
  plant->step(V(1.0, 1.0, 1.0), kDt);  // wrong size
  EXPECT_EQ(plant->rejected_commands(), 3);
  EXPECT_EQ(plant->state().x, V(0.0, 0.0));  // no force acted
  EXPECT_EQ(plant->state().v, V(0.0, 0.0));
  EXPECT_TRUE(plant->state().x.allFinite());
  plant->step(V(1.0, 0.0), kDt);  // a good command still works afterwards
  EXPECT_EQ(plant->rejected_commands(), 3);
  EXPECT_NEAR(plant->state().v(0), kDt, 1e-15);
  EXPECT_NEAR(plant->state().t, 4 * kDt, 1e-15);
}

TEST(PlanarBody, IsInContactWhenOverlappingABallAndNotWhenClearlyApart) {
  PlantConfig config = Planar(1.0);
  config.x0 = V(1.0, 1.0);
  auto plant = MakePlant(config, 2);
  EXPECT_FALSE(plant->in_contact({}));
  EXPECT_TRUE(plant->in_contact({Ball{V(1.5, 1.0), 0.6}}));   // point inside the ball
  EXPECT_FALSE(plant->in_contact({Ball{V(1.5, 1.0), 0.4}}));  // 0.1 m gap
  // Near the surface: the robot is a sphere of radius 1e-3.
  EXPECT_TRUE(plant->in_contact({Ball{V(1.5, 1.0), 0.4995}}));   // overlap 5e-4
  EXPECT_FALSE(plant->in_contact({Ball{V(1.5, 1.0), 0.4985}}));  // gap 5e-4
  // Any one of several balls; the pool of Bullet objects is reused and resized.
  EXPECT_TRUE(plant->in_contact(
      {Ball{V(3.0, 3.0), 0.2}, Ball{V(-1.0, 1.0), 0.3}, Ball{V(1.0, 0.8), 0.25}}));
  EXPECT_FALSE(plant->in_contact({Ball{V(3.0, 3.0), 0.2}, Ball{V(-1.0, 1.0), 0.3}}));
  // Follows the body as it moves.
  StepFor(*plant, V(2.0, 0.0), 1000);  // x ~ 2 m
  EXPECT_TRUE(plant->in_contact({Ball{V(2.0, 1.0), 0.1}}));
  EXPECT_FALSE(plant->in_contact({Ball{V(1.0, 1.0), 0.5}}));
}

TEST(PlanarBody, RejectsMalformedBallsAndTimeSteps) {
  auto plant = MakePlant(Planar(1.0), 2);
  EXPECT_THROW(plant->in_contact({Ball{V(0.0, 0.0, 0.0), 0.5}}), std::invalid_argument);
  EXPECT_THROW(plant->in_contact({Ball{V(0.0, 0.0), -0.5}}), std::invalid_argument);
  EXPECT_THROW(plant->step(V(0.0, 0.0), 0.0), std::invalid_argument);
  EXPECT_THROW(plant->step(V(0.0, 0.0), std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_EQ(plant->state().t, 0.0);
}

// ---------------------------------------------------------------------------------------------
// quadrotor

TEST(Quadrotor, HoversInPlaceWhenTheThrustEqualsItsWeight) {
  const double m = 1.5;
  auto plant = MakePlant(Quadrotor(m), 3);
  StepFor(*plant, V(0.0, 0.0, m * kG), 5000);
  EXPECT_LT((plant->state().x - V(1.0, 2.0, 3.0)).norm(), 1e-12);
  EXPECT_LT(plant->state().v.norm(), 1e-12);
}

TEST(Quadrotor, FallsFreelyAsMinusGTSquaredOverTwoWithoutThrust) {
  auto plant = MakePlant(Quadrotor(1.5), 3);
  const int steps = 2000;  // t = 2 s
  StepFor(*plant, V(0.0, 0.0, 0.0), steps);
  const double t = steps * kDt;
  const PlantState s = plant->state();
  EXPECT_NEAR(s.x(2) - 3.0, -kG * t * t / 2.0, 1e-3 * kG * t * t / 2.0);  // rel. 1e-3 > dt/t
  EXPECT_NEAR(s.v(2), -kG * t, 1e-10);
  EXPECT_EQ(s.x(0), 1.0);
  EXPECT_EQ(s.x(1), 2.0);
}

TEST(Quadrotor, AppliesAWorldFrameForceOnTopOfGravity) {
  const double m = 2.0;
  auto plant = MakePlant(Quadrotor(m), 3);
  const Vec force = V(1.0, -2.0, m * kG + 4.0);  // net acceleration (0.5, -1, 2) m/s^2
  StepFor(*plant, force, 1000);
  EXPECT_LT((plant->state().v - V(0.5, -1.0, 2.0)).norm(), 1e-10);
}

// ---------------------------------------------------------------------------------------------
// spacecraft

Eigen::Vector3d BodyRate(const PlantState& s) {
  return EulerRateMatrix(s.x) * Eigen::Vector3d(s.v);
}

TEST(Spacecraft, StartsAtItsInitialEulerAnglesAndRates) {
  // x0 -> rotation -> Bullet (matrix, quaternion) -> Euler angles again.
  const Vec q0 = V(0.4, -2.5, 1.2);
  const Vec q_dot0 = V(0.1, -0.2, 0.05);
  auto plant = MakePlant(Spacecraft(q0, q_dot0), 3);
  EXPECT_LT((plant->state().x - q0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((plant->state().v - q_dot0).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Spacecraft, SpinsAtAConstantRateAboutEachPrincipalAxisWithoutTorque) {
  // Rates and durations keep psi (the z spin) away from the singularity at pi/2.
  const double rates[3] = {1.0, 1.0, 0.1};     // rad/s about body x, y, z
  const int steps[3] = {20000, 20000, 10000};  // 20 s, 20 s, 10 s
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    omega(axis) = rates[axis];
    // At q = 0, T = I, so q_dot0 = omega_body.
    auto plant = MakePlant(Spacecraft(V(0.0, 0.0, 0.0), Vec(omega)), 3);
    for (int k = 0; k < steps[axis]; ++k) {
      plant->step(V(0.0, 0.0, 0.0), kDt);
      ASSERT_LT((BodyRate(plant->state()) - omega).norm(), 1e-9) << "axis " << axis << " k " << k;
    }
    // The angle grows without 2 pi jumps: q(t) = omega t along this axis (body x -> phi,
    // y -> theta, z -> psi), 20 rad for x and y.
    const double t = steps[axis] * kDt;
    EXPECT_NEAR(plant->state().x(axis), rates[axis] * t, 1e-8) << "axis " << axis;
  }
}

TEST(Spacecraft, TumblingWithoutTorqueConservesAngularMomentumAndEnergy) {
  // Off-axis rates on J = diag(1.5, 1.2, 1.0), 20 s at dt = 1e-3 s. Quantities from the
  // reported q, q_dot: omega_body = T(q) q_dot, L_world = R(q) J omega_body.
  const Eigen::Vector3d j(1.5, 1.2, 1.0);
  const Eigen::Vector3d omega0(0.4, 0.6, 0.5);
  const Vec q0 = V(0.2, -0.3, 0.1);
  auto plant = MakePlant(Spacecraft(q0, Vec(InverseEulerRateMatrix(q0) * omega0)), 3);
  auto momentum = [&](const PlantState& s) {
    return Eigen::Vector3d(EulerRotation(s.x) * j.cwiseProduct(BodyRate(s)));
  };
  auto energy = [&](const PlantState& s) {
    const Eigen::Vector3d w = BodyRate(s);
    return 0.5 * w.dot(j.cwiseProduct(w));
  };
  const Eigen::Vector3d l0 = momentum(plant->state());
  const double e0 = energy(plant->state());
  double worst_vector = 0.0, worst_magnitude = 0.0, worst_energy = 0.0;
  double omega_change = 0.0;
  for (int k = 0; k < 20000; ++k) {
    plant->step(V(0.0, 0.0, 0.0), kDt);
    const PlantState s = plant->state();
    const Eigen::Vector3d l = momentum(s);
    worst_vector = std::max(worst_vector, (l - l0).norm() / l0.norm());
    worst_magnitude = std::max(worst_magnitude, std::abs(l.norm() / l0.norm() - 1.0));
    worst_energy = std::max(worst_energy, std::abs(energy(s) / e0 - 1.0));
    omega_change = std::max(omega_change, (BodyRate(s) - omega0).norm());
  }
  // Bullet's implicit gyroscopic step measured 1.7e-4 (L vector), 1.5e-4 (|L|), 3.1e-4 (E).
  EXPECT_LT(worst_vector, 5e-4);
  EXPECT_LT(worst_magnitude, 5e-4);
  EXPECT_LT(worst_energy, 1e-3);
  // The body really tumbles (the gyroscopic term is active): omega_body is far from constant.
  EXPECT_GT(omega_change, 0.1);
}

TEST(Spacecraft, SmallConstantTorqueAboutOneAxisFromRestGivesHalfTauTSquaredOverJ) {
  // About one axis from q = 0 only that angle moves and T stays I along the way, so
  // q_i = tau_i t^2 / (2 J_i) holds exactly in continuous time.
  const double j[3] = {1.5, 1.2, 1.0};
  const double tau = 0.01;  // N m
  const int steps = 3000;   // 3 s
  for (int axis = 0; axis < 3; ++axis) {
    Vec torque = Vec::Zero(3);
    torque(axis) = tau;
    auto plant = MakePlant(Spacecraft(V(0.0, 0.0, 0.0), V(0.0, 0.0, 0.0)), 3);
    StepFor(*plant, torque, steps);
    const double t = steps * kDt;
    const double expected = tau * t * t / (2.0 * j[axis]);
    const PlantState s = plant->state();
    EXPECT_NEAR(s.x(axis), expected, 1e-3 * expected) << "axis " << axis;  // dt / t = 3.3e-4
    EXPECT_NEAR(s.v(axis), tau * t / j[axis], 1e-9) << "axis " << axis;
    for (int other = 0; other < 3; ++other) {
      if (other != axis) {
        EXPECT_NEAR(s.x(other), 0.0, 1e-12) << axis << " " << other;
      }
    }
  }
}

TEST(Spacecraft, SmallConstantTorqueOnAllAxesFromRestMatchesForAShortTime) {
  // Coupling through T(q) and the gyroscopic term is second order in the small angles
  // (q ~ 1e-2 rad after 2 s), so 1 % relative covers it.
  const Vec tau = V(0.006, 0.004, 0.003);  // N m
  auto plant = MakePlant(Spacecraft(V(0.0, 0.0, 0.0), V(0.0, 0.0, 0.0)), 3);
  const int steps = 2000;
  StepFor(*plant, tau, steps);
  const double t = steps * kDt;
  const Vec j = V(1.5, 1.2, 1.0);
  for (int i = 0; i < 3; ++i) {
    const double expected = tau(i) * t * t / (2.0 * j(i));
    EXPECT_NEAR(plant->state().x(i), expected, 1e-2 * expected) << "axis " << i;
  }
}

TEST(Spacecraft, FromRestAtAGenericAttitudeAcceleratesAsJInverseTau) {
  // The torque allocation tau_body = J T J^-1 tau gives q_ddot = J^-1 tau at rest (V_M = 0):
  // after one step of 1e-3 s, q_dot = J^-1 tau dt up to the change of T within the step.
  const Vec q0 = V(0.7, -1.2, 0.9);
  const Eigen::Vector3d tau(0.02, -0.01, 0.03);  // N m (generalized)
  auto plant = MakePlant(Spacecraft(q0, V(0.0, 0.0, 0.0)), 3);
  plant->step(Vec(tau), kDt);
  const Eigen::Vector3d expected = tau.cwiseQuotient(Eigen::Vector3d(1.5, 1.2, 1.0)) * kDt;
  EXPECT_LT((Eigen::Vector3d(plant->state().v) - expected).norm(), 1e-4 * expected.norm());
}

TEST(Spacecraft, AllocatedBodyTorqueDoesTheWorkTheKineticEnergyGains) {
  // Power balance of the rigid body: dE/dt = tau_body . omega_body with the allocation
  // tau_body = J T(q) J^-1 tau, at a generic attitude and rate, over 3 s.
  const Eigen::Vector3d j(1.5, 1.2, 1.0);
  const Vec q0 = V(0.3, 0.8, -0.5);
  auto plant = MakePlant(Spacecraft(q0, V(0.05, -0.1, 0.08)), 3);
  const Vec tau = V(0.2, 0.15, 0.1);
  auto energy = [&](const PlantState& s) {
    const Eigen::Vector3d w = BodyRate(s);
    return 0.5 * w.dot(j.cwiseProduct(w));
  };
  const double e0 = energy(plant->state());
  double work = 0.0;
  for (int k = 0; k < 3000; ++k) {
    auto power = [&](const PlantState& s) {
      const Eigen::Vector3d torque_body =
          j.asDiagonal() * (EulerRateMatrix(s.x) * Eigen::Vector3d(tau).cwiseQuotient(j));
      return torque_body.dot(BodyRate(s));
    };
    const double before = power(plant->state());
    plant->step(tau, kDt);
    work += 0.5 * (before + power(plant->state())) * kDt;  // trapezoid
  }
  const double gained = energy(plant->state()) - e0;
  ASSERT_GT(std::abs(work), 0.05);  // J
  EXPECT_NEAR(gained, work, 2e-3 * std::abs(work));
  EXPECT_LT(std::abs(plant->state().x(2)), 1.3);  // stayed clear of the singularity
}

TEST(Spacecraft, ViscousDampingDecaysASpinExponentially) {
  const double c = 0.3;  // N m s/rad; about x: omega(t) = omega0 exp(-c t / J_x)
  auto plant = MakePlant(Spacecraft(V(0.0, 0.0, 0.0), V(0.5, 0.0, 0.0), c), 3);
  StepFor(*plant, V(0.0, 0.0, 0.0), 5000);
  const double expected = 0.5 * std::exp(-c * 5.0 / 1.5);
  EXPECT_NEAR(plant->state().v(0), expected, 1e-3 * expected);
}

TEST(Spacecraft, IsInContactInsideAnAttitudeBallOnly) {
  auto plant = MakePlant(Spacecraft(V(1.8, 1.5, 1.0), V(0.0, 0.0, 0.0)), 3);
  EXPECT_TRUE(plant->in_contact({Ball{V(1.8, 1.5, 1.0), 0.4}}));
  EXPECT_FALSE(plant->in_contact({Ball{V(0.0, 0.0, 0.0), 0.4}}));
}

// ---------------------------------------------------------------------------------------------
// MakePlant validation

TEST(MakePlant, RejectsABadMassNamingTheValue) {
  EXPECT_NE(MessageOf(Planar(-2.5), 2).find("-2.5"), std::string::npos);
  EXPECT_NE(MessageOf(Planar(0.0), 2).find("got 0"), std::string::npos);
  EXPECT_NE(MessageOf(Quadrotor(std::numeric_limits<double>::quiet_NaN()), 3).find("nan"),
            std::string::npos);
}

TEST(MakePlant, RejectsABadInertiaNamingTheValue) {
  PlantConfig config = Spacecraft(V(0.0, 0.0, 0.0), V(0.0, 0.0, 0.0));
  config.inertia = V(1.5, -0.75, 1.0);
  EXPECT_NE(MessageOf(config, 3).find("-0.75"), std::string::npos) << MessageOf(config, 3);
  config.inertia = V(1.0, 1.0, 3.5);  // violates the triangle inequality
  EXPECT_NE(MessageOf(config, 3).find("3.5"), std::string::npos) << MessageOf(config, 3);
  config.inertia = V(1.0, 1.0);
  EXPECT_NE(MessageOf(config, 3).find("got 2"), std::string::npos) << MessageOf(config, 3);
}

TEST(MakePlant, RejectsAWrongDimensionNamingIt) {
  EXPECT_NE(MessageOf(Planar(1.0), 3).find("got 3"), std::string::npos);
  EXPECT_NE(MessageOf(Quadrotor(1.0), 2).find("got 2"), std::string::npos);
}

TEST(MakePlant, RejectsNegativeDampingBadStatesAndBadDisturbanceBounds) {
  EXPECT_NE(MessageOf(Planar(1.0, -0.125), 2).find("-0.125"), std::string::npos);
  PlantConfig config = Planar(1.0);
  config.v0 = V(0.0, std::numeric_limits<double>::infinity());
  EXPECT_NE(MessageOf(config, 2).find("inf"), std::string::npos);
  config = Planar(1.0);
  config.x0 = V(0.0, 0.0, 0.0);
  EXPECT_NE(MessageOf(config, 2).find("got 3"), std::string::npos);
  config = Planar(1.0);
  config.disturbance.bound = V(0.1, -0.3);
  EXPECT_NE(MessageOf(config, 2).find("-0.3"), std::string::npos);
}

TEST(MakePlant, RejectsASpacecraftStartingAtTheEulerSingularity) {
  const PlantConfig config = Spacecraft(V(0.0, 0.0, 1.5707963267948966), V(0.0, 0.0, 0.0));
  EXPECT_NE(MessageOf(config, 3).find("1.5707963"), std::string::npos) << MessageOf(config, 3);
}

TEST(MakePlant, AcceptsAnEmptyInitialVelocityAsRest) {
  PlantConfig config = Planar(1.0);
  config.v0 = Vec();
  auto plant = MakePlant(config, 2);
  EXPECT_EQ(plant->state().v, V(0.0, 0.0));
  EXPECT_EQ(plant->dimension(), 2);
}

}  // namespace
}  // namespace stt::plant
