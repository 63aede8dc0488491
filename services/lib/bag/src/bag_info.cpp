#include "stt/bag/bag_info.hpp"

#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <vector>

namespace stt::bag {
namespace {

// printf into `out`.
__attribute__((format(printf, 2, 3))) void Append(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    std::vector<char> buf(static_cast<std::size_t>(n) + 1);
    std::vsnprintf(buf.data(), buf.size(), format, again);
    out.append(buf.data(), static_cast<std::size_t>(n));
  }
  va_end(again);
}

}  // namespace

std::string SizeText(std::uint64_t bytes) {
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

std::string StampText(std::int64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000);
  char date[64];
  std::strftime(date, sizeof date, "%b %e %Y %H:%M:%S", std::localtime(&s));
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s.%09lld (%lld.%09lld)", date,
                static_cast<long long>(ns % 1000000000), static_cast<long long>(ns / 1000000000),
                static_cast<long long>(ns % 1000000000));
  return buf;
}

std::string InfoText(const BagReader& bag) {
  std::string out;
  const std::uint64_t count = bag.message_count();
  const std::int64_t first = bag.first_ns(), last = bag.last_ns();
  std::string files;
  for (const std::string& f : bag.files()) files += (files.empty() ? "" : ", ") + f;
  Append(out, "\nFiles:             %s\n", files.c_str());
  Append(out, "Bag size:          %s\n", SizeText(bag.bytes_on_disk()).c_str());
  Append(out, "Storage id:        sqlite3\n");
  Append(out, "Duration:          %.9fs\n", count ? static_cast<double>(last - first) / 1e9 : 0.0);
  Append(out, "Start:             %s\n", count ? StampText(first).c_str() : "-");
  Append(out, "End:               %s\n", count ? StampText(last).c_str() : "-");
  Append(out, "Messages:          %llu\n", static_cast<unsigned long long>(count));
  const std::vector<TopicInfo>& topics = bag.topics();
  // stt-record's loss counts (metadata.yaml); a bag of another recorder has none.
  bool losses_known = false;
  std::uint64_t lost = 0, before_first = 0;
  for (const TopicInfo& t : topics) {
    losses_known = losses_known || t.lost.has_value();
    lost += t.lost.value_or(0);
    before_first += t.before_first.value_or(0);
  }
  if (losses_known) {
    Append(out,
           "Lost:              %llu (gaps in the writers' sequence numbers; %llu sent before the "
           "recorder's first)\n",
           static_cast<unsigned long long>(lost), static_cast<unsigned long long>(before_first));
  }
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const TopicInfo& t = topics[i];
    Append(out, "%s Topic: %s | Type: %s | Count: %llu | Serialization Format: %s%s\n",
           i == 0 ? "Topic information: " : "                   ", t.name.c_str(), t.type.c_str(),
           static_cast<unsigned long long>(t.message_count), t.serialization_format.c_str(),
           t.lost ? (" | Lost: " + std::to_string(*t.lost)).c_str() : "");
  }
  if (topics.empty()) Append(out, "Topic information: \n");
  Append(out, "\n");
  return out;
}

}  // namespace stt::bag
