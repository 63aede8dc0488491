// stt_dds_pingpong: raw Fast DDS latency with the stack's message types, transports and realtime
// QoS, as a baseline for the stack's sense-to-act latency (deploy/bench_latency.sh).
//
// The pinger (this process) starts the ponger as a child process (this binary with --role pong)
// so that, as in the stack, the two participants live in different processes and the samples go
// through the profile's transports (shared memory first) instead of Fast DDS's intra-process
// shortcut. The pinger publishes stt_msgs::msg::PlantState on rt/stt_bench/ping with the stack's
// plant_state realtime writer profile, at --rate-hz like the plant simulator; the ponger's
// listener answers each one at once with a stt_msgs::msg::Command on rt/stt_bench/pong (command
// realtime profiles), seq = the ping's seq and header.stamp = the ponger's steady_clock
// reception time. Both messages have the stack's size for n = --dim (same sequence lengths and
// source_id and frame_id strings). steady_clock is CLOCK_MONOTONIC, one clock for every process of
// the host, so the pinger computes:
//   rtt           pong received (listener) - ping handed to DataWriter::write
//   rtt/2         half of it
//   one-way ping  ponger reception - ping write  (what the stack's state hop costs)
//   one-way pong  pong reception - ponger reception (includes the ponger's write)
// Output: a table in us (mean, exact nearest-rank p50/p99, max) and, with --json FILE, the same
// figures as JSON. Not a ctest test.
//
// --delivery chooses how Fast DDS moves the samples between the two processes:
//   transport    (default) data-sharing off: the profile's transports (SHM first), as the stack's
//                messages go today (their types are unbounded, so Fast DDS's AUTO data-sharing
//                never applies to them);
//   datasharing  data-sharing ON (Fast DDS's same-host delivery through the writer's history in
//                shared memory, skipping the transport). It needs a bounded type, so the same
//                generated types are registered with is_bounded() = true: each sample then
//                occupies a fixed slot of the type's maximum serialized size (the generator's
//                bound, 100 elements per unbounded sequence); the bytes on the wire are the same.
//                Entity creation fails if Fast DDS cannot use data-sharing (e.g. with security).
// This is the evaluation of docs/BENCHMARKS.md "Data-sharing delivery": both figures in one run.
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "stt/cli_options.hpp"
#include "stt/dds/participant.hpp"
#include "stt/dds/service.hpp"
#include "stt/dds/topics.hpp"
#include "stt/run_outputs.hpp"
#include "stt_msgs/msg/CommandPubSubTypes.h"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = stt_msgs::msg;
using stt::dds::Participant;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

constexpr const char kPingTopic[] = "rt/stt_bench/ping";
constexpr const char kPongTopic[] = "rt/stt_bench/pong";
constexpr const char kPingWriter[] = "stt.plant_state.realtime.writer";
constexpr const char kPingReader[] = "stt.plant_state.realtime.reader";
constexpr const char kPongWriter[] = "stt.command.realtime.writer";
constexpr const char kPongReader[] = "stt.command.realtime.reader";

// The generated type, declared bounded so that data-sharing can carry it (see --delivery).
template <class PubSubType>
class DeclaredBounded final : public PubSubType {
 public:
  bool is_bounded() const override { return true; }
};

// The QoS of `profile` with data-sharing as --delivery asks.
template <class Qos>
Qos WithDelivery(Qos qos, const std::string& delivery) {
  if (delivery == "datasharing") {
    qos.data_sharing().on("");
  } else {
    qos.data_sharing().off();
  }
  return qos;
}

template <class PubSubType>
fdds::Topic* DeliveryTopic(Participant& p, const std::string& name, const std::string& delivery) {
  if (delivery == "datasharing")
    return p.topic(name, [] { return new DeclaredBounded<PubSubType>(); });
  return p.topic(name, [] { return new PubSubType(); });
}

// A writer with the profile's QoS and the delivery's data-sharing setting.
class DeliveryWriter final : public stt::dds::WriterEndpoint {
 public:
  DeliveryWriter(Participant& p, fdds::Topic* topic, const std::string& profile,
                 const std::string& delivery)
      : WriterEndpoint(
            "writer of " + topic->get_name() + " (profile " + profile + ", " + delivery + ")",
            p.create_writer(topic, WithDelivery(p.writer_qos(profile), delivery))) {}
  [[nodiscard]] bool write(void* sample) { return writer()->write(sample); }
};

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

struct Options {
  std::string profile = STT_DEFAULT_PROFILE;
  int domain = 94;
  std::string role = "ping";
  std::int64_t samples = 20000;
  std::int64_t warmup = 500;
  double rate_hz = 1000.0;
  int dim = 2;
  double match_timeout = 30.0;
  std::string delivery = "transport";
  std::string json;
};

