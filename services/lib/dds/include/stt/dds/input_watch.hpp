// The realtime stages' input supervision, as plain classes (no middleware, unit-tested):
//  - InputSignal: the DDS listener thread bumps a generation counter for each new sample and wakes
//    the stage's loop, which waits for "a generation newer than the one I have seen" with a
//    timeout (no sleep polling; a spurious or early wake costs one check).
//  - StaleGuard: decides, on each pass of the loop, whether the stage acts on fresh inputs, holds
//    its safe behaviour (stale: the controller's bounded brake), or gives up (fault) after the
//    inputs have been stale continuously for longer than a stated limit; counts both.
//  - InputAge: how old an input is at one pass of the loop, including before its first sample.
//  - StepOnArrival: lets the DDS listener thread run the stage's step on a sample's arrival
//    itself, without a hand-off to the loop's thread (one thread wake-up less per hop), and
//    never blocks it: while the loop holds the step, the listener wakes the loop instead.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace stt::dds {

class InputSignal {
 public:
  // Listener thread: one more sample is available.
  void notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++generation_;
    }
    cv_.notify_all();
  }
  // Loop thread: waits until the generation differs from `seen` or `timeout` passed; returns the
  // current generation (== seen on a timeout).
  std::uint64_t wait(std::uint64_t seen, std::chrono::steady_clock::duration timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return generation_ != seen; });
    return generation_;
  }
  std::uint64_t generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t generation_ = 0;  // guarded by mutex_
};

// The step of a realtime stage, run by whichever thread has the input: the DDS listener thread on
// a sample's arrival (try_run: never waits; false when the loop's thread holds the step or none
// is set, and the listener then wakes the loop through its InputSignal, which runs it), or the
// loop's thread on a wake-up or a supervision timeout (run). The step runs under one mutex, so
// the stage's state needs no other synchronisation. Set the step once the state it touches
// exists, and clear it before that state is destroyed: a listener may still fire until its
// reader is gone, and a cleared step does nothing.
// No deadlock through the step's lock: only run() waits for it, and the loop's thread calls run()
// holding no other lock (a listener holds its reader's lock, so it must not wait: try_run).
class StepOnArrival {
 public:
  // The step returns false when the stage is finished (a fault): from then on it runs no more,
  // and run() returns false (the loop ends).
  using Step = std::function<bool()>;
  // Listener thread: runs the step unless the loop's thread holds it; false when it did not run
  // or finished the stage (the listener then wakes the loop). An exception of the step never
  // reaches the middleware's thread: the step is dropped and the loop's next run() throws it.
  bool try_run() {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || !step_ || finished_) return false;
    try {
      finished_ = !step_();
    } catch (const std::exception& e) {
      error_ = e.what();
      step_ = nullptr;
      return false;
    }
    ++listener_runs_;
    return !finished_;
  }
  // Loop thread: under the step's lock (waits while a listener runs it), `before` (the loop's own
  // bookkeeping that the step reads), then the step unless `before` returned false. False when
  // `before` returned false or the step finished the stage (now or earlier). Throws
  // std::runtime_error with the message of a step that threw on the listener thread.
  bool run(const std::function<bool()>& before = nullptr) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_.empty()) throw std::runtime_error("on the DDS listener thread: " + error_);
    if (finished_ || (before && !before())) return false;
    if (step_) finished_ = !step_();
    return !finished_;
  }
  void set(Step step) {
    std::lock_guard<std::mutex> lock(mutex_);
    step_ = std::move(step);
  }
  void clear() { set(nullptr); }
  // How many steps the listener ran itself (read under the lock: after clear(), or in a step).
  std::uint64_t listener_runs() const { return listener_runs_; }

 private:
  std::mutex mutex_;
  Step step_;              // guarded by mutex_
  bool finished_ = false;  // guarded by mutex_: the step returned false
  std::string error_;      // guarded by mutex_: what the step threw on the listener thread
  std::uint64_t listener_runs_ = 0;  // guarded by mutex_
};

