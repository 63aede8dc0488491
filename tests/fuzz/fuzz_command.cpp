// Fuzz target: bytes of rt/stt/command -> CommandSample adapter (what the plant applies).
#include "message_harness.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_command", stt_msgs::msg::CommandPubSubType, stt::dds::CommandSample) {
  const stt::ControlOutput& u = r.value.control;
  Expect(std::isfinite(r.value.t), kTarget, "accepted a non-finite t");
  Expect(FiniteOfLength(u.tau, n), kTarget, "accepted tau not finite of length n");
  Expect(!std::isnan(u.e1), kTarget, "accepted a NaN e1");
  Expect(EmptyOrFiniteOfLength(u.v_r, n) && EmptyOrFiniteOfLength(u.e_v, n) &&
             EmptyOrFiniteOfLength(u.rho_v, n) && EmptyOrFiniteOfLength(u.eps_v, n),
         kTarget, "accepted a diagnostic vector not empty or finite of length n");
}
