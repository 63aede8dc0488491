#include "stt/run_outputs.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "stt/plant/spacecraft_allocation.hpp"

namespace stt {
namespace {

// Shortest text that reads back as the same double (std::to_chars), so traces compare exactly.
void AppendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

nlohmann::ordered_json JsonNumber(double value) {
  if (!std::isfinite(value)) return nullptr;  // JSON has no inf/NaN (e.g. no obstacles at all)
  return value;
}

std::filesystem::path CreatedFolder(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder " + directory + ": " + ec.message());
  }
  return std::filesystem::path(directory);
}

nlohmann::ordered_json ExtremeToJson(const CertificateExtreme& x, double ratio) {
  nlohmann::ordered_json j;
  j["observed"] = JsonNumber(x.observed);
  j["ratio"] = JsonNumber(ratio);
  j["t"] = x.samples > 0 ? JsonNumber(x.t) : nullptr;
  j["samples"] = x.samples;
  j["exceedances"] = x.exceedances;
  return j;
}

}  // namespace

OutputFile::OutputFile(std::filesystem::path path)
    : path_(std::move(path)), buffer_(new char[kBufferBytes]) {
  file_ = std::fopen(path_.c_str(), "w");
  if (file_ == nullptr) fail("cannot open", errno);
  // Our own buffer: with a null one glibc ignores the size and picks its own.
  if (std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes) != 0) fail("cannot buffer", errno);
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void OutputFile::fail(const char* what, int error) const {
  throw std::runtime_error(std::string(what) + " " + path_.string() + ": " +
                           std::error_code(error, std::generic_category()).message());
}

void OutputFile::write(std::string_view bytes) {
  if (file_ == nullptr) fail("write to closed file", EBADF);
  // Flush before a write that would not fit, so the stream never writes part of `bytes`.
  if (buffered_ + bytes.size() >= kBufferBytes) flush();
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    fail("cannot write", errno);
  }
  buffered_ += bytes.size();
}

void OutputFile::flush() {
  if (file_ != nullptr && std::fflush(file_) != 0) fail("cannot write", errno);
  buffered_ = 0;
}

void OutputFile::close() {
  if (file_ == nullptr) return;
  const bool flushed = std::fflush(file_) == 0;
  const int flush_error = errno;
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0 || !flushed) fail("cannot write", flushed ? errno : flush_error);
}

void WriteFileWhole(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    OutputFile out(partial);
    out.write(text);
    out.close();
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
}

nlohmann::ordered_json JsonVec(const Vec& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(JsonNumber(v[i]));
  return out;
}

RunOutputWriter::RunOutputWriter(const std::string& directory, int dimension, OutputOptions options,
                                 const Vec& spacecraft_inertia)
    : directory_(directory),
      n_(dimension),
      options_(options),
      spacecraft_inertia_(spacecraft_inertia),
      trace_(CreatedFolder(directory) / "trace.csv"),
      obstacles_(std::filesystem::path(directory) / "obstacles.csv") {
  if (options_.trace_every < 1 || options_.obstacles_every < 1) {
    throw std::invalid_argument("output decimation must be >= 1 step");
  }
  std::string header = "t";
  for (const char* prefix : {"x", "v", "c"}) {
    for (int i = 0; i < n_; ++i) header += "," + std::string(prefix) + std::to_string(i);
  }
  header += ",r";
  for (int i = 0; i < n_; ++i) header += ",tau" + std::to_string(i);
  header += ",e1,clearance,crowded,clamped";
  if (spacecraft_inertia_.size() > 0) header += ",tau_body0,tau_body1,tau_body2";
  header += "\n";
  trace_.write(header);
  std::string obstacle_header = "t,id";
  for (int i = 0; i < n_; ++i) obstacle_header += ",o" + std::to_string(i);
  obstacle_header += ",radius\n";
  obstacles_.write(obstacle_header);
  line_.reserve(256);
}

void RunOutputWriter::write_step(const StepRecord& r, const std::vector<Obstacle>& truth) {
  const double t = r.state.t;
  if (r.k % options_.trace_every == 0) {
    line_.clear();
    AppendNumber(line_, t);
    for (const Vec* v : {&r.state.x, &r.state.v, &r.tube.center}) {
      for (Eigen::Index i = 0; i < v->size(); ++i) {
        line_ += ',';
        AppendNumber(line_, (*v)[i]);
      }
    }
    line_ += ',';
    AppendNumber(line_, r.tube.radius);
    for (Eigen::Index i = 0; i < r.control.tau.size(); ++i) {
      line_ += ',';
      AppendNumber(line_, r.control.tau[i]);
    }
    line_ += ',';
    AppendNumber(line_, r.control.e1);
    line_ += ',';
    AppendNumber(line_, r.clearance);
    line_ += ',' + std::to_string(r.tube.crowded);
    line_ += r.tube.lambda_clamped ? ",1" : ",0";
    if (spacecraft_inertia_.size() > 0) {
      const Eigen::Vector3d body =
          plant::AllocatedBodyTorque(spacecraft_inertia_, r.state.x, r.control.tau);
      for (int i = 0; i < 3; ++i) {
        line_ += ',';
        AppendNumber(line_, body[i]);
      }
    }
    line_ += '\n';
    trace_.write(line_);
  }
  if (r.k % options_.obstacles_every == 0) {
    line_.clear();
    for (const Obstacle& o : truth) {
      AppendNumber(line_, t);
      line_ += ',' + std::to_string(o.id);
      for (Eigen::Index i = 0; i < o.center.size(); ++i) {
        line_ += ',';
        AppendNumber(line_, o.center[i]);
      }
      line_ += ',';
      AppendNumber(line_, o.radius);
      line_ += '\n';
    }
    obstacles_.write(line_);
  }
}

