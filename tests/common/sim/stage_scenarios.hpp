// What the stage tests share: the scenario they run on and a 2-vector.
#pragma once

#include "stt/scenario.hpp"
#include "stt/types.hpp"

namespace stt {

// The 2-D case study (deploy/scenarios/mobile_robot_2d.yaml: k1 = 0.06 m/s, r_max = 0.45 m).
inline Scenario Scenario2d() {
  return LoadScenario(STT_SOURCE_DIR "/deploy/scenarios/mobile_robot_2d.yaml");
}

inline Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

}  // namespace stt
