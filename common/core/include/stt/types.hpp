// Basic value types shared by every stage of the method.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace stt {

// The method works in n = 2 or n = 3 dimensions. A dynamic-size vector with a fixed maximum of 3
// keeps the dimension a run-time choice (from the scenario) while never touching the heap.
constexpr int kMaxDimension = 3;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDimension, 1>;

// A closed ball B(center, radius); units are those of the configuration space (m or rad).
struct Ball {
  Vec center;
  double radius = 0.0;
};

// One unsafe set U^(j)(t) = B(o^(j)(t), r_o^(j)) as seen by the tube generator.
struct Obstacle {
  std::int32_t id = 0;       // stable identifier; merged groups take the smallest member id
  Vec center;                // o^(j), configuration units
  Vec velocity;              // d o^(j)/dt, configuration units per s
  double radius = 0.0;       // r_o^(j), configuration units
  std::int32_t members = 1;  // how many original obstacles this ball encloses (1 = not merged)
};

// Plant configuration and velocity: x and v = dx/dt of the Euler-Lagrange system.
struct PlantState {
  double t = 0.0;  // s since the start of the run
  Vec x;           // configuration (m or rad)
  Vec v;           // velocity (m/s or rad/s)
};

// True when every entry is finite.
inline bool AllFinite(const Vec& v) { return v.allFinite(); }

}  // namespace stt
