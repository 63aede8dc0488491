// The skeleton every service shares: command-line options, the checks that run before any DDS
// entity exists, logging, signal handling, readiness files, the periodic health message, and the
// input plumbing of the two clock modes (LockstepInputs joins two streams by seq; realtime
// readers hand over their newest sample through a RealtimeBuffer), and for the stages of the
// stack ServiceStage and RunStage: a stage's main.cpp is then its options and its class (its
// readers, writers and step: read its inputs, call the pure step, write its output); the loop
// and its supervision are StageLoop's (stt/dds/stage_loop.hpp).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "stt/dds/adapters.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/seq_join.hpp"
#include "stt/dds/stage_loop.hpp"
#include "stt/run.hpp"
#include "stt/run_time_base.hpp"
#include "stt/scenario.hpp"
#include "stt/step_clock.hpp"
#include "stt_msgs/msg/HealthPubSubTypes.h"
#include "stt_msgs/msg/RunControlPubSubTypes.h"
#include "stt_msgs/msg/SimEventPubSubTypes.h"

namespace stt::dds {

// Which --partition values a process takes: one partition (the services, stt-replay: they
// publish), or also kEveryPartition, the default of the tools that only read (stt-record,
// stt-topic).
enum class PartitionChoice { kOne, kOneOrEvery };

// The options of every DDS process, services and tools (stt-record, stt-replay, stt-topic) alike:
// where its participant lives and how it is secured.
struct ParticipantOptions {
  std::string profile;  // --profile XML (default: $STT_DDS_PROFILE or deploy/profiles/loopback.xml)
  int domain = 0;       // --domain ID (0..232)
  std::string secure;   // --secure DIR: DDS-Security files (stt/dds/security.hpp); "" = plain
  std::string partition;  // --partition NAME: the run's DDS partition ("" = default)
  PartitionChoice partitions = PartitionChoice::kOne;  // what --partition takes (set by Add...)
};

// Adds --profile, --domain, --secure and --partition to `app` (the same names, checks and help
// for every process). With kOneOrEvery the partition defaults to kEveryPartition.
void AddParticipantOptions(CLI::App& app, ParticipantOptions& options, PartitionChoice partitions);

// The ParticipantSetup the options ask for (kEveryPartition: every_partition, no partition; the
// lossy test transport from the environment), checked (CheckParticipantSetup: throws ConfigError).
ParticipantSetup MakeParticipantSetup(const ParticipantOptions& options);

// Everything that runs before the first participant of process `node` exists: loads the profile
// file (and checks the endpoint profiles), sets the partition (and the lossy test transport of
// STT_DDS_LOSSY_UDP_DROP_PERCENT), and with --secure checks DIR/<node>'s files and enables
// DDS-Security. Throws ConfigError (SecurityError for the security files) naming the option.
void PrepareParticipant(const ParticipantOptions& options, const std::string& node,
                        const std::vector<std::string>& writer_profiles,
                        const std::vector<std::string>& reader_profiles);

// The one-line message of a configuration PrepareParticipant rejected: "security files rejected:
// ...", "DDS configuration rejected: ..." (profile, partition) or "configuration error: ...".
std::string RejectionMessage(const std::exception& error);

struct ServiceOptions : ParticipantOptions {
  std::string scenario;         // --scenario FILE (required)
  std::string out;              // --out DIR: log file and readiness file ("" = stderr only)
  bool realtime = false;        // --realtime (also when the scenario says sim.clock: realtime)
  double timeout = 5.0;         // --timeout s: lockstep stage timeout (a missing answer is a fault)
  double match_timeout = 30.0;  // --match-timeout s: waiting for the other processes
  double stale = 0.05;          // --stale s: realtime input age beyond which the stale brake acts
  double health_period = 1.0;   // --health-period s
  int rt_priority = 0;  // --rt-priority: realtime only, SCHED_FIFO priority of the process (0: off)
  int extra_readers = 0;  // --extra-readers N: readers outside the stack (stt-record) per writer
};

// Adds the shared options to `app`.
void AddServiceOptions(CLI::App& app, ServiceOptions& options);

// Exit codes of the services: the run's table (stt/run.hpp). The stages exit kExitOk when the
// run ended normally; the plant simulator exits with the run's outcome.
inline constexpr int kExitOk = ExitCode(RunOutcome::kTaskMet);
inline constexpr int kExitConfig = ExitCode(RunOutcome::kBadInput);  // nothing ran
inline constexpr int kExitFault = ExitCode(RunOutcome::kFault);  // no answer / no match / DDS error

// Logger to stderr and, with --out, to DIR/<node>.log. Also registered as spdlog's default.
std::shared_ptr<spdlog::logger> MakeLogger(const std::string& node, const std::string& out_dir);

// SIGINT/SIGTERM only set a flag (async-signal-safe); loops poll StopFlag().
void InstallStopHandlers();
const std::atomic<bool>& StopFlag();
bool StopRequested();

// The topics a service writes and reads; their QoS profile names follow from the clock mode.
struct ServiceEndpoints {
  std::vector<std::string> writes;
  std::vector<std::string> reads;
};

// Loads and validates the scenario, then PrepareParticipant (with every endpoint profile the
// service needs); throws ScenarioError / ConfigError / SecurityError. Sets `realtime` when the
// scenario's clock says so.
Scenario PrepareService(ServiceOptions& options, const std::string& node,
                        const ServiceEndpoints& endpoints);

// The whole main of a service: parses the options (shared ones plus `add_options`, which binds
// the service's own options struct), makes the logger, prepares (exit kExitConfig with the error
// on a bad option, scenario or profile, before any DDS entity exists), installs the stop handlers
// and calls `run`; a DdsError or any other exception from `run` is logged and gives kExitFault.
using ServiceRun = std::function<int(const Scenario&, const ServiceOptions&, spdlog::logger& log)>;
int RunService(int argc, char** argv, const std::string& node, const std::string& description,
               const ServiceEndpoints& endpoints, const std::function<void(CLI::App&)>& add_options,
               const ServiceRun& run);

// The same with the service's own options struct: `add_options` binds it to the command line,
// `run` receives it (no globals).
template <class Options>
int RunService(int argc, char** argv, const std::string& node, const std::string& description,
               const ServiceEndpoints& endpoints, void (*add_options)(CLI::App&, Options&),
               int (*run)(const Scenario&, const ServiceOptions&, const Options&,
                          spdlog::logger&)) {
  Options options;
  return RunService(
      argc, argv, node, description, endpoints,
      [&options, add_options](CLI::App& app) { add_options(app, options); },
      [&options, run](const Scenario& s, const ServiceOptions& o, spdlog::logger& log) {
        return run(s, o, options, log);
      });
}

// Options of the stages (world, tracker, tube generator, controller).
struct StageOptions {
  double idle_timeout_s = 60.0;  // lockstep: no input this long after the start is a fault
  double stale_fault_s = 10.0;   // realtime: inputs stale continuously this long is a fault
};
// --idle-timeout and --stale-fault.
void AddStageOptions(CLI::App& app, StageOptions& options);

// Writes DIR/<node>.ready (one line) after matching, and prints "READY <node>" on stdout.
void AnnounceReady(const std::string& node, const std::string& out_dir, const std::string& detail);

using SimEventReader = Reader<stt_msgs::msg::SimEvent, stt_msgs::msg::SimEventPubSubType>;
using RunControlReader = Reader<stt_msgs::msg::RunControl, stt_msgs::msg::RunControlPubSubType>;
// Takes every pending run-control message (the plant's, optional: none may ever come) and logs
// the one that ends the run; true when the run finished or was aborted (every stage leaves its
// loop then). A RUN_STARTED announces the run's time origin to `time_base` (when given).
bool TakeRunEnded(RunControlReader& run_control, DropCounter& drops, spdlog::logger& log,
                  RunTimeBase* time_base = nullptr);

// The sim time of step k, exactly as stt::RunClosedLoop computes it (stt/step_clock.hpp).
using ::stt::StepStampNs;
using ::stt::StepTime;

// Publishes a Health message every `period` seconds of wall time.
class HealthPublisher {
 public:
  HealthPublisher(Participant& participant, std::string node, double period_s);
  // Publishes when the period has passed (or `force`); cheap otherwise.
  void update(const HealthReport& report, std::int64_t stamp_ns, std::int64_t seq,
              bool force = false);
  // The last message of a stage: stopping after a normal end, fault otherwise (forced).
  void finish(HealthReport& report, int exit_code, std::int64_t stamp_ns, std::int64_t seq) {
    report.state = exit_code == kExitOk ? HealthState::kStopping : HealthState::kFault;
    update(report, stamp_ns, seq, true);
  }
  // Health messages DDS refused (they are periodic: the next one replaces a lost one).
  std::uint64_t failed_writes() const { return failed_writes_; }

