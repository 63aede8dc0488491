// Text forms of stt-topic: ROS 2 names of DDS topics and types, YAML-like echo of the stt_msgs
// types (the layout `ros2 topic echo` prints), and the rate statistics of `hz`. No DDS entity
// here: pure functions of bytes and times, so they are tested without a running stack.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stt::topic {

// "rt/stt/plant_state" -> "/stt/plant_state"; names without the "rt/" prefix of ROS 2 topics are
// returned unchanged (they are not ROS 2 topics).
std::string RosTopicName(const std::string& dds_name);
// "/stt/plant_state", "stt/plant_state" or "rt/stt/plant_state" -> "rt/stt/plant_state".
std::string DdsTopicName(const std::string& user_name);
// "stt_msgs::msg::dds_::PlantState_" -> "stt_msgs/msg/PlantState"; other names unchanged.
std::string RosTypeName(const std::string& dds_type);

// The YAML text of one serialized sample (CDR payload with its 4-byte encapsulation header) of
// a known type, or nullopt when `dds_type` is not one of the stt_msgs types this tool was built
// with. Throws std::runtime_error when the bytes do not decode as that type.
std::optional<std::string> EchoYaml(const std::string& dds_type,
                                    const std::vector<std::uint8_t>& payload);
// The DDS type names EchoYaml decodes.
std::vector<std::string> KnownTypes();

// Statistics of the intervals between the last `window` arrivals, as `ros2 topic hz` prints them.
struct RateStats {
  double average_rate = 0.0;  // Hz, 1 / mean interval
  double min_interval = 0.0;  // s
  double max_interval = 0.0;  // s
  double std_dev = 0.0;       // s, population standard deviation of the intervals
  std::size_t window = 0;     // 1, arrivals the statistics cover (intervals + 1)
};
// nullopt with fewer than two arrivals. `arrivals_s`: arrival times in s, non-decreasing.
std::optional<RateStats> ComputeRate(const std::vector<double>& arrivals_s, std::size_t window);
// "average rate: 99.998\n\tmin: 0.010s max: 0.010s std dev: 0.00010s window: 101".
std::string FormatRate(const RateStats& stats);

}  // namespace stt::topic
