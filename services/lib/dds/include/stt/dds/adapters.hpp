// IDL <-> core conversions of every topic, in one place. Outgoing: plain copies. Incoming: every
// message is checked for the expected dimension and finite fields first; a malformed message is
// dropped (std::nullopt) and counted in a DropCounter, whose total the services publish in health.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/Twist.h"
#include "nav_msgs/msg/Odometry.h"
#include "stt/controller.hpp"
#include "stt/diff_drive.hpp"
#include "stt/enum_names.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"
#include "stt_msgs/msg/Command.h"
#include "stt_msgs/msg/Health.h"
#include "stt_msgs/msg/ObstacleEstimates.h"
#include "stt_msgs/msg/ObstacleMeasurements.h"
#include "stt_msgs/msg/PlantState.h"
#include "stt_msgs/msg/RunControl.h"
#include "stt_msgs/msg/SimEvent.h"
#include "stt_msgs/msg/Tube.h"

namespace stt::dds {

// Header fields of every message: header.stamp (sim/robot time of the data, in ns here), the
// lockstep step k (seq) and the publishing process (source_id). header.frame_id is fixed per topic
// (kWorldFrame or kNoFrame, stt/dds/topics.hpp): ToMsg writes it, FromMsg checks it.
struct Meta {
  std::int64_t stamp_ns = 0;  // ns, >= 0
  std::int64_t seq = 0;       // 1, >= 0
  std::string source;
};

// A converted incoming message with its header.
template <class T>
struct Received {
  Meta meta;
  T value;
};

// Counts dropped incoming messages (thread-safe: listeners run on DDS threads).
class DropCounter {
 public:
  void drop(const std::string& topic, const std::string& reason);
  std::uint64_t total() const { return total_.load(); }
  std::string last_reason() const;

