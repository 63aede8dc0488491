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

#include "scenario_keys.hpp"

namespace stt {
namespace {

using params::Parameter;
using scenario_keys::Applies;
using scenario_keys::Binding;
using scenario_keys::BindingOf;
using scenario_keys::Value;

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

// Walks the parameter table and writes every key the scenario has, in table order, reaching
// each value through its binding (scenario_keys.hpp): the top-level sections as blocks, the
// sections within them as one-line flow maps.
class Writer {
 public:
  explicit Writer(int dimension) : n_(dimension) {}

  // The keys of section `schema` (table key; "" = the document) of the map at `path` (the dotted
  // path for messages), for entry `index` of the list the section is in (0 elsewhere).
  void Section(const std::string& schema, const std::string& path, const Scenario& s,
               std::size_t index) {
    for (const Parameter* p : params::Children(schema)) {
      const Binding& b = BindingOf(p->key);
      if (b.applies != nullptr && b.applies(s).kind == Applies::Kind::kRefused) continue;
      const std::string name = params::LastComponent(p->key);
      const std::string key_path = path.empty() ? name : path + "." + name;
      switch (p->type) {
        case params::Type::kSection:
          if (b.present != nullptr && !b.present(s)) {
            if (b.applies != nullptr && b.applies(s).kind == Applies::Kind::kRequired) {
              throw std::invalid_argument(key_path + ": required " + b.applies(s).why +
                                          " but the scenario has none");
            }
            continue;
          }
          Key(name);
          if (!schema.empty()) out_ << YAML::Flow;
          out_ << YAML::BeginMap;
          Section(p->key, key_path, s, index);
          out_ << YAML::EndMap;
          break;
        case params::Type::kSectionList: {
          const std::size_t entries = b.size(s);
          if (entries == 0) continue;  // optional: none
          Key(name);
          out_ << YAML::BeginSeq;
          for (std::size_t i = 0; i < entries; ++i) {
            out_ << YAML::Flow << YAML::BeginMap;
            Section(std::string(p->key) + "[]", key_path + "[" + std::to_string(i) + "]", s, i);
            out_ << YAML::EndMap;
          }
          out_ << YAML::EndSeq;
          break;
        }
        default:
          Leaf(*p, key_path, b.get(s, index));
      }
    }
  }

  YAML::Emitter& out() { return out_; }

 private:
  void Key(const std::string& key) { out_ << YAML::Key << key << YAML::Value; }

  void Leaf(const Parameter& p, const std::string& key, const Value& value) {
    switch (p.type) {
      case params::Type::kNumber:
        Key(params::LastComponent(key));
        out_ << NumberText(std::get<double>(value), key);
        return;
      case params::Type::kVector: {
        const Vec& v = std::get<Vec>(value);
        // An optional vector the scenario does not state (plant.body_torque_max) is empty.
        if (p.presence == params::Presence::kOptional && *p.default_text != '[' && v.size() == 0) {
          return;
        }
        Key(params::LastComponent(key));
        Vector(p, key, v);
        return;
      }
      case params::Type::kWholeNumber:
        Key(params::LastComponent(key));
        out_ << WholeText(std::get<std::uint64_t>(value));
        return;
      case params::Type::kString:
        Key(params::LastComponent(key));
        if (NeedsQuotes(std::get<std::string>(value))) out_ << YAML::DoubleQuoted;
        out_ << std::get<std::string>(value);
        return;
      case params::Type::kEnum:
        Key(params::LastComponent(key));
        out_ << std::get<std::string>(value);
        return;
      case params::Type::kSection:
      case params::Type::kSectionList:
        break;
    }
    throw std::logic_error("scenario writer: " + key + " is no leaf");
  }

  // A vector of the table's length (the dimension unless it says 2 or 3) as a flow list.
  void Vector(const Parameter& p, const std::string& key, const Vec& v) {
    const int length = p.length == params::Length::kTwo     ? 2
                       : p.length == params::Length::kThree ? 3
                                                            : n_;
    if (v.size() != length) {
      throw std::invalid_argument(key + ": has " + std::to_string(v.size()) +
                                  " entries, expected " + std::to_string(length));
    }
    out_ << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      out_ << NumberText(v(i), key + "[" + std::to_string(i) + "]");
    }
    out_ << YAML::EndSeq;
  }

  YAML::Emitter out_;
  int n_;
};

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
  w.Section("", "", s, 0);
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
