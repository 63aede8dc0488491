// ScenarioToYaml is the inverse of ParseScenario: every shipped scenario and thousands of random
// ones read back field for field, every double bit for bit, and every key of the schema is
// written.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "scenario_test_data.hpp"
#include "stt/parameters.hpp"
#include "stt/scenario.hpp"
#include "stt/scenario_writer.hpp"

namespace stt {
namespace {

namespace fs = std::filesystem;

std::uint64_t Bits(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// Bit equality: 0.0 and -0.0 differ, and a value that lost its last digit is caught.
#define EXPECT_SAME_DOUBLE(a, b, what) \
  EXPECT_EQ(Bits(a), Bits(b)) << (what) << ": " << (a) << " vs " << (b)

void ExpectSameVec(const Vec& a, const Vec& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_SAME_DOUBLE(a(i), b(i), what + "[" + std::to_string(i) + "]");
  }
}

void ExpectSameBall(const Ball& a, const Ball& b, const std::string& what) {
  ExpectSameVec(a.center, b.center, what + ".center");
  EXPECT_SAME_DOUBLE(a.radius, b.radius, what + ".radius");
}

// Every field of Scenario but source_path (which names the file a scenario was read from).
void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.method, b.method);

  EXPECT_EQ(a.plant.model, b.plant.model);
  EXPECT_SAME_DOUBLE(a.plant.mass, b.plant.mass, "plant.mass");
  ExpectSameVec(a.plant.inertia, b.plant.inertia, "plant.inertia");
  ExpectSameVec(a.plant.body_torque_max, b.plant.body_torque_max, "plant.body_torque_max");
  EXPECT_SAME_DOUBLE(a.plant.damping, b.plant.damping, "plant.damping");
  ExpectSameVec(a.plant.disturbance.bound, b.plant.disturbance.bound, "plant.disturbance.bound");
  EXPECT_EQ(a.plant.disturbance.seed, b.plant.disturbance.seed);
  ExpectSameVec(a.plant.x0, b.plant.x0, "plant.x0");
  ExpectSameVec(a.plant.v0, b.plant.v0, "plant.v0");

  ExpectSameVec(a.bounds.tau_max, b.bounds.tau_max, "bounds.tau_max");
  EXPECT_SAME_DOUBLE(a.bounds.m_lower, b.bounds.m_lower, "bounds.m_lower");
  EXPECT_SAME_DOUBLE(a.bounds.m_i, b.bounds.m_i, "bounds.m_i");
  ExpectSameVec(a.bounds.d_max, b.bounds.d_max, "bounds.d_max");
  ExpectSameVec(a.bounds.vm_max, b.bounds.vm_max, "bounds.vm_max");

  ExpectSameBall(a.initial_set, b.initial_set, "task.initial");
  ExpectSameBall(a.target_set, b.target_set, "task.target");

  const TubeParameters& ta = a.tube;
  const TubeParameters& tb = b.tube;
  ExpectSameVec(ta.start, tb.start, "tube.start");
  ExpectSameVec(ta.target, tb.target, "tube.target");
  EXPECT_SAME_DOUBLE(ta.target_radius, tb.target_radius, "tube.target_radius");
  EXPECT_SAME_DOUBLE(ta.k1, tb.k1, "tube.k1");
  EXPECT_SAME_DOUBLE(ta.k2, tb.k2, "tube.k2");
  EXPECT_SAME_DOUBLE(ta.k3, tb.k3, "tube.k3");
  EXPECT_SAME_DOUBLE(ta.epsilon, tb.epsilon, "tube.epsilon");
  EXPECT_SAME_DOUBLE(ta.acting_radius, tb.acting_radius, "tube.acting_radius");
  EXPECT_SAME_DOUBLE(ta.r_max, tb.r_max, "tube.r_max");
  EXPECT_SAME_DOUBLE(ta.r_min, tb.r_min, "tube.r_min");
  EXPECT_SAME_DOUBLE(ta.nu, tb.nu, "tube.nu");

