#include "stt/tube_extrapolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stt/feasibility.hpp"
#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MakeObstacle;
using test::MobileRobot2DTube;
using test::V2;

// A tube sample at time t: centre, centre rate, radius and radius rate.
TubeSample Sample(double t, const Vec& center, const Vec& center_rate, double radius,
                  double radius_rate = 0.0) {
  TubeSample s;
  s.t = t;
  s.center = center;
  s.center_rate = center_rate;
  s.radius = radius;
  s.radius_rate = radius_rate;
  return s;
}

Vec RandomVector(std::mt19937_64& rng, int n, double max_norm) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = g(rng);
  return v * (max_norm * u(rng) / v.norm());
}

TEST(ExtrapolateTube, MovesTheCentreAndRadiusAlongTheirRatesToTheStateTime) {
  TubeSample s = Sample(1.0, V2(1.0, 2.0), V2(0.1, -0.2), 0.4, -0.05);
  const TubeAtTime out = ExtrapolateTube(s, 1.01, 0.05, 0.1);
  ASSERT_TRUE(out.fresh);
  EXPECT_DOUBLE_EQ(out.age_s, 1.01 - 1.0);
  EXPECT_DOUBLE_EQ(out.sample.t, 1.01);
  EXPECT_NEAR(out.sample.center[0], 1.001, 1e-15);
  EXPECT_NEAR(out.sample.center[1], 1.998, 1e-15);
  EXPECT_NEAR(out.sample.radius, 0.3995, 1e-15);
  EXPECT_EQ(out.sample.center_rate, s.center_rate);  // rates are those of the sample
}

TEST(ExtrapolateTube, KeepsTheRadiusAtItsFloor) {
  TubeSample s = Sample(0.0, V2(0.0, 0.0), V2(0.0, 0.0), 0.2, -10.0);
  const TubeAtTime out = ExtrapolateTube(s, 0.05, 0.05, 0.15);
  ASSERT_TRUE(out.fresh);
  EXPECT_DOUBLE_EQ(out.sample.radius, 0.15);
}

TEST(ExtrapolateTube, AnOlderSampleThanTheAgeLimitIsNotFresh) {
  TubeSample s = Sample(0.0, V2(0.0, 0.0), V2(1.0, 0.0), 0.2);
  EXPECT_TRUE(ExtrapolateTube(s, 0.05, 0.05, 0.1).fresh);
  EXPECT_FALSE(ExtrapolateTube(s, 0.0501, 0.05, 0.1).fresh);
  EXPECT_FALSE(ExtrapolateTube(s, -0.0501, 0.05, 0.1).fresh);  // a sample from the future too
  const TubeAtTime stale = ExtrapolateTube(s, 1.0, 0.05, 0.1);
  EXPECT_EQ(stale.sample.center, s.center);  // unchanged: the caller brakes
  EXPECT_DOUBLE_EQ(stale.age_s, 1.0);
}

TEST(ExtrapolateTube, ANonFiniteSampleIsNotFresh) {
  TubeSample s = Sample(0.0, V2(0.0, 0.0), V2(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.2);
  EXPECT_FALSE(ExtrapolateTube(s, 0.001, 0.05, 0.1).fresh);
  s.center_rate = V2(0.0, 0.0);
  s.radius_rate = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ExtrapolateTube(s, 0.001, 0.05, 0.1).fresh);
}

