// Scenario loader: YAML text -> validated Scenario.
//
// Every key, its type, shape, range, default and unit is declared once in the parameter table
// (stt/parameters.hpp); docs/SCENARIO.md is generated from it and states the schema's rules
// (dimension from task.initial.center, no broadcasting, no quoted numbers, ...). This file walks
// that table: the known keys of each map, their order, presence and defaults, the vector lengths,
// the ranges, the cross-key rules and their messages all come from there, and each value reaches
// its field of the Scenario through the key's binding (scenario_keys.hpp). No key is named here
// but in the hints for keys people mistake (HintFor).
//
// Every error is a ScenarioError whose key is the full dotted path of the offending entry
// (controller.p_v[1], obstacles.list[2].radius) and whose message holds the value as written,
// the allowed range or shape, and the place in the file. Errors that belong to no key use
// "<file>" (unreadable file), "<yaml>" (syntax error, several documents) and "<root>" (the
// document is empty or not a map).

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "scenario_keys.hpp"
#include "stt/parameters.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

using params::FormatNumber;
using params::Parameter;
using scenario_keys::Applies;
using scenario_keys::Binding;
using scenario_keys::BindingOf;
using scenario_keys::Value;

// Optimal string alignment distance: insertions, deletions, substitutions and adjacent
// transpositions each cost 1, so "mas" -> "mass" and "k21" -> "k12" are both distance 1.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  const std::size_t rows = a.size() + 1;
  const std::size_t cols = b.size() + 1;
  std::vector<std::size_t> d(rows * cols, 0);
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * cols + j]; };
  for (std::size_t i = 0; i < rows; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j < cols; ++j) at(0, j) = j;
  for (std::size_t i = 1; i < rows; ++i) {
    for (std::size_t j = 1; j < cols; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(rows - 1, cols - 1);
}

// The closest candidate within edit distance 2, or "" when there is none (ties: first listed).
std::string ClosestWithin2(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = EditDistance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string JoinNames(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += separator;
    out += names[i];
  }
  return out;
}

std::string Lowercase(std::string text) {
  for (char& ch : text) {
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  }
  return text;
}

// YAML 1.2 core-schema spellings of NaN and infinity, plus the C spellings, so that
// "inf" is reported as non-finite rather than as "not a number".
bool IsNonFiniteSpelling(const std::string& text) {
  std::string t = Lowercase(text);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == ".inf" || t == ".nan" || t == "inf" || t == "nan" || t == "infinity";
}

// Compact one-line rendering of a node for messages, e.g. "[0.03, 0.0]" or "{a: 1}".
std::string Brief(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "an empty value";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  std::string text = out.c_str();
  constexpr std::size_t kMaxLength = 60;
  if (text.size() > kMaxLength) text = text.substr(0, kMaxLength - 3) + "...";
  return (node.IsSequence() ? "the list " : "the map ") + text;
}

// A YAML node with the dotted path that names it in errors, its key in the parameter table and
// where it sits in the file.
struct Field {
  YAML::Node node;
  std::string path;    // "" for the document root
  std::string schema;  // table key: "obstacles.list[].radius" for obstacles.list[2].radius; a
                       // vector's entries share the vector's key
  YAML::Mark mark;
};

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Extra words for unknown keys that people are likely to try.
const char* HintFor(const std::string& path) {
  static const std::map<std::string, const char*> kHints = {
      {"tube.start", "the tube starts at task.initial.center"},
      {"tube.target", "the tube's target is task.target.center"},
      {"tube.target_radius", "the target radius is task.target.radius"},
      {"controller.tau_max", "the input bound is bounds.tau_max"},
      {"plant.tau_max", "the input bound is bounds.tau_max"},
  };
  const auto it = kHints.find(path);
  return it == kHints.end() ? nullptr : it->second;
}

class Parser;

// The entries of one YAML map, checked on construction for shape, duplicate and unknown keys; the
// known keys are the table's children of the map's schema key, in table order.
class MapView {
 public:
  MapView(const Parser& parser, Field field);
  const Field& field() const { return field_; }
  bool Has(const std::string& key) const { return children_.count(key) != 0; }
  std::optional<Field> Optional(const std::string& key) const;
  // `why` is appended to the "missing required key" message, e.g. "(model quadrotor)".
  Field Required(const std::string& key, const std::string& why = "") const;

 private:
  const Parser& parser_;
  Field field_;
  std::vector<std::string> known_;
  std::map<std::string, Field> children_;
};

class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  Scenario Parse(const YAML::Node& root);

  [[noreturn]] void Fail(const Field& field, const std::string& message) const {
    throw ScenarioError(field.path.empty() ? "<root>" : field.path, message + Where(field.mark));
  }

  std::string Where(const YAML::Mark& mark) const {
    if (mark.is_null()) return " (in " + source_ + ")";
    return " (" + source_ + ":" + std::to_string(mark.line + 1) + ":" +
           std::to_string(mark.column + 1) + ")";
  }

 private:
  // --- scalars (shape and range from the field's table entry) ---
  double Number(const Field& f) const;
  std::uint64_t Unsigned(const Field& f) const;
  std::string String(const Field& f) const;
  // One of the entry's choices, as spelled.
  std::string Choice(const Field& f) const;
  // --- vectors ---
  Field Element(const Field& list, std::size_t i) const;
  void RequireList(const Field& f, const std::string& shape) const;
  Vec Vector(const Field& f) const;
  // --- the table walk ---
  // Every key of the map `f` (table key f.schema) in table order: read when given, its default
  // when optional and absent, an error when required and absent or refused and given. `index`:
  // the entry of the list the map is in (0 elsewhere).
  void ParseSection(const Field& f, Scenario& s, std::size_t index);
  void ParseGiven(const Parameter& p, const Binding& b, const Field& f, Scenario& s,
                  std::size_t index);
  // The absent optional key's default.
  void SetDefault(const Parameter& p, const Binding& b, Scenario& s, std::size_t index) const;
  // The table's rule between the value just read and an earlier key's.
  void CheckRelation(const Parameter& p, const Field& f, const Scenario& s,
                     std::size_t index) const;

  std::string source_;
  int n_ = 0;
};