nlohmann::ordered_json CertificateToJson(const CertificateReport& c) {
  nlohmann::ordered_json j;
  j["certified"] = c.certified;
  j["relative_tolerance"] = c.relative_tolerance;
  j["outside_steps"] = c.outside_steps;
  j["tube_pairs"] = c.tube_pairs;
  j["reference_pairs"] = c.reference_pairs;
  j["flagged_pairs"] = c.flagged_pairs;
  j["held_samples"] = c.held_samples;
  for (const CertificateEntry& e : c.entries) {
    nlohmann::ordered_json entry;
    entry["observed"] = JsonNumber(e.inside.observed);
    entry["bound"] = JsonNumber(e.bound);
    entry["ratio"] = JsonNumber(e.ratio());
    entry["holds"] = e.holds();
    entry["kind"] = e.lower_bound ? "lower" : "upper";
    entry["judged"] = e.judged;
    entry["t"] = e.inside.samples > 0 ? JsonNumber(e.inside.t) : nullptr;
    entry["samples"] = e.inside.samples;
    entry["exceedances"] = e.inside.exceedances;
    if (!std::isnan(e.analytic)) {
      entry["analytic"] = JsonNumber(e.analytic);
      entry["analytic_ratio"] = JsonNumber(e.analytic / e.bound);
    }
    entry["outside"] = ExtremeToJson(e.outside, e.outside_ratio());
    j[ToString(e.quantity)] = std::move(entry);
  }
  // Spacecraft with plant.body_torque_max only: every other summary keeps its keys.
  if (c.body_torque.present) {
    const BodyTorqueCheck& b = c.body_torque;
    nlohmann::ordered_json entry;
    entry["observed"] = JsonVec(b.observed);
    entry["bound"] = JsonVec(b.bound);
    entry["limit"] = JsonVec(b.limit);
    entry["ratio"] = JsonNumber(b.ratio());
    entry["holds"] = b.holds();
    entry["t"] = b.samples > 0 ? JsonNumber(b.t) : nullptr;
    entry["samples"] = b.samples;
    entry["exceedances"] = b.exceedances;
    j["body_torque"] = std::move(entry);
  }
  // Scenarios with bounds.domain only.
  if (c.domain.present) {
    const DomainCheck& d = c.domain;
    auto box = [](const Vec& lower, const Vec& upper) {
      nlohmann::ordered_json b;
      b["min"] = JsonVec(lower);
      b["max"] = JsonVec(upper);
      return b;
    };
    nlohmann::ordered_json entry;
    entry["tube"] = box(d.tube_lower, d.tube_upper);
    entry["enclosure"] = box(d.enclosure_lower, d.enclosure_upper);
    entry["state"] = box(d.state_lower, d.state_upper);
    entry["domain"] = box(d.domain_lower, d.domain_upper);
    entry["holds"] = d.holds();
    entry["t"] = d.exceedances > 0 ? JsonNumber(d.t) : nullptr;
    entry["samples"] = d.samples;
    entry["exceedances"] = d.exceedances;
    j["domain"] = std::move(entry);
  }
  return j;
}

nlohmann::ordered_json SummaryToJson(const RunSummary& s, const OutputOptions& options) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["feasible"] = s.feasible;
  j["required_v"] = JsonNumber(s.required_v);
  j["v_max"] = JsonNumber(s.v_max);
  j["required_tau"] = JsonVec(s.required_tau);
  j["tau_max"] = JsonVec(s.tau_max);
  j["reached"] = s.reached;
  j["reach_time"] = s.reached ? JsonNumber(s.reach_time) : nullptr;
  j["max_tau_ratio"] = JsonNumber(s.max_tau_ratio);
  j["tube_exits"] = s.tube_exits;
  j["min_clearance"] = JsonNumber(s.min_clearance);
  j["collisions"] = s.collisions;
  j["max_funnel_ratio"] = JsonNumber(s.max_funnel_ratio);
  j["steps"] = s.steps;
  j["sim_time"] = JsonNumber(s.sim_time);
  j["wall_time"] = JsonNumber(s.wall_time);
  j["method"] = s.method;
  j["obstacle_merges"] = s.obstacle_merges;
  j["flagged_commands"] = s.flagged_commands;
  j["contact_steps"] = s.contact_steps;
  j["min_radius"] = JsonNumber(s.min_radius);
  j["merged_steps"] = s.merged_steps;
  j["crowded_steps"] = s.crowded_steps;
  j["clamped_steps"] = s.clamped_steps;
  j["certificate"] = CertificateToJson(s.certificate);
  j["trace_decimation"] = options.trace_every;
  j["obstacles_decimation"] = options.obstacles_every;
  j["task_met"] = s.outcome == RunOutcome::kTaskMet;
  j["outcome"] = ToString(s.outcome);
  j["exit_code"] = ExitCode(s.outcome);
  j["unmet"] = s.unmet;
  return j;
}

void RunOutputWriter::write_summary(const RunSummary& summary) {
  trace_.flush();
  obstacles_.flush();
  WriteFileWhole(std::filesystem::path(directory_) / "summary.json",
                 SummaryToJson(summary, options_).dump(2) + "\n");
}

}  // namespace stt
