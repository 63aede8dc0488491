// stt-bag info BAG: what `ros2 bag info` prints, read from the database itself (so a bag whose
// recorder was killed, and whose metadata.yaml is behind, still shows every stored message).
// Exit codes: 0 shown, 2 bad command line, 5 the bag cannot be read (message says why).
#include <cstdio>
#include <ctime>
#include <iostream>

#include <CLI/CLI.hpp>

#include "stt/bag/bag.hpp"
#include "stt/exit_codes.hpp"

namespace {

constexpr int kExitConfig = stt::Code(stt::ToolExit::kBadInput);
constexpr int kExitBadBag = stt::Code(stt::ToolExit::kBadBag);

std::string Size(std::uint64_t bytes) {
  char buf[64];
  const double b = static_cast<double>(bytes);
  if (b >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1024.0 * 1024.0 * 1024.0));
  } else if (b >= 1024.0 * 1024.0) {
    std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1024.0 * 1024.0));
  } else if (b >= 1024.0) {
    std::snprintf(buf, sizeof buf, "%.1f KiB", b / 1024.0);
  } else {
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  }
  return buf;
}

std::string Stamp(std::int64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000);
  char date[64];
  std::strftime(date, sizeof date, "%b %e %Y %H:%M:%S", std::localtime(&s));
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s.%09lld (%lld.%09lld)", date,
                static_cast<long long>(ns % 1000000000), static_cast<long long>(ns / 1000000000),
                static_cast<long long>(ns % 1000000000));
  return buf;
}

int Info(const std::string& path) {
  const stt::bag::BagReader bag(path);
  const std::uint64_t count = bag.message_count();
  const std::int64_t first = bag.first_ns(), last = bag.last_ns();
  std::string files;
  for (const std::string& f : bag.files()) files += (files.empty() ? "" : ", ") + f;
  std::printf("\nFiles:             %s\n", files.c_str());
  std::printf("Bag size:          %s\n", Size(bag.bytes_on_disk()).c_str());
  std::printf("Storage id:        sqlite3\n");
  std::printf("Duration:          %.9fs\n", count ? static_cast<double>(last - first) / 1e9 : 0.0);
  std::printf("Start:             %s\n", count ? Stamp(first).c_str() : "-");
  std::printf("End:               %s\n", count ? Stamp(last).c_str() : "-");
  std::printf("Messages:          %llu\n", static_cast<unsigned long long>(count));
  const std::vector<stt::bag::TopicInfo>& topics = bag.topics();
  // stt-record's loss counts (metadata.yaml); a bag of another recorder has none.
  bool losses_known = false;
  std::uint64_t lost = 0, before_first = 0;
  for (const stt::bag::TopicInfo& t : topics) {
    losses_known = losses_known || t.lost.has_value();
    lost += t.lost.value_or(0);
    before_first += t.before_first.value_or(0);
  }
  if (losses_known) {
    std::printf(
        "Lost:              %llu (gaps in the writers' sequence numbers; %llu sent before the "
        "recorder's first)\n",
        static_cast<unsigned long long>(lost), static_cast<unsigned long long>(before_first));
  }
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const stt::bag::TopicInfo& t = topics[i];
    std::printf("%s Topic: %s | Type: %s | Count: %llu | Serialization Format: %s%s\n",
                i == 0 ? "Topic information: " : "                   ", t.name.c_str(),
                t.type.c_str(), static_cast<unsigned long long>(t.message_count),
                t.serialization_format.c_str(),
                t.lost ? (" | Lost: " + std::to_string(*t.lost)).c_str() : "");
  }
  if (topics.empty()) std::printf("Topic information: \n");
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("stt-bag: inspect ROS 2 bags (rosbag2 sqlite3 layout)");
  app.require_subcommand(1);
  std::string path;
  CLI::App* info = app.add_subcommand("info", "print the bag's files, duration, topics and counts");
  info->add_option("bag", path, "bag folder or .db3 file")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  try {
    return Info(path);
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-bag: " << e.what() << "\n";
    return kExitBadBag;
  }
}
