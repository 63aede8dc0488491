// The earlier Real-Time STT (Das, Upadhyay, Jagtap, IEEE RA-L 2026) used as the comparison
// baseline: prescribed-time target term, distance-growing obstacle push, smooth-min radius, and
// an unbounded log-barrier funnel controller. It enforces no input bound by design.
#pragma once

#include "stt/controller.hpp"
#include "stt/tube.hpp"

namespace stt {

struct RtSttParameters {
  double t_c = 0.0;   // s, prescribed reaching time
  double gain = 0.0;  // k of u = -k ln((1 + e)/(1 - e)) (...), for both stages
};

// c_dot = k1 t_c/(t_c - t) (eta - c)                       when no unsafe set is within r_a,
// c_dot = lambda k1 t_c/(t_c - t) (eta - c) + (1 - lambda) (k2 (r_a/d - 1) ... ) m + k3 v
// otherwise (lambda = d / r_a). The prescribed-time gain is held at its value 1 ms before t_c and
// the target term is used as is afterwards.
class RtSttTubeGenerator final : public TubeLaw {
 public:
  // Throws std::invalid_argument naming the scenario key, as TubeGenerator and for rt_stt.*.
  RtSttTubeGenerator(TubeParameters tube, RtSttParameters rt);
  TubeState initial_state() const override;
  TubeSample evaluate(const TubeState& state,
                      const std::vector<Obstacle>& obstacles) const override;

 private:
  TubeParameters p_;
  RtSttParameters rt_;
};

// Second-order counterpart of the first-order RT-STT law:
//   v_r = -k ln((1 + e1)/(1 - e1)) e1_hat,  tau_i = -k ln((1 + eps_i)/(1 - eps_i)),
// eps = e_v / rho_v with the same funnel as the proposed controller. Unbounded: its output is
// NOT clipped to tau_max (that is the point of the comparison). Errors at or beyond the barrier
// are evaluated at 1 - 1e-12 so the output stays finite.
class RtSttController final : public ControlLaw {
 public:
  // Throws std::invalid_argument naming the scenario key, as InputConstrainedController (tau_max
  // is checked as there, not applied).
  RtSttController(ControllerParameters parameters, const Vec& tau_max, RtSttParameters rt);
  ControlOutput compute(const PlantState& state, const TubeSample& tube) const override;

 private:
  ControllerParameters p_;
  RtSttParameters rt_;
};

}  // namespace stt
