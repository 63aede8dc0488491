// The tube state a restarted realtime tube generator resumes with (stt/tube_resume.hpp).
#include "stt/tube_resume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "stage_scenarios.hpp"

namespace stt {
namespace {

// The uninterrupted generator: evaluate, then Euler step by dt, from t0 to t1.
TubeState Uninterrupted(const TubeStage& stage, TubeState state, double t1, double dt,
                        const TrackerOutput& estimates) {
  const int steps = static_cast<int>(std::lround((t1 - state.t) / dt));
  for (int k = 0; k < steps; ++k) {
    state = stage.Advance(state, stage.Evaluate(state, state.t, estimates), dt);
  }
  return state;
}

TEST(AdvanceTubeTo, AdvancesTheCheckpointAsTheUninterruptedGeneratorWould) {
  const Scenario s = Scenario2d();
  const TubeStage stage(s);
  const TrackerOutput no_obstacles;
  const TubeState ck{3.0, V2(0.4, 0.3)};
  const TubeState advanced = AdvanceTubeTo(stage, ck, 4.5, no_obstacles, s.sim.dt);
  const TubeState reference = Uninterrupted(stage, ck, 4.5, s.sim.dt, no_obstacles);
  EXPECT_DOUBLE_EQ(advanced.t, 4.5);
  EXPECT_NEAR((advanced.center - reference.center).norm(), 0.0, 1e-9);
  // It moved (towards the target), and no faster than the goal gain k1 allows (|gamma| < 1).
  const double moved = (advanced.center - ck.center).norm();
  EXPECT_GT(moved, 0.0);
  EXPECT_LE(moved, s.tube.k1 * 1.5 + 1e-12);
}

TEST(AdvanceTubeTo, EndsExactlyAtThePlantsTimeWithAShorterLastStep) {
  const Scenario s = Scenario2d();
  const TubeStage stage(s);
  const TubeState ck{1.0, V2(0.1, 0.0)};
  const TubeState advanced = AdvanceTubeTo(stage, ck, 1.0025, TrackerOutput{}, 0.001);
  EXPECT_DOUBLE_EQ(advanced.t, 1.0025);
  EXPECT_EQ(AdvanceTubeTo(stage, ck, 1.0, TrackerOutput{}, 0.001).center, ck.center);
}

TEST(AdvanceTubeTo, RefusesATimeBeforeTheCheckpointAndANonPositiveStep) {
  const Scenario s = Scenario2d();
  const TubeStage stage(s);
  const TubeState ck{1.0, V2(0.1, 0.0)};
  EXPECT_THROW(AdvanceTubeTo(stage, ck, 0.5, TrackerOutput{}, 0.001), std::logic_error);
  EXPECT_THROW(AdvanceTubeTo(stage, ck, 2.0, TrackerOutput{}, 0.0), std::logic_error);
}

TEST(ResumeTube, ResumesFromARecentCheckpointWhoseTubeHoldsTheRobot) {
  const Scenario s = Scenario2d();
  const TubeStage stage(s);
  const TubeState ck{3.0, V2(0.4, 0.3)};
  const Vec x = V2(0.45, 0.3);  // braked near the centre
  const TubeResume r = ResumeTube(stage, ck, 3.8, x, TrackerOutput{}, s.sim.dt, 10.0);
  EXPECT_TRUE(r.from_checkpoint) << r.refusal;
  EXPECT_EQ(r.refusal, "");
  EXPECT_NEAR((r.state.center - AdvanceTubeTo(stage, ck, 3.8, {}, s.sim.dt).center).norm(), 0.0,
              1e-12);
  EXPECT_DOUBLE_EQ(r.state.t, 3.8);
}

// The case study's generator resuming `checkpoint` at the plant's time t with the robot at x (no
// obstacles, the scenario's dt, checkpoints at most `limit` s old).
TubeResume Resume(const std::optional<TubeState>& checkpoint, double t, const Vec& x,
                  double limit) {
  static const Scenario s = Scenario2d();
  static const TubeStage stage(s);
  return ResumeTube(stage, checkpoint, t, x, TrackerOutput{}, s.sim.dt, limit);
}

// Refused: the tube restarts centred on the robot, and the refusal says `why`.
void ExpectRefused(const TubeResume& r, const Vec& x, const std::string& why) {
  EXPECT_FALSE(r.from_checkpoint);
  EXPECT_EQ(r.state.center, x);
  EXPECT_NE(r.refusal.find(why), std::string::npos) << r.refusal;
}

TEST(ResumeTube, FallsBackToTheCentreOnTheRobotWithoutACheckpoint) {
  const Vec x = V2(0.45, 0.3);
  const TubeResume r = Resume(std::nullopt, 3.8, x, 10.0);
  ExpectRefused(r, x, "no checkpoint");
  EXPECT_EQ(r.refusal, "no checkpoint");
  EXPECT_DOUBLE_EQ(r.state.t, 3.8);
}

TEST(ResumeTube, RefusesACheckpointLaterThanThePlantsTime) {
  const Vec x = V2(0.45, 0.3);
  ExpectRefused(Resume(TubeState{5.0, V2(0.4, 0.3)}, 3.8, x, 10.0), x, "later than the plant's");
}

TEST(ResumeTube, RefusesACheckpointOlderThanTheLimit) {
  const Vec x = V2(0.45, 0.3);
  ExpectRefused(Resume(TubeState{1.0, V2(0.4, 0.3)}, 3.8, x, 2.0), x, "older than 2");
}

TEST(ResumeTube, RefusesACheckpointWhoseAdvancedTubeLeavesTheRobotOutside) {
  const Vec x = V2(0.4 + 2.0 * Scenario2d().tube.r_max, 0.3);
  ExpectRefused(Resume(TubeState{3.0, V2(0.4, 0.3)}, 3.1, x, 10.0), x, "outside its radius");
}

TEST(ResumeTube, RefusesACheckpointOfAnotherDimensionOrNotFinite) {
  const Vec x = V2(0.45, 0.3);
  Vec three(3);
  three << 0.4, 0.3, 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const TubeState& ck :
       {TubeState{3.0, three}, TubeState{3.0, V2(nan, 0.3)}, TubeState{nan, V2(0.4, 0.3)}}) {
    EXPECT_FALSE(Resume(ck, 3.1, x, 10.0).from_checkpoint) << ck.t << " " << ck.center.transpose();
  }
}

}  // namespace
}  // namespace stt
