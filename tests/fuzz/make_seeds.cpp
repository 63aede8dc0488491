// Writes the seed corpus of the message fuzz targets: serialized samples (as a DataWriter sends
// them: encapsulation header + CDR) of every topic type, built from core values through the
// adapters (ToMsg), valid ones of dimension 2 and 3 and a few the adapters must reject.
//   stt_fuzz_make_seeds OUT_DIR [REGRESSIONS_DIR]
// writes OUT_DIR/<target>/<name>.cdr (tests/fuzz/corpus is its committed output) and, given
// REGRESSIONS_DIR (tests/fuzz/regressions), the rebuilt inputs of findings whose fuzzer inputs no
// longer decode after an IDL change (docs/FUZZING.md, findings 3 and 4). The bag target's seeds
// (OUT_DIR/bag/: a small bag database and offered_qos_profiles texts) are written by the bag
// writer the recorder uses.
#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "stt/bag/bag.hpp"

#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "stt/dds/adapters.hpp"
#include "stt/dds/topics.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/HealthPubSubTypes.h"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/RunControlPubSubTypes.h"
#include "stt_msgs/msg/SimEventPubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace {

using namespace stt::dds;
using stt::Vec;
namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

fs::path g_out;

template <class PubSubType>
void Write(const std::string& target, const std::string& name, typename PubSubType::type msg) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) {
    std::fprintf(stderr, "cannot serialize %s/%s\n", target.c_str(), name.c_str());
    std::exit(1);
  }
  fs::create_directories(g_out / target);
  std::ofstream(g_out / target / (name + ".cdr"), std::ios::binary)
      .write(reinterpret_cast<const char*>(payload.data), payload.length);
}

Vec V(int n, double value) { return Vec::Constant(n, value); }

template <class PubSubType>
std::vector<std::uint8_t> Bytes(typename PubSubType::type msg) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) std::exit(1);
  return {payload.data, payload.data + payload.length};
}

void WriteText(const std::string& target, const std::string& name, const std::string& text) {
  fs::create_directories(g_out / target);
  std::ofstream(g_out / target / name, std::ios::binary) << text;
}

// The bag target's seeds: offered_qos_profiles texts and a bag of two topics written by BagWriter,
// compacted to 512-byte pages without WAL (a standalone file of a few KB that the fuzzer can
// mutate within its -max_len).
void WriteBagSeeds(const Meta& meta) {
  namespace msg = stt_msgs::msg;
  stt::bag::Qos reliable;
  reliable.history = 1;
  reliable.depth = 10;
  reliable.deadline_ns = 100000000;
  reliable.liveliness = 3;
  reliable.liveliness_lease_ns = 1500000000;
  stt::bag::Qos best_effort;
  best_effort.reliability = 2;
  best_effort.durability = 1;
  const std::string qos = stt::bag::QosProfilesYaml({reliable, best_effort});
  WriteText("bag", "qos_two_profiles.yaml", qos);
  WriteText("bag", "qos_infinite.yaml", stt::bag::QosProfilesYaml({stt::bag::Qos{}}));
  const fs::path dir = fs::temp_directory_path() / "stt_fuzz_make_seeds_bag";
  fs::remove_all(dir);
  std::string db_path;
  {
    stt::bag::BagWriter writer(dir.string(), 100, 1000.0);
    const std::int64_t state = writer.add_topic(stt::bag::RosTopicName(kPlantStateTopic),
                                                "stt_msgs/msg/PlantState", qos, {});
    const std::int64_t event = writer.add_topic(stt::bag::RosTopicName(kSimEventsTopic),
                                                "stt_msgs/msg/SimEvent", qos, {"ros2idl", "x"});
    for (int i = 0; i < 3; ++i) {
      const auto b = Bytes<msg::PlantStatePubSubType>(
          ToMsg(stt::PlantState{0.001 * i, V(2, 0.5), V(2, -0.1)}, meta));
      writer.write(state, 1000 + i, b.data(), b.size());
    }
    const auto e = Bytes<msg::SimEventPubSubType>(
        ToMsg(SimEvent{0.0, SimEventKind::kRunStarted, -1, 0.0, ""}, meta));
    writer.write(event, 999, e.data(), e.size());
    writer.close();
    db_path = writer.db_path();
  }
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK ||
      sqlite3_exec(db, "PRAGMA journal_mode=DELETE; PRAGMA page_size=512; VACUUM;", nullptr,
                   nullptr, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "cannot compact %s: %s\n", db_path.c_str(), sqlite3_errmsg(db));
    std::exit(1);
  }
  sqlite3_close(db);
  fs::copy_file(db_path, g_out / "bag" / "two_topics.db3", fs::copy_options::overwrite_existing);
  fs::remove_all(dir);
}

