#include "stt/bounded_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace stt {
namespace {

// Appendix A written literally, for comparison with the overflow-free implementation.
double PsiLiteral(double s, double a) {
  if (s <= -1.0) return -1.0;
  if (s >= 1.0) return 1.0;
  const double ea = std::exp(-1.0 / std::pow(s + 1.0, a));
  const double eb = std::exp(-1.0 / std::pow(1.0 - s, a));
  return 2.0 * ea / (ea + eb) - 1.0;
}

TEST(BoundedTransform, MatchesAppendixAFormulaAtHandPickedPoints) {
  const BoundedTransform psi(1.0);
  EXPECT_DOUBLE_EQ(psi.value(0.0), 0.0);
  // a = 1, s = 0.5: A = 1/1.5, B = 1/0.5 = 2, Psi = tanh((2 - 2/3)/2) = tanh(2/3).
  EXPECT_NEAR(psi.value(0.5), std::tanh(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(psi.value(0.5), 0.5827829453479101, 1e-12);
  for (double a : {0.5, 1.0, 2.0, 3.0}) {
    const BoundedTransform p(a);
    for (double s : {-0.9, -0.5, -0.1, 0.05, 0.3, 0.7, 0.95}) {
      EXPECT_NEAR(p.value(s), PsiLiteral(s, a), 1e-12) << "a = " << a << ", s = " << s;
    }
  }
}

TEST(BoundedTransform, IsExactlyPlusMinusOneOutsideTheOpenInterval) {
  const BoundedTransform psi(2.0);
  for (double s : {1.0, 1.0000001, 2.0, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(psi.value(s), 1.0);
    EXPECT_EQ(psi.value(-s), -1.0);
    EXPECT_EQ(psi.derivative(s), 0.0);
  }
  EXPECT_EQ(psi.value(std::nan("")), 0.0);
}

TEST(BoundedTransform, ConstantsMatchTheCaseStudiesTableToOneThousandth) {
  struct Row {
    double a, alpha, beta, theta;
  };
  for (const Row& row : {Row{0.5, 2.389, 2.189, 1.018}, Row{1.0, 1.534, 0.956, 1.256},
                         Row{2.0, 2.120, 0.689, 2.066}, Row{3.0, 3.012, 0.626, 3.007}}) {
    const BoundedTransform psi(row.a);
    EXPECT_NEAR(psi.constants().alpha, row.alpha, 1e-3) << "a = " << row.a;
    EXPECT_NEAR(psi.constants().beta, row.beta, 1e-3) << "a = " << row.a;
    EXPECT_NEAR(psi.constants().theta, row.theta, 1e-3) << "a = " << row.a;
  }
}

TEST(BoundedTransform, RejectsANonPositiveOrNonFiniteExponentNamingIt) {
  for (double a : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      BoundedTransform psi(a);
      FAIL() << "accepted a = " << a;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("exponent a"), std::string::npos);
    }
  }
}

// Proposition A.1 and Appendix A properties over 10^5 random arguments per exponent.
TEST(BoundedTransform, IsBoundedOddMonotoneAndWithinItsConstantsForRandomArguments) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> wide(-1.5, 1.5);
  for (double a : {0.5, 1.0, 2.0, 3.0, 0.8}) {
    const BoundedTransform psi(a);
    const auto& c = psi.constants();
    for (int i = 0; i < 100000; ++i) {
      const double s1 = wide(rng);
      const double s2 = wide(rng);
      const double p1 = psi.value(s1);
      ASSERT_LE(std::fabs(p1), 1.0);
      ASSERT_EQ(psi.value(-s1), -p1);
      if (s1 < s2) {
        ASSERT_LE(p1, psi.value(s2)) << "not monotone at " << s1 << ", " << s2;
      }
      const double d = psi.derivative(s1);
      ASSERT_GE(d, 0.0);
      ASSERT_LE(d, c.alpha * (1 + 1e-9));
      ASSERT_LE(std::fabs(d * s1), c.beta * (1 + 1e-9));
      if (s1 != 0.0) {
        ASSERT_LE(std::fabs(p1 / s1), c.theta * (1 + 1e-9));
      }
    }
  }
}

TEST(BoundedTransform, DerivativeMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> inside(-0.98, 0.98);
  for (double a : {0.5, 1.0, 2.0}) {
    const BoundedTransform psi(a);
    for (int i = 0; i < 2000; ++i) {
      const double s = inside(rng);
      const double h = 1e-6;
      const double fd = (psi.value(s + h) - psi.value(s - h)) / (2 * h);
      ASSERT_NEAR(psi.derivative(s), fd, 1e-5 * std::max(1.0, std::fabs(fd))) << "s = " << s;
    }
  }
}

TEST(BoundedTransform, IsSmoothAtTheJoinsWithTheSaturatedParts) {
  const BoundedTransform psi(1.0);
  // Every derivative vanishes at +-1: Psi approaches 1 faster than any power of (1 - s).
  EXPECT_LT(1.0 - psi.value(0.99), 1e-40);
  EXPECT_LT(psi.derivative(0.99), 1e-35);
}

}  // namespace
}  // namespace stt