// A reader with our own listener (the pinger's and the ponger's per-sample work runs on the DDS
// listener thread, as the stack's mailbox readers record their arrival time there).
class ListenedReader final : public stt::dds::Matchable {
 public:
  ListenedReader(Participant& p, fdds::Topic* topic, const std::string& profile,
                 const std::string& delivery, fdds::DataReaderListener* listener)
      : description_("reader of " + topic->get_name() + " (profile " + profile + ", " + delivery +
                     ")") {
    reader_ = p.create_reader(topic, WithDelivery(p.reader_qos(profile), delivery), listener);
  }
  ~ListenedReader() override { reader_->set_listener(nullptr); }
  ListenedReader(const ListenedReader&) = delete;
  ListenedReader& operator=(const ListenedReader&) = delete;
  int matched() const override {
    fdds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  const std::string& description() const override { return description_; }

 private:
  std::string description_;
  fdds::DataReader* reader_ = nullptr;
};

msg::PlantState MakePing(int dim) {
  msg::PlantState m;
  m.source_id(stt::dds::kPlantSimNode);
  m.header().frame_id(stt::dds::kWorldFrame);
  m.x(std::vector<double>(static_cast<std::size_t>(dim), 0.5));
  m.v(std::vector<double>(static_cast<std::size_t>(dim), 0.1));
  return m;
}

msg::Command MakePong(int dim) {
  const std::vector<double> z(static_cast<std::size_t>(dim), 0.25);
  msg::Command m;
  m.source_id(stt::dds::kControllerNode);
  m.header().frame_id(stt::dds::kWorldFrame);
  m.tau(z);
  m.v_r(z);
  m.e_v(z);
  m.rho_v(z);
  m.eps_v(z);
  return m;
}

// ------------------------------------------------------------------ ponger

class Ponger final : public fdds::DataReaderListener {
 public:
  Ponger(Participant& p, int dim, const std::string& delivery)
      : writer_(p, DeliveryTopic<msg::CommandPubSubType>(p, kPongTopic, delivery), kPongWriter,
                delivery),
        pong_(MakePong(dim)),
        reader_(p, DeliveryTopic<msg::PlantStatePubSubType>(p, kPingTopic, delivery), kPingReader,
                delivery, this) {}
  std::uint64_t answered() const { return answered_.load(); }

 private:
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&ping_, &info) == ReturnCode::RETCODE_OK) {
      const std::int64_t now = NowNs();
      if (!info.valid_data) continue;
      pong_.seq(ping_.seq());
      pong_.header().stamp(stt::dds::StampFromNs(now));
      pong_.t(ping_.t());
      if (writer_.write(&pong_)) ++answered_;  // a refused pong shows as a lost sample
    }
  }

  DeliveryWriter writer_;
  msg::PlantState ping_;
  msg::Command pong_;
  std::atomic<std::uint64_t> answered_{0};
  ListenedReader reader_;  // last: its listener uses the members above
};

int RunPong(const Options& o) {
  const pid_t parent = ::getppid();
  Participant p("stt-bench-pong", o.domain);
  Ponger ponger(p, o.dim, o.delivery);
  while (!stt::dds::StopRequested() && ::getppid() == parent) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::fprintf(stderr, "stt_dds_pingpong (pong): answered %llu pings\n",
               static_cast<unsigned long long>(ponger.answered()));
  return 0;
}

// ------------------------------------------------------------------ pinger

class Pinger final : public fdds::DataReaderListener {
 public:
  Pinger(Participant& p, std::size_t n, const std::string& delivery)
      : sent_(n), rtt_(n, -1), ping_way_(n, -1), pong_way_(n, -1) {
    for (auto& s : sent_) s.store(-1);
    reader_ = std::make_unique<ListenedReader>(
        p, DeliveryTopic<msg::CommandPubSubType>(p, kPongTopic, delivery), kPongReader, delivery,
        this);
  }
  ~Pinger() override { reader_.reset(); }
  Pinger(const Pinger&) = delete;
  Pinger& operator=(const Pinger&) = delete;

  const stt::dds::Matchable& reader() const { return *reader_; }
  void mark_sent(std::size_t seq, std::int64_t ns) { sent_[seq].store(ns); }
  std::uint64_t received() const { return received_.load(); }
  // Valid only after the listener has been detached (or no more pongs can come).
  const std::vector<std::int64_t>& rtt() const { return rtt_; }
  const std::vector<std::int64_t>& ping_way() const { return ping_way_; }
  const std::vector<std::int64_t>& pong_way() const { return pong_way_; }
  void detach() { reader_.reset(); }

