// Obstacle estimation from noisy position measurements: one constant-velocity Kalman filter per
// obstacle id. Its estimates feed the tube generator, which then sees inflated, merged balls.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "stt/types.hpp"

namespace stt {

// Largest magnitude of a measurement's time (s), position components and radius (units) the
// tracker fuses. Far beyond any workspace or run, and small enough that the filter's arithmetic
// (dt^3 in the process noise, squared innovations) stays finite: a measurement beyond it is
// rejected like a non-finite one (a huge finite value used to overflow into a NaN radius).
inline constexpr double kTrackerMaxMagnitude = 1e9;

struct ObstacleMeasurement {
  std::int32_t id = 0;
  double t = 0.0;       // s, time the position was measured
  Vec position;         // measured centre (units)
  double radius = 0.0;  // reported physical radius (units)
};

struct TrackerParameters {
  double position_noise = 0.0;      // measurement standard deviation (units); 0 = exact
  double acceleration_noise = 0.0;  // process noise spectral density (units/s^2)
  double sigma_inflation = 3.0;     // radius grows by this many standard deviations of position
  double speed_bound = 0.0;         // v_o: radius grows by v_o * (age of the data)
  double acting_radius = 0.0;       // for merging (Assumption 4); 0 disables merging
};

// State of one filter, explicit. The constant-velocity model, its noise and the measurement are
// identical and independent per axis, so the 2n-state filter splits into n filters sharing one
// 2x2 covariance of (position, velocity) along an axis.
struct TrackState {
  std::int32_t id = 0;
  double t = 0.0;                                        // s, time of the last update
  double radius = 0.0;                                   // reported physical radius (units)
  Vec position;                                          // estimated centre at t (units)
  Vec velocity;                                          // estimated velocity (units/s)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // per-axis [pos, vel] covariance
};

struct TrackerState {
  std::map<std::int32_t, TrackState> tracks;
  std::int64_t rejected = 0;  // measurements dropped: non-finite, beyond kTrackerMaxMagnitude,
                              // of the wrong dimension, or out of order
};

struct TrackerOutput {
  std::vector<Obstacle> estimates;  // inflated, merged, predicted to the query time
  std::int32_t merges = 0;
};

class ObstacleTracker {
 public:
  // Throws std::invalid_argument naming the scenario key (obstacles.measurement_noise,
  // obstacles.speed_bound, tube.acting_radius unless 0) or tracker.* for the filter tuning.
  ObstacleTracker(int dimension, TrackerParameters parameters);
  int dimension() const { return n_; }
  // Predict each track to the measurement time and fuse it; new ids start a track.
  TrackerState update(const TrackerState& state, const std::vector<ObstacleMeasurement>& z) const;
  // Estimates predicted to time t: centre and velocity of the filter, radius inflated by
  // sigma_inflation * sqrt(max position variance) + speed_bound * (t - t_last), then merged.
  TrackerOutput estimates(const TrackerState& state, double t) const;

 private:
  int n_;
  TrackerParameters p_;
};

// Estimates predicted to one time, used at another `age_s` = |t_use - t_estimates| s away (a
// realtime tube generator evaluates the tube at the plant state's time with the newest estimates
// it has): every ball grows by speed_bound * age_s, centres and velocities are kept. An obstacle
// moves at most speed_bound (obstacles.speed_bound, units/s), so the grown ball holds the
// obstacle at t_use wherever the estimate's ball held it (in either direction of time); merged
// balls grow the same way. Throws std::invalid_argument when age_s or speed_bound is negative or
// not finite.
TrackerOutput AgeEstimates(const TrackerOutput& estimates, double age_s, double speed_bound);

struct EstimatesAtTime {
  TrackerOutput estimates;  // grown by speed_bound * max_age_s when fresh, else unchanged
  double age_s = 0.0;       // |t_use - t_estimates| (s)
  bool fresh = false;       // age_s <= max_age_s (and finite)
};

// The estimates predicted to `t_estimates_s`, to be used at `t_use_s`: fresh within `max_age_s`
// (>= 0) of it, and then every ball grown by speed_bound * max_age_s, the most the obstacle can
// have moved within the limit. The growth is the limit's, not the age's, so each obstacle's ball
// is constant per estimates batch, like the tracker's own inflation (docs/CERTIFICATE.md: it
// does not enter r_bar); growing with the age would make the balls swell at speed_bound between
// batches, a set rate the certificate does not cover. Beyond the limit (or a non-finite time)
// not fresh and unchanged: a consumer must not build an avoidance claim on them (the realtime
// tube generator publishes no tube then, and the controller brakes).
EstimatesAtTime EstimatesAt(const TrackerOutput& estimates, double t_estimates_s, double t_use_s,
                            double max_age_s, double speed_bound);

}  // namespace stt
