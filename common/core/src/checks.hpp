// Parameter checks shared by the core's constructors: they throw std::invalid_argument naming
// the parameter and its value (user input errors), as opposed to STT_DEMAND (stt/demand.hpp) for
// internal invariants.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stt/types.hpp"

namespace stt::detail {

inline std::string FormatVec(const Vec& v) {
  std::ostringstream out;
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

[[noreturn]] inline void Fail(const std::string& name, const std::string& value,
                              const std::string& rule) {
  throw std::invalid_argument(name + " = " + value + " " + rule);
}

inline void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream v;
    v << value;
    Fail(name, v.str(), "must be finite and > 0");
  }
}

inline void RequireNonNegative(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    std::ostringstream v;
    v << value;
    Fail(name, v.str(), "must be finite and >= 0");
  }
}

inline void RequireDimension(const char* name, const Vec& v, Eigen::Index n) {
  if (v.size() != n || !v.allFinite()) {
    Fail(name, FormatVec(v), "must have " + std::to_string(n) + " finite entries");
  }
}

inline void RequirePositiveEntries(const char* name, const Vec& v, Eigen::Index n) {
  RequireDimension(name, v, n);
  if ((v.array() <= 0.0).any()) Fail(name, FormatVec(v), "must have every entry > 0");
}

}  // namespace stt::detail
