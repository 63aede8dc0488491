#include "stt/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MobileRobot2DController;
using test::MobileRobot2DTauMax;
using test::Quadrotor3DController;
using test::TubeAt;
using test::V2;
using test::V3;

TEST(FunnelWidth, DecaysFromPvToQv) {
  const Vec p = V2(0.05, 0.1), q = V2(0.005, 0.01);
  EXPECT_NEAR((FunnelWidth(0.0, 0.5, p, q) - p).norm(), 0.0, 1e-15);
  EXPECT_NEAR(FunnelWidth(2.0, 0.5, p, q)[0], std::exp(-1.0) * 0.045 + 0.005, 1e-15);
  EXPECT_NEAR((FunnelWidth(1e3, 0.5, p, q) - q).norm(), 0.0, 1e-15);
}

// eqn:control_law with every number worked out by hand (Appendix A's Psi literally, 50 digits) on
// the 2-D case study's gains, a = 1, inside the funnel: no saturation anywhere.
//   t = 1 s, x = (0.3, 0.4), c = 0, r = 1: e1 = 0.5, Psi(0.5) = tanh(2/3) = 0.58278294534791012
//   v_r = -0.25 Psi(0.5) (0.6, 0.8) = (-0.087417441802186518, -0.11655658906958202)
//   rho_v = e^{-0.5} (0.05 - 0.005) + 0.005 = 0.032293879687068504
//   v = (-0.08, -0.13): e_v = (0.007417441802186518, -0.013443410930417976)
//   eps_v = (0.22968568267617277, -0.4162835515796247)
//   Psi(eps_v) = (0.23783468913473361, -0.46489947100695898)
//   tau = -13 Psi(eps_v) = (-3.0918509587515369, 6.0436931230904668) N
TEST(InputConstrainedController, MatchesBothStagesOfTheControlLawByHandInsideTheFunnel) {
  const InputConstrainedController ctl(MobileRobot2DController(), MobileRobot2DTauMax());
  const ControlOutput out =
      ctl.compute(PlantState{1.0, V2(0.3, 0.4), V2(-0.08, -0.13)}, TubeAt(V2(0.0, 0.0), 1.0));
  EXPECT_DOUBLE_EQ(out.e1, 0.5);
  EXPECT_NEAR(out.v_r[0], -0.087417441802186518, 1e-15);
  EXPECT_NEAR(out.v_r[1], -0.11655658906958202, 1e-15);
  EXPECT_NEAR(out.rho_v[0], 0.032293879687068504, 1e-15);
  EXPECT_NEAR(out.rho_v[1], 0.032293879687068504, 1e-15);
  EXPECT_NEAR(out.e_v[0], 0.007417441802186518, 1e-15);
  EXPECT_NEAR(out.e_v[1], -0.013443410930417976, 1e-15);
  EXPECT_NEAR(out.eps_v[0], 0.22968568267617277, 1e-13);
  EXPECT_NEAR(out.eps_v[1], -0.4162835515796247, 1e-13);
  EXPECT_NEAR(out.tau[0], -3.0918509587515369, 1e-12);
  EXPECT_NEAR(out.tau[1], 6.0436931230904668, 1e-12);
  EXPECT_EQ(out.flags, kControlNominal);
}

