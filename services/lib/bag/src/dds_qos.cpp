#include "stt/bag/dds_qos.hpp"

namespace stt::bag {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

std::int64_t ToNs(const Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return Qos::kInfiniteNs;
  return static_cast<std::int64_t>(d.seconds) * 1000000000 + d.nanosec;
}

Duration_t FromNs(std::int64_t ns) {
  if (ns == Qos::kInfiniteNs) return eprosima::fastrtps::c_TimeInfinite;
  return Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                    static_cast<std::uint32_t>(ns % 1000000000));
}

template <class RemoteQos>
Qos FromRemote(const RemoteQos& remote) {
  Qos q;
  q.reliability = remote.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS ? 1 : 2;
  q.durability = remote.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS ? 2 : 1;
  q.deadline_ns = ToNs(remote.m_deadline.period);
  q.lifespan_ns = ToNs(remote.m_lifespan.duration);
  q.liveliness = remote.m_liveliness.kind == fdds::AUTOMATIC_LIVELINESS_QOS ? 1 : 3;
  q.liveliness_lease_ns = ToNs(remote.m_liveliness.lease_duration);
  return q;
}

}  // namespace

Qos QosOfWriter(const eprosima::fastrtps::rtps::WriterProxyData& writer) {
  return FromRemote(writer.m_qos);
}

Qos QosOfReader(const eprosima::fastrtps::rtps::ReaderProxyData& reader) {
  return FromRemote(reader.m_qos);
}

fdds::DataReaderQos RecordingReaderQos(const Qos& q) {
  fdds::DataReaderQos qos;
  qos.reliability().kind =
      q.reliability == 1 ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      q.durability == 1 ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_samples = 0;  // 0 = unlimited
  qos.resource_limits().max_instances = 0;
  qos.resource_limits().max_samples_per_instance = 0;
  return qos;
}

fdds::DataWriterQos ReplayWriterQos(const Qos& q, int default_depth) {
  fdds::DataWriterQos qos;
  qos.reliability().kind =
      q.reliability == 1 ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = Duration_t(1, 0);
  qos.durability().kind =
      q.durability == 1 ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = q.history == 1 && q.depth > 0 ? q.depth : default_depth;
  qos.deadline().period = FromNs(q.deadline_ns);
  qos.lifespan().duration = FromNs(q.lifespan_ns);
  qos.liveliness().kind =
      q.liveliness == 3 ? fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS : fdds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = FromNs(q.liveliness_lease_ns);
  // The bag holds the lease, not the writer's announcement period (Fast DDS's default, 3 s, is
  // refused for any lease up to 3 s): announce three times per lease, as the stack's profiles do.
  if (q.liveliness_lease_ns != Qos::kInfiniteNs && q.liveliness_lease_ns > 0) {
    qos.liveliness().announcement_period = FromNs(q.liveliness_lease_ns / 3);
  }
  return qos;
}

}  // namespace stt::bag
