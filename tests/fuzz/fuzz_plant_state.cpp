// Fuzz target: bytes of rt/stt/plant_state -> PlantState adapter -> controller stage.
#include "controller_check.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stt::fuzz;
  static const char* const kTarget = "fuzz_plant_state";
  return FuzzMessage<stt_msgs::msg::PlantStatePubSubType>(
      kTarget, data, size,
      [](const auto& m, int n, stt::dds::DropCounter& drops) { return FromMsg(m, n, drops); },
      [](const stt::dds::Received<stt::PlantState>& r, int n) {
        const stt::PlantState& s = r.value;
        Expect(r.meta.seq >= 0, kTarget, "accepted a negative seq");
        Expect(std::isfinite(s.t), kTarget, "accepted a non-finite t");
        Expect(FiniteOfLength(s.x, n) && FiniteOfLength(s.v, n), kTarget,
               "accepted x or v not finite of length n");
        const ControllerFixture& f = Controller(n);
        ExpectWithinInputBound(kTarget, f.controller.Step(s, f.nominal_tube).tau, f, "Step");
        ExpectWithinInputBound(kTarget, f.controller.BrakeTau(s.v), f, "BrakeTau");
      });
}
