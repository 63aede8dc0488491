// The "unknown" Euler-Lagrange plants, simulated with Bullet (double precision). Only the
// simulator links this library; controllers never read a plant parameter.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "stt/plant/plant_config.hpp"
#include "stt/plant/spacecraft_allocation.hpp"
#include "stt/types.hpp"

namespace stt::plant {

// Seeded, smooth, bounded disturbance: d_i(t) = bound_i (0.6 sin(w1_i t + phi1_i) +
// 0.4 sin(w2_i t + phi2_i)), frequencies and phases drawn from the seed. |d_i(t)| <= bound_i.
class Disturbance {
 public:
  Disturbance() = default;  // zero
  Disturbance(const Vec& bound, std::uint64_t seed);
  Vec operator()(double t) const;

 private:
  Vec bound_, w1_, w2_, phi1_, phi2_;
};

// A simulated plant. Stateful by necessity (the Bullet world lives here).
class Plant {
 public:
  virtual ~Plant() = default;
  virtual int dimension() const = 0;
  // Configuration x, velocity v = dx/dt at the current time.
  virtual PlantState state() const = 0;
  // Applies the generalized force tau (plus the disturbance) for dt seconds. A non-finite tau is
  // treated as zero and counted. (So is a tau of the wrong size.) Throws std::invalid_argument
  // unless 1e-12 s < dt < inf: Bullet silently skips steps below machine epsilon.
  virtual void step(const Vec& tau, double dt) = 0;
  virtual long rejected_commands() const = 0;
  // True when the plant's body touches one of the balls, by Bullet's own contact test (not by
  // the controller's numbers). Balls are in configuration space; the body is a sphere of
  // radius 1e-3 there (z = 0 in 2-D). Throws std::invalid_argument for a ball of the wrong
  // dimension or with a non-finite centre or negative radius.
  virtual bool in_contact(const std::vector<Ball>& obstacles) const = 0;
};

// Builds the configured plant at x0, v0. Throws std::invalid_argument on bad parameters.
//
// Models (all simulated by a Bullet btDiscreteDynamicsWorld, one fixed step of dt per step()):
// - planar_body (n = 2): point of mass m in the x-y plane, M = m I, tau = planar force [N],
//   viscous force -damping v; x = position [m].
// - quadrotor (n = 3): translational dynamics only, M = m I, gravity 9.81 m/s^2 along -z,
//   drag -damping v; tau = total thrust/force in the world frame [N]. The attitude loop is
//   assumed ideal (it turns any commanded force vector into thrust instantly), which is what
//   the paper's translational model implies. Hovering needs tau = (0, 0, m g).
// - spacecraft (n = 3): rigid body with principal inertia J = diag(inertia) [kg m^2], no
//   gravity, body damping torque -damping omega_body. q = Euler angles [phi, theta, psi] [rad]
//   with R = Rx(phi) Rz(psi) Ry(theta), omega_body = T(q) q_dot (see EulerRateMatrix). tau is
//   a per-axis torque command [N m] that the spacecraft's torque allocator turns into the body
//   torque tau_body = J T(q) J^-1 tau, so q_ddot = J^-1 tau + V_M(q, q_dot): the Euler-Lagrange
//   form with M = J (Assumption 2 with m = 1/max J). The plain generalized force of M = T^T J T
//   (tau_body = T^-T tau) breaks Assumption 2 on the way to the paper's q_d (M^-1 reaches ~190
//   and changes sign patterns), which made the closed loop leave its tube. T is singular at
//   psi = +-pi/2; the paper's manoeuvre stays clear of it.
//   x0 are Euler angles, v0 = q_dot at t = 0. q is unwrapped continuously between steps.
// The disturbance d(t) is an extra generalized force (same units as tau), evaluated at the
// start time of each step.
std::unique_ptr<Plant> MakePlant(const PlantConfig& config, int dimension);

// Attitude helpers of the spacecraft plant, for the sequence R = Rx(phi) Rz(psi) Ry(theta)
// (intrinsic x, then z, then y), q = [phi, theta, psi]. Exposed so tests can check them.
//
// Rotation matrix R(q), body to world.
Eigen::Matrix3d EulerRotation(const Vec& q);
// Principal angles of R: phi, theta in (-pi, pi], psi in [-pi/2, pi/2].
Vec EulerFromRotation(const Eigen::Matrix3d& rotation);
// T(q) with omega_body = T(q) q_dot: EulerRateMatrix, in stt/plant/spacecraft_allocation.hpp.
// T(q)^-1 in closed form (undefined at cos(psi) = 0).
Eigen::Matrix3d InverseEulerRateMatrix(const Vec& q);
// The representation of `principal` (any Euler triple of the same rotation) nearest to
// `previous`: both branches (phi, theta, psi) and (phi + pi, theta + pi, pi - psi), each angle
// shifted by multiples of 2 pi. Makes q a continuous signal along a trajectory.
Vec UnwrapEuler(const Vec& principal, const Vec& previous);

}  // namespace stt::plant
