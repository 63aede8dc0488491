#include "stt/bag/bag.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace stt::bag {
namespace {

namespace fs = std::filesystem;

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// rosbag2's "infinite" duration in its YAML (rmw's RMW_DURATION_INFINITE split in sec/nsec).
constexpr std::int64_t kInfiniteSec = 9223372036;
constexpr std::int64_t kInfiniteNsec = 854775807;

void PutDuration(std::ostringstream& out, const char* key, std::int64_t ns) {
  const std::int64_t sec = ns == Qos::kInfiniteNs ? kInfiniteSec : ns / 1000000000;
  const std::int64_t nsec = ns == Qos::kInfiniteNs ? kInfiniteNsec : ns % 1000000000;
  out << "  " << key << ":\n    sec: " << sec << "\n    nsec: " << nsec << "\n";
}

// A duration of offered_qos_profiles in ns: one of the infinite forms (rmw's, or Fast DDS's
// 2147483647 s 4294967295 ns), else sec >= 0 and nsec in [0, 1e9), so that the sum fits int64
// (a bag's text is input: a negative or huge sec or nsec overflowed it, docs/FUZZING.md).
std::int64_t GetDuration(const YAML::Node& node, const char* key) {
  if (!node) return Qos::kInfiniteNs;
  const auto sec = node["sec"].as<std::int64_t>(kInfiniteSec);
  const auto nsec = node["nsec"].as<std::int64_t>(kInfiniteNsec);
  if (sec >= kInfiniteSec || (sec == 2147483647 && nsec == 4294967295)) return Qos::kInfiniteNs;
  if (sec < 0 || nsec < 0 || nsec >= 1000000000) {
    throw BagError("offered_qos_profiles: " + std::string(key) + " sec " + std::to_string(sec) +
                   ", nsec " + std::to_string(nsec) +
                   " is not a duration (sec >= 0, nsec in [0, 999999999], or infinite)");
  }
  return sec * 1000000000 + nsec;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// pkg/msg/Name of an IDL file: its first module, "msg", its first struct.
std::string ResourceNameOf(const std::string& text, const fs::path& path) {
  std::smatch m;
  std::string pkg, name;
  if (std::regex_search(text, m, std::regex(R"(\bmodule\s+(\w+))"))) pkg = m[1];
  if (std::regex_search(text, m, std::regex(R"(\bstruct\s+(\w+))"))) name = m[1];
  if (pkg.empty() || name.empty()) return path.stem().string();
  return pkg + "/msg/" + name;
}

bool DefinesStruct(const std::string& text, const std::string& name) {
  return std::regex_search(text, std::regex("\\bstruct\\s+" + name + "\\b"));
}

// The file without its preprocessor conditionals and macros (#ifndef/#define/#endif guards,
// #pragma): fastddsgen needs them, a ros2idl definition lists every file once, and the ros2idl
// parsers of other tools (e.g. Foxglove's) accept #include only. rosidl's own .idl have none.
std::string WithoutIncludeGuards(const std::string& text) {
  static const std::regex directive(
      R"(^\s*#\s*(ifndef|ifdef|if|elif|else|endif|define|undef|pragma)\b.*$)");
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    if (std::regex_match(line, directive)) continue;
    out += line;
    out += '\n';
  }
  return out;
}

struct Statement {
  Statement(sqlite3* db, const char* sql, const std::string& what) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) {
      throw BagError(what + ": " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* stmt = nullptr;
};

std::string ColumnText(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}

}  // namespace

std::string QosProfilesYaml(const std::vector<Qos>& profiles) {
  std::ostringstream out;
  for (const Qos& q : profiles) {
    out << "- history: " << q.history << "\n  depth: " << q.depth
        << "\n  reliability: " << q.reliability << "\n  durability: " << q.durability << "\n";
    PutDuration(out, "deadline", q.deadline_ns);
    PutDuration(out, "lifespan", q.lifespan_ns);
    out << "  liveliness: " << q.liveliness << "\n";
    PutDuration(out, "liveliness_lease_duration", q.liveliness_lease_ns);
    out << "  avoid_ros_namespace_conventions: false\n";
  }
  std::string s = out.str();
  if (!s.empty()) s.pop_back();  // rosbag2's text has no final newline
  return s;
}

std::vector<Qos> ParseQosProfilesYaml(const std::string& text) {
  std::vector<Qos> out;
  if (text.empty()) return out;
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsSequence()) throw BagError("offered_qos_profiles: not a YAML list");
    for (const YAML::Node& n : root) {
      Qos q;
      q.history = n["history"].as<int>(3);
      q.depth = n["depth"].as<int>(0);
      q.reliability = n["reliability"].as<int>(1);
      q.durability = n["durability"].as<int>(2);
      q.deadline_ns = GetDuration(n["deadline"], "deadline");
      q.lifespan_ns = GetDuration(n["lifespan"], "lifespan");
      q.liveliness = n["liveliness"].as<int>(1);
      q.liveliness_lease_ns =
          GetDuration(n["liveliness_lease_duration"], "liveliness_lease_duration");
      out.push_back(q);
    }
  } catch (const YAML::Exception& e) {
    throw BagError(std::string("offered_qos_profiles: ") + e.what());
  }
  return out;
}

