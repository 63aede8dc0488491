#include "stt/certificate_monitor.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "stt/plant/spacecraft_allocation.hpp"
#include "stt/run.hpp"

namespace stt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Rounding allowance of a finite difference (a - b) / dt: each of a and b carries a rounding
// error of at most eps/2 of its magnitude, the difference at most eps/2 (|a| + |b|); four times
// that, divided by the time step.
double DifferenceRounding(double magnitude_a, double magnitude_b, double dt) {
  return 2.0 * kEpsilon * (magnitude_a + magnitude_b) / dt;
}

// Assumption 4 (or Theorem 1 (ii)) violated in this sample: outside what stt-check certifies.
bool OutsideCertificate(const TubeSample& tube) {
  return tube.merges > 0 || tube.crowded > 0 || tube.lambda_clamped;
}

double Ratio(const CertificateEntry& e, const CertificateExtreme& x) {
  if (x.samples == 0) return kNaN;
  if (!e.lower_bound) return x.observed / e.bound;
  if (!(x.observed > 0.0)) return std::numeric_limits<double>::infinity();
  return e.bound / x.observed;
}

}  // namespace

const char* ToString(CertifiedQuantity quantity) {
  switch (quantity) {
    case CertifiedQuantity::kCenterRate:
      return "center_rate";
    case CertifiedQuantity::kRadiusRate:
      return "radius_rate";
    case CertifiedQuantity::kReferenceAcceleration:
      return "reference_acceleration";
    case CertifiedQuantity::kRadius:
      return "radius";
    case CertifiedQuantity::kFunnel:
      return "funnel";
    case CertifiedQuantity::kInput:
      return "input";
  }
  return "?";
}

double BodyTorqueCheck::ratio() const {
  if (samples == 0) return std::numeric_limits<double>::quiet_NaN();
  double out = 0.0;
  for (Eigen::Index i = 0; i < observed.size(); ++i) {
    const double share = observed[i] / bound[i];
    if (!(share <= out)) out = share;  // NaN wins
  }
  return out;
}

double CertificateEntry::ratio() const { return Ratio(*this, inside); }
double CertificateEntry::outside_ratio() const { return Ratio(*this, outside); }

std::vector<std::string> CertificateReport::exceeded() const {
  std::vector<std::string> out;
  if (!certified) return out;
  for (const CertificateEntry& e : entries) {
    if (e.judged && !e.holds())
      out.push_back(std::string("certificate exceeded: ") + ToString(e.quantity));
  }
  if (body_torque.present && !body_torque.holds())
    out.push_back("certificate exceeded: body_torque");
  if (domain.present && !domain.holds()) out.push_back("certificate exceeded: domain");
  return out;
}

std::string CertificateOneLine(const CertificateReport& report) {
  // The entry closest to (or furthest beyond) its bound, and every judged one that failed.
  const CertificateEntry* largest = nullptr;
  std::string failed;
  for (const CertificateEntry& e : report.entries) {
    const double ratio = e.ratio();
    if (std::isnan(ratio) && e.inside.samples == 0) continue;
    if (largest == nullptr || !(ratio <= largest->ratio())) largest = &e;
    if (e.judged && !e.holds()) {
      char text[96];
      std::snprintf(text, sizeof(text), "%s%s %.3g", failed.empty() ? "" : ", ",
                    ToString(e.quantity), ratio);
      failed += text;
    }
  }
  std::string line = report.certified ? "certificate " : "no certificate (reported only): ";
  if (report.certified) line += failed.empty() ? "held" : "EXCEEDED: " + failed;
  if (largest != nullptr && (failed.empty() || !report.certified)) {
    char text[96];
    std::snprintf(text, sizeof(text), "%slargest share %s %.3g", report.certified ? " (" : "",
                  ToString(largest->quantity), largest->ratio());
    line += text;
    if (report.certified) line += ")";
  }
  return line;
}

