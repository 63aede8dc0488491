#include "checkpoint.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <utility>

#include "stt/dds/adapters.hpp"
#include "stt/dds/topics.hpp"

namespace stt::dds {

namespace fdds = eprosima::fastdds::dds;
namespace msg = stt_msgs::msg;
using Clock = std::chrono::steady_clock;
// s the read-back waits for the second restored checkpoint once one is in.
constexpr double kReadBackSettleS = 0.05;

TubeCheckpoint::TubeCheckpoint(Participant& participant, const std::string& file, std::string run,
                               double period_s, spdlog::logger& log)
    : log_(log),
      file_(file),
      source_id_(std::string(kTubeGeneratorNode) + " run " + std::move(run)),
      period_s_(period_s) {
  if (!(period_s_ > 0.0)) throw ConfigError("--checkpoint-period must be > 0 s");
  file_existed_ = std::filesystem::exists(file_);
  fdds::Topic* topic = participant.topic(kTubeCheckpointTopic,
                                         [] { return new NoThrowType<msg::TubePubSubType>(); });
  // The profile holds everything but the file: the run's, so that another run never restores it.
  fdds::DataWriterQos qos =
      participant.writer_qos(QosProfileName(kTubeCheckpointTopic, true, Endpoint::kWriter));
  qos.properties().properties().emplace_back("dds.persistence.sqlite3.filename", file_);
  writer_ = participant.create_writer(topic, qos);
  reader_ = std::make_unique<Reader<msg::Tube, msg::TubePubSubType>>(
      participant, kTubeCheckpointTopic,
      QosProfileName(kTubeCheckpointTopic, true, Endpoint::kReader),
      Reader<msg::Tube, msg::TubePubSubType>::Mode::kQueue);
}

TubeCheckpoint::~TubeCheckpoint() {
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(stop_mutex_);
      stop_ = true;
    }
    stop_cv_.notify_all();
    thread_.join();
  }
  if (writes_ > 0) {
    log_.info(
        "checkpoints written: {} to {} (writer thread: mean {:.2f} ms, max {:.2f} ms per write; "
        "{} refused; {} samples skipped by the tube loop on a taken lock)",
        writes_, file_, 1e3 * write_s_total_ / static_cast<double>(writes_), 1e3 * write_s_max_,
        failed_writes_, skipped_);
  }
}

ReadBackCheckpoint TubeCheckpoint::read_back(double wait_s, int n) {
  ReadBackCheckpoint out;
  if (!file_existed_) {
    out.note = "no checkpoint file " + file_;
    return out;
  }
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  auto deadline = Clock::now() + seconds(wait_s);
  std::optional<Received<stt::TubeSample>> last;
  std::string other_source;
  DropCounter drops;
  msg::Tube m;
  // The writer keeps the last two checkpoints (KEEP_LAST 2: a kill between the removal of the
  // oldest row and the insertion of the new one still leaves one). Once a sample is in, a short
  // settle time lets the other arrive; the newest of this run wins.
  bool settling = false;
  for (;;) {
    while (reader_->take(m)) {
      auto v = FromMsg(m, n, drops);
      if (!v) continue;
      if (v->meta.source != source_id_) {
        other_source = v->meta.source;
      } else if (!last || v->value.t > last->value.t) {
        last = std::move(v);
      }
    }
    if (!settling && (last || !other_source.empty())) {
      settling = true;
      deadline = std::min(deadline, Clock::now() + seconds(kReadBackSettleS));
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) break;
    static_cast<void>(reader_->wait(left));
  }
  if (last) {
    out.state = stt::TubeState{last->value.t, last->value.center};
    out.origin_s = static_cast<double>(last->meta.stamp_ns) * 1e-9 - last->value.t;
  } else if (!other_source.empty()) {
    out.note = "checkpoint in " + file_ + " is of another run ('" + other_source +
               "', this run: '" + source_id_ + "')";
  } else if (drops.total() > 0) {
    out.note = "checkpoint in " + file_ + " refused: " + drops.last_reason();
  } else {
    out.note = fmt::format("no checkpoint read back from {} within {:.3f} s ({} writer matched)",
                           file_, wait_s, reader_->matched());
  }
  return out;
}

void TubeCheckpoint::start() {
  thread_ = std::thread([this] { run_writer(); });
}

void TubeCheckpoint::offer(const stt::TubeSample& sample, std::int64_t seq,
                           std::int64_t stamp_ns) noexcept {
  if (!slot_mutex_.try_lock()) {
    ++skipped_;
    return;
  }
  slot_.sample = sample;
  slot_.seq = seq;
  slot_.stamp_ns = stamp_ns;
  fresh_ = true;
  slot_mutex_.unlock();
}