std::string RosTopicName(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) == 0) return dds_topic.substr(2);
  return dds_topic;
}

std::string DdsTopicName(const std::string& ros_topic) {
  if (!ros_topic.empty() && ros_topic[0] == '/') return "rt" + ros_topic;
  return ros_topic;
}

std::string RosTypeName(const std::string& dds_type) {
  // pkg::msg::dds_::Name_ -> pkg/msg/Name
  static const std::regex re(R"(^(\w+)::(msg|srv|action)::dds_::(\w+)_$)");
  std::smatch m;
  if (std::regex_match(dds_type, m, re)) return m[1].str() + "/" + m[2].str() + "/" + m[3].str();
  return dds_type;
}

std::string DdsTypeName(const std::string& ros_type) {
  static const std::regex re(R"(^(\w+)/(msg|srv|action)/(\w+)$)");
  std::smatch m;
  if (std::regex_match(ros_type, m, re)) {
    return m[1].str() + "::" + m[2].str() + "::dds_::" + m[3].str() + "_";
  }
  return ros_type;
}

Definition FindDefinition(const std::string& ros_type, const std::vector<std::string>& dirs) {
  Definition def;
  static const std::regex re(R"(^(\w+)/msg/(\w+)$)");
  std::smatch m;
  if (!std::regex_match(ros_type, m, re)) return def;
  const std::string pkg = m[1], name = m[2];
  fs::path found;
  std::error_code ec;
  for (const std::string& d : dirs) {
    for (const fs::path& p : {fs::path(d) / (name + ".idl"), fs::path(d) / "msg" / (name + ".idl"),
                              fs::path(d) / pkg / "msg" / (name + ".idl")}) {
      if (found.empty() && fs::is_regular_file(p, ec)) found = p;
    }
  }
  for (const std::string& d : dirs) {
    for (const fs::path& folder : {fs::path(d), fs::path(d) / "msg"}) {
      if (!found.empty() || !fs::is_directory(folder, ec)) continue;
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(folder, ec)) {
        if (e.path().extension() == ".idl") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (const fs::path& p : files) {
        if (found.empty() && DefinesStruct(ReadFile(p), name)) found = p;
      }
    }
  }
  if (found.empty()) return def;

  // The file, then its includes (depth first, each file once).
  std::set<std::string> seen;
  std::vector<fs::path> todo{found};
  std::string text;
  static const std::regex include_re(R"(#include\s+\"([^\"]+)\")");
  while (!todo.empty()) {
    const fs::path p = todo.front();
    todo.erase(todo.begin());
    const std::string key = fs::weakly_canonical(p, ec).string();
    if (!seen.insert(key).second) continue;
    const std::string body = WithoutIncludeGuards(ReadFile(p));
    text += std::string(80, '=') + "\nIDL: " + (p == found ? ros_type : ResourceNameOf(body, p)) +
            "\n" + body;
    if (!body.empty() && body.back() != '\n') text += "\n";
    std::vector<fs::path> includes;
    for (auto it = std::sregex_iterator(body.begin(), body.end(), include_re);
         it != std::sregex_iterator(); ++it) {
      const std::string inc = (*it)[1];
      fs::path resolved;
      std::vector<fs::path> candidates{p.parent_path() / inc};
      for (const std::string& d : dirs) {
        candidates.push_back(fs::path(d) / inc);
        // A folder of packages beside the messages (e.g. idl/std/std_msgs/msg/Header.idl).
        for (const auto& sub : fs::directory_iterator(d, ec)) {
          if (sub.is_directory(ec)) candidates.push_back(sub.path() / inc);
        }
      }
      // idl/msg/<X>.idl includes "pkg/msg/X.idl" of a package folder above it.
      candidates.push_back(p.parent_path().parent_path().parent_path() / inc);
      // "stt_msgs/msg/X.idl" from a sibling in the same msg/ folder (the package folder need not
      // be named after the package: in this repository it is idl/).
      candidates.push_back(p.parent_path() / fs::path(inc).filename());
      for (const fs::path& c : candidates) {
        if (resolved.empty() && fs::is_regular_file(c, ec)) resolved = c;
      }
      if (!resolved.empty()) includes.push_back(resolved);
    }
    todo.insert(todo.begin(), includes.begin(), includes.end());
  }
  def.encoding = "ros2idl";
  def.text = text;
  return def;
}

