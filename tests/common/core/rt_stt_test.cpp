#include "stt/rt_stt.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::ComparisonController;
using test::ComparisonRtStt;
using test::ComparisonTube;
using test::TubeAt;
using test::V2;

// c_dot = k1 t_c / (t_c - t) (eta - c) with no unsafe set, k1 = 0.05, t_c = 200 s, eta = (4, 4);
// from 1 ms before t_c on the gain is held at t_c / 1e-3 s.
TEST(RtSttTubeGenerator, PullsWithAPrescribedTimeGainThatGrowsTowardsTc) {
  const RtSttTubeGenerator tube(ComparisonTube(), ComparisonRtStt());
  const TubeSample early = tube.evaluate(TubeState{0.0, V2(0.0, 0.0)}, {});
  EXPECT_NEAR(early.center_rate[0], 0.05 * 4.0, 1e-15);  // k1 (eta - c) at t = 0
  EXPECT_NEAR(early.center_rate[1], 0.05 * 4.0, 1e-15);
  const TubeSample late = tube.evaluate(TubeState{150.0, V2(0.0, 0.0)}, {});
  EXPECT_NEAR(late.center_rate[0], 0.05 * 4.0 * 200.0 / 50.0, 1e-12);
  const TubeSample after = tube.evaluate(TubeState{250.0, V2(3.9, 4.0)}, {});
  EXPECT_NEAR(after.center_rate[0], 0.05 * (200.0 / 1e-3) * 0.1, 1e-8);
  EXPECT_EQ(after.center_rate[1], 0.0);
}

TEST(RtSttController, ExceedsTheInputBoundForLargeErrorsBecauseItIsUnbounded) {
  const RtSttController ctl(ComparisonController(), test::ComparisonTauMax(), ComparisonRtStt());
  const TubeSample tube = TubeAt(V2(0.0, 0.0), 0.4);
  const ControlOutput out = ctl.compute(PlantState{0.0, V2(0.39, 0.0), V2(0.0, 0.0)}, tube);
  EXPECT_GT(std::fabs(out.tau[0]), 2.5);
  EXPECT_TRUE(std::isfinite(out.tau[0]));
  // Beyond the barrier the law stays finite (evaluated at 1 - 1e-12).
  const ControlOutput outside = ctl.compute(PlantState{0.0, V2(0.5, 0.0), V2(0.0, 0.0)}, tube);
  EXPECT_TRUE(std::isfinite(outside.tau[0]));
  EXPECT_NEAR(outside.tau[0], -std::log((2.0 - 1e-12) / 1e-12), 1e-3);
  EXPECT_TRUE(outside.flags & kControlOutsideTube);
}

// Both stages of the log-barrier law by hand (50 digits), errors well inside both barriers, on
// the comparison's gains with k = 2, so the funnel has shrunk at t = 1 s:
//   x = (0.06, -0.08), c = 0, r = 1: e1 = 0.1, ln(1.1 / 0.9) = 0.20067069546215116
//   v_r = -2 ln(1.1 / 0.9) (0.6, -0.8) = (-0.24080483455458139, 0.32107311273944186)
//   rho_v = e^{-0.5} (0.04 - 0.004) + 0.004 = 0.025835103749654803
//   v = (-0.23, 0.31): eps_v = (0.41822299841647676, -0.42860724875509013)
//   tau = -2 ln((1 + eps_v) / (1 - eps_v)) = (-1.7821454836929577, 1.8327569859491641) N
TEST(RtSttController, IsTheLogBarrierLawForSmallErrors) {
  RtSttParameters rt = ComparisonRtStt();
  rt.gain = 2.0;
  const RtSttController ctl(ComparisonController(), test::ComparisonTauMax(), rt);
  const ControlOutput out =
      ctl.compute(PlantState{1.0, V2(0.06, -0.08), V2(-0.23, 0.31)}, TubeAt(V2(0.0, 0.0), 1.0));
  EXPECT_NEAR(out.e1, 0.1, 1e-15);
  EXPECT_NEAR(out.v_r[0], -0.24080483455458139, 1e-15);
  EXPECT_NEAR(out.v_r[1], 0.32107311273944186, 1e-15);
  EXPECT_NEAR(out.rho_v[0], 0.025835103749654803, 1e-15);
  EXPECT_NEAR(out.eps_v[0], 0.41822299841647676, 1e-12);
  EXPECT_NEAR(out.eps_v[1], -0.42860724875509013, 1e-12);
  EXPECT_NEAR(out.tau[0], -1.7821454836929577, 1e-11);
  EXPECT_NEAR(out.tau[1], 1.8327569859491641, 1e-11);
  EXPECT_EQ(out.flags, kControlNominal);
}

}  // namespace
}  // namespace stt
