// stt-topic: look at the topics of a live stack, shaped like `ros2 topic` (Fast DDS 2.9 ships no
// such command line):
//   stt-topic list [-t]                 ROS 2 topic names (/stt/...), -t with their types
//   stt-topic info TOPIC                type, publisher and subscription counts
//   stt-topic echo TOPIC [--once|-n N]  samples as YAML, "---" after each (--raw: payload in hex)
//   stt-topic hz TOPIC [--window N]     average rate, min, max, std dev of the intervals
// Topics and types are learnt from discovery (the participant listener's on_publisher_discovery
// and on_subscriber_discovery), so any topic of the domain shows, including types this tool was
// not built with. echo and hz read with a type-agnostic reader under the discovered type name
// (the serialized payload as it came); echo decodes the stt_msgs types with the generated code
// and, for any other type, says so and prints the payload size.
//
// Exit codes: 0 done; 1 unknown topic (nothing discovered within --timeout); 2 bad option or DDS
// profile; 4 DDS error.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "echo_format.hpp"
#include "stt/bag/raw_type.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/exit_codes.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

constexpr int kExitUnknownTopic = stt::Code(stt::ToolExit::kRefused);
// The process's DDS-Security identity (DIR/stt-topic with --secure) and participant name.
constexpr const char* kNode = "stt-topic";

std::string GuidText(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

// Every remote writer and reader of the domain, by GUID, with its topic and type.
class Discovery final : public fdds::DomainParticipantListener {
 public:
  struct Topic {
    std::set<std::string> types;
    std::set<std::string> writers;
    std::set<std::string> readers;
  };

  void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                              rtps::WriterDiscoveryInfo&& info) override {
    const bool removed = info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER;
    update(info.info.topicName().to_string(), info.info.typeName().to_string(),
           GuidText(info.info.guid()), removed, true);
  }
  void on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                               rtps::ReaderDiscoveryInfo&& info) override {
    const bool removed = info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER;
    update(info.info.topicName().to_string(), info.info.typeName().to_string(),
           GuidText(info.info.guid()), removed, false);
  }

  std::map<std::string, Topic> topics() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return topics_;
  }
  std::optional<Topic> find(const std::string& dds_name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = topics_.find(dds_name);
    if (it == topics_.end()) return std::nullopt;
    return it->second;
  }

 private:
  void update(const std::string& topic, const std::string& type, const std::string& guid,
              bool removed, bool writer) {
    std::lock_guard<std::mutex> lock(mutex_);
    Topic& t = topics_[topic];
    std::set<std::string>& endpoints = writer ? t.writers : t.readers;
    if (removed) {
      endpoints.erase(guid);
    } else {
      endpoints.insert(guid);
      t.types.insert(type);
    }
  }

  mutable std::mutex mutex_;
  std::map<std::string, Topic> topics_;
};

// Hands every sample (bytes and arrival time) to `on_sample` on the DDS listener thread.
class RawListener final : public fdds::DataReaderListener {
 public:
  using OnSample = std::function<void(const stt::bag::RawSample&, Clock::time_point)>;
  explicit RawListener(OnSample on_sample) : on_sample_(std::move(on_sample)) {}
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(sample_, Clock::now());
    }
  }

 private:
  OnSample on_sample_;
  stt::bag::RawSample sample_;
};

struct Options : stt::dds::ParticipantOptions {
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

// The tool's participant (the shared one of the services: profile, partition, security) with the
// discovery listener.
class Session {
 public:
  explicit Session(const Options& o) : participant_(kNode, o.domain, &discovery_) {}

  const Discovery& discovery() const { return discovery_; }