// The same by hand in 3-D with a = 2 and a different bound per axis, so that the exponent and
// the per-axis tau_max reach the law (quadrotor gains, tau_max = (10, 6, 3)):
//   t = 2 s, x - c = (0.1, -0.2, 0.2), r = 0.6: e1 = 0.5, Psi_2(0.5) = 0.94445565058761605
//   v_r = -3.15 Psi_2(0.5) (1, -2, 2) / 3 = (-0.99167843311699685, 1.9833568662339937,
//         -1.9833568662339937)
//   rho_v = e^{-0.2} (0.1 - 0.05) + 0.05 = 0.090936537653899093
//   v = (-0.94, 1.95, -1.95): eps_v = (0.56829118911127832, -0.36681478198508756,
//         0.36681478198508756)
//   Psi_2(eps_v) = (0.98605823276538193, -0.75284108692848481, 0.75284108692848481)
//   tau = -(10, 6, 3) Psi_2(eps_v) = (-9.8605823276538193, 4.5170465215709088, -2.2585232607854544)
TEST(InputConstrainedController, UsesTheExponentAndEachAxisOwnBoundByHandIn3D) {
  ControllerParameters p = Quadrotor3DController();
  p.psi_a = 2.0;
  const InputConstrainedController ctl(p, V3(10.0, 6.0, 3.0));
  const ControlOutput out = ctl.compute(PlantState{2.0, V3(1.1, 0.8, 1.2), V3(-0.94, 1.95, -1.95)},
                                        TubeAt(V3(1.0, 1.0, 1.0), 0.6));
  EXPECT_NEAR(out.e1, 0.5, 1e-15);
  EXPECT_NEAR(out.v_r[0], -0.99167843311699685, 1e-14);
  EXPECT_NEAR(out.v_r[1], 1.9833568662339937, 1e-14);
  EXPECT_NEAR(out.v_r[2], -1.9833568662339937, 1e-14);
  EXPECT_NEAR(out.rho_v[2], 0.090936537653899093, 1e-15);
  EXPECT_NEAR(out.eps_v[0], 0.56829118911127832, 1e-12);
  EXPECT_NEAR(out.eps_v[1], -0.36681478198508756, 1e-12);
  EXPECT_NEAR(out.eps_v[2], 0.36681478198508756, 1e-12);
  EXPECT_NEAR(out.tau[0], -9.8605823276538193, 1e-11);
  EXPECT_NEAR(out.tau[1], 4.5170465215709088, 1e-11);
  EXPECT_NEAR(out.tau[2], -2.2585232607854544, 1e-11);
  EXPECT_EQ(out.flags, kControlNominal);
}

// Outside the funnel Psi saturates: the full bound, opposing the error, and the flag.
//   The 2-D state above with v = (0.01, -0.02): eps_v = (3.0165914639607566,
//   2.9899346255459777) > 1, so tau = -13 (1, 1) N exactly.
TEST(InputConstrainedController, CommandsTheFullBoundWhenTheVelocityErrorLeavesTheFunnel) {
  const InputConstrainedController ctl(MobileRobot2DController(), MobileRobot2DTauMax());
  const ControlOutput out =
      ctl.compute(PlantState{1.0, V2(0.3, 0.4), V2(0.01, -0.02)}, TubeAt(V2(0.0, 0.0), 1.0));
  EXPECT_NEAR(out.eps_v[0], 3.0165914639607566, 1e-12);
  EXPECT_NEAR(out.eps_v[1], 2.9899346255459777, 1e-12);
  EXPECT_EQ(out.tau[0], -13.0);
  EXPECT_EQ(out.tau[1], -13.0);
  EXPECT_EQ(out.flags, kControlOutsideFunnel);
}

TEST(InputConstrainedController, CommandsZeroAtTheTubeCentreAtRest) {
  const InputConstrainedController ctl(MobileRobot2DController(), MobileRobot2DTauMax());
  const ControlOutput out =
      ctl.compute(PlantState{0.0, V2(1.0, 2.0), V2(0.0, 0.0)}, TubeAt(V2(1.0, 2.0), 0.4));
  EXPECT_EQ(out.tau.norm(), 0.0);
}

double Wild(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind(rng)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return std::numeric_limits<double>::infinity() * (u(rng) < 0 ? -1 : 1);
    case 2:
      return 1e300 * u(rng);
    case 3:
      return 1e-300 * u(rng);
    case 4:
      return 0.0;
    default:
      return 5.0 * u(rng);
  }
}

