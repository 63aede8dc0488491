#include "stt/demand.hpp"

#include <gtest/gtest.h>

#include <string>

#include "stt/tube.hpp"

namespace stt {
namespace {

constexpr int kDemandLine = __LINE__ + 3;  // the line of the STT_DEMAND below

int DemandPositive(int value) {
  STT_DEMAND(value > 0);
  return value;
}

// Every build here is Release (NDEBUG): an assert() would not fire, STT_DEMAND must.
TEST(SttDemand, AbortsNamingTheConditionFunctionFileAndLineInEveryBuildType) {
  EXPECT_DEATH(DemandPositive(-1),
               "STT_DEMAND failed: condition 'value > 0' is false in DemandPositive\\(\\) at "
               ".*demand_test\\.cpp:" +
                   std::to_string(kDemandLine));
}

TEST(SttDemand, LetsAConditionThatHoldsPassAndEvaluatesItOnce) {
  EXPECT_EQ(DemandPositive(3), 3);
  int evaluations = 0;
  STT_DEMAND(++evaluations == 1);
  EXPECT_EQ(evaluations, 1);
}

// A broken internal invariant of the core stops the process instead of reading out of bounds:
// TangentDirection is only ever called with the tube's dimension, 2 or 3.
TEST(SttDemand, StopsTheCoreOnABrokenInvariant) {
  EXPECT_DEATH(TangentDirection(Vec::Ones(1)), "condition 'm.size\\(\\) == 3'.*tube\\.cpp");
}

}  // namespace
}  // namespace stt
