// Fuzz target: bytes of rt/stt/command -> CommandSample adapter (what the plant applies).
#include "message_harness.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stt::fuzz;
  static const char* const kTarget = "fuzz_command";
  return FuzzMessage<stt_msgs::msg::CommandPubSubType>(
      kTarget, data, size,
      [](const auto& m, int n, stt::dds::DropCounter& drops) { return FromMsg(m, n, drops); },
      [](const stt::dds::Received<stt::dds::CommandSample>& r, int n) {
        const stt::ControlOutput& u = r.value.control;
        Expect(r.meta.seq >= 0, kTarget, "accepted a negative seq");
        Expect(std::isfinite(r.value.t), kTarget, "accepted a non-finite t");
        Expect(FiniteOfLength(u.tau, n), kTarget, "accepted tau not finite of length n");
        Expect(!std::isnan(u.e1), kTarget, "accepted a NaN e1");
        Expect(EmptyOrFiniteOfLength(u.v_r, n) && EmptyOrFiniteOfLength(u.e_v, n) &&
                   EmptyOrFiniteOfLength(u.rho_v, n) && EmptyOrFiniteOfLength(u.eps_v, n),
               kTarget, "accepted a diagnostic vector not empty or finite of length n");
      });
}
