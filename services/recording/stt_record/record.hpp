// stt-record's library: records topics of a running stack into a ROS 2 bag (rosbag2 sqlite3
// layout), generically. A DomainParticipantListener sees every writer (and reader) announced in the
// domain with its topic name, type name and QoS; for each topic that passes the filters the
// recorder registers a raw-payload type under the discovered type name and creates a reader
// matching the writer's reliability and durability (KEEP_ALL). No per-type code: a topic added
// later is recorded without a rebuild, its definition looked up by type name in the IDL folders.
// The DDS listener only copies the payload into a queue; one writer thread owns SQLite and
// commits a batch every --batch messages or --batch-ms. Timestamps: receive time (system clock,
// ns since the epoch, as rosbag2), or --source-timestamp.
// SIGINT/SIGTERM stop it: the queue is drained, the last batch committed, metadata.yaml written.
// The main holds the command line; the topic filter and the listener-to-writer queue are unit
// tested, the DDS side is Record().
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <ctime>
#include <deque>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "stt/bag/bag.hpp"
#include "stt/dds/service.hpp"

namespace stt::record {

// The process's DDS-Security identity (DIR/stt-record with --secure) and participant name.
inline constexpr const char* kRecordNode = "stt-record";

struct RecordOptions : dds::ParticipantOptions {
  std::string out;
  std::vector<std::string> topics;   // exact names (ROS or DDS style); empty: all rt/ topics
  std::vector<std::string> exclude;  // regexes on the ROS name
  std::string regex;                 // include regex on the ROS name
  int batch = 1000;
  double batch_ms = 100.0;
  std::vector<std::string> definitions;
  bool source_timestamp = false;
  double duration = 0.0;  // s, 0 = until a signal
  std::string ready_file;
  bool quiet = false;
  int receive_queue = 8192;  // messages (ParticipantSetup::receive_queue_messages; 0: profile's)
};

// Decides which topics are recorded (ROS names): ROS 2 topics (rt/) only; none that matches an
// --exclude regex; with --topics or --regex, only those named or matching. Throws
// std::regex_error for an invalid regex.
class TopicFilter {
 public:
  explicit TopicFilter(const RecordOptions& o);
  bool operator()(const std::string& dds_topic) const;

 private:
  std::set<std::string> exact_;
  std::vector<std::regex> exclude_;
  std::regex include_;
  bool has_include_ = false;
};

// One item for the writer thread.
struct Item {
  std::size_t topic = 0;  // recorder topic index
  std::int64_t stamp_ns = 0;
  std::vector<std::uint8_t> bytes;
};

// The queue from the DDS listener threads to the writer thread: the listener holds the lock only
// to append (it never waits for SQLite).
class ItemQueue {
 public:
  void push(Item&& item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(item));
      max_depth_ = std::max(max_depth_, items_.size());
    }
    cv_.notify_one();
  }
  // Waits up to `wait` for items and takes them all.
  std::deque<Item> take(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, wait, [this] { return !items_.empty(); });
    std::deque<Item> out;
    out.swap(items_);
    return out;
  }
  std::size_t max_depth() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return max_depth_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> items_;
  std::size_t max_depth_ = 0;
};

// "rosbag2_<date>-<time>" of `now` (local time), as `ros2 bag record` names its folder.
std::string DefaultBagName(std::time_t now);

// Records into `bag` until a stop request, --duration or a storage error, then closes it and
// prints the summary; the exit code (kExitOk, kExitFault).
int Record(const RecordOptions& options, bag::BagWriter& bag);

}  // namespace stt::record
