// Parameter checks shared by the core's constructors: they throw std::invalid_argument naming
// the parameter and its value (user input errors), as opposed to STT_DEMAND (stt/demand.hpp) for
// internal invariants. Scenario parameters are checked against their entry of the parameter
// table (stt/parameters.hpp) and named by their scenario key, so the core and the loader refuse
// the same values with the same words (docs/SCENARIO.md).
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stt/parameters.hpp"
#include "stt/types.hpp"

namespace stt::detail {

inline std::string FormatValue(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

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

inline std::string Indexed(const char* key, Eigen::Index i) {
  return std::string(key) + "[" + std::to_string(i) + "]";
}

// `value` of the scenario key `key` (or of one entry of it, named `name`) is within its range.
inline void RequireInRange(const params::Parameter& p, const std::string& name, double value) {
  if (!std::isfinite(value)) Fail(name, FormatValue(value), "is not a finite number");
  if (!params::InRange(p, value)) {
    Fail(name, FormatValue(value), "is out of range: " + params::RangeRequirement(p));
  }
}

inline void Require(const char* key, double value) { RequireInRange(params::Get(key), key, value); }

// The vector of scenario key `key` has n entries, each within the key's range.
inline void RequireVector(const char* key, const Vec& v, Eigen::Index n) {
  const params::Parameter& p = params::Get(key);
  if (v.size() != n) {
    Fail(key, FormatVec(v),
         "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) RequireInRange(p, Indexed(key, i), v[i]);
}

// The vector that fixes the dimension (2 or 3 entries); returns n.
inline Eigen::Index RequireDimensionVector(const char* key, const Vec& v) {
  const Eigen::Index n = v.size();
  if (n != 2 && n != 3) {
    Fail(key, FormatVec(v),
         "has " + std::to_string(n) + " entries, expected 2 or 3 (its length is the dimension n)");
  }
  RequireVector(key, v, n);
  return n;
}

// The cross-key rule of `key`, e.g. tube.r_min <= tube.r_max; `index` names the entry of a vector.
inline void RequireRelation(const char* key, double value, double other_value, int index = -1) {
  const params::Parameter& p = params::Get(key);
  if (!params::RelationHolds(p, value, other_value)) {
    const std::string name = index < 0 ? std::string(key) : Indexed(key, index);
    Fail(name, FormatValue(value),
         "is out of range: " + params::RelationRequirement(p, other_value, index));
  }
}

// For the few parameters that are no scenario key (the tracker's filter tuning).
inline void RequireNonNegative(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0))
    Fail(name, FormatValue(value), "must be finite and >= 0");
}

}  // namespace stt::detail
