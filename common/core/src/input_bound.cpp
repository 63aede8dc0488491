#include "stt/input_bound.hpp"

#include <cmath>
#include <limits>

namespace stt {

double TauRatio(const Vec& tau, const Vec& tau_max) {
  if (tau.size() != tau_max.size()) return std::numeric_limits<double>::quiet_NaN();
  double ratio = 0.0;
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    ratio = WorseTauRatio(ratio, std::fabs(tau[i]) / tau_max[i]);
  }
  return ratio;
}

double WorseTauRatio(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<double>::quiet_NaN();
  return a < b ? b : a;
}

bool WithinInputBound(double ratio) { return ratio <= 1.0 + kInputBoundTolerance; }

CommandCheck CheckCommand(const Vec& tau, const Vec& tau_max) {
  if (tau.size() != tau_max.size()) return CommandCheck::kWrongLength;
  if (!tau.allFinite()) return CommandCheck::kNonFinite;
  if (!WithinInputBound(TauRatio(tau, tau_max))) return CommandCheck::kOutOfRange;
  return CommandCheck::kOk;
}

const char* ToString(CommandCheck c) {
  switch (c) {
    case CommandCheck::kOk:
      return "ok";
    case CommandCheck::kWrongLength:
      return "wrong length";
    case CommandCheck::kNonFinite:
      return "non-finite";
    case CommandCheck::kOutOfRange:
      return "beyond tau_max";
  }
  return "?";
}

}  // namespace stt
