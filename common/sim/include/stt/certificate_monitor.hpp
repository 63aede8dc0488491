// The certificate monitor: every run measures the quantities the feasibility certificate bounds
// (stt-check, docs/CERTIFICATE.md) and reports each beside its bound, so a run tells whether the
// certificate held on it. Needs only what a RunRecorder has: the scenario and the feasibility
// report at construction, then the step records in order; it never allocates per step. The
// method (finite differences, the tolerance, which steps are outside the certificate) is
// documented in docs/CERTIFICATE.md, "The certificate monitor"; the summary.json block in
// docs/RUN.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stt/feasibility.hpp"
#include "stt/input_bound.hpp"
#include "stt/scenario.hpp"
#include "stt/types.hpp"

namespace stt {

struct StepRecord;

// The monitored quantities, in the order of the summary.json block.
enum class CertifiedQuantity : std::uint8_t {
  kCenterRate = 0,         // ||dc/dt|| (finite difference) <= c_bar, Lemma lem:STT_bound
  kRadiusRate,             // |dr/dt| (finite difference) <= r_bar, Lemma lem:STT_bound
  kReferenceAcceleration,  // ||dv_r/dt|| (finite difference) <= a_r, Lemma lemm:a_r (sound)
  kRadius,                 // r(t) >= the guaranteed radius r_lo, Theorem 1 (iii)
  kFunnel,                 // |eps_v,i| <= 1, Theorem 2
  kInput,                  // |tau_i| / tau_max_i <= 1, the saturated control law
};
inline constexpr std::size_t kCertifiedQuantityCount = 6;
// The key in summary.json and in "certificate exceeded: <name>": "center_rate", "radius_rate",
// "reference_acceleration", "radius", "funnel", "input".
const char* ToString(CertifiedQuantity quantity);

// Extremes of one quantity over a set of samples, and how many of them broke the bound.
struct CertificateExtreme {
  double observed = 0.0;         // max (min for the radius) over the samples; NaN when none
  double t = -1.0;               // s, time of the sample where `observed` was seen; -1 when none
  std::int64_t samples = 0;      // samples measured
  std::int64_t exceedances = 0;  // samples beyond the bound (with the tolerance)
};

// One quantity beside its bound.
struct CertificateEntry {
  CertifiedQuantity quantity = CertifiedQuantity::kCenterRate;
  bool lower_bound = false;  // true for the radius (observed must stay >= bound)
  double bound = 0.0;        // c_bar, r_bar, a_r (units/s, units/s, units/s^2), r_lo (units), 1, 1
  // Whether an exceedance fails a certified run: false only for dv_r/dt in a realtime run,
  // whose held commands carry no time of their own (the time base is approximate).
  bool judged = true;
  // Samples inside the certificate's premises, and outside them (the tube sample merged, crowded
  // or clamped: Assumption 4 or Theorem 1 (ii) violated); a finite difference is outside when
  // either of its two samples is.
  CertificateExtreme inside;
  CertificateExtreme outside;
  // The tube's own rate (TubeSample::center_rate / radius_rate) over the inside samples, for
  // the two tube rates only (NaN otherwise): informative, the finite difference is what is
  // judged (it also sees the jumps the analytic rate hides).
  double analytic = 0.0;

