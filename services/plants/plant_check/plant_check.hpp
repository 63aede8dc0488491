// stt-plant-check's library: the conformance check of a plant against the contract
// (docs/BRIDGE.md), run by RunPlantCheck on the stack's endpoints; the parts without DDS (the
// state-sequence rule, the malformed commands sent, the tally of the items) are unit-tested.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "stt/dds/service.hpp"

namespace stt::plant_check {

struct PlantCheckOptions {
  double command_rate_hz = 200.0;
};

// Item 1's rule on the plant's states: t strictly increasing and seq increasing from one state
// to the next; the same state again (same seq and t, e.g. before the run starts) is allowed.
class StateSequence {
 public:
  // False when the state breaks the rule against the previous one; it becomes the previous one
  // either way.
  bool accept(std::int64_t seq, double t);

 private:
  bool seen_ = false;
  std::int64_t seq_ = -1;
  double t_ = 0.0;
};

// Items 3-6: the commands a plant must reject, each sent for 0.3 s between valid pushes.
struct GarbageCommand {
  std::string what;  // "non-finite", ...
  Vec tau;
  std::string source;  // the writer's source_id
  bool required;       // false: reported, not failed
};
// `dir`: the unit direction of the push (towards the target), `push` the valid command along it.
std::vector<GarbageCommand> GarbageCommands(const Vec& tau_max, const Vec& dir, const Vec& push);

// The unit vector from `from` towards `to` (zero length guarded).
Vec UnitTowards(const Vec& from, const Vec& to);

// The PASS / FAIL / NOT MET tally and the exit code: 0 when every required item passed, the
// run's "task not met" code otherwise.
class ConformanceTally {
 public:
  // Counts the item; its tag ("PASS", "FAIL", "NOT MET (optional)").
  const char* item(bool ok, bool required);
  // "PASS: 6 items passed, 0 failed, 1 optional items not met" (FAIL when one failed).
  std::string summary() const;
  int exit_code() const;
  int passed() const { return passed_; }
  int failed() const { return failed_; }

 private:
  int passed_ = 0, failed_ = 0, optional_failed_ = 0;
};

// The check against the plant of the run (realtime); the exit code (kExitFault: no plant).
int RunPlantCheck(const Scenario& scenario, const dds::ServiceOptions& options,
                  const PlantCheckOptions& check, spdlog::logger& log);

}  // namespace stt::plant_check