  const ControllerParameters& ca = a.controller;
  const ControllerParameters& cb = b.controller;
  EXPECT_SAME_DOUBLE(ca.v_max, cb.v_max, "controller.v_max");
  EXPECT_SAME_DOUBLE(ca.mu_v, cb.mu_v, "controller.mu_v");
  ExpectSameVec(ca.p_v, cb.p_v, "controller.p_v");
  ExpectSameVec(ca.q_v, cb.q_v, "controller.q_v");
  EXPECT_SAME_DOUBLE(ca.psi_a, cb.psi_a, "controller.psi_a");

  ASSERT_EQ(a.rt_stt.has_value(), b.rt_stt.has_value());
  if (a.rt_stt) {
    EXPECT_SAME_DOUBLE(a.rt_stt->t_c, b.rt_stt->t_c, "rt_stt.t_c");
    EXPECT_SAME_DOUBLE(a.rt_stt->gain, b.rt_stt->gain, "rt_stt.gain");
  }

  const ObstacleConfig& oa = a.obstacles;
  const ObstacleConfig& ob = b.obstacles;
  EXPECT_SAME_DOUBLE(oa.speed_bound, ob.speed_bound, "obstacles.speed_bound");
  ASSERT_EQ(oa.list.size(), ob.list.size());
  for (std::size_t i = 0; i < oa.list.size(); ++i) {
    const std::string key = "obstacles.list[" + std::to_string(i) + "]";
    ExpectSameVec(oa.list[i].center, ob.list[i].center, key + ".center");
    EXPECT_SAME_DOUBLE(oa.list[i].radius, ob.list[i].radius, key + ".radius");
    ExpectSameVec(oa.list[i].velocity, ob.list[i].velocity, key + ".velocity");
  }
  ASSERT_EQ(oa.random.has_value(), ob.random.has_value());
  if (oa.random) {
    const RandomObstacles& ra = *oa.random;
    const RandomObstacles& rb = *ob.random;
    EXPECT_EQ(ra.count, rb.count);
    EXPECT_EQ(ra.seed, rb.seed);
    EXPECT_SAME_DOUBLE(ra.radius_min, rb.radius_min, "obstacles.random.radius[0]");
    EXPECT_SAME_DOUBLE(ra.radius_max, rb.radius_max, "obstacles.random.radius[1]");
    ExpectSameVec(ra.region_min, rb.region_min, "obstacles.random.region.min");
    ExpectSameVec(ra.region_max, rb.region_max, "obstacles.random.region.max");
    EXPECT_SAME_DOUBLE(ra.min_gap, rb.min_gap, "obstacles.random.min_gap");
    EXPECT_SAME_DOUBLE(ra.gap_horizon, rb.gap_horizon, "obstacles.random.gap_horizon");
  }
  EXPECT_SAME_DOUBLE(oa.measurement_noise, ob.measurement_noise, "obstacles.measurement_noise");
  EXPECT_EQ(oa.measurement_seed, ob.measurement_seed);

  EXPECT_SAME_DOUBLE(a.sim.dt, b.sim.dt, "sim.dt");
  EXPECT_SAME_DOUBLE(a.sim.duration, b.sim.duration, "sim.duration");
  EXPECT_EQ(a.sim.clock, b.sim.clock);
  EXPECT_SAME_DOUBLE(a.sim.settle_time, b.sim.settle_time, "sim.settle_time");
}

// The scenario, written and read back.
Scenario RoundTrip(const Scenario& s) {
  const std::string text = ScenarioToYaml(s);
  try {
    return ParseScenario(text, "written");
  } catch (const ScenarioError& e) {
    ADD_FAILURE() << "the written scenario does not load: " << e.what() << "\n" << text;
    return s;
  }
}

