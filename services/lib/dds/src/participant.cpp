#include "stt/dds/participant.hpp"

#include <sys/stat.h>

#include <cstdlib>
#include <thread>

#include <tinyxml2.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "stt/dds/security.hpp"
#include "stt/dds/topics.hpp"

namespace stt::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using eprosima::fastrtps::xmlparser::XMLP_ret;
using eprosima::fastrtps::xmlparser::XMLProfileManager;

bool IsReadableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

ParticipantSetup g_setup;  // written once before the first participant, read-only after

std::string RealPath(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (resolved == nullptr) return path;
  std::string out(resolved);
  std::free(resolved);
  return out;
}

// The lossy test transport: a reliable endpoint repairs a lost sample within a few ms instead
// of Fast DDS's defaults (heartbeat every 3 s, answers after 5 ms), which would stall a lockstep
// step for seconds. Only with ParticipantSetup::lossy_udp_drop_percent >= 0; the profiles' QoS
// (deploy/profiles/endpoints.xml) is otherwise used as loaded.
void TuneForLossyTransport(fdds::DataWriterQos& qos) {
  if (g_setup.lossy_udp_drop_percent < 0 ||
      qos.reliability().kind != fdds::RELIABLE_RELIABILITY_QOS) {
    return;
  }
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 2000000);
  qos.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
}
void TuneForLossyTransport(fdds::DataReaderQos& qos) {
  if (g_setup.lossy_udp_drop_percent < 0 ||
      qos.reliability().kind != fdds::RELIABLE_RELIABILITY_QOS) {
    return;
  }
  qos.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
}

// The first endpoint profile (data_writer, data_reader or their old names publisher,
// subscriber) that the profile file `path` defines, as "data_writer 'name'"; "" when none (also
// for a file tinyxml2 cannot parse: Fast DDS reports that when it loads the file). Fast DDS keeps
// the first of two profiles of one name and only logs the second, so a transport file that
// carried endpoint profiles would silently win or lose depending on the load order.
std::string FirstEndpointProfile(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) return "";
  std::vector<const tinyxml2::XMLElement*> lists;
  if (std::string(root->Name()) == "profiles") lists.push_back(root);
  for (const tinyxml2::XMLElement* e = root->FirstChildElement("profiles"); e != nullptr;
       e = e->NextSiblingElement("profiles")) {
    lists.push_back(e);
  }
  for (const tinyxml2::XMLElement* list : lists) {
    for (const tinyxml2::XMLElement* e = list->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string kind = e->Name();
      if (kind == "data_writer" || kind == "data_reader" || kind == "publisher" ||
          kind == "subscriber") {
        const char* name = e->Attribute("profile_name");
        return kind + " '" + (name != nullptr ? name : "") + "'";
      }
    }
  }
  return "";
}

// The QoS of endpoint profile `profile` (`get`: the publisher's or subscriber's lookup), tuned
// for the lossy test transport when it is on. Throws ConfigError for an unknown profile.
template <class Qos, class Get>
Qos QosOfProfile(Get get, const std::string& profile, const char* end) {
  Qos qos;
  if (get(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError(std::string(end) + " profile '" + profile + "' is not defined");
  }
  TuneForLossyTransport(qos);
  return qos;
}

}  // namespace

std::string QosProfileName(const std::string& topic, bool realtime, Endpoint endpoint) {
  std::string key = topic;
  const std::string prefix = "rt/stt/";
  if (key.rfind(prefix, 0) == 0) key = key.substr(prefix.size());
  if (topic == kCmdVelTopic || topic == kOdomTopic) key = topic.substr(3);  // without "rt/"
  const char* end = endpoint == Endpoint::kWriter ? "writer" : "reader";
  if (topic == kSimEventsTopic || topic == kHealthTopic || topic == kRunControlTopic ||
      topic == kTubeCheckpointTopic || topic == kCmdVelTopic || topic == kOdomTopic)
    return "stt." + key + "." + end;
  return "stt." + key + (realtime ? ".realtime." : ".lockstep.") + end;
}

std::string EndpointProfilePath() {
  if (const char* env = std::getenv("STT_DDS_ENDPOINT_PROFILE"); env != nullptr && *env != '\0') {
    return env;
  }
#ifdef STT_ENDPOINT_PROFILE
  return STT_ENDPOINT_PROFILE;
#else
  return "deploy/profiles/endpoints.xml";
#endif
}

