#include "stt/obstacle_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::V2;

TrackerParameters Params(double noise) {
  TrackerParameters p;
  p.position_noise = noise;
  p.acceleration_noise = 0.01;
  p.sigma_inflation = 3.0;
  p.speed_bound = 0.05;
  p.acting_radius = 0.5;
  return p;
}

TEST(ObstacleTracker, ReproducesExactMeasurementsWhenTheSensorHasNoNoise) {
  const ObstacleTracker tracker(2, Params(0.0));
  TrackerState s;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.01 * k;
    s = tracker.update(s, {ObstacleMeasurement{3, t, V2(1.0 + 0.02 * t, 2.0), 0.2}});
  }
  const TrackerOutput out = tracker.estimates(s, 0.99);
  ASSERT_EQ(out.estimates.size(), 1u);
  EXPECT_NEAR((out.estimates[0].center - V2(1.0 + 0.02 * 0.99, 2.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.estimates[0].radius, 0.2, 1e-4);
  EXPECT_NEAR(out.estimates[0].velocity[0], 0.02, 1e-3);
}

// Soundness: the inflated estimate must contain the true ball almost always (3 sigma), with
// noisy measurements of an obstacle moving at constant velocity.
TEST(ObstacleTracker, InflatedEstimatesContainTheTrueObstacleDespiteNoise) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.0, 0.02);
  const ObstacleTracker tracker(2, Params(0.02));
  TrackerState s;
  int contained = 0;
  const int steps = 20000;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.001 * k;
    const Vec truth = V2(0.5 + 0.03 * t, -0.2 - 0.01 * t);
    s = tracker.update(s, {ObstacleMeasurement{0, t, truth + V2(noise(rng), noise(rng)), 0.2}});
    const Obstacle est = tracker.estimates(s, t).estimates.at(0);
    contained += (est.center - truth).norm() + 0.2 <= est.radius;
  }
  EXPECT_GE(contained, static_cast<int>(0.99 * steps));
}

TEST(ObstacleTracker, GrowsTheRadiusByTheSpeedBoundTimesTheAgeOfTheData) {
  const ObstacleTracker tracker(2, Params(0.0));
  TrackerState s = tracker.update({}, {ObstacleMeasurement{0, 0.0, V2(0.0, 0.0), 0.2}});
  const double fresh = tracker.estimates(s, 0.0).estimates.at(0).radius;
  const double stale = tracker.estimates(s, 2.0).estimates.at(0).radius;
  EXPECT_GE(stale - fresh, 0.05 * 2.0);
}

// The realtime tube generator uses estimates made for another time than the state's: an obstacle
// moving at the speed bound for that age, in any direction, stays inside the grown ball.
TEST(AgeEstimates, GrowsEveryBallByTheSpeedBoundTimesTheAgeSoItStillHoldsAMovingObstacle) {
  TrackerOutput made;
  made.estimates = {Obstacle{1, V2(0.0, 0.0), V2(0.01, 0.0), 0.2, 1},
                    Obstacle{4, V2(3.0, 1.0), V2(0.0, 0.0), 0.5, 2}};
  made.merges = 1;
  const double speed_bound = 0.05, age = 0.4;
  const TrackerOutput aged = AgeEstimates(made, age, speed_bound);
  ASSERT_EQ(aged.estimates.size(), 2u);
  EXPECT_EQ(aged.merges, 1);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(aged.estimates[i].id, made.estimates[i].id);
    EXPECT_EQ(aged.estimates[i].members, made.estimates[i].members);
    EXPECT_EQ(aged.estimates[i].center, made.estimates[i].center);
    EXPECT_DOUBLE_EQ(aged.estimates[i].radius, made.estimates[i].radius + speed_bound * age);
  }
  // The true obstacle inside the estimate's ball, then moving at the bound for `age`.
  const Vec moved = made.estimates[0].center + V2(0.2, 0.0) + speed_bound * age * V2(0.6, 0.8);
  EXPECT_LE((moved - aged.estimates[0].center).norm(), aged.estimates[0].radius + 1e-12);
  EXPECT_DOUBLE_EQ(AgeEstimates(made, 0.0, speed_bound).estimates[1].radius, 0.5);
}

