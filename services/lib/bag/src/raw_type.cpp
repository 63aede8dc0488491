#include "stt/bag/raw_type.hpp"

#include <cstring>

namespace stt::bag {

namespace rtps = eprosima::fastrtps::rtps;

RawPayloadType::RawPayloadType(const std::string& type_name) {
  setName(type_name.c_str());
  // Initial payload size of the writer's pool; larger samples grow it (dynamic pool).
  m_typeSize = 4096;
  m_isGetKeyDefined = false;
}

bool RawPayloadType::serialize(void* data, rtps::SerializedPayload_t* payload) {
  const auto* sample = static_cast<const RawSample*>(data);
  const std::size_t n = sample->bytes.size();
  if (n < 4 || n > payload->max_size) return false;
  std::memcpy(payload->data, sample->bytes.data(), n);
  payload->length = static_cast<std::uint32_t>(n);
  payload->encapsulation = sample->bytes[1] == 0x00 ? CDR_BE : CDR_LE;
  return true;
}

bool RawPayloadType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto* sample = static_cast<RawSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPayloadType::getSerializedSizeProvider(void* data) {
  const auto* sample = static_cast<const RawSample*>(data);
  return [sample] { return static_cast<std::uint32_t>(sample->bytes.size()); };
}

void* RawPayloadType::createData() { return new RawSample(); }

void RawPayloadType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPayloadType::getKey(void*, rtps::InstanceHandle_t*, bool) { return false; }

}  // namespace stt::bag
