// stt-tube-generator: obstacle estimates + plant state (time base) -> stt::TubeLaw -> tube.
// Lockstep: for each step k (state k and estimates k both in), evaluate the tube at the state's
// time, publish it with seq k, then advance the tube state by dt: exactly stt::RunClosedLoop's
// order. Realtime: at --rate-hz, evaluate at the newest state's time with the newest estimates,
// after advancing the centre by the time elapsed since the last sample.
#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "stt/closed_loop.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/tube.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/SimEventsPubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

double g_rate_hz = 1000.0;
double g_idle_timeout = 60.0;
double g_resume_after = 0.1;

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

int Run(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& log) {
  const bool rt = o.realtime;
  const int n = scenario.dimension;
  const double dt = scenario.sim.dt;
  Participant participant(kTubeGeneratorNode, o.domain);
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using EstReader = Reader<msg::ObstacleEstimates, msg::ObstacleEstimatesPubSubType>;
  const auto mode = rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue;
  StateReader states(participant, kPlantStateTopic,
                     QosProfileName(kPlantStateTopic, rt, Endpoint::kReader), mode);
  EstReader estimates(participant, kObstacleEstimatesTopic,
                      QosProfileName(kObstacleEstimatesTopic, rt, Endpoint::kReader),
                      rt ? EstReader::Mode::kMailbox : EstReader::Mode::kQueue);
  Writer<msg::Tube, msg::TubePubSubType> tubes(participant, kTubeTopic,
                                               QosProfileName(kTubeTopic, rt, Endpoint::kWriter));
  SimEventReader events(participant, kSimEventsTopic,
                        QosProfileName(kSimEventsTopic, rt, Endpoint::kReader),
                        SimEventReader::Mode::kQueue);
  HealthPublisher health(participant, kTubeGeneratorNode, o.health_period);
  DropCounter drops;
  HealthReport report;

  health.update(report, 0, 0, true);
  // The tube goes to the controller and to the plant simulator (recording).
  const std::string unmatched = WaitForMatches(
      {{&states, 1}, {&estimates, 1}, {&tubes, 2}, {&events, 1}}, o.match_timeout, StopFlag());
  if (!unmatched.empty()) {
    log.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kTubeGeneratorNode, o.out, "matched");
  log.info("matched: plant state, estimates, tube (2 readers), sim events");

  const std::unique_ptr<stt::TubeLaw> law = stt::MakeTubeLaw(scenario);
  stt::TubeState tube_state = law->initial_state();
  std::map<std::int64_t, stt::PlantState> pending_states;
  std::map<std::int64_t, EstimateBatch> pending_estimates;
  std::int64_t next_k = 0;
  std::int64_t stamp = 0;
  auto last_input = std::chrono::steady_clock::now();
  bool started = false;

  auto publish = [&](const stt::TubeSample& sample, std::int64_t k, std::int64_t stamp_ns) {
    msg::Tube m = ToMsg(sample, Meta{stamp_ns, k, kTubeGeneratorNode});
    if (!tubes.write(m)) log.warn("tube for step {} not written", k);
    ++report.processed;
    stamp = stamp_ns;
  };

  // Realtime state.
  std::uint64_t last_state_count = 0;
  std::optional<stt::TubeSample> last_sample;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / g_rate_hz));
  auto next_tick = std::chrono::steady_clock::now();

  int code = kExitOk;
  while (!StopRequested()) {
    if (TakeRunEnded(events, drops, log)) break;

    if (!rt) {
      // Read.
      // Wait on the input still missing for step k (the state comes first, the estimates after).
      const bool have_state = pending_states.count(next_k) > 0;
      if (have_state ? estimates.wait(0.05) : states.wait(0.05)) {
        msg::PlantState m;
        while (states.take(m)) {
          if (auto s = FromMsg(m, n, drops))
            pending_states[s->meta.seq] = s->value;
          else
            log.warn("dropped a plant state: {}", drops.last_reason());
        }
      }
      msg::ObstacleEstimates em;
      while (estimates.take(em)) {
        if (auto e = FromMsg(em, n, drops))
          pending_estimates[e->meta.seq] = e->value;
        else
          log.warn("dropped an estimate batch: {}", drops.last_reason());
      }
      // Update + publish, one step at a time, in order.
      while (!pending_states.empty() && !pending_estimates.empty()) {
        auto s = pending_states.find(next_k);
        auto e = pending_estimates.find(next_k);
        if (s == pending_states.end() || e == pending_estimates.end()) break;
        tube_state.t = s->second.t;
        stt::TubeSample sample = law->evaluate(tube_state, e->second.output.estimates);
        sample.merges += e->second.output.merges;
        publish(sample, next_k, TimeToNs(s->second.t));
        tube_state = law->advance(tube_state, sample, dt);
        pending_states.erase(pending_states.begin(), std::next(s));
        pending_estimates.erase(pending_estimates.begin(), std::next(e));
        ++next_k;
        started = true;
        last_input = std::chrono::steady_clock::now();
      }
      const double idle = Seconds(std::chrono::steady_clock::now() - last_input);
      if (started && idle > g_idle_timeout) {
        log.error("fault: no input for {:.1f} s (plant simulator or tracker gone?)", idle);
        report.state = HealthState::kFault;
        code = kExitFault;
        break;
      }
      report.input_age = idle;
    } else {
      std::this_thread::sleep_until(next_tick);
      next_tick += period;
      const auto now = std::chrono::steady_clock::now();
      auto state = states.latest();
      auto est = estimates.latest();
      if (state && est && state->count != last_state_count) {
        last_state_count = state->count;
        auto s = FromMsg(state->msg, n, drops);
        auto e = FromMsg(est->msg, n, drops);
        if (s && e) {
          if (!last_sample) {
            // First sample. A (re)start in the middle of a run has lost the tube's state: resume
            // with the centre on the plant's configuration (e1 = 0) at the plant's time.
            if (s->value.t > g_resume_after) {
              tube_state = stt::TubeState{s->value.t, s->value.x};
              log.warn("resuming a run in progress at t = {:.3f} s: tube centre set to x",
                       s->value.t);
            } else {
              tube_state.t = s->value.t;
            }
          } else if (s->value.t > tube_state.t) {
            tube_state = law->advance(tube_state, *last_sample, s->value.t - tube_state.t);
          }
          tube_state.t = s->value.t;
          stt::TubeSample sample = law->evaluate(tube_state, e->value.output.estimates);
          sample.merges += e->value.output.merges;
          publish(sample, s->meta.seq, s->meta.stamp_ns);
          last_sample = sample;
        }
      }
      report.input_age = state ? Seconds(now - state->arrival) : 1e300;
      if (est) report.input_age = std::max(report.input_age, Seconds(now - est->arrival));
    }
    report.state = HealthState::kRunning;
    report.dropped = drops.total();
    report.deadline_missed = states.deadline_missed() + estimates.deadline_missed();
    health.update(report, stamp, next_k);
  }
  report.state = code == kExitOk ? HealthState::kStopping : HealthState::kFault;
  health.update(report, stamp, next_k, true);
  log.info("published {} tube samples, dropped {} messages", report.processed, drops.total());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return RunService(
      argc, argv, kTubeGeneratorNode, "Spatiotemporal tube generator of the STT stack (Fast DDS)",
      ServiceEndpoints{{kTubeTopic, kHealthTopic},
                       {kPlantStateTopic, kObstacleEstimatesTopic, kSimEventsTopic}},
      [](CLI::App& app) {
        app.add_option("--rate-hz", g_rate_hz, "realtime: tube update rate")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--idle-timeout", g_idle_timeout,
                       "lockstep: s without input after the start before giving up")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        app.add_option("--resume-after", g_resume_after,
                       "realtime: a first plant state later than this (s) means a restart in a "
                       "running run; the tube then resumes on the plant's configuration")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
      },
      Run);
}
