// The lockstep clock shared by every process: step k happens at k * dt, with dt rounded to whole
// nanoseconds so that processes exchanging integer ns stamps compute exactly the same double.
#pragma once

#include <cmath>
#include <cstdint>

namespace stt {

inline std::int64_t StepStampNs(std::int64_t k, double dt_s) {
  return k * std::llround(dt_s * 1e9);
}

inline double StepTime(std::int64_t k, double dt_s) {
  return static_cast<double>(StepStampNs(k, dt_s)) * 1e-9;
}

}  // namespace stt
