#include "stt/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace stt {
namespace {

Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

ControllerParameters Paper2D() {
  ControllerParameters p;
  p.tau_max = V2(13.0, 13.0);
  p.v_max = 0.25;
  p.mu_v = 0.5;
  p.p_v = V2(0.05, 0.05);
  p.q_v = V2(0.005, 0.005);
  p.psi_a = 1.0;
  return p;
}

TubeSample Tube(const Vec& c, double r) {
  TubeSample s;
  s.center = c;
  s.center_rate = Vec::Zero(c.size());
  s.radius = r;
  return s;
}

TEST(FunnelWidth, DecaysFromPvToQv) {
  const Vec p = V2(0.05, 0.1), q = V2(0.005, 0.01);
  EXPECT_NEAR((FunnelWidth(0.0, 0.5, p, q) - p).norm(), 0.0, 1e-15);
  EXPECT_NEAR(FunnelWidth(2.0, 0.5, p, q)[0], std::exp(-1.0) * 0.045 + 0.005, 1e-15);
  EXPECT_NEAR((FunnelWidth(1e3, 0.5, p, q) - q).norm(), 0.0, 1e-15);
}

TEST(InputConstrainedController, MatchesBothStagesOfTheControlLawByHand) {
  const InputConstrainedController ctl(Paper2D());
  const BoundedTransform& psi = ctl.psi();
  PlantState x;
  x.t = 1.0;
  x.x = V2(0.3, 0.4);  // ||x - c|| = 0.5 with c = 0
  x.v = V2(0.01, -0.02);
  const ControlOutput out = ctl.compute(x, Tube(V2(0.0, 0.0), 1.0));
  EXPECT_DOUBLE_EQ(out.e1, 0.5);
  const Vec v_r = -0.25 * psi.value(0.5) * V2(0.6, 0.8);
  EXPECT_NEAR((out.v_r - v_r).norm(), 0.0, 1e-15);
  const double rho = std::exp(-0.5) * 0.045 + 0.005;
  for (int i = 0; i < 2; ++i) {
    const double eps = (x.v[i] - v_r[i]) / rho;
    EXPECT_NEAR(out.eps_v[i], eps, 1e-12);
    EXPECT_NEAR(out.tau[i], -psi.value(eps) * 13.0, 1e-12);
  }
  // |eps_v| > 1 here (v is far from v_r): only the informative outside-funnel flag is set.
  EXPECT_EQ(out.flags, kControlOutsideFunnel);
}

TEST(InputConstrainedController, CommandsZeroAtTheTubeCentreAtRest) {
  const InputConstrainedController ctl(Paper2D());
  const ControlOutput out =
      ctl.compute(PlantState{0.0, V2(1.0, 2.0), V2(0.0, 0.0)}, Tube(V2(1.0, 2.0), 0.4));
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
    p.tau_max = Vec(n);
    p.p_v = Vec(n);
    p.q_v = Vec(n);
    for (int k = 0; k < n; ++k) {
      p.tau_max[k] = 1e-3 + 20.0 * u(rng);
      p.p_v[k] = 1e-3 + u(rng);
      p.q_v[k] = p.p_v[k] * (0.01 + 0.98 * u(rng));
    }
    p.v_max = 1e-3 + 2.0 * u(rng);
    p.mu_v = 1e-3 + 2.0 * u(rng);
    p.psi_a = i % 4 == 0 ? 1.0 : 0.3 + 3.0 * u(rng);
    // Reuse a controller for most draws so the test stays fast (construction computes the Psi
    // constants numerically); draw new parameters every 1000 inputs.
    auto& ctl = controllers[n - 2];
    if (!ctl || i % 1000 == 0) ctl = std::make_unique<InputConstrainedController>(p);
    PlantState s;
    s.t = i % 7 == 0 ? Wild(rng) : 100.0 * u(rng);
    s.x = Vec(n);
    s.v = Vec(n);
    TubeSample tube = Tube(Vec::Zero(n), i % 5 == 0 ? Wild(rng) : u(rng));
    for (int k = 0; k < n; ++k) {
      s.x[k] = i % 3 == 0 ? Wild(rng) : u(rng);
      s.v[k] = i % 3 == 1 ? Wild(rng) : u(rng) - 0.5;
      tube.center[k] = i % 11 == 0 ? Wild(rng) : u(rng);
    }
    const ControlOutput out = ctl->compute(s, tube);
    const Vec& tau_max = ctl->parameters().tau_max;
    ASSERT_EQ(out.tau.size(), n);
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(std::isfinite(out.tau[k])) << "draw " << i;
      ASSERT_LE(std::fabs(out.tau[k]), tau_max[k]) << "draw " << i;
    }
    if (!s.x.allFinite() || !s.v.allFinite() || !std::isfinite(s.t)) {
      ASSERT_TRUE(out.flags & kControlNonFiniteState);
    }
  }
}

TEST(InputConstrainedController, BrakesWithinTheBoundWhenTheTubeIsUnusable) {
  const InputConstrainedController ctl(Paper2D());
  const PlantState s{1.0, V2(0.0, 0.0), V2(0.2, -0.01)};
  const ControlOutput out = ctl.compute(s, Tube(V2(0.0, 0.0), std::nan("")));
  EXPECT_TRUE(out.flags & kControlNonFiniteTube);
  EXPECT_LT(out.tau[0], 0.0);  // opposes the velocity
  EXPECT_GT(out.tau[1], 0.0);
  EXPECT_LE(out.tau.cwiseAbs().maxCoeff(), 13.0);
  EXPECT_EQ(ctl.compute(s, Tube(V2(0.0, 0.0), 0.0)).flags & kControlNonFiniteTube,
            kControlNonFiniteTube);
}

TEST(InputConstrainedController, ReportsADimensionMismatchWithZeroOutput) {
  const InputConstrainedController ctl(Paper2D());
  Vec x3(3);
  x3 << 1, 2, 3;
  const ControlOutput out = ctl.compute(PlantState{0.0, x3, x3}, Tube(V2(0.0, 0.0), 0.4));
  EXPECT_TRUE(out.flags & kControlDimensionMismatch);
  EXPECT_EQ(out.tau.size(), 2);
  EXPECT_EQ(out.tau.norm(), 0.0);
}

TEST(InputConstrainedController, RefusesQvNotBelowPvNamingBothValues) {
  ControllerParameters p = Paper2D();
  p.q_v = V2(0.05, 0.001);
  try {
    InputConstrainedController ctl(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.q_v"), std::string::npos) << what;
    EXPECT_NE(what.find("0.05"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace stt
