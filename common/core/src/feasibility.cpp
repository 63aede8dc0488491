#include "stt/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "stt/bounded_transform.hpp"

namespace stt {
namespace {

constexpr double kHalfPi = 1.5707963267948966;  // rad: the Euler singularity psi = pi/2
constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr const char* kTauDescription =
    "eqn:tau_bar_feas: tau_bar >= (V_M^max + m_i d_bar + mu_v (p_v - q_v) + a_r) / m";

std::string Indexed(const char* name, Eigen::Index i) {
  std::ostringstream out;
  out << name << "[" << i << "]";
  return out.str();
}

double InertiaRatioBound(const PlantBounds& b) { return b.m_i / b.m_lower; }

void Add(FeasibilityReport& report, std::string name, std::string description, double required,
         double available, bool strict) {
  report.conditions.push_back(
      MakeCondition(std::move(name), std::move(description), required, available, strict));
}

AccelerationBoundFigures Figures(AccelerationBound bound, double radius, double a_r,
                                 const DesignInputs& design) {
  const ControllerParameters& ctl = design.controller;
  const PlantBounds& b = design.bounds;
  const Eigen::Index n = design.bounds.tau_max.size();
  AccelerationBoundFigures f;
  f.bound = bound;
  f.radius = radius;
  f.reference_acceleration = a_r;
  f.required_tau = Vec::Zero(n);
  f.tau_holds = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    f.required_tau[i] =
        (b.vm_max[i] + b.m_i * b.d_max[i] + ctl.mu_v * (ctl.p_v[i] - ctl.q_v[i]) + a_r) / b.m_lower;
    f.tau_holds = f.tau_holds && design.bounds.tau_max[i] >= f.required_tau[i];
  }
  return f;
}

// The start the run will have: the tube at t = 0 computed by the tube law the run uses (from the
// true unsafe sets at t = 0), and the controller's funnel coordinates on it. e_v(0) depends on
// the radius only through Psi(e1) v_bar e1_hat, monotone in r, so its extremes over any start
// radius in [r_lo, r(0)] (an obstacle estimate inflated by the tracker gives a smaller r(0)) are
// reached at the two ends: both are checked.
void AddStartConditions(FeasibilityReport& r, const DesignInputs& design) {
  const TubeParameters& tube = design.tube;
  const ControllerParameters& ctl = design.controller;
  const Eigen::Index n = design.bounds.tau_max.size();
  const Vec& x0 = design.initial_state.x;
  const PlantState start{0.0, x0, design.initial_state.v};
  try {
    const TubeGenerator tube_law(tube);
    const InputConstrainedController controller(ctl, design.bounds.tau_max);
    const TubeSample at_r0 = tube_law.evaluate(tube_law.initial_state(), design.initial_obstacles);
    r.initial_radius = at_r0.radius;
    TubeSample at_lo = at_r0;
    at_lo.radius = std::min(r.minimum_radius, at_r0.radius);
    const double offset = (x0 - at_r0.center).norm();
    Add(r, "x(0)_in_Gamma(0)",
        "Theorem 2: ||x(0) - c(0)|| < min(r(0), guaranteed radius) (eqn:rad_sol at t = 0)", offset,
        at_lo.radius, true);
    Add(r, "x(0)_in_S", "Definition 1: x(0) in the initial set S",
        (x0 - design.initial_set.center).norm(), design.initial_set.radius, false);
    const ControlOutput u0 = controller.compute(start, at_r0);
    const ControlOutput u_lo = controller.compute(start, at_lo);
    // An unusable start (non-finite state, radius <= 0, wrong dimension) yields the safe default
    // output with e_v = 0: it must fail, not pass.
    constexpr std::uint32_t kUnusable =
        kControlNonFiniteState | kControlNonFiniteTube | kControlDimensionMismatch;
    const bool usable = ((u0.flags | u_lo.flags) & kUnusable) == 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double worst = usable ? std::max(std::fabs(u0.e_v[i]), std::fabs(u_lo.e_v[i]))
                                  : std::numeric_limits<double>::quiet_NaN();
      Add(r, Indexed("|e_v(0)|<p_v", i),
          "eqn:funnel at t = 0: |v(0) - v_r(0)| < rho_v(0) with v_r(0) at r(0) and at r_lo", worst,
          u0.rho_v[i], true);
    }
  } catch (const std::invalid_argument& e) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Add(r, "x(0)_in_Gamma(0)", std::string("cannot build the tube or controller: ") + e.what(), nan,
        nan, true);
  }
}

