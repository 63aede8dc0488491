// The recorder's loss count (stt/bag/seq_gaps.hpp): gaps in each writer's sequence numbers.
#include "stt/bag/seq_gaps.hpp"

#include <gtest/gtest.h>

namespace {

using stt::bag::SeqGapCounter;

TEST(SeqGapCounter, CountsNothingLostWhenEveryNumberArrives) {
  SeqGapCounter<int> c;
  for (int seq = 1; seq <= 100; ++seq) c.add(7, seq);
  EXPECT_EQ(c.counts().received, 100u);
  EXPECT_EQ(c.counts().lost, 0u);
  EXPECT_EQ(c.counts().before_first, 0u);
}

TEST(SeqGapCounter, CountsTheNumbersMissingBetweenTwoSamplesOfOneWriter) {
  SeqGapCounter<int> c;
  for (int seq : {1, 2, 5, 6, 10}) c.add(1, seq);  // 3, 4 and 7, 8, 9 never came
  EXPECT_EQ(c.counts().lost, 5u);
  EXPECT_EQ(c.counts().received, 5u);
}

TEST(SeqGapCounter, KeepsEachWritersNumbersApart) {
  SeqGapCounter<int> c;
  // Two writers interleaved, each complete: no loss although the merged stream jumps.
  for (int seq = 1; seq <= 10; ++seq) {
    c.add(1, seq);
    c.add(2, seq);
  }
  c.add(2, 13);  // writer 2 lost 11 and 12
  EXPECT_EQ(c.counts().lost, 2u);
  EXPECT_EQ(c.writers(), 2u);
}

TEST(SeqGapCounter, CountsWhatAWriterSentBeforeItsFirstReceivedSampleApart) {
  SeqGapCounter<int> c;
  c.add(1, 41);  // the writer ran before the recorder matched it
  c.add(1, 42);
  EXPECT_EQ(c.counts().before_first, 40u);
  EXPECT_EQ(c.counts().lost, 0u);
}

TEST(SeqGapCounter, IgnoresARepeatedOrOlderNumber) {
  SeqGapCounter<int> c;
  c.add(1, 1);
  c.add(1, 5);
  c.add(1, 3);  // late: its gap was already counted
  c.add(1, 5);
  c.add(1, 6);
  EXPECT_EQ(c.counts().lost, 3u);
  EXPECT_EQ(c.counts().out_of_order, 2u);
}

}  // namespace
