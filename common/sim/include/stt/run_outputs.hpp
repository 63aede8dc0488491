// Writers for a run's output folder, ARCHITECTURE.md "Outputs of a run": summary.json, trace.csv
// (one row per step unless decimated) and obstacles.csv (true obstacles at a stated decimation).
// Shared by stt-sim and the distributed stack so both write byte-identical formats.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "stt/closed_loop.hpp"

namespace stt {

struct OutputOptions {
  std::int64_t trace_every = 1;        // write every N-th step to trace.csv (1 = every step)
  std::int64_t obstacles_every = 100;  // write true obstacles every N-th step to obstacles.csv
};

class RunOutputWriter {
 public:
  // Creates the folder if needed and opens both CSV files; throws std::runtime_error naming the
  // path when it cannot.
  RunOutputWriter(const std::string& directory, int dimension, OutputOptions options);
  ~RunOutputWriter();
  RunOutputWriter(const RunOutputWriter&) = delete;
  RunOutputWriter& operator=(const RunOutputWriter&) = delete;

  void write_step(const StepRecord& record, const std::vector<Obstacle>& truth);
  // Writes summary.json (and flushes the CSV files).
  void write_summary(const RunSummary& summary);
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  int n_;
  OutputOptions options_;
  std::FILE* trace_ = nullptr;
  std::FILE* obstacles_ = nullptr;
};

// summary.json text (keys of the contract first, then the extras).
std::string SummaryToJson(const RunSummary& summary, const OutputOptions& options);

}  // namespace stt
