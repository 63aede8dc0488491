#include "record.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "stt/bag/dds_qos.hpp"
#include "stt/bag/raw_type.hpp"
#include "stt/bag/seq_gaps.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/topics.hpp"

namespace stt::record {

TopicFilter::TopicFilter(const RecordOptions& o) {
  for (const std::string& t : o.topics) exact_.insert(bag::RosTopicName(bag::DdsTopicName(t)));
  for (const std::string& e : o.exclude) exclude_.emplace_back(e);
  if (!o.regex.empty()) include_ = std::regex(o.regex);
  has_include_ = !o.regex.empty();
}

bool TopicFilter::operator()(const std::string& dds_topic) const {
  if (dds_topic.rfind("rt/", 0) != 0) return false;  // ROS 2 topics only
  const std::string name = bag::RosTopicName(dds_topic);
  for (const std::regex& r : exclude_) {
    if (std::regex_match(name, r)) return false;
  }
  if (!exact_.empty() || has_include_) {
    return exact_.count(name) > 0 || (has_include_ && std::regex_match(name, include_));
  }
  return true;
}

std::string DefaultBagName(std::time_t now) {
  char buf[64];
  std::strftime(buf, sizeof buf, "rosbag2_%Y_%m_%d-%H_%M_%S", std::localtime(&now));
  return buf;
}

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using bag::Qos;
using Clock = std::chrono::steady_clock;
using dds::kExitFault;
using dds::kExitOk;

std::int64_t WallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct TopicState {
  std::string dds_name, ros_name, dds_type;
  std::vector<Qos> writers;  // offered QoS of every writer seen (guarded by Recorder::mutex_)
  std::set<std::string> writer_guids;
  Qos reader_qos;
  fdds::DataReader* reader = nullptr;
};

class Recorder;

// Per-topic data listener: copies each valid sample into the queue and counts the gaps in each
// writer's sequence numbers (the losses the recorder can see, of any type).
class SampleListener final : public fdds::DataReaderListener {
 public:
  SampleListener(std::size_t index, ItemQueue& queue, bool source_timestamp)
      : index_(index), queue_(queue), source_timestamp_(source_timestamp) {}
  void on_data_available(fdds::DataReader* reader) override {
    stt::bag::RawSample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::int64_t stamp =
          source_timestamp_ ? static_cast<std::int64_t>(info.source_timestamp.to_ns()) : WallNs();
      {
        std::lock_guard<std::mutex> lock(gaps_mutex_);
        gaps_.add(info.sample_identity.writer_guid(),
                  info.sample_identity.sequence_number().to64long());
      }
      queue_.push(Item{index_, stamp, std::move(sample.bytes)});
      sample.bytes = {};
    }
  }
  stt::bag::SeqGapCounts gaps() const {
    std::lock_guard<std::mutex> lock(gaps_mutex_);
    return gaps_.counts();
  }

 private:
  std::size_t index_;
  ItemQueue& queue_;
  bool source_timestamp_;
  mutable std::mutex gaps_mutex_;  // the DDS threads that deliver this reader's samples
  stt::bag::SeqGapCounter<rtps::GUID_t> gaps_;
};

class Recorder final : public fdds::DomainParticipantListener {
 public:
  Recorder(const RecordOptions& o, stt::bag::BagWriter& bag) : o_(o), filter_(o), bag_(bag) {}

