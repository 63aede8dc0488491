// stt-controller: tube + plant state -> stt::ControllerStage -> command (tau and diagnostics).
// Lockstep: for each step k (state k and tube k both in), compute and publish with seq k.
// Realtime: at --rate-hz with the newest state and tube; when either is older than --stale,
// commands the bounded brake (|tau_i| <= tau_max_i) and sets kControlStaleInput; the count is
// published in health. In both modes the command's header carries the seq and stamp of the plant
// state it was computed from (the plant simulator matches them to measure sense-to-act latency).
#include <chrono>
#include <thread>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

using ControllerOptions = StageOptions;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const ControllerOptions& opt,
        spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using TubeReader = Reader<msg::Tube, msg::TubePubSubType>;
  const auto mode = rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue;
  Participant participant(kControllerNode, o.domain);
  // Realtime: only samples the adapters accept reach the mailboxes (a writer flooding garbage on
  // a topic cannot displace the newest valid sample); the refused ones count as dropped.
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader), mode,
                     AcceptedByAdapter<msg::PlantState>(n));
  TubeReader tubes(participant, kTubeTopic, QosProfileName(kTubeTopic, rt, Endpoint::kReader),
                   rt ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue,
                   AcceptedByAdapter<msg::Tube>(n));
  Writer<msg::Command, msg::CommandPubSubType> commands(
      participant, kCommandTopic, QosProfileName(kCommandTopic, rt, Endpoint::kWriter));
  StageCommon common(participant, kControllerNode, o);
  if (!common.join({{&states, 1}, {&tubes, 1}, {&commands, 1}}, "plant state, tube, command", log))
    return common.failed_start_code();

  const stt::ControllerStage stage(scenario);
  LockstepInputs<StateReader, TubeReader> lockstep(states, tubes, n, common.drops, log);
  IdleWatchdog idle(opt.idle_timeout_s);
  std::int64_t next_k = 0, stamp = 0;
  bool was_stale = false;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt.rate_hz));
  auto next_tick = Clock::now();

  // Write: the command of the state with header (seq, stamp_ns).
  auto publish = [&](const stt::ControlOutput& u, double t, std::int64_t seq, std::int64_t ns) {
    msg::Command m = ToMsg(CommandSample{t, u}, Meta{ns, seq, kControllerNode});
    if (!commands.write(m)) log.warn("command for step {} not written", seq);
    ++common.report.processed;
    common.report.flags = u.flags;
    stamp = ns;
  };

  int code = kExitOk;
  while (!StopRequested()) {
    if (TakeRunEnded(common.events, common.drops, log)) break;
    if (!rt) {
      // Read -> step -> write, one step at a time, in order.
      while (auto in = lockstep.next(next_k, 0.05)) {
        const stt::PlantState& s = in->first.value;
        publish(stage.Step(s, in->second.value), s.t, next_k, TimeToNs(s.t));
        ++next_k;
        idle.fed();
      }
      if (idle.expired()) {
        log.error("fault: no input for {:.1f} s (plant simulator or tube generator gone?)",
                  idle.idle_s());
        code = kExitFault;
        break;
      }
      common.report.input_age = idle.idle_s();
      common.report.state = HealthState::kRunning;
    } else {
      std::this_thread::sleep_until(next_tick);
      next_tick += period;
      // Read the newest inputs (never blocks).
      const auto now = Clock::now();
      const Latest<msg::PlantState>* state = states.latest();
      const Latest<msg::Tube>* tube = tubes.latest();
      const auto s = state ? FromMsg(state->msg, n, common.drops) : std::nullopt;
      const auto t = tube ? FromMsg(tube->msg, n, common.drops) : std::nullopt;
      const double state_age = state ? Seconds(now - state->arrival) : 1e300;
      const double tube_age = tube ? Seconds(now - tube->arrival) : 1e300;
      common.report.input_age = std::max(state_age, tube_age);
      if (s) {
        // Step: the control law, replaced by the bounded brake when an input is stale.
        const bool stale = state_age > o.stale || tube_age > o.stale || !t;
        stt::ControlOutput u = t ? stage.Step(s->value, t->value) : stt::ControlOutput{};
        if (!t) u.v_r = u.e_v = u.rho_v = u.eps_v = u.tau = stt::Vec::Zero(n);
        if (stale) {
          u.tau = stage.BrakeTau(s->value.v);
          u.flags |= stt::kControlStaleInput;
          ++common.report.stale;
          if (!was_stale) {
            log.warn(
                "stale input (state age {:.3f} s, tube age {:.3f} s > {:.3f} s): "
                "commanding the bounded brake",
                state_age, tube_age, o.stale);
            common.health.update(common.report, stamp, s->meta.seq, true);
          }
        } else if (was_stale) {
          log.info("inputs fresh again: nominal control resumed");
        }
        was_stale = stale;
        common.report.state = stale ? HealthState::kDegraded : HealthState::kRunning;
        // Write.
        publish(u, s->value.t, s->meta.seq, s->meta.stamp_ns);
      }
    }
    common.report.dropped = common.drops.total() + states.rejected() + tubes.rejected();
    common.report.deadline_missed = states.deadline_missed() + tubes.deadline_missed();
    common.report.detail = was_stale ? "stale input: bounded brake" : "";
    common.health.update(common.report, stamp, next_k);
  }
  common.health.finish(common.report, code, stamp, next_k);
  log.info(
      "published {} commands ({} with the stale brake), dropped {} messages; requested-deadline "
      "misses: plant state {}, tube {}",
      common.report.processed, common.report.stale, common.report.dropped, states.deadline_missed(),
      tubes.deadline_missed());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<ControllerOptions>(
      argc, argv, kControllerNode, "Input-constrained controller of the STT stack (Fast DDS)",
      ServiceEndpoints{{kCommandTopic, kHealthTopic},
                       {kPlantStateTopic, kTubeTopic, kSimEventsTopic}},
      [](CLI::App& app, ControllerOptions& o) {
        AddStageOptions(app, o, "realtime: control rate");
      },
      Run);
}
