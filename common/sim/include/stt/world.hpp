// The simulated world around the plant: the scenario's true moving obstacles, their noisy
// measurements, and the clearance of a configuration. Deterministic functions of (scenario, k):
// every process that simulates the world draws exactly the same numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "stt/obstacle_tracker.hpp"
#include "stt/types.hpp"

namespace stt {

// True obstacle positions at time t_s (constant velocity from t = 0).
std::vector<Obstacle> TrueObstaclesAt(const std::vector<Obstacle>& initial, double t_s);
// Noisy measurements of them: N(0, sigma^2) per axis from a counter-based stream keyed by
// (seed, step k, obstacle id), so every process draws the same numbers.
std::vector<ObstacleMeasurement> MeasureObstacles(const std::vector<Obstacle>& truth, double t_s,
                                                  std::int64_t k, double sigma, std::uint64_t seed);
// min_j ||x - o_j|| - r_o_j (+inf when there are none), configuration units.
double Clearance(const Vec& x, const std::vector<Obstacle>& truth);

}  // namespace stt
