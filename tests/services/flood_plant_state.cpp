// stt_flood_plant_state DOMAIN PROFILE_XML SECONDS: a participant that publishes garbage on
// rt/stt/plant_state as fast as it can for SECONDS (or until SIGTERM/SIGINT), through a raw
// TopicDataType registered under the plant-state type name (so it matches the stack's readers):
// bytes that do not deserialize (random, truncated, wrong encapsulation) and well-formed samples
// the adapter must drop (NaN/inf fields, wrong dimension, negative seq). Prints what it wrote.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "stt/dds/adapters.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
constexpr std::uint32_t kMaxBytes = 512;

// A sample is its bytes as they go on the wire (encapsulation header + body), unchecked.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

class RawPlantStateType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawPlantStateType() {
    setName(stt_msgs::msg::PlantStatePubSubType().getName());
    m_typeSize = kMaxBytes + 4;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& s = *static_cast<RawSample*>(data);
    if (s.bytes.size() > payload->max_size) return false;
    if (!s.bytes.empty()) std::memcpy(payload->data, s.bytes.data(), s.bytes.size());
    payload->length = static_cast<std::uint32_t>(s.bytes.size());
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& s = *static_cast<RawSample*>(data);
    s.bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return
        [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

// The wire bytes of a well-formed plant state (through the adapter, so an IDL rename only
// changes the type name above).
std::vector<std::uint8_t> Serialized(const stt::PlantState& s, std::int64_t seq) {
  stt_msgs::msg::PlantState m = stt::dds::ToMsg(s, stt::dds::Meta{0, seq, "stt-flood"});
  stt_msgs::msg::PlantStatePubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) return {};
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s DOMAIN PROFILE_XML SECONDS [PARTITION]\n", argv[0]);
    return 2;
  }
  const int domain = std::stoi(argv[1]);
  const double seconds = std::stod(argv[3]);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  const std::string writer_profile =
      stt::dds::QosProfileName(stt::dds::kPlantStateTopic, true, stt::dds::Endpoint::kWriter);
  stt::dds::LoadProfiles(argv[2], {writer_profile}, {});
  // The run's partition (launch.sh --partition): in another one the stack never sees the flood.
  if (argc == 5) {
    stt::dds::ParticipantSetup setup;
    setup.partition = argv[4];
    stt::dds::SetParticipantSetup(setup);
  }
  stt::dds::Participant participant("stt-flood", domain);
  auto* topic =
      participant.topic(stt::dds::kPlantStateTopic, [] { return new RawPlantStateType(); });
  auto* writer = participant.create_writer(topic, writer_profile);

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const stt::Vec zero = stt::Vec::Zero(2);
  // Well-formed samples the adapter must drop, for a 2-D (or 3-D) scenario.
  const std::vector<std::vector<std::uint8_t>> malformed = {
      Serialized({0.5, stt::Vec::Constant(2, kNaN), zero}, 1),
      Serialized({0.5, zero, stt::Vec::Constant(2, kInf)}, 1),
      Serialized({kNaN, zero, zero}, 1),
      Serialized({0.5, stt::Vec::Zero(1), stt::Vec::Zero(1)}, 1),
      Serialized({0.5, zero, zero}, -7),
      Serialized({0.5, stt::Vec(), stt::Vec()}, 1),
  };
  std::mt19937_64 rng(20261215);
  std::uint64_t written[3] = {0, 0, 0}, refused = 0;  // random, truncated, malformed
  RawSample sample;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(seconds));
  for (std::uint64_t i = 0; !g_stop && std::chrono::steady_clock::now() < end; ++i) {
    const int kind = static_cast<int>(i % 3);
    if (kind == 0) {  // random bytes, sometimes behind a valid CDR_LE encapsulation header
      sample.bytes.resize(rng() % kMaxBytes);
      for (auto& b : sample.bytes) b = static_cast<std::uint8_t>(rng());
      if (sample.bytes.size() >= 4 && rng() % 2 == 0) {
        sample.bytes[0] = 0;
        sample.bytes[1] = 1;
      }
    } else if (kind == 1) {  // a valid sample cut short
      sample.bytes = malformed[0];
      sample.bytes.resize(4 + rng() % (sample.bytes.size() - 4));
    } else {
      sample.bytes = malformed[rng() % malformed.size()];
    }
    if (writer->write(&sample)) {
      ++written[kind];
    } else {
      ++refused;
    }
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::uint64_t total = written[0] + written[1] + written[2];
  std::printf(
      "flood: %llu samples in %.1f s (%.0f/s): %llu random, %llu truncated, %llu malformed; %llu "
      "refused by DDS\n",
      static_cast<unsigned long long>(total), elapsed, static_cast<double>(total) / elapsed,
      static_cast<unsigned long long>(written[0]), static_cast<unsigned long long>(written[1]),
      static_cast<unsigned long long>(written[2]), static_cast<unsigned long long>(refused));
  return 0;
}