MapView::MapView(const Parser& parser, Field field)
    : parser_(parser), field_(std::move(field)), known_(params::ChildNames(field_.schema)) {
  const YAML::Node& node = field_.node;
  if (!node.IsMap()) {
    parser_.Fail(field_,
                 "expected a map with keys " + JoinNames(known_, ", ") + ", got " + Brief(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    // By value: the iterator's pair is a temporary, so references into it would dangle.
    const YAML::Node key_node = it->first;
    const YAML::Node value_node = it->second;
    if (!key_node.IsScalar()) {
      parser_.Fail(Field{key_node, field_.path, field_.schema, key_node.Mark()},
                   "keys must be plain names, got " + Brief(key_node));
    }
    const std::string key = key_node.Scalar();
    // An empty value has no useful mark of its own: point at its key instead.
    const YAML::Mark mark = value_node.IsNull() ? key_node.Mark() : value_node.Mark();
    Field child{value_node, ChildPath(field_.path, key), ChildPath(field_.schema, key), mark};
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
      std::string message = "unknown key '" + key + "'";
      const std::string suggestion = ClosestWithin2(key, known_);
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      if (const char* hint = HintFor(child.path)) message += std::string("; ") + hint;
      message += "; allowed here: " + JoinNames(known_, ", ");
      child.mark = key_node.Mark();
      parser_.Fail(child, message);
    }
    if (children_.count(key) != 0) {
      child.mark = key_node.Mark();
      parser_.Fail(child, "duplicate key '" + key + "' (first given on line " +
                              std::to_string(children_.at(key).mark.line + 1) + ")");
    }
    children_.emplace(key, std::move(child));
  }
}

std::optional<Field> MapView::Optional(const std::string& key) const {
  const auto it = children_.find(key);
  if (it == children_.end()) return std::nullopt;
  return it->second;
}

Field MapView::Required(const std::string& key, const std::string& why) const {
  const auto it = children_.find(key);
  if (it == children_.end()) {
    Field missing{YAML::Node(), ChildPath(field_.path, key), ChildPath(field_.schema, key),
                  field_.mark};
    std::string message = "missing required key '" + key + "'";
    if (!why.empty()) message += " " + why;
    parser_.Fail(missing, message);
  }
  return it->second;
}

double Parser::Number(const Field& f) const {
  const Parameter& p = params::Get(f.schema);
  if (!f.node.IsScalar()) Fail(f, "expected a number, got " + Brief(f.node));
  const std::string& text = f.node.Scalar();
  if (f.node.Tag() == "!") Fail(f, "expected a number, got the quoted string '" + text + "'");
  if (IsNonFiniteSpelling(text)) {
    Fail(f, text + " is not a finite number (NaN and infinity are not allowed)");
  }
  // std::from_chars: locale-independent and exact; it refuses a leading '+', which YAML allows.
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin != end && (*begin == '+' || *begin == '-') && begin != text.data()) {
    Fail(f, "expected a number, got '" + text + "'");  // "+-1", "++1"
  }
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range) {
    Fail(f, text + " is not a finite number: it is out of the range of a double");
  }
  if (result.ec != std::errc() || result.ptr != end || text.empty()) {
    Fail(f, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) Fail(f, text + " is not a finite number");
  if (!params::InRange(p, value)) Fail(f, params::OutOfRangeMessage(p, text));
  return value;
}

