#include "stt/tube_resume.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace stt {

TubeState AdvanceTubeTo(const TubeStage& stage, const TubeState& checkpoint, double t_s,
                        const TrackerOutput& estimates, double max_step_s) {
  if (!(max_step_s > 0.0)) throw std::logic_error("AdvanceTubeTo: max_step_s must be > 0");
  if (!(t_s >= checkpoint.t)) throw std::logic_error("AdvanceTubeTo: t_s precedes the checkpoint");
  TubeState state = checkpoint;
  // Steps of max_step_s, the last one shorter; a remainder below 1e-12 s is rounding only.
  while (t_s - state.t > 1e-12) {
    const double step = std::min(max_step_s, t_s - state.t);
    const TubeSample sample = stage.Evaluate(state, state.t, estimates);
    state = stage.Advance(state, sample, step);
  }
  state.t = t_s;
  return state;
}

TubeResume ResumeTube(const TubeStage& stage, const std::optional<TubeState>& checkpoint,
                      double t_s, const Vec& x, const TrackerOutput& estimates, double max_step_s,
                      double max_age_s) {
  TubeResume out;
  out.state = TubeState{t_s, x};
  std::ostringstream why;
  if (!checkpoint) {
    out.refusal = "no checkpoint";
    return out;
  }
  const TubeState& ck = *checkpoint;
  if (ck.center.size() != x.size() || !ck.center.allFinite() || !std::isfinite(ck.t)) {
    why << "checkpoint of dimension " << ck.center.size() << " or not finite (run dimension "
        << x.size() << ")";
  } else if (ck.t > t_s) {
    why << "checkpoint of t = " << ck.t << " s is later than the plant's t = " << t_s
        << " s (another run)";
  } else if (t_s - ck.t > max_age_s) {
    why << "checkpoint of t = " << ck.t << " s is older than " << max_age_s
        << " s at the plant's t = " << t_s << " s";
  } else {
    const TubeState advanced = AdvanceTubeTo(stage, ck, t_s, estimates, max_step_s);
    const TubeSample sample = stage.Evaluate(advanced, t_s, estimates);
    const double distance = (x - advanced.center).norm();
    if (!(distance < sample.radius)) {
      why << "the robot is " << distance << " from the advanced centre, outside its radius "
          << sample.radius;
    } else {
      out.from_checkpoint = true;
      out.state = advanced;
      return out;
    }
  }
  out.refusal = why.str();
  return out;
}

}  // namespace stt
