// stt-record: records topics of a running stack into a ROS 2 bag (rosbag2 sqlite3 layout),
// generically. A DomainParticipantListener sees every writer (and reader) announced in the
// domain with its topic name, type name and QoS; for each topic that passes the filters the
// recorder registers a raw-payload type under the discovered type name and creates a reader
// matching the writer's reliability and durability (KEEP_ALL). No per-type code: a topic added
// later is recorded without a rebuild, its definition looked up by type name in the IDL folders.
// The DDS listener only copies the payload into a queue; one writer thread owns SQLite and
// commits a batch every --batch messages or --batch-ms. Timestamps: receive time (system clock,
// ns since the epoch, as rosbag2), or --source-timestamp.
// SIGINT/SIGTERM stop it: the queue is drained, the last batch committed, metadata.yaml written.
// Exit codes: 0 recorded and closed, 2 bad option/profile/output folder, 4 DDS or storage error.
#include <ctime>
#include <iostream>
#include <memory>
#include <regex>

#include <CLI/CLI.hpp>

#include "record.hpp"
#include "stt/bag/bag.hpp"
#include "stt/cli_options.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/service.hpp"

using stt::dds::kExitConfig;

int main(int argc, char** argv) {
  stt::record::RecordOptions o;
  o.definitions = {STT_IDL_DIR};
  CLI::App app("stt-record: record topics of a running stack into a ROS 2 bag (rosbag2 sqlite3)");
  app.add_option("-o,--out", o.out, "bag folder to create (default rosbag2_<date>-<time>)");
  stt::dds::AddParticipantOptions(app, o, stt::dds::PartitionChoice::kOneOrEvery);
  app.add_option("--topics", o.topics, "record only these topics (/stt/plant_state or rt/stt/...)");
  app.add_option("-e,--regex", o.regex, "record only topics whose ROS name matches this regex");
  app.add_option("-x,--exclude", o.exclude,
                 "skip topics whose ROS name matches (regex; repeatable)");
  stt::cli::AddChecked(app, "--batch", o.batch, "messages per transaction", CLI::Range(1, 1000000));
  stt::cli::AddChecked(app, "--batch-ms", o.batch_ms, "ms at most between commits",
                       CLI::Range(1.0, 60000.0));
  app.add_option("--definitions", o.definitions, "IDL folders searched for message definitions")
      ->capture_default_str();
  app.add_flag("--source-timestamp", o.source_timestamp,
               "store the writer's source timestamp instead of the receive time");
  app.add_option("--duration", o.duration, "stop after this many s (0: at SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--ready-file", o.ready_file, "file written once the recorder is listening");
  stt::cli::AddChecked(
      app, "--receive-queue", o.receive_queue,
      "messages the receive side holds while the recorder is not scheduled (shared "
      "memory port queue, UDP receive buffer; 0: the profile's, Fast DDS's 512)",
      CLI::Range(0, 1000000));
  app.add_flag("-q,--quiet", o.quiet, "no progress line, no subscription messages");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  try {
    stt::record::TopicFilter check(o);
  } catch (const std::regex_error& e) {
    std::cerr << "stt-record: --regex/--exclude: invalid regular expression: " << e.what() << "\n";
    return kExitConfig;
  }
  if (o.out.empty()) o.out = stt::record::DefaultBagName(std::time(nullptr));
  try {
    stt::dds::PrepareParticipant(o, stt::record::kRecordNode, {}, {});
    stt::dds::ParticipantSetup setup = stt::dds::GetParticipantSetup();
    setup.receive_queue_messages = static_cast<std::uint32_t>(o.receive_queue);
    stt::dds::SetParticipantSetup(setup);
  } catch (const std::exception& e) {
    std::cerr << "stt-record: " << stt::dds::RejectionMessage(e) << "\n";
    return kExitConfig;
  }
  std::unique_ptr<stt::bag::BagWriter> bag;
  try {
    bag = std::make_unique<stt::bag::BagWriter>(o.out, o.batch, o.batch_ms);
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-record: " << e.what() << "\n";
    return kExitConfig;
  }
  stt::dds::InstallStopHandlers();
  return stt::record::Record(o, *bag);
}
