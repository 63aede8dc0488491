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
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include <CLI/CLI.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "stt/bag/bag.hpp"
#include "stt/bag/dds_qos.hpp"
#include "stt/bag/raw_type.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/exit_codes.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

using stt::dds::kExitConfig;
using stt::dds::kExitFault;
using stt::dds::kExitOk;
constexpr int kExitDiffer = stt::Code(stt::ToolExit::kNotMet);
constexpr int kExitBadBag = stt::Code(stt::ToolExit::kBadBag);
// The process's DDS-Security identity (DIR/stt-replay with --secure) and participant name.
constexpr const char* kNode = "stt-replay";

std::atomic<bool> g_resume{false};
extern "C" void OnResumeSignal(int /*signal*/) { g_resume.store(true); }

struct Options : stt::dds::ParticipantOptions {
  std::string bag;
  double rate = 1.0;
  bool loop = false;
  std::vector<std::string> topics;
  double start_offset = 0.0;
  double duration = 0.0;
  bool start_paused = false;
  std::vector<std::string> remaps;
  bool lockstep = false;
  double tolerance = 1e-9;
  double timeout = 5.0;
  double match_timeout = 30.0;
  double wait_readers = 0.0;
  bool quiet = false;
};

template <class M, class PubSub>
bool Decode(const std::vector<std::uint8_t>& bytes, M& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  PubSub type;
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {
    return false;  // a truncated payload makes Fast CDR throw
  }
}

// Largest difference between two decoded messages, field by field; non-numeric or length
// mismatches count as infinite. `field` names the worst field.
struct Diff {
  double max = 0.0;
  std::string field;
  void num(const char* name, double a, double b) {
    double d = 0.0;
    if (std::isnan(a) || std::isnan(b)) {
      d = std::isnan(a) && std::isnan(b) ? 0.0 : INFINITY;
    } else if (a != b) {
      d = std::isinf(a) || std::isinf(b) ? INFINITY : std::fabs(a - b);
    }
    if (d > max || (field.empty() && d > 0)) {
      max = d;
      field = name;
    }
  }
  void vec(const char* name, const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return num(name, 0.0, INFINITY);
    for (std::size_t i = 0; i < a.size(); ++i) num(name, a[i], b[i]);
  }
  void exact(const char* name, bool equal) {
    if (!equal) num(name, 0.0, INFINITY);
  }
};

Diff Compare(const stt_msgs::msg::Command& a, const stt_msgs::msg::Command& b) {
  Diff d;
  d.exact("seq", a.seq() == b.seq());
  d.num("t", a.t(), b.t());
  d.vec("tau", a.tau(), b.tau());
  d.num("e1", a.e1(), b.e1());
  d.vec("v_r", a.v_r(), b.v_r());
  d.vec("e_v", a.e_v(), b.e_v());
  d.vec("rho_v", a.rho_v(), b.rho_v());
  d.vec("eps_v", a.eps_v(), b.eps_v());
  d.exact("flags", a.flags() == b.flags());
  return d;
}

Diff Compare(const stt_msgs::msg::Tube& a, const stt_msgs::msg::Tube& b) {
  Diff d;
  d.exact("seq", a.seq() == b.seq());
  d.num("t", a.t(), b.t());
  d.vec("center", a.center(), b.center());
  d.vec("center_rate", a.center_rate(), b.center_rate());
  d.num("radius", a.radius(), b.radius());
  d.num("radius_rate", a.radius_rate(), b.radius_rate());
  d.exact("mode", a.mode() == b.mode());
  d.exact("nearest_obstacle", a.nearest_obstacle() == b.nearest_obstacle());
  d.num("nearest_distance", a.nearest_distance(), b.nearest_distance());
  d.exact("reached", a.reached() == b.reached());
  d.exact("merges", a.merges() == b.merges());
  d.exact("acting_sets", a.acting_sets() == b.acting_sets());
  d.exact("crowded", a.crowded() == b.crowded());
  d.exact("lambda_clamped", a.lambda_clamped() == b.lambda_clamped());
  return d;
}