std::uint64_t Parser::Unsigned(const Field& f) const {
  const Parameter& p = params::Get(f.schema);
  const std::string range = params::RangeRequirement(p);
  if (!f.node.IsScalar()) Fail(f, "expected a whole number, got " + Brief(f.node));
  const std::string& text = f.node.Scalar();
  if (f.node.Tag() == "!") {
    Fail(f, "expected a whole number, got the quoted string '" + text + "'");
  }
  if (IsNonFiniteSpelling(text)) Fail(f, text + " is not a finite number; " + range);
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const bool negative = begin != end && *begin == '-';
  if (negative) ++begin;
  const bool all_digits =
      begin != end && std::all_of(begin, end, [](char ch) { return ch >= '0' && ch <= '9'; });
  if (!all_digits) Fail(f, "expected a whole number, got '" + text + "'; " + range);
  std::uint64_t value = 0;
  const auto result = std::from_chars(begin, end, value);
  const bool zero = result.ec == std::errc() && value == 0;
  if (result.ec == std::errc::result_out_of_range || (negative && !zero) ||
      !params::InWholeRange(p, value)) {
    Fail(f, text + " is out of range: " + range);
  }
  return value;
}

std::string Parser::String(const Field& f) const {
  if (!f.node.IsScalar()) Fail(f, "expected a string, got " + Brief(f.node));
  if (f.node.Scalar().empty()) Fail(f, "must not be empty");
  return f.node.Scalar();
}

std::string Parser::Choice(const Field& f) const {
  const Parameter& p = params::Get(f.schema);
  const std::vector<std::string> names(p.choices.begin(), p.choices.end());
  if (!f.node.IsScalar()) {
    Fail(f, "expected one of " + JoinNames(names, " | ") + ", got " + Brief(f.node));
  }
  const std::string& text = f.node.Scalar();
  if (std::find(names.begin(), names.end(), text) != names.end()) return text;
  std::string message = "'" + text + "' is not one of " + JoinNames(names, " | ");
  const std::string suggestion = ClosestWithin2(text, names);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  Fail(f, message);
}

Field Parser::Element(const Field& list, std::size_t i) const {
  const YAML::Node element = list.node[i];
  // An entry of a list of maps has the keys "<list>[].*"; an entry of a vector is checked
  // against the vector's own table entry.
  const bool of_maps = params::Get(list.schema).type == params::Type::kSectionList;
  return Field{element, list.path + "[" + std::to_string(i) + "]",
               of_maps ? list.schema + "[]" : list.schema,
               element.IsNull() ? list.mark : element.Mark()};
}

