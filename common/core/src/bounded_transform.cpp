#include "stt/bounded_transform.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace stt {
namespace {

// Psi on the open interval, a > 0, |s| < 1: tanh((B - A) / 2), A = (1+s)^-a, B = (1-s)^-a.
// Identical to 2 e^{-A} / (e^{-A} + e^{-B}) - 1, but never forms e^{-A} (which underflows).
double PsiInside(double s, double a) {
  const double big_a = std::pow(1.0 + s, -a);
  const double big_b = std::pow(1.0 - s, -a);
  return std::tanh(0.5 * (big_b - big_a));
}

// dPsi/ds = (1 - Psi^2) / 2 * a ((1-s)^{-a-1} + (1+s)^{-a-1}); 1 - tanh^2(u) = sech^2(u) written
// as 4 e^{-2|u|} / (1 + e^{-2|u|})^2 so it decays to 0 instead of cancelling to noise.
double PsiDerivativeInside(double s, double a) {
  const double u = 0.5 * (std::pow(1.0 - s, -a) - std::pow(1.0 + s, -a));
  const double w = std::exp(-2.0 * std::fabs(u));
  const double sech2 = 4.0 * w / ((1.0 + w) * (1.0 + w));
  const double du = 0.5 * a * (std::pow(1.0 - s, -a - 1.0) + std::pow(1.0 + s, -a - 1.0));
  return sech2 * du;
}

// Maximum of f on [lo, hi]: dense grid, then golden-section refinement around the best cell.
double MaximizeOnInterval(const std::function<double(double)>& f, double lo, double hi) {
  constexpr int kGrid = 20000;
  const double h = (hi - lo) / kGrid;
  int best = 0;
  double best_value = f(lo);
  for (int i = 1; i <= kGrid; ++i) {
    const double value = f(lo + h * i);
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  double a = lo + h * std::max(best - 1, 0);
  double b = lo + h * std::min(best + 1, kGrid);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - ratio * (b - a);
  double x2 = a + ratio * (b - a);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = f(x1);
    }
  }
  return std::max({best_value, f1, f2});
}

}  // namespace

BoundedTransformConstants ComputeBoundedTransformConstants(double a) {
  // Psi is odd, so |Psi'|, |Psi' s| and |Psi / s| are even: search s in (0, 1.5) only. On [1, 1.5)
  // Psi' = 0 and Psi / s = 1 / s <= 1, so (0, 1) plus the value 1 at s = 1 covers the interval.
  constexpr double kLo = 1e-9;
  constexpr double kHi = 1.0 - 1e-9;
  BoundedTransformConstants c;
  c.alpha = MaximizeOnInterval([a](double s) { return PsiDerivativeInside(s, a); }, kLo, kHi);
  c.beta = MaximizeOnInterval([a](double s) { return PsiDerivativeInside(s, a) * s; }, kLo, kHi);
  c.theta =
      std::max(1.0, MaximizeOnInterval([a](double s) { return PsiInside(s, a) / s; }, kLo, kHi));
  return c;
}

BoundedTransform::BoundedTransform(double exponent_a) : a_(exponent_a) {
  if (!std::isfinite(exponent_a) || exponent_a <= 0.0) {
    std::ostringstream msg;
    msg << "bounded transform exponent a = " << exponent_a << " must be finite and > 0";
    throw std::invalid_argument(msg.str());
  }
  constants_ = ComputeBoundedTransformConstants(a_);
}

double BoundedTransform::value(double s) const {
  if (std::isnan(s)) return 0.0;
  if (s <= -1.0) return -1.0;
  if (s >= 1.0) return 1.0;
  return PsiInside(s, a_);
}

double BoundedTransform::derivative(double s) const {
  if (!(s > -1.0 && s < 1.0)) return 0.0;
  return PsiDerivativeInside(s, a_);
}

}  // namespace stt
