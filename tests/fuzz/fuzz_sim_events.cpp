// Fuzz target: bytes of rt/stt/sim_events (the plant's run control: started, finished, aborted,
// faults, contacts; every stage leaves its loop on finished/aborted) -> SimEvent adapter.
#include "message_harness.hpp"
#include "stt_msgs/msg/SimEventPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stt::fuzz;
  using stt::dds::SimEventKind;
  static const char* const kTarget = "fuzz_sim_events";
  return FuzzMessage<stt_msgs::msg::SimEventPubSubType>(
      kTarget, data, size,
      [](const auto& m, int, stt::dds::DropCounter& drops) { return FromMsg(m, drops); },
      [](const stt::dds::Received<stt::dds::SimEvent>& r, int) {
        const stt::dds::SimEvent& e = r.value;
        Expect(r.meta.seq >= 0, kTarget, "accepted a negative seq");
        Expect(std::isfinite(e.t) && !std::isnan(e.value), kTarget,
               "accepted a non-finite t or a NaN value");
        Expect(e.kind == SimEventKind::kContact || e.kind == SimEventKind::kRunStarted ||
                   e.kind == SimEventKind::kRunFinished || e.kind == SimEventKind::kFault ||
                   e.kind == SimEventKind::kRunAborted,
               kTarget, "accepted a kind outside SimEventKind");
      });
}
