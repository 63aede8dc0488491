// The spacecraft's torque allocation as plain math (no Bullet): one definition shared by the plant,
// which applies it, and the run's trace and certificate monitor, which report it.
#pragma once

#include <Eigen/Dense>
#include <cmath>

#include "stt/types.hpp"

namespace stt::plant {

// T(q) with omega_body = T(q) q_dot, for R = Rx(phi) Rz(psi) Ry(theta), q = [phi, theta, psi]:
//   [ cos(theta) cos(psi)  0  -sin(theta) ]
//   [ -sin(psi)            1   0          ]
//   [ sin(theta) cos(psi)  0   cos(theta) ]
// det T = cos(psi).
inline Eigen::Matrix3d EulerRateMatrix(const Vec& q) {
  const double ct = std::cos(q(1));
  const double st = std::sin(q(1));
  const double cp = std::cos(q(2));
  const double sp = std::sin(q(2));
  Eigen::Matrix3d t;
  t << ct * cp, 0.0, -st,  //
      -sp, 1.0, 0.0,       //
      st * cp, 0.0, ct;
  return t;
}

// The body torque (N m, body frame) the allocator turns the generalized command tau into at
// attitude q: tau_body = J T(q) J^-1 tau, so that q_ddot = J^-1 tau + V_M (plant.hpp). The
// damping torque is the plant's, not the actuators', and is not included.
inline Eigen::Vector3d AllocatedBodyTorque(const Vec& inertia, const Vec& q, const Vec& tau) {
  const Eigen::Vector3d j(inertia[0], inertia[1], inertia[2]);
  const Eigen::Vector3d command(tau[0], tau[1], tau[2]);
  return j.asDiagonal() * (EulerRateMatrix(q) * command.cwiseQuotient(j));
}

}  // namespace stt::plant
