// Fuzz target: the scenario loader (YAML text -> Scenario). Every input must either throw the
// project's config error (stt::ScenarioError, naming a key) or yield a scenario that passes the
// loader's own validation again: written back with ScenarioToYaml and re-parsed, it must load and
// write the same text (a fixed point). Any other exception, a crash or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "stt/scenario.hpp"
#include "stt/scenario_writer.hpp"

namespace {

[[noreturn]] void Finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stt::Scenario scenario;
  try {
    scenario = stt::ParseScenario(text, "<fuzz>");
  } catch (const stt::ScenarioError&) {
    return 0;  // rejected with the config error: the expected outcome for most inputs
  } catch (const std::exception& e) {
    Finding("ParseScenario threw something other than ScenarioError", e.what());
  }
  if (scenario.dimension != 2 && scenario.dimension != 3)
    Finding("accepted dimension", std::to_string(scenario.dimension));
  if (!(scenario.sim.dt > 0.0) || !(scenario.sim.duration > 0.0))
    Finding("accepted a non-positive sim.dt or sim.duration", text);
  std::string yaml;
  try {
    yaml = stt::ScenarioToYaml(scenario);
    const stt::Scenario again = stt::ParseScenario(yaml, "<fuzz round trip>");
    if (stt::ScenarioToYaml(again) != yaml) Finding("round trip is not a fixed point", yaml);
  } catch (const std::exception& e) {
    Finding("an accepted scenario does not pass validation when written back", e.what());
  }
  return 0;
}
