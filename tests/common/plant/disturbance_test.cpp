// The seeded disturbance: bounded, reproducible, seed-dependent, smooth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

Vec Bound3() {
  Vec b(3);
  b << 0.1, 0.25, 0.05;
  return b;
}

TEST(Disturbance, StaysWithinItsBoundForManyRandomTimesAndSeeds) {
  const Vec bound = Bound3();
  for (std::uint64_t seed : {0ULL, 1ULL, 7ULL, 42ULL, 0x8000000000000005ULL}) {
    const Disturbance d(bound, seed);
    std::mt19937_64 engine(seed + 1000);
    std::uniform_real_distribution<double> time(0.0, 1.0e5);  // s
    Vec largest = Vec::Zero(3);
    for (int k = 0; k < 100000; ++k) {
      const Vec value = d(time(engine));
      ASSERT_EQ(value.size(), 3);
      for (int i = 0; i < 3; ++i) {
        ASSERT_LE(std::abs(value(i)), bound(i)) << "seed " << seed << " axis " << i;
        largest(i) = std::max(largest(i), std::abs(value(i)));
      }
    }
    // Not trivially small either: the peaks come close to the bound over 1e5 samples.
    for (int i = 0; i < 3; ++i) EXPECT_GT(largest(i), 0.5 * bound(i)) << "seed " << seed;
  }
}

TEST(Disturbance, SameSeedGivesTheSameSignal) {
  const Disturbance a(Bound3(), 7);
  const Disturbance b(Bound3(), 7);
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.37 * k;
    EXPECT_EQ(a(t), b(t)) << "t = " << t;  // bit-identical
  }
}

TEST(Disturbance, DifferentSeedsGiveDifferentSignals) {
  const Disturbance a(Bound3(), 7);
  const Disturbance b(Bound3(), 8);
  double largest_difference = 0.0;
  for (int k = 0; k < 1000; ++k) {
    largest_difference =
        std::max(largest_difference, (a(0.5 * k) - b(0.5 * k)).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest_difference, 0.01);  // bound entries are 0.05 .. 0.25
}

TEST(Disturbance, ChangesNoFasterThanItsHighestFrequencyAllows) {
  // Frequencies are in [0.05, 0.5] rad/s, so |d_i'(t)| <= 0.5 bound_i.
  const Vec bound = Bound3();
  const Disturbance d(bound, 3);
  const double h = 1e-3;  // s
  for (int k = 0; k < 10000; ++k) {
    const double t = 0.731 * k;
    const Vec slope = (d(t + h) - d(t)) / h;
    for (int i = 0; i < 3; ++i) ASSERT_LE(std::abs(slope(i)), 0.5 * bound(i) * (1.0 + 1e-6));
  }
}

TEST(Disturbance, ZeroBoundGivesZero) {
  const Disturbance d(Vec::Zero(2), 11);
  EXPECT_EQ(d(12.5), Vec::Zero(2));
}

TEST(Disturbance, DefaultConstructedHasNoComponents) {
  const Disturbance d;
  EXPECT_EQ(d(1.0).size(), 0);
}

TEST(Disturbance, RejectsANegativeBoundNamingIt) {
  Vec bound(2);
  bound << 0.1, -0.375;
  try {
    const Disturbance d(bound, 1);
    FAIL() << "accepted a negative bound";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-0.375"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stt::plant