// An upper bound on sup over s in [0, 1] of f(s) = k Psi(s) - s (overshoot) or s - k Psi(s)
// (undershoot), k >= 0, from a grid s_g = g h and the monotonicity of Psi alone: on a cell
// [s_g, s_g+1], k Psi(s) - s <= k Psi(s_g+1) - s_g and s - k Psi(s) <= s_g+1 - k Psi(s_g). No
// Lipschitz constant enters, and at the last cell the undershoot bound is 1 - k Psi(1 - h), which
// is 1 - k to rounding (Psi is flat at 1), so a small k is not swamped by the grid. `grid_max`
// receives the largest value of f on the grid points themselves (the bound minus it is the grid's
// allowance).
double CellBoundOnUnitInterval(const BoundedTransform& psi, double k, bool overshoot,
                               double& grid_max) {
  constexpr int kGrid = 4000;
  const double h = 1.0 / kGrid;
  double bound = -std::numeric_limits<double>::infinity();
  grid_max = -std::numeric_limits<double>::infinity();
  double s_lo = 0.0;
  double psi_lo = psi.value(0.0);
  grid_max = overshoot ? k * psi_lo - s_lo : s_lo - k * psi_lo;
  for (int g = 1; g <= kGrid; ++g) {
    const double s_hi = g == kGrid ? 1.0 : g * h;
    const double psi_hi = psi.value(s_hi);
    bound = std::max(bound, overshoot ? k * psi_hi - s_lo : s_hi - k * psi_lo);
    grid_max = std::max(grid_max, overshoot ? k * psi_hi - s_hi : s_hi - k * psi_hi);
    s_lo = s_hi;
    psi_lo = psi_hi;
  }
  return bound;
}

}  // namespace

FeasibilityCondition MakeCondition(std::string name, std::string description, double required,
                                   double available, bool strict) {
  FeasibilityCondition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.required = required;
  c.available = available;
  c.margin = available - required;
  // NaN anywhere makes a condition fail rather than pass silently.
  c.holds = strict ? (available > required) : (available >= required);
  return c;
}

SampledDataFunnelFigures ComputeSampledDataFunnel(const DesignInputs& design,
                                                  const BoundedTransformConstants& psi_constants,
                                                  double reference_acceleration,
                                                  double guaranteed_radius) {
  const ControllerParameters& ctl = design.controller;
  const PlantBounds& b = design.bounds;
  const Eigen::Index n = design.bounds.tau_max.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dt = design.sample_period;
  SampledDataFunnelFigures f;
  f.sample_period = dt;
  f.overshoot = Vec::Constant(n, nan);
  f.undershoot = Vec::Constant(n, nan);
  f.drift = Vec::Constant(n, nan);
  f.grid = Vec::Constant(n, nan);
  f.index = Vec::Constant(n, nan);
  f.reference_acceleration_step = nan;
  const bool sized =
      ctl.q_v.size() == n && ctl.p_v.size() == n && b.vm_max.size() == n && b.d_max.size() == n;
  if (!(dt > 0.0) || !std::isfinite(dt) || !sized || !(ctl.psi_a > 0.0) ||
      !std::isfinite(ctl.psi_a)) {
    return f;  // every index NaN: the rows fail
  }
  const BoundedTransform psi(ctl.psi_a);
  // The largest |dv_i/dt| the held command, the plant and the disturbance allow: the velocity can
  // change by dt A within the step, so the configuration moves by at most
  // dt (v_bar + ||p_v|| + dt A) and the one-step difference of v_r (docs/CERTIFICATE.md) gets
  // v_bar (alpha + theta) dt A / r_lo on top of a_r.
  Vec acceleration(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    acceleration[i] = b.m_i * design.bounds.tau_max[i] + b.vm_max[i] + b.m_i * b.d_max[i];
  }
  f.reference_acceleration_step =
      guaranteed_radius > 0.0
          ? reference_acceleration + ctl.v_max * (psi_constants.alpha + psi_constants.theta) * dt *
                                         acceleration.norm() / guaranteed_radius
          : std::numeric_limits<double>::infinity();
  f.holds = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q_v = ctl.q_v[i];
    const double k_hi = dt * b.m_i * design.bounds.tau_max[i] / q_v;
    const double k_lo = dt * b.m_lower * design.bounds.tau_max[i] / q_v;
    double over_grid = 0.0;
    double under_grid = 0.0;
    const double over = CellBoundOnUnitInterval(psi, k_hi, true, over_grid);
    const double under = CellBoundOnUnitInterval(psi, k_lo, false, under_grid);
    // Reported on the grid, the cell bounds' excess over them as `grid`.
    f.overshoot[i] = over_grid;
    f.undershoot[i] = under_grid;
    f.grid[i] = std::max(over, under) - std::max(over_grid, under_grid);
    f.drift[i] = dt *
                 (b.vm_max[i] + b.m_i * b.d_max[i] + ctl.mu_v * (ctl.p_v[i] - q_v) +
                  f.reference_acceleration_step) /
                 q_v;
    f.index[i] = std::max(over, under) + f.drift[i];
    f.holds = f.holds && f.index[i] < 1.0;  // NaN fails
  }
  return f;
}

