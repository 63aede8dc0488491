// Fuzz target: bytes of rt/stt/sim_events (the plant's run control: started, finished, aborted,
// faults, contacts; every stage leaves its loop on finished/aborted) -> SimEvent adapter.
#include "message_harness.hpp"
#include "stt_msgs/msg/SimEventPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_sim_events", stt_msgs::msg::SimEventPubSubType, stt::dds::SimEvent) {
  using stt::dds::SimEventKind;
  const stt::dds::SimEvent& e = r.value;
  Expect(std::isfinite(e.t) && !std::isnan(e.value), kTarget,
         "accepted a non-finite t or a NaN value");
  Expect(e.kind == SimEventKind::kContact || e.kind == SimEventKind::kRunStarted ||
             e.kind == SimEventKind::kRunFinished || e.kind == SimEventKind::kFault ||
             e.kind == SimEventKind::kRunAborted,
         kTarget, "accepted a kind outside SimEventKind");
}
