// The parameter table (stt/parameters.hpp) is the loader's schema: every entry's shape, range,
// cross-key rule, presence and default is what the loader enforces, and the core's constructors
// refuse the same boundary values under the same key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario_test_data.hpp"
#include "stt/controller.hpp"
#include "stt/obstacle_tracker.hpp"
#include "stt/parameters.hpp"
#include "stt/rt_stt.hpp"
#include "stt/scenario.hpp"
#include "stt/tube.hpp"

namespace stt {
namespace {

using params::Parameter;
using params::Type;

// Exact decimal text of a double (17 significant digits parse back to the same value).
std::string Text(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << value;
  return out.str();
}

// The valid base scenario that holds `key`: the 3-D RT-STT spacecraft for its own keys, the 2-D
// one with a differential-drive bridge for the bridge's.
const std::string& BaseFor(const std::string& key) {
  static const std::string with_bridge =
      test::kValid2d +
      "bridge: {offset: 0.1, virtual_mass: 4.0, v_max: 0.5, omega_max: 4.0, a_max: 1.0, "
      "alpha_max: 8.0, watchdog_time: 0.1, tracking_error_bound: 0.05, odom_jump: 0.05, "
      "command_rate: 100.0}\n";
  if (key.rfind("bridge", 0) == 0) return with_bridge;
  const bool spacecraft =
      key.rfind("rt_stt", 0) == 0 || key == "plant.inertia" || key == "plant.body_torque_max";
  return spacecraft ? test::kValid3dRtStt : test::kValid2d;
}

// The path components of a table key, a list entry ("[]") taken as entry 0.
std::vector<std::string> Components(const std::string& key) {
  std::vector<std::string> out;
  std::stringstream in(key);
  for (std::string part; std::getline(in, part, '.');) {
    if (part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0) {
      out.push_back(part.substr(0, part.size() - 2));
      out.push_back("#0");
    } else {
      out.push_back(part);
    }
  }
  return out;
}

// The node at `parts` below `node` (copies of YAML::Node share the document; assignment would not).
YAML::Node Child(YAML::Node node, const std::string& part) {
  if (part.rfind("#", 0) == 0) return node[std::stoul(part.substr(1))];
  return node[part];
}
YAML::Node At(YAML::Node node, const std::vector<std::string>& parts, std::size_t i = 0) {
  if (i == parts.size()) return node;
  return At(Child(node, parts[i]), parts, i + 1);
}

// The path of the key's node in the base file ("obstacles.list[0].radius").
std::string PathOf(const std::string& key) {
  std::string out = key;
  for (auto at = out.find("[]"); at != std::string::npos; at = out.find("[]")) {
    out.replace(at, 2, "[0]");
  }
  return out;
}

// Sets entry `index` (or the scalar when index < 0) of the key's value and returns the new text.
std::string WithValue(const std::string& base, const std::string& key, int index,
                      const std::string& value) {
  YAML::Node root = YAML::Load(base);
  YAML::Node node = At(root, Components(key));
  if (index < 0) {
    node = value;
  } else {
    YAML::Node entry = node[static_cast<std::size_t>(index)];
    entry = value;
  }
  return YAML::Dump(root);
}

// The value of a (possibly indexed, "[i]" = `index`) key of the base file.
double ValueIn(const std::string& base, std::string name, int index) {
  const auto i = name.find("[i]");
  if (i != std::string::npos) name.replace(i, 3, "[" + std::to_string(index) + "]");
  int entry = -1;
  const auto bracket = name.find('[');
  if (bracket != std::string::npos) {
    entry = std::stoi(name.substr(bracket + 1));
    name.resize(bracket);
  }
  YAML::Node node = At(YAML::Load(base), Components(name));
  if (entry >= 0) node = node[static_cast<std::size_t>(entry)];
  return node.as<double>();
}

// A value just outside the key's range; false when the key has no such bound.
bool BelowLowerBound(const Parameter& p, double& value) {
  if (p.lower.kind == params::Bound::Kind::kNone) return false;
  value = p.lower.kind == params::Bound::Kind::kExclusive
              ? p.lower.value
              : p.lower.value - std::max(1e-3, 1e-3 * std::fabs(p.lower.value));
  return true;
}
bool AboveUpperBound(const Parameter& p, double& value) {
  if (p.upper.kind == params::Bound::Kind::kNone) return false;
  value = p.upper.kind == params::Bound::Kind::kExclusive
              ? p.upper.value
              : p.upper.value + std::max(1e-3, 1e-3 * std::fabs(p.upper.value));
  return true;
}

// A value that breaks the relation for the bound `bound`.
double BreakingValue(const Parameter& p, double bound) {
  switch (p.relation.compare) {
    case params::Compare::kLess:
    case params::Compare::kGreater:
      return bound;
    case params::Compare::kLessEqual:
      return 2.0 * bound + 1.0;
    case params::Compare::kGreaterEqual:
      return 0.5 * bound;
    case params::Compare::kNone:
      break;
  }
  return bound;
}

// Loads `text` and returns the ScenarioError (key, what), failing the test when it loads.
bool LoadFails(const std::string& text, std::string& key, std::string& what) {
  try {
    ParseScenario(text, "mutated");
  } catch (const ScenarioError& e) {
    key = e.key();
    what = e.what();
    return true;
  }
  return false;
}

bool IsScalarOrVector(const Parameter& p) {
  return p.type == Type::kNumber || p.type == Type::kVector;
}

TEST(TheParameterTable, IsRefusedAtItsBoundsByTheLoaderForEveryKeyWithARange) {
  int checked = 0;
  for (const Parameter& p : params::Table()) {
    if (!IsScalarOrVector(p)) continue;
    for (const bool lower : {true, false}) {
      double value = 0.0;
      if (!(lower ? BelowLowerBound(p, value) : AboveUpperBound(p, value))) continue;
      const int index = p.type == Type::kVector ? 0 : -1;
      const std::string text = WithValue(BaseFor(p.key), p.key, index, Text(value));
      std::string key, what;
      ASSERT_TRUE(LoadFails(text, key, what)) << p.key << " = " << value << " loaded";
      const std::string expected_key = PathOf(p.key) + (index >= 0 ? "[0]" : "");
      EXPECT_EQ(key, expected_key) << what;
      EXPECT_NE(what.find(params::OutOfRangeMessage(p, Text(value))), std::string::npos)
          << p.key << ": " << what;
      ++checked;
    }
  }
  EXPECT_GE(checked, 30);
}

TEST(TheParameterTable, IsRefusedBeyondItsLargestWholeNumberByTheLoader) {
  int checked = 0;
  for (const Parameter& p : params::Table()) {
    if (p.type != Type::kWholeNumber) continue;
    // whole_max + 1 in decimal, also for 2^64 - 1.
    std::string beyond = std::to_string(p.whole_max);
    for (auto it = beyond.rbegin();; ++it) {
      if (it == beyond.rend()) {
        beyond.insert(beyond.begin(), '1');
        break;
      }
      if (*it != '9') {
        ++*it;
        break;
      }
      *it = '0';
    }
    std::string key, what;
    ASSERT_TRUE(LoadFails(WithValue(BaseFor(p.key), p.key, -1, beyond), key, what)) << p.key;
    EXPECT_EQ(key, PathOf(p.key)) << what;
    EXPECT_NE(what.find(beyond + " is out of range: " + params::RangeRequirement(p)),
              std::string::npos)
        << what;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(TheParameterTable, HasEveryCrossKeyRuleEnforcedByTheLoader) {
  int checked = 0;
  for (const Parameter& p : params::Table()) {
    if (!params::HasRelation(p)) continue;
    const std::string& base = BaseFor(p.key);
    const double other = ValueIn(base, p.relation.other, 0);
    const double bound = params::RelationBound(p, other);
    const double value = BreakingValue(p, bound);
    const std::string subject = p.relation.subject;
    std::string text;
    std::string expected_key = PathOf(p.key);
    std::string expected;
    if (subject == "norm") {  // a vector of that norm along the first axis
      YAML::Node root = YAML::Load(base);
      YAML::Node node = At(root, Components(p.key));
      YAML::Node first = node[0];
      first = Text(value);
      for (std::size_t i = 1; i < node.size(); ++i) {
        YAML::Node entry = node[i];
        entry = "0";
      }
      text = YAML::Dump(root);
      expected = "out of range: " + params::RelationRequirement(p, other);
    } else {
      const int index = subject == "[1]" ? 1 : (p.type == Type::kVector ? 0 : -1);
      text = WithValue(base, p.key, index, Text(value));
      if (index >= 0) expected_key += "[" + std::to_string(index) + "]";
      expected = Text(value) + " is out of range: " +
                 params::RelationRequirement(p, other, subject.empty() ? index : -1);
    }
    std::string key, what;
    ASSERT_TRUE(LoadFails(text, key, what)) << p.key << " broke its rule and loaded";
    EXPECT_EQ(key, expected_key) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << "'" << expected << "' not in " << what;
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST(TheParameterTable, ListsTheRequiredKeysTheLoaderAsksFor) {
  int checked = 0;
  for (const Parameter& p : params::Table()) {
    if (p.presence != params::Presence::kRequired) continue;
    const std::vector<std::string> parts = Components(p.key);
    YAML::Node root = YAML::Load(BaseFor(p.key));
    std::vector<std::string> parent_parts(parts.begin(), parts.end() - 1);
    YAML::Node parent = At(root, parent_parts);
    if (!parent[parts.back()]) continue;  // inside an optional section the base file lacks
    parent.remove(parts.back());
    std::string key, what;
    ASSERT_TRUE(LoadFails(YAML::Dump(root), key, what)) << p.key << " removed, still loads";
    EXPECT_EQ(key, PathOf(p.key)) << what;
    EXPECT_NE(what.find("missing required key '" + params::LastComponent(p.key) + "'"),
              std::string::npos)
        << what;
    ++checked;
  }
  EXPECT_GE(checked, 45);
}

TEST(TheParameterTable, GivesTheDefaultOfEveryOptionalNumber) {
  const Scenario s = ParseScenario(test::kMinimal2d, "minimal");
  EXPECT_EQ(s.sim.settle_time, params::Get("sim.settle_time").default_value);
  EXPECT_EQ(s.obstacles.measurement_noise,
            params::Get("obstacles.measurement_noise").default_value);
  EXPECT_EQ(static_cast<double>(s.obstacles.measurement_seed),
            params::Get("obstacles.measurement_seed").default_value);
  EXPECT_STREQ(ToString(s.sim.clock), params::Get("sim.clock").default_text);
  EXPECT_STREQ(ToString(s.method), params::Get("method").default_text);
  // The structs' own defaults agree, so a hand-built scenario means the same.
  EXPECT_EQ(SimConfig{}.settle_time, params::Get("sim.settle_time").default_value);
  EXPECT_EQ(static_cast<double>(ObstacleConfig{}.measurement_seed),
            params::Get("obstacles.measurement_seed").default_value);
  EXPECT_EQ(RandomObstacles{}.min_gap, params::Get("obstacles.random.min_gap").default_value);

  const Scenario with_random = ParseScenario(test::kValid2d, "valid");  // without min_gap
  ASSERT_TRUE(with_random.obstacles.random.has_value());
  EXPECT_EQ(with_random.obstacles.random->min_gap,
            params::Get("obstacles.random.min_gap").default_value);
}

TEST(TheParameterTable, IsWhereEachMapTakesItsKnownKeysFrom) {
  for (const Parameter& p : params::Table()) {
    if (p.type != Type::kSection && p.type != Type::kSectionList) continue;
    const std::string section = p.type == Type::kSectionList ? std::string(p.key) + "[]" : p.key;
    YAML::Node root = YAML::Load(BaseFor(p.key));
    YAML::Node node = At(root, Components(section));
    if (!node.IsMap()) continue;  // an optional section the base file lacks
    YAML::Node bogus = node["bogus_key"];
    bogus = "1";
    std::string key, what;
    ASSERT_TRUE(LoadFails(YAML::Dump(root), key, what)) << section;
    std::string allowed;
    for (const std::string& name : params::ChildNames(section)) {
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
    EXPECT_EQ(key, PathOf(section + ".bogus_key")) << what;
    EXPECT_NE(what.find("allowed here: " + allowed), std::string::npos) << what;
  }
}

TEST(EachEnumNameTable, SpellsTheChoicesOfItsParameterTableEntry) {
  auto choices = [](const char* key) {
    std::vector<std::string> out;
    for (const char* c : params::Get(key).choices) out.emplace_back(c);
    return out;
  };
  EXPECT_EQ(NamesOf(kMethodNames), choices("method"));
  EXPECT_EQ(NamesOf(kPlantModelNames), choices("plant.model"));
  EXPECT_EQ(NamesOf(kClockModeNames), choices("sim.clock"));
  for (const char* key : {"method", "plant.model", "sim.clock"}) {
    std::string key_out, what;
    ASSERT_TRUE(LoadFails(WithValue(BaseFor(key), key, -1, "bogus"), key_out, what)) << key;
    std::string names;
    for (const std::string& c : choices(key)) names += (names.empty() ? "" : " | ") + c;
    EXPECT_NE(what.find("'bogus' is not one of " + names), std::string::npos) << what;
  }
}

// --- the loader and the core refuse the same boundary values under the same key ---

struct CoreCase {
  const char* key;  // table key; vectors are set at entry 0
  std::function<void(Scenario&, double)> set;
  std::function<void(const Scenario&)> construct;  // the core object that checks the key
};

void Tube(const Scenario& s) { TubeGenerator tube(s.tube); }
void Controller(const Scenario& s) {
  InputConstrainedController controller(s.controller, s.bounds.tau_max);
}
void RtStt(const Scenario& s) {
  RtSttTubeGenerator tube(s.tube, *s.rt_stt);
  RtSttController controller(s.controller, s.bounds.tau_max, *s.rt_stt);
}
void Tracker(const Scenario& s) {
  TrackerParameters p;
  p.position_noise = s.obstacles.measurement_noise;
  p.speed_bound = s.obstacles.speed_bound;
  p.acting_radius = s.tube.acting_radius;
  ObstacleTracker tracker(s.dimension, p);
}

const CoreCase kCoreCases[] = {
    {"task.target.radius", [](Scenario& s, double v) { s.tube.target_radius = v; }, Tube},
    {"tube.k1", [](Scenario& s, double v) { s.tube.k1 = v; }, Tube},
    {"tube.k2", [](Scenario& s, double v) { s.tube.k2 = v; }, Tube},
    {"tube.k3", [](Scenario& s, double v) { s.tube.k3 = v; }, Tube},
    {"tube.epsilon", [](Scenario& s, double v) { s.tube.epsilon = v; }, Tube},
    {"tube.acting_radius", [](Scenario& s, double v) { s.tube.acting_radius = v; }, Tube},
    {"tube.r_max", [](Scenario& s, double v) { s.tube.r_max = v; }, Tube},
    {"tube.r_min", [](Scenario& s, double v) { s.tube.r_min = v; }, Tube},
    {"tube.nu", [](Scenario& s, double v) { s.tube.nu = v; }, Tube},
    {"bounds.tau_max", [](Scenario& s, double v) { s.bounds.tau_max(0) = v; }, Controller},
    {"controller.v_max", [](Scenario& s, double v) { s.controller.v_max = v; }, Controller},
    {"controller.mu_v", [](Scenario& s, double v) { s.controller.mu_v = v; }, Controller},
    {"controller.p_v", [](Scenario& s, double v) { s.controller.p_v(0) = v; }, Controller},
    {"controller.q_v", [](Scenario& s, double v) { s.controller.q_v(0) = v; }, Controller},
    {"controller.psi_a", [](Scenario& s, double v) { s.controller.psi_a = v; }, Controller},
    {"rt_stt.t_c", [](Scenario& s, double v) { s.rt_stt->t_c = v; }, RtStt},
    {"rt_stt.gain", [](Scenario& s, double v) { s.rt_stt->gain = v; }, RtStt},
    {"obstacles.measurement_noise",
     [](Scenario& s, double v) { s.obstacles.measurement_noise = v; }, Tracker},
    {"obstacles.speed_bound", [](Scenario& s, double v) { s.obstacles.speed_bound = v; }, Tracker},
    // Not tube.acting_radius through the tracker: there 0 is its own "no merging" (see
    // obstacle_tracker_test.cpp), so only values below 0 are refused.
};

class AScenarioKey : public ::testing::TestWithParam<CoreCase> {};

// The boundary values of the key: below its lower bound, and the value breaking its rule.
struct Boundary {
  double value;
  std::string requirement;  // "must be ..." as both messages give it
};
std::vector<Boundary> Boundaries(const Parameter& p, const std::string& base) {
  std::vector<Boundary> out;
  double value = 0.0;
  if (BelowLowerBound(p, value)) out.push_back({value, params::RangeRequirement(p)});
  if (params::HasRelation(p)) {
    const double other = ValueIn(base, p.relation.other, 0);
    const int index = p.type == Type::kVector ? 0 : -1;
    out.push_back({BreakingValue(p, params::RelationBound(p, other)),
                   params::RelationRequirement(p, other, index)});
  }
  return out;
}

TEST_P(AScenarioKey, IsRefusedAtTheSameBoundaryByTheLoaderAndByTheCore) {
  const CoreCase& c = GetParam();
  const Parameter& p = params::Get(c.key);
  const std::string& base = BaseFor(c.key);
  const int index = p.type == Type::kVector ? 0 : -1;
  const std::string name = PathOf(c.key) + (index >= 0 ? "[0]" : "");
  const Scenario valid = ParseScenario(base, "valid");
  ASSERT_NO_THROW(c.construct(valid));
  const std::vector<Boundary> boundaries = Boundaries(p, base);
  ASSERT_FALSE(boundaries.empty());
  for (const Boundary& b : boundaries) {
    std::string key, what;
    ASSERT_TRUE(LoadFails(WithValue(base, c.key, index, Text(b.value)), key, what))
        << c.key << " = " << b.value;
    EXPECT_EQ(key, name) << what;
    EXPECT_NE(what.find("is out of range: " + b.requirement), std::string::npos) << what;

    Scenario s = valid;
    c.set(s, b.value);
    try {
      c.construct(s);
      ADD_FAILURE() << "the core accepted " << name << " = " << b.value;
    } catch (const std::invalid_argument& e) {
      const std::string core = e.what();
      EXPECT_EQ(core.rfind(name + " = ", 0), 0u) << core;
      EXPECT_NE(core.find("is out of range: " + b.requirement), std::string::npos) << core;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CoreChecked, AScenarioKey, ::testing::ValuesIn(kCoreCases),
                         [](const ::testing::TestParamInfo<CoreCase>& param_info) {
                           std::string name = param_info.param.key;
                           for (char& ch : name) {
                             if (ch == '.') ch = '_';
                           }
                           return name + "_" + std::to_string(param_info.index);
                         });

TEST(TheInputBound, HasOneNameInTheLoaderAndTheCore) {
  Scenario s = ParseScenario(test::kValid2d, "valid");
  s.bounds.tau_max = Vec::Zero(1);
  try {
    InputConstrainedController controller(s.controller, s.bounds.tau_max);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bounds.tau_max = ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace stt