// ---------------------------------------------------------------------------------- writer

BagWriter::BagWriter(const std::string& dir, int batch_messages, double batch_ms)
    : dir_(dir), batch_messages_(std::max(1, batch_messages)), batch_ms_(batch_ms) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec)) {
      throw BagError("output '" + dir + "' exists and is not an empty folder");
    }
  } else if (!fs::create_directories(dir, ec) || ec) {
    throw BagError("output '" + dir + "': could not create the folder (" + ec.message() + ")");
  }
  db_name_ = fs::path(dir).lexically_normal().filename().string();
  if (db_name_.empty()) db_name_ = fs::path(dir).lexically_normal().parent_path().filename();
  db_name_ += "_0.db3";
  db_path_ = (fs::path(dir) / db_name_).string();
  if (sqlite3_open(db_path_.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError("'" + db_path_ + "': " + why);
  }
  // WAL: a commit is durable in the -wal file and a crash leaves the database readable.
  // synchronous=NORMAL: a commit may be lost on power loss, never on a process crash.
  exec("PRAGMA journal_mode=WAL;");
  exec("PRAGMA synchronous=NORMAL;");
  exec(
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
      "metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
      "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,"
      "type_description_hash TEXT NOT NULL);"
      "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,"
      "encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,"
      "type_description_hash TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
      "timestamp INTEGER NOT NULL,data BLOB NOT NULL);"
      "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
      "INSERT INTO schema(schema_version,ros_distro) VALUES (4,'stt');");
  if (sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id,timestamp,data) VALUES (?,?,?)", -1,
                         &insert_, nullptr) != SQLITE_OK) {
    throw BagError("'" + db_path_ + "': " + sqlite3_errmsg(db_));
  }
  write_metadata();
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (...) {
    // A destructor does not throw; close() was the place to see the error.
  }
  sqlite3_finalize(insert_);
  sqlite3_close(db_);
}

void BagWriter::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    throw BagError("'" + db_path_ + "': " + why);
  }
}

void BagWriter::begin() {
  if (in_transaction_) return;
  exec("BEGIN;");
  in_transaction_ = true;
  pending_ = 0;
  batch_start_ns_ = NowNs();
}

std::int64_t BagWriter::add_topic(const std::string& name, const std::string& type,
                                  const std::string& offered_qos_profiles,
                                  const Definition& definition) {
  commit();
  TopicInfo t;
  t.id = static_cast<std::int64_t>(topics_.size()) + 1;
  t.name = name;
  t.type = type;
  t.offered_qos_profiles = offered_qos_profiles;
  {
    Statement s(db_,
                "INSERT INTO topics(id,name,type,serialization_format,offered_qos_profiles,"
                "type_description_hash) VALUES (?,?,?,?,?,?)",
                "'" + db_path_ + "'");
    sqlite3_bind_int64(s.stmt, 1, t.id);
    sqlite3_bind_text(s.stmt, 2, t.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 3, t.type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 4, t.serialization_format.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 5, t.offered_qos_profiles.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 6, "", -1, SQLITE_TRANSIENT);
    if (sqlite3_step(s.stmt) != SQLITE_DONE) {
      throw BagError("'" + db_path_ + "': topic " + name + ": " + sqlite3_errmsg(db_));
    }
  }
  if (std::find(defined_types_.begin(), defined_types_.end(), type) == defined_types_.end()) {
    Statement s(db_,
                "INSERT INTO message_definitions(topic_type,encoding,encoded_message_definition,"
                "type_description_hash) VALUES (?,?,?,?)",
                "'" + db_path_ + "'");
    sqlite3_bind_text(s.stmt, 1, type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 2, definition.encoding.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 3, definition.text.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s.stmt, 4, "", -1, SQLITE_TRANSIENT);
    if (sqlite3_step(s.stmt) != SQLITE_DONE) {
      throw BagError("'" + db_path_ + "': definition of " + type + ": " + sqlite3_errmsg(db_));
    }
    defined_types_.push_back(type);
  }
  topics_.push_back(t);
  write_metadata();
  return t.id;
}

