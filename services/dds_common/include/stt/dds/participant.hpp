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
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "stt/dds/realtime_buffer.hpp"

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

// Loads the XML profile file into the participant factory (before any entity exists) and checks
// that it defines the participant profile kParticipantProfile and every endpoint profile in
// `endpoint_profiles` (writer or reader profile names). Throws ConfigError naming the file and
// the missing profile. Call once per process.
void LoadProfiles(const std::string& path, const std::vector<std::string>& writer_profiles,
                  const std::vector<std::string>& reader_profiles);

class Participant {
 public:
  // Creates the participant from kParticipantProfile (named `name`) in `domain`, one publisher
  // and one subscriber. Throws DdsError.
  Participant(const std::string& name, int domain);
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

template <class Msg, class PubSubType>
class Writer final : public Matchable {
 public:
  Writer(Participant& participant, const std::string& topic, const std::string& profile)
      : description_("writer of " + topic + " (profile " + profile + ")") {
    eprosima::fastdds::dds::Topic* t =
        participant.topic(topic, [] { return new NoThrowType<PubSubType>(); });
    writer_ = participant.create_writer(t, profile);
  }
  // False when DDS refused the sample (e.g. a reliable writer blocked beyond max_blocking_time).
  [[nodiscard]] bool write(Msg& msg) { return writer_->write(&msg); }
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

 private:
  std::string description_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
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

template <class Msg, class PubSubType>
class Reader final : public Matchable, private eprosima::fastdds::dds::DataReaderListener {
 public:
  enum class Mode { kQueue, kMailbox };
  using Message = Msg;
  // Mailbox mode with `accept`: a sample it refuses (e.g. one its adapter drops) never reaches
  // the mailbox and is counted in rejected(), so a writer of garbage cannot displace the newest
  // valid sample, however fast it publishes. `accept` runs on the DDS listener thread.
  Reader(Participant& participant, const std::string& topic, const std::string& profile, Mode mode,
         std::function<bool(const Msg&)> accept = nullptr)
      : description_("reader of " + topic + " (profile " + profile + ")"),
        topic_(topic),
        mode_(mode),
        accept_(std::move(accept)) {
    eprosima::fastdds::dds::Topic* t =
        participant.topic(topic, [] { return new NoThrowType<PubSubType>(); });
    reader_ = participant.create_reader(t, profile, mode == Mode::kMailbox ? this : nullptr);
  }
  ~Reader() override {
    if (reader_ != nullptr) reader_->set_listener(nullptr);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Queue mode: takes the next valid sample; false when there is none.
  bool take(Msg& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) return true;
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
  const std::string& description() const override { return description_; }
  const std::string& topic() const { return topic_; }
  // Mailbox mode: samples `accept` refused so far, plus (any mode) those of this type that did
  // not deserialize in this process.
  std::uint64_t rejected() const {
    return rejected_.load() + NoThrowType<PubSubType>::Failures().load();
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  // DDS listener thread: takes into its own scratch sample (the listener's allocations never
  // reach the control thread) and hands it over through the mailbox.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&scratch_.msg, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (accept_ && !accept_(scratch_.msg)) {
        ++rejected_;
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      const std::int64_t seq = scratch_.msg.header().seq();
      if (scratch_.count == 0 || seq != scratch_seq_) scratch_.first_arrival = now;
      scratch_seq_ = seq;
      scratch_.arrival = now;
      ++scratch_.count;
      mailbox_.write(scratch_);
    }
  }

  std::string description_;
  std::string topic_;
  Mode mode_;
  std::function<bool(const Msg&)> accept_;
  std::atomic<std::uint64_t> rejected_{0};
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Latest<Msg> scratch_;  // listener thread only
  std::int64_t scratch_seq_ = 0;
  RealtimeBuffer<Latest<Msg>> mailbox_;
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
