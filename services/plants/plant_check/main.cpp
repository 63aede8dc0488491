// stt-plant-check: the conformance check of a plant against the contract (docs/BRIDGE.md). It
// plays the stack's side (the endpoints the tube generator, the controller and the world would
// have, so a plant that waits for them starts), then, item by item:
//   1. the plant publishes rt/stt/plant_state: finite, of the scenario's dimension, t strictly
//      increasing and seq increasing;
//   2. it applies commands: a force towards the target for 1.5 s makes the state's velocity
//      point that way;
//   3-5. it rejects non-finite, wrong-length and beyond-tau_max commands (its health `dropped`
//      grows);
//   6. it rejects commands from an unexpected writer (optional: reported, not failed);
//   7. when commands stop, it brakes: the speed falls below 20 % of its value within the stale
//      limit plus 3 s.
// Prints PASS/FAIL per item; exit 0 when every required item passed, 3 otherwise, 4 when no plant
// answered. Realtime only (--realtime is implied).
#include "plant_check.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"

using namespace stt::dds;
using stt::plant_check::PlantCheckOptions;
using stt::plant_check::RunPlantCheck;

int main(int argc, char** argv) {
  return RunService<PlantCheckOptions>(
      argc, argv, kPlantCheckNode,
      "Conformance check of a plant against the STT plant contract (docs/BRIDGE.md)",
      ServiceEndpoints{{kCommandTopic, kTubeTopic},
                       {kPlantStateTopic, kRunControlTopic, kHealthTopic}},
      [](CLI::App& app, PlantCheckOptions& o) {
        app.add_option("--command-rate", o.command_rate_hz, "Hz of the commands it sends")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
      },
      RunPlantCheck);
}
