#include "echo_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <system_error>

#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/HealthPubSubTypes.h"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/SimEventPubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::topic {
namespace {

namespace msg = stt_msgs::msg;

constexpr const char kRosPrefix[] = "rt/";

// Shortest text that reads back to the same double, with a ".0" on integral values and inf/nan
// spelled like Python's repr (what ros2 topic echo prints).
std::string Number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (r.ec != std::errc()) throw std::runtime_error("double does not format");
  std::string text(buffer, r.ptr);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string Quoted(const std::string& text) {
  const bool plain = !text.empty() &&
                     text.find_first_of(":#'\"{}[],&*!|>%@`\n") == std::string::npos &&
                     text.front() != ' ' && text.back() != ' ' && text.front() != '-';
  if (plain) return text;
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out + "'";
}

// The YAML block layout of ros2 topic echo: "key: value", nested messages indented by two,
// sequences as "- item" lines at the key's indentation, empty sequences as "[]".
class Yaml {
 public:
  void scalar(const std::string& key, const std::string& value) { line(key + ": " + value); }
  void number(const std::string& key, double value) { scalar(key, Number(value)); }
  template <class Int>
  void integer(const std::string& key, Int value) {
    scalar(key, std::to_string(value));
  }
  void boolean(const std::string& key, bool value) { scalar(key, value ? "true" : "false"); }
  void text(const std::string& key, const std::string& value) { scalar(key, Quoted(value)); }
  void begin(const std::string& key) {
    line(key + ":");
    indent_ += 2;
  }
  void end() { indent_ -= 2; }
  void numbers(const std::string& key, const std::vector<double>& values) {
    if (values.empty()) return scalar(key, "[]");
    line(key + ":");
    for (double v : values) line("- " + Number(v));
  }
  template <class T>
  void items(const std::string& key, const std::vector<T>& values,
             const std::function<void(Yaml&, const T&)>& each) {
    if (values.empty()) return scalar(key, "[]");
    line(key + ":");
    indent_ += 2;
    for (const T& v : values) {
      dash_ = true;
      each(*this, v);
      dash_ = false;
    }
    indent_ -= 2;
  }
  std::string str() const { return out_; }

 private:
  void line(const std::string& content) {
    std::string prefix(static_cast<std::size_t>(indent_), ' ');
    if (dash_) {
      prefix.replace(prefix.size() - 2, 2, "- ");
      dash_ = false;
    }
    out_ += prefix + content + "\n";
  }
  std::string out_;
  int indent_ = 0;
  bool dash_ = false;
};

// header, seq and source_id: the first three fields of every topic message.
template <class Message>
void Header(Yaml& y, const Message& m) {
  y.begin("header");
  y.begin("stamp");
  y.integer("sec", m.header().stamp().sec());
  y.integer("nanosec", m.header().stamp().nanosec());
  y.end();
  y.text("frame_id", m.header().frame_id());
  y.end();
  y.integer("seq", m.seq());
  y.text("source_id", m.source_id());
}

void Print(Yaml& y, const msg::PlantState& m) {
  Header(y, m);
  y.number("t", m.t());
  y.numbers("x", m.x());
  y.numbers("v", m.v());
}

void Print(Yaml& y, const msg::ObstacleMeasurements& m) {
  Header(y, m);
  y.number("t", m.t());
  y.items<msg::ObstacleMeasurement>("measurements", m.measurements(),
                                    [](Yaml& e, const msg::ObstacleMeasurement& z) {
                                      e.integer("id", z.id());
                                      e.number("t", z.t());
                                      e.numbers("position", z.position());
                                      e.number("radius", z.radius());
                                    });
}

void Print(Yaml& y, const msg::ObstacleEstimates& m) {
  Header(y, m);
  y.number("t", m.t());
  y.items<msg::ObstacleEstimate>("estimates", m.estimates(),
                                 [](Yaml& e, const msg::ObstacleEstimate& o) {
                                   e.integer("id", o.id());
                                   e.numbers("center", o.center());
                                   e.numbers("velocity", o.velocity());
                                   e.number("radius", o.radius());
                                   e.integer("members", o.members());
                                 });
  y.integer("merges", m.merges());
}

void Print(Yaml& y, const msg::Tube& m) {
  Header(y, m);
  y.number("t", m.t());
  y.numbers("center", m.center());
  y.numbers("center_rate", m.center_rate());
  y.number("radius", m.radius());
  y.number("radius_rate", m.radius_rate());
  y.integer("mode", static_cast<unsigned>(m.mode()));
  y.integer("nearest_obstacle", m.nearest_obstacle());
  y.number("nearest_distance", m.nearest_distance());
  y.boolean("reached", m.reached());
  y.integer("merges", m.merges());
  y.integer("acting_sets", m.acting_sets());
  y.integer("crowded", m.crowded());
  y.boolean("lambda_clamped", m.lambda_clamped());
}

void Print(Yaml& y, const msg::Command& m) {
  Header(y, m);
  y.number("t", m.t());
  y.numbers("tau", m.tau());
  y.number("e1", m.e1());
  y.numbers("v_r", m.v_r());
  y.numbers("e_v", m.e_v());
  y.numbers("rho_v", m.rho_v());
  y.numbers("eps_v", m.eps_v());
  y.integer("flags", m.flags());
}

void Print(Yaml& y, const msg::SimEvent& m) {
  Header(y, m);
  y.number("t", m.t());
  y.integer("kind", static_cast<unsigned>(m.kind()));
  y.integer("obstacle_id", m.obstacle_id());
  y.number("value", m.value());
  y.text("detail", m.detail());
}

void Print(Yaml& y, const msg::Health& m) {
  Header(y, m);
  y.text("node", m.node());
  y.integer("state", static_cast<unsigned>(m.state()));
  y.integer("processed", m.processed());
  y.integer("dropped", m.dropped());
  y.integer("stale", m.stale());
  y.integer("deadline_missed", m.deadline_missed());
  y.integer("flags", m.flags());
  y.number("input_age", m.input_age());
  y.text("detail", m.detail());
}

using Decoder = std::function<std::string(const std::vector<std::uint8_t>&)>;

template <class Msg, class PubSubType>
std::pair<std::string, Decoder> Entry() {
  PubSubType type;
  return {type.getName(), [](const std::vector<std::uint8_t>& bytes) {
            PubSubType t;
            eprosima::fastrtps::rtps::SerializedPayload_t payload(
                static_cast<std::uint32_t>(bytes.size()));
            std::copy(bytes.begin(), bytes.end(), payload.data);
            payload.length = static_cast<std::uint32_t>(bytes.size());
            Msg m;
            bool ok = false;
            try {
              ok = t.deserialize(&payload, &m);
            } catch (const std::exception&) {
              ok = false;
            }
            if (!ok) {
              throw std::runtime_error(std::to_string(bytes.size()) + " bytes do not decode as " +
                                       RosTypeName(t.getName()));
            }
            Yaml y;
            Print(y, m);
            return y.str();
          }};
}

const std::map<std::string, Decoder>& Decoders() {
  static const std::map<std::string, Decoder> decoders = {
      Entry<msg::PlantState, msg::PlantStatePubSubType>(),
      Entry<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType>(),
      Entry<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType>(),
      Entry<msg::Tube, msg::TubePubSubType>(),
      Entry<msg::Command, msg::CommandPubSubType>(),
      Entry<msg::SimEvent, msg::SimEventPubSubType>(),
      Entry<msg::Health, msg::HealthPubSubType>(),
  };
  return decoders;
}

}  // namespace