void TubeCheckpoint::run_writer() {
  // The process may run SCHED_FIFO (--rt-priority; threads inherit it): this thread's SQLite
  // writes must not compete with the tube loop at its priority.
  sched_param normal{};
  normal.sched_priority = 0;
  static_cast<void>(pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal));
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s_));
  Slot taken;
  msg::Tube m;
  auto next = Clock::now();
  for (bool stopping = false; !stopping;) {
    {
      // On stop, the newest sample not yet written is written before the thread ends.
      std::unique_lock<std::mutex> lock(stop_mutex_);
      stopping = stop_cv_.wait_until(lock, next, [this] { return stop_; });
    }
    next += period;
    bool have = false;
    {
      std::lock_guard<std::mutex> lock(slot_mutex_);
      if (fresh_) {
        taken = slot_;
        fresh_ = false;
        have = true;
      }
    }
    if (!have) continue;
    m = ToMsg(taken.sample, Meta{taken.stamp_ns, taken.seq, source_id_});
    const auto t0 = Clock::now();
    const bool ok = writer_->write(&m);
    const double cost_s = std::chrono::duration<double>(Clock::now() - t0).count();
    ++writes_;
    write_s_total_ += cost_s;
    if (cost_s > write_s_max_) write_s_max_ = cost_s;
    if (!ok && failed_writes_++ == 0)
      log_.warn("checkpoint of t = {:.3f} s not written", taken.sample.t);
    // A slow write must not make the thread write back to back to catch up.
    if (next < Clock::now()) next = Clock::now() + period;
  }
}

namespace {
std::string VecText(const Vec& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    text += (i > 0 ? ", " : "") + fmt::format("{:.6f}", v[i]);
  }
  return text + "]";
}
}  // namespace

void LogResume(spdlog::logger& log, const stt::TubeResume& resume,
               const ReadBackCheckpoint& restored, double t_s) {
  if (resume.from_checkpoint) {
    log.warn(
        "resuming a run in progress at t = {:.3f} s from the checkpoint of t = {:.3f} s (centre "
        "{} advanced to {})",
        t_s, restored.state->t, VecText(restored.state->center), VecText(resume.state.center));
  } else {
    log.warn(
        "resuming a run in progress at t = {:.3f} s: tube centre set to x (checkpoint not "
        "used: {})",
        t_s, restored.state ? resume.refusal : restored.note);
  }
}

void AddCheckpointOptions(CLI::App& app, CheckpointOptions& o) {
  app.add_option("--checkpoint-file", o.file,
                 "realtime: SQLite file of the persisted tube checkpoint (default: "
                 "<out>/stt-tube-generator.checkpoint.db; none without --out)");
  app.add_option("--checkpoint-period", o.period_s,
                 "realtime: s between checkpoint writes (off the tube loop's thread)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--checkpoint-wait", o.wait_s,
                 "realtime: s a (re)started generator waits for its checkpoint to be read back")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--checkpoint-max-age", o.max_age_s,
                 "realtime: a checkpoint older than this (s of the plant's time) is refused")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::unique_ptr<TubeCheckpoint> StartTubeCheckpoint(Participant& participant, bool realtime,
                                                    const std::string& out_dir,
                                                    const CheckpointOptions& options,
                                                    const std::string& run, int n,
                                                    ReadBackCheckpoint& restored,
                                                    spdlog::logger& log) {
  restored = ReadBackCheckpoint{};
  if (!realtime) {
    restored.note = "lockstep: no checkpoint";
    return nullptr;
  }
  std::string file = options.file;
  if (file.empty() && !out_dir.empty()) {
    file = (std::filesystem::path(out_dir) / (std::string(kTubeGeneratorNode) + ".checkpoint.db"))
               .string();
  }
  if (file.empty()) {
    restored.note = "no checkpoint file (no --out, no --checkpoint-file)";
    log.warn("no tube checkpoint: neither --out nor --checkpoint-file given");
    return nullptr;
  }
  std::unique_ptr<TubeCheckpoint> checkpoint;
  try {
    checkpoint = std::make_unique<TubeCheckpoint>(participant, file, run, options.period_s, log);
  } catch (const DdsError& e) {
    // E.g. a file that cannot be created: the tube goes on without a checkpoint (a restart then
    // centres it on x), which is better than no tube.
    restored.note = std::string("checkpoint writer not created: ") + e.what();
    log.error("no tube checkpoint: {}", e.what());
    return nullptr;
  }
  restored = checkpoint->read_back(options.wait_s, n);
  checkpoint->start();
  log.info("tube checkpoint every {:.3f} s to {} ({})", options.period_s, file,
           restored.state ? "one of this run read back" : restored.note);
  return checkpoint;
}

}  // namespace stt::dds
