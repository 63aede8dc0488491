#include "plant_io.hpp"

#include <chrono>

#include "stt/dds/topics.hpp"
#include "stt/input_bound.hpp"

namespace stt::dds {
namespace {

std::string Profile(const char* topic, bool realtime, Endpoint endpoint) {
  return QosProfileName(topic, realtime, endpoint);
}

}  // namespace

PlantIo::PlantIo(const ServiceOptions& o, spdlog::logger& log)
    : log_(log),
      participant_(kPlantSimNode, o.domain),
      commands(participant_, kCommandTopic, Profile(kCommandTopic, o.realtime, Endpoint::kReader),
               o.realtime ? CommandReader::Mode::kMailbox : CommandReader::Mode::kQueue),
      tubes(participant_, kTubeTopic, Profile(kTubeTopic, o.realtime, Endpoint::kReader),
            o.realtime ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue),
      state_writer_(participant_, kPlantStateTopic,
                    Profile(kPlantStateTopic, o.realtime, Endpoint::kWriter)),
      event_writer_(participant_, kSimEventsTopic,
                    Profile(kSimEventsTopic, o.realtime, Endpoint::kWriter)),
      run_control_writer_(participant_, kRunControlTopic,
                          Profile(kRunControlTopic, o.realtime, Endpoint::kWriter)),
      health_in_(participant_, kHealthTopic, Profile(kHealthTopic, o.realtime, Endpoint::kReader),
                 HealthMonitor::HealthReader::Mode::kQueue),
      health_(participant_, kPlantSimNode, o.health_period) {}

std::string PlantIo::wait_for_stack(double timeout_s, int extra_readers) {
  // State: world + tube generator + controller; run control: the three stages (the simulator
  // ends the run, so it waits for them; a bridge need not); sim events: only the extra readers.
  const int x = extra_readers;
  return WaitForMatches({{&state_writer_, 3 + x},
                         {&run_control_writer_, 3 + x},
                         {&event_writer_, x},
                         {&commands, 1},
                         {&tubes, 1}},
                        timeout_s, StopFlag());
}

void PlantIo::publish_step(std::int64_t k, std::int64_t stamp_ns, const PlantState& state) {
  const Meta meta{stamp_ns, k, kPlantSimNode};
  stt_msgs::msg::PlantState sm = ToMsg(state, meta);
  latency.state_sent(k, std::chrono::steady_clock::now());
  last_state_seq_ = k;
  if (!state_writer_.write(sm)) log_.warn("state for step {} not written", k);
}

void PlantIo::publish_event(SimEventKind kind, std::int64_t k, double t, double value,
                            const std::string& detail) {
  stt_msgs::msg::SimEvent m =
      ToMsg(SimEvent{t, kind, -1, value, detail}, Meta{TimeToNs(t), k, kPlantSimNode});
  if (!event_writer_.write(m)) log_.error("sim event '{}' not written", detail);
}

void PlantIo::publish_run_control(RunControlKind kind, std::int64_t k, double t,
                                  const std::string& detail) {
  stt_msgs::msg::RunControl m =
      ToMsg(RunControlEvent{t, kind, detail}, Meta{TimeToNs(t), k, kPlantSimNode});
  if (!run_control_writer_.write(m)) log_.error("run control '{}' not written", detail);
}

void PlantIo::health_tick(HealthReport& report, std::int64_t stamp_ns, std::int64_t k, bool force) {
  others.take(health_in_, drops, log_);
  report.dropped = drops.total();
  report.deadline_missed = commands.deadline_missed() + tubes.deadline_missed();
  health_.update(report, stamp_ns, k, force);
}

void PlantIo::fault(StackReport& report, std::int64_t k, double t, const std::string& what) {
  report.fault_log.push_back("t = " + std::to_string(t) + " s: " + what);
  log_.warn("FAULT {}", what);
  publish_run_control(RunControlKind::kFault, k, t, what);
}

void PlantIo::note_staleness(StackReport& report, bool& was, bool stale, const char* input,
                             const char* consequence, double stale_s, std::int64_t k, double t) {
  if (stale == was) return;
  was = stale;
  if (!stale) return log_.info("{} fresh again at t = {:.3f} s", input, t);
  fault(
      report, k, t,
      std::string(input) + " stale (older than " + std::to_string(stale_s) + " s): " + consequence);
}

bool PlantIo::refuses(const ControlOutput& command, const std::optional<Vec>& bound,
                      std::int64_t seq) {
  if (!bound) return false;
  const CommandCheck check = CheckCommand(command.tau, *bound);
  if (check == CommandCheck::kOk) return false;
  drops.drop(kCommandTopic, ToString(check));
  if (check == CommandCheck::kOutOfRange) ++commands_beyond_bound_;  // stack_report.json
  log_.warn("dropped a command: {} (seq {})", ToString(check), seq);
  return true;
}

std::optional<ControlOutput> PlantIo::fresh_command(double stale_s, int dimension,
                                                    const std::optional<Vec>& bound) {
  const Latest<stt_msgs::msg::Command>* c = commands.latest();
  if (c == nullptr) return std::nullopt;
  const auto now = std::chrono::steady_clock::now();
  latency.command_seen(*c);
  latency.step_read(last_state_seq_, now);
  if (Seconds(now - c->arrival) > stale_s) return std::nullopt;
  if (c->count != last_command_count_) {
    last_command_count_ = c->count;
    last_command_ok_ = false;
    auto in = FromMsg(c->msg, dimension, drops);
    if (!in) return std::nullopt;
    // Beyond the input bound: the stack never sends it, so it is garbage (contract item 2).
    if (refuses(in->value.control, bound, in->meta.seq)) return std::nullopt;
    last_command_ = in->value.control;
    last_command_ok_ = true;
  }
  if (!last_command_ok_) return std::nullopt;
  return last_command_;
}

std::optional<bool> PlantIo::tube_stale(double stale_s, int dimension, TubeSample& tube) {
  const Latest<stt_msgs::msg::Tube>* t = tubes.latest();
  if (t == nullptr) return std::nullopt;
  if (auto in = FromMsg(t->msg, dimension, drops)) tube = in->value;
  return Seconds(std::chrono::steady_clock::now() - t->arrival) > stale_s;
}

bool PlantIo::end_run(const RunSummary& summary, StackReport& report, const std::string& out_dir,
                      std::int64_t k, double ack_timeout_s) {
  report.dropped_messages = drops.total();
  report.commands_beyond_bound = commands_beyond_bound_;
  report.command_deadline_missed = commands.deadline_missed();
  report.tube_deadline_missed = tubes.deadline_missed();
  if (!out_dir.empty()) {
    WriteStackReport(out_dir + "/stack_report.json", report, summary, others, latency);
  }
  const bool aborted = summary.outcome == RunOutcome::kFault;
  publish_run_control(aborted ? RunControlKind::kAborted : RunControlKind::kFinished, k,
                      summary.sim_time, ToString(summary.outcome));
  return run_control_writer_.wait_for_acknowledgments(ack_timeout_s);
}

}  // namespace stt::dds
