// Fuzz target: bytes of rt/stt/obstacle_measurements -> MeasurementBatch adapter -> tracker stage.
#include "message_harness.hpp"
#include "stt/stages.hpp"
#include "stt_msgs/msg/ObstacleMeasurementsPubSubTypes.h"

STT_FUZZ_MESSAGE_TARGET("fuzz_obstacle_measurements", stt_msgs::msg::ObstacleMeasurementsPubSubType,
                        stt::dds::MeasurementBatch) {
  const stt::dds::MeasurementBatch& b = r.value;
  Expect(std::isfinite(b.t), kTarget, "accepted a non-finite t");
  for (const stt::ObstacleMeasurement& z : b.measurements) {
    Expect(z.id >= 0 && std::isfinite(z.t) && FiniteOfLength(z.position, n) &&
               std::isfinite(z.radius) && z.radius > 0.0,
           kTarget, "accepted a measurement with a negative id or non-finite field");
  }
  static const stt::TrackerStage planar(ScenarioOfDimension(2)), spatial(ScenarioOfDimension(3));
  const stt::TrackerStage& tracker = n == 2 ? planar : spatial;
  const auto result = tracker.Step(stt::TrackerState{}, b.measurements, b.t);
  for (const stt::Obstacle& o : result.estimates.estimates) {
    Expect(FiniteOfLength(o.center, n) && FiniteOfLength(o.velocity, n) &&
               std::isfinite(o.radius) && o.radius > 0.0,
           kTarget, "the tracker made an estimate of the wrong length or a non-finite field");
  }
}
