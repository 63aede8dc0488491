// Fixed-size latency histogram for the realtime loops and the DDS benchmarks: 1 us bins from 0 to
// a maximum chosen at construction (the only allocation), an overflow bin above it, and the exact
// sum, minimum and maximum. add() never allocates or blocks; it is not thread-safe (one writer).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stt::dds {

class LatencyHistogram {
 public:
  // Bins of 1 us for [0, max_us) us; larger values go to the overflow bin (their exact value
  // still enters the mean and the maximum).
  explicit LatencyHistogram(std::size_t max_us = 100000) : bins_(max_us + 1, 0) {}

  void add(std::chrono::steady_clock::duration d) {
    add_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count());
  }
  void add_ns(std::int64_t ns) {
    if (ns < 0) ns = 0;
    const std::size_t bin =
        std::min(static_cast<std::size_t>(ns / 1000), static_cast<std::size_t>(bins_.size() - 1));
    ++bins_[bin];
    ++count_;
    sum_ns_ += static_cast<double>(ns);
    min_ns_ = std::min(min_ns_, ns);
    max_ns_ = std::max(max_ns_, ns);
  }

  std::uint64_t count() const { return count_; }
  // Samples in the overflow bin (>= max_us).
  std::uint64_t overflow() const { return bins_.back(); }
  double mean_us() const { return count_ ? sum_ns_ / static_cast<double>(count_) * 1e-3 : NaN(); }
  double min_us() const { return count_ ? static_cast<double>(min_ns_) * 1e-3 : NaN(); }
  double max_us() const { return count_ ? static_cast<double>(max_ns_) * 1e-3 : NaN(); }
  // The p-quantile (0 < p <= 1) as the centre of its 1 us bin (resolution +-0.5 us), capped at
  // the exact maximum; the maximum itself when it falls into the overflow bin.
  double percentile_us(double p) const {
    if (!count_) return NaN();
    const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b) {
      seen += bins_[b];
      if (seen >= std::max<std::uint64_t>(rank, 1)) {
        if (b + 1 == bins_.size()) return max_us();
        return std::min(static_cast<double>(b) + 0.5, max_us());
      }
    }
    return max_us();
  }

  // Samples of at least `us` microseconds (1 us bins: exact for a whole number of us below the
  // histogram's maximum; every overflow sample counts for any `us` at or above it).
  std::uint64_t count_at_least_us(std::int64_t us) const {
    if (us <= 0) return count_;
    const std::size_t first = std::min(static_cast<std::size_t>(us), bins_.size() - 1);
    std::uint64_t n = 0;
    for (std::size_t b = first; b < bins_.size(); ++b) n += bins_[b];
    return n;
  }

  // {"count": N, "mean": .., "p50": .., "p99": .., "max": .., "min": .., "overflow": N} in us;
  // null for the statistics of an empty histogram.
  nlohmann::ordered_json json() const {
    auto num = [](double v) -> nlohmann::ordered_json {
      if (!std::isfinite(v)) return nullptr;
      return std::round(v * 10.0) / 10.0;  // 0.1 us: below the 1 us bin resolution
    };
    nlohmann::ordered_json j;
    j["count"] = count_;
    j["mean"] = num(mean_us());
    j["p50"] = num(percentile_us(0.50));
    j["p99"] = num(percentile_us(0.99));
    j["max"] = num(max_us());
    j["min"] = num(min_us());
    j["overflow"] = overflow();
    return j;
  }

 private:
  static double NaN() { return std::numeric_limits<double>::quiet_NaN(); }

  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  double sum_ns_ = 0.0;
  std::int64_t min_ns_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ns_ = 0;
};

}  // namespace stt::dds
