// Scenario -> YAML text, the inverse of the loader (scenario.cpp).
//
// Numbers: std::to_chars without a precision gives the shortest decimal that std::from_chars (the
// loader's parser) reads back as the same double, so a written file reproduces a run bit for bit.
// A ".0" is appended to integral values only for readability ("4.0", not "4"); both read the same.
// Whole numbers (seeds, counts) are written in decimal. Every scalar is emitted through yaml-cpp,
// which writes these spellings plain, so the loader does not see them as quoted strings.

#include "stt/scenario_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace stt {
namespace {

std::string NumberText(double value, const std::string& key) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(key + ": " + std::to_string(value) +
                                " is not a finite number; a scenario file cannot hold it");
  }
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (result.ec != std::errc()) throw std::logic_error("std::to_chars failed for " + key);
  std::string text(buffer.data(), result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string WholeText(std::uint64_t value) { return std::to_string(value); }

// A name is written plain when YAML reads it back as the same string, double-quoted otherwise.
bool NeedsQuotes(const std::string& text) {
  if (text.empty()) return true;
  const char first = text[0];
  const bool letter = (first >= 'A' && first <= 'Z') || (first >= 'a' && first <= 'z');
  if (!letter && first != '_') return true;
  for (const char ch : text) {
    const bool plain = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                       (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.';
    if (!plain) return true;
  }
  return text == "null" || text == "Null" || text == "NULL";
}

class Writer {
 public:
  explicit Writer(int dimension) : n_(dimension) {}

  void Key(const char* key) { out_ << YAML::Key << key << YAML::Value; }

  void Number(const std::string& key, double value) { out_ << NumberText(value, key); }

  void Whole(std::uint64_t value) { out_ << WholeText(value); }

  // A vector of `expected` entries (the dimension unless stated) as a flow list.
  void Vector(const std::string& key, const Vec& v, int expected = -1) {
    const int length = expected < 0 ? n_ : expected;
    if (v.size() != length) {
      throw std::invalid_argument(key + ": has " + std::to_string(v.size()) +
                                  " entries, expected " + std::to_string(length));
    }
    out_ << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      Number(key + "[" + std::to_string(i) + "]", v(i));
    }
    out_ << YAML::EndSeq;
  }

  void NumberEntry(const std::string& section, const char* key, double value) {
    Key(key);
    Number(section + "." + key, value);
  }

  void VectorEntry(const std::string& section, const char* key, const Vec& v, int expected = -1) {
    Key(key);
    Vector(section + "." + key, v, expected);
  }

  void Ball(const std::string& section, const char* key, const stt::Ball& ball) {
    Key(key);
    out_ << YAML::Flow << YAML::BeginMap;
    VectorEntry(section + "." + key, "center", ball.center);
    NumberEntry(section + "." + key, "radius", ball.radius);
    out_ << YAML::EndMap;
  }

  YAML::Emitter& out() { return out_; }

 private:
  YAML::Emitter out_;
  int n_;
};

void WritePlant(Writer& w, const Scenario& s) {
  const PlantConfig& p = s.plant;
  w.Key("plant");
  w.out() << YAML::BeginMap;
  w.Key("model");
  w.out() << ToString(p.model);
  if (p.model == PlantModel::kSpacecraft) {
    w.VectorEntry("plant", "inertia", p.inertia, 3);
    if (p.body_torque_max.size() > 0) {
      w.VectorEntry("plant", "body_torque_max", p.body_torque_max, 3);
    }
  } else {
    w.NumberEntry("plant", "mass", p.mass);
  }
  w.NumberEntry("plant", "damping", p.damping);
  if (p.disturbance.bound.size() > 0) {
    w.Key("disturbance");
    w.out() << YAML::Flow << YAML::BeginMap;
    w.VectorEntry("plant.disturbance", "bound", p.disturbance.bound);
    w.Key("seed");
    w.Whole(p.disturbance.seed);
    w.out() << YAML::EndMap;
  }
  w.VectorEntry("plant", "x0", p.x0);
  w.VectorEntry("plant", "v0", p.v0);
  w.out() << YAML::EndMap;
}

void WriteBounds(Writer& w, const PlantBounds& b) {
  w.Key("bounds");
  w.out() << YAML::BeginMap;
  w.VectorEntry("bounds", "tau_max", b.tau_max);
  w.NumberEntry("bounds", "m_lower", b.m_lower);
  w.NumberEntry("bounds", "m_i", b.m_i);
  w.VectorEntry("bounds", "d_max", b.d_max);
  w.VectorEntry("bounds", "vm_max", b.vm_max);
  if (b.domain_lower.size() > 0 || b.domain_upper.size() > 0) {
    w.Key("domain");
    w.out() << YAML::Flow << YAML::BeginMap;
    w.VectorEntry("bounds.domain", "min", b.domain_lower);
    w.VectorEntry("bounds.domain", "max", b.domain_upper);
    w.out() << YAML::EndMap;
  }
  w.out() << YAML::EndMap;
}

void WriteTask(Writer& w, const Scenario& s) {
  w.Key("task");
  w.out() << YAML::BeginMap;
  w.Ball("task", "initial", s.initial_set);
  w.Ball("task", "target", s.target_set);
  w.out() << YAML::EndMap;
}

void WriteTube(Writer& w, const TubeParameters& t) {
  w.Key("tube");
  w.out() << YAML::BeginMap;
  w.NumberEntry("tube", "k1", t.k1);
  w.NumberEntry("tube", "k2", t.k2);
  w.NumberEntry("tube", "k3", t.k3);
  w.NumberEntry("tube", "epsilon", t.epsilon);
  w.NumberEntry("tube", "acting_radius", t.acting_radius);
  w.NumberEntry("tube", "r_max", t.r_max);
  w.NumberEntry("tube", "r_min", t.r_min);
  w.NumberEntry("tube", "nu", t.nu);
  w.out() << YAML::EndMap;
}

void WriteController(Writer& w, const ControllerParameters& c) {
  w.Key("controller");
  w.out() << YAML::BeginMap;
  w.NumberEntry("controller", "v_max", c.v_max);
  w.NumberEntry("controller", "mu_v", c.mu_v);
  w.VectorEntry("controller", "p_v", c.p_v);
  w.VectorEntry("controller", "q_v", c.q_v);
  w.NumberEntry("controller", "psi_a", c.psi_a);
  w.out() << YAML::EndMap;
}

void WriteRtStt(Writer& w, const Scenario& s) {
  if (s.method != Method::kRtStt) return;
  if (!s.rt_stt) {
    throw std::invalid_argument("rt_stt: method is rt_stt but the scenario has no rt_stt block");
  }
  w.Key("rt_stt");
  w.out() << YAML::BeginMap;
  w.NumberEntry("rt_stt", "t_c", s.rt_stt->t_c);
  w.NumberEntry("rt_stt", "gain", s.rt_stt->gain);
  w.out() << YAML::EndMap;
}

void WriteObstacles(Writer& w, const ObstacleConfig& o) {
  w.Key("obstacles");
  w.out() << YAML::BeginMap;
  w.NumberEntry("obstacles", "speed_bound", o.speed_bound);
  if (!o.list.empty()) {
    w.Key("list");
    w.out() << YAML::BeginSeq;
    for (std::size_t i = 0; i < o.list.size(); ++i) {
      const std::string key = "obstacles.list[" + std::to_string(i) + "]";
      const ExplicitObstacle& e = o.list[i];
      w.out() << YAML::Flow << YAML::BeginMap;
      w.VectorEntry(key, "center", e.center);
      w.NumberEntry(key, "radius", e.radius);
      w.VectorEntry(key, "velocity", e.velocity);
      w.out() << YAML::EndMap;
    }
    w.out() << YAML::EndSeq;
  }
  if (o.random) {
    const RandomObstacles& r = *o.random;
    if (r.count < 0) {
      throw std::invalid_argument("obstacles.random.count: " + std::to_string(r.count) +
                                  " is negative");
    }
    w.Key("random");
    w.out() << YAML::Flow << YAML::BeginMap;
    w.Key("count");
    w.Whole(static_cast<std::uint64_t>(r.count));
    w.Key("seed");
    w.Whole(r.seed);
    Vec radius(2);
    radius << r.radius_min, r.radius_max;
    w.VectorEntry("obstacles.random", "radius", radius, 2);
    w.Key("region");
    w.out() << YAML::Flow << YAML::BeginMap;
    w.VectorEntry("obstacles.random.region", "min", r.region_min);
    w.VectorEntry("obstacles.random.region", "max", r.region_max);
    w.out() << YAML::EndMap;
    w.NumberEntry("obstacles.random", "min_gap", r.min_gap);
    w.NumberEntry("obstacles.random", "gap_horizon", r.gap_horizon);
    w.out() << YAML::EndMap;
  }
  w.NumberEntry("obstacles", "measurement_noise", o.measurement_noise);
  w.Key("measurement_seed");
  w.Whole(o.measurement_seed);
  w.out() << YAML::EndMap;
}

void WriteSim(Writer& w, const SimConfig& c) {
  w.Key("sim");
  w.out() << YAML::BeginMap;
  w.NumberEntry("sim", "dt", c.dt);
  w.NumberEntry("sim", "duration", c.duration);
  w.Key("clock");
  w.out() << ToString(c.clock);
  w.NumberEntry("sim", "settle_time", c.settle_time);
  w.out() << YAML::EndMap;
}

void WriteBridge(Writer& w, const Scenario::Bridge& b) {
  const DiffDriveParameters& r = b.robot;
  w.Key("bridge");
  w.out() << YAML::BeginMap;
  w.NumberEntry("bridge", "offset", r.offset);
  w.NumberEntry("bridge", "virtual_mass", r.virtual_mass);
  w.NumberEntry("bridge", "v_max", r.limits.v_max);
  w.NumberEntry("bridge", "omega_max", r.limits.omega_max);
  w.NumberEntry("bridge", "a_max", r.limits.a_max);
  w.NumberEntry("bridge", "alpha_max", r.limits.alpha_max);
  w.NumberEntry("bridge", "watchdog_time", r.watchdog_time);
  w.NumberEntry("bridge", "tracking_error_bound", r.tracking_error_bound);
  w.NumberEntry("bridge", "odom_jump", r.odom_jump);
  w.NumberEntry("bridge", "command_rate", b.command_rate_hz);
  w.out() << YAML::EndMap;
}

std::string CommentLines(const std::string& comment) {
  if (comment.empty()) return "";
  std::string text;
  std::size_t begin = 0;
  while (begin <= comment.size()) {
    std::size_t end = comment.find('\n', begin);
    if (end == std::string::npos) end = comment.size();
    const std::string line = comment.substr(begin, end - begin);
    text += line.empty() ? "#\n" : "# " + line + "\n";
    begin = end + 1;
  }
  return text;
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s, const std::string& comment) {
  if (s.dimension != 2 && s.dimension != 3) {
    throw std::invalid_argument("task.initial.center: dimension " + std::to_string(s.dimension) +
                                " is out of range: must be 2 or 3");
  }
  Writer w(s.dimension);
  w.out() << YAML::BeginMap;
  w.Key("name");
  if (NeedsQuotes(s.name)) w.out() << YAML::DoubleQuoted;
  w.out() << s.name;
  w.Key("method");
  w.out() << ToString(s.method);
  WritePlant(w, s);
  WriteBounds(w, s.bounds);
  WriteTask(w, s);
  WriteTube(w, s.tube);
  WriteController(w, s.controller);
  WriteRtStt(w, s);
  WriteObstacles(w, s.obstacles);
  WriteSim(w, s.sim);
  if (s.bridge) WriteBridge(w, *s.bridge);
  w.out() << YAML::EndMap;
  if (!w.out().good()) {
    throw std::logic_error("yaml-cpp emitter error: " + w.out().GetLastError());
  }
  return CommentLines(comment) + w.out().c_str() + "\n";
}

void SaveScenario(const Scenario& scenario, const std::string& path, const std::string& comment) {
  const std::string text = ScenarioToYaml(scenario, comment);
  // Written next to the target and renamed over it: a reader never sees half a file.
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + temporary + "'");
    out << text;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write '" + temporary + "': write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + ec.message());
  }
}

}  // namespace stt
