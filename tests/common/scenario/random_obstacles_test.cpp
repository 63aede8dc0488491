// InitialObstacles: the explicit list, then seeded random obstacles that respect the radius
// range, the region, the speed bound and the keep-out balls around S and T centres.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenario_test_data.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

// A scenario of dimension n with `count` random obstacles drawn with `seed`.
Scenario RandomScenario(int n, int count, std::uint64_t seed) {
  Scenario s = ParseScenario(n == 2 ? test::kValid2d : test::kValid3dRtStt);
  s.obstacles.speed_bound = 0.025;
  RandomObstacles& r = *s.obstacles.random;
  r.count = count;
  r.seed = seed;
  r.radius_min = 0.1;
  r.radius_max = 0.25;
  r.region_min = Vec::Constant(n, -1.0);
  r.region_max = Vec::Constant(n, 4.0);
  return s;
}

struct RandomCase {
  int dimension;
  std::uint64_t seed;
};

class RandomObstaclesFor : public ::testing::TestWithParam<RandomCase> {};

TEST_P(RandomObstaclesFor, RespectCountRadiusRegionSpeedAndKeepOut) {
  const RandomCase& c = GetParam();
  constexpr int kCount = 300;
  const Scenario s = RandomScenario(c.dimension, kCount, c.seed);
  const std::vector<Obstacle> obstacles = InitialObstacles(s);
  const std::size_t explicit_count = s.obstacles.list.size();
  ASSERT_EQ(obstacles.size(), explicit_count + kCount);

  const RandomObstacles& r = *s.obstacles.random;
  const double keep_out = s.tube.r_max + s.tube.r_min;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    EXPECT_EQ(o.id, static_cast<std::int32_t>(k));
    EXPECT_EQ(o.members, 1);
    ASSERT_EQ(o.center.size(), c.dimension);
    ASSERT_EQ(o.velocity.size(), c.dimension);
    if (k < explicit_count) {
      EXPECT_EQ(o.center, s.obstacles.list[k].center);
      EXPECT_EQ(o.velocity, s.obstacles.list[k].velocity);
      EXPECT_EQ(o.radius, s.obstacles.list[k].radius);
      continue;
    }
    EXPECT_GE(o.radius, r.radius_min);
    EXPECT_LE(o.radius, r.radius_max);
    EXPECT_LE(o.velocity.norm(), s.obstacles.speed_bound);  // exactly, no tolerance
    for (int i = 0; i < c.dimension; ++i) {
      EXPECT_GE(o.center(i), r.region_min(i));
      EXPECT_LE(o.center(i), r.region_max(i));
    }
    EXPECT_GT((o.center - s.initial_set.center).norm(), o.radius + keep_out) << "obstacle " << k;
    EXPECT_GT((o.center - s.target_set.center).norm(), o.radius + keep_out) << "obstacle " << k;
  }
}

TEST_P(RandomObstaclesFor, AreTheSameForTheSameSeed) {
  const RandomCase& c = GetParam();
  const Scenario s = RandomScenario(c.dimension, 50, c.seed);
  const std::vector<Obstacle> a = InitialObstacles(s);
  const std::vector<Obstacle> b = InitialObstacles(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].id, b[k].id);
    EXPECT_EQ(a[k].center, b[k].center);
    EXPECT_EQ(a[k].velocity, b[k].velocity);
    EXPECT_EQ(a[k].radius, b[k].radius);
  }
}

TEST_P(RandomObstaclesFor, DifferForADifferentSeed) {
  const RandomCase& c = GetParam();
  const Scenario s = RandomScenario(c.dimension, 50, c.seed);
  const Scenario other = RandomScenario(c.dimension, 50, c.seed + 1);
  const std::vector<Obstacle> a = InitialObstacles(s);
  const std::vector<Obstacle> b = InitialObstacles(other);
  ASSERT_EQ(a.size(), b.size());
  int same = 0;
  for (std::size_t k = s.obstacles.list.size(); k < a.size(); ++k) {
    if (a[k].center == b[k].center || a[k].radius == b[k].radius) ++same;
  }
  EXPECT_EQ(same, 0);
}

const RandomCase kRandomCases[] = {{2, 0}, {2, 1}, {2, 3}, {2, 42},   {2, 18446744073709551615u},
                                   {3, 0}, {3, 7}, {3, 9}, {3, 12345}};

INSTANTIATE_TEST_SUITE_P(Seeds, RandomObstaclesFor, ::testing::ValuesIn(kRandomCases),
                         [](const ::testing::TestParamInfo<RandomCase>& param_info) {
                           return std::to_string(param_info.param.dimension) + "d_seed_" +
                                  std::to_string(param_info.param.seed);
                         });

// With speed uniform and independent of a direction uniform on the circle / sphere, each axis
// carries 1/n of E|v|^2 and every axis has zero mean.
TEST(RandomObstacleVelocities, HaveUniformlyDistributedDirections) {
  for (const int n : {2, 3}) {
    constexpr int kCount = 20000;
    Scenario s = RandomScenario(n, kCount, 2024);
    s.obstacles.list.clear();
    const std::vector<Obstacle> obstacles = InitialObstacles(s);
    Vec mean = Vec::Zero(n);
    Vec square = Vec::Zero(n);
    double total = 0.0;
    for (const Obstacle& o : obstacles) {
      mean += o.velocity;
      square += o.velocity.cwiseProduct(o.velocity);
      total += o.velocity.squaredNorm();
    }
    for (int i = 0; i < n; ++i) {
      // Tolerances are several standard errors for 20000 samples.
      EXPECT_NEAR(mean(i) / kCount, 0.0, 0.02 * s.obstacles.speed_bound) << "n=" << n;
      EXPECT_NEAR(square(i) / total, 1.0 / n, 0.02) << "n=" << n << " axis " << i;
    }
  }
}

