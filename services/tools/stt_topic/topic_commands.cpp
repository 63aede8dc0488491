#include "topic_commands.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "echo_format.hpp"
#include "stt/bag/raw_type.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"

namespace stt::topic {

void TopicDirectory::update(const std::string& topic, const std::string& type,
                            const std::string& guid, bool removed, bool writer) {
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

std::map<std::string, TopicDirectory::Topic> TopicDirectory::topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return topics_;
}

std::optional<TopicDirectory::Topic> TopicDirectory::find(const std::string& dds_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = topics_.find(dds_name);
  if (it == topics_.end()) return std::nullopt;
  return it->second;
}

std::string TypesText(const std::set<std::string>& types) {
  std::string out;
  for (const std::string& t : types) out += (out.empty() ? "" : ", ") + RosTypeName(t);
  return out;
}

std::string ListText(const std::map<std::string, TopicDirectory::Topic>& topics, bool show_types) {
  std::string out;
  for (const auto& [name, topic] : topics) {
    if (name.rfind("rt/", 0) != 0) continue;  // not a ROS 2 topic (rq/, rr/, builtin)
    if (topic.writers.empty() && topic.readers.empty()) continue;
    out += RosTopicName(name);
    if (show_types) out += " [" + TypesText(topic.types) + "]";
    out += "\n";
  }
  return out;
}

std::string HexText(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (std::uint8_t byte : bytes) {
    hex += kHex[byte >> 4];
    hex += kHex[byte & 0xf];
  }
  return hex;
}

void KeepRecentArrivals(std::vector<double>& arrivals_s, std::size_t window) {
  if (arrivals_s.size() > 2 * window + 2) {
    arrivals_s.erase(arrivals_s.begin(), arrivals_s.end() - static_cast<std::ptrdiff_t>(window));
  }
}

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

std::string GuidText(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

// The participant listener that keeps the TopicDirectory of every remote writer and reader.
class Discovery final : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                              rtps::WriterDiscoveryInfo&& info) override {
    const bool removed = info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER;
    directory_.update(info.info.topicName().to_string(), info.info.typeName().to_string(),
                      GuidText(info.info.guid()), removed, true);
  }
  void on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                               rtps::ReaderDiscoveryInfo&& info) override {
    const bool removed = info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER;
    directory_.update(info.info.topicName().to_string(), info.info.typeName().to_string(),
                      GuidText(info.info.guid()), removed, false);
  }
  const TopicDirectory& directory() const { return directory_; }

 private:
  TopicDirectory directory_;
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

// The tool's participant (the shared one of the services: profile, partition, security) with the
// discovery listener.
class Session {
 public:
  explicit Session(const TopicOptions& o) : participant_(kTopicNode, o.domain, &discovery_) {}

  const TopicDirectory& discovery() const { return discovery_.directory(); }

  // Waits up to `timeout` s for a writer (or, with any_endpoint, any endpoint) of the topic.
  std::optional<TopicDirectory::Topic> wait_for(const std::string& dds_name, double timeout,
                                                bool any_endpoint) const {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout));
    for (;;) {
      const std::optional<TopicDirectory::Topic> t = discovery_.directory().find(dds_name);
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

int UnknownTopic(const TopicOptions& o) {
  std::cerr << "stt-topic: unknown topic '" << RosTopicName(DdsTopicName(o.topic))
            << "' (no publisher discovered in domain " << o.domain << " within " << o.timeout
            << " s)\n";
  return kExitUnknownTopic;
}

}  // namespace

int List(const TopicOptions& o) {
  Session session(o);
  SleepUntilStop(o.spin_time);
  std::cout << ListText(session.discovery().topics(), o.show_types);
  return 0;
}

int Info(const TopicOptions& o) {
  Session session(o);
  const std::string name = DdsTopicName(o.topic);
  if (!session.wait_for(name, o.timeout, true)) return UnknownTopic(o);
  SleepUntilStop(o.spin_time);  // the other endpoints of the topic
  const TopicDirectory::Topic t = *session.discovery().find(name);
  std::cout << "Type: " << TypesText(t.types) << "\n"
            << "Publisher count: " << t.writers.size() << "\n"
            << "Subscription count: " << t.readers.size() << "\n";
  return 0;
}

int Echo(const TopicOptions& o) {
  Session session(o);
  const std::string name = DdsTopicName(o.topic);
  const std::optional<TopicDirectory::Topic> t = session.wait_for(name, o.timeout, false);
  if (!t) return UnknownTopic(o);
  const std::string type = *t->types.begin();
  const int limit = o.once ? 1 : o.count;
  std::mutex mutex;
  int printed = 0;
  bool failed = false;
  const std::vector<std::string> known_types = KnownTypes();
  const bool known = std::find(known_types.begin(), known_types.end(), type) != known_types.end();
  if (!known && !o.raw) {
    std::cout << "# type " << RosTypeName(type)
              << " is not one stt-topic was built with: printing payload sizes\n";
  }
  RawListener listener([&](const stt::bag::RawSample& s, Clock::time_point) {
    std::lock_guard<std::mutex> lock(mutex);
    if (limit > 0 && printed >= limit) return;
    if (o.raw) {
      std::cout << HexText(s.bytes) << "\n---\n";
    } else if (!known) {
      std::cout << "<" << s.bytes.size() << " bytes of " << RosTypeName(type) << ">\n---\n";
    } else {
      try {
        std::cout << *EchoYaml(type, s.bytes) << "---\n";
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

int Hz(const TopicOptions& o) {
  Session session(o);
  const std::string name = DdsTopicName(o.topic);
  const std::optional<TopicDirectory::Topic> t = session.wait_for(name, o.timeout, false);
  if (!t) return UnknownTopic(o);
  std::mutex mutex;
  std::vector<double> arrivals;
  const Clock::time_point start = Clock::now();
  RawListener listener([&](const stt::bag::RawSample&, Clock::time_point at) {
    std::lock_guard<std::mutex> lock(mutex);
    arrivals.push_back(std::chrono::duration<double>(at - start).count());
    KeepRecentArrivals(arrivals, o.window);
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
    } else if (const auto stats = ComputeRate(arrivals, o.window)) {
      std::cout << FormatRate(*stats) << "\n";
    }
    std::cout.flush();
    reported = arrivals.size();
  }
  return 0;
}

}  // namespace stt::topic