CertificateMonitor::CertificateMonitor(const Scenario& scenario, const FeasibilityReport& report)
    : dimension_(scenario.dimension),
      realtime_(scenario.sim.clock == ClockMode::kRealtime),
      tau_max_(scenario.bounds.tau_max),
      center_(Vec::Zero(scenario.dimension)),
      v_r_(Vec::Zero(scenario.dimension)) {
  report_.certified = report.feasible() && scenario.method == Method::kInputConstrained;
  report_.relative_tolerance = kRelativeTolerance;
  const double bounds[kCertifiedQuantityCount] = {report.rates.center_rate,
                                                  report.rates.radius_rate,
                                                  report.reference_acceleration,
                                                  report.minimum_radius,
                                                  1.0,
                                                  1.0};
  for (std::size_t i = 0; i < kCertifiedQuantityCount; ++i) {
    CertificateEntry& e = report_.entries[i];
    e.quantity = static_cast<CertifiedQuantity>(i);
    e.bound = bounds[i];
    e.lower_bound = e.quantity == CertifiedQuantity::kRadius;
    e.inside.observed = e.outside.observed = kNaN;
    const bool tube_rate = e.quantity == CertifiedQuantity::kCenterRate ||
                           e.quantity == CertifiedQuantity::kRadiusRate;
    e.analytic = tube_rate ? 0.0 : kNaN;
  }
  entry(CertifiedQuantity::kReferenceAcceleration).judged = !realtime_;
  if (scenario.plant.model == PlantModel::kSpacecraft && report.body_torque_bound.size() == 3 &&
      scenario.plant.inertia.size() == 3) {
    BodyTorqueCheck& b = report_.body_torque;
    b.present = true;
    b.observed = Vec::Zero(3);
    b.bound = report.body_torque_bound;
    b.limit = scenario.plant.body_torque_max;
    inertia_ = scenario.plant.inertia;
  }
  const Eigen::Index n = scenario.dimension;
  if (scenario.bounds.domain_lower.size() == n && scenario.bounds.domain_upper.size() == n &&
      report.enclosure.lower.size() == n && report.enclosure.upper.size() == n) {
    DomainCheck& d = report_.domain;
    d.present = true;
    d.tube_lower = d.state_lower = Vec::Constant(n, kInf);
    d.tube_upper = d.state_upper = Vec::Constant(n, -kInf);
    d.enclosure_lower = report.enclosure.lower;
    d.enclosure_upper = report.enclosure.upper;
    d.domain_lower = scenario.bounds.domain_lower;
    d.domain_upper = scenario.bounds.domain_upper;
  }
}

void CertificateMonitor::measure(CertifiedQuantity q, double value, double absolute_tolerance,
                                 double t, bool outside) {
  CertificateEntry& e = report_.entries[static_cast<std::size_t>(q)];
  CertificateExtreme& x = outside ? e.outside : e.inside;
  const double slack = kRelativeTolerance * std::fabs(e.bound) + absolute_tolerance;
  // Written so that NaN counts as beyond the bound.
  const bool within = e.lower_bound ? value >= e.bound - slack : value <= e.bound + slack;
  if (!within) ++x.exceedances;
  // NaN is kept once seen: the extreme of a set holding an unusable value is unusable.
  const bool more_extreme = e.lower_bound ? value < x.observed : value > x.observed;
  if (x.samples == 0 || (!std::isnan(x.observed) && (std::isnan(value) || more_extreme))) {
    x.observed = value;
    x.t = t;
  }
  ++x.samples;
}

void CertificateMonitor::add(const StepRecord& r) {
  const double t = r.state.t;
  const bool outside = OutsideCertificate(r.tube);
  if (outside) ++report_.outside_steps;

  // Per step: the radius, the funnel and the input.
  measure(CertifiedQuantity::kRadius, r.tube.radius, 0.0, t, outside);
  // The funnel of the law's commands only: a command that is not the law's (ZeroControlOutput,
  // the brake) carries eps_v = 0, which is no measurement. Its tau is applied, so it counts.
  const bool lawful = (r.control.flags & kControlErrorFlags) == 0;
  if (lawful && r.control.eps_v.size() > 0) {
    measure(CertifiedQuantity::kFunnel, r.control.eps_v.cwiseAbs().maxCoeff(), 0.0, t, outside);
  }
  // The one ratio (NaN for a non-finite or wrong-length command); against the bound 1 the slack
  // kRelativeTolerance is WithinInputBound's.
  measure(CertifiedQuantity::kInput, TauRatio(r.control.tau, tau_max_), 0.0, t, outside);
  if (report_.body_torque.present && r.control.tau.size() == 3 && r.state.x.size() == 3) {
    BodyTorqueCheck& b = report_.body_torque;
    const double before = b.samples > 0 ? b.ratio() : -1.0;
    const Eigen::Vector3d body = plant::AllocatedBodyTorque(inertia_, r.state.x, r.control.tau);
    bool beyond = false;
    double share = 0.0;
    for (Eigen::Index i = 0; i < 3; ++i) {
      const double magnitude = std::fabs(body[i]);
      if (!(magnitude <= b.observed[i])) b.observed[i] = magnitude;  // NaN wins
      beyond = beyond || !(magnitude <= b.bound[i] * (1.0 + kRelativeTolerance));
      if (!(magnitude / b.bound[i] <= share)) share = magnitude / b.bound[i];
    }
    if (beyond) ++b.exceedances;
    if (!(share <= before)) b.t = t;
    ++b.samples;
  }
  if (report_.domain.present && r.state.x.size() == dimension_ &&
      r.tube.center.size() == dimension_) {
    DomainCheck& d = report_.domain;
    bool beyond = false;
    for (Eigen::Index i = 0; i < dimension_; ++i) {
      const double lo = r.tube.center[i] - r.tube.radius;
      const double hi = r.tube.center[i] + r.tube.radius;
      const double x = r.state.x[i];
      if (!(lo >= d.tube_lower[i])) d.tube_lower[i] = lo;  // NaN wins
      if (!(hi <= d.tube_upper[i])) d.tube_upper[i] = hi;
      if (!(x >= d.state_lower[i])) d.state_lower[i] = x;
      if (!(x <= d.state_upper[i])) d.state_upper[i] = x;
      const double slack = kRelativeTolerance * (1.0 + std::fabs(d.enclosure_upper[i]) +
                                                 std::fabs(d.enclosure_lower[i]));
      beyond = beyond || !(lo >= d.enclosure_lower[i] - slack) ||
               !(hi <= d.enclosure_upper[i] + slack) || !(x >= d.domain_lower[i]) ||
               !(x <= d.domain_upper[i]);
    }
    if (beyond && !outside) {
      if (d.exceedances == 0) d.t = t;
      ++d.exceedances;
    }
    ++d.samples;
  }
  add_tube(r, outside);
  add_command(r, outside);
}