// --remap FROM:=TO (ROS names).
std::map<std::string, std::string> ParseRemaps(const std::vector<std::string>& remaps) {
  std::map<std::string, std::string> out;
  for (const std::string& r : remaps) {
    const auto pos = r.find(":=");
    if (pos == std::string::npos || pos == 0 || pos + 2 >= r.size()) {
      throw CLI::ValidationError("--remap", "'" + r + "' is not FROM:=TO");
    }
    out[stt::bag::RosTopicName(stt::bag::DdsTopicName(r.substr(0, pos)))] =
        stt::bag::RosTopicName(stt::bag::DdsTopicName(r.substr(pos + 2)));
  }
  return out;
}

class Replayer {
 public:
  Replayer(const Options& o, const stt::bag::BagReader& bag) : o_(o), bag_(bag) {}

  int run() {
    std::set<std::string> wanted;
    for (const std::string& t : o_.topics) {
      wanted.insert(stt::bag::RosTopicName(stt::bag::DdsTopicName(t)));
    }
    const auto remaps = ParseRemaps(o_.remaps);
    for (const std::string& w : wanted) {
      bool found = false;
      for (const auto& t : bag_.topics()) found = found || t.name == w;
      if (!found) {
        std::cerr << "stt-replay: --topics: the bag has no topic " << w << "\n";
        return kExitConfig;
      }
    }
    if (!create_participant()) return kExitFault;
    if (o_.lockstep) return lockstep();
    for (const stt::bag::TopicInfo& t : bag_.topics()) {
      if (!wanted.empty() && wanted.count(t.name) == 0) continue;
      const auto it = remaps.find(t.name);
      if (!add_writer(t, it == remaps.end() ? t.name : it->second)) return kExitFault;
    }
    if (writers_.empty()) {
      std::cerr << "stt-replay: no topic to replay\n";
      return kExitConfig;
    }
    if (!wait_for_readers()) return kExitFault;
    if (o_.start_paused && !wait_resume()) return kExitOk;
    return timed();
  }

 private:
  struct Out {
    fdds::DataWriter* writer = nullptr;
    std::string name;
  };

  bool create_participant() {
    try {
      participant_ = std::make_unique<stt::dds::Participant>(kNode, o_.domain);
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-replay: " << e.what() << "\n";
      return false;
    }
    return true;
  }

  // The topic under its bag type, carried as raw payload (nullptr, said, when DDS refuses it).
  fdds::Topic* topic(const std::string& ros_name, const std::string& ros_type) {
    const std::string type = stt::bag::DdsTypeName(ros_type);
    try {
      return participant_->topic(stt::bag::DdsTopicName(ros_name),
                                 [&type] { return new stt::bag::RawPayloadType(type); });
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-replay: " << e.what() << "\n";
      return nullptr;
    }
  }

  static stt::bag::Qos FirstQos(const stt::bag::TopicInfo& t) {
    const auto all = stt::bag::ParseQosProfilesYaml(t.offered_qos_profiles);
    return all.empty() ? stt::bag::Qos{} : all.front();
  }

  bool add_writer(const stt::bag::TopicInfo& t, const std::string& name) {
    fdds::Topic* tp = topic(name, t.type);
    fdds::DataWriter* w = nullptr;
    try {
      if (tp != nullptr)
        w = participant_->create_writer(tp, stt::bag::ReplayWriterQos(FirstQos(t), 100));
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-replay: " << e.what() << "\n";
    }
    if (w == nullptr) {
      std::cerr << "stt-replay: could not create a writer of " << name << " (" << t.type << ")\n";
      return false;
    }
    writers_[t.id] = Out{w, name};
    return true;
  }