  // Discovery callbacks (Fast DDS threads): note what was seen; entities are created by the
  // main thread (creating them inside a discovery callback can deadlock).
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    const std::string topic = info.info.topicName().to_string();
    if (!filter_(topic)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back({topic, info.info.typeName().to_string(), stt::bag::QosOfWriter(info.info),
                        true, GuidText(info.info.guid())});
  }
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    const std::string topic = info.info.topicName().to_string();
    if (!filter_(topic)) return;
    // A reader tells the topic and type before its writer exists: subscribing then means the
    // writer's first sample is not missed (volatile writers do not resend).
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(
        {topic, info.info.typeName().to_string(), stt::bag::QosOfReader(info.info), false, ""});
  }

  int run() {
    try {
      participant_ = std::make_unique<stt::dds::Participant>(kRecordNode, o_.domain, this);
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-record: " << e.what() << "\n";
      return kExitFault;
    }
    std::thread writer([this] { write_loop(); });
    std::cout << "READY stt-record " << bag_.db_path() << std::endl;
    if (!o_.ready_file.empty())
      std::ofstream(o_.ready_file) << "stt-record pid " << ::getpid() << "\n";
    const bool tty = !o_.quiet && ::isatty(STDERR_FILENO);
    const auto start = Clock::now();
    auto next_progress = start;
    while (!stt::dds::StopRequested() && !writer_failed_) {
      if (o_.duration > 0 && stt::dds::Seconds(Clock::now() - start) >= o_.duration) break;
      create_pending();
      if (tty && Clock::now() >= next_progress) {
        progress(start);
        next_progress += std::chrono::milliseconds(500);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (tty) std::fprintf(stderr, "\n");
    // Readers first (no callback runs after this), then the writer thread drains the queue.
    participant_->get()->set_listener(nullptr);
    for (auto& t : topics_) {
      if (t->reader != nullptr) t->reader->set_listener(nullptr);
    }
    participant_.reset();
    stop_writer_ = true;
    writer.join();
    const int code = writer_failed_ ? kExitFault : kExitOk;
    try {
      bag_.close();
    } catch (const stt::bag::BagError& e) {
      std::cerr << "stt-record: " << e.what() << "\n";
      return kExitFault;
    }
    if (!writer_error_.empty()) std::cerr << "stt-record: " << writer_error_ << "\n";
    std::uint64_t lost = 0;
    for (const stt::bag::TopicInfo& t : bag_.topics()) {
      lost += t.lost.value_or(0);
      if (t.lost.value_or(0) > 0 || t.before_first.value_or(0) > 0) {
        std::cout << "stt-record: " << t.name << ": " << t.message_count << " recorded, "
                  << t.lost.value_or(0) << " lost (gaps in the writers' sequence numbers), "
                  << t.before_first.value_or(0) << " sent before the first one received\n";
      }
    }
    std::cout << "stt-record: " << bag_.message_count() << " messages on " << bag_.topics().size()
              << " topics, " << bag_.bytes_written() << " bytes of payload, " << lost
              << " lost, max queue " << queue_.max_depth() << " -> " << bag_.db_path() << std::endl;
    return code;
  }

 private:
  struct Seen {
    std::string topic, type;
    Qos qos;
    bool writer;
    std::string guid;
  };

  static std::string GuidText(const rtps::GUID_t& g) {
    std::ostringstream s;
    s << g;
    return s.str();
  }

  void create_pending() {
    std::vector<Seen> seen;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen.swap(pending_);
    }
    for (const Seen& s : seen) {
      auto it = index_.find(s.topic);
      if (it == index_.end()) {
        if (!subscribe(s)) continue;
        it = index_.find(s.topic);
      }
      TopicState& t = *topics_[it->second];
      if (t.dds_type != s.type) {
        std::cerr << "stt-record: " << s.topic << ": endpoint of type " << s.type
                  << " ignored (recording type " << t.dds_type << ")\n";
        continue;
      }
      if (s.writer) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (t.writer_guids.insert(s.guid).second) t.writers.push_back(s.qos);
      }
    }
  }

  bool subscribe(const Seen& s) {
    fdds::Topic* topic = nullptr;
    try {
      topic = participant_->topic(s.topic, [&s] { return new stt::bag::RawPayloadType(s.type); });
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-record: " << e.what() << "\n";
      return false;
    }
    auto state = std::make_unique<TopicState>();
    state->dds_name = s.topic;
    state->ros_name = stt::bag::RosTopicName(s.topic);
    state->dds_type = s.type;
    state->reader_qos = s.qos;
    if (!s.writer)
      state->reader_qos.durability = 2;  // a reader's durability says nothing of the writer's
    const std::size_t index = topics_.size();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      listeners_.push_back(std::make_unique<SampleListener>(index, queue_, o_.source_timestamp));
      topics_.push_back(std::move(state));
      index_[s.topic] = index;
    }
    TopicState& t = *topics_[index];
    try {
      t.reader =
          participant_->create_reader(topic, stt::bag::RecordingReaderQos(t.reader_qos),
                                      listeners_.back().get(), fdds::StatusMask::data_available());
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-record: " << e.what() << "\n";
      return false;
    }
    if (!o_.quiet) {
      std::cerr << "stt-record: subscribed to " << t.ros_name << " ["
                << stt::bag::RosTypeName(s.type) << "] ("
                << (t.reader_qos.reliability == 1 ? "reliable" : "best effort") << ", "
                << (t.reader_qos.durability == 1 ? "transient local" : "volatile") << ")\n";
    }
    return true;
  }

  // Writer thread: the only user of the database.
  void write_loop() {
    std::map<std::size_t, std::int64_t> bag_ids;
    try {
      for (;;) {
        const bool last = stop_writer_.load();
        std::deque<Item> items = queue_.take(std::chrono::milliseconds(20));
        for (Item& item : items) {
          auto it = bag_ids.find(item.topic);
          if (it == bag_ids.end()) it = bag_ids.emplace(item.topic, add_topic(item.topic)).first;
          bag_.write(it->second, item.stamp_ns, item.bytes.data(), item.bytes.size());
        }
        update_losses(bag_ids);
        bag_.maybe_commit();
        messages_ = bag_.message_count();
        bytes_ = bag_.bytes_written();
        if (last && items.empty()) break;
      }
    } catch (const stt::bag::BagError& e) {
      writer_error_ = e.what();
      writer_failed_ = true;
    }
  }

  // The listeners' gap counts into the bag's metadata (of the topics in the bag).
  void update_losses(const std::map<std::size_t, std::int64_t>& bag_ids) {
    for (const auto& [index, id] : bag_ids) {
      const SampleListener* listener = nullptr;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        listener = listeners_[index].get();
      }
      const stt::bag::SeqGapCounts gaps = listener->gaps();
      bag_.set_losses(id, gaps.lost, gaps.before_first);
    }
  }

  // The bag's topic row: the QoS of the writers seen so far (the reader's when none yet).
  std::int64_t add_topic(std::size_t index) {
    std::string dds_name, dds_type;
    std::vector<Qos> qos;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const TopicState& t = *topics_[index];
      dds_name = t.dds_name;
      dds_type = t.dds_type;
      qos = t.writers.empty() ? std::vector<Qos>{t.reader_qos} : t.writers;
    }
    const std::string type = stt::bag::RosTypeName(dds_type);
    return bag_.add_topic(stt::bag::RosTopicName(dds_name), type, stt::bag::QosProfilesYaml(qos),
                          stt::bag::FindDefinition(type, o_.definitions));
  }

  void progress(Clock::time_point start) {
    std::fprintf(stderr, "\rstt-record: %.1f s, %llu messages, %.2f MB, %zu topics   ",
                 stt::dds::Seconds(Clock::now() - start),
                 static_cast<unsigned long long>(messages_.load()),
                 static_cast<double>(bytes_.load()) / 1e6, index_.size());
  }

  const RecordOptions& o_;
  TopicFilter filter_;
  stt::bag::BagWriter& bag_;
  ItemQueue queue_;
  std::mutex mutex_;  // pending_, topics_ (vector and QoS lists), index_
  std::vector<Seen> pending_;
  std::vector<std::unique_ptr<TopicState>> topics_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::unique_ptr<SampleListener>> listeners_;  // by topic index (vector: mutex_)
  std::unique_ptr<stt::dds::Participant> participant_;
  std::atomic<bool> stop_writer_{false}, writer_failed_{false};
  std::atomic<std::uint64_t> messages_{0}, bytes_{0};
  std::string writer_error_;
};

}  // namespace

int Record(const RecordOptions& options, bag::BagWriter& bag) {
  Recorder recorder(options, bag);
  return recorder.run();
}

}  // namespace stt::record
