// The lockstep join of two streams by step number (services/lib/dds, no middleware).
#include "stt/dds/seq_join.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stt::dds {
namespace {

TEST(SeqJoin, GivesAStepOnlyOnceBothOfItsInputsArrived) {
  SeqJoin<int, std::string> join;
  join.push_first(0, 10);
  EXPECT_FALSE(join.take(0));
  join.push_second(0, "a");
  const auto step = join.take(0);
  ASSERT_TRUE(step);
  EXPECT_EQ(step->first, 10);
  EXPECT_EQ(step->second, "a");
  EXPECT_EQ(join.pending(), 0u);
}

TEST(SeqJoin, JoinsInputsThatArriveInAnyOrderAndAhead) {
  SeqJoin<int, int> join;
  join.push_second(1, 21);
  join.push_first(1, 11);
  join.push_second(0, 20);
  join.push_first(0, 10);
  const auto zero = join.take(0);
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->first, 10);
  EXPECT_EQ(zero->second, 20);
  const auto one = join.take(1);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->first, 11);
  EXPECT_EQ(one->second, 21);
}

TEST(SeqJoin, ForgetsOlderStepsWhenOneIsTakenSoALateDuplicateIsNeverUsed) {
  SeqJoin<int, int> join;
  join.push_first(3, 1);  // an orphan of an earlier step
  join.push_first(5, 2);
  join.push_second(5, 3);
  ASSERT_TRUE(join.take(5));
  EXPECT_FALSE(join.has_first(3));
  EXPECT_EQ(join.pending(), 0u);
  join.push_first(5, 9);  // a duplicate of step 5 arriving after it was used
  EXPECT_FALSE(join.take(5));
}

TEST(SeqJoin, LeavesEverythingInPlaceWhenAStepIsIncomplete) {
  SeqJoin<int, int> join;
  join.push_first(7, 1);
  join.push_second(8, 2);
  EXPECT_FALSE(join.take(7));
  EXPECT_FALSE(join.take(8));
  EXPECT_TRUE(join.has_first(7));
  EXPECT_TRUE(join.has_second(8));
  EXPECT_EQ(join.pending(), 2u);
}

}  // namespace
}  // namespace stt::dds