std::vector<fs::path> ShippedScenarioFiles() {
  std::vector<fs::path> files;
  for (const char* folder : {"deploy/scenarios", "tests/services/data"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(STT_SOURCE_DIR) / folder)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(EveryShippedScenario, ReadsBackFromItsWrittenFormFieldForField) {
  const std::vector<fs::path> files = ShippedScenarioFiles();
  ASSERT_GE(files.size(), 7u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario s = LoadScenario(file.string());
    ExpectSameScenario(RoundTrip(s), s);
  }
}

// Every scalar of `file` (a YAML tree) at `path` has its value in `written`: numbers as the
// same double, other scalars as the same text. The written tree may hold more (defaults).
void ExpectWrittenAsInTheFile(const YAML::Node& file, const YAML::Node& written,
                              const std::string& path) {
  ASSERT_TRUE(written.IsDefined() && !written.IsNull()) << "not written: " << path;
  if (file.IsMap()) {
    ASSERT_TRUE(written.IsMap()) << path;
    for (const auto& entry : file) {
      const std::string key = entry.first.Scalar();
      ExpectWrittenAsInTheFile(entry.second, written[key], path.empty() ? key : path + "." + key);
    }
  } else if (file.IsSequence()) {
    ASSERT_TRUE(written.IsSequence()) << path;
    ASSERT_EQ(file.size(), written.size()) << path;
    for (std::size_t i = 0; i < file.size(); ++i) {
      ExpectWrittenAsInTheFile(file[i], written[i], path + "[" + std::to_string(i) + "]");
    }
  } else {
    ASSERT_TRUE(written.IsScalar()) << path;
    double a = 0.0;
    double b = 0.0;
    if (YAML::convert<double>::decode(file, a) && YAML::convert<double>::decode(written, b)) {
      EXPECT_SAME_DOUBLE(a, b, path);
    } else {
      EXPECT_EQ(file.Scalar(), written.Scalar()) << path;
    }
  }
}

// Not only a round trip (which a key bound to the wrong field could pass, written and read the
// same wrong way): every value of the file is written under its own key.
TEST(EveryShippedScenario, IsWrittenWithEveryValueOfItsFileUnderItsKey) {
  for (const fs::path& file : ShippedScenarioFiles()) {
    SCOPED_TRACE(file.string());
    const Scenario s = LoadScenario(file.string());
    ExpectWrittenAsInTheFile(YAML::LoadFile(file.string()), YAML::Load(ScenarioToYaml(s)), "");
  }
}

TEST(TheTestScenarioTexts, ReadBackFromTheirWrittenFormFieldForField) {
  for (const std::string* text : {&test::kValid2d, &test::kMinimal2d, &test::kValid3dRtStt}) {
    const Scenario s = ParseScenario(*text);
    SCOPED_TRACE(s.name);
    ExpectSameScenario(RoundTrip(s), s);
  }
}

TEST(AWrittenScenario, ReproducesTheRandomObstaclesFromTheBlockNotFromAList) {
  const Scenario s = ParseScenario(test::kValid2d);
  const std::string text = ScenarioToYaml(s);
  const YAML::Node root = YAML::Load(text);
  // The block's parameters, not its 20 draws: the explicit list keeps its 2 entries.
  EXPECT_EQ(root["obstacles"]["list"].size(), 2u);
  EXPECT_EQ(root["obstacles"]["random"]["count"].as<int>(), 20);
  EXPECT_EQ(root["obstacles"]["random"]["seed"].as<std::uint64_t>(), 3u);
  const std::vector<Obstacle> expected = InitialObstacles(s);
  const std::vector<Obstacle> actual = InitialObstacles(ParseScenario(text));
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ExpectSameVec(actual[i].center, expected[i].center, "center");
    ExpectSameVec(actual[i].velocity, expected[i].velocity, "velocity");
    EXPECT_SAME_DOUBLE(actual[i].radius, expected[i].radius, "radius");
  }
}

// --- random scenarios ---

class RandomScenarioMaker {
 public:
  explicit RandomScenarioMaker(std::uint64_t seed) : rng_(seed) {}

  // A value with a full 53-bit mantissa, log-uniform in [1e-6, 1e6].
  double Positive() { return std::exp(Uniform(-13.8, 13.8)); }
  double NonNegative() { return Chance(0.1) ? 0.0 : Positive(); }
  // Any finite value, zero and negative zero included.
  double AnyFinite() {
    if (Chance(0.05)) return Chance(0.5) ? 0.0 : -0.0;
    return Chance(0.5) ? Positive() : -Positive();
  }
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  int Integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::uint64_t Seed() { return rng_(); }

  Vec VectorOf(int n, double (RandomScenarioMaker::*draw)()) {
    Vec v(n);
    for (int i = 0; i < n; ++i) v(i) = (this->*draw)();
    return v;
  }

  Scenario Make() {
    static const char* const kNames[] = {
        "campaign_run_17",  "null",  "a: b", "#hash", "123", "with space",
        "quote'd \"name\"", "-dash", "x"};
    Scenario s;
    const int n = Chance(0.5) ? 2 : 3;
    s.dimension = n;
    s.name = kNames[Integer(0, static_cast<int>(std::size(kNames)) - 1)];
    s.method = Chance(0.5) ? Method::kInputConstrained : Method::kRtStt;

    PlantConfig& p = s.plant;
    if (n == 2) {
      p.model = Chance(0.5) ? PlantModel::kPlanarBody : PlantModel::kQuadrotor;
    } else {
      p.model = static_cast<PlantModel>(Integer(0, 2));
    }
    if (p.model == PlantModel::kSpacecraft) {
      p.inertia = VectorOf(3, &RandomScenarioMaker::Positive);
    } else {
      p.mass = Positive();
    }
    p.damping = NonNegative();
    if (Chance(0.5)) {
      p.disturbance.bound = VectorOf(n, &RandomScenarioMaker::NonNegative);
      p.disturbance.seed = Seed();
    }
    p.x0 = VectorOf(n, &RandomScenarioMaker::AnyFinite);
    p.v0 = VectorOf(n, &RandomScenarioMaker::AnyFinite);

    s.bounds.tau_max = VectorOf(n, &RandomScenarioMaker::Positive);
    s.bounds.m_lower = Positive();
    s.bounds.m_i = Positive();
    s.bounds.d_max = VectorOf(n, &RandomScenarioMaker::NonNegative);
    s.bounds.vm_max = VectorOf(n, &RandomScenarioMaker::NonNegative);

    s.initial_set = Ball{VectorOf(n, &RandomScenarioMaker::AnyFinite), Positive()};
    s.target_set = Ball{VectorOf(n, &RandomScenarioMaker::AnyFinite), Positive()};

    TubeParameters& t = s.tube;
    t.start = s.initial_set.center;
    t.target = s.target_set.center;
    t.target_radius = s.target_set.radius;
    t.k1 = Positive();
    t.k2 = Positive();
    t.k3 = Positive();
    t.epsilon = Positive();
    t.acting_radius = Positive();
    t.r_max = Positive();
    t.r_min = t.r_max * Uniform(0.01, 1.0);  // <= r_max
    t.nu = std::log(2.0) / t.r_min * (1.0 + Positive());

    ControllerParameters& c = s.controller;
    c.v_max = Positive();
    c.mu_v = Positive();
    c.p_v = VectorOf(n, &RandomScenarioMaker::Positive);
    c.q_v = Vec(n);
    for (int i = 0; i < n; ++i) c.q_v(i) = c.p_v(i) * Uniform(0.01, 0.99);
    c.psi_a = Positive();
    if (s.method == Method::kRtStt) s.rt_stt = RtSttParameters{Positive(), Positive()};

    ObstacleConfig& o = s.obstacles;
    o.speed_bound = NonNegative();
    const int listed = Integer(0, 3);
    for (int k = 0; k < listed; ++k) {
      ExplicitObstacle e;
      e.center = VectorOf(n, &RandomScenarioMaker::AnyFinite);
      e.radius = Positive();
      Vec direction = VectorOf(n, &RandomScenarioMaker::AnyFinite);
      direction /= std::max(direction.norm(), 1e-300);
      e.velocity = direction * (o.speed_bound * Uniform(0.0, 1.0));
      if (e.velocity.norm() > o.speed_bound) e.velocity *= 0.5;
      e.velocity = e.velocity.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
      o.list.push_back(e);
    }
    if (Chance(0.6)) {
      RandomObstacles r;
      r.count = Integer(0, 100000);
      r.seed = Seed();
      r.radius_min = Positive();
      r.radius_max = r.radius_min * Uniform(1.0, 3.0);
      r.region_min = Vec(n);
      r.region_max = Vec(n);
      for (int i = 0; i < n; ++i) {
        r.region_min(i) = Uniform(-1e3, 1e3);
        r.region_max(i) = r.region_min(i) + Uniform(1e-3, 1e3);
      }
      r.min_gap = NonNegative();
      r.gap_horizon = NonNegative();
      o.random = r;
    }
    o.measurement_noise = NonNegative();
    o.measurement_seed = Seed();

    s.sim.dt = 0.1 * Uniform(1e-6, 1.0);
    s.sim.duration = Positive();
    s.sim.clock = Chance(0.5) ? ClockMode::kLockstep : ClockMode::kRealtime;
    s.sim.settle_time = Positive();
    return s;
  }

 private:
  std::mt19937_64 rng_;
};

TEST(RandomScenarios, ReadBackFromTheirWrittenFormWithEveryNumberBitForBit) {
  RandomScenarioMaker maker(20240607);
  constexpr int kScenarios = 3000;
  for (int k = 0; k < kScenarios; ++k) {
    const Scenario s = maker.Make();
    SCOPED_TRACE("random scenario " + std::to_string(k));
    ExpectSameScenario(RoundTrip(s), s);
    if (HasFailure()) break;  // one scenario's differences are enough to read
  }
}

TEST(AwkwardNumbers, ReadBackBitForBit) {
  Scenario s = ParseScenario(test::kValid3dRtStt);
  const double awkward[] = {0.1 + 0.2,
                            1.0 / 3.0,
                            -0.0,
                            0.0,
                            std::numeric_limits<double>::denorm_min(),
                            -DBL_MIN,
                            DBL_MAX,
                            -DBL_MAX,
                            1e22,
                            123456789.0,
                            -5e-324,
                            std::nextafter(1.0, 2.0),
                            std::nextafter(0.1, 0.0),
                            9007199254740993.0};
  for (const double value : awkward) {
    s.plant.x0(0) = value;
    s.plant.v0(1) = -value;
    s.obstacles.list[0].center(2) = value;
    ExpectSameScenario(RoundTrip(s), s);
  }
}

TEST(AWrittenName, IsQuotedOnlyWhenYamlWouldReadItAsSomethingElse) {
  Scenario s = ParseScenario(test::kMinimal2d);
  s.name = "campaign_planar_12";
  EXPECT_NE(ScenarioToYaml(s).find("name: campaign_planar_12\n"), std::string::npos);
  for (const char* name : {"null", "~", "a: b", "[x]", "- y", "12", "tab\tname", "line\nbreak"}) {
    s.name = name;
    EXPECT_EQ(RoundTrip(s).name, name);
  }
}

// --- every key of the schema ---

// The dotted paths of every entry of a YAML document, lists of maps as "<list>[]".
void CollectKeys(const YAML::Node& node, const std::string& path, std::set<std::string>& keys) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      keys.insert(child);
      CollectKeys(it->second, child, keys);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& element : node) {
      if (element.IsMap()) CollectKeys(element, path + "[]", keys);
    }
  }
}

