#include "stt/rt_stt.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stt {
namespace {

Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

TubeParameters Tube2D() {
  TubeParameters p;
  p.start = V2(0.0, 0.0);
  p.target = V2(4.0, 0.0);
  p.target_radius = 0.8;
  p.k1 = 0.05;
  p.k2 = 0.03;
  p.k3 = 0.03;
  p.epsilon = 0.1;
  p.acting_radius = 0.5;
  p.r_max = 0.45;
  p.r_min = 0.4;
  p.nu = 50.0;
  return p;
}

ControllerParameters Controller2D() {
  ControllerParameters p;
  p.tau_max = V2(2.5, 2.5);
  p.v_max = 0.2;
  p.mu_v = 0.5;
  p.p_v = V2(0.05, 0.05);
  p.q_v = V2(0.005, 0.005);
  return p;
}

TEST(RtSttTubeGenerator, PullsWithAPrescribedTimeGainThatGrowsTowardsTc) {
  const RtSttTubeGenerator tube(Tube2D(), RtSttParameters{200.0, 1.0});
  const TubeSample early = tube.evaluate(TubeState{0.0, V2(0.0, 0.0)}, {});
  EXPECT_NEAR(early.center_rate[0], 0.05 * 4.0, 1e-15);  // k1 (eta - c) at t = 0
  const TubeSample late = tube.evaluate(TubeState{150.0, V2(0.0, 0.0)}, {});
  EXPECT_NEAR(late.center_rate[0], 0.05 * 4.0 * 200.0 / 50.0, 1e-12);
  const TubeSample after = tube.evaluate(TubeState{250.0, V2(3.9, 0.0)}, {});
  EXPECT_TRUE(std::isfinite(after.center_rate[0]));
}

TEST(RtSttController, ExceedsTheInputBoundForLargeErrorsBecauseItIsUnbounded) {
  const RtSttController ctl(Controller2D(), RtSttParameters{200.0, 1.0});
  TubeSample tube;
  tube.center = V2(0.0, 0.0);
  tube.radius = 0.4;
  const ControlOutput out = ctl.compute(PlantState{0.0, V2(0.39, 0.0), V2(0.0, 0.0)}, tube);
  EXPECT_GT(std::fabs(out.tau[0]), 2.5);
  EXPECT_TRUE(std::isfinite(out.tau[0]));
  // Beyond the barrier the law stays finite (evaluated at 1 - 1e-12).
  const ControlOutput outside = ctl.compute(PlantState{0.0, V2(0.5, 0.0), V2(0.0, 0.0)}, tube);
  EXPECT_TRUE(std::isfinite(outside.tau[0]));
  EXPECT_TRUE(outside.flags & kControlOutsideTube);
}

TEST(RtSttController, IsTheLogBarrierLawForSmallErrors) {
  const RtSttController ctl(Controller2D(), RtSttParameters{200.0, 2.0});
  TubeSample tube;
  tube.center = V2(0.0, 0.0);
  tube.radius = 1.0;
  const ControlOutput out = ctl.compute(PlantState{0.0, V2(0.1, 0.0), V2(0.0, 0.0)}, tube);
  const double v_r = -2.0 * std::log(1.1 / 0.9);
  EXPECT_NEAR(out.v_r[0], v_r, 1e-15);
  const double eps = std::clamp(-v_r / 0.05, -1.0 + 1e-12, 1.0 - 1e-12);
  EXPECT_NEAR(out.tau[0], -2.0 * std::log((1 + eps) / (1 - eps)), 1e-9);
}

}  // namespace
}  // namespace stt
