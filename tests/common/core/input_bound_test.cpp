#include "stt/input_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace stt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec V(std::initializer_list<double> values) {
  Vec v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(TauRatio, IsTheLargestShareOfTheBoundOverTheAxesByHand) {
  EXPECT_DOUBLE_EQ(TauRatio(V({6.5, -13.0}), V({13.0, 26.0})), 0.5);
  EXPECT_DOUBLE_EQ(TauRatio(V({-3.0, 1.0, 0.5}), V({2.0, 4.0, 0.1})), 5.0);
  EXPECT_EQ(TauRatio(Vec(0), Vec(0)), 0.0);
}

TEST(TauRatio, IsNaNForANaNComponentOrTheWrongLengthWhateverComesFirst) {
  EXPECT_TRUE(std::isnan(TauRatio(V({kNaN, 20.0}), V({1.0, 1.0}))));
  EXPECT_TRUE(std::isnan(TauRatio(V({20.0, kNaN}), V({1.0, 1.0}))));  // std::max kept 20 here
  EXPECT_TRUE(std::isnan(TauRatio(V({0.5, 0.5, 0.5}), V({1.0, 1.0}))));
  EXPECT_TRUE(std::isnan(TauRatio(Vec(0), V({1.0, 1.0}))));
  EXPECT_EQ(TauRatio(V({-kInf, 0.0}), V({1.0, 1.0})), kInf);
}

TEST(WorseTauRatio, KeepsANaNFromEitherSide) {
  EXPECT_EQ(WorseTauRatio(0.2, 0.7), 0.7);
  EXPECT_EQ(WorseTauRatio(0.7, 0.2), 0.7);
  EXPECT_TRUE(std::isnan(WorseTauRatio(kNaN, 0.7)));
  EXPECT_TRUE(std::isnan(WorseTauRatio(0.7, kNaN)));
}

TEST(WithinInputBound, AllowsTheOneRelativeToleranceAndNothingMore) {
  EXPECT_TRUE(WithinInputBound(1.0));
  EXPECT_TRUE(WithinInputBound(1.0 + kInputBoundTolerance));
  EXPECT_FALSE(WithinInputBound(1.0 + 2.0 * kInputBoundTolerance));
  EXPECT_FALSE(WithinInputBound(kNaN));
  EXPECT_FALSE(WithinInputBound(kInf));
}

TEST(CheckCommand, RefusesNonFiniteWrongLengthAndBeyondTheBoundCommands) {
  const Vec tau_max = V({13.0, 13.0});
  EXPECT_EQ(CheckCommand(V({13.0, -13.0}), tau_max), CommandCheck::kOk);
  EXPECT_EQ(CheckCommand(V({13.0 * (1.0 + 0.5e-9), 0.0}), tau_max), CommandCheck::kOk);
  EXPECT_EQ(CheckCommand(V({13.1, 0.0}), tau_max), CommandCheck::kOutOfRange);
  EXPECT_EQ(CheckCommand(V({kNaN, 0.0}), tau_max), CommandCheck::kNonFinite);
  EXPECT_EQ(CheckCommand(V({kInf, 0.0}), tau_max), CommandCheck::kNonFinite);
  EXPECT_EQ(CheckCommand(Vec::Zero(3), tau_max), CommandCheck::kWrongLength);
  EXPECT_STREQ(ToString(CommandCheck::kOutOfRange), "beyond tau_max");
}

// Property, over random tau vectors of random length with NaN, +-inf, values at, just above and
// far beyond the bound: the ratio is the largest |tau_i| / tau_max_i (NaN if any is NaN); the
// check accepts exactly the finite commands of the right length whose ratio is within the bound;
// a ratio is within the bound exactly when every axis is within its own bound.
TEST(TheInputBound, CheckAndRatioAgreeOnAHundredThousandRandomCommands) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> length(1, kMaxDimension);
  const double specials[] = {kNaN, kInf, -kInf, 0.0, -0.0};
  int refused = 0, non_finite = 0, beyond = 0;
  for (int draw = 0; draw < 100000; ++draw) {
    const int n = length(rng);
    Vec tau_max(n), tau(n);
    for (int i = 0; i < n; ++i) {
      tau_max[i] = std::pow(10.0, -3.0 + 6.0 * u(rng));
      const double pick = u(rng);
      const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
      if (pick < 0.03) {
        tau[i] = specials[static_cast<int>(5.0 * u(rng)) % 5];
      } else if (pick < 0.13) {  // at the bound, within or beyond the tolerance by a little
        tau[i] = sign * tau_max[i] * (1.0 + kInputBoundTolerance * 4.0 * (u(rng) - 0.5));
      } else if (pick < 0.16) {
        tau[i] = sign * tau_max[i] * (1.0 + 10.0 * u(rng));
      } else {
        tau[i] = sign * tau_max[i] * u(rng);
      }
    }
    const bool wrong_length = draw % 97 == 0;
    const Vec bound = wrong_length ? Vec(tau_max.head(n - 1)) : tau_max;
    const double ratio = TauRatio(tau, bound);
    const CommandCheck check = CheckCommand(tau, bound);
    if (wrong_length) {
      ASSERT_TRUE(std::isnan(ratio)) << "draw " << draw;
      ASSERT_EQ(check, CommandCheck::kWrongLength) << "draw " << draw;
      continue;
    }
    bool any_nan = false, every_axis_within = true;
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
      const double share = std::fabs(tau[i]) / tau_max[i];
      any_nan = any_nan || std::isnan(share);
      if (share > largest) largest = share;
      every_axis_within =
          every_axis_within && std::fabs(tau[i]) <= tau_max[i] * (1.0 + kInputBoundTolerance);
    }
    if (any_nan) {
      ASSERT_TRUE(std::isnan(ratio)) << "draw " << draw;
    } else {
      ASSERT_EQ(ratio, largest) << "draw " << draw;
    }
    ASSERT_EQ(check == CommandCheck::kOk, tau.allFinite() && WithinInputBound(ratio))
        << "draw " << draw;
    if (tau.allFinite()) {
      // Per axis and through the ratio: the same verdict up to one rounding at the tolerance.
      const bool near_edge = std::fabs(ratio - (1.0 + kInputBoundTolerance)) < 1e-15;
      if (!near_edge) {
        ASSERT_EQ(WithinInputBound(ratio), every_axis_within) << "draw " << draw;
      }
      ASSERT_EQ(check == CommandCheck::kOutOfRange, !WithinInputBound(ratio)) << "draw " << draw;
    } else {
      ASSERT_EQ(check, CommandCheck::kNonFinite) << "draw " << draw;
      ++non_finite;
    }
    refused += check != CommandCheck::kOk;
    beyond += check == CommandCheck::kOutOfRange;
  }
  // The draws reach every branch.
  EXPECT_GT(non_finite, 1000);
  EXPECT_GT(beyond, 10000);
  EXPECT_LT(refused, 90000);
}

}  // namespace
}  // namespace stt
