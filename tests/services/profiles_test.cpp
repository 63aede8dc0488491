// The shipped transport profile files load with the one endpoint QoS file
// (deploy/profiles/endpoints.xml) and define the participant profile, every endpoint profile the
// services ask for resolves, to the same QoS whichever transport file is loaded; a participant
// made from the default profile talks to itself on loopback. Each case runs in a child process
// (death-test style) because a profile can be loaded only once per process.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLParser.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastrtps/xmlparser/XMLTree.h>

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

// Every endpoint profile name the services use (both clock modes; the mode-free names twice).
std::set<std::string> ServiceProfileNames(Endpoint endpoint) {
  std::set<std::string> names;
  for (bool rt : {false, true}) {
    for (const char* t : kTopics) names.insert(QosProfileName(t, rt, endpoint));
  }
  return names;
}

// Every shipped transport profile: each XML file of deploy/profiles but the endpoint file.
std::vector<std::string> ShippedTransportProfiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(Profile(""))) {
    if (entry.path().extension() == ".xml" && entry.path().filename() != "endpoints.xml") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void LoadAll(const std::string& file) {
  const std::set<std::string> w = ServiceProfileNames(Endpoint::kWriter);
  const std::set<std::string> r = ServiceProfileNames(Endpoint::kReader);
  const std::vector<std::string> writers(w.begin(), w.end()), readers(r.begin(), r.end());
  try {
    LoadProfiles(file, writers, readers);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(1);
  }
  std::exit(0);
}

namespace xml = eprosima::fastrtps::xmlparser;
using eprosima::fastrtps::PublisherAttributes;
using eprosima::fastrtps::SubscriberAttributes;

// The endpoint profiles of `file` as parsed on their own (XMLParser, not the profile manager:
// nothing is registered), by profile name.
struct ParsedEndpoints {
  std::map<std::string, PublisherAttributes> writers;
  std::map<std::string, SubscriberAttributes> readers;
  int participants = 0;  // participant profiles in the file
};
ParsedEndpoints ParseEndpointFile(const std::string& file) {
  xml::up_base_node_t root;
  if (xml::XMLParser::loadXML(file, root) != xml::XMLP_ret::XML_OK || !root) {
    std::fprintf(stderr, "cannot parse %s\n", file.c_str());
    std::exit(10);
  }
  ParsedEndpoints out;
  std::vector<xml::BaseNode*> open{root.get()};
  while (!open.empty()) {
    xml::BaseNode* node = open.back();
    open.pop_back();
    for (auto& child : node->getChildren()) open.push_back(child.get());
    if (node->getType() == xml::NodeType::PUBLISHER) {
      auto* data = static_cast<xml::node_publisher_t*>(node);
      out.writers[data->getAttributes().at("profile_name")] = *data->get();
    } else if (node->getType() == xml::NodeType::SUBSCRIBER) {
      auto* data = static_cast<xml::node_subscriber_t*>(node);
      out.readers[data->getAttributes().at("profile_name")] = *data->get();
    } else if (node->getType() == xml::NodeType::PARTICIPANT) {
      ++out.participants;
    }
  }
  return out;
}

// The names whose profile the manager resolves (`fill`) differently from `declared`, or not at
// all, each after a space.
template <class Attributes, class Fill>
std::string Differing(const std::set<std::string>& names,
                      const std::map<std::string, Attributes>& declared, Fill fill) {
  std::string out;
  for (const std::string& name : names) {
    Attributes resolved;
    const auto it = declared.find(name);
    if (it == declared.end() || fill(name, resolved) != xml::XMLP_ret::XML_OK ||
        !(resolved == it->second)) {
      out += " " + name;
    }
  }
  return out;
}

// Loads `transport` as every service does (LoadProfiles: the endpoint file and the transport
// file) and compares the QoS every service endpoint profile then resolves to with the endpoint
// file's own declaration, attribute for attribute (PublisherAttributes::operator==: topic,
// history, QoS policies, protocol times, locators, memory policy, properties). Exit 0 when all
// agree; 1 with the differing names on stderr.
void ResolvesToTheEndpointFile(const std::string& transport) {
  try {
    LoadProfiles(transport, {}, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
  const ParsedEndpoints declared = ParseEndpointFile(EndpointProfilePath());
  const std::string differing =
      Differing(ServiceProfileNames(Endpoint::kWriter), declared.writers,
                [](const std::string& name, PublisherAttributes& a) {
                  return xml::XMLProfileManager::fillPublisherAttributes(name, a, false);
                }) +
      Differing(ServiceProfileNames(Endpoint::kReader), declared.readers,
                [](const std::string& name, SubscriberAttributes& a) {
                  return xml::XMLProfileManager::fillSubscriberAttributes(name, a, false);
                });
  if (!differing.empty()) {
    std::fprintf(stderr, "%s: endpoints not as in %s:%s\n", transport.c_str(),
                 EndpointProfilePath().c_str(), differing.c_str());
    std::exit(1);
  }
  std::exit(0);
}

// The endpoint file alone: exactly the profiles the services use, and no participant profile.
void EndpointFileHoldsExactlyTheServiceProfiles() {
  const ParsedEndpoints declared = ParseEndpointFile(EndpointProfilePath());
  std::set<std::string> writers, readers;
  for (const auto& [name, attributes] : declared.writers) writers.insert(name);
  for (const auto& [name, attributes] : declared.readers) readers.insert(name);
  if (writers != ServiceProfileNames(Endpoint::kWriter) ||
      readers != ServiceProfileNames(Endpoint::kReader) || declared.participants != 0) {
    std::fprintf(stderr, "%s: %zu writer, %zu reader, %d participant profiles\n",
                 EndpointProfilePath().c_str(), writers.size(), readers.size(),
                 declared.participants);
    std::exit(1);
  }
  std::exit(0);
}

class Profiles : public ::testing::Test {
 protected:
  void SetUp() override {
    ::testing::FLAGS_gtest_death_test_style = "threadsafe";
    ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    ::unsetenv("STT_DDS_ENDPOINT_PROFILE");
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
TEST_F(Profiles, LossyUdpDefinesEverything) {
  EXPECT_EXIT(LoadAll(Profile("lossy_udp.xml")), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, EndpointFileDefinesExactlyTheServicesProfilesAndNoParticipant) {
  EXPECT_EQ(EndpointProfilePath(), Profile("endpoints.xml"));
  EXPECT_EXIT(EndpointFileHoldsExactlyTheServiceProfiles(), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, EveryShippedTransportProfileGivesEachEndpointTheSameQos) {
  const std::vector<std::string> transports = ShippedTransportProfiles();
  ASSERT_GE(transports.size(), 5u);
  for (const std::string& file : transports) {
    SCOPED_TRACE(file);
    EXPECT_EXIT(ResolvesToTheEndpointFile(file), ::testing::ExitedWithCode(0), "");
  }
}
TEST_F(Profiles, TheEndpointFileIsNoTransportProfile) {
  EXPECT_EXIT(LoadAll(Profile("endpoints.xml")), ::testing::ExitedWithCode(1),
              "is the endpoint QoS file");
}
TEST_F(Profiles, ATransportFileWithAnEndpointProfileIsRefused) {
  EXPECT_EXIT(LoadAll(std::string(STT_SOURCE_DIR) +
                      "/tests/services/data/transport_with_endpoint_profile.xml"),
              ::testing::ExitedWithCode(1),
              "defines the endpoint profile data_writer 'stt.tube.lockstep.writer'");
}
TEST_F(Profiles, MissingEndpointFileIsAClearError) {
  ::setenv("STT_DDS_ENDPOINT_PROFILE", "/nonexistent/endpoints.xml", 1);
  EXPECT_EXIT(LoadAll(Profile("loopback.xml")), ::testing::ExitedWithCode(1),
              "/nonexistent/endpoints.xml.*does not exist");
  ::unsetenv("STT_DDS_ENDPOINT_PROFILE");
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

// The lossy test transport's repair timing: the reliable endpoints of a participant made while it
// is on heartbeat every 2 ms and answer at once; without it they keep the profile's (Fast DDS's
// defaults: heartbeat 3 s). Exit 0 when the QoS is as expected for `lossy`.
void ReliableTimingFollowsTheLossyTransport(bool lossy, int domain) {
  try {
    LoadProfiles(Profile("lossy_udp.xml"), {}, {});
    ParticipantSetup setup;
    setup.lossy_udp_drop_percent = lossy ? 0 : -1;
    SetParticipantSetup(setup);
    Participant p("stt-profiles-test", domain);
    const auto writer = p.writer_qos(QosProfileName(kTubeTopic, false, Endpoint::kWriter));
    const auto reader = p.reader_qos(QosProfileName(kTubeTopic, false, Endpoint::kReader));
    const auto& heartbeat = writer.reliable_writer_qos().times.heartbeatPeriod;
    const auto& response = reader.reliable_reader_qos().times.heartbeatResponseDelay;
    const bool fast = heartbeat.seconds == 0 && heartbeat.nanosec == 2000000 &&
                      writer.reliable_writer_qos().times.nackResponseDelay.nanosec == 0 &&
                      response.seconds == 0 && response.nanosec == 0;
    if (fast != lossy) {
      std::fprintf(stderr, "heartbeat %d s %u ns, response %d s %u ns\n", heartbeat.seconds,
                   heartbeat.nanosec, response.seconds, response.nanosec);
      std::exit(1);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
  std::exit(0);
}

TEST_F(Profiles, ReliableEndpointsRepairFastOnlyOverTheLossyTestTransport) {
  EXPECT_EXIT(ReliableTimingFollowsTheLossyTransport(true, 74), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(ReliableTimingFollowsTheLossyTransport(false, 74), ::testing::ExitedWithCode(0), "");
}

TEST_F(Profiles, LoopbackParticipantTalksToItself) {
  EXPECT_EXIT(TalkToSelf(Profile("loopback.xml"), 71), ::testing::ExitedWithCode(0), "");
}
TEST_F(Profiles, ShmOnlyParticipantTalksToItself) {
  EXPECT_EXIT(TalkToSelf(Profile("shm_only.xml"), 72), ::testing::ExitedWithCode(0), "");
}

}  // namespace