// Finding 3: members near INT32_MAX (only >= 1 was checked) overflowed the int32 sum when the tube
// law merged two close estimates. Finding 4: finite but huge measurement values (positions,
// radii, times far apart) made the tracker's prediction overflow into a NaN radius.
void WriteRegressions(const fs::path& dir, const Meta& meta) {
  namespace msg = stt_msgs::msg;
  g_out = dir;
  constexpr std::int32_t kBig = std::numeric_limits<std::int32_t>::max();
  for (int n : {2, 3}) {
    const std::string d = std::to_string(n) + "d";
    EstimateBatch e;
    e.t = 0.002;
    e.output.estimates = {{0, V(n, 2.0), V(n, 0.0), 0.4, kBig},
                          {1, V(n, 2.1), V(n, 0.0), 0.4, kBig}};
    Write<msg::ObstacleEstimatesPubSubType>("obstacle_estimates", "members_overflow_" + d,
                                            ToMsg(e, meta));
    e.output.estimates = {{0, V(n, 2.0), V(n, 0.0), 0.4, kBig - 1},
                          {1, V(n, 2.1), V(n, 0.0), 0.4, 2}};
    Write<msg::ObstacleEstimatesPubSubType>("obstacle_estimates", "members_sum_overflow_" + d,
                                            ToMsg(e, meta));
    MeasurementBatch z;
    z.t = 1e300;
    z.measurements = {{0, 0.0, V(n, 1.0), 0.3}, {0, 1e300, V(n, 1.0), 0.3}};
    Write<msg::ObstacleMeasurementsPubSubType>("obstacle_measurements",
                                               "huge_time_gap_nan_radius_" + d, ToMsg(z, meta));
    z.t = 0.002;
    z.measurements = {{0, 0.002, V(n, 1e308), 1.5e308}, {1, 0.002, V(n, -1e308), 1.5e308}};
    Write<msg::ObstacleMeasurementsPubSubType>("obstacle_measurements",
                                               "huge_radius_nan_radius_" + d, ToMsg(z, meta));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: %s OUT_DIR [REGRESSIONS_DIR]\n", argv[0]);
    return 2;
  }
  g_out = argv[1];
  namespace msg = stt_msgs::msg;
  const Meta meta{1000000, 1, kPlantSimNode};
  for (int n : {2, 3}) {
    const std::string d = std::to_string(n) + "d";
    Write<msg::PlantStatePubSubType>("plant_state", "valid_" + d,
                                     ToMsg(stt::PlantState{0.001, V(n, 0.5), V(n, -0.1)}, meta));
    stt::TubeSample tube;
    tube.t = 0.001;
    tube.center = V(n, 0.4);
    tube.center_rate = V(n, 0.2);
    tube.radius = 0.5;
    tube.radius_rate = -0.01;
    tube.mode = stt::TubeMode::kAvoid;
    tube.nearest_obstacle = 3;
    tube.nearest_distance = 1.5;
    tube.merges = 1;
    tube.acting_sets = 2;
    Write<msg::TubePubSubType>("tube", "valid_" + d, ToMsg(tube, meta));
    tube.nearest_distance = kInf;
    Write<msg::TubePubSubType>("tube", "no_obstacle_" + d, ToMsg(tube, meta));
    stt::ControlOutput u;
    u.tau = V(n, 1.5);
    u.e1 = 0.3;
    u.v_r = u.e_v = u.rho_v = u.eps_v = V(n, 0.1);
    u.flags = stt::kControlOutsideFunnel;
    Write<msg::CommandPubSubType>("command", "valid_" + d, ToMsg(CommandSample{0.001, u}, meta));
    u.v_r = u.e_v = u.rho_v = u.eps_v = Vec();
    Write<msg::CommandPubSubType>("command", "brake_" + d, ToMsg(CommandSample{0.001, u}, meta));
    MeasurementBatch z;
    z.t = 0.002;
    z.measurements = {{0, 0.002, V(n, 2.0), 0.3}, {7, 0.002, V(n, -1.0), 0.1}};
    Write<msg::ObstacleMeasurementsPubSubType>("obstacle_measurements", "valid_" + d,
                                               ToMsg(z, meta));
    EstimateBatch e;
    e.t = 0.002;
    e.output.merges = 1;
    e.output.estimates = {{0, V(n, 2.0), V(n, 0.1), 0.4, 2}, {7, V(n, -1.0), V(n, 0.0), 0.2, 1}};
    Write<msg::ObstacleEstimatesPubSubType>("obstacle_estimates", "valid_" + d, ToMsg(e, meta));
  }
  // Samples the adapters must reject (and count).
  Write<msg::PlantStatePubSubType>(
      "plant_state", "nan_x", ToMsg(stt::PlantState{0.0, Vec::Constant(2, kNaN), V(2, 0.0)}, meta));
  Write<msg::PlantStatePubSubType>("plant_state", "empty",
                                   ToMsg(stt::PlantState{0.0, Vec(), Vec()}, meta));
  Write<msg::ObstacleMeasurementsPubSubType>("obstacle_measurements", "empty",
                                             ToMsg(MeasurementBatch{}, meta));
  // One refused sample per adapter check that a target's properties guard, so that the replay
  // (not only a fuzzing run) fails when the check is lost (docs/FUZZING.md, "Every target can
  // fail").
  {
    stt::TubeSample tube;
    tube.t = 0.001;
    tube.center = tube.center_rate = V(2, 0.0);
    tube.radius = 0.5;
    tube.nearest_distance = kNaN;
    Write<msg::TubePubSubType>("tube", "nan_nearest_distance", ToMsg(tube, meta));
    stt::ControlOutput u;
    u.tau = V(2, 1.0);
    u.e1 = kNaN;
    Write<msg::CommandPubSubType>("command", "nan_e1", ToMsg(CommandSample{0.001, u}, meta));
    u.e1 = 0.1;
    u.tau = Vec::Constant(2, kInf);
    Write<msg::CommandPubSubType>("command", "infinite_tau", ToMsg(CommandSample{0.001, u}, meta));
    MeasurementBatch z;
    z.t = 0.002;
    z.measurements = {{0, 0.002, V(2, 2.0), 0.0}};
    Write<msg::ObstacleMeasurementsPubSubType>("obstacle_measurements", "zero_radius",
                                               ToMsg(z, meta));
    EstimateBatch e;
    e.t = 0.002;
    e.output.estimates = {{0, V(2, 2.0), V(2, 0.0), 0.4, 0}};
    Write<msg::ObstacleEstimatesPubSubType>("obstacle_estimates", "zero_members", ToMsg(e, meta));
    Write<msg::SimEventPubSubType>(
        "sim_events", "unknown_kind",
        ToMsg(SimEvent{0.5, static_cast<SimEventKind>(200), -1, 0.0, ""}, meta));
    HealthReport h;
    h.node = kControllerNode;
    h.state = static_cast<HealthState>(200);
    Write<msg::HealthPubSubType>("health", "unknown_state", ToMsg(h, meta));
    h.state = HealthState::kRunning;
    h.node.clear();
    Write<msg::HealthPubSubType>("health", "empty_node", ToMsg(h, meta));
  }
  for (SimEventKind kind :
       {SimEventKind::kContact, SimEventKind::kRunStarted, SimEventKind::kRunFinished,
        SimEventKind::kFault, SimEventKind::kRunAborted}) {
    SimEvent ev{0.5, kind, kind == SimEventKind::kContact ? 2 : -1, 0.01, "detail"};
    Write<msg::SimEventPubSubType>("sim_events", "kind_" + std::to_string(static_cast<int>(kind)),
                                   ToMsg(ev, meta));
  }
  HealthReport h;
  h.node = kControllerNode;
  h.state = HealthState::kDegraded;
  h.processed = 100;
  h.dropped = 2;
  h.stale = 3;
  h.input_age = kInf;
  h.detail = "stale input";
  Write<msg::HealthPubSubType>("health", "degraded", ToMsg(h, meta));
  h.state = HealthState::kRunning;
  h.input_age = 0.001;
  h.detail.clear();
  Write<msg::HealthPubSubType>("health", "running", ToMsg(h, meta));
  // The plant contract's run control: every kind, and the two the adapter must refuse.
  for (RunControlKind kind : {RunControlKind::kStarted, RunControlKind::kFinished,
                              RunControlKind::kFault, RunControlKind::kAborted}) {
    Write<msg::RunControlPubSubType>("run_control",
                                     "kind_" + std::to_string(static_cast<int>(kind)),
                                     ToMsg(RunControlEvent{12.5, kind, "detail"}, meta));
  }
  Write<msg::RunControlPubSubType>(
      "run_control", "unknown_kind",
      ToMsg(RunControlEvent{0.5, static_cast<RunControlKind>(200), ""}, meta));
  Write<msg::RunControlPubSubType>(
      "run_control", "nan_t", ToMsg(RunControlEvent{kNaN, RunControlKind::kStarted, ""}, meta));
  // The robot's odometry (rt/odom): moving, at rest, and one the bridge must refuse.
  Write<nav_msgs::msg::OdometryPubSubType>(
      "odometry", "moving", ToMsg(stt::OdometrySample{1.25, {0.5, -0.2, 0.3}, {0.2, 0.1}}));
  Write<nav_msgs::msg::OdometryPubSubType>(
      "odometry", "at_rest", ToMsg(stt::OdometrySample{100.0, {0.0, 0.0, 0.0}, {0.0, 0.0}}));
  Write<nav_msgs::msg::OdometryPubSubType>(
      "odometry", "nan_twist", ToMsg(stt::OdometrySample{2.0, {0.5, -0.2, 0.3}, {kNaN, 0.1}}));
  WriteBagSeeds(meta);
  if (argc == 3) WriteRegressions(argv[2], meta);
  return 0;
}
