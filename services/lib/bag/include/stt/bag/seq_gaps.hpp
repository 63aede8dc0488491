// Losses a recorder can see without knowing the type: every DDS writer numbers its samples
// 1, 2, 3, ... (the RTPS sequence number in SampleInfo::sample_identity), so a jump from n to
// n + 1 + g in what one writer's samples bring is g samples that writer sent and the recorder
// never got. Samples before the first one received from a writer (a writer that started before
// the recorder matched it: volatile writers do not resend) are counted apart.
#pragma once

#include <cstdint>
#include <map>

namespace stt::bag {

struct SeqGapCounts {
  std::uint64_t received = 0;      // samples counted
  std::uint64_t lost = 0;          // missing between two received samples of one writer
  std::uint64_t before_first = 0;  // sequence numbers below each writer's first received one
  std::uint64_t out_of_order = 0;  // a sequence number at or below the writer's newest (ignored)
};

// One counter per recorded topic; `WriterKey` identifies a writer (its GUID) and is ordered.
// Not thread-safe: the caller serializes add().
template <class WriterKey>
class SeqGapCounter {
 public:
  // `seq` >= 1: the writer's sequence number of a received sample.
  void add(const WriterKey& writer, std::int64_t seq) {
    ++counts_.received;
    auto it = newest_.find(writer);
    if (it == newest_.end()) {
      newest_.emplace(writer, seq);
      if (seq > 1) counts_.before_first += static_cast<std::uint64_t>(seq - 1);
      return;
    }
    if (seq <= it->second) {
      ++counts_.out_of_order;
      return;
    }
    counts_.lost += static_cast<std::uint64_t>(seq - it->second - 1);
    it->second = seq;
  }
  const SeqGapCounts& counts() const { return counts_; }
  std::size_t writers() const { return newest_.size(); }

 private:
  std::map<WriterKey, std::int64_t> newest_;
  SeqGapCounts counts_;
};

}  // namespace stt::bag
