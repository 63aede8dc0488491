// Fuzz target: bytes of rt/stt/plant_state -> PlantState adapter -> controller stage.
#include "controller_check.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_plant_state", stt_msgs::msg::PlantStatePubSubType, stt::PlantState) {
  const stt::PlantState& s = r.value;
  Expect(std::isfinite(s.t), kTarget, "accepted a non-finite t");
  Expect(FiniteOfLength(s.x, n) && FiniteOfLength(s.v, n), kTarget,
         "accepted x or v not finite of length n");
  const ControllerFixture& f = Controller(n);
  ExpectWithinInputBound(kTarget, f.controller.Step(s, f.nominal_tube).tau, f, "Step");
  ExpectWithinInputBound(kTarget, f.controller.BrakeTau(s.v), f, "BrakeTau");
}
