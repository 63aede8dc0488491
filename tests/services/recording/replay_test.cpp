// stt-replay's library parts that need no DDS entity: --remap parsing, the replayed window of
// --start-offset/--duration, the time scaling of --rate, and the lockstep comparison's verdict.
#include "replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace stt::replay;

TEST(ReplayRemaps, FromAndToBecomeRosNamesWhicheverFormTheyAreGivenIn) {
  const auto remaps = ParseRemaps({"/stt/plant_state:=/other/state", "rt/stt/command:=/stt/cmd"});
  ASSERT_EQ(remaps.size(), 2u);
  EXPECT_EQ(remaps.at("/stt/plant_state"), "/other/state");
  EXPECT_EQ(remaps.at("/stt/command"), "/stt/cmd");
}

TEST(ReplayRemaps, AMalformedRemapIsRefusedNamingIt) {
  for (const char* bad : {"/a/b", ":=/b", "/a:=", ""}) {
    try {
      ParseRemaps({bad});
      FAIL() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "'" + std::string(bad) + "' is not FROM:=TO");
    }
  }
}

TEST(ReplayWindow, StartOffsetAndDurationCutTheBagTime) {
  const std::int64_t first = 1'700'000'000'000'000'000;
  const ReplayWindow whole = WindowOf(first, 0.0, 0.0);
  EXPECT_EQ(whole.first_ns, first);
  EXPECT_EQ(whole.end_ns, INT64_MAX);
  const ReplayWindow cut = WindowOf(first, 1.5, 0.25);
  EXPECT_EQ(cut.first_ns, first + 1'500'000'000);
  EXPECT_EQ(cut.end_ns, first + 1'750'000'000);
}

TEST(ReplayRate, MessagesAreDueAtTheirBagTimeDividedByTheRate) {
  const std::int64_t first = 5'000'000'000;
  EXPECT_EQ(DueAfterStart(first, first, 1.0).count(), 0);
  EXPECT_EQ(DueAfterStart(first + 2'000'000'000, first, 1.0).count(), 2'000'000'000);
  EXPECT_EQ(DueAfterStart(first + 2'000'000'000, first, 4.0).count(), 500'000'000);
  EXPECT_EQ(DueAfterStart(first + 2'000'000'000, first, 0.5).count(), 4'000'000'000);
}

TEST(ReplayLockstep, OptionsThatChangeTheTimingAreRefusedWithLockstep) {
  ReplayOptions o;
  o.lockstep = true;
  EXPECT_EQ(LockstepConflicts(o), "");
  o.rate = 2.0;
  EXPECT_NE(LockstepConflicts(o).find("takes none of"), std::string::npos);
  o.rate = 1.0;
  o.remaps = {"/a:=/b"};
  EXPECT_NE(LockstepConflicts(o), "");
}

TEST(ReplayDiff, NanEqualsNanOnlyAndALengthMismatchIsInfinite) {
  Diff d;
  d.num("a", NAN, NAN);
  EXPECT_EQ(d.max, 0.0);
  EXPECT_EQ(d.field, "");
  d.num("b", 1.0, 1.25);
  EXPECT_EQ(d.max, 0.25);
  EXPECT_EQ(d.field, "b");
  d.vec("c", {1.0, 2.0}, {1.0});
  EXPECT_TRUE(std::isinf(d.max));
  EXPECT_EQ(d.field, "c");
  Diff n;
  n.num("x", 0.0, NAN);
  EXPECT_TRUE(std::isinf(n.max));
}

stt_msgs::msg::Command MakeCommand(std::int64_t k) {
  stt_msgs::msg::Command c;
  c.seq(k);
  c.t(0.01 * static_cast<double>(k));
  c.tau({1.0 + static_cast<double>(k), -2.0});
  c.e1(0.5);
  return c;
}

stt_msgs::msg::Tube MakeTube(std::int64_t k) {
  stt_msgs::msg::Tube t;
  t.seq(k);
  t.t(0.01 * static_cast<double>(k));
  t.center({0.1 * static_cast<double>(k), 0.0});
  t.center_rate({0.1, 0.0});
  t.radius(1.0);
  return t;
}

LockstepComparison Recorded(std::int64_t steps, double tolerance) {
  std::map<std::int64_t, stt_msgs::msg::Command> commands;
  std::map<std::int64_t, stt_msgs::msg::Tube> tubes;
  for (std::int64_t k = 0; k < steps; ++k) {
    commands[k] = MakeCommand(k);
    tubes[k] = MakeTube(k);
  }
  return LockstepComparison(std::move(commands), std::move(tubes), tolerance);
}

TEST(ReplayLockstep, TheRecordedOutputsAgainAreEqualAndExitZero) {
  LockstepComparison c = Recorded(5, 1e-9);
  for (std::int64_t k = 0; k < 5; ++k) c.add_step(k, MakeCommand(k), MakeTube(k));
  const auto v = c.verdict("");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(c.first_difference(), -1);
  EXPECT_EQ(v.text,
            "stt-replay: --lockstep: 5 steps replayed of 5 recorded; max |difference| command 0, "
            "tube 0 (tolerance 1e-09)\n"
            "stt-replay: --lockstep: EQUAL to the recording at every step\n");
}

TEST(ReplayLockstep, ADifferenceBeyondTheToleranceReportsExit3AndTheFirstDifferingStep) {
  LockstepComparison c = Recorded(6, 1e-6);
  for (std::int64_t k = 0; k < 6; ++k) {
    stt_msgs::msg::Command command = MakeCommand(k);
    stt_msgs::msg::Tube tube = MakeTube(k);
    if (k == 2) command.tau()[1] += 1e-7;  // within the tolerance
    if (k == 3) tube.radius(1.5);
    if (k >= 4) command.tau()[0] += 0.125;
    c.add_step(k, command, tube);
  }
  const auto v = c.verdict("");
  EXPECT_EQ(v.exit_code, 3);
  EXPECT_EQ(c.first_difference(), 3);
  EXPECT_EQ(c.first_difference_field(), "tube.radius");
  EXPECT_NE(v.text.find("max |difference| command 0.125, tube 0.5 (tolerance 1e-06)"),
            std::string::npos)
      << v.text;
  EXPECT_NE(v.text.find("DIFFERENT from the recording, first at step 3 (tube.radius)"),
            std::string::npos)
      << v.text;
}

TEST(ReplayLockstep, FewerStepsThanRecordedDifferAndAFaultWinsOverEverything) {
  LockstepComparison c = Recorded(4, 1e-9);
  c.add_step(0, MakeCommand(0), MakeTube(0));
  c.add_step(1, MakeCommand(1), MakeTube(1));
  const auto short_run = c.verdict("");
  EXPECT_EQ(short_run.exit_code, 3);
  EXPECT_NE(short_run.text.find("DIFFERENT: 2 steps replayed, 4 commands recorded"),
            std::string::npos);
  const auto fault = c.verdict("stage timeout at step 2: no tube within 5 s");
  EXPECT_EQ(fault.exit_code, 4);
  EXPECT_NE(fault.text.find("FAULT stage timeout at step 2"), std::string::npos);
}

TEST(ReplayLockstep, AStepMissingInTheBagDiffers) {
  LockstepComparison c = Recorded(2, 1e-9);
  c.add_step(0, MakeCommand(0), MakeTube(0));
  c.add_step(7, MakeCommand(7), MakeTube(7));
  EXPECT_EQ(c.verdict("").exit_code, 3);
  EXPECT_EQ(c.first_difference(), 7);
  EXPECT_EQ(c.first_difference_field(), "command.missing in bag");
}

}  // namespace
