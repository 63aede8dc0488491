// The controller stage's policy for a tube sample of another instant (stt/stages.hpp
// ControllerStage::StepOnHeldTube, TubeRadiusFloor): what the realtime controller commands.
#include "stt/stages.hpp"

#include <gtest/gtest.h>

#include "stage_scenarios.hpp"
#include "stt/feasibility.hpp"

namespace stt {
namespace {

double RLo(const Scenario& s) {
  return GuaranteedTubeRadius(s.tube.r_max, s.tube.r_min, s.tube.nu);
}

TubeSample Sample(double t, double radius, double radius_rate) {
  TubeSample sample;
  sample.t = t;
  sample.center = V2(0.5, 0.2);
  sample.center_rate = V2(0.04, -0.02);
  sample.radius = radius;
  sample.radius_rate = radius_rate;
  return sample;
}

PlantState State(double t) { return PlantState{t, V2(0.45, 0.25), V2(0.01, 0.0)}; }

// `held` moved by hand along its rates by `age_s`, with the radius `radius`.
TubeSample MovedBy(const TubeSample& held, double age_s, double radius) {
  TubeSample at = held;
  at.t = held.t + age_s;
  at.center = held.center + age_s * held.center_rate;
  at.radius = radius;
  return at;
}

// The controller stage of the 2-D case study.
class ControllerStageOf2dCase : public ::testing::Test {
 protected:
  const Scenario s = Scenario2d();
  const ControllerStage stage{s};
};

TEST_F(ControllerStageOf2dCase, TheRadiusFloorIsTheGuaranteedRadiusWhenTheSampleIsAboveIt) {
  const double r_lo = RLo(s);
  ASSERT_GT(r_lo, 0.0);
  EXPECT_EQ(stage.TubeRadiusFloor(Sample(0.0, r_lo, 0.0)), r_lo);
  EXPECT_EQ(stage.TubeRadiusFloor(Sample(0.0, 2.0 * r_lo, 0.0)), r_lo);
}

TEST_F(ControllerStageOf2dCase, TheRadiusFloorIsHalfTheSamplesRadiusBelowTheGuaranteedOne) {
  const double below = 0.8 * RLo(s);
  EXPECT_EQ(stage.TubeRadiusFloor(Sample(0.0, below, 0.0)), 0.5 * below);
}

TEST_F(ControllerStageOf2dCase, ASampleOfTheStatesTimeGivesTheStepsCommand) {
  const TubeSample tube = Sample(1.0, 2.0 * RLo(s), -0.01);
  const std::optional<ControlOutput> u = stage.StepOnHeldTube(State(1.0), tube, 1.0, 0.05);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->tau, stage.Step(State(1.0), tube).tau);
}

TEST_F(ControllerStageOf2dCase, AnOlderSampleIsMovedAlongItsRatesToTheStatesTime) {
  const TubeSample held = Sample(1.0, 2.0 * RLo(s), -0.01);
  const std::optional<ControlOutput> u = stage.StepOnHeldTube(State(1.02), held, 1.02, 0.05);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(
      u->tau,
      stage.Step(State(1.02), MovedBy(held, 0.02, held.radius + 0.02 * held.radius_rate)).tau);
  EXPECT_NE(u->tau, stage.Step(State(1.02), held).tau);  // the extrapolation changed the command
}

TEST_F(ControllerStageOf2dCase, AShrinkingSampleIsHeldAtTheGuaranteedRadius) {
  const double r_lo = RLo(s);
  const TubeSample held = Sample(1.0, 1.01 * r_lo, -r_lo);  // 0.04 s on: 0.97 r_lo without floor
  const std::optional<ControlOutput> u = stage.StepOnHeldTube(State(1.04), held, 1.04, 0.05);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->tau, stage.Step(State(1.04), MovedBy(held, 0.04, r_lo)).tau);
}

TEST_F(ControllerStageOf2dCase, ASampleOlderThanTheAgeLimitGivesNoCommand) {
  const TubeSample held = Sample(1.0, 2.0 * RLo(s), 0.0);
  EXPECT_FALSE(stage.StepOnHeldTube(State(1.06), held, 1.06, 0.05).has_value());
  EXPECT_FALSE(stage.StepOnHeldTube(State(0.94), held, 0.94, 0.05).has_value());  // or newer
}

}  // namespace
}  // namespace stt