TEST(WrittenScenarios, HoldEveryKeyOfTheParameterTableAndNoOther) {
  // Between them these write every optional key: disturbance, list, random, rt_stt, inertia,
  // body_torque_max, mass.
  Scenario planar = ParseScenario(test::kValid2d);
  planar.method = Method::kRtStt;
  planar.rt_stt = RtSttParameters{100.0, 2.0};
  planar.bridge = Scenario::Bridge{
      DiffDriveParameters{0.2, 4.0, DiffDriveLimits{0.5, 2.0, 1.0, 4.0}, 0.1, 0.05, 0.05}, 100.0};
  const Scenario spacecraft = ParseScenario(test::kValid3dRtStt);
  std::set<std::string> written;
  for (const Scenario* s : std::vector<const Scenario*>{&planar, &spacecraft}) {
    CollectKeys(YAML::Load(ScenarioToYaml(*s)), "", written);
  }
  std::set<std::string> schema;
  for (const params::Parameter& p : params::Table()) schema.insert(p.key);
  for (const std::string& key : schema) EXPECT_EQ(written.count(key), 1u) << "not written: " << key;
  for (const std::string& key : written)
    EXPECT_EQ(schema.count(key), 1u) << "not in the table: " << key;
}

TEST(AScenarioWithAnOptionalKeyAtItsDefault, WritesItAnyway) {
  const Scenario s = ParseScenario(test::kMinimal2d);
  const YAML::Node root = YAML::Load(ScenarioToYaml(s));
  EXPECT_EQ(root["method"].Scalar(), "input_constrained");
  EXPECT_EQ(root["plant"]["v0"].size(), 2u);
  EXPECT_EQ(root["obstacles"]["measurement_noise"].Scalar(), "0.0");
  EXPECT_EQ(root["obstacles"]["measurement_seed"].Scalar(), "1");
  EXPECT_EQ(root["sim"]["clock"].Scalar(), "lockstep");
  EXPECT_EQ(root["sim"]["settle_time"].Scalar(), "5.0");
  // Absent sections stay absent: no disturbance, no obstacle list, no random block.
  EXPECT_FALSE(root["plant"]["disturbance"]);
  EXPECT_FALSE(root["obstacles"]["list"]);
  EXPECT_FALSE(root["obstacles"]["random"]);
}

