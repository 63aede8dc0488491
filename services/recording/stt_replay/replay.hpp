// stt-replay's library: publishes a ROS 2 bag (rosbag2 sqlite3) with the recorded QoS at the
// recorded timing, or (lockstep) stands in for the plant simulator and compares the stages'
// commands and tubes with the recorded ones. The main holds the command line; the pure parts
// (remaps, the replay window and its time scaling, the field-by-field comparison and the lockstep
// verdict) are here for the unit tests, the DDS side is Replay().
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stt/bag/bag.hpp"
#include "stt/dds/service.hpp"
#include "stt_msgs/msg/Command.h"
#include "stt_msgs/msg/Tube.h"

namespace stt::replay {

// Lockstep: the stages' outputs differ from the recording (the run's "task not met" code).
inline constexpr int kExitDiffer = ExitCode(RunOutcome::kTaskNotMet);
// The process's DDS-Security identity (DIR/stt-replay with --secure) and participant name.
inline constexpr const char* kReplayNode = "stt-replay";

struct ReplayOptions : dds::ParticipantOptions {
  std::string bag;
  double rate = 1.0;  // playback speed factor (> 0)
  bool loop = false;
  std::vector<std::string> topics;
  double start_offset = 0.0;  // s after the bag's first message
  double duration = 0.0;      // s of the bag (0: to its end)
  bool start_paused = false;
  std::vector<std::string> remaps;  // FROM:=TO
  bool lockstep = false;
  double tolerance = 1e-9;
  double timeout = 5.0;
  double match_timeout = 30.0;
  double wait_readers = 0.0;
  bool quiet = false;
};

// --remap FROM:=TO (ROS or DDS names) as ROS names, FROM -> TO. Throws std::invalid_argument
// "'R' is not FROM:=TO" for a malformed one.
std::map<std::string, std::string> ParseRemaps(const std::vector<std::string>& remaps);

// The options --lockstep refuses ("" when none is given): it replays the whole run step by step.
std::string LockstepConflicts(const ReplayOptions& options);

// The bag time replayed: [first_ns, end_ns) (end_ns INT64_MAX without --duration).
struct ReplayWindow {
  std::int64_t first_ns = 0;
  std::int64_t end_ns = INT64_MAX;
};
ReplayWindow WindowOf(std::int64_t bag_first_ns, double start_offset_s, double duration_s);

// When a message stamped `stamp_ns` is due after the replay's start, at speed factor `rate`.
std::chrono::nanoseconds DueAfterStart(std::int64_t stamp_ns, std::int64_t first_ns, double rate);

// The largest difference between two decoded messages, field by field; NaN equals NaN only,
// infinities and length or exact-field mismatches count as infinite. `field` names the worst.
struct Diff {
  double max = 0.0;
  std::string field;
  void num(const char* name, double a, double b);
  void vec(const char* name, const std::vector<double>& a, const std::vector<double>& b);
  void exact(const char* name, bool equal);
};
Diff Compare(const stt_msgs::msg::Command& a, const stt_msgs::msg::Command& b);
Diff Compare(const stt_msgs::msg::Tube& a, const stt_msgs::msg::Tube& b);

// The lockstep comparison of the replayed stages' outputs with the recorded ones, step by step.
class LockstepComparison {
 public:
  LockstepComparison(std::map<std::int64_t, stt_msgs::msg::Command> recorded_commands,
                     std::map<std::int64_t, stt_msgs::msg::Tube> recorded_tubes, double tolerance)
      : commands_(std::move(recorded_commands)),
        tubes_(std::move(recorded_tubes)),
        tolerance_(tolerance) {}

  // Step k's command and tube as the stages answered them (a step the bag lacks differs).
  void add_step(std::int64_t k, const stt_msgs::msg::Command& command,
                const stt_msgs::msg::Tube& tube);

  std::int64_t steps() const { return steps_; }
  std::size_t recorded_steps() const { return commands_.size(); }
  std::int64_t first_difference() const { return first_diff_; }  // -1: none
  const std::string& first_difference_field() const { return first_diff_what_; }

  // The report (the summary line, then FAULT, DIFFERENT or EQUAL) and its exit code: a `fault`
  // ("" for none) gives kExitFault, a difference or a step count other than the recording's
  // kExitDiffer, otherwise kExitOk.
  struct Verdict {
    int exit_code = dds::kExitOk;
    std::string text;
  };
  Verdict verdict(const std::string& fault) const;

 private:
  std::map<std::int64_t, stt_msgs::msg::Command> commands_;
  std::map<std::int64_t, stt_msgs::msg::Tube> tubes_;
  double tolerance_;
  std::int64_t steps_ = 0, first_diff_ = -1;
  double max_command_ = 0.0, max_tube_ = 0.0;
  std::string first_diff_what_;
};

// SIGUSR1 resumes a --start-paused replay.
void InstallResumeHandler();

// Replays `bag` as the options say (DDS participant, writers, readers); the exit code. Throws
// BagError when the bag cannot be read meanwhile.
int Replay(const ReplayOptions& options, const bag::BagReader& bag);

}  // namespace stt::replay
