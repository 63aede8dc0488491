// stt-plant-sim: the simulated "unknown" plant (stt::plant, Bullet) and the owner of the run's
// outputs. Publishes plant state and noisy obstacle measurements for step k, applies the command
// for step k, reports Bullet contacts as sim events, records every step (trace.csv,
// obstacles.csv, summary.json through stt::RunOutputWriter, aggregates through
// stt::SummaryAccumulator / stt::SettleDetector) so the numbers match stt-sim.
// Lockstep: the plant steps only once the command (and the tube) for step k arrived; a stage
// that does not answer within --timeout is a reported fault (exit 3), not a hang.
// Realtime: steps at 1/dt on wall time; a missing or stale command is replaced by the bounded
// brake InputConstrainedController::brake(v). Sense-to-act latency: the steady_clock time of each
// state publish is kept by seq (ring buffer); the first arrival of a command carrying that seq
// (the controller copies the state's seq into the command header) gives one latency sample,
// reported with the readers' deadline misses in stack_report.json.
// Exit: 0 task met, 1 task not met, 2 configuration error, 3 fault.
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include "stt/closed_loop.hpp"
#include "stt/controller.hpp"
#include "stt/dds/latency.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/feasibility.hpp"
#include "stt/plant/plant.hpp"
#include "stt/run_outputs.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/HealthPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/SimEventsPubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;

bool g_allow_infeasible = false;
stt::OutputOptions g_outputs;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

bool TaskMet(const stt::Scenario& s, const stt::RunSummary& r) {
  const bool input_ok = s.method != stt::Method::kInputConstrained || r.max_tau_ratio <= 1.0;
  return r.reached && r.tube_exits == 0 && r.collisions == 0 && input_ok;
}

