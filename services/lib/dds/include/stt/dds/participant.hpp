// Fast DDS entities of one process, created in order (profile -> participant -> publisher ->
// subscriber -> topics -> writers/readers), each step checked with an error that names the entity
// and the profile. QoS comes from XML profile names only. The participant owns everything:
// ~Participant runs delete_contained_entities() and deletes the participant.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <spdlog/spdlog.h>
#include "stt/dds/input_watch.hpp"

#include "stt/dds/realtime_buffer.hpp"
#include "stt/dds/topics.hpp"

namespace stt::dds {

// A bad profile file or profile name: nothing was created.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A DDS entity could not be created.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The profile file every process and tool loads unless told otherwise: $STT_DDS_PROFILE, else the
// repository's deploy/profiles/loopback.xml (the build's path).
std::string DefaultProfilePath();

// The file that holds every endpoint (data writer and data reader) QoS profile, loaded with
// every transport profile: $STT_DDS_ENDPOINT_PROFILE, else the repository's
// deploy/profiles/endpoints.xml (the build's path).
std::string EndpointProfilePath();

// Loads the endpoint QoS file (EndpointProfilePath) and the transport profile file `path` (the
// transports and the participant profile: --profile) into the participant factory, before any
// entity exists, and checks that `path` defines the participant profile kParticipantProfile and
// the endpoint file every profile in `writer_profiles` and `reader_profiles`. A transport file
// that defines an endpoint profile too is refused. Throws ConfigError naming the file and the
// missing or misplaced profile. Call once per process.
void LoadProfiles(const std::string& path, const std::vector<std::string>& writer_profiles,
                  const std::vector<std::string>& reader_profiles);

// What every participant of this process gets beyond its XML profile, set once by the service
// skeleton before the first participant exists (PrepareService).
struct ParticipantSetup {
  // The run's DDS partition: every publisher and subscriber joins it, so two stacks on one domain
  // never match ("" = the default partition). Chosen by deploy/launch.sh (--partition).
  std::string partition;
  // The tools that only read (stt-record, stt-topic) may listen in every partition at once
  // (--partition "*", kEveryPartition): their subscriber joins "*" (every named partition) and ""
  // (the default one). `partition` is then "".
  bool every_partition = false;
  // > 0: the participant's receive side holds this many messages that arrived while its receive
  // threads were not scheduled: the shared-memory port queue (Fast DDS's default: 512 messages)
  // and the UDP socket's receive buffer (kReceiveBytesPerMessage each; the kernel caps it at
  // net.core.rmem_max). stt-record sets it (--receive-queue): a best-effort sample that finds the
  // queue full is dropped. 0: the profile's.
  std::uint32_t receive_queue_messages = 0;
  // Tests only: >= 0 replaces the profile's transports by Fast DDS's test UDPv4 transport (UDP
  // only, 127.0.0.1 whitelisted) dropping this percentage of the DATA submessages it sends
  // (environment STT_DDS_LOSSY_UDP_DROP_PERCENT, 0..100). -1: the profile's transports.
  int lossy_udp_drop_percent = -1;
  // How long (s) a single-writer topic's reader waits without a sample of the writer it follows
  // before it follows the next one (the Reader's writer check): 1 s in lockstep; a realtime
  // service sets its --stale, the input age at which it already holds its safe behaviour, so a
  // restarted stage takes over as soon as the old one is stale (PrepareService).
  double writer_silence_s = 1.0;
};
// UDP receive buffer per message of ParticipantSetup::receive_queue_messages (the stack's samples
// are below 1 KiB; a larger one takes several).
inline constexpr std::uint32_t kReceiveBytesPerMessage = 1024;

// The --partition value of a reading tool that means "every partition and the default one".
inline constexpr const char* kEveryPartition = "*";

// Throws ConfigError for a partition with DDS wildcard characters (* ? [ ] \) or a drop
// percentage outside 0..100.
void CheckParticipantSetup(const ParticipantSetup& setup);
// CheckParticipantSetup, then the setup of every participant created after this call.
void SetParticipantSetup(const ParticipantSetup& setup);
const ParticipantSetup& GetParticipantSetup();
// STT_DDS_LOSSY_UDP_DROP_PERCENT as a percentage (-1 when unset); throws ConfigError naming the
// variable and its value when it is not an integer in 0..100.
int LossyDropPercentFromEnvironment();

// A single-writer topic's reader follows one writer: the first it hears from. A sample of
// another writer is rejected (counted, the first one logged) while the followed writer is
// alive; after ParticipantSetup::writer_silence_s without a sample from it, the next writer is
// followed instead (a restarted stage takes over). Health has several writers and is not checked.

class Participant {
 public:
  // Creates the participant from kParticipantProfile (named `name`) in `domain`, one publisher
  // and one subscriber, with the process's ParticipantSetup and security. `discovery` (the
  // tools': stt-record, stt-topic) hears every remote writer and reader discovered (no status
  // callbacks); it must outlive the participant. Throws DdsError.
  Participant(const std::string& name, int domain,
              eprosima::fastdds::dds::DomainParticipantListener* discovery = nullptr);
  // The same in `partition` instead of the run's: "" is the default partition, the one ROS 2
  // nodes use (the diff-drive bridge's robot side, rt/cmd_vel and rt/odom).
  Participant(const std::string& name, int domain, const std::string& partition,
              eprosima::fastdds::dds::DomainParticipantListener* discovery = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // Registers the type (once) and creates the topic (once per name).
  eprosima::fastdds::dds::Topic* topic(
      const std::string& name,
      const std::function<eprosima::fastdds::dds::TopicDataType*()>& make_type);
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic,
                                                    const std::string& profile);
  eprosima::fastdds::dds::DataReader* create_reader(
      eprosima::fastdds::dds::Topic* topic, const std::string& profile,
      eprosima::fastdds::dds::DataReaderListener* listener);
  // The tools' endpoints, whose QoS follows a discovered or recorded endpoint instead of a
  // profile. Throw DdsError.
  eprosima::fastdds::dds::DataWriter* create_writer(
      eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataWriterQos& qos);
  eprosima::fastdds::dds::DataReader* create_reader(
      eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* listener,
      const eprosima::fastdds::dds::StatusMask& mask = eprosima::fastdds::dds::StatusMask::all());
  // The QoS of writer profile `profile` (to adjust before create_writer(topic, qos), e.g. a
  // persistence file per run). Throws ConfigError for an unknown profile.
  eprosima::fastdds::dds::DataWriterQos writer_qos(const std::string& profile) const;
  // The same for reader profile `profile`.
  eprosima::fastdds::dds::DataReaderQos reader_qos(const std::string& profile) const;
  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// Something whose DDS matches can be awaited.
class Matchable {
 public:
  virtual ~Matchable() = default;
  virtual int matched() const = 0;
  virtual const std::string& description() const = 0;
  // Writers' match counts also include readers outside the stack (ServiceOptions::extra_readers).
  virtual bool is_writer() const { return false; }
};

// The generated PubSubType with a deserialize that never throws. The generated code catches only
// Fast CDR's NotEnoughMemoryException; malformed bytes from any participant on the domain make
// Fast CDR throw others (a BadParamException for a bad encapsulation header, a bad_alloc for a
// huge sequence length), which would terminate the process from a DDS thread. Here they refuse
// the sample (Fast DDS then drops it), counted per type in Failures().
template <class PubSubType>
class NoThrowType final : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool decoded = false;
    try {
      decoded = PubSubType::deserialize(payload, data);
    } catch (const std::exception&) {  // Fast CDR's exceptions derive from std::exception
      decoded = false;
    }
    if (!decoded) ++Failures();
    return decoded;
  }
  // Samples of this type refused by deserialize, in this process.
  static std::atomic<std::uint64_t>& Failures() {
    static std::atomic<std::uint64_t> failures{0};
    return failures;
  }
};

