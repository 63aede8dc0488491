// Broken scenario files are refused with a ScenarioError that names the key (full dotted path),
// the offending value and the allowed range or shape.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario_test_data.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

const std::string kFixtureDir = std::string(STT_SOURCE_DIR) + "/tests/data/scenarios/";

// Runs `load` and checks the error: key() exactly, what() = "<key>: ..." and holds `snippet`.
template <typename Load>
void ExpectScenarioError(Load load, const std::string& key, const std::string& snippet) {
  try {
    load();
    ADD_FAILURE() << "loaded without error; expected an error at " << key;
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_EQ(what.rfind(key + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(snippet), std::string::npos) << "'" << snippet << "' not in: " << what;
  }
}

// --- one fixture file per error kind (tests/data/scenarios/README.md lists them) ---

struct FixtureCase {
  const char* file;     // under tests/data/scenarios, without .yaml
  const char* key;      // expected ScenarioError::key()
  const char* snippet;  // the offending value (and, where useful, the allowed range)
};

class ABrokenScenarioFile : public ::testing::TestWithParam<FixtureCase> {};

TEST_P(ABrokenScenarioFile, IsRefusedNamingTheKeyAndTheOffendingValue) {
  const FixtureCase& c = GetParam();
  ExpectScenarioError([&] { LoadScenario(kFixtureDir + c.file + ".yaml"); }, c.key, c.snippet);
}

const FixtureCase kFixtures[] = {
    {"unknown_key", "tube.nuu", "unknown key 'nuu' (did you mean 'nu'?)"},
    {"missing_key", "sim.duration", "missing required key 'duration'"},
    {"wrong_length", "plant.x0",
     "has 3 entries, expected 2 (the dimension of task.initial.center)"},
    {"non_finite", "tube.k1", ".nan is not a finite number"},
    {"out_of_range", "tube.nu", "0.5 is out of range: must be > ln(2)/r_min = 1.733"},
    {"bad_enum", "sim.clock", "'fast' is not one of lockstep | realtime"},
    {"syntax_error", "<yaml>", "line 13, column 10"},
    {"model_key_mismatch", "plant.inertia", "[1.5, 1.2, 1.0] is not allowed for model planar_body"},
    {"missing_rt_stt", "rt_stt", "missing required key 'rt_stt' (method is rt_stt)"},
    {"unexpected_rt_stt", "rt_stt", "only allowed with method: rt_stt"},
    {"bad_obstacle_speed", "obstacles.list[0].velocity",
     "[0.03, 0.0] has speed 0.03, out of range: must be <= obstacles.speed_bound = 0.025"},
    {"wrong_type", "tube.k2", "expected a number, got 'fast'"},
    {"scalar_vector", "bounds.tau_max", "expected a list of 2 numbers, got the scalar '13.0'"},
    {"map_for_list", "obstacles.list", "got the map {center: [1.0, 1.2]"},
    {"bad_dimension", "task.initial.center", "has 4 entries, expected 2 or 3"},
    {"funnel_order", "controller.q_v[1]", "0.05 is out of range: must be < controller.p_v[1]"},
    {"spacecraft_2d", "plant.model", "'spacecraft' needs a 3-D scenario"},
    {"duplicate_key", "tube.k1", "duplicate key 'k1'"},
    {"bad_random_radius", "obstacles.random.radius[1]",
     "0.1 is out of range: must be >= obstacles.random.radius[0] = 0.25"},
    {"multiple_documents", "<yaml>", "2 YAML documents"},
    {"comma_outside_flow", "<yaml>", "line 2, column 1 of"},
    {"empty", "<root>", "got an empty value"},
};

INSTANTIATE_TEST_SUITE_P(Fixtures, ABrokenScenarioFile, ::testing::ValuesIn(kFixtures),
                         [](const ::testing::TestParamInfo<FixtureCase>& param_info) {
                           return std::string(param_info.param.file);
                         });

TEST(ABrokenScenarioFile, ReportsTheFileItCameFrom) {
  ExpectScenarioError([] { LoadScenario(kFixtureDir + "out_of_range.yaml"); }, "tube.nu",
                      "out_of_range.yaml:");
}

TEST(AnUnreadableScenarioFile, IsRefusedAsAFileError) {
  ExpectScenarioError([] { LoadScenario(kFixtureDir + "does_not_exist.yaml"); }, "<file>",
                      "does_not_exist.yaml");
  ExpectScenarioError([] { LoadScenario(kFixtureDir); }, "<file>", "is a directory");
}

// --- one mutation of a valid file per case ---

struct MutationCase {
  const char* name;
  const std::string* base;  // the valid text to mutate
  const char* from;         // must occur exactly once in *base
  const char* to;
  const char* key;
  const char* snippet;
};

class AMutatedScenario : public ::testing::TestWithParam<MutationCase> {};

TEST_P(AMutatedScenario, IsRefusedAtTheMutatedKey) {
  const MutationCase& c = GetParam();
  std::string text = *c.base;
  const std::string from = c.from;
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not in the base text";
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is ambiguous";
  text.replace(at, from.size(), c.to);
  ExpectScenarioError([&] { ParseScenario(text, "mutated"); }, c.key, c.snippet);
}

const std::string* const k2d = &test::kValid2d;
const std::string* const k3d = &test::kValid3dRtStt;

const MutationCase kMutations[] = {
    // unknown keys, with the closest known key suggested when one is within edit distance 2
    {"unknown_top_level_key", k2d, "name: mobile_robot_2d\n", "name: x\nnmae: y\n", "nmae",
     "did you mean 'name'?"},
    {"unknown_key_far_from_any", k2d, "  k1: 0.06\n", "  k1: 0.06\n  banana: 1\n", "tube.banana",
     "unknown key 'banana'; allowed here: k1"},
    {"unknown_key_in_a_list_entry", k2d, "radius: 0.2, velocity",
     "radius: 0.2, colour: red, velocity", "obstacles.list[0].colour", "unknown key 'colour'"},
    {"tube_start_is_not_a_key", k2d, "  k1: 0.06\n", "  k1: 0.06\n  start: [0, 0]\n", "tube.start",
     "task.initial.center"},
    {"transposed_key", k2d, "  clock: realtime", "  clokc: realtime", "sim.clokc",
     "did you mean 'clock'?"},
    {"unknown_rt_stt_key", k3d, "  t_c: 200.0", "  tc: 200.0", "rt_stt.tc", "did you mean 't_c'?"},
    // missing required keys
    {"missing_name", k2d, "name: mobile_robot_2d\n", "", "name", "missing required key 'name'"},
    {"missing_model", k2d, "  model: planar_body\n", "", "plant.model", "missing required key"},
    {"missing_mass_for_planar_body", k2d, "  mass: 4.0\n", "", "plant.mass",
     "missing required key 'mass' (model planar_body)"},
    {"missing_nu", k2d, "  nu: 50.0\n", "", "tube.nu", "missing required key 'nu'"},
    {"missing_dt", k2d, "  dt: 0.001\n", "", "sim.dt", "missing required key 'dt'"},
    {"missing_random_seed", k2d, "count: 20, seed: 3, ", "count: 20, ", "obstacles.random.seed",
     "missing required key 'seed'"},
    {"missing_disturbance_seed", k2d, "{bound: [0.1, 0.1], seed: 7}", "{bound: [0.1, 0.1]}",
     "plant.disturbance.seed", "missing required key"},
    {"missing_obstacle_velocity", k2d, "radius: 0.3, velocity: [0.0, 0.0]", "radius: 0.3",
     "obstacles.list[1].velocity", "missing required key 'velocity'"},
    {"missing_inertia_for_spacecraft", k3d, "  inertia: [1.5, 1.2, 1.0]\n", "", "plant.inertia",
     "missing required key 'inertia' (model spacecraft)"},
    {"missing_rt_stt_gain", k3d, "  gain: 10.0\n", "", "rt_stt.gain", "missing required key"},
    // wrong types
    {"string_for_number", k2d, "  mass: 4.0", "  mass: heavy", "plant.mass",
     "expected a number, got 'heavy'"},
    {"quoted_number", k2d, "  damping: 0.2", "  damping: '0.2'", "plant.damping",
     "quoted string '0.2'"},
    {"list_for_number", k2d, "  m_lower: 0.25", "  m_lower: [0.25]", "bounds.m_lower",
     "expected a number, got the list [0.25]"},
    {"map_for_vector", k2d, "  p_v: [0.05, 0.05]", "  p_v: {x: 0.05, y: 0.05}", "controller.p_v",
     "got the map {x: 0.05, y: 0.05}"},
    {"empty_value", k2d, "  epsilon: 0.1", "  epsilon:", "tube.epsilon",
     "expected a number, got an empty value"},
    {"string_in_vector", k2d, "  d_max: [0.1, 0.1]", "  d_max: [0.1, lots]", "bounds.d_max[1]",
     "got 'lots'"},
    {"scalar_for_section", k2d, "  disturbance: {bound: [0.1, 0.1], seed: 7}",
     "  disturbance: strong", "plant.disturbance", "expected a map with keys bound, seed"},
    {"list_entry_not_a_map", k2d, "    - {center: [2.0, 0.5], radius: 0.3, velocity: [0.0, 0.0]}",
     "    - 5", "obstacles.list[1]", "got '5'"},
    {"empty_name", k2d, "name: mobile_robot_2d", "name: ''", "name", "must not be empty"},
    {"list_for_name", k2d, "name: mobile_robot_2d", "name: [a, b]", "name",
     "expected a string, got the list [a, b]"},
    {"fractional_count", k2d, "count: 20", "count: 2.5", "obstacles.random.count",
     "expected a whole number, got '2.5'"},
    {"enum_as_list", k2d, "  clock: realtime", "  clock: [realtime]", "sim.clock",
     "expected one of lockstep | realtime"},
    {"non_string_key", k2d, "  k1: 0.06\n", "  k1: 0.06\n  [a, b]: 1\n", "tube",
     "keys must be plain names"},
    // wrong vector lengths
    {"vector_too_short", k2d, "  vm_max: [0.05, 0.05]", "  vm_max: [0.05]", "bounds.vm_max",
     "has 1 entries, expected 2"},
    {"target_center_in_3d", k2d, "center: [3.0, 3.0]", "center: [3.0, 3.0, 3.0]",
     "task.target.center", "has 3 entries, expected 2"},
    {"region_max_in_3d", k2d, "max: [4, 4]", "max: [4, 4, 4]", "obstacles.random.region.max",
     "has 3 entries, expected 2"},
    {"random_radius_not_a_pair", k2d, "radius: [0.1, 0.25]", "radius: [0.1]",
     "obstacles.random.radius", "has 1 entries, expected 2 ([min, max])"},
    {"one_dimensional_scenario", k2d, "initial: {center: [0.0, -0.3]", "initial: {center: [0.0]",
     "task.initial.center", "has 1 entries, expected 2 or 3"},
    {"inertia_of_two_entries", k3d, "  inertia: [1.5, 1.2, 1.0]", "  inertia: [1.5, 1.2]",
     "plant.inertia", "has 2 entries, expected 3 (principal moments of inertia)"},
    {"funnel_width_in_2d_of_a_3d_scenario", k3d, "  p_v: [0.05, 0.06, 0.07]", "  p_v: [0.05, 0.06]",
     "controller.p_v", "has 2 entries, expected 3"},
    {"scalar_for_x0", k2d, "  x0: [0.0, -0.3]", "  x0: 0.0", "plant.x0", "got the scalar '0.0'"},
    // non-finite numbers
    {"infinite_duration", k2d, "  duration: 400.0", "  duration: .inf", "sim.duration",
     ".inf is not a finite number"},
    {"negative_infinity_in_vector", k2d, "  tau_max: [13.0, 13.0]", "  tau_max: [13.0, -.Inf]",
     "bounds.tau_max[1]", "-.Inf is not a finite number"},
    {"nan_in_x0", k2d, "  x0: [0.0, -0.3]", "  x0: [.NaN, -0.3]", "plant.x0[0]",
     ".NaN is not a finite number"},
    {"overflowing_number", k2d, "  k3: 0.03", "  k3: 1e999", "tube.k3",
     "1e999 is not a finite number"},
    {"double_sign", k2d, "  k2: 0.03", "  k2: +-0.03", "tube.k2",
     "expected a number, got '+-0.03'"},
    {"c_style_infinity", k2d, "  mu_v: 0.5", "  mu_v: inf", "controller.mu_v",
     "inf is not a finite number"},
    // out-of-range numbers
    {"zero_mass", k2d, "  mass: 4.0", "  mass: 0", "plant.mass", "0 is out of range: must be > 0"},
    {"negative_damping", k2d, "  damping: 0.2", "  damping: -0.1", "plant.damping",
     "-0.1 is out of range: must be >= 0"},
    {"zero_input_bound", k2d, "  tau_max: [13.0, 13.0]", "  tau_max: [13.0, 0.0]",
     "bounds.tau_max[1]", "0.0 is out of range: must be > 0"},
    {"zero_m_lower", k2d, "  m_lower: 0.25", "  m_lower: 0", "bounds.m_lower", "must be > 0"},
    {"negative_d_max", k2d, "  d_max: [0.1, 0.1]", "  d_max: [-0.1, 0.1]", "bounds.d_max[0]",
     "-0.1 is out of range: must be >= 0"},
    {"negative_disturbance_bound", k2d, "bound: [0.1, 0.1]", "bound: [0.1, -0.2]",
     "plant.disturbance.bound[1]", "-0.2 is out of range"},
    {"negative_disturbance_seed", k2d, "seed: 7}", "seed: -7}", "plant.disturbance.seed",
     "-7 is out of range"},
    {"zero_goal_gain", k2d, "  k1: 0.06", "  k1: 0", "tube.k1", "must be > 0"},
    {"zero_epsilon", k2d, "  epsilon: 0.1", "  epsilon: 0.0", "tube.epsilon", "must be > 0"},
    {"negative_acting_radius", k2d, "  acting_radius: 0.5", "  acting_radius: -0.5",
     "tube.acting_radius", "-0.5 is out of range"},
    {"r_min_above_r_max", k2d, "  r_min: 0.4", "  r_min: 0.5", "tube.r_min",
     "0.5 is out of range: must be <= tube.r_max = 0.45"},
    {"nu_below_the_bound", k2d, "  nu: 50.0", "  nu: 1.7", "tube.nu", "must be > ln(2)/r_min"},
    {"zero_q_v", k2d, "  q_v: [0.005, 0.005]", "  q_v: [0.0, 0.005]", "controller.q_v[0]",
     "must be > 0"},
    {"q_v_above_p_v", k2d, "  q_v: [0.005, 0.005]", "  q_v: [0.06, 0.005]", "controller.q_v[0]",
     "0.06 is out of range: must be < controller.p_v[0] = 0.05"},
    {"zero_psi_a", k2d, "  psi_a: 1.0", "  psi_a: 0", "controller.psi_a", "must be > 0"},
    {"negative_mu_v", k2d, "  mu_v: 0.5", "  mu_v: -0.5", "controller.mu_v", "must be > 0"},
    {"zero_v_max", k2d, "  v_max: 0.25", "  v_max: 0", "controller.v_max", "must be > 0"},
    {"zero_initial_radius", k2d, "center: [0.0, -0.3], radius: 0.8",
     "center: [0.0, -0.3], radius: 0", "task.initial.radius", "must be > 0"},
    {"negative_target_radius", k2d, "center: [3.0, 3.0], radius: 0.8",
     "center: [3.0, 3.0], radius: -0.8", "task.target.radius", "-0.8 is out of range"},
    {"dt_too_large", k2d, "  dt: 0.001", "  dt: 0.5", "sim.dt",
     "0.5 is out of range: must be in (0, 0.1] s"},
    {"zero_dt", k2d, "  dt: 0.001", "  dt: 0", "sim.dt",
     "0 is out of range: must be in (0, 0.1] s"},
    {"zero_duration", k2d, "  duration: 400.0", "  duration: 0", "sim.duration", "must be > 0"},
    {"zero_settle_time", k2d, "  settle_time: 2.5", "  settle_time: 0", "sim.settle_time",
     "must be > 0"},
    {"negative_speed_bound", k2d, "  speed_bound: 0.025", "  speed_bound: -0.01",
     "obstacles.speed_bound", "-0.01 is out of range: must be >= 0"},
    {"negative_measurement_noise", k2d, "  measurement_noise: 0.002", "  measurement_noise: -0.002",
     "obstacles.measurement_noise", "must be >= 0"},
    {"seed_beyond_64_bits", k2d, "  measurement_seed: 11",
     "  measurement_seed: 18446744073709551616", "obstacles.measurement_seed",
     "18446744073709551616 is out of range"},
    {"too_many_random_obstacles", k2d, "count: 20", "count: 100001", "obstacles.random.count",
     "100001 is out of range: must be a whole number in [0, 100000]"},
    {"negative_random_count", k2d, "count: 20", "count: -1", "obstacles.random.count",
     "-1 is out of range"},
    {"zero_random_radius", k2d, "radius: [0.1, 0.25]", "radius: [0.0, 0.25]",
     "obstacles.random.radius[0]", "must be > 0"},
    {"empty_region", k2d, "min: [-1, -1], max: [4, 4]", "min: [-1, 4], max: [4, 4]",
     "obstacles.random.region.max[1]",
     "4 is out of range: must be > obstacles.random.region.min[1] = 4"},
    {"zero_obstacle_radius", k2d, "radius: 0.2, velocity", "radius: 0.0, velocity",
     "obstacles.list[0].radius", "must be > 0"},
    {"zero_inertia", k3d, "  inertia: [1.5, 1.2, 1.0]", "  inertia: [1.5, 1.2, 0.0]",
     "plant.inertia[2]", "0.0 is out of range: must be > 0"},
    {"zero_prescribed_time", k3d, "  t_c: 200.0", "  t_c: 0", "rt_stt.t_c", "must be > 0"},
    // obstacle speed above v_o
    {"second_obstacle_too_fast", k2d, "velocity: [0.0, 0.0]}", "velocity: [0.0, 0.026]}",
     "obstacles.list[1].velocity", "[0.0, 0.026] has speed 0.026"},
    {"moving_obstacle_with_zero_speed_bound", k2d, "  speed_bound: 0.025", "  speed_bound: 0",
     "obstacles.list[0].velocity", "must be <= obstacles.speed_bound = 0"},
    {"fast_obstacle_in_3d", k3d, "velocity: [0.0, 0.0, 0.01]", "velocity: [0.01, 0.0, 0.01]",
     "obstacles.list[0].velocity", "has speed 0.01414"},
    // enums
    {"bad_method", k2d, "method: input_constrained", "method: rtstt", "method",
     "'rtstt' is not one of input_constrained | rt_stt (did you mean 'rt_stt'?)"},
    {"bad_model", k2d, "  model: planar_body", "  model: car", "plant.model",
     "'car' is not one of planar_body | quadrotor | spacecraft"},
    // model-specific keys
    {"mass_for_spacecraft", k3d, "  inertia: [1.5, 1.2, 1.0]",
     "  mass: 3.0\n  inertia: [1.5, 1.2, 1.0]", "plant.mass",
     "'3.0' is not allowed for model spacecraft"},
    {"inertia_for_quadrotor", k2d, "  model: planar_body\n  mass: 4.0",
     "  model: quadrotor\n  mass: 4.0\n  inertia: [1, 1, 1]", "plant.inertia",
     "not allowed for model quadrotor"},
    // method-specific section
    {"rt_stt_section_without_its_method", k3d, "method: rt_stt\n", "", "rt_stt",
     "only allowed with method: rt_stt (method is input_constrained)"},
    // YAML syntax
    {"unclosed_flow_list", k2d, "  k1: 0.06", "  k1: [0.06", "<yaml>", "YAML syntax error at line"},
    {"tab_indentation", k2d, "  k3: 0.03", "\tk3: 0.03", "<yaml>", "YAML syntax error"},
};

INSTANTIATE_TEST_SUITE_P(Mutations, AMutatedScenario, ::testing::ValuesIn(kMutations),
                         [](const ::testing::TestParamInfo<MutationCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(AnUnknownKey, IsReportedBeforeTheMissingKeyItProbablyMisspells) {
  std::string text = test::kValid2d;
  text.replace(text.find("  r_min: 0.4"), 12, "  rmin: 0.4");
  ExpectScenarioError([&] { ParseScenario(text); }, "tube.rmin", "did you mean 'r_min'?");
}

TEST(AnErrorMessage, PointsAtTheLineAndColumnOfTheValue) {
  std::string text = test::kValid2d;
  text.replace(text.find("  nu: 50.0"), 10, "  nu: 0.5");
  // "nu:" is on line 28 of kValid2d; its value starts in column 7.
  ExpectScenarioError([&] { ParseScenario(text, "here.yaml"); }, "tube.nu", "(here.yaml:28:7)");
}

}  // namespace
}  // namespace stt