// The central guarantee: |tau_i| <= tau_max_i for every input, finite or not; never NaN.
TEST(InputConstrainedController, NeverExceedsTauMaxOrReturnsNaNForAnyOfAMillionRandomInputs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::unique_ptr<InputConstrainedController> controllers[2];
  for (int i = 0; i < 1000000; ++i) {
    const int n = 2 + (i / 500000);
    ControllerParameters p;
    Vec tau_max(n);
    p.p_v = Vec(n);
    p.q_v = Vec(n);
    for (int k = 0; k < n; ++k) {
      tau_max[k] = 1e-3 + 20.0 * u(rng);
      p.p_v[k] = 1e-3 + u(rng);
      p.q_v[k] = p.p_v[k] * (0.01 + 0.98 * u(rng));
    }
    p.v_max = 1e-3 + 2.0 * u(rng);
    p.mu_v = 1e-3 + 2.0 * u(rng);
    p.psi_a = i % 4 == 0 ? 1.0 : 0.3 + 3.0 * u(rng);
    // Reuse a controller for most draws so the test stays fast (construction computes the Psi
    // constants numerically); draw new parameters every 1000 inputs.
    auto& ctl = controllers[n - 2];
    if (!ctl || i % 1000 == 0) ctl = std::make_unique<InputConstrainedController>(p, tau_max);
    PlantState s;
    s.t = i % 7 == 0 ? Wild(rng) : 100.0 * u(rng);
    s.x = Vec(n);
    s.v = Vec(n);
    TubeSample tube = TubeAt(Vec::Zero(n), i % 5 == 0 ? Wild(rng) : u(rng));
    for (int k = 0; k < n; ++k) {
      s.x[k] = i % 3 == 0 ? Wild(rng) : u(rng);
      s.v[k] = i % 3 == 1 ? Wild(rng) : u(rng) - 0.5;
      tube.center[k] = i % 11 == 0 ? Wild(rng) : u(rng);
    }
    const ControlOutput out = ctl->compute(s, tube);
    const Vec& bound = ctl->tau_max();
    ASSERT_EQ(out.tau.size(), n);
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(std::isfinite(out.tau[k])) << "draw " << i;
      ASSERT_LE(std::fabs(out.tau[k]), bound[k]) << "draw " << i;
    }
    if (!s.x.allFinite() || !s.v.allFinite() || !std::isfinite(s.t)) {
      ASSERT_TRUE(out.flags & kControlNonFiniteState);
    }
  }
}

// The brake tau_i = -Psi(v_i / p_v,i) tau_max_i by hand: v / p_v = (4, -0.2), Psi(4) = 1 and
// Psi(-0.2) = -0.20537067595698340 (a = 1), so tau = (-13, 2.6698187874407842) N.
TEST(InputConstrainedController, BrakesWithinTheBoundWhenTheTubeIsUnusable) {
  const InputConstrainedController ctl(MobileRobot2DController(), MobileRobot2DTauMax());
  const PlantState s{1.0, V2(0.0, 0.0), V2(0.2, -0.01)};
  const ControlOutput out = ctl.compute(s, TubeAt(V2(0.0, 0.0), std::nan("")));
  EXPECT_EQ(out.flags, kControlNonFiniteTube);
  EXPECT_EQ(out.tau[0], -13.0);
  EXPECT_NEAR(out.tau[1], 2.6698187874407842, 1e-13);
  EXPECT_EQ(out.tau, ctl.brake(s.v));
  EXPECT_EQ(ctl.compute(s, TubeAt(V2(0.0, 0.0), 0.0)).flags & kControlNonFiniteTube,
            kControlNonFiniteTube);
}

TEST(InputConstrainedController, ReportsADimensionMismatchWithZeroOutput) {
  const InputConstrainedController ctl(MobileRobot2DController(), MobileRobot2DTauMax());
  Vec x3(3);
  x3 << 1, 2, 3;
  const ControlOutput out = ctl.compute(PlantState{0.0, x3, x3}, TubeAt(V2(0.0, 0.0), 0.4));
  EXPECT_TRUE(out.flags & kControlDimensionMismatch);
  EXPECT_EQ(out.tau.size(), 2);
  EXPECT_EQ(out.tau.norm(), 0.0);
}

TEST(InputConstrainedController, RefusesQvNotBelowPvNamingBothValues) {
  ControllerParameters p = MobileRobot2DController();
  p.q_v = V2(0.05, 0.001);
  try {
    InputConstrainedController ctl(p, MobileRobot2DTauMax());
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.q_v"), std::string::npos) << what;
    EXPECT_NE(what.find("0.05"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace stt