// A created DataWriter as a Matchable: what Writer and the benchmarks' writers share.
class WriterEndpoint : public Matchable {
 public:
  WriterEndpoint(std::string description, eprosima::fastdds::dds::DataWriter* writer)
      : description_(std::move(description)), writer_(writer) {}
  // Waits until every matched reliable reader acknowledged every sample written so far, at most
  // `seconds`; false on timeout.
  [[nodiscard]] bool wait_for_acknowledgments(double seconds) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int matched() const override {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  const std::string& description() const override { return description_; }
  bool is_writer() const override { return true; }

 protected:
  eprosima::fastdds::dds::DataWriter* writer() const { return writer_; }

 private:
  std::string description_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <class Msg, class PubSubType>
class Writer final : public WriterEndpoint {
 public:
  Writer(Participant& participant, const std::string& topic, const std::string& profile)
      : WriterEndpoint(
            "writer of " + topic + " (profile " + profile + ")",
            participant.create_writer(
                participant.topic(topic, [] { return new NoThrowType<PubSubType>(); }), profile)) {}
  // False when DDS refused the sample (e.g. a reliable writer blocked beyond max_blocking_time).
  [[nodiscard]] bool write(Msg& msg) { return writer()->write(&msg); }
};

// Latest-sample mailbox for the realtime loops: the DDS listener thread stores the newest sample
// with its arrival time in a RealtimeBuffer; the loop reads it without blocking or allocating.
template <class Msg>
struct Latest {
  Msg msg;
  std::chrono::steady_clock::time_point arrival;
  // Arrival of the first sample with the same header seq as `msg` (a realtime stage may send
  // several samples for one seq, e.g. the controller's 1 kHz commands for one plant state).
  std::chrono::steady_clock::time_point first_arrival;
  std::uint64_t count = 0;  // samples received so far (a new one when it changes)
};

// The seq of an stt_msgs message; 0 for a message without one (the ROS 2 standard types:
// Odometry and Twist carry no seq).
template <class M>
auto HeaderSeq(const M& m, int) -> decltype(static_cast<std::int64_t>(m.seq())) {
  return m.seq();
}
template <class M>
std::int64_t HeaderSeq(const M& /*m*/, long) {
  return 0;
}

template <class Msg, class PubSubType>
class Reader final : public Matchable, private eprosima::fastdds::dds::DataReaderListener {
 public:
  enum class Mode { kQueue, kMailbox };
  using Message = Msg;
  // Mailbox mode with `wake`: the listener notifies it after each new sample and on every
  // liveliness change of the matched writers (the realtime loop waits on it, never polls).
  // With `accept`: a sample it refuses (e.g. one its adapter drops) never reaches the mailbox
  // (or take()) and is counted in rejected(), so a writer of garbage cannot displace the newest
  // valid sample, however fast it publishes, nor become the followed writer. `accept` runs on
  // the thread that takes (the DDS listener thread in mailbox mode).
  // With `step`: after each new sample the listener thread runs the stage's step itself
  // (StepOnArrival::try_run, never waiting) and notifies `wake` only when it could not (the
  // loop's thread held the step): no thread hand-off on the sample's path. In mailbox mode the
  // listener has put the sample in the mailbox first; in queue mode the step takes it.
  Reader(Participant& participant, const std::string& topic, const std::string& profile, Mode mode,
         InputSignal* wake = nullptr, std::function<bool(const Msg&)> accept = nullptr,
         StepOnArrival* step = nullptr)
      : description_("reader of " + topic + " (profile " + profile + ")"),
        topic_(topic),
        mode_(mode),
        wake_(wake),
        step_(step),
        accept_(std::move(accept)),
        single_writer_(topic != kHealthTopic),
        writer_silence_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(GetParticipantSetup().writer_silence_s))) {
    eprosima::fastdds::dds::Topic* t =
        participant.topic(topic, [] { return new NoThrowType<PubSubType>(); });
    reader_ = participant.create_reader(t, profile,
                                        mode == Mode::kMailbox || step != nullptr ? this : nullptr);
  }
  ~Reader() override {
    if (reader_ != nullptr) reader_->set_listener(nullptr);
    if (rejected() > 0) {
      spdlog::warn(
          "{}: rejected {} samples ({} refused by the adapter, {} of writers other than the one it "
          "follows, {} undecodable of this type in this process)",
          description_, rejected(), rejected_by_accept_.load(), rejected_by_writer_.load(),
          NoThrowType<PubSubType>::Failures().load());
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Queue mode: takes the next valid sample; false when there is none.
  bool take(Msg& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data && accepted(out) && from_followed_writer(info)) return true;
    }
    return false;
  }
  // Queue mode: waits up to `seconds` for an unread sample.
  bool wait(double seconds) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(seconds));
  }
  // Mailbox mode, from one thread only: the newest sample that could be had without waiting
  // (nullptr before the first). Valid until the next latest(); never blocks, never allocates.
  const Latest<Msg>* latest() { return mailbox_.read(); }
  int matched() const override {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  std::uint64_t deadline_missed() const {
    eprosima::fastdds::dds::RequestedDeadlineMissedStatus status;
    reader_->get_requested_deadline_missed_status(status);
    return static_cast<std::uint64_t>(status.total_count);
  }
  // Liveliness (QoS: automatic, a lease of a few periods): true once a writer that was alive
  // lost it (killed, hung, or its host gone) and none is alive now; noticed within the lease.
  bool writer_lost() {
    eprosima::fastdds::dds::LivelinessChangedStatus status;
    reader_->get_liveliness_changed_status(status);
    if (status.alive_count > 0) ever_alive_ = true;
    return ever_alive_ && status.alive_count == 0;
  }
  // Matched writers alive / not alive now, and the requested lease (s) of the reader's QoS.
  struct LivelinessCounts {
    int alive = 0;
    int not_alive = 0;
    double lease_s = 0.0;
  };
  LivelinessCounts liveliness() const {
    eprosima::fastdds::dds::LivelinessChangedStatus status;
    reader_->get_liveliness_changed_status(status);
    const auto lease = reader_->get_qos().liveliness().lease_duration;
    return {status.alive_count, status.not_alive_count,
            static_cast<double>(lease.seconds) + 1e-9 * static_cast<double>(lease.nanosec)};
  }
  const std::string& description() const override { return description_; }
  const std::string& topic() const { return topic_; }
  // Every sample of this reader refused before the stage saw it (any thread): by `accept`
  // (adapter), by the writer check (another writer than the followed one), plus those of this
  // type that did not deserialize in this process. The stages add it to their `dropped`.
  std::uint64_t rejected() const {
    return rejected_by_accept_.load(std::memory_order_relaxed) +
           rejected_by_writer_.load(std::memory_order_relaxed) +
           NoThrowType<PubSubType>::Failures().load(std::memory_order_relaxed);
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader* /*reader*/,
      const eprosima::fastdds::dds::LivelinessChangedStatus& /*s*/) override {
    if (wake_ != nullptr) wake_->notify();
  }
  // The `accept` filter (adapter check), before the writer check so that garbage never becomes
  // the followed writer.
  bool accepted(const Msg& msg) {
    if (!accept_ || accept_(msg)) return true;
    rejected_by_accept_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  // The writer check (writer_silence_); called by the one thread that takes from this reader.
  bool from_followed_writer(const eprosima::fastdds::dds::SampleInfo& info) {
    if (!single_writer_) return true;
    const auto now = std::chrono::steady_clock::now();
    const eprosima::fastrtps::rtps::GUID_t& writer = info.sample_identity.writer_guid();
    if (!following_ || writer == followed_ || now - last_sample_ > writer_silence_) {
      if (following_ && writer != followed_) {
        spdlog::info(
            "{}: following writer {} (the previous one was silent for {} ms)", description_,
            GuidText(writer),
            std::chrono::duration_cast<std::chrono::milliseconds>(now - last_sample_).count());
      }
      following_ = true;
      followed_ = writer;
      last_sample_ = now;
      return true;
    }
    if (rejected_by_writer_.fetch_add(1, std::memory_order_relaxed) == 0) {
      spdlog::warn("{}: rejected a sample of writer {}, it follows writer {} (another stack?)",
                   description_, GuidText(writer), GuidText(followed_));
    }
    return false;
  }
  static std::string GuidText(const eprosima::fastrtps::rtps::GUID_t& guid) {
    std::ostringstream text;
    text << guid;
    return text.str();
  }
  // DDS listener thread: takes into its own scratch sample (the listener's allocations never
  // reach the control thread) and hands it over through the mailbox.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    if (mode_ == Mode::kQueue) {  // the step takes (queue mode has a listener only with a step)
      if (step_ != nullptr && step_->try_run()) return;
      if (wake_ != nullptr) wake_->notify();
      return;
    }
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&scratch_.msg, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data || !accepted(scratch_.msg) || !from_followed_writer(info)) continue;
      const auto now = std::chrono::steady_clock::now();
      const std::int64_t seq = HeaderSeq(scratch_.msg, 0);
      if (scratch_.count == 0 || seq != scratch_seq_) scratch_.first_arrival = now;
      scratch_seq_ = seq;
      scratch_.arrival = now;
      ++scratch_.count;
      mailbox_.write(scratch_);
      if (step_ != nullptr && step_->try_run()) continue;
      if (wake_ != nullptr) wake_->notify();
    }
  }

  std::string description_;
  std::string topic_;
  Mode mode_;
  InputSignal* wake_ = nullptr;
  StepOnArrival* step_ = nullptr;
  std::function<bool(const Msg&)> accept_;
  bool ever_alive_ = false;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Latest<Msg> scratch_;  // listener thread only
  std::int64_t scratch_seq_ = 0;
  RealtimeBuffer<Latest<Msg>> mailbox_;
  // Writer check state: the thread that takes only; the count is read by any.
  bool single_writer_;
  std::chrono::steady_clock::duration writer_silence_;
  bool following_ = false;
  eprosima::fastrtps::rtps::GUID_t followed_;
  std::chrono::steady_clock::time_point last_sample_;
  std::atomic<std::uint64_t> rejected_by_writer_{0};
  std::atomic<std::uint64_t> rejected_by_accept_{0};
};

// One endpoint and how many remote endpoints it must match before the process starts.
struct MatchRequirement {
  const Matchable* endpoint;
  int count;
};

// Waits until every endpoint has at least its count of matches, the stop flag is set, or the
// timeout passes. Returns "" on success, otherwise a description of what did not match.
std::string WaitForMatches(const std::vector<MatchRequirement>& requirements, double timeout_s,
                           const std::atomic<bool>& stop);

}  // namespace stt::dds