void LoadProfiles(const std::string& path, const std::vector<std::string>& writer_profiles,
                  const std::vector<std::string>& reader_profiles) {
  if (path.empty()) throw ConfigError("--profile: no DDS profile file given");
  if (!IsReadableFile(path)) {
    throw ConfigError("--profile: DDS profile file '" + path + "' does not exist or is not a file");
  }
  const std::string endpoints = EndpointProfilePath();
  if (!IsReadableFile(endpoints)) {
    throw ConfigError("endpoint QoS file '" + endpoints +
                      "' (STT_DDS_ENDPOINT_PROFILE or the build's deploy/profiles/endpoints.xml) "
                      "does not exist or is not a file");
  }
  if (RealPath(path) == RealPath(endpoints)) {
    throw ConfigError("--profile: '" + path +
                      "' is the endpoint QoS file; --profile takes a transport profile "
                      "(deploy/profiles/loopback.xml, shm_only.xml, ...)");
  }
  if (const std::string endpoint = FirstEndpointProfile(path); !endpoint.empty()) {
    throw ConfigError("--profile: '" + path + "' defines the endpoint profile " + endpoint +
                      "; a transport profile holds only transports and the participant, every "
                      "endpoint's QoS is in '" +
                      endpoints + "'");
  }
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  // The factory's own defaults (DEFAULT_FASTRTPS_PROFILES.xml, FASTRTPS_DEFAULT_PROFILES_FILE)
  // are loaded first so that they never override ours later; the same file twice would be an
  // error (duplicate profile names), so a file already loaded that way is not loaded again.
  factory->load_profiles();
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  auto loaded_already = [env](const std::string& file) {
    return env != nullptr && RealPath(env) == RealPath(file);
  };
  if (!loaded_already(endpoints) &&
      factory->load_XML_profiles_file(endpoints) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError("endpoint QoS file '" + endpoints +
                      "' could not be loaded (XML syntax or schema error; Fast DDS logs the "
                      "line)");
  }
  if (!loaded_already(path) && factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw ConfigError("--profile: DDS profile file '" + path +
                      "' could not be loaded (XML syntax or schema error; Fast DDS logs the "
                      "line)");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw ConfigError("--profile: '" + path + "' defines no participant profile '" +
                      std::string(kParticipantProfile) + "'");
  }
  for (const std::string& name : writer_profiles) {
    eprosima::fastrtps::PublisherAttributes attributes;
    if (XMLProfileManager::fillPublisherAttributes(name, attributes, false) != XMLP_ret::XML_OK) {
      throw ConfigError("endpoint QoS file '" + endpoints + "' defines no data_writer profile '" +
                        name + "'");
    }
  }
  for (const std::string& name : reader_profiles) {
    eprosima::fastrtps::SubscriberAttributes attributes;
    if (XMLProfileManager::fillSubscriberAttributes(name, attributes, false) != XMLP_ret::XML_OK) {
      throw ConfigError("endpoint QoS file '" + endpoints + "' defines no data_reader profile '" +
                        name + "'");
    }
  }
}

void CheckParticipantSetup(const ParticipantSetup& setup) {
  if (setup.every_partition && !setup.partition.empty()) {
    throw ConfigError("--partition: every partition and '" + setup.partition + "' at once");
  }
  if (setup.partition.find_first_of("*?[]\\") != std::string::npos) {
    throw ConfigError("--partition: '" + setup.partition +
                      "' holds a DDS wildcard character (* ? [ ] \\), it would match other "
                      "runs' partitions");
  }
  if (!(setup.writer_silence_s > 0.0 && setup.writer_silence_s <= 3600.0)) {
    throw ConfigError("writer silence " + std::to_string(setup.writer_silence_s) +
                      " s (--stale in realtime) is outside (0, 3600]");
  }
  if (setup.lossy_udp_drop_percent < -1 || setup.lossy_udp_drop_percent > 100) {
    throw ConfigError("lossy UDP drop percentage " + std::to_string(setup.lossy_udp_drop_percent) +
                      " is outside 0..100");
  }
}

void SetParticipantSetup(const ParticipantSetup& setup) {
  CheckParticipantSetup(setup);
  g_setup = setup;
}

const ParticipantSetup& GetParticipantSetup() { return g_setup; }

int LossyDropPercentFromEnvironment() {
  const char* value = std::getenv("STT_DDS_LOSSY_UDP_DROP_PERCENT");
  if (value == nullptr || *value == '\0') return -1;
  char* end = nullptr;
  const long percent = std::strtol(value, &end, 10);
  if (*end != '\0' || percent < 0 || percent > 100) {
    throw ConfigError("STT_DDS_LOSSY_UDP_DROP_PERCENT = '" + std::string(value) +
                      "': expected an integer percentage in 0..100");
  }
  return static_cast<int>(percent);
}

Participant::Participant(const std::string& name, int domain,
                         fdds::DomainParticipantListener* discovery)
    : Participant(name, domain, g_setup.partition, discovery) {}

