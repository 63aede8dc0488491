#include "stt/obstacle_tracker.hpp"

#include <cmath>

#include "checks.hpp"
#include "stt/tube.hpp"

namespace stt {
namespace {

// Smallest measurement variance used, so an exact sensor (noise 0) still gives a regular update.
constexpr double kMinVariance = 1e-12;

// Predicts one track to time t (t >= track.t): x = F x, P = F P F^T + Q with the
// continuous white-noise-acceleration Q of spectral density q.
TrackState Predict(const TrackState& track, double t, double q) {
  TrackState out = track;
  const double dt = t - track.t;
  if (dt <= 0.0) return out;
  out.t = t;
  out.position = track.position + dt * track.velocity;
  Eigen::Matrix2d f;
  f << 1.0, dt, 0.0, 1.0;
  Eigen::Matrix2d noise;
  noise << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  out.covariance = f * track.covariance * f.transpose() + q * noise;
  return out;
}

bool WithinMagnitude(double value) { return std::abs(value) <= kTrackerMaxMagnitude; }

bool Usable(const ObstacleMeasurement& m, int n) {
  if (m.position.size() != n || !WithinMagnitude(m.t) || !WithinMagnitude(m.radius)) return false;
  for (Eigen::Index i = 0; i < m.position.size(); ++i) {
    if (!WithinMagnitude(m.position[i])) return false;  // also false for NaN
  }
  return m.radius >= 0.0;
}

}  // namespace

ObstacleTracker::ObstacleTracker(int dimension, TrackerParameters parameters)
    : n_(dimension), p_(parameters) {
  if (n_ != 2 && n_ != 3) {
    detail::Fail("tracker.dimension", std::to_string(n_), "must be 2 or 3");
  }
  detail::Require("obstacles.measurement_noise", p_.position_noise);
  detail::RequireNonNegative("tracker.acceleration_noise", p_.acceleration_noise);
  detail::RequireNonNegative("tracker.sigma_inflation", p_.sigma_inflation);
  detail::Require("obstacles.speed_bound", p_.speed_bound);
  // 0 is the tracker's own "no merging"; any other value is the scenario's r_a.
  if (p_.acting_radius != 0.0) detail::Require("tube.acting_radius", p_.acting_radius);
}

TrackerState ObstacleTracker::update(const TrackerState& state,
                                     const std::vector<ObstacleMeasurement>& z) const {
  TrackerState out = state;
  const double r = std::max(p_.position_noise * p_.position_noise, kMinVariance);
  const double q = p_.acceleration_noise * p_.acceleration_noise;
  for (const ObstacleMeasurement& m : z) {
    if (!Usable(m, n_)) {
      ++out.rejected;
      continue;
    }
    auto it = out.tracks.find(m.id);
    if (it == out.tracks.end()) {
      // First sighting: position as measured, velocity unknown within the bound v_o.
      TrackState track;
      track.id = m.id;
      track.t = m.t;
      track.radius = m.radius;
      track.position = m.position;
      track.velocity = Vec::Zero(n_);
      track.covariance << r, 0.0, 0.0, std::max(p_.speed_bound * p_.speed_bound, kMinVariance);
      out.tracks.emplace(m.id, track);
      continue;
    }
    if (m.t < it->second.t) {  // out-of-order sample: older than what the filter has fused
      ++out.rejected;
      continue;
    }
    TrackState track = Predict(it->second, m.t, q);
    const double s = track.covariance(0, 0) + r;
    const Eigen::Vector2d gain = track.covariance.col(0) / s;
    const Vec innovation = m.position - track.position;
    track.position += gain[0] * innovation;
    track.velocity += gain[1] * innovation;
    Eigen::Matrix2d joseph = Eigen::Matrix2d::Identity();
    joseph(0, 0) -= gain[0];
    joseph(1, 0) -= gain[1];
    // Joseph form keeps the covariance symmetric positive semi-definite.
    track.covariance = joseph * track.covariance * joseph.transpose() + r * gain * gain.transpose();
    track.radius = m.radius;
    it->second = track;
  }
  return out;
}

TrackerOutput ObstacleTracker::estimates(const TrackerState& state, double t) const {
  const double q = p_.acceleration_noise * p_.acceleration_noise;
  std::vector<Obstacle> raw;
  raw.reserve(state.tracks.size());
  for (const auto& [id, track] : state.tracks) {
    const TrackState predicted = Predict(track, t, q);
    Obstacle o;
    o.id = id;
    o.center = predicted.position;
    o.velocity = predicted.velocity;
    const double age = std::max(t - track.t, 0.0);
    o.radius = track.radius + p_.sigma_inflation * std::sqrt(predicted.covariance(0, 0)) +
               p_.speed_bound * age;
    raw.push_back(o);
  }
  TrackerOutput out;
  if (p_.acting_radius > 0.0) {
    MergeResult merged = MergeCloseObstacles(raw, p_.acting_radius);
    out.estimates = std::move(merged.obstacles);
    out.merges = merged.merges;
  } else {
    out.estimates = std::move(raw);
  }
  return out;
}

TrackerOutput AgeEstimates(const TrackerOutput& estimates, double age_s, double speed_bound) {
  if (!std::isfinite(age_s) || age_s < 0.0) {
    detail::Fail("estimates age (s)", detail::FormatValue(age_s), "must be finite and >= 0");
  }
  detail::Require("obstacles.speed_bound", speed_bound);
  TrackerOutput out = estimates;
  for (Obstacle& o : out.estimates) o.radius += speed_bound * age_s;
  return out;
}

EstimatesAtTime EstimatesAt(const TrackerOutput& estimates, double t_estimates_s, double t_use_s,
                            double max_age_s, double speed_bound) {
  EstimatesAtTime out;
  out.age_s = std::abs(t_use_s - t_estimates_s);
  out.fresh = std::isfinite(out.age_s) && out.age_s <= max_age_s;
  out.estimates = out.fresh ? AgeEstimates(estimates, max_age_s, speed_bound) : estimates;
  return out;
}

}  // namespace stt
