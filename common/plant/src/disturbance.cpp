// The seeded, bounded disturbance of the simulated plants.
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// Frequency range [rad/s]: slow against the tube dynamics, so the disturbance is a smooth
// drift the controller must reject rather than a vibration it cannot see at dt.
constexpr double kMinFrequency = 0.05;
constexpr double kMaxFrequency = 0.5;

// Maps one raw 64-bit draw to [0, 1) using its top 53 bits. std::uniform_real_distribution
// is implementation-defined, so the same seed could give different signals with different
// standard libraries; this mapping is exact and portable.
double UnitInterval(std::mt19937_64& engine) {
  const std::uint64_t raw = engine();
  return static_cast<double>(raw >> 11) * 0x1.0p-53;
}

}  // namespace

Disturbance::Disturbance(const Vec& bound, std::uint64_t seed) : bound_(bound) {
  for (int i = 0; i < bound.size(); ++i) {
    if (!std::isfinite(bound(i)) || bound(i) < 0.0) {
      std::ostringstream message;
      message.precision(12);
      message << "disturbance bound[" << i << "] must be finite and >= 0, got " << bound(i);
      throw std::invalid_argument(message.str());
    }
  }
  const int n = static_cast<int>(bound.size());
  w1_.resize(n);
  w2_.resize(n);
  phi1_.resize(n);
  phi2_.resize(n);
  std::mt19937_64 engine(seed);
  // Fixed draw order (per axis: w1, w2, phi1, phi2) so a seed names one signal for good.
  for (int i = 0; i < n; ++i) {
    w1_(i) = kMinFrequency + (kMaxFrequency - kMinFrequency) * UnitInterval(engine);
    w2_(i) = kMinFrequency + (kMaxFrequency - kMinFrequency) * UnitInterval(engine);
    phi1_(i) = kTwoPi * UnitInterval(engine);
    phi2_(i) = kTwoPi * UnitInterval(engine);
  }
}

Vec Disturbance::operator()(double t) const {
  Vec d(bound_.size());
  for (int i = 0; i < bound_.size(); ++i) {
    // Weights 0.6 + 0.4 = 1 keep |d_i| <= bound_i for every t.
    d(i) =
        bound_(i) * (0.6 * std::sin(w1_(i) * t + phi1_(i)) + 0.4 * std::sin(w2_(i) * t + phi2_(i)));
  }
  return d;
}

}  // namespace stt::plant
