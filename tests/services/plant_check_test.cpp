// stt-plant-check's parts without DDS: the rule on the plant's state sequence (item 1), the
// malformed commands a plant must reject (items 3-6) and the tally that gives the exit code.
#include "plant_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace stt::plant_check;

TEST(PlantCheckStates, TAndSeqMustIncreaseButTheSameStateMayRepeat) {
  StateSequence s;
  EXPECT_TRUE(s.accept(5, 0.05));  // the first state: anything
  EXPECT_TRUE(s.accept(5, 0.05));  // the same again
  EXPECT_TRUE(s.accept(6, 0.06));
  EXPECT_FALSE(s.accept(6, 0.07));  // seq not increasing
  EXPECT_FALSE(s.accept(7, 0.07));  // t not increasing (against the bad one, now the previous)
  EXPECT_FALSE(s.accept(9, 0.05));  // t going back
  EXPECT_TRUE(s.accept(10, 0.08));
  EXPECT_FALSE(s.accept(11, std::nan("")));
}

TEST(PlantCheckCommands, TheGarbageIsNonFiniteBeyondTheBoundOfTheWrongLengthOrForeign) {
  const stt::Vec tau_max = (stt::Vec(2) << 10.0, 20.0).finished();
  const stt::Vec dir =
      UnitTowards((stt::Vec(2) << 1.0, 1.0).finished(), (stt::Vec(2) << 4.0, 5.0).finished());
  EXPECT_NEAR(dir[0], 0.6, 1e-12);
  EXPECT_NEAR(dir[1], 0.8, 1e-12);
  const stt::Vec push = (0.3 * tau_max.array() * dir.array()).matrix();
  const std::vector<GarbageCommand> cases = GarbageCommands(tau_max, dir, push);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_TRUE(std::isnan(cases[0].tau[0]));
  EXPECT_EQ(cases[0].tau[1], push[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(std::fabs(cases[1].tau[i]), tau_max[i]) << i;  // beyond the bound
    EXPECT_LT(cases[1].tau[i] * dir[i], 0.0) << i;           // against the motion
    EXPECT_LE(std::fabs(cases[3].tau[i]), tau_max[i]) << i;  // within it, but foreign
  }
  EXPECT_EQ(cases[2].tau.size(), 3);
  EXPECT_EQ(cases[3].source, "stt-intruder");
  EXPECT_FALSE(cases[3].required);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(cases[i].required);
    EXPECT_EQ(cases[i].source, "stt-controller");
  }
  EXPECT_EQ(GarbageCommands(tau_max.head(1), dir.head(1), push.head(1))[2].tau.size(), 2);
}

TEST(PlantCheckTally, AnOptionalItemNotMetPassesARequiredOneFailsWithExit3) {
  ConformanceTally tally;
  EXPECT_STREQ(tally.item(true, true), "PASS");
  EXPECT_STREQ(tally.item(false, false), "NOT MET (optional)");
  EXPECT_EQ(tally.exit_code(), 0);
  EXPECT_EQ(tally.summary(), "PASS: 1 items passed, 0 failed, 1 optional items not met");
  EXPECT_STREQ(tally.item(false, true), "FAIL");
  EXPECT_EQ(tally.exit_code(), 3);
  EXPECT_EQ(tally.summary(), "FAIL: 1 items passed, 1 failed, 1 optional items not met");
}

}  // namespace
