// A Fast DDS type that carries any topic's serialized payload as it came off the wire: the
// 4-byte encapsulation header and the CDR body, which is what rosbag2 stores as `data`. No
// per-type code: registered under the discovered writer's type name, so the recorder and the
// replayer handle a type they were not built with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace stt::bag {

// One sample: the serialized payload, encapsulation header included.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

// Key-less. serialize/deserialize copy the bytes; the encapsulation kind follows byte 1 of the
// header (0x00 big endian, 0x01 little endian), as RTPS defines it.
class RawPayloadType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawPayloadType(const std::string& type_name);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;
};

}  // namespace stt::bag