std::string JsonEscape(const std::string& in) {
  std::string out;
  for (char c : in) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

class Plant {
 public:
  Plant(const stt::Scenario& s, const ServiceOptions& o, spdlog::logger& log,
        const stt::FeasibilityReport& report)
      : s_(s),
        o_(o),
        log_(log),
        rt_(o.realtime),
        n_(s.dimension),
        participant_(kPlantSimNode, o.domain),
        state_writer_(participant_, kPlantStateTopic,
                      QosProfileName(kPlantStateTopic, rt_, Endpoint::kWriter)),
        meas_writer_(participant_, kObstacleMeasurementsTopic,
                     QosProfileName(kObstacleMeasurementsTopic, rt_, Endpoint::kWriter)),
        event_writer_(participant_, kSimEventsTopic,
                      QosProfileName(kSimEventsTopic, rt_, Endpoint::kWriter)),
        commands_(participant_, kCommandTopic,
                  QosProfileName(kCommandTopic, rt_, Endpoint::kReader),
                  rt_ ? CommandReader::Mode::kMailbox : CommandReader::Mode::kQueue),
        tubes_(participant_, kTubeTopic, QosProfileName(kTubeTopic, rt_, Endpoint::kReader),
               rt_ ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue),
        health_in_(participant_, kHealthTopic, QosProfileName(kHealthTopic, rt_, Endpoint::kReader),
                   HealthReader::Mode::kQueue),
        health_(participant_, kPlantSimNode, o.health_period),
        brake_law_(s.controller),
        summary_(s, report),
        settle_(s),
        plant_(stt::plant::MakePlant(s.plant, s.dimension)),
        initial_(stt::InitialObstacles(s)) {
    if (!o.out.empty()) writer_ = std::make_unique<stt::RunOutputWriter>(o.out, n_, g_outputs);
  }

  int run() {
    health_.update(report_, 0, 0, true);
    const std::string unmatched = WaitForMatches({{&state_writer_, 2},
                                                  {&meas_writer_, 1},
                                                  {&event_writer_, 3},
                                                  {&commands_, 1},
                                                  {&tubes_, 1}},
                                                 o_.match_timeout, StopFlag());
    if (!unmatched.empty()) {
      log_.error("{}", unmatched);
      return StopRequested() ? kExitFault : kExitFault;
    }
    AnnounceReady(kPlantSimNode, o_.out, "matched");
    log_.info("matched: tracker, tube generator, controller");
    publish_event(SimEventKind::kRunStarted, 0.0, -1, 0.0, "run started");
    const auto wall_start = Clock::now();
    const int code = rt_ ? run_realtime() : run_lockstep();
    const stt::RunSummary summary = summary_.finish(Seconds(Clock::now() - wall_start));
    const bool met = code == kExitOk && TaskMet(s_, summary);
    if (writer_) writer_->write_summary(summary);
    write_stack_report(summary, code);
    const std::string end = code == kExitOk ? (met ? "task met" : "task not met") : fault_;
    publish_event(code == kExitOk ? SimEventKind::kRunFinished : SimEventKind::kRunAborted,
                  summary.sim_time, -1, 0.0, end);
    event_writer_raw_wait();
    log_.info(
        "{}: reached {} at {:.3f} s, max |tau|/tau_max {:.4f}, tube exits {}, collisions {}, "
        "min clearance {:.4f}, {} steps, {:.2f} s wall; dropped {}, stale commands {}; deadline "
        "misses: command {}, tube {}",
        end, summary.reached ? "yes" : "no", summary.reach_time, summary.max_tau_ratio,
        summary.tube_exits, summary.collisions, summary.min_clearance, summary.steps,
        summary.wall_time, drops_.total(), stale_commands_, commands_.deadline_missed(),
        tubes_.deadline_missed());
    if (rt_) {
      log_.info(
          "sense-to-act latency (us): {} samples, mean {:.1f}, p50 {:.1f}, p99 {:.1f}, max {:.1f}",
          latency_.count(), latency_.mean_us(), latency_.percentile_us(0.5),
          latency_.percentile_us(0.99), latency_.max_us());
    }
    report_.state = HealthState::kStopping;
    health_.update(report_, stamp_, k_, true);
    if (code != kExitOk) return code;
    return met ? kExitOk : kExitTaskFailed;
  }

 private:
  using CommandReader = Reader<msg::Command, msg::CommandPubSubType>;
  using TubeReader = Reader<msg::Tube, msg::TubePubSubType>;
  using HealthReader = Reader<msg::Health, msg::HealthPubSubType>;

  std::int64_t last_step() const {
    return static_cast<std::int64_t>(std::ceil(s_.sim.duration / s_.sim.dt - 1e-9));
  }

  // Publishes state k and the measurements of step k; returns the truth at t_k.
  std::vector<stt::Obstacle> publish_step(std::int64_t k, const stt::PlantState& state) {
    std::vector<stt::Obstacle> truth = stt::TrueObstaclesAt(initial_, state.t);
    MeasurementBatch batch{state.t,
                           stt::MeasureObstacles(truth, state.t, k, s_.obstacles.measurement_noise,
                                                 s_.obstacles.measurement_seed)};
    stamp_ = StepStampNs(k, s_.sim.dt);
    const Meta meta{stamp_, k, kPlantSimNode};
    msg::ObstacleMeasurements mm = ToMsg(batch, meta);
    msg::PlantState sm = ToMsg(state, meta);
    if (!meas_writer_.write(mm)) log_.warn("measurements for step {} not written", k);
    PublishStamp& slot = published_[static_cast<std::size_t>(k) % published_.size()];
    slot.seq = k;
    slot.sent = Clock::now();
    if (!state_writer_.write(sm)) log_.warn("state for step {} not written", k);
    return truth;
  }

  // Record, summary, contact event; true when the run should end after this step.
  bool record(std::int64_t k, const stt::PlantState& state, const stt::TubeSample& tube,
              const stt::ControlOutput& control, const std::vector<stt::Obstacle>& truth) {
    stt::StepRecord r;
    r.k = k;
    r.state = state;
    r.tube = tube;
    r.control = control;
    r.clearance = stt::Clearance(state.x, truth);
    balls_.resize(truth.size());
    for (std::size_t j = 0; j < truth.size(); ++j)
      balls_[j] = stt::Ball{truth[j].center, truth[j].radius};
    r.contact = plant_->in_contact(balls_);
    summary_.add(r);
    if (writer_) writer_->write_step(r, truth);
    if (r.contact && !in_contact_) {
      publish_event(SimEventKind::kContact, state.t, -1, r.clearance,
                    "plant body in contact with an obstacle (Bullet)");
      log_.warn("contact at t = {:.3f} s (clearance {:.4f})", state.t, r.clearance);
    }
    in_contact_ = r.contact;
    ++report_.processed;
    return settle_.update(r) || k >= last_step();
  }

  int run_lockstep() {
    std::map<std::int64_t, CommandSample> commands;
    std::map<std::int64_t, stt::TubeSample> tubes;
    const double dt = s_.sim.dt;
    for (k_ = 0;; ++k_) {
      if (StopRequested()) return fault("stopped by a signal at step " + std::to_string(k_));
      stt::PlantState state = plant_->state();
      state.t = StepTime(k_, dt);
      const std::vector<stt::Obstacle> truth = publish_step(k_, state);
      const auto asked = Clock::now();
      // Wait for the answers of step k.
      for (;;) {
        collect(commands, tubes);
        if (commands.count(k_) && tubes.count(k_)) break;
        if (StopRequested()) return fault("stopped by a signal at step " + std::to_string(k_));
        if (Seconds(Clock::now() - asked) > o_.timeout) {
          std::string who = !tubes.count(k_) ? "tube generator (or obstacle tracker): no tube"
                                             : "controller: no command";
          return fault("stage timeout at step " + std::to_string(k_) +
                       " (t = " + std::to_string(state.t) + " s): " + who + " within " +
                       std::to_string(o_.timeout) + " s");
        }
        commands_.wait(0.01);
      }
      const stt::ControlOutput control = commands[k_].control;
      const bool done = record(k_, state, tubes[k_], control, truth);
      commands.erase(commands.begin(), commands.upper_bound(k_));
      tubes.erase(tubes.begin(), tubes.upper_bound(k_));
      health_tick();
      if (done) return kExitOk;
      plant_->step(control.tau, dt);
    }
  }

  void collect(std::map<std::int64_t, CommandSample>& commands,
               std::map<std::int64_t, stt::TubeSample>& tubes) {
    msg::Command cm;
    while (commands_.take(cm)) {
      if (auto c = FromMsg(cm, n_, drops_))
        commands[c->meta.seq] = c->value;
      else
        log_.warn("dropped a command: {}", drops_.last_reason());
    }
    msg::Tube tm;
    while (tubes_.take(tm)) {
      if (auto t = FromMsg(tm, n_, drops_))
        tubes[t->meta.seq] = t->value;
      else
        log_.warn("dropped a tube sample: {}", drops_.last_reason());
    }
  }

  int run_realtime() {
    const double dt = s_.sim.dt;
    // Hold step 0 until the stack answers once, so the record never starts without a tube.
    const auto wait_start = Clock::now();
    for (;;) {
      stt::PlantState state = plant_->state();
      state.t = 0.0;
      publish_step(0, state);
      if (commands_.latest() && tubes_.latest()) break;
      if (StopRequested()) return fault("stopped by a signal before the start");
      if (Seconds(Clock::now() - wait_start) > o_.timeout) {
        return fault(std::string("no ") + (tubes_.latest() ? "command" : "tube") + " within " +
                     std::to_string(o_.timeout) + " s of the start");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
    const auto start = Clock::now();
    bool tube_stale = false;
    for (k_ = 0;; ++k_) {
      if (StopRequested()) return fault("stopped by a signal at step " + std::to_string(k_));
      std::this_thread::sleep_until(start + k_ * period);
      stt::PlantState state = plant_->state();
      state.t = StepTime(k_, dt);
      const std::vector<stt::Obstacle> truth = publish_step(k_, state);
      const auto now = Clock::now();
      // Latest inputs (zero-order hold).
      stt::ControlOutput control;
      bool stale = true;
      if (auto c = commands_.latest()) {
        note_latency(*c);
        if (Seconds(now - c->arrival) <= o_.stale) {
          if (auto in = FromMsg(c->msg, n_, drops_)) {
            control = in->value.control;
            stale = false;
          }
        }
      }
      if (stale) {
        control = stt::ControlOutput{};
        control.tau = brake_law_.brake(state.v);
        control.flags = stt::kControlStaleInput;
        control.v_r = control.e_v = control.rho_v = control.eps_v = stt::Vec::Zero(n_);
        ++stale_commands_;
      }
      if (stale != command_stale_) {
        if (stale)
          note_fault("command stale (older than " + std::to_string(o_.stale) +
                         " s): plant applies the bounded brake",
                     state.t);
        else
          log_.info("commands fresh again at t = {:.3f} s", state.t);
        command_stale_ = stale;
      }
      if (auto t = tubes_.latest()) {
        if (auto in = FromMsg(t->msg, n_, drops_)) last_tube_ = in->value;
        const bool ts = Seconds(now - t->arrival) > o_.stale;
        if (ts != tube_stale) {
          if (ts)
            note_fault("tube stale (older than " + std::to_string(o_.stale) +
                           " s): tube generator not answering",
                       state.t);
          else
            log_.info("tube fresh again at t = {:.3f} s", state.t);
          tube_stale = ts;
        }
      }
      report_.stale = stale_commands_;
      report_.state = (stale || tube_stale) ? HealthState::kDegraded : HealthState::kRunning;
      const bool done = record(k_, state, last_tube_, control, truth);
      health_tick();
      if (done) return kExitOk;
      plant_->step(control.tau, dt);
    }
  }

  // One sense-to-act sample per state seq: the first arrival (DDS listener time) of a command
  // with that seq minus the time the state was handed to DataWriter::write. Seq 0 is skipped (it
  // is published repeatedly while the stack starts). Commands overwritten in the mailbox before
  // the loop looked are not sampled; nothing here allocates or waits.
  void note_latency(const Latest<msg::Command>& c) {
    const std::int64_t seq = c.msg.header().seq();
    if (seq <= last_latency_seq_) return;
    last_latency_seq_ = seq;
    const PublishStamp& p = published_[static_cast<std::size_t>(seq) % published_.size()];
    if (p.seq != seq || c.first_arrival < p.sent) {
      ++latency_unmatched_;
      return;
    }
    latency_.add(c.first_arrival - p.sent);
  }

  void note_fault(const std::string& what, double t) {
    ++faults_;
    fault_log_.push_back("t = " + std::to_string(t) + " s: " + what);
    log_.warn("FAULT {}", what);
    publish_event(SimEventKind::kFault, t, -1, 0.0, what);
  }

  int fault(const std::string& what) {
    fault_ = what;
    fault_log_.push_back(what);
    ++faults_;
    log_.error("FAULT {}", what);
    publish_event(SimEventKind::kFault, StepTime(k_, s_.sim.dt), -1, 0.0, what);
    report_.state = HealthState::kFault;
    report_.detail = what;
    return kExitFault;
  }

  void health_tick() {
    msg::Health hm;
    while (health_in_.take(hm)) {
      auto h = FromMsg(hm, drops_);
      if (!h) continue;
      const HealthState before =
          last_health_.count(h->value.node) ? last_health_[h->value.node] : HealthState::kStarting;
      last_health_[h->value.node] = h->value.state;
      last_deadline_missed_[h->value.node] = h->value.deadline_missed;
      if (h->value.state != before &&
          (h->value.state == HealthState::kDegraded || h->value.state == HealthState::kFault)) {
        log_.warn("health of {}: {} ({}; stale cycles {}, dropped {})", h->value.node,
                  ToString(h->value.state), h->value.detail, h->value.stale, h->value.dropped);
      }
    }
    report_.dropped = drops_.total();
    report_.deadline_missed = commands_.deadline_missed() + tubes_.deadline_missed();
    health_.update(report_, stamp_, k_);
  }

  void publish_event(SimEventKind kind, double t, std::int32_t id, double value,
                     const std::string& detail) {
    SimEvent e{t, kind, id, value, detail};
    msg::SimEvent m = ToMsg(e, Meta{TimeToNs(t), k_, kPlantSimNode});
    event_writer_.write(m);
  }

  // Gives the reliable end-of-run event a moment to reach every stage.
  void event_writer_raw_wait() { std::this_thread::sleep_for(std::chrono::milliseconds(200)); }

  void write_stack_report(const stt::RunSummary& summary, int code) {
    if (o_.out.empty()) return;
    std::ofstream f(std::filesystem::path(o_.out) / "stack_report.json");
    f << "{\n  \"clock\": \"" << (rt_ ? "realtime" : "lockstep") << "\",\n";
    f << "  \"exit_code\": " << code << ",\n";
    f << "  \"task_met\": " << (code == kExitOk && TaskMet(s_, summary) ? "true" : "false")
      << ",\n";
    f << "  \"faults\": " << faults_ << ",\n  \"fault_log\": [";
    for (std::size_t i = 0; i < fault_log_.size(); ++i) {
      f << (i ? ", " : "") << "\"" << JsonEscape(fault_log_[i]) << "\"";
    }
    f << "],\n  \"dropped_messages\": " << drops_.total() << ",\n";
    f << "  \"stale_commands\": " << stale_commands_ << ",\n";
    // Requested-deadline misses: this process's readers now, the other processes as of their
    // last health message (published once per --health-period, so up to that period old).
    f << "  \"deadline_missed\": {\"" << kPlantSimNode
      << "\": {\"command\": " << commands_.deadline_missed()
      << ", \"tube\": " << tubes_.deadline_missed() << "}, \"last_health\": {";
    bool first = true;
    for (const auto& [node, missed] : last_deadline_missed_) {
      f << (first ? "" : ", ") << "\"" << JsonEscape(node) << "\": " << missed;
      first = false;
    }
    f << "}},\n";
    if (rt_) {
      // State publish (steady_clock before DataWriter::write) -> first arrival of the command
      // for that state seq (listener time), in us.
      f << "  \"latency_us\": " << latency_.json() << ",\n";
      f << "  \"latency_unmatched\": " << latency_unmatched_ << ",\n";
    }
    f << "  \"steps\": " << summary.steps << "\n}\n";
  }

  const stt::Scenario& s_;
  const ServiceOptions& o_;
  spdlog::logger& log_;
  const bool rt_;
  const int n_;
  Participant participant_;
  Writer<msg::PlantState, msg::PlantStatePubSubType> state_writer_;
  Writer<msg::ObstacleMeasurements, msg::ObstacleMeasurementsPubSubType> meas_writer_;
  Writer<msg::SimEvent, msg::SimEventPubSubType> event_writer_;
  CommandReader commands_;
  TubeReader tubes_;
  HealthReader health_in_;
  HealthPublisher health_;
  const stt::InputConstrainedController brake_law_;
  stt::SummaryAccumulator summary_;
  stt::SettleDetector settle_;
  std::unique_ptr<stt::plant::Plant> plant_;
  const std::vector<stt::Obstacle> initial_;
  std::unique_ptr<stt::RunOutputWriter> writer_;
  std::vector<stt::Ball> balls_;
  DropCounter drops_;
  HealthReport report_;
  std::map<std::string, HealthState> last_health_;
  std::map<std::string, std::uint64_t> last_deadline_missed_;
  struct PublishStamp {
    std::int64_t seq = -1;
    Clock::time_point sent;
  };
  std::array<PublishStamp, 4096> published_{};
  std::int64_t last_latency_seq_ = 0;
  std::uint64_t latency_unmatched_ = 0;
  LatencyHistogram latency_;
  stt::TubeSample last_tube_;
  std::int64_t k_ = 0;
  std::int64_t stamp_ = 0;
  std::uint64_t stale_commands_ = 0;
  std::uint64_t faults_ = 0;
  std::vector<std::string> fault_log_;
  std::string fault_;
  bool in_contact_ = false;
  bool command_stale_ = false;
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, spdlog::logger& log) {
  stt::FeasibilityReport report;
  try {
    report = stt::CheckScenarioFeasibility(scenario);
  } catch (const std::exception& e) {
    log.error("scenario '{}' rejected: {}", o.scenario, e.what());
    return kExitConfig;
  }
  if (!report.feasible()) {
    log.error("infeasible design: {}", report.failure_message());
    if (!g_allow_infeasible) {
      log.error("refusing to run (use --allow-infeasible to run anyway)");
      return kExitConfig;
    }
  }
  Plant plant(scenario, o, log, report);
  return plant.run();
}

}  // namespace

int main(int argc, char** argv) {
  return RunService(
      argc, argv, kPlantSimNode,
      "Plant simulator (Bullet) of the STT stack (Fast DDS); writes the run outputs",
      ServiceEndpoints{
          {kPlantStateTopic, kObstacleMeasurementsTopic, kSimEventsTopic, kHealthTopic},
          {kCommandTopic, kTubeTopic, kHealthTopic}},
      [](CLI::App& app) {
        app.add_flag("--allow-infeasible", g_allow_infeasible,
                     "run even when the feasibility check fails");
        app.add_option("--trace-every", g_outputs.trace_every, "write every N-th step to trace.csv")
            ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
        app.add_option("--obstacles-every", g_outputs.obstacles_every,
                       "write the true obstacles every N-th step to obstacles.csv")
            ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
      },
      Run);
}