void Parser::RequireList(const Field& f, const std::string& shape) const {
  if (f.node.IsSequence()) return;
  if (f.node.IsScalar()) {
    Fail(f, "expected " + shape + ", got the scalar '" + f.node.Scalar() +
                "' (a vector must be written as a list, e.g. [1.0, 2.0])");
  }
  Fail(f, "expected " + shape + ", got " + Brief(f.node));
}

Vec Parser::Vector(const Field& f) const {
  const Parameter& p = params::Get(f.schema);
  int n = n_;
  std::string why = "the dimension of task.initial.center";
  if (p.length == params::Length::kTwo || p.length == params::Length::kThree) {
    n = p.length == params::Length::kTwo ? 2 : 3;
    why = p.length_note;
  }
  RequireList(f, "a list of " + std::to_string(n) + " numbers");
  const std::size_t size = f.node.size();
  if (size != static_cast<std::size_t>(n)) {
    Fail(f, "has " + std::to_string(size) + " entries, expected " + std::to_string(n) + " (" + why +
                "): " + Brief(f.node));
  }
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = Number(Element(f, static_cast<std::size_t>(i)));
  return v;
}

// The index in a relation's other key: "[i]" the same entry (-1), "[k]" entry k, none -2.
int OtherIndex(const char* other) {
  const std::string name = other;
  const auto open = name.find('[');
  if (open == std::string::npos) return -2;
  const std::string inside = name.substr(open + 1, name.size() - open - 2);
  return inside == "i" ? -1 : std::stoi(inside);
}

std::string OtherKey(const char* other) {
  const std::string name = other;
  return name.substr(0, name.find('['));
}

void Parser::CheckRelation(const Parameter& p, const Field& f, const Scenario& s,
                           std::size_t index) const {
  if (!params::HasRelation(p)) return;
  const Value mine = BindingOf(p.key).get(s, index);
  const Value other = BindingOf(OtherKey(p.relation.other)).get(s, index);
  const int other_index = OtherIndex(p.relation.other);
  const std::string subject = p.relation.subject;
  if (subject == "norm") {  // a vector's norm against a number
    const double norm = std::get<Vec>(mine).norm();
    const double bound = std::get<double>(other);
    if (!params::RelationHolds(p, norm, bound)) {
      Fail(f, Brief(f.node) + " has speed " + FormatNumber(norm) +
                  ", out of range: " + params::RelationRequirement(p, bound));
    }
  } else if (!subject.empty()) {  // "[k]": entry k against an entry of the other key
    const auto k = static_cast<std::size_t>(std::stoi(subject.substr(1)));
    const double value = std::get<Vec>(mine)(static_cast<Eigen::Index>(k));
    const double bound = std::get<Vec>(other)(other_index);
    if (!params::RelationHolds(p, value, bound)) {
      const Field entry = Element(f, k);
      Fail(entry,
           entry.node.Scalar() + " is out of range: " + params::RelationRequirement(p, bound));
    }
  } else if (other_index == -1) {  // every entry against the same entry of the other key
    const Vec& values = std::get<Vec>(mine);
    const Vec& bounds = std::get<Vec>(other);
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      if (!params::RelationHolds(p, values(i), bounds(i))) {
        const Field entry = Element(f, static_cast<std::size_t>(i));
        Fail(entry, entry.node.Scalar() + " is out of range: " +
                        params::RelationRequirement(p, bounds(i), static_cast<int>(i)));
      }
    }
  } else {  // a number against a number
    const double value = std::get<double>(mine);
    const double bound = std::get<double>(other);
    if (!params::RelationHolds(p, value, bound)) {
      Fail(f, f.node.Scalar() + " is out of range: " + params::RelationRequirement(p, bound));
    }
  }
}

