#include "stt/dds/service.hpp"

#include "stt/cli_options.hpp"

#include <sched.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include "stt/dds/security.hpp"
#include "stt/dds/topics.hpp"

namespace stt::dds {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void OnStopSignal(int /*signal*/) { g_stop.store(true); }

}  // namespace

std::string DefaultProfilePath() {
  if (const char* env = std::getenv("STT_DDS_PROFILE")) return env;
#ifdef STT_DEFAULT_PROFILE
  return STT_DEFAULT_PROFILE;
#else
  return "deploy/profiles/loopback.xml";
#endif
}

void AddParticipantOptions(CLI::App& app, ParticipantOptions& o, PartitionChoice partitions) {
  o.profile = DefaultProfilePath();
  o.partitions = partitions;
  app.add_option("--profile", o.profile,
                 "Fast DDS XML transport profile file (transports and the participant "
                 "profile 'stt_participant'); the endpoint QoS comes from "
                 "$STT_DDS_ENDPOINT_PROFILE, else the build's deploy/profiles/endpoints.xml")
      ->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--secure", o.secure,
                 "DDS-Security folder of deploy/security/make-keys.sh (ca.pem, governance.p7s, "
                 "<node>/cert.pem, key.pem, permissions.p7s): authenticated, encrypted, "
                 "access-controlled participant (default: plain DDS)");
  if (partitions == PartitionChoice::kOneOrEvery) {
    o.partition = kEveryPartition;
    app.add_option("--partition", o.partition,
                   "DDS partition to read in (deploy/launch.sh gives each run its own; \"\": the "
                   "default partition; \"*\": every partition and the default one)")
        ->capture_default_str();
  } else {
    app.add_option("--partition", o.partition,
                   "DDS partition of the run (every publisher and subscriber; deploy/launch.sh "
                   "picks one per run so that two stacks on one domain never match)");
  }
}

ParticipantSetup MakeParticipantSetup(const ParticipantOptions& o) {
  ParticipantSetup setup;
  setup.every_partition =
      o.partitions == PartitionChoice::kOneOrEvery && o.partition == kEveryPartition;
  if (!setup.every_partition) setup.partition = o.partition;
  setup.lossy_udp_drop_percent = LossyDropPercentFromEnvironment();
  CheckParticipantSetup(setup);
  return setup;
}

void PrepareParticipant(const ParticipantOptions& o, const std::string& node,
                        const std::vector<std::string>& writer_profiles,
                        const std::vector<std::string>& reader_profiles) {
  const ParticipantSetup setup = MakeParticipantSetup(o);
  LoadProfiles(o.profile, writer_profiles, reader_profiles);
  SetParticipantSetup(setup);
  if (!o.secure.empty()) {
    const SecurityFiles files = SecurityFilesFor(o.secure, node);
    CheckSecurityFiles(files, std::time(nullptr));
    EnableSecurity(files);
  }
}

std::string RejectionMessage(const std::exception& error) {
  if (dynamic_cast<const SecurityError*>(&error) != nullptr) {
    return std::string("security files rejected: ") + error.what();
  }
  if (dynamic_cast<const ConfigError*>(&error) != nullptr) {
    return std::string("DDS configuration rejected: ") + error.what();
  }
  return std::string("configuration error: ") + error.what();
}

using ::stt::cli::AddChecked;

void AddServiceOptions(CLI::App& app, ServiceOptions& o) {
  app.add_option("--scenario", o.scenario, "scenario YAML file")->required();
  AddParticipantOptions(app, o, PartitionChoice::kOne);
  app.add_option("--out", o.out, "output folder (log file, readiness file, run outputs)");
  app.add_flag("--realtime", o.realtime,
               "run on wall time with the latest inputs (default: the scenario's sim.clock)");
  AddChecked(app, "--timeout", o.timeout, "lockstep: s to wait for a stage's answer (fault after)",
             CLI::PositiveNumber);
  AddChecked(app, "--match-timeout", o.match_timeout, "s to wait for the other processes",
             CLI::PositiveNumber);
  AddChecked(app, "--stale", o.stale,
             "realtime: input age in s beyond which the bounded stale brake is commanded",
             CLI::PositiveNumber);
  AddChecked(app, "--health-period", o.health_period, "s between health messages",
             CLI::PositiveNumber);
  AddChecked(app, "--rt-priority", o.rt_priority,
             "realtime: run the process (and every DDS thread it creates) under SCHED_FIFO "
             "with this priority, so a loaded host does not starve the 1 kHz loop (0: off; "
             "not permitted: a warning, normal scheduling)",
             CLI::Range(0, 99));
  app.add_option("--extra-readers", o.extra_readers,
                 "readers outside the stack (e.g. stt-record) each writer must also match before "
                 "its first sample")
      ->check(CLI::Range(0, 100));
}

