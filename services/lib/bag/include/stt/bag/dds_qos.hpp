// QoS of discovered endpoints in rosbag2's terms and back: the recorder stores each writer's
// offered QoS; the replayer offers the recorded QoS again.
#pragma once

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "stt/bag/bag.hpp"

namespace stt::bag {

Qos QosOfWriter(const eprosima::fastrtps::rtps::WriterProxyData& writer);
Qos QosOfReader(const eprosima::fastrtps::rtps::ReaderProxyData& reader);

// A reader that matches a writer offering `q` (its reliability and durability), keeping every
// sample (KEEP_ALL, no resource limit): the recorder takes them as they come.
eprosima::fastdds::dds::DataReaderQos RecordingReaderQos(const Qos& q);
// A writer offering `q` again: reliability, durability, deadline, lifespan, liveliness; history
// KEEP_LAST depth when recorded, else KEEP_LAST `default_depth` (a remote writer's history is not
// discoverable; rosbag2 stores "unknown").
eprosima::fastdds::dds::DataWriterQos ReplayWriterQos(const Qos& q, int default_depth);

}  // namespace stt::bag
