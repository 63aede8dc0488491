// stt-topic: look at the topics of a live stack, shaped like `ros2 topic` (Fast DDS 2.9 ships no
// such command line):
//   stt-topic list [-t]                 ROS 2 topic names (/stt/...), -t with their types
//   stt-topic info TOPIC                type, publisher and subscription counts
//   stt-topic echo TOPIC [--once|-n N]  samples as YAML, "---" after each (--raw: payload in hex)
//   stt-topic hz TOPIC [--window N]     average rate, min, max, std dev of the intervals
// Topics and types are learnt from discovery (the participant listener's on_publisher_discovery
// and on_subscriber_discovery), so any topic of the domain shows, including types this tool was
// not built with. echo and hz read with a type-agnostic reader under the discovered type name
// (the serialized payload as it came); echo decodes the stt_msgs types with the generated code
// and, for any other type, says so and prints the payload size.
//
// Exit codes: 0 done; 1 unknown topic (nothing discovered within --timeout); 2 bad option or DDS
// profile; 4 DDS error.
#include <iostream>

#include <CLI/CLI.hpp>

#include "stt/dds/service.hpp"
#include "topic_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"stt-topic: list, inspect, echo and time the topics of a running stack"};
  app.require_subcommand(1);
  app.fallthrough();  // --profile, --domain, --timeout also after the subcommand, as ros2 takes
                      // them
  stt::topic::TopicOptions o;
  stt::dds::AddParticipantOptions(app, o, stt::dds::PartitionChoice::kOneOrEvery);
  app.add_option("--timeout", o.timeout, "s to wait for the topic to be discovered")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  CLI::App* list = app.add_subcommand("list", "print the ROS 2 names of the discovered topics");
  list->add_flag("-t,--show-types", o.show_types, "also print each topic's type");
  list->add_option("--spin-time", o.spin_time, "s of discovery before printing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::App* info = app.add_subcommand("info", "print a topic's type and endpoint counts");
  info->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  info->add_option("--spin-time", o.spin_time,
                   "s of discovery after the topic's first endpoint, before printing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::App* echo = app.add_subcommand("echo", "print a topic's samples");
  echo->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  echo->add_flag("--once", o.once, "print one sample and exit");
  echo->add_flag("--raw", o.raw,
                 "print each serialized payload (CDR with its encapsulation header) in hex");
  echo->add_option("-n,--count", o.count, "print N samples and exit")->check(CLI::PositiveNumber);
  CLI::App* hz = app.add_subcommand("hz", "print a topic's publishing rate");
  hz->add_option("topic", o.topic, "topic name, e.g. /stt/plant_state")->required();
  hz->add_option("--window", o.window, "arrivals the statistics cover")
      ->check(CLI::Range(2, 100000000))
      ->capture_default_str();
  hz->add_option("--duration", o.duration, "s to run (default: until Ctrl-C)")
      ->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : stt::dds::kExitConfig;
  }
  try {
    stt::dds::PrepareParticipant(o, stt::topic::kTopicNode, {}, {});
  } catch (const std::exception& e) {
    std::cerr << "stt-topic: " << stt::dds::RejectionMessage(e) << "\n";
    return stt::dds::kExitConfig;
  }
  stt::dds::InstallStopHandlers();
  try {
    if (*list) return stt::topic::List(o);
    if (*info) return stt::topic::Info(o);
    if (*echo) return stt::topic::Echo(o);
    if (*hz) return stt::topic::Hz(o);
  } catch (const std::exception& e) {
    std::cerr << "stt-topic: " << e.what() << "\n";
    return stt::dds::kExitFault;
  }
  return stt::dds::kExitConfig;
}
