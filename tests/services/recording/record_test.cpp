// stt-record's library parts that need no DDS entity: which discovered topics are recorded, the
// queue from the listener threads to the writer thread, the default bag folder name.
#include "record.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

namespace {

using namespace stt::record;

TEST(RecordFilter, WithoutOptionsEveryRos2TopicAndNothingElseIsRecorded) {
  const TopicFilter filter{RecordOptions{}};
  EXPECT_TRUE(filter("rt/stt/plant_state"));
  EXPECT_TRUE(filter("rt/other/topic"));
  EXPECT_FALSE(filter("rq/stt/serviceRequest"));
  EXPECT_FALSE(filter("DCPSParticipant"));
}

TEST(RecordFilter, TopicsAndRegexSelectAndExcludeWinsOverBoth) {
  RecordOptions o;
  o.topics = {"/stt/plant_state", "rt/stt/command"};
  o.regex = "/stt/tube.*";
  o.exclude = {".*_estimates", "/stt/command"};
  const TopicFilter filter(o);
  EXPECT_TRUE(filter("rt/stt/plant_state"));      // named (ROS form)
  EXPECT_FALSE(filter("rt/stt/command"));         // named (DDS form), but excluded
  EXPECT_TRUE(filter("rt/stt/tube"));             // the regex
  EXPECT_FALSE(filter("rt/stt/health"));          // neither named nor matching
  EXPECT_FALSE(filter("rt/stt/tube_estimates"));  // matching, but excluded
}

TEST(RecordFilter, AnInvalidRegexThrows) {
  RecordOptions o;
  o.regex = "(";
  EXPECT_THROW(TopicFilter{o}, std::regex_error);
  RecordOptions x;
  x.exclude = {"[a"};
  EXPECT_THROW(TopicFilter{x}, std::regex_error);
}

TEST(RecordQueue, TakeHandsOverEveryItemInOrderAndKeepsTheLargestDepth) {
  ItemQueue q;
  q.push(Item{0, 10, {1}});
  q.push(Item{1, 20, {2, 3}});
  q.push(Item{0, 30, {}});
  std::deque<Item> items = q.take(std::chrono::milliseconds(0));
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].stamp_ns, 10);
  EXPECT_EQ(items[1].topic, 1u);
  EXPECT_EQ(items[1].bytes, (std::vector<std::uint8_t>{2, 3}));
  EXPECT_EQ(items[2].stamp_ns, 30);
  EXPECT_TRUE(q.take(std::chrono::milliseconds(0)).empty());
  q.push(Item{});
  EXPECT_EQ(q.max_depth(), 3u);
}

TEST(RecordQueue, TakeWaitsForAPushFromAnotherThread) {
  ItemQueue q;
  std::thread producer([&q] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    q.push(Item{2, 5, {}});
  });
  const auto start = std::chrono::steady_clock::now();
  const std::deque<Item> items = q.take(std::chrono::seconds(10));
  producer.join();
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].topic, 2u);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(RecordBagName, TheDefaultFolderIsNamedAsRos2BagRecordNamesIt) {
  std::tm tm{};
  tm.tm_year = 2026 - 1900;
  tm.tm_mon = 11;
  tm.tm_mday = 24;
  tm.tm_hour = 13;
  tm.tm_min = 5;
  tm.tm_sec = 9;
  tm.tm_isdst = -1;
  EXPECT_EQ(DefaultBagName(std::mktime(&tm)), "rosbag2_2026_12_24-13_05_09");
}

}  // namespace