void Parser::SetDefault(const Parameter& p, const Binding& b, Scenario& s,
                        std::size_t index) const {
  switch (p.type) {
    case params::Type::kNumber:
      b.set(s, index, p.default_value);
      break;
    case params::Type::kWholeNumber:
      b.set(s, index, static_cast<std::uint64_t>(p.default_value));
      break;
    case params::Type::kEnum:
      b.set(s, index, std::string(p.default_text));
      break;
    case params::Type::kVector:
      // A default written as a list ("[0, ..., 0]") is n copies of default_value; any other
      // ("none ...") leaves the vector empty: the scenario does not state it.
      if (*p.default_text == '[') b.set(s, index, Vec(Vec::Constant(n_, p.default_value)));
      break;
    case params::Type::kSection:
    case params::Type::kSectionList:
    case params::Type::kString:
      break;  // absent sections stay absent
  }
}

void Parser::ParseGiven(const Parameter& p, const Binding& b, const Field& f, Scenario& s,
                        std::size_t index) {
  switch (p.type) {
    case params::Type::kSection:
      if (b.create != nullptr) b.create(s);
      ParseSection(f, s, index);
      return;
    case params::Type::kSectionList: {
      const std::string key = p.key;
      const std::string list_of = params::LastComponent(key.substr(0, key.rfind('.')));
      RequireList(f, "a list of " + list_of + " ({" +
                         JoinNames(params::ChildNames(std::string(p.key) + "[]"), ", ") +
                         "} maps)");
      b.resize(s, f.node.size());
      for (std::size_t i = 0; i < f.node.size(); ++i) ParseSection(Element(f, i), s, i);
      return;
    }
    case params::Type::kNumber:
      b.set(s, index, Number(f));
      break;
    case params::Type::kVector:
      if (p.length == params::Length::kDefinesDimension) {
        RequireList(f, "a list of 2 or 3 numbers");
        const std::size_t size = f.node.size();
        if (size != 2 && size != 3) {
          Fail(f, "has " + std::to_string(size) +
                      " entries, expected 2 or 3 (its length is the dimension n of the "
                      "scenario): " +
                      Brief(f.node));
        }
        n_ = static_cast<int>(size);
        s.dimension = n_;
      }
      b.set(s, index, Vector(f));
      break;
    case params::Type::kWholeNumber:
      b.set(s, index, Unsigned(f));
      break;
    case params::Type::kString:
      b.set(s, index, String(f));
      break;
    case params::Type::kEnum:
      b.set(s, index, Choice(f));
      break;
  }
  CheckRelation(p, f, s, index);
  if (b.check != nullptr) {
    const std::string broken = b.check(s);
    if (!broken.empty()) Fail(f, broken);
  }
}

void Parser::ParseSection(const Field& f, Scenario& s, std::size_t index) {
  const MapView map(*this, f);
  std::vector<const Parameter*> order = params::Children(f.schema);
  if (f.schema.empty()) {
    // The top level: its plain keys, then the section that holds the key defining the dimension
    // n (task: every other vector has n entries), then the other sections.
    const auto defines_n = [](const Parameter* q) {
      const std::string prefix = std::string(q->key) + ".";
      for (const Parameter& e : params::Table()) {
        if (e.length == params::Length::kDefinesDimension &&
            std::string(e.key).rfind(prefix, 0) == 0) {
          return true;
        }
      }
      return false;
    };
    const auto rank = [&](const Parameter* q) {
      if (q->type != params::Type::kSection && q->type != params::Type::kSectionList) return 0;
      return defines_n(q) ? 1 : 2;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](const Parameter* a, const Parameter* b) { return rank(a) < rank(b); });
  }
  for (const Parameter* p : order) {
    const std::string name = params::LastComponent(p->key);
    const Binding& b = BindingOf(p->key);
    const std::optional<Field> given = map.Optional(name);
    const Applies applies = b.applies != nullptr ? b.applies(s) : Applies{};
    if (applies.kind == Applies::Kind::kRefused) {
      if (given) Fail(*given, applies.after_value ? Brief(given->node) + applies.why : applies.why);
      continue;
    }
    if (given) {
      ParseGiven(*p, b, *given, s, index);
    } else if (p->presence == params::Presence::kRequired ||
               applies.kind == Applies::Kind::kRequired) {
      map.Required(name, applies.why);  // throws: missing
    } else {
      SetDefault(*p, b, s, index);
    }
  }
}

