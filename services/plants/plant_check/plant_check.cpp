#include "plant_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::plant_check {

bool StateSequence::accept(std::int64_t seq, double t) {
  const bool repeat = seq == seq_ && t == t_;
  const bool ok = !seen_ || repeat || (t > t_ && seq > seq_);
  seen_ = true;
  seq_ = seq;
  t_ = t;
  return ok;
}

std::vector<GarbageCommand> GarbageCommands(const Vec& tau_max, const Vec& dir, const Vec& push) {
  const Vec against = -dir * 1.0;
  Vec nan = push;
  nan[0] = std::nan("");
  const Vec big = (against.array() * 3.0 * tau_max.array()).matrix();
  const Vec longer = Vec::Zero(push.size() == 2 ? 3 : 2);
  const Vec strong_against = (against.array() * tau_max.array()).matrix();  // valid, but foreign
  return {{"non-finite", nan, dds::kControllerNode, true},
          {"beyond tau_max (3 tau_max against the motion)", big, dds::kControllerNode, true},
          {"wrong length", longer, dds::kControllerNode, true},
          {"from an unexpected writer (tau_max against the motion)", strong_against, "stt-intruder",
           false}};
}

Vec UnitTowards(const Vec& from, const Vec& to) {
  Vec dir = to - from;
  dir /= std::max(dir.norm(), 1e-9);
  return dir;
}

const char* ConformanceTally::item(bool ok, bool required) {
  if (ok) {
    ++passed_;
    return "PASS";
  }
  if (required) {
    ++failed_;
    return "FAIL";
  }
  ++optional_failed_;
  return "NOT MET (optional)";
}

std::string ConformanceTally::summary() const {
  return std::string(failed_ ? "FAIL" : "PASS") + ": " + std::to_string(passed_) +
         " items passed, " + std::to_string(failed_) + " failed, " +
         std::to_string(optional_failed_) + " optional items not met";
}

int ConformanceTally::exit_code() const {
  return failed_ ? ExitCode(RunOutcome::kTaskNotMet) : dds::kExitOk;
}

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
using HealthReader = Reader<msg::Health, msg::HealthPubSubType>;

class Checker {
 public:
  Checker(const stt::Scenario& s, const ServiceOptions& o, const PlantCheckOptions& opt,
          spdlog::logger& log)
      : s_(s),
        o_(o),
        opt_(opt),
        log_(log),
        participant_(kPlantCheckNode, o.domain),
        states_(QueueReader<StateReader>(kPlantStateTopic)),
        // Stand-ins of the world's and the tube generator's state readers.
        state_world_(QueueReader<StateReader>(kPlantStateTopic)),
        state_tube_(QueueReader<StateReader>(kPlantStateTopic)),
        run_a_(QueueReader<RunControlReader>(kRunControlTopic)),
        run_b_(QueueReader<RunControlReader>(kRunControlTopic)),
        run_c_(QueueReader<RunControlReader>(kRunControlTopic)),
        health_(QueueReader<HealthReader>(kHealthTopic)),
        commands_(participant_, kCommandTopic, Profile(kCommandTopic, Endpoint::kWriter)),
        tubes_(participant_, kTubeTopic, Profile(kTubeTopic, Endpoint::kWriter)) {}

  int run() {
    if (const std::string unmatched =
            WaitForMatches({{&states_, 1}, {&commands_, 1}}, o_.match_timeout, StopFlag());
        !unmatched.empty()) {
      log_.error("no plant: {}", unmatched);
      return kExitFault;
    }
    AnnounceReady(kPlantCheckNode, o_.out, "matched");
    const int n = s_.dimension;
    // 1. States.
    bool states_ok = pump_idle(2.0);
    states_ok = states_ok && states_seen_ >= 10 && bad_states_ == 0;
    item(states_ok, true,
         "publishes rt/stt/plant_state (finite, n = " + std::to_string(n) +
             ", t and seq increasing): " + std::to_string(states_seen_) + " states, " +
             std::to_string(bad_states_) + " bad");
    if (states_seen_ == 0) return kExitFault;
    // 2. Applies commands: push towards the target at 30 % of tau_max.
    const stt::Vec dir = UnitTowards(last_.x, s_.target_set.center);
    const stt::Vec push = (0.3 * s_.bounds.tau_max.array() * dir.array()).matrix();
    send_for(1.5, push, kControllerNode);
    const double along = last_.v.dot(dir);
    item(along > 0.01, true,
         "applies rt/stt/command: velocity along the push " + std::to_string(along) + " m/s");
    // 3-6. Garbage; between items, valid pushes keep the watchdog quiet.
    for (const GarbageCommand& g : GarbageCommands(s_.bounds.tau_max, dir, push)) {
      send_for(0.5, push, kControllerNode);
      const std::uint64_t dropped_before = plant_dropped();
      send_for(0.3, g.tau, g.source.c_str());
      const std::uint64_t dropped_after = plant_dropped();
      item(dropped_after > dropped_before, g.required,
           "rejects commands " + g.what + ": health dropped " + std::to_string(dropped_before) +
               " -> " + std::to_string(dropped_after));
    }
    // 7. Commands stop: brake.
    send_for(0.5, push, kControllerNode);
    const double speed0 = last_.v.norm();
    const auto stop = Clock::now();
    double speed = speed0;
    while (Seconds(Clock::now() - stop) < o_.stale + 3.0 && speed > 0.2 * speed0) {
      pump_idle(0.05);
      speed = last_.v.norm();
    }
    item(speed <= 0.2 * speed0, true,
         "brakes when commands stop: speed " + std::to_string(speed0) + " -> " +
             std::to_string(speed) + " m/s within " + std::to_string(Seconds(Clock::now() - stop)) +
             " s");
    std::cout << tally_.summary() << std::endl;
    return tally_.exit_code();
  }

