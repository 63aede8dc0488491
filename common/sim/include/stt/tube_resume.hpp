// A restarted tube generator in the middle of a realtime run: the tube state it resumes with. The
// last tube it checkpointed (t_ck, c_ck) is advanced to the plant's time with the tube law; a
// checkpoint that cannot belong to this run, or whose advanced tube no longer holds the robot,
// is refused and the centre is set on the plant's configuration instead (e1 = 0). No middleware.
#pragma once

#include <optional>
#include <string>

#include "stt/obstacle_tracker.hpp"
#include "stt/stages.hpp"
#include "stt/tube.hpp"

namespace stt {

// The centre of `checkpoint` advanced from checkpoint.t to t_s by explicit Euler steps of at most
// max_step_s (the run's dt: the same integration the uninterrupted generator does), each
// evaluated with `estimates` (the newest there are; the obstacles' positions during the outage
// are not known any better). t_s must not precede checkpoint.t; max_step_s > 0.
TubeState AdvanceTubeTo(const TubeStage& stage, const TubeState& checkpoint, double t_s,
                        const TrackerOutput& estimates, double max_step_s);

struct TubeResume {
  bool from_checkpoint = false;  // false: centre on x (no checkpoint, or refused)
  TubeState state;               // the tube state at the plant's time t_s
  std::string refusal;           // why the checkpoint was not used ("" when it was, or none)
};

// The state a restarted generator resumes with at plant time t_s with the robot at x: the
// checkpoint advanced to t_s (AdvanceTubeTo) when it exists, is of the same dimension and finite,
// was taken at most max_age_s before t_s and not after it (a later one is of another run), and
// the advanced tube Gamma(t_s) contains x (otherwise the first tube would be an immediate tube
// exit); otherwise {t_s, x} with the reason.
TubeResume ResumeTube(const TubeStage& stage, const std::optional<TubeState>& checkpoint,
                      double t_s, const Vec& x, const TrackerOutput& estimates, double max_step_s,
                      double max_age_s);

}  // namespace stt
