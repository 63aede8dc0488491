// The "unknown" Euler-Lagrange plants, simulated with Bullet (double precision). Only the
// simulator links this library; controllers never read a plant parameter.
#pragma once

#include <memory>
#include <vector>

#include "stt/scenario.hpp"
#include "stt/types.hpp"

namespace stt::plant {

// Seeded, smooth, bounded disturbance: d_i(t) = bound_i (0.6 sin(w1_i t + phi1_i) +
// 0.4 sin(w2_i t + phi2_i)), frequencies and phases drawn from the seed. |d_i(t)| <= bound_i.
class Disturbance {
 public:
  Disturbance() = default;  // zero
  Disturbance(const Vec& bound, std::uint64_t seed);
  Vec operator()(double t) const;

 private:
  Vec bound_, w1_, w2_, phi1_, phi2_;
};

// A simulated plant. Stateful by necessity (the Bullet world lives here).
class Plant {
 public:
  virtual ~Plant() = default;
  virtual int dimension() const = 0;
  // Configuration x, velocity v = dx/dt at the current time.
  virtual PlantState state() const = 0;
  // Applies the generalized force tau (plus the disturbance) for dt seconds. A non-finite tau is
  // treated as zero and counted.
  virtual void step(const Vec& tau, double dt) = 0;
  virtual long rejected_commands() const = 0;
  // True when the plant's body touches one of the balls, by Bullet's own contact test (not by
  // the controller's numbers). Balls are in configuration space.
  virtual bool in_contact(const std::vector<Ball>& obstacles) const = 0;
};

// Builds the configured plant at x0, v0. Throws std::invalid_argument on bad parameters.
std::unique_ptr<Plant> MakePlant(const PlantConfig& config, int dimension);

}  // namespace stt::plant
