// The scenario schema as one table: every key of a scenario file, declared once with its type,
// shape, range, cross-key rule, presence, default, unit and a one-line description. The YAML
// loader (stt_scenario) takes its shape and range checks and their messages from here, the core's
// constructors check the same entries when they are handed hand-built parameters, and
// docs/SCENARIO.md is generated from it (stt-scenario-doc). Plain data and pure functions: no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>
#include "stt/enum_names.hpp"

namespace stt::params {

enum class Type {
  kSection,      // a map of further keys
  kSectionList,  // a list of maps, each with the keys "<key>[].*"
  kNumber,       // a finite double
  kVector,       // a list of finite doubles (see Length)
  kWholeNumber,  // an unsigned integer in [0, whole_max]
  kString,       // a non-empty string
  kEnum,         // one of `choices`
};

// Length of a kVector.
enum class Length {
  kNone,              // not a vector
  kDimension,         // n entries, n = the length of task.initial.center
  kDefinesDimension,  // 2 or 3 entries; its length is n
  kTwo,               // exactly 2
  kThree,             // exactly 3
};
// How a vector's length is written in docs/SCENARIO.md (LengthText).
inline constexpr EnumName<Length> kLengthTexts[] = {
    {Length::kNone, ""}, {Length::kDimension, "n"}, {Length::kDefinesDimension, "2 or 3 (= n)"},
    {Length::kTwo, "2"}, {Length::kThree, "3"},
};

enum class Presence {
  kRequired,
  kOptional,     // absent: `default_value` / `default_text`
  kConditional,  // required or refused depending on another key, see `condition`
};

// One end of a range. Values outside it are refused.
struct Bound {
  enum class Kind { kNone, kInclusive, kExclusive };
  Kind kind = Kind::kNone;
  double value = 0.0;
};

// A rule that ties a key to another key: value COMPARE bound, with
// bound = other (numerator == 0) or numerator / other, relaxed by the relative slack.
enum class Compare { kNone, kLess, kLessEqual, kGreater, kGreaterEqual };
// How a rule's comparison is written in messages (kNone has no text: "?").
inline constexpr EnumName<Compare> kCompareTexts[] = {
    {Compare::kLess, "<"},
    {Compare::kLessEqual, "<="},
    {Compare::kGreater, ">"},
    {Compare::kGreaterEqual, ">="},
};
struct Relation {
  Compare compare = Compare::kNone;
  const char* other = "";       // the other key; "[i]" stands for the entry of the same index
  double numerator = 0.0;       // 0: the bound is the other value itself
  const char* bound_name = "";  // the bound as written in messages ("" = `other`)
  const char* subject = "";     // which part of this key it constrains ("" = the value or every
                                // entry, "[1]" = entry 1, "norm" = the Euclidean norm)
  double relative_slack = 0.0;  // bound * (1 + slack) for < and <=
  const char* why = "";         // appended to the message, e.g. "(0 < q_v < p_v)"
};

struct Parameter {
  const char* key = "";  // dotted path; list entries are "<list>[].<key>"
  Type type = Type::kNumber;
  Length length = Length::kNone;
  const char* length_note = "";  // why that length, for messages ("principal moments of inertia")
  Bound lower;                   // kNumber / kVector (every entry)
  Bound upper;
  std::uint64_t whole_max = 0;  // kWholeNumber: the value is in [0, whole_max]
  Relation relation;
  Presence presence = Presence::kRequired;
  double default_value = 0.0;  // kOptional numbers and whole numbers
  const char* default_text = "";
  const char* condition = "";        // kConditional
  std::vector<const char*> choices;  // kEnum, in the order messages list them
  const char* unit = "";             // "" = dimensionless or not a number
  const char* description = "";
};

// The whole schema in document order: each section entry precedes its keys, and a section's keys
// are in the order the loader lists them in messages ("allowed here: ...").
const std::vector<Parameter>& Table();

// The entry of `key`. Throws std::logic_error when there is none (a programming error: every key
// the code names must be in the table).
const Parameter& Get(std::string_view key);

// The entries directly below `section` ("" = top level, "obstacles.list[]" = one list entry), in
// table order, and their last path components.
std::vector<const Parameter*> Children(std::string_view section);
std::vector<std::string> ChildNames(std::string_view section);

// The part of `key` after its last '.'.
std::string LastComponent(std::string_view key);

// Rules of the schema that are not one key's range, as sentences (for docs/SCENARIO.md).
const std::vector<const char*>& SchemaRules();

// --- range ---

// True when `value` is within [lower, upper] of a kNumber or kVector entry (NaN never is).
bool InRange(const Parameter& p, double value);
// True when a whole number is within [0, whole_max].
bool InWholeRange(const Parameter& p, std::uint64_t value);
// The allowed range without "must be": "> 0", ">= 0", "in (0, 0.1]", "a whole number in [0, 10]",
// "any finite number"; vectors the same per entry.
std::string RangeText(const Parameter& p);
// "must be " + RangeText, with the unit when a bound is not 0 ("must be in (0, 0.1] s").
std::string RangeRequirement(const Parameter& p);
// "<value_text> is out of range: <RangeRequirement>".
std::string OutOfRangeMessage(const Parameter& p, const std::string& value_text);

// --- relation ---

bool HasRelation(const Parameter& p);
// The bound the relation puts on this key, given the other key's value.
double RelationBound(const Parameter& p, double other_value);
// True when value COMPARE RelationBound(other_value) (with the slack).
bool RelationHolds(const Parameter& p, double value, double other_value);
// "must be <= tube.r_max = 0.45", "must be < controller.p_v[1] = 0.05 (0 < q_v < p_v)";
// `index` replaces "[i]" in the other key's name (ignored when negative).
std::string RelationRequirement(const Parameter& p, double other_value, int index = -1);
// The relation as a schema line, e.g. "<= tube.r_max", "[1] >= obstacles.random.radius[0]".
std::string RelationText(const Parameter& p);

// --- shape ---

// "a list of 2 numbers" ... for a vector of `n` entries.
std::string LengthText(const Parameter& p);

// Four significant digits, locale-independent: how bounds computed from other keys are shown.
std::string FormatNumber(double value);

}  // namespace stt::params