// Closest surface gap of two constant-velocity balls over [0, horizon], by dense sampling (the
// generator uses the closed form; this checks it independently).
double SampledClosestGap(const Obstacle& a, const Obstacle& b, double horizon) {
  double gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4000; ++i) {
    const double t = horizon * i / 4000.0;
    gap = std::min(gap, ((a.center + t * a.velocity) - (b.center + t * b.velocity)).norm() -
                            a.radius - b.radius);
  }
  return gap;
}

TEST(RandomObstacles, KeepTheirMinGapOverTheWholeGapHorizon) {
  for (int n : {2, 3}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Scenario s = RandomScenario(n, 12, seed);
      s.obstacles.random->region_min = Vec::Constant(n, -4.0);
      s.obstacles.random->region_max = Vec::Constant(n, 8.0);
      s.obstacles.random->min_gap = 1.0;
      s.obstacles.random->gap_horizon = 300.0;
      const std::vector<Obstacle> o = InitialObstacles(s);
      const std::size_t explicit_count = s.obstacles.list.size();  // not redrawn: skip their pairs
      ASSERT_EQ(o.size(), explicit_count + 12u);
      for (std::size_t b = explicit_count; b < o.size(); ++b) {
        for (std::size_t a = 0; a < b; ++a) {
          EXPECT_GE(SampledClosestGap(o[a], o[b], 300.0), 1.0 - 1e-9)
              << "n " << n << " seed " << seed << " obstacles " << a << ", " << b;
        }
      }
    }
  }
}

TEST(RandomObstacles, WithTheGapAtTimeZeroOnlyCanComeCloserLater) {
  // The point of gap_horizon: without it the same field crowds within the horizon.
  int closer = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s = RandomScenario(2, 12, seed);
    s.obstacles.random->region_min = Vec::Constant(2, -4.0);
    s.obstacles.random->region_max = Vec::Constant(2, 8.0);
    s.obstacles.random->min_gap = 1.0;
    const std::vector<Obstacle> o = InitialObstacles(s);
    for (std::size_t a = 0; a < o.size(); ++a) {
      for (std::size_t b = a + 1; b < o.size(); ++b) {
        if (SampledClosestGap(o[a], o[b], 300.0) < 1.0) ++closer;
      }
    }
  }
  EXPECT_GT(closer, 0);
}

TEST(RandomObstacles, WithZeroSpeedBoundStandStill) {
  Scenario s = RandomScenario(2, 30, 5);
  s.obstacles.speed_bound = 0.0;
  for (const Obstacle& o : InitialObstacles(s)) {
    if (o.id >= static_cast<std::int32_t>(s.obstacles.list.size())) {
      EXPECT_EQ(o.velocity.norm(), 0.0);
    }
  }
}

TEST(RandomObstacles, WithAFixedRadiusAllHaveThatRadius) {
  Scenario s = RandomScenario(3, 40, 5);
  s.obstacles.random->radius_min = 0.2;
  s.obstacles.random->radius_max = 0.2;
  const std::vector<Obstacle> obstacles = InitialObstacles(s);
  for (std::size_t k = s.obstacles.list.size(); k < obstacles.size(); ++k) {
    EXPECT_EQ(obstacles[k].radius, 0.2);
  }
}

TEST(RandomObstacles, ThatCannotBePlacedOutsideTheKeepOutBallsAreAnError) {
  Scenario s = RandomScenario(2, 3, 1);
  // The whole region lies within r_max + r_min of the initial centre (0, -0.3).
  s.obstacles.random->region_min = (Vec(2) << -0.1, -0.4).finished();
  s.obstacles.random->region_max = (Vec(2) << 0.1, -0.2).finished();
  try {
    InitialObstacles(s);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "obstacles.random");
    EXPECT_NE(std::string(e.what()).find("10000 draws"), std::string::npos) << e.what();
  }
}

TEST(RandomObstacles, FromAHandBuiltScenarioWithANegativeSpeedBoundAreAnError) {
  Scenario s = RandomScenario(2, 3, 1);
  s.obstacles.speed_bound = -1.0;
  try {
    InitialObstacles(s);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "obstacles.speed_bound");
  }
}

TEST(RandomObstacles, WithZeroCountGiveOnlyTheExplicitList) {
  Scenario s = RandomScenario(2, 0, 1);
  EXPECT_EQ(InitialObstacles(s).size(), s.obstacles.list.size());
}

TEST(RandomObstacles, FromTheScenarioFileUseItsSeedAndRange) {
  const Scenario s = ParseScenario(test::kValid2d);
  const std::vector<Obstacle> obstacles = InitialObstacles(s);
  ASSERT_EQ(obstacles.size(), 22u);  // 2 explicit + 20 random
  EXPECT_EQ(obstacles[2].id, 2);
  for (std::size_t k = 2; k < obstacles.size(); ++k) {
    EXPECT_GE(obstacles[k].radius, 0.1);
    EXPECT_LE(obstacles[k].radius, 0.25);
  }
}

}  // namespace
}  // namespace stt
