// What `stt-bag info` prints (stt/bag/bag_info.hpp): the sizes, the stamps and the report of a
// bag written here, with and without stt-record's loss counts.
#include "stt/bag/bag_info.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using namespace stt::bag;

TEST(BagInfoText, SizesAreInBytesThenKibMibGibWithOneDecimal) {
  EXPECT_EQ(SizeText(0), "0 B");
  EXPECT_EQ(SizeText(1023), "1023 B");
  EXPECT_EQ(SizeText(1536), "1.5 KiB");
  EXPECT_EQ(SizeText(2u * 1024 * 1024), "2.0 MiB");
  EXPECT_EQ(SizeText(3ull * 1024 * 1024 * 1024 / 2), "1.5 GiB");
}

TEST(BagInfoText, AStampShowsItsNanosecondsAndItsSecondsSinceTheEpoch) {
  const std::string text = StampText(1'797'944'709'000'000'042);
  EXPECT_NE(text.find(".000000042 (1797944709.000000042)"), std::string::npos) << text;
}

std::string FreshDir(const char* name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(BagInfoText, TheReportCountsEveryTopicAndTheLossesSttRecordStored) {
  const std::string dir = FreshDir("stt_bag_info_test");
  {
    BagWriter writer(dir, 10, 100.0);
    const std::int64_t a = writer.add_topic("/stt/plant_state", "stt_msgs/msg/PlantState", "", {});
    const std::int64_t b = writer.add_topic("/stt/command", "stt_msgs/msg/Command", "", {});
    const std::uint8_t bytes[8] = {0, 1, 0, 0, 1, 2, 3, 4};
    writer.write(a, 1'000'000'000, bytes, sizeof bytes);
    writer.write(a, 1'500'000'000, bytes, sizeof bytes);
    writer.write(b, 2'250'000'000, bytes, sizeof bytes);
    writer.set_losses(a, 3, 1);
    writer.set_losses(b, 0, 0);
    writer.close();
  }
  const std::string text = InfoText(BagReader(dir));
  EXPECT_NE(text.find("Storage id:        sqlite3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Duration:          1.250000000s\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Messages:          3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Lost:              3 (gaps in the writers' sequence numbers; 1 sent before "
                      "the recorder's first)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Topic information:  Topic: /stt/plant_state | Type: stt_msgs/msg/PlantState "
                      "| Count: 2 | Serialization Format: cdr | Lost: 3\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("                    Topic: /stt/command | Type: stt_msgs/msg/Command | "
                      "Count: 1 | Serialization Format: cdr | Lost: 0\n"),
            std::string::npos)
      << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
