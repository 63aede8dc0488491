// Fuzz target: bytes of rt/stt/health -> HealthReport adapter (the plant's stack report reads it).
#include "message_harness.hpp"
#include "stt_msgs/msg/HealthPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stt::fuzz;
  using stt::dds::HealthState;
  static const char* const kTarget = "fuzz_health";
  return FuzzMessage<stt_msgs::msg::HealthPubSubType>(
      kTarget, data, size,
      [](const auto& m, int, stt::dds::DropCounter& drops) { return FromMsg(m, drops); },
      [](const stt::dds::Received<stt::dds::HealthReport>& r, int) {
        const stt::dds::HealthReport& h = r.value;
        Expect(r.meta.seq >= 0, kTarget, "accepted a negative seq");
        Expect(!h.node.empty(), kTarget, "accepted an empty node");
        Expect(static_cast<unsigned>(h.state) <= static_cast<unsigned>(HealthState::kStopping),
               kTarget, "accepted a state outside HealthState");
        Expect(!std::isnan(h.input_age), kTarget, "accepted a NaN input_age");
        Expect(std::string(ToString(h.state)) != "unknown", kTarget, "state has no name");
      });
}
