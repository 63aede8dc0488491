// What `stt-bag info` prints of a bag, shaped like `ros2 bag info`: read from the database itself
// (so a bag whose recorder was killed, and whose metadata.yaml is behind, still shows every
// stored message).
#pragma once

#include <cstdint>
#include <string>

#include "stt/bag/bag.hpp"

namespace stt::bag {

// "512 B", "1.5 KiB", "2.0 MiB", "1.1 GiB" (one decimal from KiB on).
std::string SizeText(std::uint64_t bytes);
// "Dec 24 2026 13:05:09.000000042 (1797944709.000000042)" (local time).
std::string StampText(std::int64_t ns);
// The whole report: files, size, duration, start and end, counts, stt-record's losses, topics.
std::string InfoText(const BagReader& bag);

}  // namespace stt::bag
