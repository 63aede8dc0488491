// Test tool with a type defined only in the test (Probe.idl):
//   stt_bag_probe pub DOMAIN COUNT   waits for a reader, publishes COUNT samples at 200 Hz on
//                                    rt/stt_test/probe (reliable, volatile), waits for acks
//   stt_bag_probe sub DOMAIN COUNT   prints "seq,value,note" of every sample until COUNT arrived
//                                    or 20 s passed; exit 0 only when all COUNT arrived
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "ProbePubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: stt_bag_probe pub|sub DOMAIN COUNT\n";
    return 2;
  }
  const std::string mode = argv[1];
  const int domain = std::stoi(argv[2]);
  const int count = std::stoi(argv[3]);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(static_cast<fdds::DomainId_t>(domain),
                                                           fdds::PARTICIPANT_QOS_DEFAULT);
  if (p == nullptr) return 4;
  fdds::TypeSupport type(new stt_test::msg::ProbePubSubType());
  type.register_type(p);
  fdds::Topic* topic =
      p->create_topic("rt/stt_test/probe", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  int rc = 0;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (mode == "pub") {
    fdds::DataWriterQos qos;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    fdds::DataWriter* w =
        p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(topic, qos);
    fdds::PublicationMatchedStatus st;
    for (w->get_publication_matched_status(st); st.current_count < 1 && elapsed() < 20;
         w->get_publication_matched_status(st)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (st.current_count < 1) rc = 4;
    for (int i = 0; i < count && rc == 0; ++i) {
      stt_test::msg::Probe m;
      m.seq(i);
      m.value(i * 0.5 + 0.25);
      m.note("probe " + std::to_string(i));
      if (!w->write(&m)) rc = 4;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) != ReturnCode::RETCODE_OK)
      rc = 4;
  } else {
    fdds::DataReaderQos qos;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    fdds::DataReader* r =
        p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
    std::printf("READY\n");
    std::fflush(stdout);
    int got = 0;
    while (got < count && elapsed() < 20) {
      r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
      stt_test::msg::Probe m;
      fdds::SampleInfo info;
      while (r->take_next_sample(&m, &info) == ReturnCode::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::printf("%lld,%.17g,%s\n", static_cast<long long>(m.seq()), m.value(),
                    m.note().c_str());
        ++got;
      }
    }
    std::fflush(stdout);
    rc = got == count ? 0 : 1;
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  return rc;
}
