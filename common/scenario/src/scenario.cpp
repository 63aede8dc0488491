// Scenario loader: YAML text -> validated Scenario.
//
// Every key, its type, shape, range, default and unit is declared once in the parameter table
// (stt/parameters.hpp); docs/SCENARIO.md is generated from it and states the schema's rules
// (dimension from task.initial.center, no broadcasting, no quoted numbers, ...). This file reads
// YAML against that table: the known keys of each map, the vector lengths, the ranges, the
// cross-key rules and their messages all come from there.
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

#include "stt/parameters.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

using params::FormatNumber;
using params::Parameter;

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
  template <typename E, std::size_t N>
  E Choice(const Field& f, const EnumName<E> (&names)[N]) const;
  // The table's rule between `f` (holding `value`) and another key's `other_value`.
  void CheckRelation(const Field& f, double value, double other_value, int index = -1) const;
  // --- vectors ---
  Field Element(const Field& list, std::size_t i) const;
  void RequireList(const Field& f, const std::string& shape) const;
  Vec Vector(const Field& f) const;
  // --- sections ---
  void ParseTask(const Field& f, Scenario& s);
  void ParsePlant(const Field& f, Scenario& s) const;
  void ParseBounds(const Field& f, Scenario& s) const;
  void ParseTube(const Field& f, Scenario& s) const;
  void ParseController(const Field& f, Scenario& s) const;
  void ParseRtStt(const MapView& top, Scenario& s) const;
  void ParseObstacles(const Field& f, Scenario& s) const;
  ExplicitObstacle ParseExplicitObstacle(const Field& f, double speed_bound) const;
  RandomObstacles ParseRandomObstacles(const Field& f) const;
  void ParseSim(const Field& f, Scenario& s) const;
  void ParseBridge(const MapView& top, Scenario& s) const;
  Ball ParseBall(const Field& f) const;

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

template <typename E, std::size_t N>
E Parser::Choice(const Field& f, const EnumName<E> (&table)[N]) const {
  const std::vector<std::string> names = NamesOf(table);
  if (!f.node.IsScalar()) {
    Fail(f, "expected one of " + JoinNames(names, " | ") + ", got " + Brief(f.node));
  }
  const std::string& text = f.node.Scalar();
  if (const E* value = ValueOf(table, text)) return *value;
  std::string message = "'" + text + "' is not one of " + JoinNames(names, " | ");
  const std::string suggestion = ClosestWithin2(text, names);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  Fail(f, message);
}

// The value an absent optional enum key takes: the table's default, spelled as in `table`.
template <typename E, std::size_t N>
E DefaultChoice(const char* key, const EnumName<E> (&table)[N]) {
  const E* value = ValueOf(table, params::Get(key).default_text);
  if (value == nullptr) throw std::logic_error(std::string("no default value for ") + key);
  return *value;
}

