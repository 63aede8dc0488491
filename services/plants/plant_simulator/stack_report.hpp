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
  // The plant's command read of step k (state k just sent): when state k-1 has no command yet,
  // it stays unanswered, and the time it had (its send to this read) is kept. A window much
  // shorter than a period means the plant caught up after a late wake (steps back to back),
  // not that the stack was slow.
  void step_read(std::int64_t k, Clock::time_point now);
  // The plant's step period (s): the unanswered states with less than half of it are counted
  // apart (unanswered_squeezed()).
  void set_period(double period_s) { half_period_us_ = static_cast<std::int64_t>(5e5 * period_s); }
  // Runs of consecutive unanswered states, each counted once (a stage stalled for several
  // steps leaves one run).
  std::uint64_t unanswered_runs() const { return unanswered_runs_; }
  std::uint64_t unanswered_squeezed() const {
    return unanswered_window_.count() - unanswered_window_.count_at_least_us(half_period_us_);
  }
  const LatencyHistogram& histogram() const { return latency_; }
  const LatencyHistogram& unanswered_windows() const { return unanswered_window_; }
  std::uint64_t unmatched() const { return unmatched_; }

 private:
  struct Sent {
    std::int64_t seq = -1;
    Clock::time_point at;
    bool answered = false;  // a command of this seq was seen
  };
  std::array<Sent, 4096> sent_{};
  std::int64_t last_seq_ = 0;
  std::uint64_t unmatched_ = 0;
  LatencyHistogram latency_;
  LatencyHistogram unanswered_window_;
  std::int64_t half_period_us_ = 500;
  std::int64_t last_unanswered_ = -1;
  std::uint64_t unanswered_runs_ = 0;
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
  // Of those, commands with |tau_i| > tau_max_i: the plant applied its brake instead, so a
  // controller that exceeds its bound shows here, not in the summary's max_tau_ratio.
  std::uint64_t commands_beyond_bound = 0;
  std::uint64_t stale_commands = 0;
  std::uint64_t command_deadline_missed = 0;  // this process's readers
  std::uint64_t tube_deadline_missed = 0;
  // Realtime: the plant's own loop, the clock of the run. A state published late by the plant
  // is a deadline miss at every reader, whatever the network did, so the report separates the
  // two. wake_late: steady_clock after sleep_until minus the step's scheduled time; work: from
  // that wake to the step applied (sense, publish, record, Bullet step); overruns: steps whose
  // work ended after the next step's scheduled time.
  LatencyHistogram loop_wake_late;
  LatencyHistogram loop_work;
  std::uint64_t loop_overruns = 0;
  // Stalls: runs of consecutive steps woken >= 1 ms (>= 4 ms) late, each counted once (after a
  // stall the plant runs the missed steps back to back, each of them late, until it caught up).
  // The figure to set beside a bare timer thread's late wakes (deploy/bench_latency.sh).
  std::uint64_t loop_stalls_1ms = 0;
  std::uint64_t loop_stalls_4ms = 0;
};

// stack_report.json: the report, the run's verdict and (realtime) the latency.
void WriteStackReport(const std::string& path, const StackReport& report, const RunSummary& summary,
                      const HealthMonitor& health, const LatencyProbe& latency);

}  // namespace stt::dds
