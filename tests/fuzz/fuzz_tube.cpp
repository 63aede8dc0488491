// Fuzz target: bytes of rt/stt/tube -> TubeSample adapter -> controller stage.
#include "controller_check.hpp"
#include "stt_msgs/msg/TubePubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_tube", stt_msgs::msg::TubePubSubType, stt::TubeSample) {
  const stt::TubeSample& s = r.value;
  Expect(std::isfinite(s.t) && std::isfinite(s.radius) && std::isfinite(s.radius_rate), kTarget,
         "accepted a non-finite t, radius or radius_rate");
  Expect(FiniteOfLength(s.center, n) && FiniteOfLength(s.center_rate, n), kTarget,
         "accepted center or center_rate not finite of length n");
  Expect(s.mode == stt::TubeMode::kGoal || s.mode == stt::TubeMode::kAvoid, kTarget,
         "accepted a mode outside TubeMode");
  Expect(!std::isnan(s.nearest_distance), kTarget, "accepted a NaN nearest_distance");
  Expect(s.acting_sets >= 0 && s.crowded >= 0, kTarget, "accepted a negative count");
  const ControllerFixture& f = Controller(n);
  ExpectWithinInputBound(kTarget, f.controller.Step(f.nominal_state, s).tau, f, "Step");
}