 private:
  Writer<stt_msgs::msg::Health, stt_msgs::msg::HealthPubSubType> writer_;
  std::string node_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_;
  std::uint64_t failed_writes_ = 0;
};

// What every computing stage has besides its own topics: the run control it leaves on (optional:
// a plant need not publish it), its health message and the counter of the inputs it dropped.
struct StageCommon {
  StageCommon(Participant& participant, const std::string& node, const ServiceOptions& options);
  // The start of a stage: the first health message, then waiting until `endpoints` matched (not
  // run control: a plant need not publish it), then the readiness file. False, logged, when they
  // did not (a stop request or --match-timeout); the stage then exits with failed_start_code().
  bool join(const std::vector<MatchRequirement>& endpoints, const std::string& what,
            spdlog::logger& log);
  int failed_start_code() const { return StopRequested() ? kExitOk : kExitFault; }

  std::string node;
  const ServiceOptions& options;
  RunControlReader events;
  HealthPublisher health;
  DropCounter drops;
  HealthReport report;
};

// A stage of the stack over DDS (stt-world, the tracker, the tube generator, the controller):
// its participant, the signal and step its input readers share (create them with `wake` and
// `on_arrival`), and what every stage has (StageCommon). A stage derives from it, keeps its
// readers, writers and state in members and implements StageInterface; RunStage runs it.
class ServiceStage : public StageInterface {
 public:
  // The endpoints that must match before the start, and their names for the log.
  virtual std::vector<MatchRequirement> endpoints() const = 0;
  virtual const char* endpoints_text() const = 0;
  // After the match, before the first step (the tube generator resumes its checkpoint here).
  virtual void on_matched() {}
  // Where run control's RUN_STARTED goes (nullptr: the stage needs no time origin).
  virtual RunTimeBase* time_base() { return nullptr; }
  // The stage's last log lines (what it published, dropped).
  virtual void log_summary() const {}

