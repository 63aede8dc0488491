// What every service shares: command-line options, the checks that run before any DDS entity
// exists, logging, signal handling, readiness files and the periodic health message.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "stt/dds/adapters.hpp"
#include "stt/dds/participant.hpp"
#include "stt/scenario.hpp"
#include "stt/step_clock.hpp"
#include "stt_msgs/msg/HealthPubSubTypes.h"
#include "stt_msgs/msg/SimEventsPubSubTypes.h"

namespace stt::dds {

struct ServiceOptions {
  std::string scenario;  // --scenario FILE (required)
  std::string profile;  // --profile XML (default: $STT_DDS_PROFILE or deploy/profiles/loopback.xml)
  int domain = 0;       // --domain ID
  std::string out;      // --out DIR: log file and readiness file ("" = stderr only)
  bool realtime = false;        // --realtime (also when the scenario says sim.clock: realtime)
  double timeout = 5.0;         // --timeout s: lockstep stage timeout (a missing answer is a fault)
  double match_timeout = 30.0;  // --match-timeout s: waiting for the other processes
  double stale = 0.05;          // --stale s: realtime input age beyond which the stale brake acts
  double health_period = 1.0;   // --health-period s
};

// Adds the shared options to `app`.
void AddServiceOptions(CLI::App& app, ServiceOptions& options);

// Exit codes shared by the services.
inline constexpr int kExitOk = 0;
inline constexpr int kExitTaskFailed = 1;  // plant simulator: run finished, task not met
inline constexpr int kExitConfig = 2;      // bad options, scenario or profile: nothing ran
inline constexpr int kExitFault = 3;  // a stage did not answer / matching timed out / DDS error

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

// Loads and validates the scenario, then the profile (with every endpoint profile the service
// needs); throws ScenarioError / ConfigError. Sets `realtime` when the scenario's clock says so.
Scenario PrepareService(ServiceOptions& options, const ServiceEndpoints& endpoints);

// The whole main of a service: parses the options (shared ones plus `add_options`), makes the
// logger, prepares (exit kExitConfig with the error on a bad option, scenario or profile, before
// any DDS entity exists), installs the stop handlers and calls `run`; a DdsError or any other
// exception from `run` is logged and gives kExitFault.
using ServiceRun = std::function<int(const Scenario&, const ServiceOptions&, spdlog::logger& log)>;
int RunService(int argc, char** argv, const std::string& node, const std::string& description,
               const ServiceEndpoints& endpoints, const std::function<void(CLI::App&)>& add_options,
               const ServiceRun& run);

// Writes DIR/<node>.ready (one line) after matching, and prints "READY <node>" on stdout.
void AnnounceReady(const std::string& node, const std::string& out_dir, const std::string& detail);

using SimEventReader = Reader<stt_msgs::msg::SimEvent, stt_msgs::msg::SimEventPubSubType>;
// Takes every pending sim event and logs the one that ends the run; true when the run finished
// or was aborted (every stage leaves its loop then).
bool TakeRunEnded(SimEventReader& events, DropCounter& drops, spdlog::logger& log);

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

 private:
  Writer<stt_msgs::msg::Health, stt_msgs::msg::HealthPubSubType> writer_;
  std::string node_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_;
};

}  // namespace stt::dds
