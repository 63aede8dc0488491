// The shared part of the message fuzz targets: fuzz input -> SerializedPayload -> the generated
// PubSubType's deserialize -> the topic's adapter (stt::dds::FromMsg, the one place IDL meets the
// core) for n = 2 and n = 3 -> the core. A sample the deserializer refuses never reaches the
// stack (Fast DDS drops it); one the adapter refuses must be counted exactly once in the
// DropCounter; one it accepts must have a valid header and hold finite, in-range values, checked
// by the target's own check, which also feeds it to the core stage that consumes it. A target
// file is STT_FUZZ_MESSAGE_TARGET(name, PubSubType, core type) and its checks on the core type, so
// an IDL rename touches the type name and nothing else.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "stt/dds/adapters.hpp"
#include "stt/dds/participant.hpp"
#include "stt/scenario.hpp"
#include "stt/types.hpp"

namespace stt::fuzz {

[[noreturn]] inline void Finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "%s: finding: %s\n", target, what.c_str());
  std::abort();
}

// Aborts (a finding) unless `condition`.
inline void Expect(bool condition, const char* target, const std::string& what) {
  if (!condition) Finding(target, what);
}

inline bool FiniteOfLength(const Vec& v, int n) { return v.size() == n && v.allFinite(); }
// A diagnostic vector: empty or finite of length n.
inline bool EmptyOrFiniteOfLength(const Vec& v, int n) {
  return v.size() == 0 || FiniteOfLength(v, n);
}

// The scenarios the core stages of the targets are built from (shipped case studies, one per
// dimension), loaded once.
const Scenario& ScenarioOfDimension(int n);

// Deserializes `data` as the stack's readers do (the generated PubSubType behind
// stt::dds::NoThrowType); false when the deserializer refuses.
template <class PubSubType>
bool Deserialize(const std::uint8_t* data, std::size_t size, typename PubSubType::type& out) {
  if (size == 0 || size > 65536) return false;  // no DDS sample of the stack is larger
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  dds::NoThrowType<PubSubType> type;
  return type.deserialize(&payload, &out);
}

// The topic's adapter: FromMsg(msg, n, drops) for the sized payloads, FromMsg(msg, drops) for
// the others (health, sim events, run control).
template <class Msg>
auto Convert(const Msg& m, int n, dds::DropCounter& drops) -> decltype(dds::FromMsg(m, n, drops)) {
  return dds::FromMsg(m, n, drops);
}
template <class Msg>
auto Convert(const Msg& m, int, dds::DropCounter& drops) -> decltype(dds::FromMsg(m, drops)) {
  return dds::FromMsg(m, drops);
}

// check(received, n) aborts on a finding. Every accepted sample also has a header the stack can
// order by: seq >= 0, stamp >= 0.
template <class PubSubType, class Check>
int FuzzMessage(const char* target, const std::uint8_t* data, std::size_t size, Check check) {
  typename PubSubType::type msg;
  if (!Deserialize<PubSubType>(data, size, msg)) return 0;
  for (int n : {2, 3}) {
    dds::DropCounter drops;
    const auto received = Convert(msg, n, drops);
    if (received) {
      Expect(drops.total() == 0, target, "an accepted sample was counted as dropped");
      Expect(received->meta.seq >= 0 && received->meta.stamp_ns >= 0, target,
             "accepted a negative seq or stamp");
      check(*received, n);
    } else {
      Expect(drops.total() == 1, target,
             "a rejected sample was counted " + std::to_string(drops.total()) + " times");
      Expect(!drops.last_reason().empty(), target, "a rejected sample has no reason");
    }
  }
  return 0;
}

}  // namespace stt::fuzz

// A message fuzz target, as gtest's TEST: the braces that follow are the body of its check, which
// sees `r` (the accepted stt::dds::Received<CORE_TYPE>), `n` (the dimension, 2 or 3) and
// `kTarget` (NAME, for Expect), in namespace stt::fuzz.
//   STT_FUZZ_MESSAGE_TARGET("fuzz_tube", stt_msgs::msg::TubePubSubType, stt::TubeSample) { ... }
#define STT_FUZZ_MESSAGE_TARGET(NAME, PUB_SUB_TYPE, CORE_TYPE)                         \
  namespace stt::fuzz {                                                                \
  static constexpr char kTarget[] = NAME;                                              \
  static void TargetCheck(const stt::dds::Received<CORE_TYPE>& r, int n);              \
  }                                                                                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {  \
    return stt::fuzz::FuzzMessage<PUB_SUB_TYPE>(stt::fuzz::kTarget, data, size,        \
                                                stt::fuzz::TargetCheck);               \
  }                                                                                    \
  void stt::fuzz::TargetCheck([[maybe_unused]] const stt::dds::Received<CORE_TYPE>& r, \
                              [[maybe_unused]] int n)
