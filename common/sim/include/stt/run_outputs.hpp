// The files of a run's output folder (docs/RUN.md): trace.csv (one row per step unless
// decimated), obstacles.csv (true obstacles at a stated decimation) and summary.json. Shared by
// stt-sim and the distributed stack so both write byte-identical formats. Every write is checked:
// a full disk or a vanished folder is an error, never a silently short file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "stt/run.hpp"

namespace stt {

// A file opened for writing, closed by its destructor. write()/close() throw std::runtime_error
// naming the path and the system's reason when the bytes did not reach the file.
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile();  // closes without reporting; call close() to learn about a failed flush
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);
  void flush();
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* what, int error) const;
  // Each write() (one trace row) reaches the file whole: the stream's buffer is flushed before
  // a write that would not fit in it, so a killed process leaves complete rows only.
  static constexpr std::size_t kBufferBytes = 4096;
  std::filesystem::path path_;
  std::unique_ptr<char[]> buffer_;  // the stream's buffer; outlives file_ (closed in ~OutputFile)
  std::FILE* file_ = nullptr;
  std::size_t buffered_ = 0;  // bytes in it
};

// Writes `text` to `path` whole or not at all (a temporary file renamed over it), so a killed
// process never leaves a truncated document. Throws std::runtime_error naming the path.
void WriteFileWhole(const std::filesystem::path& path, std::string_view text);

// JSON helpers: numbers as JSON numbers (non-finite as null), vectors as arrays.
nlohmann::ordered_json JsonVec(const Vec& v);

class RunOutputWriter {
 public:
  // Creates the folder if needed and opens both CSV files; throws std::runtime_error naming the
  // path when it cannot.
  // `spacecraft_inertia` (kg m^2, the plant's J) non-empty: the trace also has the allocator's
  // body torque J T(x) J^-1 tau, columns tau_body0..2 (N m).
  RunOutputWriter(const std::string& directory, int dimension, OutputOptions options,
                  const Vec& spacecraft_inertia = Vec());

  void write_step(const StepRecord& record, const std::vector<Obstacle>& truth);
  // Flushes the CSV files and writes summary.json.
  void write_summary(const RunSummary& summary);
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  int n_;
  OutputOptions options_;
  Vec spacecraft_inertia_;
  OutputFile trace_;
  OutputFile obstacles_;
  std::string line_;  // reused row buffer
};

// The "certificate" block of summary.json (docs/RUN.md): the monitor's report, deterministic
// (no wall-clock value), so the stack's summary equals stt-sim's.
nlohmann::ordered_json CertificateToJson(const CertificateReport& certificate);

// summary.json as a document (keys of the contract first, then the extras, then the verdict).
nlohmann::ordered_json SummaryToJson(const RunSummary& summary, const OutputOptions& options);

}  // namespace stt