 private:
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&pong_, &info) == ReturnCode::RETCODE_OK) {
      const std::int64_t now = NowNs();
      if (!info.valid_data) continue;
      const std::int64_t seq = pong_.seq();
      if (seq < 0 || static_cast<std::size_t>(seq) >= sent_.size()) continue;
      const auto i = static_cast<std::size_t>(seq);
      const std::int64_t sent = sent_[i].load();
      if (sent < 0 || rtt_[i] >= 0) continue;
      rtt_[i] = now - sent;
      const std::int64_t ponged = stt::dds::NsFromStamp(pong_.header().stamp());
      ping_way_[i] = ponged - sent;
      pong_way_[i] = now - ponged;
      ++received_;
    }
  }

  std::vector<std::atomic<std::int64_t>> sent_;
  std::vector<std::int64_t> rtt_, ping_way_, pong_way_;
  msg::Command pong_;
  std::atomic<std::uint64_t> received_{0};
  std::unique_ptr<ListenedReader> reader_;
};

struct Stats {
  std::size_t count = 0;
  double mean = 0, p50 = 0, p99 = 0, max = 0;  // us
  // Samples of at least one ping period: a stack at that rate would have taken its next step
  // before this answer came (the raw counterpart of a state the plant finds unanswered).
  std::size_t at_least_period = 0;
};

// Nearest-rank percentiles over the measured samples (index >= from), scaled by `scale`;
// `period_us` is the ping period.
Stats Summarize(const std::vector<std::int64_t>& v, std::size_t from, double scale,
                double period_us) {
  std::vector<double> x;
  for (std::size_t i = from; i < v.size(); ++i)
    if (v[i] >= 0) x.push_back(static_cast<double>(v[i]) * 1e-3 * scale);
  Stats s;
  s.count = x.size();
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  double sum = 0;
  for (double d : x) sum += d;
  s.mean = sum / static_cast<double>(x.size());
  auto rank = [&](double p) {
    auto r = static_cast<std::size_t>(std::ceil(p * static_cast<double>(x.size())));
    return x[std::min(std::max<std::size_t>(r, 1), x.size()) - 1];
  };
  s.p50 = rank(0.50);
  s.p99 = rank(0.99);
  s.max = x.back();
  s.at_least_period =
      static_cast<std::size_t>(x.end() - std::lower_bound(x.begin(), x.end(), period_us));
  return s;
}

pid_t SpawnPonger(const Options& o) {
  std::vector<std::string> args = {"stt_dds_pingpong",
                                   "--role",
                                   "pong",
                                   "--profile",
                                   o.profile,
                                   "--domain",
                                   std::to_string(o.domain),
                                   "--dim",
                                   std::to_string(o.dim),
                                   "--delivery",
                                   o.delivery};
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv("/proc/self/exe", argv.data());
    std::perror("stt_dds_pingpong: exec of the ponger failed");
    ::_exit(127);
  }
  return pid;
}

