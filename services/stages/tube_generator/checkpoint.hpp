// The realtime tube generator's checkpoint of its last tube on kTubeCheckpointTopic (reliable,
// durability TRANSIENT with Fast DDS's SQLite persistence and a fixed persistence GUID; the writer
// keeps the last 2, see the profiles: XML profiles stt.tube_checkpoint.writer/reader). The file
// is per run: the writer's profile is given "dds.persistence.sqlite3.filename" here. A restarted
// generator's writer restores the rows from it, its own reliable TRANSIENT_LOCAL reader (KEEP_LAST
// 1) reads the newest back
// (read_back) and the tube resumes from it (stt::ResumeTube).
//
// The tube loop never blocks nor allocates for it: offer() hands the newest sample over with a
// try_lock (a sample that finds the lock taken is skipped, the next comes a loop later); a thread
// of its own, at normal (not SCHED_FIFO) priority, writes the newest one every period (the
// SQLite write costs tens of ms; docs/FAULTS.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "stt/dds/participant.hpp"
#include "stt/tube.hpp"
#include "stt/tube_resume.hpp"
#include "stt_msgs/msg/TubePubSubTypes.h"

namespace stt::dds {

// A checkpoint read back: the tube state it holds, or why there is none.
struct ReadBackCheckpoint {
  std::optional<stt::TubeState> state;  // t: the tube law's time (s since the run's start)
  // With a state: the plant time (s) of the run's start, the checkpoint's stamp (its plant
  // state's time) minus its tube time. A restart that has not heard run control's start takes it.
  std::optional<double> origin_s;
  std::string note;  // "" with a state; otherwise why none (no file, none in time, other run)
};

// The checkpoint options of the realtime tube generator.
struct CheckpointOptions {
  // --checkpoint-file: the SQLite file ("" = <out>/stt-tube-generator.checkpoint.db; without
  // --out no checkpoint). In the run's out folder by default: it belongs to that run (a later run
  // in a new folder never restores it; tmpfs would be shared by every run of the host) and the
  // write is off the tube loop's thread, so a disk's cost does not reach the loop.
  std::string file;
  double period_s = 0.1;    // --checkpoint-period: s between checkpoint writes
  double wait_s = 0.3;      // --checkpoint-wait: s the restarted generator waits for it
  double max_age_s = 10.0;  // --checkpoint-max-age: older (in the plant's time) is refused
};
void AddCheckpointOptions(CLI::App& app, CheckpointOptions& options);

class TubeCheckpoint {
 public:
  // Creates the persisted writer (file `file`, restored when it exists) and the read-back reader.
  // `run` names the run (the checkpoint's source_id carries it; read_back refuses another run's).
  // `period_s` > 0: the write period of the thread start() begins. Throws DdsError/ConfigError.
  TubeCheckpoint(Participant& participant, const std::string& file, std::string run,
                 double period_s, spdlog::logger& log);
  ~TubeCheckpoint();  // stops and joins the thread, logs the write cost
  TubeCheckpoint(const TubeCheckpoint&) = delete;
  TubeCheckpoint& operator=(const TubeCheckpoint&) = delete;

  // Before start(): the checkpoint the writer restored, waiting at most `wait_s` for it (none
  // without a file before this process). Dimension n (the adapter's check).
  ReadBackCheckpoint read_back(double wait_s, int n);
  // Starts the writer thread.
  void start();
  // Tube loop: the newest sample (seq and stamp of its plant state). Never blocks, never
  // allocates (TubeSample's vectors have fixed capacity).
  void offer(const stt::TubeSample& sample, std::int64_t seq, std::int64_t stamp_ns) noexcept;

  // The source_id of this run's checkpoints.
  const std::string& source_id() const { return source_id_; }

 private:
  struct Slot {
    stt::TubeSample sample;
    std::int64_t seq = 0;
    std::int64_t stamp_ns = 0;
  };
  void run_writer();

  spdlog::logger& log_;
  std::string file_;
  bool file_existed_ = false;  // before this process created the writer
  std::string source_id_;
  double period_s_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;  // owned by the participant
  std::unique_ptr<Reader<stt_msgs::msg::Tube, stt_msgs::msg::TubePubSubType>> reader_;

  std::mutex slot_mutex_;
  Slot slot_;                  // guarded by slot_mutex_
  bool fresh_ = false;         // guarded by slot_mutex_
  std::uint64_t skipped_ = 0;  // offers that found the lock taken (tube loop only)

  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  bool stop_ = false;  // guarded by stop_mutex_
  std::thread thread_;
  // Writer thread only.
  std::uint64_t writes_ = 0, failed_writes_ = 0;
  double write_s_total_ = 0.0, write_s_max_ = 0.0;
};

// The restart's log line: "resuming a run in progress at t = ... s from the checkpoint of t = ...
// s" with both centres, or "...: tube centre set to x" with why no checkpoint was used.
void LogResume(spdlog::logger& log, const stt::TubeResume& resume,
               const ReadBackCheckpoint& restored, double t_s);

// Realtime with a checkpoint file (the option's, else the out folder's): the checkpoint of run
// `run`, read back (into `restored`, waiting at most --checkpoint-wait) and its writer started.
// nullptr (restored.note says why) in lockstep or without a file.
std::unique_ptr<TubeCheckpoint> StartTubeCheckpoint(Participant& participant, bool realtime,
                                                    const std::string& out_dir,
                                                    const CheckpointOptions& options,
                                                    const std::string& run, int n,
                                                    ReadBackCheckpoint& restored,
                                                    spdlog::logger& log);

}  // namespace stt::dds