Participant::Participant(const std::string& name, int domain, const std::string& partition,
                         fdds::DomainParticipantListener* discovery)
    : name_(name) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("participant: profile '" + std::string(kParticipantProfile) +
                   "' is not loaded (call LoadProfiles first)");
  }
  qos.name(name);
  // DDS-Security (--secure): the files were checked before (CheckSecurityFiles); with them the
  // participant authenticates, encrypts and is refused by (and refuses) everyone else.
  if (const std::optional<SecurityFiles> security = detail::EnabledSecurity()) {
    for (const auto& [key, value] : SecurityProperties(*security)) {
      qos.properties().properties().emplace_back(key, value);
    }
  }
  if (g_setup.receive_queue_messages > 0) {
    // Copies of the profile's descriptors (the profile's own objects stay as loaded).
    for (auto& transport : qos.transport().user_transports) {
      if (auto shm =
              std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(
                  transport)) {
        auto bigger = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(*shm);
        bigger->port_queue_capacity(g_setup.receive_queue_messages);
        transport = bigger;
      } else if (auto udp =
                     std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
                         transport)) {
        auto bigger = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
        bigger->receiveBufferSize = g_setup.receive_queue_messages * kReceiveBytesPerMessage;
        transport = bigger;
      }
    }
  }
  if (g_setup.lossy_udp_drop_percent >= 0) {
    // The lossy-network tests: UDP only (no shared memory, which would bypass the loss), through
    // the test transport; the profile's locators (127.0.0.1) stay.
    auto udp = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
    udp->dropDataMessagesPercentage = static_cast<std::uint8_t>(g_setup.lossy_udp_drop_percent);
    udp->interfaceWhiteList = {"127.0.0.1"};
    udp->maxInitialPeersRange = 32;  // as deploy/profiles/loopback.xml
    qos.transport().user_transports.clear();
    qos.transport().user_transports.push_back(udp);
    qos.transport().use_builtin_transports = false;
  }
  // Discovery callbacks are not governed by the status mask: none keeps the listener to them.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain), qos, discovery,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("participant: could not create '" + name + "' in domain " +
                   std::to_string(domain) + " from profile '" + kParticipantProfile + "'");
  }
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (g_setup.every_partition) {
    // "*" matches every named partition, "" the default one (an endpoint without partition).
    for (const char* p : {"", "*"}) {
      publisher_qos.partition().push_back(p);
      subscriber_qos.partition().push_back(p);
    }
  } else if (!partition.empty()) {
    publisher_qos.partition().push_back(partition.c_str());
    subscriber_qos.partition().push_back(partition.c_str());
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  if (publisher_ == nullptr) {
    factory->delete_participant(participant_);
    throw DdsError("publisher: could not create the publisher of '" + name + "'");
  }
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("subscriber: could not create the subscriber of '" + name + "'");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name,
                                const std::function<fdds::TopicDataType*()>& make_type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  fdds::TypeSupport type(make_type());
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("type: could not register '" + type_name + "' for topic '" + name + "'");
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("topic: could not create '" + name + "' of type '" + type_name + "'");
  }
  topics_.emplace(name, topic);
  return topic;
}

fdds::DataWriter* Participant::create_writer(fdds::Topic* topic, const std::string& profile) {
  return create_writer(topic, writer_qos(profile));
}

fdds::DataReader* Participant::create_reader(fdds::Topic* topic, const std::string& profile,
                                             fdds::DataReaderListener* listener) {
  return create_reader(topic, reader_qos(profile), listener);
}

fdds::DataWriterQos Participant::writer_qos(const std::string& profile) const {
  return QosOfProfile<fdds::DataWriterQos>(
      [this](const std::string& name, fdds::DataWriterQos& qos) {
        return publisher_->get_datawriter_qos_from_profile(name, qos);
      },
      profile, "writer");
}

fdds::DataReaderQos Participant::reader_qos(const std::string& profile) const {
  return QosOfProfile<fdds::DataReaderQos>(
      [this](const std::string& name, fdds::DataReaderQos& qos) {
        return subscriber_->get_datareader_qos_from_profile(name, qos);
      },
      profile, "reader");
}

fdds::DataWriter* Participant::create_writer(fdds::Topic* topic, const fdds::DataWriterQos& qos) {
  fdds::DataWriter* writer = publisher_->create_datawriter(topic, qos);
  if (writer == nullptr) {
    throw DdsError("data writer: could not create the writer of '" + topic->get_name() +
                   "' (type " + topic->get_type_name() + ")");
  }
  return writer;
}

fdds::DataReader* Participant::create_reader(fdds::Topic* topic, const fdds::DataReaderQos& qos,
                                             fdds::DataReaderListener* listener,
                                             const fdds::StatusMask& mask) {
  fdds::DataReader* reader = subscriber_->create_datareader(topic, qos, listener, mask);
  if (reader == nullptr) {
    throw DdsError("data reader: could not create the reader of '" + topic->get_name() +
                   "' (type " + topic->get_type_name() + ")");
  }
  return reader;
}

std::string WaitForMatches(const std::vector<MatchRequirement>& requirements, double timeout_s,
                           const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  for (;;) {
    std::string missing;
    for (const MatchRequirement& r : requirements) {
      const int have = r.endpoint->matched();
      if (have < r.count) {
        if (!missing.empty()) missing += "; ";
        missing += r.endpoint->description() + ": " + std::to_string(have) + " of " +
                   std::to_string(r.count) + " matched";
      }
    }
    if (missing.empty()) return "";
    if (stop.load()) return "stopped while waiting: " + missing;
    if (std::chrono::steady_clock::now() >= deadline) return "matching timed out: " + missing;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace stt::dds