void CertificateMonitor::add_tube(const StepRecord& r, bool outside) {
  // Finite differences of consecutive samples over the samples' own times: a realtime run holds
  // a sample over several steps, and a repeat is not a new sample.
  if (r.tube.center.size() != dimension_) return;
  if (have_tube_ && !(r.tube.t > tube_t_)) {
    ++report_.held_samples;
    return;
  }
  CertificateEntry& center_entry = entry(CertifiedQuantity::kCenterRate);
  CertificateEntry& radius_entry = entry(CertifiedQuantity::kRadiusRate);
  if (!outside) {
    if (r.tube.center_rate.size() == dimension_) {
      const double rate = r.tube.center_rate.norm();
      if (!(rate <= center_entry.analytic)) center_entry.analytic = rate;
    }
    const double rate = std::fabs(r.tube.radius_rate);
    if (!(rate <= radius_entry.analytic)) radius_entry.analytic = rate;
  }
  if (have_tube_) {
    const double t = r.tube.t;
    const double dt = t - tube_t_;
    const bool pair_outside = outside || tube_outside_;
    measure(CertifiedQuantity::kCenterRate, (r.tube.center - center_).norm() / dt,
            DifferenceRounding(r.tube.center.norm(), center_.norm(), dt), t, pair_outside);
    measure(CertifiedQuantity::kRadiusRate, std::fabs(r.tube.radius - radius_) / dt,
            DifferenceRounding(std::fabs(r.tube.radius), std::fabs(radius_), dt), t, pair_outside);
    ++report_.tube_pairs;
  }
  have_tube_ = true;
  tube_t_ = r.tube.t;
  center_ = r.tube.center;  // same size: assigned in place, no allocation
  radius_ = r.tube.radius;
  tube_outside_ = outside;
}

void CertificateMonitor::add_command(const StepRecord& r, bool outside) {
  // v_r is differenced between consecutive commands of the control law, over the step's dt. A
  // command that is not the law's (an error flag, the stale brake: v_r = 0 there) is not
  // differenced, and neither is the next command against it.
  const double t = r.state.t;
  const bool lawful =
      (r.control.flags & kControlErrorFlags) == 0 && r.control.v_r.size() == dimension_;
  if (!lawful) {
    if (have_step_) ++report_.flagged_pairs;
    have_step_ = true;
    have_command_ = false;
    return;
  }
  if (!have_command_) {
    if (have_step_) ++report_.flagged_pairs;  // the previous step's command was not the law's
  } else if (realtime_ && r.control.v_r == v_r_) {
    ++report_.held_samples;  // a held command: not a new one
    return;
  } else {
    const double dt = t - command_t_;
    measure(CertifiedQuantity::kReferenceAcceleration, (r.control.v_r - v_r_).norm() / dt,
            DifferenceRounding(r.control.v_r.norm(), v_r_.norm(), dt), t,
            outside || command_outside_);
    ++report_.reference_pairs;
  }
  have_step_ = true;
  have_command_ = true;
  command_t_ = t;
  v_r_ = r.control.v_r;  // same size: assigned in place, no allocation
  command_outside_ = outside;
}

}  // namespace stt
