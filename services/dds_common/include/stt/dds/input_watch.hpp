// The realtime stages' input supervision, as plain classes (no middleware, unit-tested):
//  - InputSignal: the DDS listener thread bumps a generation counter for each new sample and wakes
//    the stage's loop, which waits for "a generation newer than the one I have seen" with a
//    timeout (no sleep polling; a spurious or early wake costs one check).
//  - StaleGuard: decides, on each pass of the loop, whether the stage acts on fresh inputs, holds
//    its safe behaviour (stale: the controller's bounded brake), or gives up (fault) after the
//    inputs have been stale continuously for longer than a stated limit; counts both.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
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

}  // namespace stt::dds
