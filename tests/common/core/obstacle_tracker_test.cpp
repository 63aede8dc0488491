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