std::string RosTopicName(const std::string& dds_name) {
  if (dds_name.rfind(kRosPrefix, 0) == 0) return "/" + dds_name.substr(3);
  return dds_name;
}

std::string DdsTopicName(const std::string& user_name) {
  if (user_name.rfind(kRosPrefix, 0) == 0) return user_name;
  if (!user_name.empty() && user_name.front() == '/') return kRosPrefix + user_name.substr(1);
  return kRosPrefix + user_name;
}

std::string RosTypeName(const std::string& dds_type) {
  // <package>::msg::dds_::<Type>_ (ROS 2's DDS mangling, fastddsgen -typeros2).
  const std::string marker = "::msg::dds_::";
  const std::size_t at = dds_type.find(marker);
  if (at == std::string::npos || dds_type.back() != '_') return dds_type;
  const std::string type = dds_type.substr(at + marker.size());
  return dds_type.substr(0, at) + "/msg/" + type.substr(0, type.size() - 1);
}

std::optional<std::string> EchoYaml(const std::string& dds_type,
                                    const std::vector<std::uint8_t>& payload) {
  const auto it = Decoders().find(dds_type);
  if (it == Decoders().end()) return std::nullopt;
  return it->second(payload);
}

std::vector<std::string> KnownTypes() {
  std::vector<std::string> names;
  for (const auto& [name, decoder] : Decoders()) names.push_back(name);
  return names;
}

std::optional<RateStats> ComputeRate(const std::vector<double>& arrivals_s, std::size_t window) {
  const std::size_t n = std::min(arrivals_s.size(), std::max<std::size_t>(window, 2));
  if (n < 2) return std::nullopt;
  const std::size_t first = arrivals_s.size() - n;
  double sum = 0.0;
  double min = INFINITY;
  double max = 0.0;
  for (std::size_t i = first + 1; i < arrivals_s.size(); ++i) {
    const double dt = arrivals_s[i] - arrivals_s[i - 1];
    sum += dt;
    min = std::min(min, dt);
    max = std::max(max, dt);
  }
  const double intervals = static_cast<double>(n - 1);
  const double mean = sum / intervals;
  double squares = 0.0;
  for (std::size_t i = first + 1; i < arrivals_s.size(); ++i) {
    const double d = arrivals_s[i] - arrivals_s[i - 1] - mean;
    squares += d * d;
  }
  RateStats stats;
  stats.average_rate = mean > 0.0 ? 1.0 / mean : INFINITY;
  stats.min_interval = min;
  stats.max_interval = max;
  stats.std_dev = std::sqrt(squares / intervals);
  stats.window = n;
  return stats;
}

std::string FormatRate(const RateStats& s) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu",
                s.average_rate, s.min_interval, s.max_interval, s.std_dev, s.window);
  return buffer;
}

}  // namespace stt::topic