 private:
  std::string Profile(const char* topic, Endpoint e) const {
    return QosProfileName(topic, true, e);
  }
  // A queueing reader of `topic` with the topic's reader profile.
  template <class R>
  R QueueReader(const char* topic) {
    return R(participant_, topic, Profile(topic, Endpoint::kReader), R::Mode::kQueue);
  }

  void item(bool ok, bool required, const std::string& what) {
    const char* tag = tally_.item(ok, required);
    std::cout << tag << "  " << what << std::endl;
    log_.info("{} {}", tag, what);
  }

  // Takes every pending state (checking it) and health message; false on a stop request.
  bool take_inputs() {
    msg::PlantState m;
    while (states_.take(m)) {
      const auto in = FromMsg(m, s_.dimension, drops_);
      if (!in) {
        ++bad_states_;
        continue;
      }
      if (!sequence_.accept(in->meta.seq, in->value.t)) ++bad_states_;
      plant_ = in->meta.source;
      last_ = in->value;
      last_seq_ = in->meta.seq;
      ++states_seen_;
    }
    while (state_world_.take(m) || state_tube_.take(m)) {
    }
    msg::Health h;
    while (health_.take(h)) {
      if (h.node() == plant_) dropped_ = h.dropped();
    }
    return !StopRequested();
  }
  std::uint64_t plant_dropped() {
    pump_idle(1.2);  // health comes about once a second
    return dropped_;
  }
  bool pump_idle(double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      if (!take_inputs()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  // Sends `tau` (and a tube around the newest state) at the command rate for `seconds`.
  void send_for(double seconds, const stt::Vec& tau, const char* source) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    const auto period = std::chrono::duration<double>(1.0 / opt_.command_rate_hz);
    while (Clock::now() < end && take_inputs()) {
      msg::Command c;
      c.header().stamp(StampFromNs(TimeToNs(last_.t)));
      c.header().frame_id(kWorldFrame);  // as the controller sends it (checked by the plants)
      c.seq(last_seq_);
      c.source_id(source);
      c.t(last_.t);
      c.tau(std::vector<double>(tau.data(), tau.data() + tau.size()));
      static_cast<void>(commands_.write(c));
      stt::TubeSample tube;
      tube.t = last_.t;
      tube.center = last_.x;
      tube.center_rate = stt::Vec::Zero(s_.dimension);
      tube.radius = 1.0;
      msg::Tube t = ToMsg(tube, Meta{TimeToNs(last_.t), last_seq_, kPlantCheckNode});
      static_cast<void>(tubes_.write(t));
      std::this_thread::sleep_for(period);
    }
  }

  const stt::Scenario& s_;
  const ServiceOptions& o_;
  const PlantCheckOptions& opt_;
  spdlog::logger& log_;
  Participant participant_;
  StateReader states_, state_world_, state_tube_;
  RunControlReader run_a_, run_b_, run_c_;
  HealthReader health_;
  Writer<msg::Command, msg::CommandPubSubType> commands_;
  Writer<msg::Tube, msg::TubePubSubType> tubes_;
  DropCounter drops_;
  stt::PlantState last_;
  std::int64_t last_seq_ = -1;
  std::uint64_t states_seen_ = 0, bad_states_ = 0, dropped_ = 0;
  std::string plant_;
  StateSequence sequence_;
  ConformanceTally tally_;
};

}  // namespace

int RunPlantCheck(const Scenario& scenario, const ServiceOptions& options,
                  const PlantCheckOptions& check, spdlog::logger& log) {
  return Checker(scenario, options, check, log).run();
}

}  // namespace stt::plant_check