// Sets a StepOnArrival's step for its own lifetime: declare it after everything the step touches,
// so that it is cleared (no listener runs it any more) before any of that is destroyed, however
// the scope is left.
class StepScope {
 public:
  StepScope(StepOnArrival& on_arrival, StepOnArrival::Step step) : on_arrival_(on_arrival) {
    on_arrival_.set(std::move(step));
  }
  ~StepScope() { on_arrival_.clear(); }
  StepScope(const StepScope&) = delete;
  StepScope& operator=(const StepScope&) = delete;

 private:
  StepOnArrival& on_arrival_;
};

// Fresh -> stale -> fault supervision of a realtime stage's inputs on wall time (s, any origin).
class StaleGuard {
 public:
  enum class State { kFresh, kStale, kFault };
  struct Limits {
    double fault_after_s = 10.0;  // inputs stale continuously this long (s): the stage gives up
  };
  struct Update {
    State state = State::kStale;
    bool changed = false;  // the state differs from the previous update's
  };

  // `start_s`: when the stage started waiting for its inputs; before the first fresh input the
  // fault limit counts from there (a stage whose inputs never come does not wait forever).
  StaleGuard(Limits limits, double start_s) : limits_(limits), last_fresh_s_(start_s) {
    if (!(limits.fault_after_s > 0.0)) {
      throw std::invalid_argument("fault limit " + std::to_string(limits.fault_after_s) +
                                  " s: must be > 0");
    }
  }

  // One pass of the loop at `now_s`: `fresh` when every input the stage needs is fresh.
  Update update(double now_s, bool fresh) {
    State next;
    if (fault_) {
      next = State::kFault;  // a fault is final
    } else if (fresh) {
      last_fresh_s_ = now_s;
      next = State::kFresh;
    } else if (now_s - last_fresh_s_ > limits_.fault_after_s) {
      fault_ = true;
      next = State::kFault;
    } else {
      next = State::kStale;
    }
    if (next == State::kStale) {
      ++stale_updates_;
      if (state_ != State::kStale || first_) ++stale_episodes_;
    }
    const Update out{next, next != state_ || first_};
    first_ = false;
    state_ = next;
    return out;
  }

  State state() const { return state_; }
  // Seconds since the inputs were last fresh (or since the start).
  double stale_for_s(double now_s) const { return now_s - last_fresh_s_; }
  std::uint64_t stale_updates() const { return stale_updates_; }    // passes spent stale
  std::uint64_t stale_episodes() const { return stale_episodes_; }  // fresh/start -> stale
  const Limits& limits() const { return limits_; }

 private:
  Limits limits_;
  double last_fresh_s_;
  State state_ = State::kStale;
  bool first_ = true;
  bool fault_ = false;
  std::uint64_t stale_updates_ = 0;
  std::uint64_t stale_episodes_ = 0;
};

// The age of one realtime input at a pass of the loop. Before its first sample there is no age:
// `received` is false and `s` counts how long the stage has waited for it, so a log line says
// "none yet (waited 0.123 s)" and health says +inf (Health.input_age), never a sentinel number
// (1e300 s was logged before the first sample).
struct InputAge {
  bool received = false;
  double s = 0.0;  // s since the newest sample arrived (received), else since the wait began

  // A sample arrived within `limit_s`.
  bool fresh(double limit_s) const { return received && s <= limit_s; }
  // Health.input_age: the age, or +inf before the first sample.
  double health_s() const { return received ? s : std::numeric_limits<double>::infinity(); }
  // For logs: "0.056 s" or "none yet (waited 0.123 s)".
  std::string text() const {
    char out[64];
    std::snprintf(out, sizeof out, received ? "%.3f s" : "none yet (waited %.3f s)", s);
    return out;
  }
};

// The age of `latest` (anything with a steady_clock `arrival`, e.g. Latest<Msg>; nullptr before
// the first sample) at `now`, for a stage that began waiting at `waiting_since`.
template <class LatestSample>
InputAge AgeOf(const LatestSample* latest, std::chrono::steady_clock::time_point now,
               std::chrono::steady_clock::time_point waiting_since) {
  if (latest == nullptr) return {false, std::chrono::duration<double>(now - waiting_since).count()};
  return {true, std::chrono::duration<double>(now - latest->arrival).count()};
}

// The older of two inputs' ages for health (+inf when either never arrived).
inline double OldestHealthAge(const InputAge& a, const InputAge& b) {
  return std::max(a.health_s(), b.health_s());
}

}  // namespace stt::dds
