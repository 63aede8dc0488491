// The input bound |tau_i| <= tau_max_i, defined once: the ratio max_i |tau_i| / tau_max_i, the
// tolerance it is judged with and the check of a received command. Used by the run's record and
// verdict (stt/run.hpp), the certificate monitor, the plant simulator in both clock modes and the
// diff-drive bridge. NaN counts as beyond the bound everywhere.
#pragma once

#include "stt/types.hpp"

namespace stt {

// Relative: a ratio up to 1 + kInputBoundTolerance is within the bound (the law's own output at
// the bound, |Psi| = 1, may round a few ulps above it after a message round trip).
inline constexpr double kInputBoundTolerance = 1e-9;

// max_i |tau_i| / tau_max_i (0 for an empty tau against an empty bound). NaN when any |tau_i| /
// tau_max_i is NaN or when the lengths differ (no ratio: a command of the wrong length is not
// within the bound); +inf for an infinite component.
double TauRatio(const Vec& tau, const Vec& tau_max);

// The larger ratio, NaN once either is NaN (std::max would drop a NaN in its first argument).
double WorseTauRatio(double a, double b);

// ratio <= 1 + kInputBoundTolerance; false for NaN.
bool WithinInputBound(double ratio);

enum class CommandCheck { kOk, kWrongLength, kNonFinite, kOutOfRange };
// A received command against the bound: the wrong length (tau.size() != tau_max.size()), a
// non-finite component, or out of range (!WithinInputBound(TauRatio(tau, tau_max))).
CommandCheck CheckCommand(const Vec& tau, const Vec& tau_max);
const char* ToString(CommandCheck c);

}  // namespace stt
