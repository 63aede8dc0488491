// Every Fast DDS entity of the plant simulator and what it does with them besides the loop:
// publishing a step's state, run control (start, faults, end), sim events (Bullet contacts),
// health (its own and the other processes'), the latency probe. The obstacle measurements are
// the world's (stt-world), not the plant's. main.cpp's loops read, step and write through this.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "stack_report.hpp"
#include "stt/dds/service.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::dds {

class PlantIo {
  // First: everything below is created in (and deleted with) this participant.
  spdlog::logger& log_;
  Participant participant_;

 public:
  using CommandReader = Reader<stt_msgs::msg::Command, stt_msgs::msg::CommandPubSubType>;
  using TubeReader = Reader<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType>;

  PlantIo(const ServiceOptions& options, spdlog::logger& log);
  // Waits until the world, the tracker, the tube generator and the controller matched; "" or
  // what did not. `extra_readers`: readers outside the stack (a recorder) that also match each
  // writer.
  std::string wait_for_stack(double timeout_s, int extra_readers = 0);
  // Write: the state of step k (header: stamp of k, seq k).
  void publish_step(std::int64_t k, std::int64_t stamp_ns, const PlantState& state);
  void publish_event(SimEventKind kind, std::int64_t k, double t, double value,
                     const std::string& detail);
  void publish_run_control(RunControlKind kind, std::int64_t k, double t,
                           const std::string& detail);
  // Takes the other processes' health and publishes this one's when its period has passed.
  void health_tick(HealthReport& report, std::int64_t stamp_ns, std::int64_t k, bool force = false);
  // A fault of the run: logged, kept with its sim time in `report.fault_log`, published as run
  // control.
  void fault(StackReport& report, std::int64_t k, double t, const std::string& what);
  // Logs the moment `input` turns stale (older than `stale_s`: a fault, `consequence` says what
  // follows) or fresh again; `was` holds the input's state. Builds no string unless it changed.
  void note_staleness(StackReport& report, bool& was, bool stale, const char* input,
                      const char* consequence, double stale_s, std::int64_t k, double t);
  // Realtime read (never blocks): the newest command when it is at most `stale_s` old and
  // valid (finite, of length `dimension`, not refused by `refuses`; otherwise dropped and
  // counted: docs/BRIDGE.md); samples the sense-to-act latency.
  std::optional<ControlOutput> fresh_command(double stale_s, int dimension,
                                             const std::optional<Vec>& bound);
  // Both clock modes: whether a received command breaks the plant's input bound (stt/run.hpp
  // PlantInputBound; none: never), by CheckCommand (stt/input_bound.hpp); a refused command is
  // dropped, counted and logged with its seq.
  bool refuses(const ControlOutput& command, const std::optional<Vec>& bound, std::int64_t seq);
  // Realtime read: updates `tube` to the newest valid sample; whether the newest one is older
  // than `stale_s` (nullopt before the first).
  std::optional<bool> tube_stale(double stale_s, int dimension, TubeSample& tube);
  // The end of a run: stack_report.json into `out_dir` (unless empty), then the end of the run as
  // run control, which every stage must acknowledge within `ack_timeout_s`; false when one did
  // not.
  bool end_run(const RunSummary& summary, StackReport& report, const std::string& out_dir,
               std::int64_t k, double ack_timeout_s);

  CommandReader commands;
  TubeReader tubes;
  DropCounter drops;
  LatencyProbe latency;
  HealthMonitor others;

 private:
  Writer<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType> state_writer_;
  Writer<stt_msgs::msg::SimEvent, stt_msgs::msg::SimEventPubSubType> event_writer_;
  Writer<stt_msgs::msg::RunControl, stt_msgs::msg::RunControlPubSubType> run_control_writer_;
  HealthMonitor::HealthReader health_in_;
  HealthPublisher health_;
  // The newest command, checked once per sample (fresh_command).
  std::uint64_t last_command_count_ = 0;
  std::int64_t last_state_seq_ = 0;  // the seq of the last state published
  // Commands dropped for |tau_i| > tau_max_i (also in `drops`): a controller that broke its bound.
  std::uint64_t commands_beyond_bound_ = 0;
  bool last_command_ok_ = false;
  ControlOutput last_command_;
};

}  // namespace stt::dds
