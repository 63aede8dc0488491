// What the plant simulator knows about the distributed run beyond the run itself: faults, stale
// commands, dropped messages, the other processes' health and deadline misses, and the realtime
// sense-to-act latency. Written as stack_report.json beside summary.json (docs/RUN.md).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "stt/dds/adapters.hpp"
#include "stt/dds/latency.hpp"
#include "stt/dds/participant.hpp"
#include "stt/run.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/HealthPubSubTypes.h"

namespace stt::dds {

// Sense-to-act latency: the steady_clock time of each state publish is kept by seq (ring
// buffer); the first arrival of a command carrying that seq (the controller copies the state's
// seq into the command header) gives one sample. Seq 0 is skipped (it is published repeatedly
// while the stack starts). Nothing here allocates or waits.
class LatencyProbe {
 public:
  using Clock = std::chrono::steady_clock;
  void state_sent(std::int64_t seq, Clock::time_point sent);
  void command_seen(const Latest<stt_msgs::msg::Command>& command);
  const LatencyHistogram& histogram() const { return latency_; }
  std::uint64_t unmatched() const { return unmatched_; }

 private:
  struct Sent {
    std::int64_t seq = -1;
    Clock::time_point at;
  };
  std::array<Sent, 4096> sent_{};
  std::int64_t last_seq_ = 0;
  std::uint64_t unmatched_ = 0;
  LatencyHistogram latency_;
};

// The other processes as their health messages describe them.
class HealthMonitor {
 public:
  using HealthReader = Reader<stt_msgs::msg::Health, stt_msgs::msg::HealthPubSubType>;
  // Takes every pending health message; logs a process that turned degraded or faulty, and
  // keeps it in transitions() (stack_report.json's health_log).
  void take(HealthReader& reader, DropCounter& drops, spdlog::logger& log);
  const std::map<std::string, std::uint64_t>& deadline_missed() const { return deadline_missed_; }
  // "<node> DEGRADED at t = <its stamp> s: <detail>" for each turn to degraded or fault and each
  // new detail while in it, in the order received (a stage's stamp is the sim time of the last
  // sample it published).
  const std::vector<std::string>& transitions() const { return transitions_; }

 private:
  std::vector<std::string> transitions_;
  std::map<std::string, HealthState> state_;
  std::map<std::string, std::string> detail_;
  std::map<std::string, std::uint64_t> deadline_missed_;
};

struct StackReport {
  bool realtime = false;
  std::vector<std::string> fault_log;  // every fault, in order, with its sim time
  std::uint64_t dropped_messages = 0;
  std::uint64_t stale_commands = 0;
  std::uint64_t command_deadline_missed = 0;  // this process's readers
  std::uint64_t tube_deadline_missed = 0;
};

// stack_report.json: the report, the run's verdict and (realtime) the latency.
void WriteStackReport(const std::string& path, const StackReport& report, const RunSummary& summary,
                      const HealthMonitor& health, const LatencyProbe& latency);

}  // namespace stt::dds
