#include "message_harness.hpp"

namespace stt::fuzz {

const Scenario& ScenarioOfDimension(int n) {
  static const Scenario planar =
      LoadScenario(STT_SOURCE_DIR "/deploy/scenarios/mobile_robot_2d.yaml");
  static const Scenario spatial =
      LoadScenario(STT_SOURCE_DIR "/deploy/scenarios/quadrotor_3d.yaml");
  if (n != 2 && n != 3) Finding("harness", "no scenario of dimension " + std::to_string(n));
  return n == 2 ? planar : spatial;
}

}  // namespace stt::fuzz