void AddStageOptions(CLI::App& app, StageOptions& o) {
  app.add_option("--idle-timeout", o.idle_timeout_s,
                 "lockstep: s without input after the start before giving up")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--stale-fault", o.stale_fault_s,
                 "realtime: s of continuously stale or missing inputs (the stage holding its safe "
                 "behaviour) before it exits with a fault")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::shared_ptr<spdlog::logger> MakeLogger(const std::string& node, const std::string& out_dir) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(
        (std::filesystem::path(out_dir) / (node + ".log")).string(), true));
  }
  auto logger = std::make_shared<spdlog::logger>(node, sinks.begin(), sinks.end());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
  return logger;
}

void InstallStopHandlers() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

const std::atomic<bool>& StopFlag() { return g_stop; }
bool StopRequested() { return g_stop.load(); }

Scenario PrepareService(ServiceOptions& options, const std::string& node,
                        const ServiceEndpoints& endpoints) {
  Scenario scenario = LoadScenario(options.scenario);
  if (scenario.sim.clock == ClockMode::kRealtime) options.realtime = true;
  std::vector<std::string> writers, readers;
  for (const std::string& t : endpoints.writes) {
    writers.push_back(QosProfileName(t, options.realtime, Endpoint::kWriter));
  }
  for (const std::string& t : endpoints.reads) {
    readers.push_back(QosProfileName(t, options.realtime, Endpoint::kReader));
  }
  PrepareParticipant(options, node, writers, readers);
  if (options.realtime) {
    ParticipantSetup setup = GetParticipantSetup();
    setup.writer_silence_s = options.stale;
    SetParticipantSetup(setup);
  }
  return scenario;
}

int RunService(int argc, char** argv, const std::string& node, const std::string& description,
               const ServiceEndpoints& endpoints, const std::function<void(CLI::App&)>& add_options,
               const ServiceRun& run) {
  CLI::App app{description, node};
  ServiceOptions options;
  AddServiceOptions(app, options);
  if (add_options) add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitConfig;
  }
  std::shared_ptr<spdlog::logger> log;
  try {
    log = MakeLogger(node, options.out);
  } catch (const std::exception& e) {
    std::cerr << node << ": --out " << options.out << ": " << e.what() << std::endl;
    return kExitConfig;
  }
  Scenario scenario;
  try {
    scenario = PrepareService(options, node, endpoints);
  } catch (const ScenarioError& e) {
    log->error("scenario '{}' rejected: {}", options.scenario, e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    log->error("{}", RejectionMessage(e));
    return kExitConfig;
  }
  log->info("scenario '{}' ({}), profile '{}', domain {}, partition '{}', clock {}, {}{}",
            scenario.name, options.scenario, options.profile, options.domain, options.partition,
            options.realtime ? "realtime" : "lockstep",
            options.secure.empty() ? std::string("plain DDS (no security)")
                                   : "DDS-Security from '" + options.secure + "'",
            GetParticipantSetup().lossy_udp_drop_percent < 0
                ? ""
                : ", LOSSY test UDP transport dropping " +
                      std::to_string(GetParticipantSetup().lossy_udp_drop_percent) +
                      "% of DATA submessages");
  InstallStopHandlers();
  if (options.realtime && options.rt_priority > 0) {
    // Before any DDS entity: the threads Fast DDS creates inherit the policy.
    sched_param param{};
    param.sched_priority = options.rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
      log->info("scheduling: SCHED_FIFO priority {}", options.rt_priority);
      // The kernel's RT throttling stops every SCHED_FIFO thread of a CPU for the rest of the
      // period once they have run sched_rt_runtime_us of it: measured here (2 cores, two
      // normal-priority CPU hogs), stalls of 50 to 100 ms, beyond --stale, none with it off
      // (docs/FAULTS.md "CPU load").
      long runtime_us = 0, period_us = 0;
      std::ifstream("/proc/sys/kernel/sched_rt_runtime_us") >> runtime_us;
      std::ifstream("/proc/sys/kernel/sched_rt_period_us") >> period_us;
      if (runtime_us >= 0 && period_us > 0) {
        log->info(
            "scheduling: kernel RT throttling on (sched_rt_runtime_us {} of sched_rt_period_us "
            "{}): beside other CPU load the SCHED_FIFO threads may stall up to {} ms",
            runtime_us, period_us, (period_us - runtime_us) / 1000);
      }
    } else {
      log->warn("--rt-priority {}: SCHED_FIFO not permitted ({}); normal scheduling",
                options.rt_priority, std::strerror(errno));
    }
  }
  try {
    const int code = run(scenario, options, *log);
    log->info("exit code {}", code);
    return code;
  } catch (const DdsError& e) {
    log->error("DDS error: {}", e.what());
  } catch (const std::exception& e) {
    log->error("fault: {}", e.what());
  }
  return kExitFault;
}