 private:
  std::atomic<std::uint64_t> total_{0};
  mutable std::mutex mutex_;
  std::string last_;
};

// --- payloads that have no single core struct ---

struct MeasurementBatch {
  double t = 0.0;  // s, time of the batch (t_k)
  std::vector<ObstacleMeasurement> measurements;
};

struct EstimateBatch {
  double t = 0.0;  // s, time the estimates are predicted to
  TrackerOutput output;
};

struct CommandSample {
  double t = 0.0;  // s, time of the state the command was computed from
  ControlOutput control;
};

enum class SimEventKind : std::uint8_t {
  kContact = stt_msgs::msg::SimEvent_Constants::SIM_EVENT_CONTACT,
  kRunStarted = stt_msgs::msg::SimEvent_Constants::SIM_EVENT_RUN_STARTED,
  kRunFinished = stt_msgs::msg::SimEvent_Constants::SIM_EVENT_RUN_FINISHED,
  kFault = stt_msgs::msg::SimEvent_Constants::SIM_EVENT_FAULT,
  kRunAborted = stt_msgs::msg::SimEvent_Constants::SIM_EVENT_RUN_ABORTED,
};

struct SimEvent {
  double t = 0.0;
  SimEventKind kind = SimEventKind::kRunStarted;
  std::int32_t obstacle_id = -1;
  double value = 0.0;
  std::string detail;
};

// Run control (rt/stt/run_control): the run's start, end and faults, from the plant (optional).
enum class RunControlKind : std::uint8_t {
  kStarted = stt_msgs::msg::RunControl_Constants::RUN_STARTED,
  kFinished = stt_msgs::msg::RunControl_Constants::RUN_FINISHED,
  kFault = stt_msgs::msg::RunControl_Constants::RUN_FAULT,
  kAborted = stt_msgs::msg::RunControl_Constants::RUN_ABORTED,
};

struct RunControlEvent {
  double t = 0.0;  // s, plant time of the event (any epoch)
  RunControlKind kind = RunControlKind::kStarted;
  std::string detail;
};

enum class HealthState : std::uint8_t {
  kStarting = stt_msgs::msg::Health_Constants::HEALTH_STARTING,
  kReady = stt_msgs::msg::Health_Constants::HEALTH_READY,
  kRunning = stt_msgs::msg::Health_Constants::HEALTH_RUNNING,
  kDegraded = stt_msgs::msg::Health_Constants::HEALTH_DEGRADED,
  kFault = stt_msgs::msg::Health_Constants::HEALTH_FAULT,
  kStopping = stt_msgs::msg::Health_Constants::HEALTH_STOPPING,
};
inline constexpr EnumName<HealthState> kHealthStateNames[] = {
    {HealthState::kStarting, "starting"}, {HealthState::kReady, "ready"},
    {HealthState::kRunning, "running"},   {HealthState::kDegraded, "degraded"},
    {HealthState::kFault, "fault"},       {HealthState::kStopping, "stopping"},
};
const char* ToString(HealthState s);  // "unknown" for a value outside the table (off the wire)

struct HealthReport {
  std::string node;
  HealthState state = HealthState::kStarting;
  std::uint64_t processed = 0;
  std::uint64_t dropped = 0;
  std::uint64_t stale = 0;
  std::uint64_t deadline_missed = 0;
  std::uint32_t flags = 0;
  double input_age = 0.0;  // s; +inf when an input never arrived
  std::string detail;
};

// --- time stamps (builtin_interfaces/msg/Time: int32 sec, uint32 nanosec in [0, 1e9)) ---
// The stack's times are >= 0 (sim time from 0, robot time from the monotonic clock); anything
// else is an error, never a wrapped or undefined conversion.

// ns of a time t in s, rounded to the nearest ns. Throws std::out_of_range when t is not finite,
// negative, or beyond the last stamp second (kMaxStampSeconds).
std::int64_t TimeToNs(double t);
// The stamp of ns >= 0. Throws std::out_of_range for ns < 0 or ns beyond kMaxStampSeconds.
builtin_interfaces::msg::Time StampFromNs(std::int64_t ns);
// ns of a stamp. Throws std::out_of_range for sec < 0 or nanosec >= 1e9.
std::int64_t NsFromStamp(const builtin_interfaces::msg::Time& stamp);
// Largest representable stamp second (int32 sec): 2^31 - 1 s, about 68 years.
inline constexpr std::int64_t kMaxStampSeconds = 2147483647;

// --- outgoing ---
stt_msgs::msg::PlantState ToMsg(const PlantState& s, const Meta& meta);
stt_msgs::msg::ObstacleMeasurements ToMsg(const MeasurementBatch& b, const Meta& meta);
stt_msgs::msg::ObstacleEstimates ToMsg(const EstimateBatch& b, const Meta& meta);
stt_msgs::msg::Tube ToMsg(const TubeSample& s, const Meta& meta);
stt_msgs::msg::Command ToMsg(const CommandSample& c, const Meta& meta);
stt_msgs::msg::SimEvent ToMsg(const SimEvent& e, const Meta& meta);
stt_msgs::msg::RunControl ToMsg(const RunControlEvent& e, const Meta& meta);
stt_msgs::msg::Health ToMsg(const HealthReport& h, const Meta& meta);

// --- incoming: nullopt (and one count in `drops`) when malformed; n = the scenario's dimension ---
std::optional<Received<PlantState>> FromMsg(const stt_msgs::msg::PlantState& m, int n,
                                            DropCounter& drops);
std::optional<Received<MeasurementBatch>> FromMsg(const stt_msgs::msg::ObstacleMeasurements& m,
                                                  int n, DropCounter& drops);
std::optional<Received<EstimateBatch>> FromMsg(const stt_msgs::msg::ObstacleEstimates& m, int n,
                                               DropCounter& drops);
std::optional<Received<TubeSample>> FromMsg(const stt_msgs::msg::Tube& m, int n,
                                            DropCounter& drops);
std::optional<Received<CommandSample>> FromMsg(const stt_msgs::msg::Command& m, int n,
                                               DropCounter& drops);
std::optional<Received<SimEvent>> FromMsg(const stt_msgs::msg::SimEvent& m, DropCounter& drops);
std::optional<Received<RunControlEvent>> FromMsg(const stt_msgs::msg::RunControl& m,
                                                 DropCounter& drops);
std::optional<Received<HealthReport>> FromMsg(const stt_msgs::msg::Health& m, DropCounter& drops);

// --- the ROS 2 standard types of a differential-drive robot (docs/BRIDGE.md) ---
// rt/odom: nav_msgs/Odometry, frame "odom", child "base_link"; header.stamp is the robot's time
// (s), the pose's yaw is the quaternion's (any norm), the twist is (linear.x, angular.z). Plain
// copies: the bridge judges a sample with stt::CheckOdometry (finite, time increasing, no jump).
nav_msgs::msg::Odometry ToMsg(const OdometrySample& s);
OdometrySample OdometryFromMsg(const nav_msgs::msg::Odometry& m);
// rt/cmd_vel: geometry_msgs/Twist (linear.x m/s, angular.z rad/s); the receiver checks finiteness.
geometry_msgs::msg::Twist ToMsg(const UnicycleTwist& t);
UnicycleTwist TwistFromMsg(const geometry_msgs::msg::Twist& m);

}  // namespace stt::dds
