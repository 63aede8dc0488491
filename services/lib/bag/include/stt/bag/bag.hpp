// ROS 2 bags in the rosbag2 `sqlite3` layout, written and read without ROS 2: a folder with
// metadata.yaml (rosbag2 bag-file information, version 8) and <folder>_0.db3 with the tables
// schema (version 4), metadata, topics (offered_qos_profiles as rosbag2's YAML text),
// messages(id, topic_id, timestamp, data) and message_definitions (encoding ros2idl: every IDL
// file of the type and of its includes, each after a line of 80 '=' and a line "IDL: <name>").
// `data` is the serialized payload with its 4-byte encapsulation header, as rosbag2 stores it.
// Timestamps are ns since the Unix epoch (the recorder's receive time, as rosbag2's).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
#include "stt/exit_codes.hpp"

struct sqlite3_stmt;

namespace stt::bag {

// The exit code of the bag tools (stt-bag, stt-replay) when the bag cannot be read.
inline constexpr int kExitBadBag = Code(ToolExit::kBadBag);

// A bag that cannot be read or written: the message names the file and what is wrong.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One offered QoS profile with rmw's enum values (rosbag2 stores them as numbers):
// reliability 1 reliable, 2 best effort; durability 1 transient local, 2 volatile;
// history 1 keep last, 2 keep all, 3 unknown (a remote writer's history is not discoverable);
// liveliness 1 automatic, 3 manual by topic. Durations in ns, kInfiniteNs = infinite.
struct Qos {
  static constexpr std::int64_t kInfiniteNs = INT64_MAX;
  int history = 3;
  int depth = 0;
  int reliability = 1;
  int durability = 2;
  std::int64_t deadline_ns = kInfiniteNs;
  std::int64_t lifespan_ns = kInfiniteNs;
  int liveliness = 1;
  std::int64_t liveliness_lease_ns = kInfiniteNs;
};

// rosbag2's offered_qos_profiles text (a YAML list, one entry per writer) and its parser
// (throws BagError on malformed text).
std::string QosProfilesYaml(const std::vector<Qos>& profiles);
std::vector<Qos> ParseQosProfilesYaml(const std::string& text);

// DDS <-> ROS 2 names: rt/stt/plant_state <-> /stt/plant_state,
// stt_msgs::msg::dds_::PlantState_ <-> stt_msgs/msg/PlantState. A name outside the ROS 2
// conventions is kept as it is (DdsTopicName of a name without a leading '/' too).
std::string RosTopicName(const std::string& dds_topic);
std::string DdsTopicName(const std::string& ros_topic);
std::string RosTypeName(const std::string& dds_type);
std::string DdsTypeName(const std::string& ros_type);

// A type's stored definition: encoding "ros2idl" with the IDL text, or "unknown" and "" when no
// IDL file defines the type.
struct Definition {
  std::string encoding = "unknown";
  std::string text;
};
// Looks `ros_type` (pkg/msg/Name) up in `dirs`: <dir>/<Name>.idl, <dir>/msg/<Name>.idl,
// <dir>/<pkg>/msg/<Name>.idl, then any .idl in those folders that defines `struct Name`; its
// #include "..." files are appended (resolved beside the file, then in each dir), each once.
Definition FindDefinition(const std::string& ros_type, const std::vector<std::string>& dirs);

struct TopicInfo {
  std::int64_t id = 0;
  std::string name;  // ROS 2 style, /stt/plant_state
  std::string type;  // ROS 2 style, stt_msgs/msg/PlantState
  std::string serialization_format = "cdr";
  std::string offered_qos_profiles;  // rosbag2's YAML text
  std::string type_description_hash;
  std::uint64_t message_count = 0;
  std::int64_t first_ns = 0, last_ns = 0;  // of its messages (0 when none)
  // What stt-record saw missing (stt/bag/seq_gaps.hpp, kept in metadata.yaml's custom_data):
  // samples lost between two received ones of a writer, and samples its writers sent before the
  // first one the recorder received. nullopt: not known (another recorder's bag, no metadata).
  std::optional<std::uint64_t> lost, before_first;
};

// Writes one bag. Messages are buffered into a transaction committed every `batch_messages`
// messages or `batch_ms` of wall time (whichever first), with WAL journaling: a SIGKILL loses
// the open transaction only and the database still opens. metadata.yaml is rewritten (to a
// temporary file, then renamed) after every commit that is at least 1 s after the last one and
// by close(). Not thread-safe: one writer thread.
class BagWriter {
 public:
  // `dir` must not exist or be an empty folder; the database is <dir>/<basename(dir)>_0.db3.
  BagWriter(const std::string& dir, int batch_messages, double batch_ms);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Adds a topic (and its type's definition once per type); returns its id. Committed at once.
  std::int64_t add_topic(const std::string& name, const std::string& type,
                         const std::string& offered_qos_profiles, const Definition& definition);
  void write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data,
             std::size_t size);
  // The recorder's loss counts of a topic (TopicInfo::lost, before_first), written with the next
  // metadata.yaml.
  void set_losses(std::int64_t topic_id, std::uint64_t lost, std::uint64_t before_first);
  // Commits when the batch is full or old enough (call it when idle too).
  void maybe_commit();
  void commit();
  // Commits and writes the final metadata.yaml. Idempotent.
  void close();