Vec SpacecraftBodyTorqueBound(const Vec& tau_bar, double inertia_ratio) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (tau_bar.size() != 3) return Vec::Constant(3, nan);
  const double rho = inertia_ratio;
  Vec out(3);
  out << std::hypot(tau_bar[0], rho * tau_bar[2]), tau_bar[1] + rho * tau_bar[0],
      std::hypot(tau_bar[2], rho * tau_bar[0]);
  return out;
}

TubeEnclosure ComputeTubeEnclosure(const TubeParameters& tube,
                                   const std::vector<Obstacle>& unsafe_at_start, double horizon_s,
                                   double step_margin) {
  const Eigen::Index n = tube.start.size();
  const double inf = std::numeric_limits<double>::infinity();
  TubeEnclosure e;
  e.lower = Vec::Constant(n, -inf);
  e.upper = Vec::Constant(n, inf);
  if (tube.target.size() != n || !(step_margin >= 0.0)) return e;
  // The box spanned by s and eta; the goal branch keeps c in the box it spans with eta.
  Vec lo = tube.start.cwiseMin(tube.target);
  Vec hi = tube.start.cwiseMax(tube.target);
  struct Swept {
    Vec lo, hi;  // box of the acting region swept over the horizon
    std::int32_t id = 0;
    bool included = false;
  };
  std::vector<Swept> swept;
  for (const Obstacle& o : unsafe_at_start) {
    if (o.center.size() != n) return e;
    const bool moving = o.velocity.size() == n && o.velocity.norm() > 0.0;
    if (moving && !(horizon_s >= 0.0 && std::isfinite(horizon_s))) return e;
    const Vec end = moving ? Vec(o.center + horizon_s * o.velocity) : o.center;
    // The avoid branch acts only inside the acting region (ActingRegionRadius); one Euler step of
    // the centre (step_margin) may carry it that much further before the next sample.
    const double reach = ActingRegionRadius(tube, o.radius) + step_margin;
    swept.push_back({o.center.cwiseMin(end).array() - reach, o.center.cwiseMax(end).array() + reach,
                     o.id, false});
  }
  // Include every acting region whose box meets the region's box, until none does: an excluded
  // region is disjoint from the centre's region, so the avoid branch never acts through it.
  for (bool grew = true; grew;) {
    grew = false;
    for (Swept& w : swept) {
      if (w.included) continue;
      const bool meets = (w.lo.array() <= hi.array() + step_margin).all() &&
                         (w.hi.array() >= lo.array() - step_margin).all();
      if (!meets) continue;
      w.included = true;
      lo = lo.cwiseMin(w.lo);  // the hull with eta adds nothing: eta is inside [lo, hi] already
      hi = hi.cwiseMax(w.hi);
      e.reachable_sets.push_back(w.id);
      grew = true;
    }
  }
  // r(t) <= r_max (the smooth minimum never exceeds its arguments); a step of the centre adds
  // step_margin.
  e.lower = lo.array() - tube.r_max - step_margin;
  e.upper = hi.array() + tube.r_max + step_margin;
  e.bounded = e.lower.allFinite() && e.upper.allFinite();
  return e;
}

