// First-order extrapolation of a tube sample to the time of the state a controller acts on.
// A realtime controller receives tube samples whenever the network delivers them (in bursts on a
// loaded host) and plant states on their own clock. Holding the last sample makes the centre the
// controller sees stand still and then jump; evaluating the tube at the state's time instead,
//   c(t_x) ~ c(t_s) + (t_x - t_s) dc/dt,   r(t_x) ~ r(t_s) + (t_x - t_s) dr/dt  (kept >= r_floor),
// keeps it continuous whatever the delivery jitter. Both the held sample and the extrapolation
// differ from the true tube by at most c_bar |t_x - t_s| (centre) and r_bar |t_x - t_s| (radius)
// per term (Lemma lem:STT_bound bounds the sample's rates and the true motion), so the
// extrapolation's error is at most 2 c_bar |age| and 2 r_bar |age| (docs/CERTIFICATE.md); beyond
// `max_age_s` the sample counts as stale and the controller brakes instead. Eigen only.
#pragma once

#include <algorithm>
#include <cmath>

#include "stt/tube.hpp"

namespace stt {

struct TubeAtTime {
  TubeSample sample;   // the tube at t_x (t, centre, radius extrapolated; rates and flags kept)
  double age_s = 0.0;  // t_x - t_s: > 0 when the sample is older than the state (s)
  bool fresh = false;  // |age_s| <= max_age_s and every input finite
};

// The tube sample `s` extrapolated to `t_x` (s, the time of the state acted on). The radius is
// kept >= r_floor (> 0, the same units; a lower bound of the true radius such as the
// certificate's r_lo, so that clamping can only reduce the error). Not fresh when |t_x - t_s|
// exceeds max_age_s (>= 0) or anything is not finite; the sample is then returned unchanged
// apart from t.
inline TubeAtTime ExtrapolateTube(const TubeSample& s, double t_x, double max_age_s,
                                  double r_floor) {
  TubeAtTime out;
  out.sample = s;
  out.age_s = t_x - s.t;
  out.fresh = std::isfinite(out.age_s) && std::abs(out.age_s) <= max_age_s && r_floor > 0.0 &&
              s.center.allFinite() && s.center_rate.allFinite() &&
              s.center.size() == s.center_rate.size() && std::isfinite(s.radius) &&
              std::isfinite(s.radius_rate);
  if (!out.fresh) return out;
  out.sample.t = t_x;
  out.sample.center = s.center + out.age_s * s.center_rate;
  out.sample.radius = std::max(s.radius + out.age_s * s.radius_rate, r_floor);
  return out;
}

}  // namespace stt