void BagWriter::write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data,
                      std::size_t size) {
  if (topic_id < 1 || topic_id > static_cast<std::int64_t>(topics_.size())) {
    throw BagError("internal: write to unknown topic id " + std::to_string(topic_id));
  }
  begin();
  sqlite3_bind_int64(insert_, 1, topic_id);
  sqlite3_bind_int64(insert_, 2, timestamp_ns);
  sqlite3_bind_blob(insert_, 3, data, static_cast<int>(size), SQLITE_STATIC);
  const int rc = sqlite3_step(insert_);
  sqlite3_reset(insert_);
  sqlite3_clear_bindings(insert_);
  if (rc != SQLITE_DONE) throw BagError("'" + db_path_ + "': insert: " + sqlite3_errmsg(db_));
  TopicInfo& t = topics_[static_cast<std::size_t>(topic_id - 1)];
  if (t.message_count == 0) t.first_ns = timestamp_ns;
  t.last_ns = timestamp_ns;
  ++t.message_count;
  if (count_ == 0 || timestamp_ns < first_ns_) first_ns_ = timestamp_ns;
  last_ns_ = std::max(last_ns_, timestamp_ns);
  ++count_;
  bytes_ += size;
  ++pending_;
  maybe_commit();
}

void BagWriter::set_losses(std::int64_t topic_id, std::uint64_t lost, std::uint64_t before_first) {
  if (topic_id < 1 || topic_id > static_cast<std::int64_t>(topics_.size())) {
    throw BagError("internal: losses of unknown topic id " + std::to_string(topic_id));
  }
  TopicInfo& t = topics_[static_cast<std::size_t>(topic_id - 1)];
  t.lost = lost;
  t.before_first = before_first;
}

void BagWriter::maybe_commit() {
  if (!in_transaction_) return;
  if (pending_ >= batch_messages_ ||
      static_cast<double>(NowNs() - batch_start_ns_) >= batch_ms_ * 1e6) {
    commit();
  }
}

void BagWriter::commit() {
  if (!in_transaction_) return;
  exec("COMMIT;");
  in_transaction_ = false;
  pending_ = 0;
  if (NowNs() - last_metadata_ns_ >= 1000000000) write_metadata();
}

void BagWriter::close() {
  if (closed_) return;
  closed_ = true;
  commit();
  exec("PRAGMA wal_checkpoint(TRUNCATE);");
  write_metadata();
}

void BagWriter::write_metadata() {
  last_metadata_ns_ = NowNs();
  const std::string yaml = MetadataYaml(db_name_, topics_, first_ns_, last_ns_, count_);
  const fs::path tmp = fs::path(dir_) / "metadata.yaml.tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << yaml;
    if (!out) throw BagError("'" + tmp.string() + "': could not write");
  }
  std::error_code ec;
  fs::rename(tmp, fs::path(dir_) / "metadata.yaml", ec);
  if (ec) throw BagError("'" + dir_ + "/metadata.yaml': " + ec.message());
}