TEST(AgeEstimates, RefusesANegativeOrNonFiniteAgeOrSpeedBound) {
  const TrackerOutput none;
  EXPECT_THROW(AgeEstimates(none, -1e-3, 0.05), std::invalid_argument);
  EXPECT_THROW(AgeEstimates(none, std::numeric_limits<double>::infinity(), 0.05),
               std::invalid_argument);
  EXPECT_THROW(AgeEstimates(none, 0.1, -0.05), std::invalid_argument);
  EXPECT_THROW(AgeEstimates(none, 0.1, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

// One estimate (id 2, one member) at rest at (1, 0), radius 0.3.
TrackerOutput OneEstimateAtRest() {
  TrackerOutput made;
  made.estimates = {Obstacle{2, V2(1.0, 0.0), V2(0.0, 0.0), 0.3, 1}};
  return made;
}

// Grown by the limit's worth of motion, not the age's: the balls stay constant per batch.
TEST(EstimatesAt, UsesEstimatesWithinTheAgeLimitEitherSideGrownByTheLimitsMotion) {
  const TrackerOutput made = OneEstimateAtRest();
  const EstimatesAtTime older = EstimatesAt(made, 4.0, 4.03, 0.05, 0.1);
  EXPECT_TRUE(older.fresh);
  EXPECT_NEAR(older.age_s, 0.03, 1e-12);
  EXPECT_NEAR(older.estimates.estimates.at(0).radius, 0.3 + 0.1 * 0.05, 1e-12);
  const EstimatesAtTime newer = EstimatesAt(made, 4.03, 4.0, 0.05, 0.1);  // made after the state
  EXPECT_TRUE(newer.fresh);
  EXPECT_NEAR(newer.age_s, 0.03, 1e-12);
  EXPECT_NEAR(newer.estimates.estimates.at(0).radius, 0.3 + 0.1 * 0.05, 1e-12);
  const EstimatesAtTime same = EstimatesAt(made, 4.0, 4.0, 0.05, 0.1);
  EXPECT_EQ(same.estimates.estimates.at(0).radius, older.estimates.estimates.at(0).radius);
  EXPECT_TRUE(EstimatesAt(made, 4.0, 4.05, 0.05, 0.1).fresh);  // the limit itself is in
  // The obstacle moving at the bound, in any direction, for any age within the limit.
  const Vec moved = V2(1.0, 0.0) + V2(0.3, 0.0) + 0.1 * 0.05 * V2(0.6, 0.8);
  EXPECT_LE((moved - same.estimates.estimates.at(0).center).norm(),
            same.estimates.estimates.at(0).radius + 1e-12);
}

TEST(EstimatesAt, RefusesEstimatesBeyondTheAgeLimitOrOfANonFiniteTime) {
  const TrackerOutput made = OneEstimateAtRest();
  const EstimatesAtTime stale = EstimatesAt(made, 4.0, 4.0501, 0.05, 0.1);
  EXPECT_FALSE(stale.fresh);
  EXPECT_NEAR(stale.age_s, 0.0501, 1e-12);
  EXPECT_EQ(stale.estimates.estimates.at(0).radius, 0.3);  // not passed off as usable
  EXPECT_FALSE(EstimatesAt(made, 4.0, 2.0, 0.05, 0.1).fresh);
  EXPECT_FALSE(EstimatesAt(made, std::numeric_limits<double>::quiet_NaN(), 4.0, 0.05, 0.1).fresh);
  EXPECT_FALSE(EstimatesAt(made, 4.0, std::numeric_limits<double>::infinity(), 1e9, 0.1).fresh);
}

TEST(ObstacleTracker, DropsAndCountsNonFiniteOrMisshapenMeasurements) {
  const ObstacleTracker tracker(2, Params(0.0));
  Vec three(3);
  three << 1, 2, 3;
  const TrackerState s = tracker.update(
      {}, {ObstacleMeasurement{0, 0.0, V2(std::nan(""), 0.0), 0.2},
           ObstacleMeasurement{1, 0.0, three, 0.2},
           ObstacleMeasurement{2, std::numeric_limits<double>::infinity(), V2(0, 0), 0.2},
           ObstacleMeasurement{3, 0.0, V2(1.0, 1.0), 0.2}});
  EXPECT_EQ(s.rejected, 3);
  EXPECT_EQ(s.tracks.size(), 1u);
}

// A huge finite time gap used to overflow the prediction (dt^3) into a NaN radius.
TEST(ObstacleTracker, DropsAndCountsMeasurementsBeyondTheMagnitudeBound) {
  const ObstacleTracker tracker(2, Params(0.0));
  const double big = 2.0 * kTrackerMaxMagnitude;
  const TrackerState s = tracker.update({}, {ObstacleMeasurement{0, 0.0, V2(1.0, 1.0), 0.2},
                                             ObstacleMeasurement{0, big, V2(1, 1), 0.2},
                                             ObstacleMeasurement{1, 0.0, V2(-big, 0.0), 0.2},
                                             ObstacleMeasurement{2, 0.0, V2(0.0, 0.0), big}});
  EXPECT_EQ(s.rejected, 3);
  ASSERT_EQ(s.tracks.size(), 1u);
  for (const Obstacle& o : tracker.estimates(s, kTrackerMaxMagnitude).estimates) {
    EXPECT_TRUE(std::isfinite(o.radius) && o.center.allFinite());
  }
}

TEST(ObstacleTracker, MergesEstimatesThatBreakAssumptionFour) {
  const ObstacleTracker tracker(2, Params(0.0));
  const TrackerState s = tracker.update({}, {ObstacleMeasurement{0, 0.0, V2(0.0, 0.0), 0.2},
                                             ObstacleMeasurement{1, 0.0, V2(0.8, 0.0), 0.2}});
  const TrackerOutput out = tracker.estimates(s, 0.0);
  EXPECT_EQ(out.merges, 1);
  ASSERT_EQ(out.estimates.size(), 1u);
  EXPECT_EQ(out.estimates[0].members, 2);
}

}  // namespace
}  // namespace stt
