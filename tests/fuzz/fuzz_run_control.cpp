// Fuzz target: bytes of rt/stt/run_control (the plant contract's run control: started, finished,
// fault, aborted; docs/BRIDGE.md) -> RunControl adapter -> what every stage does with it
// (TakeRunEnded): RUN_STARTED gives the run's time origin (stt::RunTimeBase), finished/aborted
// end the stage's loop.
#include "message_harness.hpp"
#include "stt/run_time_base.hpp"
#include "stt_msgs/msg/RunControlPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_run_control", stt_msgs::msg::RunControlPubSubType,
                        stt::dds::RunControlEvent) {
  using stt::dds::RunControlKind;
  const stt::dds::RunControlEvent& e = r.value;
  Expect(std::isfinite(e.t), kTarget, "accepted a non-finite t");
  Expect(e.kind == RunControlKind::kStarted || e.kind == RunControlKind::kFinished ||
             e.kind == RunControlKind::kFault || e.kind == RunControlKind::kAborted,
         kTarget, "accepted a kind outside RunControlKind");
  // The origin a RUN_STARTED sets (STT_DEMAND: finite) and a state's time relative to it.
  stt::RunTimeBase base;
  base.announce_start(e.t);
  Expect(base.has_origin() && base.relative(e.t) == 0.0, kTarget,
         "the announced start is not the run's origin");
}
