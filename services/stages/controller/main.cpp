// stt-controller: tube + plant state -> stt::ControllerStage -> command (tau and diagnostics).
// Lockstep: for each step k (state k and tube k both in), compute and publish with seq k, on the
// listener thread of the input that completed the pair (stt::dds::StepOnArrival, as in realtime).
// Realtime: event-driven. The input readers' listener threads run the realtime step themselves
// on each new plant state or tube (no hand-off to another thread on the sense-to-act path). The
// step evaluates the newest tube sample at that state's time (stt::ControllerStage::StepOnHeldTube,
// within --tube-age) and publishes the command of that state. An input that is not fresh (state
// or tube arrival older than --stale, tube sample older than --tube-age in the state's time, or
// its writer's liveliness lost) is replaced by the bounded brake (|tau_i| <= tau_max_i), flagged
// kControlStaleInput, counted and reported as health DEGRADED; inputs stale continuously for
// --stale-fault end the controller with a fault (the loop and its supervision are the stages':
// stt::dds::RunStage). Without a new state there is nothing to command (the plant applies its
// own bounded brake to a stale command).
// In both modes the command's header carries the seq and stamp of the plant state it was
// computed from (the plant simulator matches them to measure sense-to-act latency). The funnel
// is a function of the time since the run's start (stt::RunTimeBase: any epoch).
#include <chrono>

#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
namespace msg = stt_msgs::msg;

struct ControllerOptions : StageOptions {
  double tube_age_s = 0.05;  // realtime: largest |t_state - t_tube| the tube is extrapolated over
};

class Controller final : public ServiceStage {
  using StateReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  using TubeReader = Reader<msg::Tube, msg::TubePubSubType>;

 public:
  Controller(const stt::Scenario& scenario, const ServiceOptions& o, const ControllerOptions& opt,
             spdlog::logger& logger)
      : ServiceStage(kControllerNode, o, logger),
        n_(scenario.dimension),
        tube_age_s_(opt.tube_age_s),
        // Realtime: only samples the adapters accept reach the mailboxes (a writer flooding
        // garbage cannot displace the newest valid sample); the refused ones count as dropped.
        states_(participant, kPlantStateTopic,
                QosProfileName(kPlantStateTopic, rt, Endpoint::kReader),
                rt ? StateReader::Mode::kMailbox : StateReader::Mode::kQueue, &wake,
                AcceptedByAdapter<msg::PlantState>(n_), &on_arrival),
        tubes_(participant, kTubeTopic, QosProfileName(kTubeTopic, rt, Endpoint::kReader),
               rt ? TubeReader::Mode::kMailbox : TubeReader::Mode::kQueue, &wake,
               AcceptedByAdapter<msg::Tube>(n_), &on_arrival),
        commands_(participant, kCommandTopic, QosProfileName(kCommandTopic, rt, Endpoint::kWriter)),
        stage_(scenario),
        lockstep_(states_, tubes_, n_, common.drops, log) {}

  std::vector<MatchRequirement> endpoints() const override {
    return {{&states_, 1}, {&tubes_, 1}, {&commands_, 1}};
  }
  const char* endpoints_text() const override { return "plant state, tube, command"; }
  void on_matched() override { started_ = std::chrono::steady_clock::now(); }
  stt::RunTimeBase* time_base() override { return &time_base_; }