  const std::vector<TopicInfo>& topics() const { return topics_; }
  std::uint64_t message_count() const { return count_; }
  std::uint64_t bytes_written() const { return bytes_; }
  const std::string& db_path() const { return db_path_; }

 private:
  void exec(const char* sql);
  void begin();
  void write_metadata();

  std::string dir_, db_name_, db_path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  int batch_messages_;
  double batch_ms_;
  bool in_transaction_ = false;
  int pending_ = 0;
  std::int64_t batch_start_ns_ = 0, last_metadata_ns_ = 0;
  std::vector<TopicInfo> topics_;
  std::vector<std::string> defined_types_;
  std::uint64_t count_ = 0, bytes_ = 0;
  std::int64_t first_ns_ = 0, last_ns_ = 0;
  bool closed_ = false;
};

// The rosbag2 bag-file information (metadata.yaml) text of a bag.
std::string MetadataYaml(const std::string& db_file_name, const std::vector<TopicInfo>& topics,
                         std::int64_t first_ns, std::int64_t last_ns, std::uint64_t count);

struct StoredDefinition {
  std::string topic_type, encoding, text, type_description_hash;
};

struct BagMessage {
  std::int64_t topic_id = 0;
  std::int64_t timestamp_ns = 0;
  std::vector<std::uint8_t> data;
};

// Reads one bag (a folder with metadata.yaml or *.db3, or a .db3 file). The constructor checks
// what it can before anything is replayed: the file exists and is an SQLite database, the
// rosbag2 tables and columns exist, and SQLite's integrity check passes (a truncated or
// corrupted file is refused); throws BagError with the path and the reason.
class BagReader {
 public:
  explicit BagReader(const std::string& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  // Topics with their counts and first/last timestamps from the messages table.
  const std::vector<TopicInfo>& topics() const { return topics_; }
  std::vector<StoredDefinition> definitions() const;
  const std::vector<std::string>& files() const { return files_; }
  std::uint64_t bytes_on_disk() const { return bytes_on_disk_; }
  std::uint64_t message_count() const;
  std::int64_t first_ns() const;
  std::int64_t last_ns() const;
  int schema_version() const { return schema_version_; }
  // Calls `f` for every message with start_ns <= timestamp < end_ns, ordered by timestamp (then
  // id); stops when `f` returns false. Throws BagError when a read fails midway.
  void for_each(std::int64_t start_ns, std::int64_t end_ns,
                const std::function<bool(const BagMessage&)>& f) const;

 private:
  void OpenAndCheck();  // the constructor's SQLite part; throws BagError
  std::string db_path_;
  sqlite3* db_ = nullptr;
  std::vector<TopicInfo> topics_;
  std::vector<std::string> files_;
  std::map<std::string, std::string> custom_data_;  // metadata.yaml's (empty without it)
  std::uint64_t bytes_on_disk_ = 0;
  int schema_version_ = 0;
};

}  // namespace stt::bag
