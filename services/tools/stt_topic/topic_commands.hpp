// stt-topic's library: the four commands (list, info, echo, hz) on a discovery participant, and
// their pure parts (the discovery bookkeeping, the list and raw echo texts, the hz window), which
// are unit-tested. The main holds the command line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stt/dds/service.hpp"
#include "stt/exit_codes.hpp"

namespace stt::topic {

// Exit code: nothing of the topic was discovered within --timeout.
inline constexpr int kExitUnknownTopic = Code(ToolExit::kRefused);  // no such topic
// The process's DDS-Security identity (DIR/stt-topic with --secure) and participant name.
inline constexpr const char* kTopicNode = "stt-topic";

struct TopicOptions : dds::ParticipantOptions {
  double timeout = 5.0;    // s to wait for the topic to be discovered
  double spin_time = 2.0;  // s of discovery before list prints
  bool show_types = false;
  std::string topic;
  bool once = false;
  bool raw = false;  // echo: the serialized payload in hex instead of the decoded fields
  int count = 0;     // echo -n: samples to print (0 = until Ctrl-C)
  std::size_t window = 10000;
  double duration = 0.0;  // hz: s to run (0 = until Ctrl-C)
};

// Every remote writer and reader of the domain, by topic, with the types they announced. Thread
// safe (updated from the discovery callbacks).
class TopicDirectory {
 public:
  struct Topic {
    std::set<std::string> types;
    std::set<std::string> writers;  // endpoint GUIDs
    std::set<std::string> readers;
  };

  // An endpoint discovered (types grow) or removed (the type stays known).
  void update(const std::string& topic, const std::string& type, const std::string& guid,
              bool removed, bool writer);
  std::map<std::string, Topic> topics() const;
  std::optional<Topic> find(const std::string& dds_name) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Topic> topics_;
};

// "stt_msgs/msg/PlantState, other::Type": the ROS names of the types, comma separated.
std::string TypesText(const std::set<std::string>& types);
// What `list` prints: one ROS 2 topic name a line (with -t its types in brackets); topics that are
// not ROS 2 topics or have no endpoint left are not listed.
std::string ListText(const std::map<std::string, TopicDirectory::Topic>& topics, bool show_types);
// `echo --raw`: the payload in lower-case hex.
std::string HexText(const std::vector<std::uint8_t>& bytes);
// `hz`: drops the oldest arrivals once more than 2 window + 2 are kept, leaving the last `window`.
void KeepRecentArrivals(std::vector<double>& arrivals_s, std::size_t window);

// The commands: exit codes 0, kExitUnknownTopic, kExitFault (echo: a sample did not decode).
// Throw DdsError when DDS refuses an entity.
int List(const TopicOptions& o);
int Info(const TopicOptions& o);
int Echo(const TopicOptions& o);
int Hz(const TopicOptions& o);

}  // namespace stt::topic