void Parser::CheckRelation(const Field& f, double value, double other_value, int index) const {
  const Parameter& p = params::Get(f.schema);
  if (!params::RelationHolds(p, value, other_value)) {
    Fail(f, f.node.Scalar() +
                " is out of range: " + params::RelationRequirement(p, other_value, index));
  }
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

Ball Parser::ParseBall(const Field& f) const {
  const MapView map(*this, f);
  Ball ball;
  ball.center = Vector(map.Required("center"));
  ball.radius = Number(map.Required("radius"));
  return ball;
}

void Parser::ParseTask(const Field& f, Scenario& s) {
  const MapView task(*this, f);
  const MapView initial(*this, task.Required("initial"));
  const Field center = initial.Required("center");
  RequireList(center, "a list of 2 or 3 numbers");
  const std::size_t size = center.node.size();
  if (size != 2 && size != 3) {
    Fail(center, "has " + std::to_string(size) +
                     " entries, expected 2 or 3 (its length is the dimension n of the scenario): " +
                     Brief(center.node));
  }
  n_ = static_cast<int>(size);
  s.dimension = n_;
  s.initial_set = ParseBall(initial.field());
  s.target_set = ParseBall(task.Required("target"));
}

void Parser::ParsePlant(const Field& f, Scenario& s) const {
  const MapView plant(*this, f);
  PlantConfig& p = s.plant;
  const Field model = plant.Required("model");
  p.model = Choice(model, kPlantModelNames);
  const std::string model_name = ToString(p.model);
  if (p.model == PlantModel::kSpacecraft) {
    if (n_ != 3) {
      Fail(model, "'spacecraft' needs a 3-D scenario, but task.initial.center has " +
                      std::to_string(n_) + " entries");
    }
    if (const auto mass = plant.Optional("mass")) {
      Fail(*mass, Brief(mass->node) + " is not allowed for model spacecraft (it has " +
                      "plant.inertia, not plant.mass)");
    }
    p.inertia = Vector(plant.Required("inertia", "(model spacecraft)"));
    if (const auto body = plant.Optional("body_torque_max")) p.body_torque_max = Vector(*body);
  } else {
    if (const auto inertia = plant.Optional("inertia")) {
      Fail(*inertia, Brief(inertia->node) + " is not allowed for model " + model_name +
                         " (it has plant.mass; plant.inertia is for spacecraft only)");
    }
    if (const auto body = plant.Optional("body_torque_max")) {
      Fail(*body, Brief(body->node) + " is not allowed for model " + model_name +
                      " (plant.body_torque_max is for spacecraft only)");
    }
    p.mass = Number(plant.Required("mass", "(model " + model_name + ")"));
  }
  p.damping = Number(plant.Required("damping"));
  if (const auto disturbance = plant.Optional("disturbance")) {
    const MapView d(*this, *disturbance);
    p.disturbance.bound = Vector(d.Required("bound"));
    p.disturbance.seed = Unsigned(d.Required("seed"));
  }
  p.x0 = Vector(plant.Required("x0"));
  if (const auto v0 = plant.Optional("v0")) {
    p.v0 = Vector(*v0);
  } else {  // the table's default: [0, ..., 0]
    p.v0 = Vec::Zero(n_);
  }
}

void Parser::ParseBounds(const Field& f, Scenario& s) const {
  const MapView bounds(*this, f);
  PlantBounds& b = s.bounds;
  b.tau_max = Vector(bounds.Required("tau_max"));
  b.m_lower = Number(bounds.Required("m_lower"));
  b.m_i = Number(bounds.Required("m_i"));
  b.d_max = Vector(bounds.Required("d_max"));
  b.vm_max = Vector(bounds.Required("vm_max"));
  if (const auto domain_field = bounds.Optional("domain")) {
    const MapView domain(*this, *domain_field);
    b.domain_lower = Vector(domain.Required("min"));
    const Field max = domain.Required("max");
    b.domain_upper = Vector(max);
    for (int i = 0; i < n_; ++i) {
      CheckRelation(Element(max, static_cast<std::size_t>(i)), b.domain_upper(i), b.domain_lower(i),
                    i);
    }
  }
}

void Parser::ParseTube(const Field& f, Scenario& s) const {
  const MapView tube(*this, f);
  TubeParameters& t = s.tube;
  t.start = s.initial_set.center;
  t.target = s.target_set.center;
  t.target_radius = s.target_set.radius;
  t.k1 = Number(tube.Required("k1"));
  t.k2 = Number(tube.Required("k2"));
  t.k3 = Number(tube.Required("k3"));
  t.epsilon = Number(tube.Required("epsilon"));
  t.acting_radius = Number(tube.Required("acting_radius"));
  t.r_max = Number(tube.Required("r_max"));
  const Field r_min = tube.Required("r_min");
  t.r_min = Number(r_min);
  CheckRelation(r_min, t.r_min, t.r_max);
  const Field nu = tube.Required("nu");
  t.nu = Number(nu);
  CheckRelation(nu, t.nu, t.r_min);
}

void Parser::ParseController(const Field& f, Scenario& s) const {
  const MapView controller(*this, f);
  ControllerParameters& c = s.controller;
  c.v_max = Number(controller.Required("v_max"));
  c.mu_v = Number(controller.Required("mu_v"));
  c.p_v = Vector(controller.Required("p_v"));
  const Field q_v = controller.Required("q_v");
  c.q_v = Vector(q_v);
  for (int i = 0; i < n_; ++i) {
    CheckRelation(Element(q_v, static_cast<std::size_t>(i)), c.q_v(i), c.p_v(i), i);
  }
  c.psi_a = Number(controller.Required("psi_a"));
}

void Parser::ParseRtStt(const MapView& top, Scenario& s) const {
  const auto rt = top.Optional("rt_stt");
  if (s.method != Method::kRtStt) {
    if (rt) {
      Fail(*rt, Brief(rt->node) + " is only allowed with method: rt_stt (method is " +
                    ToString(s.method) + ")");
    }
    return;
  }
  const MapView map(*this, top.Required("rt_stt", "(method is rt_stt)"));
  RtSttParameters p;
  p.t_c = Number(map.Required("t_c"));
  p.gain = Number(map.Required("gain"));
  s.rt_stt = p;
}

ExplicitObstacle Parser::ParseExplicitObstacle(const Field& f, double speed_bound) const {
  const MapView map(*this, f);
  ExplicitObstacle o;
  o.center = Vector(map.Required("center"));
  o.radius = Number(map.Required("radius"));
  const Field velocity = map.Required("velocity");
  o.velocity = Vector(velocity);
  const double speed = o.velocity.norm();
  const Parameter& rule = params::Get(velocity.schema);  // the norm <= speed_bound
  if (!params::RelationHolds(rule, speed, speed_bound)) {
    Fail(velocity, Brief(velocity.node) + " has speed " + FormatNumber(speed) +
                       ", out of range: " + params::RelationRequirement(rule, speed_bound));
  }
  return o;
}

RandomObstacles Parser::ParseRandomObstacles(const Field& f) const {
  const MapView map(*this, f);
  RandomObstacles r;
  if (const auto gap = map.Optional("min_gap")) {
    r.min_gap = Number(*gap);
  } else {
    r.min_gap = params::Get("obstacles.random.min_gap").default_value;
  }
  if (const auto horizon = map.Optional("gap_horizon")) {
    r.gap_horizon = Number(*horizon);
  } else {
    r.gap_horizon = params::Get("obstacles.random.gap_horizon").default_value;
  }
  r.count = static_cast<int>(Unsigned(map.Required("count")));
  r.seed = Unsigned(map.Required("seed"));
  const Field radius = map.Required("radius");
  const Vec range = Vector(radius);
  r.radius_min = range(0);
  r.radius_max = range(1);
  CheckRelation(Element(radius, 1), r.radius_max, r.radius_min);
  const MapView region(*this, map.Required("region"));
  r.region_min = Vector(region.Required("min"));
  const Field max = region.Required("max");
  r.region_max = Vector(max);
  for (int i = 0; i < n_; ++i) {
    CheckRelation(Element(max, static_cast<std::size_t>(i)), r.region_max(i), r.region_min(i), i);
  }
  return r;
}

void Parser::ParseObstacles(const Field& f, Scenario& s) const {
  const MapView obstacles(*this, f);
  ObstacleConfig& o = s.obstacles;
  o.speed_bound = Number(obstacles.Required("speed_bound"));
  if (const auto list = obstacles.Optional("list")) {
    RequireList(*list, "a list of obstacles ({center, radius, velocity} maps)");
    for (std::size_t i = 0; i < list->node.size(); ++i) {
      o.list.push_back(ParseExplicitObstacle(Element(*list, i), o.speed_bound));
    }
  }
  if (const auto random = obstacles.Optional("random")) {
    o.random = ParseRandomObstacles(*random);
  }
  if (const auto noise = obstacles.Optional("measurement_noise")) {
    o.measurement_noise = Number(*noise);
  } else {
    o.measurement_noise = params::Get("obstacles.measurement_noise").default_value;
  }
  if (const auto seed = obstacles.Optional("measurement_seed")) {
    o.measurement_seed = Unsigned(*seed);
  } else {
    o.measurement_seed =
        static_cast<std::uint64_t>(params::Get("obstacles.measurement_seed").default_value);
  }
}

void Parser::ParseBridge(const MapView& top, Scenario& s) const {
  const auto bridge = top.Optional("bridge");
  if (!bridge) return;
  if (s.dimension != 2) {
    Fail(*bridge, "a differential-drive robot controls a 2-D point, but the task has dimension " +
                      std::to_string(s.dimension));
  }
  const MapView map(*this, *bridge);
  Scenario::Bridge b;
  DiffDriveParameters& r = b.robot;
  r.offset = Number(map.Required("offset"));
  r.virtual_mass = Number(map.Required("virtual_mass"));
  r.limits.v_max = Number(map.Required("v_max"));
  r.limits.omega_max = Number(map.Required("omega_max"));
  r.limits.a_max = Number(map.Required("a_max"));
  r.limits.alpha_max = Number(map.Required("alpha_max"));
  r.tracking_error_bound = Number(map.Required("tracking_error_bound"));
  auto optional_number = [&](const char* key, const char* full_key) {
    const auto v = map.Optional(key);
    return v ? Number(*v) : params::Get(full_key).default_value;
  };
  r.watchdog_time = optional_number("watchdog_time", "bridge.watchdog_time");
  r.odom_jump = optional_number("odom_jump", "bridge.odom_jump");
  b.command_rate_hz = optional_number("command_rate", "bridge.command_rate");
  s.bridge = b;
}

void Parser::ParseSim(const Field& f, Scenario& s) const {
  const MapView sim(*this, f);
  SimConfig& c = s.sim;
  c.dt = Number(sim.Required("dt"));
  c.duration = Number(sim.Required("duration"));
  const auto clock = sim.Optional("clock");
  c.clock = clock ? Choice(*clock, kClockModeNames) : DefaultChoice("sim.clock", kClockModeNames);
  if (const auto settle = sim.Optional("settle_time")) {
    c.settle_time = Number(*settle);
  } else {
    c.settle_time = params::Get("sim.settle_time").default_value;
  }
}

Scenario Parser::Parse(const YAML::Node& root) {
  const Field root_field{root, "", "", root.Mark()};
  const MapView top(*this, root_field);
  Scenario s;
  s.name = String(top.Required("name"));
  const auto method = top.Optional("method");
  s.method = method ? Choice(*method, kMethodNames) : DefaultChoice("method", kMethodNames);
  // The task comes first: the length of task.initial.center fixes n for every other vector.
  ParseTask(top.Required("task"), s);
  ParsePlant(top.Required("plant"), s);
  ParseBounds(top.Required("bounds"), s);
  ParseTube(top.Required("tube"), s);
  ParseController(top.Required("controller"), s);
  ParseRtStt(top, s);
  ParseObstacles(top.Required("obstacles"), s);
  ParseSim(top.Required("sim"), s);
  ParseBridge(top, s);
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
