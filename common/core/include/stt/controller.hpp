// The two-stage input-constrained controller (eqn:control_law) and its funnel (eqn:funnel).
#pragma once

#include <cstdint>

#include "stt/bounded_transform.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"

namespace stt {

// The input bound \bar tau is not here: it is the plant's (PlantBounds::tau_max, scenario key
// bounds.tau_max), stored there alone and passed to the control law when it is constructed.
struct ControllerParameters {
  double v_max = 0.0;  // \bar v, magnitude of the stage-1 velocity reference (units/s)
  double mu_v = 0.0;   // funnel decay rate (1/s)
  Vec p_v;             // initial funnel width per axis (units/s)
  Vec q_v;             // steady-state funnel width per axis (units/s), 0 < q_v < p_v
  double psi_a = 1.0;  // exponent a of the Appendix A transformation
};

// Why an output is not the plain control law. Bit flags; 0 means nominal.
enum ControlFlag : std::uint32_t {
  kControlNominal = 0,
  kControlNonFiniteState = 1u << 0,     // x or v not finite: tau = 0
  kControlNonFiniteTube = 1u << 1,      // c, r not finite or r <= 0: bounded brake on v
  kControlDimensionMismatch = 1u << 2,  // inputs of the wrong dimension: tau = 0
  kControlOutsideTube = 1u << 3,        // e1 >= 1 (informative; the law still applies)
  kControlOutsideFunnel = 1u << 4,      // some |eps_v,i| >= 1 (informative)
  kControlStaleInput = 1u << 5,         // set by the caller when it commands the stale brake
};

struct ControlOutput {
  Vec tau;          // commanded generalized force, |tau_i| <= tau_max_i always
  double e1 = 0.0;  // ||x - c|| / r
  Vec v_r;          // stage-1 velocity reference
  Vec e_v;          // v - v_r
  Vec rho_v;        // funnel half-width rho_v(t)
  Vec eps_v;        // e_v / rho_v, component-wise
  std::uint32_t flags = kControlNominal;
};

// Interface shared by the paper's controller and the Real-Time STT baseline.
class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  virtual ControlOutput compute(const PlantState& state, const TubeSample& tube) const = 0;
};

// The defined safe output both control laws start from and return on unusable inputs: tau = 0
// and zero diagnostics of the parameters' dimension (that of p_v), rho_v = p_v, no flags.
ControlOutput ZeroControlOutput(const ControllerParameters& p);

// rho_v(t) = e^{-mu_v t} (p_v - q_v) + q_v.
Vec FunnelWidth(double t, double mu_v, const Vec& p_v, const Vec& q_v);

class InputConstrainedController final : public ControlLaw {
 public:
  // Throws std::invalid_argument naming the scenario key (bounds.tau_max for tau_max, ...) when
  // a parameter breaks its rule in the parameter table (docs/SCENARIO.md).
  // tau_max: \bar tau per axis (N or N m), all > 0, the plant's bound (PlantBounds::tau_max).
  InputConstrainedController(ControllerParameters parameters, Vec tau_max);
  const ControllerParameters& parameters() const { return p_; }
  const Vec& tau_max() const { return tau_max_; }
  const BoundedTransform& psi() const { return psi_; }
  ControlOutput compute(const PlantState& state, const TubeSample& tube) const override;
  // tau_i = -Psi(v_i / p_v,i) tau_max_i: drives the velocity to zero within the input bound.
  // Used when the tube is unusable or stale. Non-finite v gives tau = 0.
  Vec brake(const Vec& v) const;

 private:
  ControllerParameters p_;
  Vec tau_max_;
  BoundedTransform psi_;
};

}  // namespace stt