// Property: for any tube whose centre and radius move at most c_bar and r_bar (Lemma
// lem:STT_bound) and whose radius stays >= r_floor, the extrapolation of its sample at t_s to
// t_x is within 2 c_bar |age| of the true centre and 2 r_bar |age| of the true radius, and it
// moves the centre by at most c_bar |age| from the held sample (no jump).
TEST(ExtrapolateTube, ErrorIsBoundedByTheRateBoundsTimesTheAgeForRandomTubes) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double max_age = 0.05;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = trial % 2 == 0 ? 2 : 3;
    const double c_bar = 0.01 + u(rng);
    const double r_bar = c_bar + u(rng);
    const double r_floor = 0.05 + 0.2 * u(rng);
    // A true tube: piecewise-constant rates on a random grid within the bounds.
    const int pieces = 1 + static_cast<int>(u(rng) * 5);
    const double t_s = 10.0 * u(rng);
    const double age = (2.0 * u(rng) - 1.0) * max_age;
    const double t_x = t_s + age;
    TubeSample s;
    s.t = t_s;
    s.center = RandomVector(rng, n, 5.0);
    s.center_rate = RandomVector(rng, n, c_bar);
    s.radius = r_floor + u(rng);
    s.radius_rate = (2.0 * u(rng) - 1.0) * r_bar;
    Vec c_true = s.center;
    double r_true = s.radius;
    double left = age;
    for (int p = 0; p < pieces; ++p) {
      const double h = p + 1 == pieces ? left : left * u(rng);
      // The first piece starts with the sample's own rates (the sample is of this tube).
      const Vec c_dot = p == 0 ? s.center_rate : RandomVector(rng, n, c_bar);
      const double r_dot = p == 0 ? s.radius_rate : (2.0 * u(rng) - 1.0) * r_bar;
      c_true += h * c_dot;
      r_true = std::max(r_true + h * r_dot, r_floor);  // a true radius never below the floor
      left -= h;
    }
    const TubeAtTime out = ExtrapolateTube(s, t_x, max_age, r_floor);
    ASSERT_TRUE(out.fresh) << "trial " << trial;
    const double a = std::abs(age);
    const double rounding = 1e-12;
    EXPECT_LE((out.sample.center - c_true).norm(), 2.0 * c_bar * a + rounding) << trial;
    EXPECT_LE(std::abs(out.sample.radius - r_true), 2.0 * r_bar * a + rounding) << trial;
    EXPECT_LE((out.sample.center - s.center).norm(), c_bar * a + rounding) << trial;
    EXPECT_LE(std::abs(out.sample.radius - s.radius), r_bar * a + rounding) << trial;
    EXPECT_GE(out.sample.radius, r_floor);
  }
}

// The same along the 2-D case study's own tube near an obstacle: a sample extrapolated by up to
// 50 steps stays within 2 c_bar and 2 r_bar times the age of the sample evaluated there.
TEST(ExtrapolateTube, TracksTheCaseStudyTubeWithinTheCertificateRatesTimesTheAge) {
  const TubeParameters p = MobileRobot2DTube();
  const TubeGenerator tube(p);
  const double v_o = 0.02;
  const TubeRateBounds rates = ComputeTubeRateBounds(p.k1, p.k2, p.k3, v_o);
  const std::vector<Obstacle> obstacles = {MakeObstacle(0, V2(1.2, 1.0), 0.3, V2(-v_o, 0.0))};
  const double dt = 0.001;
  std::vector<TubeSample> samples;
  TubeState state = tube.initial_state();
  for (int k = 0; k < 4000; ++k) {
    std::vector<Obstacle> moved = obstacles;
    moved[0].center += state.t * moved[0].velocity;
    samples.push_back(tube.evaluate(state, moved));
    state = tube.advance(state, samples.back(), dt);
  }
  double worst = 0.0;
  for (std::size_t k = 0; k + 50 < samples.size(); k += 7) {
    for (int m : {1, 5, 20, 50}) {
      const TubeSample& truth = samples[k + m];
      const TubeAtTime out = ExtrapolateTube(samples[k], truth.t, 0.05 + 1e-12, 1e-3);
      ASSERT_TRUE(out.fresh);
      const double a = truth.t - samples[k].t;
      EXPECT_LE((out.sample.center - truth.center).norm(), 2.0 * rates.center_rate * a + 1e-12);
      EXPECT_LE(std::abs(out.sample.radius - truth.radius), 2.0 * rates.radius_rate * a + 1e-12);
      worst = std::max(worst, (out.sample.center - truth.center).norm() / (rates.center_rate * a));
    }
  }
  EXPECT_GT(worst, 0.0);  // the case actually curves the centre
}

}  // namespace
}  // namespace stt
