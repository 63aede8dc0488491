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

// Every derivative vanishes at +-1 (Psi approaches 1 faster than any power of 1 - s), so the
// joins with the constant parts are smooth and Psi' falls continuously to the 0 it has outside.
// Reference: Appendix A in 400-digit arithmetic (mpmath), gap = 1 - Psi(s) = 2 e^{-B} / (e^{-A} +
// e^{-B}) with A = (1+s)^-a, B = (1-s)^-a, and slope = Psi'(s). A gap below half an ulp of 1 must
// round Psi(s) to exactly 1; a slope below the smallest normal double must come out as 0.
TEST(BoundedTransform, IsSmoothAtTheJoinsWithTheSaturatedParts) {
  struct Point {
    double a, s, gap, slope;
  };
  const Point points[] = {
      {0.5, 0.9, 0.16081821971558332, 2.3665321161075701},
      {0.5, 0.95, 0.045685175440222555, 2.0046304501276366},
      {0.5, 0.99, 1.8446259540250204e-4, 0.092255642849415759},
      {0.5, 0.995, 2.9285662708486017e-6, 4.1421317230153719e-3},
      {1.0, 0.8, 0.023214632890609264, 0.58071117612342086},
      {1.0, 0.9, 1.5368371368031124e-4, 0.015409758828392165},
      {1.0, 0.95, 6.8842316404152684e-9, 2.7555030955019686e-6},
      {1.0, 0.97, 1.1091781795682855e-14, 1.2327060038903195e-11},
      {1.0, 0.99, 1.2297596479488315e-43, 1.2297907017012102e-39},
      {1.0, 0.995, 4.5690413098538497e-87, 1.8276280038727209e-82},
      {2.0, 0.8, 3.7818948941887413e-11, 9.4677066965211803e-9},
      {2.0, 0.9, 9.8148798142827493e-44, 1.963262152674724e-40},
      {2.0, 0.95, 4.9825322208782594e-174, 7.9721859462903514e-170},
      {2.0, 0.97, 0.0, 0.0},  // 7.3e-483 and 5.4e-478: below every double
  };
  constexpr double kHalfUlpBelowOne = 0x1p-54;
  for (const Point& p : points) {
    const BoundedTransform psi(p.a);
    SCOPED_TRACE(testing::Message() << "a = " << p.a << ", s = " << p.s);
    if (p.gap < kHalfUlpBelowOne) {
      EXPECT_EQ(psi.value(p.s), 1.0);
    } else {
      // 1 - Psi(s) carries the rounding of Psi(s) near 1 (an ulp there is 2^-53).
      EXPECT_NEAR(1.0 - psi.value(p.s), p.gap, 0x1p-53 + 1e-12 * p.gap);
    }
    if (p.slope < std::numeric_limits<double>::min()) {
      EXPECT_EQ(psi.derivative(p.s), 0.0);
    } else {
      EXPECT_NEAR(psi.derivative(p.s), p.slope, 1e-10 * p.slope);
    }
    // The join at -1 mirrors the one at +1 (Psi odd, Psi' even).
    EXPECT_EQ(psi.value(-p.s), -psi.value(p.s));
    EXPECT_EQ(psi.derivative(-p.s), psi.derivative(p.s));
  }
  // Approaching the join Psi rises to exactly 1 and Psi' falls to exactly 0, monotonically.
  for (double a : {0.5, 1.0, 2.0, 3.0}) {
    const BoundedTransform psi(a);
    double previous_value = psi.value(0.99);
    double previous_slope = psi.derivative(0.99);
    for (int k = 1; k < 1000; ++k) {
      const double s = 0.99 + 1e-5 * k;
      ASSERT_GE(psi.value(s), previous_value) << "a = " << a << ", s = " << s;
      ASSERT_LE(psi.derivative(s), previous_slope) << "a = " << a << ", s = " << s;
      previous_value = psi.value(s);
      previous_slope = psi.derivative(s);
    }
    EXPECT_EQ(psi.value(1.0 - 1e-5), 1.0) << "a = " << a;
    EXPECT_LT(psi.derivative(1.0 - 1e-5), 1e-100) << "a = " << a;
    EXPECT_EQ(psi.value(1.0), 1.0);
    EXPECT_EQ(psi.derivative(1.0), 0.0);
  }
}

}  // namespace
}  // namespace stt
