// Euler-angle kinematics of the spacecraft, sequence R = Rx(phi) Rz(psi) Ry(theta).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

constexpr double kPi = 3.141592653589793;

Vec Q(double phi, double theta, double psi) {
  Vec q(3);
  q << phi, theta, psi;
  return q;
}

// Random q with phi, theta in (-pi, pi) and |psi| <= 1.4 rad (0.17 rad from the singularity).
Vec RandomQ(std::mt19937_64& engine) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> psi(-1.4, 1.4);
  return Q(angle(engine), angle(engine), psi(engine));
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

TEST(EulerAngles, RotationIsRxTimesRzTimesRy) {
  const double phi = 0.3, theta = -1.1, psi = 0.7;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(phi), -std::sin(phi), 0, std::sin(phi), std::cos(phi);
  ry << std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0, std::cos(theta);
  rz << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
  EXPECT_TRUE(EulerRotation(Q(phi, theta, psi)).isApprox(rx * rz * ry, 1e-14));
}

TEST(EulerAngles, RoundTripThroughAQuaternionForManyRandomAnglesAwayFromTheSingularity) {
  std::mt19937_64 engine(5);
  for (int k = 0; k < 20000; ++k) {
    const Vec q = RandomQ(engine);
    const Eigen::Quaterniond quaternion(EulerRotation(q));
    const Vec back = EulerFromRotation(quaternion.normalized().toRotationMatrix());
    ASSERT_LT((back - q).cwiseAbs().maxCoeff(), 1e-12) << q.transpose();
  }
}

TEST(EulerAngles, RateMatrixMatchesFiniteDifferencesOfTheRotation) {
  // [omega_body]x = R^T dR/dt, with dR/dt by central differences along q_dot (h = 1e-6 s,
  // truncation error ~h^2 = 1e-12, rounding ~eps/h = 1e-10).
  std::mt19937_64 engine(6);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  const double h = 1e-6;
  for (int k = 0; k < 2000; ++k) {
    const Vec q = RandomQ(engine);
    const Eigen::Vector3d q_dot(rate(engine), rate(engine), rate(engine));
    const Eigen::Matrix3d r_dot =
        (EulerRotation(Vec(q + h * q_dot)) - EulerRotation(Vec(q - h * q_dot))) / (2.0 * h);
    const Eigen::Matrix3d expected = EulerRotation(q).transpose() * r_dot;
    const Eigen::Matrix3d actual = Skew(EulerRateMatrix(q) * q_dot);
    ASSERT_LT((expected - actual).cwiseAbs().maxCoeff(), 1e-8) << q.transpose();
  }
}

TEST(EulerAngles, InverseRateMatrixInvertsTAndTheDeterminantIsCosPsi) {
  std::mt19937_64 engine(7);
  for (int k = 0; k < 2000; ++k) {
    const Vec q = RandomQ(engine);
    const Eigen::Matrix3d t = EulerRateMatrix(q);
    ASSERT_LT((t * InverseEulerRateMatrix(q) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    ASSERT_NEAR(t.determinant(), std::cos(q(2)), 1e-14);
  }
}

TEST(EulerAngles, UnwrapRecoversAContinuationBeyondTheFirstTurn) {
  const Vec truth = Q(7.0, -4.0, 0.3);
  const Vec principal = EulerFromRotation(EulerRotation(truth));
  EXPECT_LT(std::abs(principal(0)), kPi);
  const Vec previous = truth + Vec::Constant(3, 0.01);
  EXPECT_LT((UnwrapEuler(principal, previous) - truth).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EulerAngles, UnwrapPicksTheOtherBranchWhenPsiHasPassedPiOverTwo) {
  // psi = 2.0 is represented in the principal range as (phi - pi, theta - pi, pi - 2.0).
  const Vec truth = Q(0.5, 0.2, 2.0);
  const Vec principal = EulerFromRotation(EulerRotation(truth));
  EXPECT_NEAR(principal(2), kPi - 2.0, 1e-12);
  EXPECT_LT((UnwrapEuler(principal, truth) - truth).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(EulerRotation(UnwrapEuler(principal, truth)).isApprox(EulerRotation(truth), 1e-12));
}

}  // namespace
}  // namespace stt::plant