// --- errors ---

TEST(AScenarioNoFileCanHold, IsRefusedWithTheKey) {
  Scenario s = ParseScenario(test::kValid2d);
  s.controller.p_v(1) = std::numeric_limits<double>::quiet_NaN();
  try {
    ScenarioToYaml(s);
    FAIL() << "a NaN was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller.p_v[1]"), std::string::npos) << e.what();
  }
  s = ParseScenario(test::kValid2d);
  s.obstacles.list[1].velocity = Vec::Zero(3);
  try {
    ScenarioToYaml(s);
    FAIL() << "a 3-vector was written into a 2-D scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles.list[1].velocity"), std::string::npos)
        << e.what();
  }
  s = ParseScenario(test::kValid2d);
  s.plant.x0(0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ScenarioToYaml(s), std::invalid_argument);
}

TEST(AComment, IsWrittenAsCommentLinesBeforeTheDocument) {
  const Scenario s = ParseScenario(test::kValid2d);
  const std::string text = ScenarioToYaml(s, "run 17 of a campaign\n\nreproduce: stt-sim");
  EXPECT_EQ(text.rfind("# run 17 of a campaign\n#\n# reproduce: stt-sim\nname: ", 0), 0u) << text;
  ExpectSameScenario(ParseScenario(text), s);
}

TEST(SaveScenario, WritesAFileThatLoadsBackAndNamesAnUnwritablePath) {
  const Scenario s = ParseScenario(test::kValid3dRtStt);
  const fs::path dir = fs::path(STT_BINARY_DIR) / "scenario_writer_test";
  fs::create_directories(dir);
  const fs::path file = dir / "saved.yaml";
  SaveScenario(s, file.string());
  const Scenario loaded = LoadScenario(file.string());
  EXPECT_EQ(loaded.source_path, file.string());
  ExpectSameScenario(loaded, s);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

  const std::string missing = (dir / "no_such_folder" / "x.yaml").string();
  try {
    SaveScenario(s, missing);
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stt