Vec SpacecraftVmBound(double j_low, double j_high, double damping_max, double speed,
                      double psi_limit) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!(psi_limit >= 0.0 && psi_limit < kHalfPi) || !(j_low > 0.0 && j_high >= j_low) ||
      !(damping_max >= 0.0) || !(speed >= 0.0)) {
    return Vec::Constant(3, inf);
  }
  // V_M = -T^-1 g, g = J^-1 (w x J w) + T_dot q_dot + J^-1 b w, w = T q_dot (common/plant).
  // ||T||_2 = sqrt(1 + |sin psi|); ||dT/dtheta||_2 = ||dT/dpsi||_2 = 1, so
  // ||T_dot q_dot|| <= (|theta_dot| + |psi_dot|) ||q_dot|| <= sqrt(2) ||q_dot||^2;
  // w x J w = w x (J - c I) w with c = (j_low + j_high) / 2, so
  // ||J^-1 (w x J w)|| <= (j_high - j_low) / (2 j_low) ||w||^2; the rows of T^-1 have norms
  // 1 / cos psi, 1 / cos psi and 1.
  const double t_norm = std::sqrt(1.0 + std::sin(psi_limit));
  const double w = t_norm * speed;
  const double g = (j_high - j_low) / (2.0 * j_low) * w * w + std::sqrt(2.0) * speed * speed +
                   damping_max / j_low * w;
  Vec bound(3);
  bound << g / std::cos(psi_limit), g / std::cos(psi_limit), g;
  return bound;
}

TubeRateBounds ComputeTubeRateBounds(double k1, double k2, double k3, double speed_bound) {
  TubeRateBounds b;
  b.center_rate = std::max(k1, std::hypot(k2, k3));
  b.radius_rate = b.center_rate + speed_bound;
  return b;
}

double GuaranteedTubeRadius(double r_max, double r_min, double nu) {
  return SmoothMinRadius(r_max, r_min, nu).radius;
}

double SoundReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
                                       double p_v_norm, const TubeRateBounds& rates,
                                       double guaranteed_radius) {
  if (!(guaranteed_radius > 0.0)) return std::numeric_limits<double>::infinity();
  // ||x_dot - c_dot|| <= ||x_dot|| + ||c_dot|| <= (v_bar + ||p_v||) + c_bar.
  const double relative_speed = v_max + p_v_norm + rates.center_rate;
  return v_max * ((psi.alpha + psi.theta) * relative_speed + psi.beta * rates.radius_rate) /
         guaranteed_radius;
}

double PaperReferenceAccelerationBound(const BoundedTransformConstants& psi, double v_max,
                                       double p_v_norm, const TubeRateBounds& rates, double r_min) {
  const double speed = v_max + p_v_norm + rates.center_rate;
  return psi.alpha * speed / r_min + psi.beta * rates.radius_rate / r_min +
         psi.theta * speed / r_min;
}

bool FeasibilityReport::feasible() const { return first_failure() == nullptr; }

const FeasibilityCondition* FeasibilityReport::first_failure() const {
  for (const auto& c : conditions) {
    if (!c.holds) return &c;
  }
  return nullptr;
}

std::string FeasibilityReport::failure_message() const {
  const FeasibilityCondition* c = first_failure();
  if (c == nullptr) return "";
  std::ostringstream out;
  out << "condition " << c->name << " fails: required " << c->required << ", available "
      << c->available << " (margin " << c->margin << "); " << c->description;
  return out.str();
}