 protected:
  ServiceStage(const std::string& node, const ServiceOptions& o, spdlog::logger& logger)
      : options(o),
        rt(o.realtime),
        log(logger),
        participant(node, o.domain),
        common(participant, node, o) {}

  const ServiceOptions& options;
  const bool rt;  // realtime clock mode
  spdlog::logger& log;
  Participant participant;   // first: every entity below lives in it
  InputSignal wake;          // wakes the loop when a listener could not step
  StepOnArrival on_arrival;  // the inputs' listeners run the step on arrival (RunStage sets it)
  StageCommon common;

 private:
  friend int RunStage(ServiceStage& stage, const StageOptions& options);
};

// The whole life of a stage after its construction: the start (StageCommon::join, on_matched),
// the loop (StageLoop, in the clock mode of the options), the last health message and the
// summary. kExitOk after the run's end or a stop request, kExitFault on a fault (or a failed
// start: failed_start_code()).
int RunStage(ServiceStage& stage, const StageOptions& options);

// The filter of a realtime (mailbox) reader: accepts a sample when its adapter does (dimension n).
// The drop is counted by the reader (Reader::rejected()), not in a DropCounter.
template <class Msg>
std::function<bool(const Msg&)> AcceptedByAdapter(int n) {
  return [n](const Msg& m) {
    DropCounter refused;
    return FromMsg(m, n, refused).has_value();
  };
}

// Lockstep inputs of a stage: two queue-mode readers whose samples are validated (FromMsg: a
// malformed one is dropped, counted and logged) and joined by their header seq.
template <class ReaderA, class ReaderB>
class LockstepInputs {
  template <class R>
  using Converted = typename decltype(FromMsg(std::declval<const typename R::Message&>(), 0,
                                              std::declval<DropCounter&>()))::value_type;

 public:
  using First = Converted<ReaderA>;  // Received<core type>
  using Second = Converted<ReaderB>;

  LockstepInputs(ReaderA& first, ReaderB& second, int dimension, DropCounter& drops,
                 spdlog::logger& log)
      : first_(first), second_(second), n_(dimension), drops_(drops), log_(log) {}

  // Waits up to `wait_s` for the input still missing for step `seq` (the first stream's before
  // the second's), takes whatever arrived, and returns both inputs of step `seq` once complete.
  // Takes whatever arrived, without waiting, and returns both inputs of step `seq` once complete
  // (a step run on a listener thread on arrival, StepOnArrival).
  std::optional<std::pair<First, Second>> take_ready(std::int64_t seq) {
    drain(first_, [this](First v) { join_.push_first(v.meta.seq, std::move(v)); });
    drain(second_, [this](Second v) { join_.push_second(v.meta.seq, std::move(v)); });
    return join_.take(seq);
  }
  std::optional<std::pair<First, Second>> next(std::int64_t seq, double wait_s) {
    if (!join_.has_first(seq)) {
      static_cast<void>(first_.wait(wait_s));  // both queues are drained either way
    } else if (!join_.has_second(seq)) {
      static_cast<void>(second_.wait(wait_s));
    }
    return take_ready(seq);
  }
  bool has_first(std::int64_t seq) const { return join_.has_first(seq); }
  bool has_second(std::int64_t seq) const { return join_.has_second(seq); }

 private:
  template <class R, class Push>
  void drain(R& reader, Push push) {
    typename R::Message m;
    while (reader.take(m)) {
      if (auto v = FromMsg(m, n_, drops_)) {
        push(std::move(*v));
      } else {
        log_.warn("dropped a sample of {}: {}", reader.topic(), drops_.last_reason());
      }
    }
  }

  ReaderA& first_;
  ReaderB& second_;
  int n_;
  DropCounter& drops_;
  spdlog::logger& log_;
  SeqJoin<First, Second> join_;
};

}  // namespace stt::dds