  // Lockstep: read -> step -> write for every complete (state k, tube k), in order.
  int lockstep_step() override {
    int steps = 0;
    while (auto in = lockstep_.take_ready(next_k_)) {
      const stt::PlantState& s = in->first.value;
      publish(stage_.Step(relative(s), in->second.value), s.t, next_k_, TimeToNs(s.t));
      ++next_k_;
      ++steps;
    }
    return steps;
  }
  // Realtime: supervision and, for a new state, its command (the bounded brake unless fresh).
  const char* realtime_step(SteadyTime now) override {
    const Latest<msg::PlantState>* state = states_.latest();
    const Latest<msg::Tube>* tube = tubes_.latest();
    const bool new_state = state != nullptr && state->count != last_state_count_;
    if (new_state) last_state_count_ = state->count;
    state_age_ = AgeOf(state, now, started_);
    tube_age_ = AgeOf(tube, now, started_);
    const bool plant_lost = states_.writer_lost(), tube_lost = tubes_.writer_lost();
    const char* why = "";
    if (!state_age_.fresh(options.stale) || plant_lost) {
      why = plant_lost ? "plant state: writer liveliness lost" : "plant state stale or missing";
    } else if (!tube_age_.fresh(options.stale) || tube_lost) {
      why = tube_lost ? "tube: writer liveliness lost" : "tube stale or missing";
    }
    if (!new_state) return why;
    const auto s = FromMsg(state->msg, n_, common.drops);
    if (!s) return "plant state unusable";
    const auto t = tube ? FromMsg(tube->msg, n_, common.drops) : std::nullopt;
    if (*why == '\0' && !t) why = "tube sample unusable";
    std::optional<stt::ControlOutput> u;
    if (*why == '\0') {
      u = stage_.StepOnHeldTube(relative(s->value), t->value, s->value.t, tube_age_s_);
      if (!u) why = "tube sample older than --tube-age in the state's time";
    }
    publish(u ? *u : stage_.BrakeOutput(s->value.v), s->value.t, s->meta.seq, s->meta.stamp_ns);
    return why;
  }
  const char* lost_writer() override {
    if (states_.writer_lost()) return "the plant state's writer";
    return tubes_.writer_lost() ? "the tube's writer" : nullptr;
  }
  void fill_health(HealthReport& report) const override {
    report.processed = processed_;
    report.flags = flags_;
    report.dropped = common.drops.total() + states_.rejected() + tubes_.rejected();
    report.deadline_missed = states_.deadline_missed() + tubes_.deadline_missed();
  }
  double input_age_s() const override { return OldestHealthAge(state_age_, tube_age_); }
  std::string input_ages() const override {
    return "state age " + state_age_.text() + ", tube age " + tube_age_.text();
  }
  OutputStamp last_output() const override { return {stamp_, next_k_}; }
  Texts texts() const override {
    return {"plant simulator or tube generator", "commanding the bounded brake",
            "inputs fresh again: nominal control resumed"};
  }
  void log_stale_inputs(spdlog::logger& logger) override {
    const auto ls = states_.liveliness();
    const auto lt = tubes_.liveliness();
    logger.info("liveliness: plant state writers {} alive / {} not (lease {:.3f} s), tube {} / {}",
                ls.alive, ls.not_alive, ls.lease_s, lt.alive, lt.not_alive);
  }
  void log_summary() const override {
    log.info(
        "published {} commands ({} with the stale brake), dropped {} messages; "
        "requested-deadline misses: plant state {}, tube {}",
        processed_, common.report.stale, common.report.dropped, states_.deadline_missed(),
        tubes_.deadline_missed());
  }

 private:
  // The state on the run's time (the funnel rho_v(t) starts at the run's start).
  stt::PlantState relative(stt::PlantState s) {
    s.t = time_base_.relative(s.t);
    return s;
  }
  // Write: the command of the state, with its seq and header stamp.
  void publish(const stt::ControlOutput& u, double t, std::int64_t seq, std::int64_t ns) {
    msg::Command m = ToMsg(CommandSample{t, u}, Meta{ns, seq, kControllerNode});
    if (!commands_.write(m)) log.warn("command for step {} not written", seq);
    ++processed_;
    flags_ = u.flags;
    stamp_ = ns;
  }

  const int n_;
  const double tube_age_s_;
  StateReader states_;
  TubeReader tubes_;
  Writer<msg::Command, msg::CommandPubSubType> commands_;
  const stt::ControllerStage stage_;
  LockstepInputs<StateReader, TubeReader> lockstep_;
  stt::RunTimeBase time_base_;
  SteadyTime started_ = std::chrono::steady_clock::now();
  InputAge state_age_, tube_age_;  // realtime: at the last pass
  std::uint64_t last_state_count_ = 0, processed_ = 0;
  std::uint32_t flags_ = 0;
  std::int64_t next_k_ = 0, stamp_ = 0;
};

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const ControllerOptions& opt,
        spdlog::logger& log) {
  Controller controller(scenario, o, opt, log);
  return RunStage(controller, opt);
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<ControllerOptions>(
      argc, argv, kControllerNode, "Input-constrained controller of the STT stack (Fast DDS)",
      ServiceEndpoints{{kCommandTopic, kHealthTopic},
                       {kPlantStateTopic, kTubeTopic, kRunControlTopic}},
      [](CLI::App& app, ControllerOptions& o) {
        AddStageOptions(app, o);
        app.add_option("--tube-age", o.tube_age_s,
                       "realtime: largest |t_state - t_tube| in s over which the tube sample is "
                       "extrapolated to the state's time (beyond: the bounded brake)")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      Run);
}