FeasibilityReport CheckFeasibility(const DesignInputs& design, AccelerationBound bound,
                                   TimeModel time_model) {
  const TubeParameters& tube = design.tube;
  const ControllerParameters& ctl = design.controller;
  const Eigen::Index n = design.bounds.tau_max.size();

  FeasibilityReport r;
  r.bound = bound;
  r.time_model = time_model;
  r.psi = ComputeBoundedTransformConstants(ctl.psi_a);
  r.rates = ComputeTubeRateBounds(tube.k1, tube.k2, tube.k3, design.speed_bound);
  const double p_v_norm = ctl.p_v.norm();
  r.required_v = p_v_norm + r.rates.center_rate + r.rates.radius_rate;
  r.minimum_radius = GuaranteedTubeRadius(tube.r_max, tube.r_min, tube.nu);
  r.sound = Figures(
      AccelerationBound::kSound, r.minimum_radius,
      SoundReferenceAccelerationBound(r.psi, ctl.v_max, p_v_norm, r.rates, r.minimum_radius),
      design);
  r.paper = Figures(
      AccelerationBound::kPaper, tube.r_min,
      PaperReferenceAccelerationBound(r.psi, ctl.v_max, p_v_norm, r.rates, tube.r_min), design);
  const AccelerationBoundFigures& chosen = bound == AccelerationBound::kSound ? r.sound : r.paper;
  r.reference_acceleration = chosen.reference_acceleration;
  r.required_tau = chosen.required_tau;

  Add(r, "v_bar", "eqn:v_bar_feas: v_bar >= ||p_v|| + c_bar + r_bar", r.required_v, ctl.v_max,
      false);
  for (Eigen::Index i = 0; i < n; ++i) {
    Add(r, Indexed("tau_bar", i),
        std::string(kTauDescription) + (bound == AccelerationBound::kSound
                                            ? " (a_r: sound bound)"
                                            : " (a_r: the paper's statement)"),
        r.required_tau[i], design.bounds.tau_max[i], false);
  }
  // r_lo > 0 needs e^{-nu r_max} + e^{-nu r_min} < 1; nu > ln 2 / min(r_max, r_min) ensures it
  // (the paper's ln 2 / r_min only when r_max >= r_min).
  Add(r, "nu", "Theorem 1 (iii): nu > ln 2 / min(r_min, r_max) keeps r(t) > 0",
      std::log(2.0) / std::min(tube.r_min, tube.r_max), tube.nu, true);
  Add(r, "r_max<=d_S", "eqn:rad_max: r_max <= d_S (radius of the initial set)", tube.r_max,
      design.initial_set.radius, false);
  Add(r, "r_max<=d_T", "eqn:rad_max: r_max <= d_T (radius of the target set)", tube.r_max,
      design.target_set.radius, false);
  Add(r, "r_max<=r_a", "eqn:rad_max: r_max <= r_a (acting radius)", tube.r_max, tube.acting_radius,
      false);
  // At the margin d^(j) = 0 the centre moves away at >= k2 - ||o_dot||: strictly positive only
  // when k2 > v_o (with k2 = v_o, J_dot can be 0 and the centre can slide along the margin).
  Add(r, "k2>v_o", "Theorem 1 (ii): k2 > v_o so dJ/dt > 0 at the margin of every unsafe set",
      design.speed_bound, tube.k2, true);
  // With sets 2 r_a apart (Assumption 4), a set at its margin (d1 = r_min) is the nearest, and so
  // the one driving eqn:cen_dyn, only if the others are farther: d1' >= 2 r_a - r_min > r_min.
  Add(r, "r_a>r_min", "Assumption 4 + nearest set drives eqn:cen_dyn: r_a > r_min", tube.r_min,
      tube.acting_radius, true);
  for (Eigen::Index i = 0; i < n; ++i) {
    Add(r, Indexed("q_v<p_v", i), "eqn:funnel: 0 < q_v < p_v", ctl.q_v[i], ctl.p_v[i], true);
  }
  // The controller holds each command for a step of dt (docs/CERTIFICATE.md, "Sampled-data
  // execution"): between two samples the held command and the drift must not carry eps_v,i across
  // the funnel. Continuous time has no such step; the paper's certificate lacks the condition.
  r.sampled = ComputeSampledDataFunnel(design, r.psi, r.reference_acceleration, r.minimum_radius);
  if (time_model == TimeModel::kSampled) {
    for (Eigen::Index i = 0; i < n; ++i) {
      Add(r, Indexed("sampled_funnel", i),
          "sampled-data funnel at dt (correction, the paper is continuous-time): "
          "max(sup K_hi Psi(s) - s, sup s - K_lo Psi(s)) + drift < 1",
          r.sampled.index[i], 1.0, true);
    }
  }
  if (design.body_torque_max.size() > 0) {
    // 1/m_i <= J_k <= 1/m_lower (Assumption 2 and the m_i bound for M = J), so J_i / J_k <= m_i /
    // m_lower; the attitude is not restricted.
    r.body_torque_bound =
        SpacecraftBodyTorqueBound(design.bounds.tau_max, InertiaRatioBound(design.bounds));
    for (Eigen::Index i = 0; i < design.body_torque_max.size(); ++i) {
      Add(r, Indexed("body_torque", i),
          "spacecraft allocation J T(q) J^-1 tau over every attitude and J_i/J_k <= m_i/m_lower "
          "within plant.body_torque_max",
          i < r.body_torque_bound.size() ? r.body_torque_bound[i]
                                         : std::numeric_limits<double>::quiet_NaN(),
          design.body_torque_max[i], false);
    }
  }
  // Where the tube can go, and whether the designer's bounds hold there (docs/CERTIFICATE.md,
  // "Where the tube can go"): the certificate's premises are stated on the tube.
  r.enclosure = ComputeTubeEnclosure(tube, design.initial_obstacles, design.horizon,
                                     r.rates.center_rate * std::max(design.sample_period, 0.0));
  const PlantBounds& b = design.bounds;
  const bool has_domain = b.domain_lower.size() > 0 || b.domain_upper.size() > 0;
  if (has_domain) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dom_lo = i < b.domain_lower.size() ? b.domain_lower[i] : -kInf;
      const double dom_hi = i < b.domain_upper.size() ? b.domain_upper[i] : kInf;
      const double enc_lo = i < r.enclosure.lower.size() ? r.enclosure.lower[i] : -kInf;
      const double enc_hi = i < r.enclosure.upper.size() ? r.enclosure.upper[i] : kInf;
      // How far the tube can reach past the domain (<= 0 holds); inf - inf cannot occur (the
      // domain bounds are finite or absent).
      const double excess = std::max(dom_lo == -kInf ? -kInf : dom_lo - enc_lo,
                                     dom_hi == kInf ? -kInf : enc_hi - dom_hi);
      std::ostringstream what;
      what << "every tube ball inside bounds.domain, where the designer's bounds hold: the tube "
              "can reach ["
           << enc_lo << ", " << enc_hi << "] on axis " << i << ", the domain is [" << dom_lo << ", "
           << dom_hi << "] (required: how far the tube reaches past it, <= 0)";
      Add(r, Indexed("domain", i), what.str(), excess, 0.0, false);
    }
  }
  if (design.spacecraft) {
    // V_M of Euler's equations grows as 1 / cos psi: bounded only on a domain that keeps |psi|
    // below pi/2, which only bounds.domain (with the domain[i] rows) provides.
    double psi_limit = kInf;
    if (b.domain_lower.size() > 2 && b.domain_upper.size() > 2) {
      psi_limit = std::max(std::abs(b.domain_lower[2]), std::abs(b.domain_upper[2]));
    }
    const double speed = ctl.v_max + p_v_norm;  // ||q_dot|| <= v_bar + ||p_v|| in the funnel
    r.spacecraft_vm_bound = SpacecraftVmBound(1.0 / b.m_i, 1.0 / b.m_lower,
                                              design.spacecraft->damping_max, speed, psi_limit);
    std::ostringstream what;
    what << "spacecraft V_M over |psi| <= " << psi_limit
         << " rad (bounds.domain; unbounded at psi = pi/2), ||q_dot|| <= v_bar + ||p_v|| = "
         << speed
         << " rad/s, J in [1/m_i, 1/m_lower], damping <= plant.damping: bounds.vm_max "
            "must cover it";
    for (Eigen::Index i = 0; i < std::min<Eigen::Index>(n, 3); ++i) {
      Add(r, Indexed("vm_max", i), what.str(), r.spacecraft_vm_bound[i],
          i < b.vm_max.size() ? b.vm_max[i] : std::numeric_limits<double>::quiet_NaN(), false);
    }
  }
  AddStartConditions(r, design);
  if (!design.initial_obstacles.empty()) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : design.initial_obstacles) {
      clearance = std::min(clearance, (tube.start - o.center).norm() - o.radius);
    }
    Add(r, "start_clear", "Theorem 1 (ii): every unsafe set starts >= r_min from c(0)", tube.r_min,
        clearance, false);
  }

  // The continuous-time verdict each bound gives: its own tau rows and every other condition but
  // the sampled-data rows (report.sampled.holds says whether those hold).
  bool others_hold = true;
  for (const FeasibilityCondition& c : r.conditions) {
    const bool per_bound = c.name.rfind("tau_bar[", 0) == 0;
    const bool sampled_row = c.name.rfind("sampled_funnel[", 0) == 0;
    if (!per_bound && !sampled_row) others_hold = others_hold && c.holds;
  }
  r.sound.feasible = others_hold && r.sound.tau_holds;
  r.paper.feasible = others_hold && r.paper.tau_holds;
  return r;
}

}  // namespace stt