  // Waits up to `timeout` s for a writer (or, with any_endpoint, any endpoint) of the topic.
  std::optional<Discovery::Topic> wait_for(const std::string& dds_name, double timeout,
                                           bool any_endpoint) const {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout));
    for (;;) {
      const std::optional<Discovery::Topic> t = discovery_.find(dds_name);
      if (t && (!t->writers.empty() || (any_endpoint && !t->readers.empty()))) return t;
      if (Clock::now() >= deadline || stt::dds::StopRequested()) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  // The reader of subscribe() with its listener, detached when this goes out of scope: declared
  // after the listener, it is destroyed first, so the participant (which outlives both) never
  // calls a destroyed listener.
  class Subscription {
   public:
    explicit Subscription(fdds::DataReader* reader) : reader_(reader) {}
    ~Subscription() { reader_->set_listener(nullptr); }
    Subscription(const Subscription&) = delete;
    Subscription& operator=(const Subscription&) = delete;

   private:
    fdds::DataReader* reader_;
  };

  // A best-effort, volatile reader: it matches every writer (reliable or not) and never slows a
  // reliable writer down with acknowledgements.
  [[nodiscard]] std::unique_ptr<Subscription> subscribe(const std::string& dds_name,
                                                        const std::string& type_name,
                                                        RawListener* listener) {
    fdds::Topic* topic = participant_.topic(
        dds_name, [&type_name] { return new stt::bag::RawPayloadType(type_name); });
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1000;
    return std::make_unique<Subscription>(participant_.create_reader(topic, qos, listener));
  }

 private:
  Discovery discovery_;  // outlives the participant (declared first)
  stt::dds::Participant participant_;
};

void SleepUntilStop(double seconds) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
  while (Clock::now() < end && !stt::dds::StopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::string TypesText(const std::set<std::string>& types) {
  std::string out;
  for (const std::string& t : types) out += (out.empty() ? "" : ", ") + stt::topic::RosTypeName(t);
  return out;
}

int UnknownTopic(const Options& o) {
  std::cerr << "stt-topic: unknown topic '"
            << stt::topic::RosTopicName(stt::topic::DdsTopicName(o.topic))
            << "' (no publisher discovered in domain " << o.domain << " within " << o.timeout
            << " s)\n";
  return kExitUnknownTopic;
}

int List(const Options& o) {
  Session session(o);
  SleepUntilStop(o.spin_time);
  for (const auto& [name, topic] : session.discovery().topics()) {
    if (name.rfind("rt/", 0) != 0) continue;  // not a ROS 2 topic (rq/, rr/, builtin)
    if (topic.writers.empty() && topic.readers.empty()) continue;
    std::cout << stt::topic::RosTopicName(name);
    if (o.show_types) std::cout << " [" << TypesText(topic.types) << "]";
    std::cout << "\n";
  }
  return 0;
}

int Info(const Options& o) {
  Session session(o);
  const std::string name = stt::topic::DdsTopicName(o.topic);
  if (!session.wait_for(name, o.timeout, true)) return UnknownTopic(o);
  SleepUntilStop(o.spin_time);  // the other endpoints of the topic
  const Discovery::Topic t = *session.discovery().find(name);
  std::cout << "Type: " << TypesText(t.types) << "\n"
            << "Publisher count: " << t.writers.size() << "\n"
            << "Subscription count: " << t.readers.size() << "\n";
  return 0;
}

int Echo(const Options& o) {
  Session session(o);
  const std::string name = stt::topic::DdsTopicName(o.topic);
  const std::optional<Discovery::Topic> t = session.wait_for(name, o.timeout, false);
  if (!t) return UnknownTopic(o);
  const std::string type = *t->types.begin();
  const int limit = o.once ? 1 : o.count;
  std::mutex mutex;
  int printed = 0;
  bool failed = false;
  const std::vector<std::string> known_types = stt::topic::KnownTypes();
  const bool known = std::find(known_types.begin(), known_types.end(), type) != known_types.end();
  if (!known && !o.raw) {
    std::cout << "# type " << stt::topic::RosTypeName(type)
              << " is not one stt-topic was built with: printing payload sizes\n";
  }
  RawListener listener([&](const stt::bag::RawSample& s, Clock::time_point) {
    std::lock_guard<std::mutex> lock(mutex);
    if (limit > 0 && printed >= limit) return;
    if (o.raw) {
      static constexpr char kHex[] = "0123456789abcdef";
      std::string hex;
      hex.reserve(2 * s.bytes.size());
      for (std::uint8_t byte : s.bytes) {
        hex += kHex[byte >> 4];
        hex += kHex[byte & 0xf];
      }
      std::cout << hex << "\n---\n";
    } else if (!known) {
      std::cout << "<" << s.bytes.size() << " bytes of " << stt::topic::RosTypeName(type)
                << ">\n---\n";
    } else {
      try {
        std::cout << *stt::topic::EchoYaml(type, s.bytes) << "---\n";
      } catch (const std::exception& e) {
        std::cerr << "stt-topic: " << e.what() << "\n";
        failed = true;
      }
    }
    std::cout.flush();
    ++printed;
  });
  const auto subscription = session.subscribe(name, type, &listener);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (limit > 0 && printed >= limit) break;
    }
    if (stt::dds::StopRequested()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return failed ? stt::dds::kExitFault : 0;
}

int Hz(const Options& o) {
  Session session(o);
  const std::string name = stt::topic::DdsTopicName(o.topic);
  const std::optional<Discovery::Topic> t = session.wait_for(name, o.timeout, false);
  if (!t) return UnknownTopic(o);
  std::mutex mutex;
  std::vector<double> arrivals;
  const Clock::time_point start = Clock::now();
  RawListener listener([&](const stt::bag::RawSample&, Clock::time_point at) {
    std::lock_guard<std::mutex> lock(mutex);
    arrivals.push_back(std::chrono::duration<double>(at - start).count());
    if (arrivals.size() > 2 * o.window + 2) {
      arrivals.erase(arrivals.begin(), arrivals.end() - static_cast<std::ptrdiff_t>(o.window));
    }
  });
  const auto subscription = session.subscribe(name, *t->types.begin(), &listener);
  std::size_t reported = 0;
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(o.duration));
  while (!stt::dds::StopRequested() && (o.duration <= 0.0 || Clock::now() < end)) {
    SleepUntilStop(std::min(1.0, o.duration > 0.0 ? o.duration : 1.0));
    std::lock_guard<std::mutex> lock(mutex);
    if (arrivals.size() == reported) {
      std::cout << "no new messages\n";
    } else if (const auto stats = stt::topic::ComputeRate(arrivals, o.window)) {
      std::cout << stt::topic::FormatRate(*stats) << "\n";
    }
    std::cout.flush();
    reported = arrivals.size();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stt-topic: list, inspect, echo and time the topics of a running stack"};
  app.require_subcommand(1);
  app.fallthrough();  // --profile, --domain, --timeout also after the subcommand, as ros2 takes
                      // them
  Options o;
  stt::dds::AddParticipantOptions(app, o, stt::dds::PartitionChoice::kOneOrEvery);
  app.add_option("--timeout", o.timeout, "s to wait for the topic to be discovered")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  CLI::App* list = app.add_subcommand("list", "print the ROS 2 names of the discovered topics");
  list->add_flag("-t,--show-types", o.show_types, "also print each topic's type");
  list->add_option("--spin-time", o.spin_time, "s of discovery before printing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::App* info = app.add_subcommand("info", "print a topic's type and endpoint counts");
  info->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  info->add_option("--spin-time", o.spin_time,
                   "s of discovery after the topic's first endpoint, before printing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::App* echo = app.add_subcommand("echo", "print a topic's samples");
  echo->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  echo->add_flag("--once", o.once, "print one sample and exit");
  echo->add_flag("--raw", o.raw,
                 "print each serialized payload (CDR with its encapsulation header) in hex");
  echo->add_option("-n,--count", o.count, "print N samples and exit")->check(CLI::PositiveNumber);
  CLI::App* hz = app.add_subcommand("hz", "print a topic's publishing rate");
  hz->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  hz->add_option("--window", o.window, "arrivals the statistics cover")
      ->check(CLI::Range(2, 100000000))
      ->capture_default_str();
  hz->add_option("--duration", o.duration, "s to run (default: until Ctrl-C)")
      ->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : stt::dds::kExitConfig;
  }
  try {
    stt::dds::PrepareParticipant(o, kNode, {}, {});
  } catch (const std::exception& e) {
    std::cerr << "stt-topic: " << stt::dds::RejectionMessage(e) << "\n";
    return stt::dds::kExitConfig;
  }
  stt::dds::InstallStopHandlers();
  try {
    if (*list) return List(o);
    if (*info) return Info(o);
    if (*echo) return Echo(o);
    if (*hz) return Hz(o);
  } catch (const std::exception& e) {
    std::cerr << "stt-topic: " << e.what() << "\n";
    return stt::dds::kExitFault;
  }
  return stt::dds::kExitConfig;
}
