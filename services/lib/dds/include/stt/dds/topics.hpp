// Topic names of the distributed stack (ROS 2 conventions: "rt/" prefix) and the names of the
// XML QoS profiles of their endpoints (deploy/profiles/*.xml). The only place these strings live.
#pragma once

#include <string>

namespace stt::dds {

inline constexpr const char kPlantStateTopic[] = "rt/stt/plant_state";
inline constexpr const char kObstacleMeasurementsTopic[] = "rt/stt/obstacle_measurements";
inline constexpr const char kObstacleEstimatesTopic[] = "rt/stt/obstacle_estimates";
inline constexpr const char kTubeTopic[] = "rt/stt/tube";
inline constexpr const char kCommandTopic[] = "rt/stt/command";
inline constexpr const char kSimEventsTopic[] = "rt/stt/sim_events";
inline constexpr const char kHealthTopic[] = "rt/stt/health";
inline constexpr const char kRunControlTopic[] = "rt/stt/run_control";
// The standard ROS 2 topics of a differential-drive base (docs/BRIDGE.md).
inline constexpr const char kCmdVelTopic[] = "rt/cmd_vel";
inline constexpr const char kOdomTopic[] = "rt/odom";
// The realtime tube generator's own checkpoint of its last tube (the Tube type), persisted so that
// a restarted generator resumes from it (docs/FAULTS.md); written and read by that process only.
inline constexpr const char kTubeCheckpointTopic[] = "rt/stt/tube_checkpoint";

// header.frame_id of the messages (docs/MESSAGES.md). Every vector of the stack is expressed in
// the world frame (inertial, fixed to the scenario's origin; axes as the scenario's coordinates);
// the body frame (attached to the plant's body, origin at its centre) names the frame a robot's
// own sensors would report in: no message of the stack uses it today. Events and health carry no
// spatial data: empty frame_id, as ROS 2 does for frame-less headers.
inline constexpr const char kWorldFrame[] = "world";
inline constexpr const char kBodyFrame[] = "body";
inline constexpr const char kNoFrame[] = "";

// The participant profile every transport profile file (--profile) must define.
inline constexpr const char kParticipantProfile[] = "stt_participant";

enum class Endpoint { kWriter, kReader };

// "stt.<key>.<lockstep|realtime>.<writer|reader>" for the per-step topics (key is the topic name
// without "rt/stt/"), "stt.<key>.<writer|reader>" for sim_events, health, run_control,
// tube_checkpoint and the ROS 2 topics cmd_vel and odom (key without "rt/").
std::string QosProfileName(const std::string& topic, bool realtime, Endpoint endpoint);

// Process names (also the source_id of their messages and the stem of their log/ready files).
inline constexpr const char kPlantSimNode[] = "stt-plant-sim";
inline constexpr const char kObstacleTrackerNode[] = "stt-obstacle-tracker";
inline constexpr const char kTubeGeneratorNode[] = "stt-tube-generator";
inline constexpr const char kControllerNode[] = "stt-controller";
inline constexpr const char kWorldNode[] = "stt-world";
inline constexpr const char kDiffDriveBridgeNode[] = "stt-diffdrive-bridge";
inline constexpr const char kDiffDriveSimNode[] = "stt-diffdrive-sim";
inline constexpr const char kPlantCheckNode[] = "stt-plant-check";

}  // namespace stt::dds
