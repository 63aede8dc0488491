// The loop every stage of the stack runs (stt-world, the tracker, the tube generator, the
// controller), in both clock modes, and the interface a stage implements for it. As in
// ros2_control the manager owns the loop and a controller provides its update; unlike it, the
// stage's computation stays a pure step (stt/stages.hpp, shared with the in-process loop) and
// the stage class only reads its inputs, calls that step and writes its output.
// The loop owns what every stage shares: stepping on an input's arrival (StepOnArrival, on the
// listener's thread) or on a supervision wake-up, the run's end, in lockstep the idle watchdog
// and the lost writer, in realtime the stale guard (fresh -> stale -> fault) and its log lines,
// the health report's state, and how the loop ended. No middleware: the run's end and the health
// message are callbacks (RunStage in service.hpp wires them to DDS), so a fake stage can drive it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include <spdlog/spdlog.h>

#include "stt/dds/adapters.hpp"
#include "stt/dds/input_watch.hpp"

namespace stt::dds {

using SteadyTime = std::chrono::steady_clock::time_point;

inline double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Lockstep: a stage that has started gives up after `limit_s` of wall time without input (its
// upstream is gone); before the first input it waits for the run to start.
class IdleWatchdog {
 public:
  explicit IdleWatchdog(double limit_s) : limit_s_(limit_s) {}
  void fed() {
    started_ = true;
    last_ = std::chrono::steady_clock::now();
  }
  double idle_s() const { return Seconds(std::chrono::steady_clock::now() - last_); }
  bool expired() const { return started_ && idle_s() > limit_s_; }

 private:
  double limit_s_;
  bool started_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// The header of a stage's last output, which its health message carries.
struct OutputStamp {
  std::int64_t stamp_ns = 0;
  std::int64_t seq = 0;
};

// A stage as the loop drives it. Its state lives in its members; both steps run under the
// StepOnArrival's lock (on a listener's thread or the loop's), so it needs no other lock.
class StageInterface {
 public:
  virtual ~StageInterface() = default;
  // Lockstep: every step whose inputs are complete, in order (read, the pure step, write);
  // returns how many it made (any feeds the idle watchdog).
  virtual int lockstep_step() = 0;
  // Realtime: one pass on the newest inputs at `now`, with the step for a new input when they
  // are fresh. Returns "" when every input was fresh, else why not: a string literal (the pass
  // never allocates).
  virtual const char* realtime_step(SteadyTime now) = 0;
  // Lockstep: the input whose writer lost its liveliness ("the plant state's writer"), nullptr
  // when none.
  virtual const char* lost_writer() = 0;
  // The fields of the health report the stage knows (processed, dropped, deadline misses,
  // flags; detail only while the loop leaves it empty).
  virtual void fill_health(HealthReport& report) const = 0;
  // Realtime, at the last realtime_step: the health's input age (s, the oldest input's; +inf
  // before a first sample), and the inputs' ages for the log line of a stale input ("state age
  // 0.012 s, tube age none yet (waited 0.100 s)").
  virtual double input_age_s() const = 0;
  virtual std::string input_ages() const = 0;
  virtual OutputStamp last_output() const = 0;

  // What the log lines say about the stage.
  struct Texts {
    const char* upstream;      // lockstep, idle: who is gone ("plant or tracker")
    const char* stale_action;  // realtime: what it does on stale inputs ("no tube")
    const char* fresh_again;  // realtime: the line on fresh inputs ("inputs fresh: tube published")
  };
  virtual Texts texts() const = 0;
  // Realtime: more detail on the inputs when they turn stale (the controller: liveliness).
  virtual void log_stale_inputs(spdlog::logger& /*log*/) {}
};

// How the loop of a stage ended.
enum class StageEnd {
  kRunEnded,  // run control said finished or aborted
  kStopped,   // a stop request (SIGINT/SIGTERM)
  kFault,     // idle, a lost writer, stale inputs beyond the limit, or a step that finished
};

class StageLoop {
 public:
  struct Limits {
    bool realtime = false;
    double stale_s = 0.05;         // realtime: input age beyond which an input is stale
    double idle_timeout_s = 60.0;  // lockstep: no input this long after the start is a fault
    double stale_fault_s = 10.0;   // realtime: inputs stale continuously this long is a fault
    std::chrono::steady_clock::duration lockstep_supervise = std::chrono::milliseconds(50);
  };
  // What the loop needs from the middleware.
  struct Hooks {
    std::function<bool()> run_ended;  // takes run control: true once the run finished/aborted
    std::function<void(const HealthReport&, OutputStamp, bool force)> publish_health;
  };

  // The stale guard's fault limit counts from here until the first fresh inputs.
  StageLoop(StageInterface& stage, Limits limits, Hooks hooks, HealthReport& report,
            spdlog::logger& log);

  // Runs the stage until the run's end, a stop request or a fault: sets the step of
  // `on_arrival` (the inputs' listeners run it on arrival) for the loop's lifetime and, after
  // each wake-up of `wake` or a supervision period, supervises and runs it on this thread.
  // A step that threw on a listener's thread is thrown here.
  StageEnd run(StepOnArrival& on_arrival, InputSignal& wake, const std::atomic<bool>& stop);

  // The passes run() makes (public for tests): false ends the loop.
  bool lockstep_pass();
  bool lockstep_supervise();
  bool realtime_pass();

 private:
  StageInterface& stage_;
  Limits limits_;
  Hooks hooks_;
  HealthReport& report_;
  spdlog::logger& log_;
  IdleWatchdog idle_;
  StaleGuard guard_;
  bool fault_ = false;
  const char* stale_reason_ = "";    // string literals only: the loop never allocates for it
  const char* episode_reason_ = "";  // the reason that began the current stale episode
};

// The loop of an event-driven stage whose input readers run `step` on each sample's arrival
// (Reader with `on_arrival`, the listener's thread): sets the step for the loop's lifetime and,
// after each wake-up (a sample the listener could not step, also one that came before the step
// was set; a liveliness change; the step finishing) or `supervise_period`, until `stop`, under
// the step's lock asks `keep_going` (the run's end, supervision: false leaves the loop) and runs
// the step. The loop also ends once the step returned false (a fault), on whichever thread. The
// step is cleared before this returns; a step that threw on the listener thread is thrown here.
void RunStepOnArrival(StepOnArrival& on_arrival, InputSignal& wake,
                      std::chrono::steady_clock::duration supervise_period,
                      StepOnArrival::Step step, const std::function<bool()>& keep_going,
                      const std::atomic<bool>& stop);

}  // namespace stt::dds
