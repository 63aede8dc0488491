// The shipped profile files load, define the participant profile and every endpoint profile the
// services ask for; a participant made from the default profile talks to itself on loopback.
// Each case runs in a child process (death-test style) because a profile can be loaded only
// once per process.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "stt/dds/adapters.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

namespace {

using namespace stt::dds;

const char* kTopics[] = {kPlantStateTopic,
                         kObstacleMeasurementsTopic,
                         kObstacleEstimatesTopic,
                         kTubeTopic,
                         kCommandTopic,
                         kSimEventsTopic,
                         kHealthTopic,
                         kRunControlTopic,
                         kCmdVelTopic,
                         kOdomTopic,
                         kTubeCheckpointTopic};

std::string Profile(const std::string& name) {
  return std::string(STT_SOURCE_DIR) + "/deploy/profiles/" + name;
}

void LoadAll(const std::string& file) {
  std::vector<std::string> writers, readers;
  for (bool rt : {false, true}) {
    for (const char* t : kTopics) {
      writers.push_back(QosProfileName(t, rt, Endpoint::kWriter));
      readers.push_back(QosProfileName(t, rt, Endpoint::kReader));
    }
  }
  try {
    LoadProfiles(file, writers, readers);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(1);
  }
  std::exit(0);
}

class Profiles : public ::testing::Test {
 protected:
  void SetUp() override {
    ::testing::FLAGS_gtest_death_test_style = "threadsafe";
    ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  }
};

TEST_F(Profiles, NamesFollowTheConvention) {
  EXPECT_EQ(QosProfileName(kTubeTopic, false, Endpoint::kWriter), "stt.tube.lockstep.writer");
  EXPECT_EQ(QosProfileName(kCommandTopic, true, Endpoint::kReader), "stt.command.realtime.reader");
  EXPECT_EQ(QosProfileName(kHealthTopic, true, Endpoint::kWriter), "stt.health.writer");
  EXPECT_EQ(QosProfileName(kRunControlTopic, false, Endpoint::kReader), "stt.run_control.reader");
  EXPECT_EQ(QosProfileName(kCmdVelTopic, true, Endpoint::kWriter), "stt.cmd_vel.writer");
  EXPECT_EQ(QosProfileName(kOdomTopic, false, Endpoint::kReader), "stt.odom.reader");
}

TEST_F(Profiles, LoopbackDefinesEverything) {
  EXPECT_EXIT(LoadAll(Profile("loopback.xml")), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, ShmOnlyDefinesEverything) {
  EXPECT_EXIT(LoadAll(Profile("shm_only.xml")), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, DiscoveryServerDefinesEverything) {
  EXPECT_EXIT(LoadAll(Profile("multihost_discovery_server.xml")), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, InitialPeersDefinesEverything) {
  EXPECT_EXIT(LoadAll(Profile("multihost_initial_peers.xml")), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, MissingFileIsAClearError) {
  EXPECT_EXIT(LoadAll("/nonexistent/profile.xml"), ::testing::ExitedWithCode(1), "does not exist");
}
TEST_F(Profiles, FileWithoutOurProfilesIsAClearError) {
  // A participant-only profile: neither stt_participant nor endpoint profiles.
  EXPECT_EXIT(
      LoadAll(std::string(STT_SOURCE_DIR) + "/tests/services/data/participant_only_profile.xml"),
      ::testing::ExitedWithCode(1), "stt_participant");
}

void TalkToSelf(const std::string& file, int domain) {
  try {
    LoadProfiles(file, {}, {});
    Participant p("stt-profiles-test", domain);
    Writer<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType> w(
        p, kPlantStateTopic, QosProfileName(kPlantStateTopic, false, Endpoint::kWriter));
    using R = Reader<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType>;
    R r(p, kPlantStateTopic, QosProfileName(kPlantStateTopic, false, Endpoint::kReader),
        R::Mode::kQueue);
    std::atomic<bool> stop{false};
    const std::string unmatched = WaitForMatches({{&w, 1}, {&r, 1}}, 10.0, stop);
    if (!unmatched.empty()) {
      std::fprintf(stderr, "%s\n", unmatched.c_str());
      std::exit(2);
    }
    stt::PlantState s;
    s.t = 0.125;
    s.x = stt::Vec::Constant(2, 1.0 / 3.0);
    s.v = stt::Vec::Constant(2, -0.1);
    auto m = ToMsg(s, Meta{1, 7, "self"});
    if (!w.write(m) || !r.wait(5.0)) std::exit(3);
    stt_msgs::msg::PlantState got;
    if (!r.take(got)) std::exit(4);
    DropCounter drops;
    auto in = FromMsg(got, 2, drops);
    if (!in || in->meta.seq != 7 || in->value.x != s.x || in->value.t != s.t) std::exit(5);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(6);
  }
  std::exit(0);
}

TEST_F(Profiles, LoopbackParticipantTalksToItself) {
  EXPECT_EXIT(TalkToSelf(Profile("loopback.xml"), 71), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, ShmOnlyParticipantTalksToItself) {
  EXPECT_EXIT(TalkToSelf(Profile("shm_only.xml"), 72), ::testing::ExitedWithCode(0), "");
}

}  // namespace
