// stt-topic's text forms: ROS 2 names of DDS topics and types, the YAML echo of a serialized
// stt_msgs sample, and the rate statistics of hz; and the commands' parts without DDS entities:
// the discovery bookkeeping, the list text, the raw echo, the hz window.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "echo_format.hpp"
#include "stt/dds/adapters.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "topic_commands.hpp"

namespace {

using namespace stt::topic;

std::vector<std::uint8_t> Serialize(stt_msgs::msg::PlantState& m) {
  stt_msgs::msg::PlantStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

TEST(TopicNames, RosNamesDropTheRtPrefixAndTypesTheirDdsMangling) {
  EXPECT_EQ(RosTopicName("rt/stt/plant_state"), "/stt/plant_state");
  EXPECT_EQ(RosTopicName("DCPSParticipant"), "DCPSParticipant");
  EXPECT_EQ(DdsTopicName("/stt/plant_state"), "rt/stt/plant_state");
  EXPECT_EQ(DdsTopicName("stt/plant_state"), "rt/stt/plant_state");
  EXPECT_EQ(DdsTopicName("rt/stt/plant_state"), "rt/stt/plant_state");
  EXPECT_EQ(RosTypeName("stt_msgs::msg::dds_::PlantState_"), "stt_msgs/msg/PlantState");
  EXPECT_EQ(RosTypeName("my::Type"), "my::Type");
}

TEST(TopicEcho, APlantStateSamplePrintsAsRos2TopicEchoYaml) {
  stt_msgs::msg::PlantState m =
      stt::dds::ToMsg(stt::PlantState{0.25, (stt::Vec(2) << 1.0, -0.5).finished(),
                                      (stt::Vec(2) << 0.1, 3.0).finished()},
                      stt::dds::Meta{250000000, 250, "stt-plant-sim"});
  const std::optional<std::string> yaml =
      EchoYaml("stt_msgs::msg::dds_::PlantState_", Serialize(m));
  ASSERT_TRUE(yaml);
  EXPECT_EQ(*yaml,
            "header:\n"
            "  stamp:\n"
            "    sec: 0\n"
            "    nanosec: 250000000\n"
            "  frame_id: world\n"
            "seq: 250\n"
            "source_id: stt-plant-sim\n"
            "t: 0.25\n"
            "x:\n"
            "- 1.0\n"
            "- -0.5\n"
            "v:\n"
            "- 0.1\n"
            "- 3.0\n");
}

TEST(TopicEcho, UnknownTypesAreNotDecodedAndGarbageIsAnError) {
  EXPECT_FALSE(EchoYaml("other::msg::dds_::Thing_", {0, 1, 0, 0}));
  EXPECT_THROW(EchoYaml("stt_msgs::msg::dds_::PlantState_", {0, 1, 0, 0, 7}), std::runtime_error);
  EXPECT_EQ(KnownTypes().size(), 7u);
}

TEST(TopicHz, RateStatisticsCoverTheLastWindowOfArrivals) {
  EXPECT_FALSE(ComputeRate({}, 10));
  EXPECT_FALSE(ComputeRate({1.0}, 10));
  // Intervals 0.5 (outside the window of 3 arrivals), then 0.1 and 0.3.
  const std::optional<RateStats> s = ComputeRate({0.0, 0.5, 0.6, 0.9}, 3);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->average_rate, 1.0 / 0.2);
  EXPECT_DOUBLE_EQ(s->min_interval, 0.1);
  EXPECT_DOUBLE_EQ(s->max_interval, 0.3);
  EXPECT_NEAR(s->std_dev, 0.1, 1e-12);
  EXPECT_EQ(s->window, 3u);
  EXPECT_EQ(FormatRate(*s),
            "average rate: 5.000\n\tmin: 0.100s max: 0.300s std dev: 0.10000s window: 3");
}

TEST(TopicDirectory, EndpointsComeAndGoWhileTheTopicsTypesAreKept) {
  TopicDirectory d;
  d.update("rt/stt/tube", "stt_msgs::msg::dds_::Tube_", "w1", false, true);
  d.update("rt/stt/tube", "stt_msgs::msg::dds_::Tube_", "r1", false, false);
  d.update("rt/stt/tube", "stt_msgs::msg::dds_::Tube_", "r2", false, false);
  d.update("rt/stt/tube", "stt_msgs::msg::dds_::Tube_", "r1", true, false);
  const std::optional<TopicDirectory::Topic> t = d.find("rt/stt/tube");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->writers, (std::set<std::string>{"w1"}));
  EXPECT_EQ(t->readers, (std::set<std::string>{"r2"}));
  d.update("rt/stt/tube", "stt_msgs::msg::dds_::Tube_", "w1", true, true);
  EXPECT_TRUE(d.find("rt/stt/tube")->writers.empty());
  EXPECT_EQ(d.find("rt/stt/tube")->types, (std::set<std::string>{"stt_msgs::msg::dds_::Tube_"}));
  EXPECT_FALSE(d.find("rt/stt/none"));
}

TEST(TopicList, OnlyRos2TopicsWithAnEndpointAreListedWithTheirTypesOnRequest) {
  TopicDirectory d;
  d.update("rt/stt/plant_state", "stt_msgs::msg::dds_::PlantState_", "w", false, true);
  d.update("rt/stt/command", "stt_msgs::msg::dds_::Command_", "r", false, false);
  d.update("rt/stt/gone", "stt_msgs::msg::dds_::Tube_", "w2", false, true);
  d.update("rt/stt/gone", "stt_msgs::msg::dds_::Tube_", "w2", true, true);
  d.update("rq/stt/serviceRequest", "x::Request_", "w3", false, true);
  d.update("rt/x", "b::T", "w4", false, true);
  d.update("rt/x", "a::T", "w5", false, true);
  EXPECT_EQ(ListText(d.topics(), false), "/stt/command\n/stt/plant_state\n/x\n");
  EXPECT_EQ(ListText(d.topics(), true),
            "/stt/command [stt_msgs/msg/Command]\n/stt/plant_state [stt_msgs/msg/PlantState]\n"
            "/x [a::T, b::T]\n");
}

TEST(TopicEcho, RawPrintsThePayloadInLowerCaseHex) {
  EXPECT_EQ(HexText({}), "");
  EXPECT_EQ(HexText({0x00, 0x01, 0xab, 0xff, 0x10}), "0001abff10");
}

TEST(TopicHz, TheArrivalsKeptAreTrimmedToTheWindowOnlyPastTwiceItsSize) {
  std::vector<double> arrivals;
  for (int i = 0; i < 8; ++i) arrivals.push_back(i);
  KeepRecentArrivals(arrivals, 3);  // 8 <= 2 * 3 + 2: kept
  EXPECT_EQ(arrivals.size(), 8u);
  arrivals.push_back(8);
  KeepRecentArrivals(arrivals, 3);
  EXPECT_EQ(arrivals, (std::vector<double>{6, 7, 8}));
}

}  // namespace
