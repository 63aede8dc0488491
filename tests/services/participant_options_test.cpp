// The participant options every DDS process shares (stt::dds::AddParticipantOptions,
// MakeParticipantSetup): services and tools get the same names, ranges and partition checks;
// only the reading tools take "*" (every partition), and it is their default.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "stt/dds/service.hpp"

namespace {

using namespace stt::dds;

// Parses `args` (without the program name) into `o` with the shared options.
void Parse(ParticipantOptions& o, PartitionChoice choice, std::vector<std::string> args) {
  CLI::App app("test");
  AddParticipantOptions(app, o, choice);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  app.parse(args);
}

TEST(ParticipantOptions, GiveAReadingToolEveryPartitionByDefault) {
  ParticipantOptions o;
  Parse(o, PartitionChoice::kOneOrEvery, {});
  EXPECT_EQ(o.partition, kEveryPartition);
  const ParticipantSetup setup = MakeParticipantSetup(o);
  EXPECT_TRUE(setup.every_partition);
  EXPECT_EQ(setup.partition, "");
}

TEST(ParticipantOptions, GiveAPublishingProcessTheDefaultPartitionByDefault) {
  ParticipantOptions o;
  Parse(o, PartitionChoice::kOne, {});
  const ParticipantSetup setup = MakeParticipantSetup(o);
  EXPECT_FALSE(setup.every_partition);
  EXPECT_EQ(setup.partition, "");
}

TEST(ParticipantOptions, KeepANamedPartitionForEitherKind) {
  for (PartitionChoice choice : {PartitionChoice::kOne, PartitionChoice::kOneOrEvery}) {
    ParticipantOptions o;
    Parse(o, choice, {"--partition", "stt-host-42", "--domain", "7", "--secure", "keys"});
    const ParticipantSetup setup = MakeParticipantSetup(o);
    EXPECT_FALSE(setup.every_partition);
    EXPECT_EQ(setup.partition, "stt-host-42");
    EXPECT_EQ(o.domain, 7);
    EXPECT_EQ(o.secure, "keys");
  }
}

TEST(ParticipantOptions, RefuseEveryPartitionToAPublishingProcess) {
  ParticipantOptions o;
  Parse(o, PartitionChoice::kOne, {"--partition", "*"});
  EXPECT_THROW(MakeParticipantSetup(o), ConfigError);
}

TEST(ParticipantOptions, RefuseAWildcardPartitionToEitherKind) {
  for (PartitionChoice choice : {PartitionChoice::kOne, PartitionChoice::kOneOrEvery}) {
    for (const char* partition : {"run*", "r?n", "[ab]", "a\\b"}) {
      ParticipantOptions o;
      Parse(o, choice, {"--partition", partition});
      EXPECT_THROW(MakeParticipantSetup(o), ConfigError) << partition;
    }
  }
}

TEST(ParticipantOptions, RefuseADomainOutside0To232) {
  ParticipantOptions o;
  EXPECT_THROW(Parse(o, PartitionChoice::kOneOrEvery, {"--domain", "233"}), CLI::ValidationError);
  EXPECT_THROW(Parse(o, PartitionChoice::kOne, {"--domain", "-1"}), CLI::ParseError);
}

}  // namespace
