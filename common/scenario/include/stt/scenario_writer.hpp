// A Scenario as a scenario file (YAML, schema in docs/SCENARIO.md): the inverse of
// ParseScenario. For every scenario the loader accepts,
//   ParseScenario(ScenarioToYaml(s)) == s
// field for field (source_path aside), every double bit for bit: numbers are written in the
// shortest form that reads back as the same double (std::to_chars), seeds as whole numbers.
#pragma once

#include <string>

#include "stt/scenario.hpp"

namespace stt {

// The scenario as one YAML document. Every key the schema has is written, optional ones with
// their values (defaults included), so the file does not depend on the table's defaults; explicit
// obstacles as listed, a random block as its parameters (count, seed, radius, region, min_gap),
// not as the obstacles it draws. Fields the schema has no key for are not written: source_path,
// the derived tube.start / target / target_radius (taken from the task by the loader), plant.mass
// of a spacecraft and plant.inertia of the other models, and rt_stt unless the method is rt_stt.
// `comment` (may hold several lines) is written first as YAML comment lines. Throws
// std::invalid_argument naming the key for a value no file can hold: a non-finite number, or a
// vector whose length is not the scenario's dimension.
std::string ScenarioToYaml(const Scenario& scenario, const std::string& comment = "");

// Writes ScenarioToYaml(scenario, comment) to `path` (replacing the file). Throws
// std::invalid_argument as ScenarioToYaml does, std::runtime_error naming the path when the file
// cannot be written completely.
void SaveScenario(const Scenario& scenario, const std::string& path,
                  const std::string& comment = "");

}  // namespace stt
