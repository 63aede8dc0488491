// The run's time origin on the plant's clock. A robot's clock may have any epoch (a ROS clock, a
// boot clock, the simulator's 0); the tube and the funnel are functions of the time since the
// run started. The origin is the run's start time when run control announced it before the first
// state, otherwise the first state's time. For the simulator both are 0, so relative times equal
// the plant's bit for bit (t - 0.0 == t).
#pragma once

#include <cmath>
#include <optional>

#include "stt/demand.hpp"

namespace stt {

class RunTimeBase {
 public:
  // The run started at plant time `t0_s` (run control). Ignored once an origin is set.
  void announce_start(double t0_s) {
    STT_DEMAND(std::isfinite(t0_s));
    if (!origin_s_) origin_s_ = t0_s;
  }
  // s since the origin of plant time `t_s`; the first call sets the origin when none is set.
  double relative(double t_s) {
    if (!origin_s_) origin_s_ = t_s;
    return t_s - *origin_s_;
  }
  bool has_origin() const { return origin_s_.has_value(); }
  // Only with has_origin().
  double origin() const {
    STT_DEMAND(origin_s_.has_value());
    return *origin_s_;
  }

 private:
  std::optional<double> origin_s_;
};

}  // namespace stt