void AnnounceReady(const std::string& node, const std::string& out_dir, const std::string& detail) {
  if (!out_dir.empty()) {
    std::ofstream(std::filesystem::path(out_dir) / (node + ".ready")) << detail << "\n";
  }
  std::cout << "READY " << node << " " << detail << std::endl;
}

bool TakeRunEnded(RunControlReader& run_control, DropCounter& drops, spdlog::logger& log,
                  RunTimeBase* time_base) {
  stt_msgs::msg::RunControl m;
  bool ended = false;
  while (run_control.take(m)) {
    const auto e = FromMsg(m, drops);
    if (!e) continue;
    if (e->value.kind == RunControlKind::kStarted && time_base != nullptr) {
      log.info("run control: run started at plant time {:.3f} s{}", e->value.t,
               time_base->has_origin() ? " (after the first state; origin kept)" : "");
      time_base->announce_start(e->value.t);
    } else if (e->value.kind == RunControlKind::kFinished ||
               e->value.kind == RunControlKind::kAborted) {
      log.info("run ended ({}): {}",
               e->value.kind == RunControlKind::kFinished ? "finished" : "aborted",
               e->value.detail);
      ended = true;
    }
  }
  return ended;
}

StageCommon::StageCommon(Participant& participant, const std::string& node_name,
                         const ServiceOptions& o)
    : node(node_name),
      options(o),
      events(participant, kRunControlTopic,
             QosProfileName(kRunControlTopic, o.realtime, Endpoint::kReader),
             RunControlReader::Mode::kQueue),
      health(participant, node_name, o.health_period) {}

bool StageCommon::join(const std::vector<MatchRequirement>& endpoints, const std::string& what,
                       spdlog::logger& log) {
  health.update(report, 0, 0, true);
  std::vector<MatchRequirement> all = endpoints;
  for (MatchRequirement& r : all) {
    if (r.endpoint->is_writer()) r.count += options.extra_readers;
  }
  const std::string unmatched = WaitForMatches(all, options.match_timeout, StopFlag());
  if (!unmatched.empty()) {
    log.error("{}", unmatched);
    return false;
  }
  // Run control is optional; when the plant publishes it, a stage that joins a run in progress
  // must see its RUN_STARTED (transient-local history) before the first state, or it would take
  // that state's time as the run's origin. Short waits: a plant without it costs 1 s at start.
  if (WaitForMatches({{&events, 1}}, 1.0, StopFlag()).empty()) {
    static_cast<void>(events.wait(0.2));
  } else {
    log.info("no run control from the plant: time origin = the first plant state");
  }
  AnnounceReady(node, options.out, "matched");
  log.info("matched: {}", what);
  return true;
}

int RunStage(ServiceStage& stage, const StageOptions& o) {
  StageCommon& common = stage.common;
  spdlog::logger& log = stage.log;
  if (!common.join(stage.endpoints(), stage.endpoints_text(), log)) {
    return common.failed_start_code();
  }
  stage.on_matched();
  RunTimeBase* time_base = stage.time_base();
  StageLoop::Hooks hooks{[&common, &log, time_base] {
                           return TakeRunEnded(common.events, common.drops, log, time_base);
                         },
                         [&common](const HealthReport& report, OutputStamp at, bool force) {
                           common.health.update(report, at.stamp_ns, at.seq, force);
                         }};
  StageLoop::Limits limits;
  limits.realtime = stage.options.realtime;
  limits.stale_s = stage.options.stale;
  limits.idle_timeout_s = o.idle_timeout_s;
  limits.stale_fault_s = o.stale_fault_s;
  StageLoop loop(stage, limits, std::move(hooks), common.report, log);
  const StageEnd end = loop.run(stage.on_arrival, stage.wake, StopFlag());
  const int code = end == StageEnd::kFault ? kExitFault : kExitOk;
  const OutputStamp at = stage.last_output();
  common.health.finish(common.report, code, at.stamp_ns, at.seq);
  stage.log_summary();
  return code;
}

HealthPublisher::HealthPublisher(Participant& participant, std::string node, double period_s)
    : writer_(participant, kHealthTopic, QosProfileName(kHealthTopic, false, Endpoint::kWriter)),
      node_(std::move(node)),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(period_s))),
      next_(std::chrono::steady_clock::now()) {}

void HealthPublisher::update(const HealthReport& report, std::int64_t stamp_ns, std::int64_t seq,
                             bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now < next_) return;
  next_ = now + period_;
  HealthReport r = report;
  r.node = node_;
  stt_msgs::msg::Health msg = ToMsg(r, Meta{stamp_ns, seq, node_});
  if (!writer_.write(msg)) ++failed_writes_;
}

}  // namespace stt::dds
