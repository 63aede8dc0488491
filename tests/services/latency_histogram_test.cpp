// stt::dds::LatencyHistogram: the statistics stack_report.json and the benchmarks print.
#include "stt/dds/latency.hpp"

#include <chrono>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace stt::dds {
namespace {

TEST(LatencyHistogram, CountsTheSamplesAtOrAboveAThresholdExactlyOnWholeMicroseconds) {
  LatencyHistogram h(10000);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> ns(0, 20'000'000);  // half of them overflow
  std::vector<std::int64_t> samples;
  for (int i = 0; i < 5000; ++i) {
    samples.push_back(ns(rng));
    h.add_ns(samples.back());
  }
  for (const std::int64_t us : {0, 1, 999, 1000, 4000, 9999, 10000, 15000}) {
    std::uint64_t expected = 0;
    for (const std::int64_t s : samples) {
      // At or beyond the histogram's maximum every overflow sample counts.
      const std::int64_t threshold_ns = us >= 10000 ? 10000 * 1000 : us * 1000;
      if (s >= threshold_ns) ++expected;
    }
    EXPECT_EQ(h.count_at_least_us(us), expected) << "threshold " << us << " us";
  }
  EXPECT_EQ(h.count_at_least_us(-5), h.count());
}

TEST(LatencyHistogram, ReportsTheMedianAndTheMaximumOfKnownSamples) {
  LatencyHistogram h(1000);
  for (int us = 1; us <= 99; ++us) h.add(std::chrono::microseconds(us));
  h.add(std::chrono::milliseconds(5));  // overflow: exact in the maximum
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.overflow(), 1u);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 50.5);  // the 50th sample, 50 us, in bin [50, 51)
  EXPECT_DOUBLE_EQ(h.max_us(), 5000.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 5000.0);
  EXPECT_DOUBLE_EQ(h.min_us(), 1.0);
}

}  // namespace
}  // namespace stt::dds
