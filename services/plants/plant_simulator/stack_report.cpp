#include "stack_report.hpp"

#include "stt/dds/topics.hpp"
#include "stt/run_outputs.hpp"

namespace stt::dds {

void LatencyProbe::state_sent(std::int64_t seq, Clock::time_point sent) {
  Sent& slot = sent_[static_cast<std::size_t>(seq) % sent_.size()];
  slot.seq = seq;
  slot.at = sent;
  slot.answered = false;
}

void LatencyProbe::command_seen(const Latest<stt_msgs::msg::Command>& c) {
  const std::int64_t seq = c.msg.seq();
  if (seq <= last_seq_) return;
  last_seq_ = seq;
  Sent& p = sent_[static_cast<std::size_t>(seq) % sent_.size()];
  if (p.seq != seq || c.first_arrival < p.at) {
    ++unmatched_;
    return;
  }
  p.answered = true;
  latency_.add(c.first_arrival - p.at);
}

void LatencyProbe::step_read(std::int64_t k, Clock::time_point now) {
  if (k < 2) return;  // seq 0 is skipped
  const Sent& previous = sent_[static_cast<std::size_t>(k - 1) % sent_.size()];
  if (previous.seq != k - 1 || previous.answered) return;
  unanswered_window_.add(now - previous.at);
  if (last_unanswered_ != k - 2) ++unanswered_runs_;
  last_unanswered_ = k - 1;
}

void HealthMonitor::take(HealthReader& reader, DropCounter& drops, spdlog::logger& log) {
  stt_msgs::msg::Health m;
  while (reader.take(m)) {
    const auto h = FromMsg(m, drops);
    if (!h) continue;
    const auto before = state_.find(h->value.node);
    const HealthState was = before == state_.end() ? HealthState::kStarting : before->second;
    state_[h->value.node] = h->value.state;
    deadline_missed_[h->value.node] = h->value.deadline_missed;
    const auto detail_before = detail_.find(h->value.node);
    const bool new_detail =
        detail_before == detail_.end() || detail_before->second != h->value.detail;
    detail_[h->value.node] = h->value.detail;
    // A turn to degraded or fault, or a new reason while in it (e.g. the tube generator's plant
    // state gap, then its tracker gone).
    if ((h->value.state != was || new_detail) &&
        (h->value.state == HealthState::kDegraded || h->value.state == HealthState::kFault)) {
      log.warn("health of {}: {} ({}; stale cycles {}, dropped {})", h->value.node,
               ToString(h->value.state), h->value.detail, h->value.stale, h->value.dropped);
      transitions_.push_back(
          fmt::format("{} {} at t = {:.3f} s: {}", h->value.node, ToString(h->value.state),
                      1e-9 * static_cast<double>(h->meta.stamp_ns), h->value.detail));
    }
  }
}

void WriteStackReport(const std::string& path, const StackReport& r, const RunSummary& summary,
                      const HealthMonitor& health, const LatencyProbe& latency) {
  nlohmann::ordered_json j;
  j["clock"] = r.realtime ? "realtime" : "lockstep";
  j["exit_code"] = ExitCode(summary.outcome);
  j["outcome"] = ToString(summary.outcome);
  j["task_met"] = summary.outcome == RunOutcome::kTaskMet;
  j["faults"] = r.fault_log.size();
  j["fault_log"] = r.fault_log;
  j["dropped_messages"] = r.dropped_messages;
  j["commands_beyond_bound"] = r.commands_beyond_bound;
  j["stale_commands"] = r.stale_commands;
  j["health_log"] = health.transitions();
  // Requested-deadline misses: this process's readers now, the other processes as of their last
  // health message (published once per --health-period, so up to that period old).
  nlohmann::ordered_json missed;
  missed[kPlantSimNode] = {{"command", r.command_deadline_missed},
                           {"tube", r.tube_deadline_missed}};
  missed["last_health"] = nlohmann::ordered_json::object();
  for (const auto& [node, count] : health.deadline_missed()) missed["last_health"][node] = count;
  j["deadline_missed"] = missed;
  if (r.realtime) {
    // State publish (steady_clock before DataWriter::write) -> first arrival of the command for
    // that state seq (listener time), in us.
    j["latency_us"] = latency.histogram().json();
    j["latency_unmatched"] = latency.unmatched();
    // States without a command by the plant's next read, with the time each had (us).
    j["unanswered_window_us"] = latency.unanswered_windows().json();
    j["unanswered_window_us"]["under_half_period"] = latency.unanswered_squeezed();
    j["unanswered_window_us"]["runs"] = latency.unanswered_runs();
    // Wakes late by one period or more, and by 4 ms or more: with the plant state's 5 ms
    // requested deadline (deploy/profiles), the latter is a deadline miss at every reader.
    j["plant_loop"] = {{"wake_late_us", r.loop_wake_late.json()},
                       {"wake_late_at_least_1ms", r.loop_wake_late.count_at_least_us(1000)},
                       {"wake_late_at_least_4ms", r.loop_wake_late.count_at_least_us(4000)},
                       {"stalls_at_least_1ms", r.loop_stalls_1ms},
                       {"stalls_at_least_4ms", r.loop_stalls_4ms},
                       {"work_us", r.loop_work.json()},
                       {"overruns", r.loop_overruns}};
  }
  j["steps"] = summary.steps;
  WriteFileWhole(path, j.dump(2) + "\n");
}

}  // namespace stt::dds
