// The latest-value hand-over of the realtime loops (services/lib/dds, no middleware).
#include "stt/dds/realtime_buffer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace stt::dds {
namespace {

TEST(RealtimeBuffer, HasNothingBeforeTheFirstWrite) {
  RealtimeBuffer<int> buffer;
  EXPECT_EQ(buffer.read(), nullptr);
}

TEST(RealtimeBuffer, GivesTheNewestValueAndKeepsItUntilANewerOne) {
  RealtimeBuffer<int> buffer;
  buffer.write(1);
  buffer.write(2);
  const int* first = buffer.read();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(*first, 2);
  const int* again = buffer.read();  // nothing new: the same value
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(*again, 2);
  buffer.write(3);
  EXPECT_EQ(*buffer.read(), 3);
}

TEST(RealtimeBuffer, DoesNotCopyOnReadSoTheReaderNeverAllocates) {
  // A value that counts its copies: reads must only swap slots.
  struct Counted {
    std::vector<double> payload = std::vector<double>(64, 0.0);
    int copies = 0;
    Counted() = default;
    Counted(const Counted& o) : payload(o.payload), copies(o.copies + 1) {}
    Counted& operator=(const Counted& o) {
      payload = o.payload;  // reuses the capacity of the slot once it is large enough
      copies = o.copies + 1;
      return *this;
    }
  };
  RealtimeBuffer<Counted> buffer;
  Counted value;
  buffer.write(value);
  const Counted* read = buffer.read();
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read->copies, 1);  // the writer's one copy into its slot, none on the read
  EXPECT_EQ(buffer.read()->copies, 1);
}

TEST(RealtimeBuffer, NeverHandsTheReaderATornValueWhileAWriterRuns) {
  struct Pair {
    std::uint64_t a = 0;
    std::uint64_t b = 0;  // always == a in a whole value
  };
  RealtimeBuffer<Pair> buffer;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= 200000; ++i) buffer.write(Pair{i, i});
    done = true;
  });
  std::uint64_t last = 0, reads = 0;
  bool torn = false, backwards = false;
  while (!done.load() || reads == 0) {
    if (const Pair* p = buffer.read()) {
      torn = torn || p->a != p->b;
      backwards = backwards || p->a < last;
      last = p->a;
      ++reads;
    }
  }
  writer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_EQ(buffer.read()->a, 200000u);  // the newest value once the writer stopped
}

}  // namespace
}  // namespace stt::dds
