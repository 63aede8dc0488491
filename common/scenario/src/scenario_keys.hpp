// Where each key of the parameter table (stt/parameters.hpp) lives in a Scenario. The table says
// what a key is (type, shape, range, cross-key rule, presence, default, unit, description); its
// binding here says which field holds the value and when a conditional key applies. The loader
// (scenario.cpp) and the writer (scenario_writer.cpp) walk the table and reach every value through
// these bindings, so neither names a key or a field of its own: a new key is its table entry plus
// its binding, and Binding() demands one binding for every table key (and no other).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "stt/parameters.hpp"
#include "stt/scenario.hpp"

namespace stt::scenario_keys {

// A key's value: kNumber, kVector, kWholeNumber, kString / kEnum (the YAML spelling).
using Value = std::variant<double, Vec, std::uint64_t, std::string>;

// Whether a conditional key, or an optional one that an earlier value can refuse, applies.
struct Applies {
  enum class Kind { kAsTheTableSays, kRequired, kRefused };
  Kind kind = Kind::kAsTheTableSays;
  // kRequired: appended to "missing required key 'k'", e.g. "(model spacecraft)". kRefused: the
  // message, written after the value as read (" is not allowed for model ...") unless
  // `after_value` is false.
  std::string why;
  bool after_value = true;
};

struct Binding {
  // Leaves: the value of entry `index` of the list the key is in (obstacles.list[index]; 0 and
  // ignored elsewhere). The getter throws std::invalid_argument (naming the key) for a value no
  // file can hold.
  Value (*get)(const Scenario&, std::size_t) = nullptr;
  void (*set)(Scenario&, std::size_t, const Value&) = nullptr;
  // Optional sections: whether the scenario has it (writer), and making it present (loader).
  bool (*present)(const Scenario&) = nullptr;
  void (*create)(Scenario&) = nullptr;
  // List sections: how many entries, and making room for them (loader).
  std::size_t (*size)(const Scenario&) = nullptr;
  void (*resize)(Scenario&, std::size_t) = nullptr;
  // Conditional keys (and optional ones an earlier value refuses), from what was read before.
  Applies (*applies)(const Scenario&) = nullptr;
  // A rule between the value and an earlier one that is no range (plant.model spacecraft needs
  // n = 3): the message, "" when it holds.
  std::string (*check)(const Scenario&) = nullptr;
};

// The binding of table key `key`. Throws std::logic_error when it has none (checked for every key
// when the bindings are first built).
const Binding& BindingOf(std::string_view key);

}  // namespace stt::scenario_keys
