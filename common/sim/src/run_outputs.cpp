#include "stt/run_outputs.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace stt {
namespace {

// Shortest text that reads back as the same double (std::to_chars), so traces compare exactly.
void AppendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";  // JSON has no inf/NaN (e.g. no obstacles at all)
  std::string out;
  AppendNumber(out, value);
  return out;
}

std::string JsonVec(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += JsonNumber(v[i]);
  }
  return out + "]";
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::FILE* OpenOrThrow(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    throw std::runtime_error("cannot open " + path.string() + " for writing: " +
                             std::error_code(errno, std::generic_category()).message());
  }
  return f;
}

}  // namespace

RunOutputWriter::RunOutputWriter(const std::string& directory, int dimension, OutputOptions options)
    : directory_(directory), n_(dimension), options_(options) {
  if (options_.trace_every < 1 || options_.obstacles_every < 1) {
    throw std::invalid_argument("output decimation must be >= 1 step");
  }
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec)
    throw std::runtime_error("cannot create output folder " + directory_ + ": " + ec.message());
  const std::filesystem::path dir(directory_);
  trace_ = OpenOrThrow(dir / "trace.csv");
  obstacles_ = OpenOrThrow(dir / "obstacles.csv");
  std::string header = "t";
  for (const char* prefix : {"x", "v", "c"}) {
    for (int i = 0; i < n_; ++i) header += "," + std::string(prefix) + std::to_string(i);
  }
  header += ",r";
  for (int i = 0; i < n_; ++i) header += ",tau" + std::to_string(i);
  header += ",e1,clearance\n";
  std::fputs(header.c_str(), trace_);
  std::string obstacle_header = "t,id";
  for (int i = 0; i < n_; ++i) obstacle_header += ",o" + std::to_string(i);
  obstacle_header += ",radius\n";
  std::fputs(obstacle_header.c_str(), obstacles_);
}

RunOutputWriter::~RunOutputWriter() {
  if (trace_) std::fclose(trace_);
  if (obstacles_) std::fclose(obstacles_);
}

void RunOutputWriter::write_step(const StepRecord& r, const std::vector<Obstacle>& truth) {
  const double t = r.state.t;
  if (r.k % options_.trace_every == 0) {
    std::string line;
    line.reserve(256);
    AppendNumber(line, t);
    for (const Vec* v : {&r.state.x, &r.state.v, &r.tube.center}) {
      for (Eigen::Index i = 0; i < v->size(); ++i) {
        line += ',';
        AppendNumber(line, (*v)[i]);
      }
    }
    line += ',';
    AppendNumber(line, r.tube.radius);
    for (Eigen::Index i = 0; i < r.control.tau.size(); ++i) {
      line += ',';
      AppendNumber(line, r.control.tau[i]);
    }
    line += ',';
    AppendNumber(line, r.control.e1);
    line += ',';
    AppendNumber(line, r.clearance);
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), trace_);
  }
  if (r.k % options_.obstacles_every == 0) {
    std::string lines;
    for (const Obstacle& o : truth) {
      AppendNumber(lines, t);
      lines += ',' + std::to_string(o.id);
      for (Eigen::Index i = 0; i < o.center.size(); ++i) {
        lines += ',';
        AppendNumber(lines, o.center[i]);
      }
      lines += ',';
      AppendNumber(lines, o.radius);
      lines += '\n';
    }
    std::fwrite(lines.data(), 1, lines.size(), obstacles_);
  }
}

std::string SummaryToJson(const RunSummary& s, const OutputOptions& options) {
  std::ostringstream j;
  j << "{\n"
    << "  \"scenario\": " << JsonString(s.scenario) << ",\n"
    << "  \"feasible\": " << (s.feasible ? "true" : "false") << ",\n"
    << "  \"required_v\": " << JsonNumber(s.required_v) << ",\n"
    << "  \"v_max\": " << JsonNumber(s.v_max) << ",\n"
    << "  \"required_tau\": " << JsonVec(s.required_tau) << ",\n"
    << "  \"tau_max\": " << JsonVec(s.tau_max) << ",\n"
    << "  \"reached\": " << (s.reached ? "true" : "false") << ",\n"
    << "  \"reach_time\": " << (s.reached ? JsonNumber(s.reach_time) : "null") << ",\n"
    << "  \"max_tau_ratio\": " << JsonNumber(s.max_tau_ratio) << ",\n"
    << "  \"tube_exits\": " << s.tube_exits << ",\n"
    << "  \"min_clearance\": " << JsonNumber(s.min_clearance) << ",\n"
    << "  \"collisions\": " << s.collisions << ",\n"
    << "  \"max_funnel_ratio\": " << JsonNumber(s.max_funnel_ratio) << ",\n"
    << "  \"steps\": " << s.steps << ",\n"
    << "  \"sim_time\": " << JsonNumber(s.sim_time) << ",\n"
    << "  \"wall_time\": " << JsonNumber(s.wall_time) << ",\n"
    << "  \"method\": " << JsonString(s.method) << ",\n"
    << "  \"obstacle_merges\": " << s.obstacle_merges << ",\n"
    << "  \"flagged_commands\": " << s.flagged_commands << ",\n"
    << "  \"contact_steps\": " << s.contact_steps << ",\n"
    << "  \"min_radius\": " << JsonNumber(s.min_radius) << ",\n"
    << "  \"trace_decimation\": " << options.trace_every << ",\n"
    << "  \"obstacles_decimation\": " << options.obstacles_every << "\n"
    << "}\n";
  return j.str();
}

void RunOutputWriter::write_summary(const RunSummary& summary) {
  std::fflush(trace_);
  std::fflush(obstacles_);
  const std::filesystem::path path = std::filesystem::path(directory_) / "summary.json";
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing");
  out << SummaryToJson(summary, options_);
}

}  // namespace stt
