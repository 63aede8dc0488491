#include "stt/run_time_base.hpp"

#include <gtest/gtest.h>

namespace stt {
namespace {

TEST(RunTimeBase, TheFirstTimeSeenIsTheOriginWhenNoStartWasAnnounced) {
  RunTimeBase base;
  EXPECT_FALSE(base.has_origin());
  EXPECT_DOUBLE_EQ(base.relative(1.7e9 + 0.25), 0.0);
  EXPECT_DOUBLE_EQ(base.relative(1.7e9 + 1.25), 1.0);
  EXPECT_DOUBLE_EQ(base.origin(), 1.7e9 + 0.25);
}

TEST(RunTimeBase, AnAnnouncedStartBeforeTheFirstStateIsTheOrigin) {
  RunTimeBase base;
  base.announce_start(100.0);
  EXPECT_DOUBLE_EQ(base.relative(103.5), 3.5);
}

TEST(RunTimeBase, AStartAnnouncedAfterTheFirstStateDoesNotMoveTheOrigin) {
  RunTimeBase base;
  EXPECT_DOUBLE_EQ(base.relative(10.0), 0.0);
  base.announce_start(4.0);
  EXPECT_DOUBLE_EQ(base.relative(12.0), 2.0);
}

TEST(RunTimeBase, AZeroEpochKeepsTheSimulatorsTimesBitForBit) {
  RunTimeBase base;
  base.announce_start(0.0);
  for (double t : {0.0, 0.001, 0.1 + 0.2, 399.999}) EXPECT_EQ(base.relative(t), t);
}

}  // namespace
}  // namespace stt
