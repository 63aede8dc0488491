// The tube generator's checkpoint (services/stages/tube_generator/checkpoint.hpp) across a restart:
// the newest offered tube, persisted by one participant's writer, is read back by the next one's
// (same file, same run), and refused when the file holds another run's. DDS participants on
// domain 191: run in the loopback guard.
#include "checkpoint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "stt/dds/participant.hpp"
#include "stt/dds/topics.hpp"

namespace stt::dds {
namespace {

constexpr int kDomain = 191;

class TubeCheckpointTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LoadProfiles(std::string(STT_SOURCE_DIR) + "/deploy/profiles/loopback.xml",
                 {QosProfileName(kTubeCheckpointTopic, true, Endpoint::kWriter)},
                 {QosProfileName(kTubeCheckpointTopic, true, Endpoint::kReader)});
  }
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("stt-checkpoint-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "checkpoint.db").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static stt::TubeSample Sample(double t, double c0, double c1) {
    stt::TubeSample s;
    s.t = t;
    s.center = Vec(2);
    s.center << c0, c1;
    s.center_rate = Vec::Zero(2);
    s.radius = 0.3;
    return s;
  }
  // One generator's life: its checkpoint, what it read back, then the samples it offered.
  ReadBackCheckpoint Life(const std::string& run, std::initializer_list<stt::TubeSample> offers) {
    Participant participant(kTubeGeneratorNode, kDomain);
    TubeCheckpoint checkpoint(participant, file_, run, 0.1, *spdlog::default_logger());
    ReadBackCheckpoint restored = checkpoint.read_back(2.0, 2);
    checkpoint.start();
    std::int64_t seq = 0;
    for (const stt::TubeSample& s : offers) checkpoint.offer(s, ++seq, 0);
    return restored;  // the destructor writes the newest offer
  }

  std::filesystem::path dir_;
  std::string file_;
};

TEST_F(TubeCheckpointTest, AFirstStartHasNoCheckpoint) {
  const ReadBackCheckpoint r = Life("partition/scenario", {});
  EXPECT_FALSE(r.state);
  EXPECT_NE(r.note.find("no checkpoint file"), std::string::npos) << r.note;
}

TEST_F(TubeCheckpointTest, ARestartReadsBackTheNewestTubeOfItsRun) {
  static_cast<void>(Life("partition/scenario", {Sample(2.4, 0.1, 0.2), Sample(2.5, 0.11, 0.21)}));
  const ReadBackCheckpoint r = Life("partition/scenario", {});
  ASSERT_TRUE(r.state) << r.note;
  EXPECT_DOUBLE_EQ(r.state->t, 2.5);
  EXPECT_DOUBLE_EQ(r.state->center[0], 0.11);
  EXPECT_DOUBLE_EQ(r.state->center[1], 0.21);
}

TEST_F(TubeCheckpointTest, AnotherRunsCheckpointInTheSameFileIsRefused) {
  static_cast<void>(Life("earlier-partition/scenario", {Sample(7.0, 0.1, 0.2)}));
  const ReadBackCheckpoint r = Life("partition/scenario", {});
  EXPECT_FALSE(r.state);
  EXPECT_NE(r.note.find("another run"), std::string::npos) << r.note;
}

}  // namespace
}  // namespace stt::dds