namespace {
// custom_data keys (+ the topic's ROS name).
const std::string kFirstMessageKey = "stt.first_message_ns:";
const std::string kLostKey = "stt.lost_messages:";
const std::string kBeforeFirstKey = "stt.messages_before_first:";

// A count kept in custom_data; nullopt when absent or not a non-negative integer.
std::optional<std::uint64_t> CustomCount(const std::map<std::string, std::string>& custom,
                                         const std::string& key) {
  const auto it = custom.find(key);
  if (it == custom.end() || it->second.empty() || it->second.size() > 19 ||
      it->second.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return std::stoull(it->second);
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string MetadataYaml(const std::string& db_file_name, const std::vector<TopicInfo>& topics,
                         std::int64_t first_ns, std::int64_t last_ns, std::uint64_t count) {
  const std::int64_t duration = count == 0 ? 0 : last_ns - first_ns;
  std::ostringstream y;
  y << "rosbag2_bagfile_information:\n"
    << "  version: 8\n"
    << "  storage_identifier: sqlite3\n"
    << "  duration:\n    nanoseconds: " << duration << "\n"
    << "  starting_time:\n    nanoseconds_since_epoch: " << first_ns << "\n"
    << "  message_count: " << count << "\n"
    << "  topics_with_message_count:\n";
  for (const TopicInfo& t : topics) {
    y << "    - topic_metadata:\n"
      << "        name: " << t.name << "\n"
      << "        type: " << t.type << "\n"
      << "        serialization_format: " << t.serialization_format << "\n"
      << "        offered_qos_profiles: " << Quoted(t.offered_qos_profiles) << "\n"
      << "        type_description_hash: \"\"\n"
      << "      message_count: " << t.message_count << "\n";
  }
  if (topics.empty()) y << "    []\n";
  y << "  compression_format: \"\"\n"
    << "  compression_mode: \"\"\n"
    << "  relative_file_paths:\n    - " << db_file_name << "\n"
    << "  files:\n"
    << "    - path: " << db_file_name << "\n"
    << "      starting_time:\n        nanoseconds_since_epoch: " << first_ns << "\n"
    << "      duration:\n        nanoseconds: " << duration << "\n"
    << "      message_count: " << count << "\n";
  // Not in rosbag2's fields: the first message of each topic (ns since the epoch) and the
  // recorder's loss counts, kept in the free-form custom_data map (string values).
  y << "  custom_data:\n";
  bool any = false;
  for (const TopicInfo& t : topics) {
    if (t.message_count != 0) {
      y << "    " << Quoted(kFirstMessageKey + t.name) << ": " << Quoted(std::to_string(t.first_ns))
        << "\n";
      any = true;
    }
    if (t.lost) {
      y << "    " << Quoted(kLostKey + t.name) << ": " << Quoted(std::to_string(*t.lost)) << "\n";
      any = true;
    }
    if (t.before_first) {
      y << "    " << Quoted(kBeforeFirstKey + t.name) << ": "
        << Quoted(std::to_string(*t.before_first)) << "\n";
      any = true;
    }
  }
  if (!any) y << "    {}\n";
  y << "  ros_distro: stt\n";
  return y.str();
}

// ---------------------------------------------------------------------------------- reader

BagReader::BagReader(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw BagError("bag '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) {
    const fs::path meta = fs::path(path) / "metadata.yaml";
    if (fs::is_regular_file(meta, ec)) {
      try {
        const YAML::Node root = YAML::LoadFile(meta.string());
        const YAML::Node info = root["rosbag2_bagfile_information"];
        if (!info) throw BagError("no rosbag2_bagfile_information");
        const std::string storage = info["storage_identifier"].as<std::string>("");
        if (storage != "sqlite3") {
          throw BagError("storage_identifier is '" + storage + "', only sqlite3 is supported");
        }
        for (const YAML::Node& f : info["relative_file_paths"]) {
          files_.push_back((fs::path(path) / f.as<std::string>()).string());
        }
        if (const YAML::Node custom = info["custom_data"]; custom && custom.IsMap()) {
          for (const auto& kv : custom) {
            custom_data_[kv.first.as<std::string>()] = kv.second.as<std::string>("");
          }
        }
      } catch (const YAML::Exception& e) {
        throw BagError("bag '" + path + "': metadata.yaml: " + e.what());
      } catch (const BagError& e) {
        throw BagError("bag '" + path + "': metadata.yaml: " + e.what());
      }
    } else {
      for (const auto& e : fs::directory_iterator(path, ec)) {
        if (e.path().extension() == ".db3") files_.push_back(e.path().string());
      }
      std::sort(files_.begin(), files_.end());
    }
    if (files_.empty()) throw BagError("bag '" + path + "': no .db3 file");
    if (files_.size() > 1) {
      throw BagError("bag '" + path + "': " + std::to_string(files_.size()) +
                     " database files (split bags are not supported)");
    }
  } else {
    files_.push_back(path);
  }
  db_path_ = files_.front();
  if (!fs::is_regular_file(db_path_, ec)) throw BagError("bag file '" + db_path_ + "' is missing");
  for (const std::string& f : files_) bytes_on_disk_ += fs::file_size(f, ec);
  // Header check first: SQLite would otherwise report a non-database only at the first query.
  {
    std::ifstream in(db_path_, std::ios::binary);
    char magic[16] = {};
    in.read(magic, 16);
    if (!in || std::string(magic, 15) != "SQLite format 3") {
      throw BagError("bag file '" + db_path_ + "' is not an SQLite database");
    }
  }
  // A refused bag must not leak its connection (the destructor does not run when the constructor
  // throws; docs/FUZZING.md, finding 6): every throw below closes it first.
  try {
    OpenAndCheck();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void BagReader::OpenAndCheck() {
  // Read-write open (not immutable) so that a WAL left by a killed recorder is replayed.
  if (sqlite3_open_v2(db_path_.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK &&
      (sqlite3_close(db_),
       sqlite3_open_v2(db_path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    throw BagError("bag file '" + db_path_ + "': " + why);
  }
  sqlite3_busy_timeout(db_, 2000);
  const std::string where = "bag file '" + db_path_ + "'";
  {
    const std::string damaged = where + " is damaged (truncated or corrupted)";
    Statement s(db_, "PRAGMA quick_check;", damaged);
    const int rc = sqlite3_step(s.stmt);
    if (rc != SQLITE_ROW) throw BagError(damaged + ": " + sqlite3_errmsg(db_));
    const std::string result = ColumnText(s.stmt, 0);
    if (result != "ok") {
      throw BagError(damaged + ": " + result);
    }
  }
  try {
    Statement v(db_, "SELECT schema_version FROM schema", where + ": not a rosbag2 database");
    if (sqlite3_step(v.stmt) == SQLITE_ROW) schema_version_ = sqlite3_column_int(v.stmt, 0);
  } catch (const BagError&) {
    schema_version_ = 0;  // rosbag2 before schema 3 had no schema table
  }
  Statement probe(db_, "SELECT id, topic_id, timestamp, data FROM messages LIMIT 0",
                  where + " has no rosbag2 messages table (wrong schema)");
  {
    // rosbag2 declares both columns INTEGER NOT NULL, but SQLite stores any type there. A text or
    // blob timestamp sorts above every integer, so MIN/MAX and the replay's time window disagree
    // with the value read back as int64 (found by fuzz_bag: a topic's first > last timestamp).
    Statement bad(db_,
                  "SELECT COUNT(*), MIN(id) FROM messages"
                  " WHERE typeof(timestamp) != 'integer' OR typeof(topic_id) != 'integer'",
                  where + ": reading messages");
    if (sqlite3_step(bad.stmt) != SQLITE_ROW) {
      throw BagError(where + ": reading messages: " + sqlite3_errmsg(db_));
    }
    const std::int64_t n_bad = sqlite3_column_int64(bad.stmt, 0);
    if (n_bad != 0) {
      Statement first(db_,
                      "SELECT id, typeof(topic_id), typeof(timestamp), quote(timestamp)"
                      " FROM messages WHERE id = ?",
                      where + ": reading messages");
      sqlite3_bind_int64(first.stmt, 1, sqlite3_column_int64(bad.stmt, 1));
      std::string example;
      if (sqlite3_step(first.stmt) == SQLITE_ROW) {
        example = " (the first, message id " + std::to_string(sqlite3_column_int64(first.stmt, 0)) +
                  ": topic_id of type " + ColumnText(first.stmt, 1) + ", timestamp " +
                  ColumnText(first.stmt, 3) + " of type " + ColumnText(first.stmt, 2) + ")";
      }
      throw BagError(where + " is damaged: " + std::to_string(n_bad) +
                     " message(s) with a topic_id or timestamp that is not an integer; rosbag2 "
                     "stores both as INTEGER (timestamp in ns since the epoch)" +
                     example);
    }
  }
  Statement s(
      db_,
      "SELECT t.id, t.name, t.type, t.serialization_format, t.offered_qos_profiles,"
      " COUNT(m.topic_id), MIN(m.timestamp), MAX(m.timestamp)"
      " FROM topics t LEFT JOIN messages m ON m.topic_id = t.id GROUP BY t.id ORDER BY t.id",
      where + " has no rosbag2 topics table (wrong schema)");
  int rc;
  while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
    TopicInfo t;
    t.id = sqlite3_column_int64(s.stmt, 0);
    t.name = ColumnText(s.stmt, 1);
    t.type = ColumnText(s.stmt, 2);
    t.serialization_format = ColumnText(s.stmt, 3);
    t.offered_qos_profiles = ColumnText(s.stmt, 4);
    t.message_count = static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 5));
    t.first_ns = sqlite3_column_int64(s.stmt, 6);
    t.last_ns = sqlite3_column_int64(s.stmt, 7);
    topics_.push_back(t);
  }
  if (rc != SQLITE_DONE) throw BagError(where + ": reading topics: " + sqlite3_errmsg(db_));
  for (TopicInfo& t : topics_) {
    t.lost = CustomCount(custom_data_, kLostKey + t.name);
    t.before_first = CustomCount(custom_data_, kBeforeFirstKey + t.name);
  }
  for (const TopicInfo& t : topics_) {
    try {
      ParseQosProfilesYaml(t.offered_qos_profiles);
    } catch (const BagError& e) {
      throw BagError(where + ": topic " + t.name + ": " + e.what());
    }
  }
}

BagReader::~BagReader() { sqlite3_close(db_); }

std::vector<StoredDefinition> BagReader::definitions() const {
  std::vector<StoredDefinition> out;
  Statement s(db_,
              "SELECT topic_type, encoding, encoded_message_definition, type_description_hash"
              " FROM message_definitions ORDER BY id",
              "bag file '" + db_path_ + "': no message_definitions table");
  while (sqlite3_step(s.stmt) == SQLITE_ROW) {
    out.push_back({ColumnText(s.stmt, 0), ColumnText(s.stmt, 1), ColumnText(s.stmt, 2),
                   ColumnText(s.stmt, 3)});
  }
  return out;
}

std::uint64_t BagReader::message_count() const {
  std::uint64_t n = 0;
  for (const TopicInfo& t : topics_) n += t.message_count;
  return n;
}

std::int64_t BagReader::first_ns() const {
  std::int64_t v = 0;
  bool any = false;
  for (const TopicInfo& t : topics_) {
    if (t.message_count == 0) continue;
    v = any ? std::min(v, t.first_ns) : t.first_ns;
    any = true;
  }
  return v;
}

std::int64_t BagReader::last_ns() const {
  std::int64_t v = 0;
  for (const TopicInfo& t : topics_) {
    if (t.message_count != 0) v = std::max(v, t.last_ns);
  }
  return v;
}

void BagReader::for_each(std::int64_t start_ns, std::int64_t end_ns,
                         const std::function<bool(const BagMessage&)>& f) const {
  const std::string where = "bag file '" + db_path_ + "'";
  Statement s(db_,
              "SELECT topic_id, timestamp, data FROM messages WHERE timestamp >= ? AND "
              "timestamp < ? ORDER BY timestamp, id",
              where);
  sqlite3_bind_int64(s.stmt, 1, start_ns);
  sqlite3_bind_int64(s.stmt, 2, end_ns);
  BagMessage m;
  int rc;
  std::int64_t previous_ns = std::numeric_limits<std::int64_t>::min();
  while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
    m.topic_id = sqlite3_column_int64(s.stmt, 0);
    m.timestamp_ns = sqlite3_column_int64(s.stmt, 1);
    // SQLite walks the timestamp index for this query; in a damaged file the index misses rows
    // and the order breaks (found by fuzz_bag). The replayer must not publish out of order.
    if (m.timestamp_ns < previous_ns) {
      throw BagError(where + ": a message at " + std::to_string(m.timestamp_ns) +
                     " ns follows one at " + std::to_string(previous_ns) +
                     " ns: the messages are out of timestamp order (a damaged file? sqlite3's "
                     "PRAGMA integrity_check names the damage)");
    }
    previous_ns = m.timestamp_ns;
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.stmt, 2));
    const int n = sqlite3_column_bytes(s.stmt, 2);
    m.data.assign(p, p + n);
    if (!f(m)) return;
  }
  if (rc != SQLITE_DONE) throw BagError(where + ": reading messages: " + sqlite3_errmsg(db_));
}

}  // namespace stt::bag
