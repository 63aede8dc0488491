// The stage of stt-tube-generator: obstacle estimates + plant state (time base) -> stt::TubeStage
// -> tube. Lockstep: for each step k (state k and estimates k both in), evaluate the tube at the
// state's time, publish it with seq k, then advance the tube state by dt: exactly
// stt::RunClosedLoop's order; on the listener thread of the input that completed the pair
// (stt::dds::StepOnArrival). Realtime: event-driven, on each new plant state (the state reader's
// listener wakes the loop, no polling): evaluate at that state's time with the newest estimates,
// after advancing the centre by the time elapsed since the last sample. The tube is a function of
// the time since the run's start (stt::RunTimeBase: any epoch of the plant's clock); the samples
// carry the plant's time. The estimates are supervised like the controller supervises the tube:
// arrival within --stale from a live tracker, and made within
// --estimates-age of the state's time, their balls grown by obstacles.speed_bound times that
// limit (stt::EstimatesAt); otherwise no tube (the controller's bounded brake), health DEGRADED,
// and a fault after --stale-fault (docs/FAULTS.md; the loop and its supervision are the stages':
// stt::dds::RunStage).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "stt/dds/service.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::dds {

struct TubeGeneratorOptions : StageOptions {
  double resume_after_s = 0.1;  // realtime: a first state later than this (s) is a restart
  int tube_readers = 2;         // the controller and the plant (see --tube-readers)
  // Realtime: largest |t_state - t_estimates| (s) a tube is made with. Not the wall-time stale
  // limit (--stale catches a dead tracker): a plant catching up after a stall publishes states
  // faster than wall time, and the newest estimates then lag by tens of ms of sim time.
  double estimates_age_s = 0.25;
  CheckpointOptions checkpoint;  // realtime: the persisted last tube a restart resumes from
};

class TubeGenerator final : public ServiceStage {
  using StateReader = Reader<stt_msgs::msg::PlantState, stt_msgs::msg::PlantStatePubSubType>;
  using EstReader =
      Reader<stt_msgs::msg::ObstacleEstimates, stt_msgs::msg::ObstacleEstimatesPubSubType>;

 public:
  TubeGenerator(const stt::Scenario& scenario, const ServiceOptions& o,
                const TubeGeneratorOptions& opt, spdlog::logger& logger);

  // The tube's readers: the controller and, by default, the plant (a plant that does not read
  // it runs with --tube-readers 1). Waiting for just one when the plant reads it too would be a
  // race in lockstep: the first tube, written once the plant's reader matched, is lost for a
  // controller matched later.
  std::vector<MatchRequirement> endpoints() const override {
    return {{&states_, 1}, {&estimates_, 1}, {&tubes_, opt_.tube_readers}};
  }
  const char* endpoints_text() const override { return "plant state, estimates, tube"; }
  // The run: its partition (launch.sh: one per launch) and scenario; a checkpoint of another
  // run in the same out folder is refused (checkpoint.hpp).
  void on_matched() override;
  stt::RunTimeBase* time_base() override { return &time_base_; }

  // Lockstep: read -> step -> write for every complete (state k, estimates k), in order.
  int lockstep_step() override;
  // Realtime: fresh inputs are a state and estimates that arrived within --stale from live
  // writers and (checked on each new state) estimates made within --estimates-age of the state's
  // time. Without them no tube is published (no avoidance claim rests on stale estimates).
  const char* realtime_step(SteadyTime now) override;
  const char* lost_writer() override {
    if (states_.writer_lost()) return "the plant state's writer";
    return estimates_.writer_lost() ? "the estimates' writer" : nullptr;
  }
  void fill_health(HealthReport& report) const override {
    report.processed = processed_;
    report.dropped = common.drops.total() + states_.rejected() + estimates_.rejected();
    report.deadline_missed = states_.deadline_missed() + estimates_.deadline_missed();
  }
  double input_age_s() const override { return OldestHealthAge(state_age_, est_age_); }
  std::string input_ages() const override {
    return "state age " + state_age_.text() + ", estimates age " + est_age_.text();
  }
  OutputStamp last_output() const override { return {stamp_, next_k_}; }
  Texts texts() const override {
    return {"plant or tracker", "no tube", "inputs fresh: tube published"};
  }
  void log_summary() const override;

 private:
  // Realtime: whether the run's origin is known for a state of plant time `t_plant`. A restart
  // that has not heard run control's start (it reaches a restarted reader from the writer's
  // history late, and in about 1 kill in 3 not at all) takes it from this run's checkpoint, when
  // the state is at most --checkpoint-max-age after it; else it waits kRunStartWaitS.
  bool origin_known(double t_plant, SteadyTime now);
  // Realtime: the tube of a new state, with the newest estimates.
  void step(const stt::PlantState& s, const Meta& meta, const EstimateBatch& e);
  // Write: the sample of relative time sample.t, stamped with the plant's time `t_plant`.
  void publish(stt::TubeSample sample, double t_plant, std::int64_t seq, std::int64_t ns);

  const stt::Scenario& scenario_;
  const int n_;
  const TubeGeneratorOptions& opt_;
  StateReader states_;
  EstReader estimates_;
  Writer<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType> tubes_;
  const stt::TubeStage stage_;
  stt::TubeState tube_state_;
  LockstepInputs<StateReader, EstReader> lockstep_;
  ReadBackCheckpoint restored_;
  std::unique_ptr<TubeCheckpoint> checkpoint_;
  stt::RunTimeBase time_base_;
  SteadyTime started_ = std::chrono::steady_clock::now();
  InputAge state_age_, est_age_;  // realtime: at the last pass
  std::optional<stt::TubeSample> last_sample_;
  std::uint64_t last_state_count_ = 0, processed_ = 0;
  std::int64_t next_k_ = 0, stamp_ = 0;
  bool origin_wait_logged_ = false, estimates_too_old_ = false;
  double estimates_age_used_ = 0.0;      // largest |t_state - t_estimates| a tube was made with (s)
  double estimates_age_refused_ = 0.0;   // largest one refused (> --estimates-age), 0 if none
  std::uint64_t estimates_refused_ = 0;  // states left without a tube for it
};

}  // namespace stt::dds
