// stt-controller: tube + plant state -> stt::ControlLaw -> command (tau and diagnostics).
// Lockstep: for each step k (state k and tube k both in), compute and publish with seq k.
// Realtime: at --rate-hz (>= 1 kHz by default) with the newest state and tube; when either is
// older than --stale, commands InputConstrainedController::brake(v) (|tau_i| <= tau_max_i) and
// sets kControlStaleInput; the count is published in health. In both modes the command's header
// carries the seq and stamp of the plant state it was computed from (the plant simulator matches
// them to measure the sense-to-act latency).
#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "stt/closed_loop.hpp"
#include "stt/controller.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/SimEventsPubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

double g_rate_hz = 1000.0;
double g_idle_timeout = 60.0;

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

int Run(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  Participant participant(kControllerNode, o.domain);
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using TubeReader = Reader<msg::Tube, msg::TubePubSubType>;
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader),
                     rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue);
  TubeReader tubes(participant, kTubeTopic, QosProfileName(kTubeTopic, rt, Endpoint::kReader),
                   rt ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue);
  Writer<msg::Command, msg::CommandPubSubType> commands(
      participant, kCommandTopic, QosProfileName(kCommandTopic, rt, Endpoint::kWriter));
  SimEventReader events(participant, kSimEventsTopic,
                        QosProfileName(kSimEventsTopic, rt, Endpoint::kReader),
                        SimEventReader::Mode::kQueue);
  HealthPublisher health(participant, kControllerNode, o.health_period);
  DropCounter drops;
  HealthReport report;

  health.update(report, 0, 0, true);
  const std::string unmatched = WaitForMatches(
      {{&states, 1}, {&tubes, 1}, {&commands, 1}, {&events, 1}}, o.match_timeout, StopFlag());
  if (!unmatched.empty()) {
    log.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kControllerNode, o.out, "matched");
  log.info("matched: plant state, tube, command, sim events");

  const std::unique_ptr<stt::ControlLaw> law = stt::MakeControlLaw(scenario);
  // The bounded brake for stale inputs (the paper's controller, whatever the method).
  const stt::InputConstrainedController brake_law(scenario.controller);
  std::map<std::int64_t, stt::PlantState> pending_states;
  std::map<std::int64_t, stt::TubeSample> pending_tubes;
  std::int64_t next_k = 0, stamp = 0;
  auto last_input = std::chrono::steady_clock::now();
  bool started = false;
  bool was_stale = false;

  auto publish = [&](const stt::ControlOutput& u, double t, std::int64_t k, std::int64_t stamp_ns) {
    msg::Command m = ToMsg(CommandSample{t, u}, Meta{stamp_ns, k, kControllerNode});
    if (!commands.write(m)) log.warn("command for step {} not written", k);
    ++report.processed;
    report.flags = u.flags;
    stamp = stamp_ns;
  };

  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / g_rate_hz));
  auto next_tick = std::chrono::steady_clock::now();

  int code = kExitOk;
  while (!StopRequested()) {
    if (TakeRunEnded(events, drops, log)) break;

    if (!rt) {
      // Wait on the input still missing for step k (the state comes first, the tube after).
      const bool have_state = pending_states.count(next_k) > 0;
      if (have_state ? tubes.wait(0.05) : states.wait(0.05)) {
        msg::PlantState m;
        while (states.take(m)) {
          if (auto s = FromMsg(m, n, drops))
            pending_states[s->meta.seq] = s->value;
          else
            log.warn("dropped a plant state: {}", drops.last_reason());
        }
      }
      msg::Tube tm;
      while (tubes.take(tm)) {
        if (auto t = FromMsg(tm, n, drops))
          pending_tubes[t->meta.seq] = t->value;
        else
          log.warn("dropped a tube sample: {}", drops.last_reason());
      }
      for (;;) {
        auto s = pending_states.find(next_k);
        auto t = pending_tubes.find(next_k);
        if (s == pending_states.end() || t == pending_tubes.end()) break;
        publish(law->compute(s->second, t->second), s->second.t, next_k, TimeToNs(s->second.t));
        pending_states.erase(pending_states.begin(), std::next(s));
        pending_tubes.erase(pending_tubes.begin(), std::next(t));
        ++next_k;
        started = true;
        last_input = std::chrono::steady_clock::now();
      }
      const double idle = Seconds(std::chrono::steady_clock::now() - last_input);
      if (started && idle > g_idle_timeout) {
        log.error("fault: no input for {:.1f} s (plant simulator or tube generator gone?)", idle);
        report.state = HealthState::kFault;
        code = kExitFault;
        break;
      }
      report.input_age = idle;
      report.state = HealthState::kRunning;
    } else {
      std::this_thread::sleep_until(next_tick);
      next_tick += period;
      const auto now = std::chrono::steady_clock::now();
      const auto state = states.latest();
      const auto tube = tubes.latest();
      if (state) {
        auto s = FromMsg(state->msg, n, drops);
        std::optional<Received<stt::TubeSample>> t;
        if (tube) t = FromMsg(tube->msg, n, drops);
        const double state_age = Seconds(now - state->arrival);
        const double tube_age = tube ? Seconds(now - tube->arrival) : 1e300;
        report.input_age = std::max(state_age, tube_age);
        if (s) {
          const bool stale = state_age > o.stale || tube_age > o.stale || !t;
          stt::ControlOutput u;
          if (t) {
            u = law->compute(s->value, t->value);
          } else {
            u.tau = stt::Vec::Zero(n);
            u.v_r = u.e_v = u.rho_v = u.eps_v = stt::Vec::Zero(n);
          }
          if (stale) {
            u.tau = brake_law.brake(s->value.v);
            u.flags |= stt::kControlStaleInput;
            ++report.stale;
            if (!was_stale) {
              log.warn(
                  "stale input (state age {:.3f} s, tube age {:.3f} s > {:.3f} s): "
                  "commanding the bounded brake",
                  state_age, tube_age, o.stale);
              health.update(report, stamp, s->meta.seq, true);
            }
          } else if (was_stale) {
            log.info("inputs fresh again: nominal control resumed");
          }
          was_stale = stale;
          report.state = stale ? HealthState::kDegraded : HealthState::kRunning;
          publish(u, s->value.t, s->meta.seq, s->meta.stamp_ns);
        }
      }
    }
    report.dropped = drops.total();
    report.deadline_missed = states.deadline_missed() + tubes.deadline_missed();
    report.detail = was_stale ? "stale input: bounded brake" : "";
    health.update(report, stamp, next_k);
  }
  report.state = code == kExitOk ? HealthState::kStopping : HealthState::kFault;
  health.update(report, stamp, next_k, true);
  log.info(
      "published {} commands ({} with the stale brake), dropped {} messages; requested-deadline "
      "misses: plant state {}, tube {}",
      report.processed, report.stale, drops.total(), states.deadline_missed(),
      tubes.deadline_missed());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService(
      argc, argv, kControllerNode, "Input-constrained controller of the STT stack (Fast DDS)",
      ServiceEndpoints{{kCommandTopic, kHealthTopic},
                       {kPlantStateTopic, kTubeTopic, kSimEventsTopic}},
      [](CLI::App& app) {
        app.add_option("--rate-hz", g_rate_hz, "realtime: control rate")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--idle-timeout", g_idle_timeout,
                       "lockstep: s without input after the start before giving up")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      Run);
}
