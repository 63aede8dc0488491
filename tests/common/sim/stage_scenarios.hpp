// What the stage tests share: the scenario they run on, and the test vectors.
#pragma once

#include "../test_vec.hpp"
#include "stt/scenario.hpp"

namespace stt {

using test::V2;

// The 2-D case study (deploy/scenarios/mobile_robot_2d.yaml: k1 = 0.06 m/s, r_max = 0.45 m).
inline Scenario Scenario2d() {
  return LoadScenario(STT_SOURCE_DIR "/deploy/scenarios/mobile_robot_2d.yaml");
}

}  // namespace stt