int RunPing(const Options& o) {
  const std::size_t n = static_cast<std::size_t>(o.warmup + o.samples);
  const pid_t child = SpawnPonger(o);
  if (child < 0) {
    std::perror("stt_dds_pingpong: fork");
    return 3;
  }
  int code = 0;
  {
    Participant p("stt-bench-ping", o.domain);
    DeliveryWriter writer(p, DeliveryTopic<msg::PlantStatePubSubType>(p, kPingTopic, o.delivery),
                          kPingWriter, o.delivery);
    Pinger pinger(p, n, o.delivery);
    const std::string unmatched = stt::dds::WaitForMatches({{&writer, 1}, {&pinger.reader(), 1}},
                                                           o.match_timeout, stt::dds::StopFlag());
    if (!unmatched.empty()) {
      std::fprintf(stderr, "stt_dds_pingpong: %s\n", unmatched.c_str());
      code = 3;
    } else {
      // Matching is reported per side; give the ponger's side a moment too.
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      msg::PlantState ping = MakePing(o.dim);
      const auto period = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / o.rate_hz));
      const auto start = Clock::now();
      for (std::size_t i = 0; i < n && !stt::dds::StopRequested(); ++i) {
        std::this_thread::sleep_until(start + static_cast<Clock::rep>(i) * period);
        ping.seq(static_cast<std::int64_t>(i));
        ping.header().stamp(stt::dds::StampFromNs(static_cast<std::int64_t>(i) * 1000000));
        ping.t(static_cast<double>(i) * 1e-3);
        const std::int64_t now = NowNs();
        pinger.mark_sent(i, now);
        static_cast<void>(writer.write(&ping));  // best effort: a refused ping shows as lost
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      pinger.detach();
      const auto w = static_cast<std::size_t>(o.warmup);
      const double period_us = 1e6 / o.rate_hz;
      const Stats half = Summarize(pinger.rtt(), w, 0.5, period_us);
      const Stats rtt = Summarize(pinger.rtt(), w, 1.0, period_us);
      const Stats ow_ping = Summarize(pinger.ping_way(), w, 1.0, period_us);
      const Stats ow_pong = Summarize(pinger.pong_way(), w, 1.0, period_us);
      const std::size_t ping_bytes = msg::PlantState::getCdrSerializedSize(ping) + 4;
      const std::size_t pong_bytes = msg::Command::getCdrSerializedSize(MakePong(o.dim)) + 4;
      std::printf(
          "stt_dds_pingpong: domain %d, profile %s, delivery %s, ping %s (%s) / pong %s (%s), "
          "n = %d: PlantState %zu B, Command %zu B (CDR incl. encapsulation); %lld samples at "
          "%.0f Hz after %lld warm-up, %zu answered, %zu lost\n",
          o.domain, o.profile.c_str(), o.delivery.c_str(), kPingWriter, kPingReader, kPongWriter,
          kPongReader, o.dim, ping_bytes, pong_bytes, static_cast<long long>(o.samples), o.rate_hz,
          static_cast<long long>(o.warmup), rtt.count,
          static_cast<std::size_t>(o.samples) - rtt.count);
      std::printf("round trips of at least one period (%.0f us): %zu of %zu\n", period_us,
                  rtt.at_least_period, rtt.count);
      std::printf("%-14s %8s %9s %9s %9s %9s\n", "metric", "count", "mean_us", "p50_us", "p99_us",
                  "max_us");
      const std::pair<const char*, const Stats*> rows[] = {
          {"rtt/2", &half}, {"one-way_ping", &ow_ping}, {"one-way_pong", &ow_pong}, {"rtt", &rtt}};
      for (const auto& [name, s] : rows) {
        std::printf("%-14s %8zu %9.1f %9.1f %9.1f %9.1f\n", name, s->count, s->mean, s->p50, s->p99,
                    s->max);
      }
      if (!o.json.empty()) {
        nlohmann::ordered_json j;
        j["domain"] = o.domain;
        j["delivery"] = o.delivery;
        j["samples"] = o.samples;
        j["rate_hz"] = o.rate_hz;
        j["ping_bytes"] = ping_bytes;
        j["pong_bytes"] = pong_bytes;
        j["answered"] = rtt.count;
        for (const auto& [name, s] : rows) {
          j[name] = {{"count", s->count}, {"mean", s->mean},
                     {"p50", s->p50},     {"p99", s->p99},
                     {"max", s->max},     {"at_least_period", s->at_least_period}};
        }
        stt::WriteFileWhole(o.json, j.dump(2) + "\n");
      }
      if (rtt.count == 0) code = 3;
    }
  }
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Fast DDS ping-pong with the stack's PlantState/Command types and realtime QoS"};
  app.add_option("--profile", o.profile, "Fast DDS XML profile file")->capture_default_str();
  stt::cli::AddChecked(app, "--domain", o.domain, "DDS domain id", CLI::Range(0, 232));
  app.add_option("--role", o.role, "ping (default; starts the ponger) or pong")
      ->check(CLI::IsMember({"ping", "pong"}));
  stt::cli::AddChecked(app, "--samples", o.samples, "measured round trips",
                       CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  stt::cli::AddChecked(app, "--warmup", o.warmup, "round trips discarded first",
                       CLI::Range(std::int64_t{0}, std::int64_t{1000000}));
  stt::cli::AddChecked(app, "--rate-hz", o.rate_hz, "ping rate", CLI::PositiveNumber);
  stt::cli::AddChecked(app, "--dim", o.dim,
                       "n: sequence lengths of the messages (the stack's dimension)",
                       CLI::Range(1, 3));
  app.add_option("--match-timeout", o.match_timeout, "s to wait for the ponger")
      ->capture_default_str();
  stt::cli::AddChecked(
      app, "--delivery", o.delivery,
      "transport (data-sharing off, the stack's case) or datasharing (data-sharing on, "
      "the types declared bounded)",
      CLI::IsMember({"transport", "datasharing"}));
  app.add_option("--json", o.json, "also write the figures to this JSON file");
  CLI11_PARSE(app, argc, argv);
  try {
    stt::dds::InstallStopHandlers();
    if (o.role == "pong") {
      stt::dds::LoadProfiles(o.profile, {kPongWriter}, {kPingReader});
      return RunPong(o);
    }
    stt::dds::LoadProfiles(o.profile, {kPingWriter}, {kPongReader});
    return RunPing(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stt_dds_pingpong: %s\n", e.what());
    return 3;
  }
}
