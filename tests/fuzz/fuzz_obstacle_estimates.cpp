// Fuzz target: bytes of rt/stt/obstacle_estimates -> EstimateBatch adapter -> tube stage.
#include "message_harness.hpp"
#include "stt/stages.hpp"
#include "stt/tube.hpp"
#include "stt_msgs/msg/ObstacleEstimatesPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_obstacle_estimates", stt_msgs::msg::ObstacleEstimatesPubSubType,
                        stt::dds::EstimateBatch) {
  const stt::dds::EstimateBatch& b = r.value;
  Expect(std::isfinite(b.t) && b.output.merges >= 0, kTarget,
         "accepted a non-finite t or negative merges");
  for (const stt::Obstacle& o : b.output.estimates) {
    Expect(FiniteOfLength(o.center, n) && FiniteOfLength(o.velocity, n) &&
               std::isfinite(o.radius) && o.radius > 0.0 && o.members >= 1,
           kTarget, "accepted an estimate with a non-finite or out-of-range field");
  }
  static const stt::TubeStage planar(ScenarioOfDimension(2)), spatial(ScenarioOfDimension(3));
  const stt::TubeStage& tubes = n == 2 ? planar : spatial;
  // The merge keeps the count of original obstacles: every ball >= 1, the total unchanged
  // (an int32 overflow shows here in any build, not only under UBSan).
  std::int64_t total = 0;
  for (const stt::Obstacle& o : b.output.estimates) total += o.members;
  std::int64_t merged_total = 0;
  for (const stt::Obstacle& o : stt::MergeCloseObstacles(b.output.estimates, 0.5).obstacles) {
    Expect(o.members >= 1, kTarget, "a merged ball has members < 1");
    merged_total += o.members;
  }
  Expect(merged_total == total, kTarget, "merging changed the total of members");
  const stt::TubeSample s = tubes.Evaluate(tubes.InitialState(), b.t, b.output);
  Expect(s.center.size() == n && s.center_rate.size() == n, kTarget,
         "the tube stage made a sample of the wrong length");
}
