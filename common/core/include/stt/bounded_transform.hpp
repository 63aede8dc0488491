// The bounded transformation Psi of Appendix A and its constants (Proposition A.1).
#pragma once

namespace stt {

// alpha = max |Psi'(s)|, beta = max |Psi'(s) s|, theta = max |Psi(s) / s|.
struct BoundedTransformConstants {
  double alpha = 0.0;
  double beta = 0.0;
  double theta = 0.0;
};

// Psi(s) = 2 e^{-1/(s+1)^a} / (e^{-1/(s+1)^a} + e^{-1/(1-s)^a}) - 1 on (-1, 1), exactly -1 / +1
// outside. Evaluated as tanh((B - A) / 2) with A = (1+s)^-a, B = (1-s)^-a, which is the same
// function written without overflowing exponentials. Odd, monotone, smooth (C-infinity).
class BoundedTransform {
 public:
  // Throws std::invalid_argument when the exponent a is not finite and positive.
  explicit BoundedTransform(double exponent_a);

  double exponent() const { return a_; }
  // Psi(s); NaN maps to 0 (the caller flags it), +-inf to +-1.
  double value(double s) const;
  // dPsi/ds; 0 outside (-1, 1).
  double derivative(double s) const;
  // Computed numerically once at construction over s in (-1.5, 1.5).
  const BoundedTransformConstants& constants() const { return constants_; }

 private:
  double a_;
  BoundedTransformConstants constants_;
};

// Numerical maximisation used by the constructor, exposed for tests.
BoundedTransformConstants ComputeBoundedTransformConstants(double exponent_a);

}  // namespace stt
