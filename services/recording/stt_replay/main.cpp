// stt-replay BAG: publishes a ROS 2 bag (rosbag2 sqlite3) with the recorded QoS at the recorded
// timing (--rate, --loop, --topics, --start-offset, --duration, --start-paused, --remap), the
// payloads as they were recorded (raw-payload type registered under each topic's type name, so
// a type this tool was not built with is replayed too).
// --lockstep: stands in for the plant simulator. It publishes the recorded plant state,
// obstacle measurements and sim events of step k and waits for step k's command and tube from
// fresh tracker, tube generator and controller processes, then compares them with the recorded
// ones (decoded with the generated types; tolerance --tolerance, 1e-9 by default) and reports the
// largest difference and the first differing step.
// Exit codes: 0 replayed (lockstep: equal), 2 bad option, 3 lockstep: outputs differ,
// 4 DDS fault (no match, a stage did not answer in --timeout), 5 the bag cannot be read.
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "replay.hpp"
#include "stt/bag/bag.hpp"
#include "stt/dds/service.hpp"

namespace {

using stt::bag::kExitBadBag;
using stt::dds::kExitConfig;

}  // namespace

int main(int argc, char** argv) {
  stt::replay::ReplayOptions o;
  CLI::App app(
      "stt-replay: publish a ROS 2 bag (rosbag2 sqlite3) with its recorded QoS and timing");
  app.add_option("bag", o.bag, "bag folder or .db3 file")->required();
  stt::dds::AddParticipantOptions(app, o, stt::dds::PartitionChoice::kOne);
  app.add_option("-r,--rate", o.rate, "playback speed factor")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("-l,--loop", o.loop, "replay again from the start until stopped");
  app.add_option("--topics", o.topics, "replay only these topics");
  app.add_option("--start-offset", o.start_offset, "s after the bag's start to begin at")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", o.duration, "s of the bag to replay (0: to its end)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--start-paused", o.start_paused, "wait for Enter or SIGUSR1 before publishing");
  app.add_option("--remap", o.remaps, "publish topic FROM under the name TO (FROM:=TO)");
  app.add_option("--wait-readers", o.wait_readers,
                 "wait up to this many s until every topic has a reader (0: 0.5 s for discovery)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--lockstep", o.lockstep,
               "stand in for the plant simulator: step by step, compare the stages' commands "
               "and tubes with the recorded ones");
  app.add_option("--tolerance", o.tolerance, "lockstep: largest accepted difference")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--timeout", o.timeout, "lockstep: s to wait for a step's command and tube")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--match-timeout", o.match_timeout, "lockstep: s to wait for the stages")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("-q,--quiet", o.quiet, "no progress line");
  try {
    app.parse(argc, argv);
    try {
      stt::replay::ParseRemaps(o.remaps);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--remap", e.what());
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  if (const std::string conflicts = stt::replay::LockstepConflicts(o);
      o.lockstep && !conflicts.empty()) {
    std::cerr << "stt-replay: " << conflicts << "\n";
    return kExitConfig;
  }
  std::unique_ptr<stt::bag::BagReader> bag;
  try {
    bag = std::make_unique<stt::bag::BagReader>(o.bag);
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-replay: " << e.what() << "\n";
    return kExitBadBag;
  }
  try {
    stt::dds::PrepareParticipant(o, stt::replay::kReplayNode, {}, {});
  } catch (const std::exception& e) {
    std::cerr << "stt-replay: " << stt::dds::RejectionMessage(e) << "\n";
    return kExitConfig;
  }
  stt::dds::InstallStopHandlers();
  stt::replay::InstallResumeHandler();
  try {
    return stt::replay::Replay(o, *bag);
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-replay: " << e.what() << "\n";
    return kExitBadBag;
  }
}
