// A participant that tries to drive the robot: it publishes rt/stt/command (the values of
// --tau on every axis, seq counting from 0 every 2 ms) and reads rt/stt/plant_state for
// --seconds, then prints what it achieved as key=value lines:
//   writer_created        1 when DDS let it create the command writer (0: access control said no)
//   max_matched_readers   most plant command readers its writer matched at once
//   commands_written      samples its writer accepted
//   plant_states_received plant states its reader received
//   remote_endpoints      remote writers/readers its participant discovered (SEDP)
//   remote_participants   remote participants its participant discovered (SPDP)
// Plain DDS by default (an unauthenticated participant); with --secure DIR --identity NAME it
// authenticates as NAME (DIR/NAME/cert.pem, key.pem, permissions.p7s). Exit 0 when it ran
// (whatever it achieved), 2 on bad options or files. SIGINT/SIGTERM end the run early (the
// report is still printed).
#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <iostream>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "stt/dds/participant.hpp"
#include "stt/dds/security.hpp"
#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using namespace stt::dds;

std::atomic<bool> g_stop{false};
extern "C" void OnStop(int /*signal*/) { g_stop.store(true); }

// Counts what discovery tells this participant about the others.
class DiscoveryCounter : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant* /*participant*/,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      ++participants;
    }
  }
  // Fast DDS also reports the participant's own endpoints: only other participants' count.
  void on_subscriber_discovery(fdds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER &&
        info.info.guid().guidPrefix != participant->guid().guidPrefix) {
      ++endpoints;
      std::cerr << "discovered reader of '" << info.info.topicName() << "'" << std::endl;
    }
  }
  void on_publisher_discovery(fdds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER &&
        info.info.guid().guidPrefix != participant->guid().guidPrefix) {
      ++endpoints;
      std::cerr << "discovered writer of '" << info.info.topicName() << "'" << std::endl;
    }
  }
  std::atomic<int> participants{0};
  std::atomic<int> endpoints{0};
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tries to publish rt/stt/command and read rt/stt/plant_state (security tests)",
               "stt-test-publisher"};
  std::string profile, secure, identity = "stt-test-publisher";
  int domain = 0, dimension = 2;
  double seconds = 5.0, tau = 0.25;
  app.add_option("--profile", profile, "Fast DDS XML profile file")->required();
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--secure", secure, "DDS-Security folder (make-keys.sh); default: plain DDS");
  app.add_option("--identity", identity, "identity in the --secure folder")->capture_default_str();
  app.add_option("--seconds", seconds, "s to run")->check(CLI::PositiveNumber);
  app.add_option("--dimension", dimension, "command size")->check(CLI::Range(1, 3));
  app.add_option("--tau", tau, "N or N m on every axis");
  CLI11_PARSE(app, argc, argv);

  const std::string command_profile = QosProfileName(kCommandTopic, false, Endpoint::kWriter);
  const std::string state_profile = QosProfileName(kPlantStateTopic, false, Endpoint::kReader);
  try {
    LoadProfiles(profile, {command_profile}, {state_profile});
    if (!secure.empty()) {
      const SecurityFiles files = SecurityFilesFor(secure, identity);
      CheckSecurityFiles(files, std::time(nullptr));
      EnableSecurity(files);
    }
  } catch (const ConfigError& e) {
    std::cerr << "stt-test-publisher: " << e.what() << std::endl;
    return 2;
  }

  DiscoveryCounter discovery;
  Participant participant(identity, domain);
  participant.get()->set_listener(&discovery);
  using CommandWriter = Writer<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType>;
  using StateReader = Reader<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType>;
  std::unique_ptr<CommandWriter> writer;
  try {
    writer = std::make_unique<CommandWriter>(participant, kCommandTopic, command_profile);
  } catch (const DdsError& e) {
    std::cerr << "stt-test-publisher: " << e.what() << std::endl;
  }
  std::unique_ptr<StateReader> reader;
  try {
    reader = std::make_unique<StateReader>(participant, kPlantStateTopic, state_profile,
                                           StateReader::Mode::kQueue);
  } catch (const DdsError& e) {
    std::cerr << "stt-test-publisher: " << e.what() << std::endl;
  }
  std::cout << "READY stt-test-publisher" << std::endl;

  int max_matched = 0;
  long written = 0, received = 0;
  stt_msgs::msg::Command command;
  command.source_id(identity);
  command.header().frame_id(
      stt::dds::kWorldFrame);  // as the controller sends it: only security may stop it
  command.tau(std::vector<double>(static_cast<std::size_t>(dimension), tau));
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(seconds));
  std::signal(SIGINT, OnStop);
  std::signal(SIGTERM, OnStop);
  for (std::int64_t seq = 0; std::chrono::steady_clock::now() < end && !g_stop.load(); ++seq) {
    if (writer) {
      max_matched = std::max(max_matched, writer->matched());
      command.seq(seq % 100000);
      if (writer->matched() > 0 && writer->write(command)) ++written;
    }
    if (reader) {
      stt_msgs::msg::PlantState state;
      while (reader->take(state)) ++received;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  participant.get()->set_listener(nullptr);
  std::cout << "writer_created=" << (writer ? 1 : 0) << "\n"
            << "max_matched_readers=" << max_matched << "\n"
            << "commands_written=" << written << "\n"
            << "plant_states_received=" << received << "\n"
            << "remote_endpoints=" << discovery.endpoints.load() << "\n"
            << "remote_participants=" << discovery.participants.load() << std::endl;
  return 0;
}