Scenario Parser::Parse(const YAML::Node& root) {
  Scenario s;
  ParseSection(Field{root, "", "", root.Mark()}, s, 0);
  // Derived fields (no keys of their own): the tube runs from S's centre to T.
  s.tube.start = s.initial_set.center;
  s.tube.target = s.target_set.center;
  s.tube.target_radius = s.target_set.radius;
  return s;
}

// Where each document of a YAML text starts; every other event is ignored.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

std::string MarkText(const YAML::Mark& mark, const std::string& source_name) {
  if (mark.is_null()) return source_name;
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1) +
         " of " + source_name;
}

// The scenario's one YAML document (a Null node for an empty text). Not YAML::LoadAll: yaml-cpp
// 0.7 (Debian 12) loops there without end, allocating until the process is killed, on a text its
// parser cannot continue (a ',' outside [ ] or { }, found by fuzz_scenario; yaml-cpp issue #1040,
// fixed upstream in 2024): each call returns another empty document without consuming the token.
// So the documents are counted here, at most two, and a second one that starts where the first
// did is that error, not a document.
YAML::Node LoadOneDocument(const std::string& yaml_text, const std::string& source_name) {
  try {
    std::istringstream in(yaml_text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() == 2) {
      const YAML::Mark& first = starts.marks[0];
      const YAML::Mark& second = starts.marks[1];
      if (first.pos == second.pos) {
        const std::size_t at = static_cast<std::size_t>(std::max(first.pos, 0));
        const std::string found = at < yaml_text.size() ? yaml_text.substr(at, 1) : "end of text";
        throw ScenarioError("<yaml>", "YAML syntax error at " + MarkText(first, source_name) +
                                          ": the parser cannot continue at '" + found +
                                          "' (a ',' outside [ ] or { }?)");
      }
      throw ScenarioError("<yaml>", "at least 2 YAML documents in " + source_name +
                                        " (the second at " + MarkText(second, source_name) +
                                        "), expected 1");
    }
    if (starts.marks.empty()) return YAML::Node(YAML::NodeType::Null);
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("<yaml>",
                        "YAML syntax error at " + MarkText(e.mark, source_name) + ": " + e.msg);
  }
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name) {
  // An empty file has no document at all; the root check reports it as an empty value.
  const YAML::Node root = LoadOneDocument(yaml_text, source_name);
  Parser parser(source_name);
  return parser.Parse(root);
}

Scenario LoadScenario(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError("<file>", "cannot read '" + path + "': it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError("<file>", "cannot read '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ScenarioError("<file>", "cannot read '" + path + "': read failed");
  }
  Scenario s = ParseScenario(text.str(), path);
  s.source_path = path;
  return s;
}

DesignInputs DesignFromScenario(const Scenario& scenario) {
  DesignInputs d;
  d.tube = scenario.tube;
  d.controller = scenario.controller;
  d.bounds = scenario.bounds;
  d.speed_bound = scenario.obstacles.speed_bound;
  d.initial_set = scenario.initial_set;
  d.target_set = scenario.target_set;
  d.initial_state.t = 0.0;
  d.initial_state.x = scenario.plant.x0;
  d.initial_state.v = scenario.plant.v0;
  // The report's start-clearance check needs the true unsafe sets at t = 0.
  d.initial_obstacles = InitialObstacles(scenario);
  d.sample_period = scenario.sim.dt;  // every runner holds the command for one step of sim.dt
  d.horizon = scenario.sim.duration;  // the enclosure sweeps moving unsafe sets over the run
  if (scenario.plant.model == PlantModel::kSpacecraft) {
    d.body_torque_max = scenario.plant.body_torque_max;
    d.spacecraft = SpacecraftModel{scenario.plant.damping};
  }
  return d;
}

const char* ToString(Method m) { return NameOf(kMethodNames, m); }

const char* ToString(ClockMode m) { return NameOf(kClockModeNames, m); }

FeasibilityReport CheckScenarioFeasibility(const Scenario& scenario, TimeModel time_model) {
  return CheckFeasibility(DesignFromScenario(scenario), AccelerationBound::kSound, time_model);
}

}  // namespace stt
