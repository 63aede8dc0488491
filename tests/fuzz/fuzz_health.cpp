// Fuzz target: bytes of rt/stt/health -> HealthReport adapter (the plant's stack report reads it).
#include "message_harness.hpp"
#include "stt_msgs/msg/HealthPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_health", stt_msgs::msg::HealthPubSubType, stt::dds::HealthReport) {
  using stt::dds::HealthState;
  const stt::dds::HealthReport& h = r.value;
  Expect(!h.node.empty(), kTarget, "accepted an empty node");
  Expect(static_cast<unsigned>(h.state) <= static_cast<unsigned>(HealthState::kStopping), kTarget,
         "accepted a state outside HealthState");
  Expect(!std::isnan(h.input_age), kTarget, "accepted a NaN input_age");
  Expect(std::string(ToString(h.state)) != "unknown", kTarget, "state has no name");
}
