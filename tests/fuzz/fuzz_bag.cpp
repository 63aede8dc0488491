// Fuzz target: the bag reader (stt::bag, what stt-replay and stt-bag parse). An input that begins
// with SQLite's header is a bag's .db3 file: it is written to a scratch file and opened with
// BagReader, then its topics, definitions and every message are read and every topic's
// offered_qos_profiles is parsed and turned into the replay writer's QoS. Any other input is an
// offered_qos_profiles text (rosbag2's YAML) given to ParseQosProfilesYaml. Either must throw
// stt::bag::BagError or yield sane values: durations >= 0 or infinite, per-topic counts that add
// up, first <= last timestamp. Any other exception, a crash or UB is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "stt/bag/bag.hpp"
#include "stt/bag/dds_qos.hpp"

namespace {

[[noreturn]] void Finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_bag: finding: %s\n", what.c_str());
  std::abort();
}

void Expect(bool condition, const std::string& what) {
  if (!condition) Finding(what);
}

bool DurationOk(std::int64_t ns) { return ns >= 0; }  // kInfiniteNs is INT64_MAX

void CheckQos(const std::vector<stt::bag::Qos>& profiles) {
  for (const stt::bag::Qos& q : profiles) {
    Expect(DurationOk(q.deadline_ns), "accepted a negative deadline");
    Expect(DurationOk(q.lifespan_ns), "accepted a negative lifespan");
    Expect(DurationOk(q.liveliness_lease_ns), "accepted a negative liveliness lease");
    (void)stt::bag::ReplayWriterQos(q, 100);  // the replayer's use of it
  }
}

void FuzzQosText(const std::string& text) {
  std::vector<stt::bag::Qos> profiles;
  try {
    profiles = stt::bag::ParseQosProfilesYaml(text);
  } catch (const stt::bag::BagError&) {
    return;
  } catch (const std::exception& e) {
    Finding(std::string("ParseQosProfilesYaml threw something other than BagError: ") + e.what());
  }
  CheckQos(profiles);
}

// One scratch file per process (libFuzzer runs one input at a time), with SQLite's side files.
const std::string& ScratchPath() {
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("stt_fuzz_bag_" + std::to_string(::getpid()) + ".db3"))
                                      .string();
  return path;
}

void RemoveScratch() {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    std::remove((ScratchPath() + suffix).c_str());
  }
}

void FuzzDatabase(const std::uint8_t* data, std::size_t size) {
  RemoveScratch();
  {
    std::ofstream out(ScratchPath(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) Finding("could not write the scratch file " + ScratchPath());
  }
  try {
    const stt::bag::BagReader bag(ScratchPath());
    std::uint64_t counted = 0;
    for (const stt::bag::TopicInfo& t : bag.topics()) {
      counted += t.message_count;
      if (t.message_count > 0) Expect(t.first_ns <= t.last_ns, "a topic's first > last timestamp");
      CheckQos(stt::bag::ParseQosProfilesYaml(t.offered_qos_profiles));
    }
    Expect(counted == bag.message_count(), "message_count is not the topics' total");
    if (bag.message_count() > 0) Expect(bag.first_ns() <= bag.last_ns(), "first > last timestamp");
    (void)bag.definitions();
    std::int64_t previous = std::numeric_limits<std::int64_t>::min();
    bag.for_each(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(),
                 [&](const stt::bag::BagMessage& m) {
                   Expect(m.timestamp_ns >= previous, "messages out of timestamp order");
                   previous = m.timestamp_ns;
                   return true;
                 });
  } catch (const stt::bag::BagError&) {
    // refused with the bag's error (path and reason): the expected outcome for most inputs
  } catch (const std::exception& e) {
    Finding(std::string("the bag reader threw something other than BagError: ") + e.what());
  }
  RemoveScratch();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr char kSqliteMagic[] = "SQLite format 3";  // 16 bytes with its NUL
  if (size >= sizeof(kSqliteMagic) && std::memcmp(data, kSqliteMagic, sizeof(kSqliteMagic)) == 0) {
    FuzzDatabase(data, size);
  } else {
    FuzzQosText(std::string(reinterpret_cast<const char*>(data), size));
  }
  return 0;
}
