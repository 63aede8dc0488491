// Euler-angle kinematics of the spacecraft plant, sequence R = Rx(phi) Rz(psi) Ry(theta).
//
// Why this sequence: its singularity is at psi = +-pi/2. The paper's manoeuvre
// q: [0, 0, 0] -> [2.5, 2.0, 1.5] keeps |psi| <= 1.5 < pi/2, whereas a Z-Y-X sequence would
// pass its pitch singularity at theta = pi/2 on the way to theta = 2.0.
//
// Derivation of T(q) (omega_body = T(q) q_dot). With R = Rx(phi) Rz(psi) Ry(theta) the world
// angular velocity is the sum of the three joint rates, each about its axis as rotated by the
// rotations before it:
//   omega_world = phi_dot e_x + Rx(phi) psi_dot e_z + Rx(phi) Rz(psi) theta_dot e_y.
// In the body frame (omega_body = R^T omega_world):
//   omega_body = Ry^T Rz^T e_x phi_dot + Ry^T e_z psi_dot + e_y theta_dot
//              = (c_th c_ps, -s_ps, s_th c_ps) phi_dot + (0, 1, 0) theta_dot
//                + (-s_th, 0, c_th) psi_dot,
// which gives the columns of T for q = [phi, theta, psi]. det T = c_ps.
// Inverse: rows 1 and 3 give c_ps phi_dot = c_th w1 + s_th w3 and psi_dot = -s_th w1 + c_th w3;
// row 2 gives theta_dot = w2 + s_ps phi_dot.
//
// Rotation matrix entries (used to extract the angles):
//   R = [ c_ps c_th                  -s_ps       c_ps s_th                 ]
//       [ c_ph s_ps c_th + s_ph s_th  c_ph c_ps   c_ph s_ps s_th - s_ph c_th ]
//       [ s_ph s_ps c_th - c_ph s_th  s_ph c_ps   s_ph s_ps s_th + c_ph c_th ]
#include <cmath>

#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

constexpr double kPi = 3.141592653589793238462643383280;
constexpr double kTwoPi = 2.0 * kPi;

// a + 2 pi k nearest to `reference`.
double NearestWrap(double a, double reference) {
  return a + kTwoPi * std::round((reference - a) / kTwoPi);
}

}  // namespace

Eigen::Matrix3d EulerRotation(const Vec& q) {
  return (Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Vec EulerFromRotation(const Eigen::Matrix3d& r) {
  Vec q(3);
  q(0) = std::atan2(r(2, 1), r(1, 1));
  q(1) = std::atan2(r(0, 2), r(0, 0));
  // atan2 form of asin(-r01): accurate near psi = +-pi/2, where asin loses digits.
  q(2) = std::atan2(-r(0, 1), std::hypot(r(0, 0), r(0, 2)));
  return q;
}

Eigen::Matrix3d InverseEulerRateMatrix(const Vec& q) {
  const double ct = std::cos(q(1));
  const double st = std::sin(q(1));
  const double cp = std::cos(q(2));
  const double tp = std::tan(q(2));
  Eigen::Matrix3d inverse;
  inverse << ct / cp, 0.0, st / cp,  //
      tp * ct, 1.0, tp * st,         //
      -st, 0.0, ct;
  return inverse;
}

Vec UnwrapEuler(const Vec& principal, const Vec& previous) {
  Vec best(3);
  double best_distance = 0.0;
  for (int branch = 0; branch < 2; ++branch) {
    Vec candidate = principal;
    if (branch == 1) {
      // Rx(phi + pi) Rz(pi - psi) Ry(theta + pi) = Rx(phi) Rz(psi) Ry(theta).
      candidate << principal(0) + kPi, principal(1) + kPi, kPi - principal(2);
    }
    for (int i = 0; i < 3; ++i) candidate(i) = NearestWrap(candidate(i), previous(i));
    const double distance = (candidate - previous).squaredNorm();
    if (branch == 0 || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace stt::plant