  // observed / bound for an upper bound, bound / observed for the radius: > 1 means beyond the
  // bound either way. +inf for the radius when observed <= 0; NaN when nothing was measured.
  double ratio() const;
  double outside_ratio() const;
  bool holds() const { return inside.exceedances == 0; }
};

// The spacecraft's body torque J T(x) J^-1 tau (the allocator's output, per body axis) against the
// certificate's bound on it (FeasibilityReport::body_torque_bound, condition body_torque[i]).
// Present only for a spacecraft whose scenario states plant.body_torque_max. Unlike the entries,
// it is not split by Assumption 4: the bound is a property of the allocation at every attitude.
struct BodyTorqueCheck {
  bool present = false;
  Vec observed;   // N m, max over the run of |tau_body,i|
  Vec bound;      // N m, the certificate's bound (SpacecraftBodyTorqueBound)
  Vec limit;      // N m, plant.body_torque_max
  double t = -1;  // s, time of the largest observed / bound share
  std::int64_t samples = 0;
  std::int64_t exceedances = 0;  // steps with some |tau_body,i| beyond bound_i (tolerance below)
  double ratio() const;          // max_i observed_i / bound_i; NaN when nothing was measured
  bool holds() const { return exceedances == 0; }
};

// Where the run went against where the certificate says it can go (docs/CERTIFICATE.md, "Where
// the tube can go"): every tube ball inside the enclosure (FeasibilityReport::enclosure) and the
// state inside bounds.domain, where the designer's bounds hold. Present only when the scenario
// states bounds.domain. Samples outside Assumption 4 (merged, crowded, clamped) are measured but
// not counted as exceedances: a merged ball can reach beyond the enclosure.
struct DomainCheck {
  bool present = false;
  Vec tube_lower, tube_upper;            // units, min / max over the run of c_i(t) -+ r(t)
  Vec state_lower, state_upper;          // units, min / max over the run of x_i(t)
  Vec enclosure_lower, enclosure_upper;  // units, the certificate's bound on the tube balls
  Vec domain_lower, domain_upper;        // units, bounds.domain
  std::int64_t samples = 0;
  std::int64_t exceedances = 0;  // steps (inside the premises) beyond the enclosure or the domain
  double t = -1;                 // s, the first exceedance; -1 when none
  bool holds() const { return exceedances == 0; }
};

struct CertificateReport {
  // The design passed stt-check and the run uses the method stt-check certifies (the paper's
  // input-constrained one): an exceedance inside the certificate's premises fails the run.
  // Otherwise the block is reported only.
  bool certified = false;
  double relative_tolerance = 0.0;   // see docs/CERTIFICATE.md, "The certificate monitor"
  std::int64_t outside_steps = 0;    // steps with merges > 0, crowded > 0 or lambda_clamped
  std::int64_t tube_pairs = 0;       // consecutive tube samples differenced
  std::int64_t reference_pairs = 0;  // consecutive commands whose v_r was differenced
  std::int64_t flagged_pairs = 0;    // pairs not differenced: a command was not the law's
  std::int64_t held_samples = 0;     // repeated (held) tube samples, and commands in realtime
  std::array<CertificateEntry, kCertifiedQuantityCount> entries;
  BodyTorqueCheck body_torque;
  DomainCheck domain;

  const CertificateEntry& entry(CertifiedQuantity q) const {
    return entries[static_cast<std::size_t>(q)];
  }
  // "certificate exceeded: <name>" for every judged entry that does not hold (and
  // "certificate exceeded: body_torque" / "... domain"); empty unless certified.
  std::vector<std::string> exceeded() const;
};

// One line for a tool's final message: "certificate held (largest share radius_rate 0.42)",
// "certificate EXCEEDED: radius_rate 1.31", or "no certificate (...)" for an uncertified run.
std::string CertificateOneLine(const CertificateReport& report);

class CertificateMonitor {
 public:
  // Relative tolerance of every comparison (see docs/CERTIFICATE.md): far above the rounding of
  // the few dozen operations behind each value, far below any physical effect.
  static constexpr double kRelativeTolerance = kInputBoundTolerance;  // the input's bound is 1

  CertificateMonitor(const Scenario& scenario, const FeasibilityReport& report);
  // Records step `record`; steps come in order, one per call.
  void add(const StepRecord& record);
  const CertificateReport& report() const { return report_; }

 private:
  CertificateEntry& entry(CertifiedQuantity q) {
    return report_.entries[static_cast<std::size_t>(q)];
  }
  void measure(CertifiedQuantity q, double value, double absolute_tolerance, double t,
               bool outside);
  void add_tube(const StepRecord& record, bool outside);
  void add_command(const StepRecord& record, bool outside);

  CertificateReport report_;
  Eigen::Index dimension_;
  bool realtime_;
  Vec tau_max_;
  Vec inertia_;  // kg m^2, spacecraft with a body_torque check: the plant's J
  // The previous tube sample and the previous command of the law. Vec has a fixed capacity
  // (kMaxDimension), so keeping them never allocates.
  bool have_tube_ = false;
  double tube_t_ = 0.0;  // s, TubeSample::t of the previous sample
  Vec center_;
  double radius_ = 0.0;
  bool tube_outside_ = false;
  bool have_step_ = false;
  bool have_command_ = false;  // the previous step's command was the law's
  double command_t_ = 0.0;     // s, the step time of that command
  Vec v_r_;
  bool command_outside_ = false;
};

}  // namespace stt