  bool wait_for_readers() {
    const auto start = Clock::now();
    if (o_.wait_readers <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
      return true;
    }
    for (;;) {
      std::string missing;
      for (const auto& [id, out] : writers_) {
        fdds::PublicationMatchedStatus s;
        out.writer->get_publication_matched_status(s);
        if (s.current_count < 1) missing += " " + out.name;
      }
      if (missing.empty()) {
        // The writer's side of a match completes before the reader's: a sample written in
        // between reaches a reader that does not know the writer yet and is dropped there, for
        // good by a volatile one (seen in CI: a replay's subscriber missed the first 8 of 200
        // samples). Give the readers' side time to complete.
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        return true;
      }
      if (stt::dds::StopRequested()) return false;
      if (stt::dds::Seconds(Clock::now() - start) > o_.wait_readers) {
        std::cerr << "stt-replay: no reader within " << o_.wait_readers << " s for:" << missing
                  << "\n";
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  // Paused until Enter on the terminal or SIGUSR1; false when stopped meanwhile.
  bool wait_resume() {
    std::cerr << "stt-replay: paused; press Enter or send SIGUSR1 (kill -USR1 " << ::getpid()
              << ") to start\n";
    bool stdin_open = true;
    while (!g_resume.load()) {
      if (stt::dds::StopRequested()) return false;
      if (stdin_open) {
        pollfd p{STDIN_FILENO, POLLIN, 0};
        if (::poll(&p, 1, 20) > 0) {
          char c = 0;
          const ssize_t n = ::read(STDIN_FILENO, &c, 1);
          if (n <= 0) stdin_open = false;  // EOF: only the signal can resume
          if (n == 1 && c == '\n') break;
        }
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    return true;
  }

  bool write(fdds::DataWriter* w, const std::vector<std::uint8_t>& bytes) {
    stt::bag::RawSample sample{bytes};
    return w->write(&sample);
  }

  int timed() {
    const std::int64_t first = bag_.first_ns() + static_cast<std::int64_t>(o_.start_offset * 1e9);
    const std::int64_t end =
        o_.duration > 0 ? first + static_cast<std::int64_t>(o_.duration * 1e9) : INT64_MAX;
    const bool tty = !o_.quiet && ::isatty(STDERR_FILENO);
    std::uint64_t published = 0, failed = 0;
    do {
      const auto wall_start = Clock::now();
      auto next_progress = wall_start;
      bag_.for_each(first, end, [&](const stt::bag::BagMessage& m) {
        const auto it = writers_.find(m.topic_id);
        if (it == writers_.end()) return true;
        const auto due = wall_start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                          static_cast<double>(m.timestamp_ns - first) / o_.rate));
        while (Clock::now() < due) {
          if (stt::dds::StopRequested()) return false;
          std::this_thread::sleep_until(
              std::min(due, Clock::now() + std::chrono::milliseconds(50)));
        }
        if (stt::dds::StopRequested()) return false;
        if (write(it->second.writer, m.data)) {
          ++published;
        } else {
          ++failed;
        }
        if (tty && Clock::now() >= next_progress) {
          std::fprintf(stderr, "\rstt-replay: %.3f s of %.3f s, %llu messages   ",
                       static_cast<double>(m.timestamp_ns - first) / 1e9,
                       static_cast<double>(std::min(end, bag_.last_ns()) - first) / 1e9,
                       static_cast<unsigned long long>(published));
          next_progress = Clock::now() + std::chrono::milliseconds(200);
        }
        return true;
      });
    } while (o_.loop && !stt::dds::StopRequested());
    if (tty) std::fprintf(stderr, "\n");
    for (const auto& [id, out] : writers_) {
      static_cast<void>(out.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)));
    }
    std::cout << "stt-replay: published " << published << " messages"
              << (failed ? ", " + std::to_string(failed) + " refused by DDS" : std::string())
              << std::endl;
    return failed ? kExitFault : kExitOk;
  }

  // ------------------------------------------------------------------------------ lockstep

  const stt::bag::TopicInfo* find(const char* dds_topic) const {
    const std::string name = stt::bag::RosTopicName(dds_topic);
    for (const stt::bag::TopicInfo& t : bag_.topics()) {
      if (t.name == name) return &t;
    }
    return nullptr;
  }

  fdds::DataReader* reader(const stt::bag::TopicInfo& t) {
    fdds::Topic* tp = topic(t.name, t.type);
    if (tp == nullptr) return nullptr;
    try {
      return participant_->create_reader(tp, stt::bag::RecordingReaderQos(FirstQos(t)), nullptr);
    } catch (const stt::dds::DdsError& e) {
      std::cerr << "stt-replay: " << e.what() << "\n";
      return nullptr;
    }
  }

  static int Matched(fdds::DataWriter* w) {
    fdds::PublicationMatchedStatus s;
    w->get_publication_matched_status(s);
    return s.current_count;
  }
  static int Matched(fdds::DataReader* r) {
    fdds::SubscriptionMatchedStatus s;
    r->get_subscription_matched_status(s);
    return s.current_count;
  }

  int lockstep() {
    using stt::dds::kCommandTopic, stt::dds::kTubeTopic, stt::dds::kPlantStateTopic;
    const stt::bag::TopicInfo* state = find(kPlantStateTopic);
    const stt::bag::TopicInfo* command = find(kCommandTopic);
    const stt::bag::TopicInfo* tube = find(kTubeTopic);
    std::string missing;
    for (const auto& [t, name] :
         {std::pair{state, kPlantStateTopic}, {command, kCommandTopic}, {tube, kTubeTopic}}) {
      if (t == nullptr || t->message_count == 0) missing += " " + stt::bag::RosTopicName(name);
    }
    if (!missing.empty()) {
      std::cerr << "stt-replay: --lockstep: the bag is not a recording of a lockstep run (no "
                   "messages on"
                << missing << ")\n";
      return kExitBadBag;
    }
    // The recorded outputs, by seq.
    std::map<std::int64_t, stt_msgs::msg::Command> rec_commands;
    std::map<std::int64_t, stt_msgs::msg::Tube> rec_tubes;
    // stt-world's obstacle measurements of step k answer the plant state k; the recorder's
    // readers receive them in any order relative to the next state, so they are replayed by
    // their seq, right after the state of their step.
    const stt::bag::TopicInfo* measurements = find(stt::dds::kObstacleMeasurementsTopic);
    std::map<std::int64_t, std::vector<std::vector<std::uint8_t>>> rec_measurements;
    bool undecodable = false;
    bag_.for_each(0, INT64_MAX, [&](const stt::bag::BagMessage& m) {
      if (m.topic_id == command->id) {
        stt_msgs::msg::Command c;
        if (!Decode<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType>(m.data, c)) {
          undecodable = true;
          return false;
        }
        rec_commands.emplace(c.seq(), c);
      } else if (m.topic_id == tube->id) {
        stt_msgs::msg::Tube t;
        if (!Decode<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType>(m.data, t)) {
          undecodable = true;
          return false;
        }
        rec_tubes.emplace(t.seq(), t);
      } else if (measurements != nullptr && m.topic_id == measurements->id) {
        stt_msgs::msg::ObstacleMeasurements batch;
        if (!Decode<stt_msgs::msg::ObstacleMeasurements,
                    stt_msgs::msg::ObstacleMeasurementsPubSubType>(m.data, batch)) {
          undecodable = true;
          return false;
        }
        rec_measurements[batch.seq()].push_back(m.data);
      }
      return true;
    });
    if (undecodable) {
      std::cerr << "stt-replay: --lockstep: a recorded command or tube does not decode as "
                << command->type << " / " << tube->type << " (recorded with other types?)\n";
      return kExitBadBag;
    }
    // The plant's side is everything the stages under test do not publish themselves: the plant
    // state, the obstacle measurements, the sim events (and whatever else the recording has).
    const std::set<std::string> stage_outputs = {
        stt::bag::RosTopicName(kCommandTopic), stt::bag::RosTopicName(kTubeTopic),
        stt::bag::RosTopicName(stt::dds::kObstacleEstimatesTopic),
        stt::bag::RosTopicName(stt::dds::kHealthTopic)};
    for (const stt::bag::TopicInfo& t : bag_.topics()) {
      if (t.message_count == 0 || stage_outputs.count(t.name) > 0) continue;
      if (!add_writer(t, t.name)) return kExitFault;
    }
    fdds::DataReader* commands = reader(*command);
    fdds::DataReader* tubes = reader(*tube);
    if (commands == nullptr || tubes == nullptr) {
      std::cerr << "stt-replay: could not create the command/tube readers\n";
      return kExitFault;
    }
    // The plant simulator's start condition (services/plants/plant_simulator): its state matched by
    // the tube generator and the controller, every other topic by a stage, the command and the tube
    // writers found; then a moment for the remaining matches of the topics read by several.
    const auto start = Clock::now();
    for (;;) {
      bool all = Matched(commands) >= 1 && Matched(tubes) >= 1;
      for (const auto& [id, out] : writers_) {
        all = all && Matched(out.writer) >= (id == state->id ? 2 : 1);
      }
      if (all) break;
      if (stt::dds::StopRequested()) return kExitFault;
      if (stt::dds::Seconds(Clock::now() - start) > o_.match_timeout) {
        std::cerr << "stt-replay: --lockstep: the tracker, tube generator and controller did not "
                     "all match within "
                  << o_.match_timeout << " s\n";
        return kExitFault;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    if (!o_.quiet) std::cerr << "stt-replay: --lockstep: stages matched\n";

    std::map<std::int64_t, stt_msgs::msg::Command> got_commands;
    std::map<std::int64_t, stt_msgs::msg::Tube> got_tubes;
    auto drain = [&] {
      stt::bag::RawSample s;
      fdds::SampleInfo info;
      while (commands->take_next_sample(&s, &info) == ReturnCode::RETCODE_OK) {
        stt_msgs::msg::Command c;
        if (info.valid_data &&
            Decode<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType>(s.bytes, c)) {
          got_commands.emplace(c.seq(), c);
        }
      }
      while (tubes->take_next_sample(&s, &info) == ReturnCode::RETCODE_OK) {
        stt_msgs::msg::Tube t;
        if (info.valid_data &&
            Decode<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType>(s.bytes, t)) {
          got_tubes.emplace(t.seq(), t);
        }
      }
    };
    const bool tty = !o_.quiet && ::isatty(STDERR_FILENO);
    std::int64_t steps = 0, first_diff = -1;
    double max_command = 0.0, max_tube = 0.0;
    std::string first_diff_what;
    std::string fault;
    // Step k's command and tube, compared with the recorded ones; false (and `fault`) when they
    // do not come.
    auto await_step = [&](std::int64_t k) {
      const auto asked = Clock::now();
      for (drain(); !(got_commands.count(k) && got_tubes.count(k)); drain()) {
        if (stt::dds::StopRequested()) {
          fault = "stopped by a signal at step " + std::to_string(k);
          return false;
        }
        if (stt::dds::Seconds(Clock::now() - asked) > o_.timeout) {
          fault = std::string("stage timeout at step ") + std::to_string(k) + ": no " +
                  (got_tubes.count(k) ? "command" : "tube") + " within " +
                  std::to_string(o_.timeout) + " s";
          return false;
        }
        static_cast<void>(
            commands->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 10000000)));
      }
      ++steps;
      for (const auto& [what, diff] :
           {std::pair<std::string, Diff>{"command", rec_commands.count(k)
                                                        ? Compare(got_commands[k], rec_commands[k])
                                                        : Diff{INFINITY, "missing in bag"}},
            {"tube", rec_tubes.count(k) ? Compare(got_tubes[k], rec_tubes[k])
                                        : Diff{INFINITY, "missing in bag"}}}) {
        (what == "command" ? max_command : max_tube) =
            std::max(what == "command" ? max_command : max_tube, diff.max);
        if (diff.max > o_.tolerance && first_diff < 0) {
          first_diff = k;
          first_diff_what = what + "." + diff.field;
        }
      }
      got_commands.erase(k);
      got_tubes.erase(k);
      if (tty && steps % 50 == 0) {
        std::fprintf(stderr, "\rstt-replay: --lockstep: step %lld of %zu   ",
                     static_cast<long long>(k), rec_commands.size());
      }
      return true;
    };
    // A step's inputs are its state, its obstacle measurements (by seq, written after the state)
    // and whatever else the plant's side published up to the next state; so the outputs of step
    // k are awaited only before the next state or a run-control message (the run's end) is
    // written, and after the last message.
    const std::set<std::string> step_ends = {stt::bag::RosTopicName(kPlantStateTopic),
                                             stt::bag::RosTopicName(stt::dds::kRunControlTopic),
                                             stt::bag::RosTopicName(stt::dds::kSimEventsTopic)};
    std::optional<std::int64_t> pending;
    bag_.for_each(0, INT64_MAX, [&](const stt::bag::BagMessage& m) {
      const auto w = writers_.find(m.topic_id);
      if (w == writers_.end()) return true;
      if (measurements != nullptr && m.topic_id == measurements->id) return true;  // by seq
      if (pending && step_ends.count(w->second.name) > 0) {
        if (!await_step(*pending)) return false;
        pending.reset();
      }
      if (!write(w->second.writer, m.data)) {
        fault = "DDS refused a sample of " + w->second.name;
        return false;
      }
      if (m.topic_id != state->id) return true;
      stt_msgs::msg::PlantState s;
      if (!Decode<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType>(m.data, s)) {
        fault = "a recorded plant state does not decode";
        return false;
      }
      pending = s.seq();
      if (measurements != nullptr) {
        const auto batches = rec_measurements.find(*pending);
        if (batches == rec_measurements.end()) return true;
        for (const std::vector<std::uint8_t>& batch : batches->second) {
          if (!write(writers_.at(measurements->id).writer, batch)) {
            fault = "DDS refused a sample of " + measurements->name;
            return false;
          }
        }
      }
      return true;
    });
    if (fault.empty() && pending) static_cast<void>(await_step(*pending));
    if (tty) std::fprintf(stderr, "\n");
    for (const auto& [id, out] : writers_) {
      static_cast<void>(out.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)));
    }
    std::printf(
        "stt-replay: --lockstep: %lld steps replayed of %zu recorded; max |difference| command "
        "%.3g, tube %.3g (tolerance %.3g)\n",
        static_cast<long long>(steps), rec_commands.size(), max_command, max_tube, o_.tolerance);
    if (!fault.empty()) {
      std::printf("stt-replay: --lockstep: FAULT %s\n", fault.c_str());
      return kExitFault;
    }
    if (first_diff >= 0) {
      std::printf("stt-replay: --lockstep: DIFFERENT from the recording, first at step %lld (%s)\n",
                  static_cast<long long>(first_diff), first_diff_what.c_str());
      return kExitDiffer;
    }
    if (static_cast<std::size_t>(steps) != rec_commands.size()) {
      std::printf("stt-replay: --lockstep: DIFFERENT: %lld steps replayed, %zu commands recorded\n",
                  static_cast<long long>(steps), rec_commands.size());
      return kExitDiffer;
    }
    std::printf("stt-replay: --lockstep: EQUAL to the recording at every step\n");
    return kExitOk;
  }

  const Options& o_;
  const stt::bag::BagReader& bag_;
  std::unique_ptr<stt::dds::Participant> participant_;
  std::map<std::int64_t, Out> writers_;  // by bag topic id
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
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
    ParseRemaps(o.remaps);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  if (o.lockstep && (o.loop || !o.topics.empty() || !o.remaps.empty() || o.rate != 1.0 ||
                     o.start_offset != 0.0 || o.duration != 0.0)) {
    std::cerr << "stt-replay: --lockstep replays the whole run step by step: it takes none of "
                 "--loop, --topics, --remap, --rate, --start-offset, --duration\n";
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
    stt::dds::PrepareParticipant(o, kNode, {}, {});
  } catch (const std::exception& e) {
    std::cerr << "stt-replay: " << stt::dds::RejectionMessage(e) << "\n";
    return kExitConfig;
  }
  stt::dds::InstallStopHandlers();
  std::signal(SIGUSR1, OnResumeSignal);
  try {
    Replayer replayer(o, *bag);
    return replayer.run();
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-replay: " << e.what() << "\n";
    return kExitBadBag;
  }
}
