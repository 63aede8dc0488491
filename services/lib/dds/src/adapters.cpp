#include "stt/dds/adapters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "stt/dds/topics.hpp"

namespace stt::dds {
namespace {

namespace msg = stt_msgs::msg;

std::vector<double> ToSeq(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

constexpr std::int64_t kNsPerSecond = 1000000000;

// Header, seq and source_id of an outgoing message (every message has the three).
template <class Message>
void SetHeader(Message& m, const Meta& meta, const char* frame_id) {
  m.header().stamp(StampFromNs(meta.stamp_ns));
  m.header().frame_id(frame_id);
  m.seq(meta.seq);
  m.source_id(meta.source);
}

// Collects the first problem of a message; converts sequences to Vec.
class Check {
 public:
  explicit Check(const char* topic) : topic_(topic) {}

  Vec vec(const std::vector<double>& seq, int n, const char* field) {
    Vec out;
    if (!ok()) return out;
    if (static_cast<int>(seq.size()) != n) {
      fail(std::string(field) + " has " + std::to_string(seq.size()) + " entries, expected " +
           std::to_string(n));
      return out;
    }
    out.resize(n);
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(seq[static_cast<std::size_t>(i)])) {
        fail(std::string(field) + "[" + std::to_string(i) + "] is not finite");
        return out;
      }
      out[i] = seq[static_cast<std::size_t>(i)];
    }
    return out;
  }
  // A diagnostic vector: empty or of length n, finite.
  Vec optional_vec(const std::vector<double>& seq, int n, const char* field) {
    if (seq.empty()) return Vec();
    return vec(seq, n, field);
  }
  double finite(double value, const char* field) {
    if (ok() && !std::isfinite(value)) fail(std::string(field) + " is not finite");
    return value;
  }
  // Finite with |value| <= bound.
  double bounded(double value, double bound, const char* field) {
    if (ok() && !(std::abs(value) <= bound)) {
      fail(std::string(field) + " = " + std::to_string(value) + " is beyond +-" +
           std::to_string(bound));
    }
    return value;
  }
  double positive(double value, const char* field) {
    if (ok() && !(std::isfinite(value) && value > 0.0)) fail(std::string(field) + " must be > 0");
    return value;
  }
  double not_nan(double value, const char* field) {
    if (ok() && std::isnan(value)) fail(std::string(field) + " is NaN");
    return value;
  }
  void require(bool condition, const std::string& what) {
    if (ok() && !condition) fail(what);
  }
  // Checks header, seq and frame_id; returns the header's fields (stamp 0 when invalid).
  template <class Message>
  Meta header(const Message& m, const char* frame_id) {
    Meta meta{0, m.seq(), m.source_id()};
    require(m.seq() >= 0, "seq is negative");
    require(m.header().frame_id() == frame_id,
            "header.frame_id is \"" + m.header().frame_id() + "\", expected \"" + frame_id + "\"");
    try {
      meta.stamp_ns = NsFromStamp(m.header().stamp());
    } catch (const std::out_of_range& e) {
      require(false, std::string("header.stamp: ") + e.what());
    }
    return meta;
  }
  bool ok() const { return error_.empty(); }
  // True when the message is usable; otherwise counts the drop.
  bool done(DropCounter& drops) const {
    if (ok()) return true;
    drops.drop(topic_, error_);
    return false;
  }

 private:
  void fail(std::string why) { error_ = std::move(why); }
  const char* topic_;
  std::string error_;
};

}  // namespace

void DropCounter::drop(const std::string& topic, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = topic + ": " + reason;
  ++total_;
}

std::string DropCounter::last_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_;
}

const char* ToString(HealthState s) { return NameOf(kHealthStateNames, s, "unknown"); }

std::int64_t TimeToNs(double t) {
  // The bound is checked in double before llround, whose overflow would be undefined.
  constexpr double kMaxSeconds = static_cast<double>(kMaxStampSeconds) + 1.0;
  if (!(std::isfinite(t) && t >= 0.0 && t < kMaxSeconds)) {
    throw std::out_of_range("time " + std::to_string(t) + " s is outside [0, " +
                            std::to_string(kMaxStampSeconds + 1) + ") s");
  }
  return std::min<std::int64_t>(std::llround(t * 1e9), (kMaxStampSeconds + 1) * kNsPerSecond - 1);
}

builtin_interfaces::msg::Time StampFromNs(std::int64_t ns) {
  if (ns < 0 || ns / kNsPerSecond > kMaxStampSeconds) {
    throw std::out_of_range("stamp " + std::to_string(ns) + " ns is outside [0, " +
                            std::to_string(kMaxStampSeconds) + "] s");
  }
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<std::int32_t>(ns / kNsPerSecond));
  stamp.nanosec(static_cast<std::uint32_t>(ns % kNsPerSecond));
  return stamp;
}

std::int64_t NsFromStamp(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.sec() < 0 || stamp.nanosec() >= kNsPerSecond) {
    throw std::out_of_range("stamp sec " + std::to_string(stamp.sec()) + ", nanosec " +
                            std::to_string(stamp.nanosec()) +
                            " is not a time >= 0 with nanosec in [0, 1e9)");
  }
  return static_cast<std::int64_t>(stamp.sec()) * kNsPerSecond + stamp.nanosec();
}

// ---------------------------------------------------------------- outgoing

msg::PlantState ToMsg(const PlantState& s, const Meta& meta) {
  msg::PlantState m;
  SetHeader(m, meta, kWorldFrame);
  m.t(s.t);
  m.x(ToSeq(s.x));
  m.v(ToSeq(s.v));
  return m;
}

msg::ObstacleMeasurements ToMsg(const MeasurementBatch& b, const Meta& meta) {
  msg::ObstacleMeasurements m;
  SetHeader(m, meta, kWorldFrame);
  m.t(b.t);
  m.measurements().reserve(b.measurements.size());
  for (const ObstacleMeasurement& z : b.measurements) {
    msg::ObstacleMeasurement e;
    e.id(z.id);
    e.t(z.t);
    e.position(ToSeq(z.position));
    e.radius(z.radius);
    m.measurements().push_back(std::move(e));
  }
  return m;
}

msg::ObstacleEstimates ToMsg(const EstimateBatch& b, const Meta& meta) {
  msg::ObstacleEstimates m;
  SetHeader(m, meta, kWorldFrame);
  m.t(b.t);
  m.merges(b.output.merges);
  m.estimates().reserve(b.output.estimates.size());
  for (const Obstacle& o : b.output.estimates) {
    msg::ObstacleEstimate e;
    e.id(o.id);
    e.center(ToSeq(o.center));
    e.velocity(ToSeq(o.velocity));
    e.radius(o.radius);
    e.members(o.members);
    m.estimates().push_back(std::move(e));
  }
  return m;
}

msg::Tube ToMsg(const TubeSample& s, const Meta& meta) {
  msg::Tube m;
  SetHeader(m, meta, kWorldFrame);
  m.t(s.t);
  m.center(ToSeq(s.center));
  m.center_rate(ToSeq(s.center_rate));
  m.radius(s.radius);
  m.radius_rate(s.radius_rate);
  m.mode(static_cast<std::uint8_t>(s.mode));
  m.nearest_obstacle(s.nearest_obstacle);
  m.nearest_distance(s.nearest_distance);
  m.reached(s.reached);
  m.merges(s.merges);
  m.acting_sets(s.acting_sets);
  m.crowded(s.crowded);
  m.lambda_clamped(s.lambda_clamped);
  return m;
}

msg::Command ToMsg(const CommandSample& c, const Meta& meta) {
  msg::Command m;
  SetHeader(m, meta, kWorldFrame);
  m.t(c.t);
  m.tau(ToSeq(c.control.tau));
  m.e1(c.control.e1);
  m.v_r(ToSeq(c.control.v_r));
  m.e_v(ToSeq(c.control.e_v));
  m.rho_v(ToSeq(c.control.rho_v));
  m.eps_v(ToSeq(c.control.eps_v));
  m.flags(c.control.flags);
  return m;
}

msg::SimEvent ToMsg(const SimEvent& e, const Meta& meta) {
  msg::SimEvent m;
  SetHeader(m, meta, kNoFrame);
  m.t(e.t);
  m.kind(static_cast<std::uint8_t>(e.kind));
  m.obstacle_id(e.obstacle_id);
  m.value(e.value);
  m.detail(e.detail);
  return m;
}

msg::RunControl ToMsg(const RunControlEvent& e, const Meta& meta) {
  msg::RunControl m;
  SetHeader(m, meta, kNoFrame);
  m.t(e.t);
  m.kind(static_cast<std::uint8_t>(e.kind));
  m.detail(e.detail);
  return m;
}

nav_msgs::msg::Odometry ToMsg(const OdometrySample& s) {
  nav_msgs::msg::Odometry m;
  m.header().stamp(StampFromNs(TimeToNs(s.t)));
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.pose().pose().position().x(s.pose.x);
  m.pose().pose().position().y(s.pose.y);
  m.pose().pose().orientation().z(std::sin(s.pose.theta / 2));
  m.pose().pose().orientation().w(std::cos(s.pose.theta / 2));
  m.twist().twist().linear().x(s.twist.v);
  m.twist().twist().angular().z(s.twist.omega);
  return m;
}

geometry_msgs::msg::Twist ToMsg(const UnicycleTwist& t) {
  geometry_msgs::msg::Twist m;
  m.linear().x(t.v);
  m.angular().z(t.omega);
  return m;
}

msg::Health ToMsg(const HealthReport& h, const Meta& meta) {
  msg::Health m;
  SetHeader(m, meta, kNoFrame);
  m.node(h.node);
  m.state(static_cast<std::uint8_t>(h.state));
  m.processed(h.processed);
  m.dropped(h.dropped);
  m.stale(h.stale);
  m.deadline_missed(h.deadline_missed);
  m.flags(h.flags);
  m.input_age(h.input_age);
  m.detail(h.detail);
  return m;
}

// ---------------------------------------------------------------- incoming

std::optional<Received<PlantState>> FromMsg(const msg::PlantState& m, int n, DropCounter& drops) {
  Check c(kPlantStateTopic);
  Received<PlantState> r{c.header(m, kWorldFrame), {}};
  r.value.t = c.finite(m.t(), "t");
  r.value.x = c.vec(m.x(), n, "x");
  r.value.v = c.vec(m.v(), n, "v");
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<MeasurementBatch>> FromMsg(const msg::ObstacleMeasurements& m, int n,
                                                  DropCounter& drops) {
  Check c(kObstacleMeasurementsTopic);
  Received<MeasurementBatch> r{c.header(m, kWorldFrame), {}};
  r.value.t = c.bounded(m.t(), kTrackerMaxMagnitude, "t");
  r.value.measurements.reserve(m.measurements().size());
  for (const msg::ObstacleMeasurement& e : m.measurements()) {
    ObstacleMeasurement z;
    z.id = e.id();
    c.require(z.id >= 0, "measurements.id is negative");
    // Bounded as the tracker requires (kTrackerMaxMagnitude): it rejects larger values too, but
    // here the whole batch is refused and counted with its reason.
    z.t = c.bounded(e.t(), kTrackerMaxMagnitude, "measurements.t");
    z.position = c.vec(e.position(), n, "measurements.position");
    for (Eigen::Index i = 0; i < z.position.size(); ++i) {
      c.bounded(z.position[i], kTrackerMaxMagnitude, "measurements.position");
    }
    z.radius = c.positive(e.radius(), "measurements.radius");
    c.bounded(z.radius, kTrackerMaxMagnitude, "measurements.radius");
    r.value.measurements.push_back(std::move(z));
  }
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<EstimateBatch>> FromMsg(const msg::ObstacleEstimates& m, int n,
                                               DropCounter& drops) {
  Check c(kObstacleEstimatesTopic);
  Received<EstimateBatch> r{c.header(m, kWorldFrame), {}};
  r.value.t = c.finite(m.t(), "t");
  r.value.output.merges = m.merges();
  c.require(m.merges() >= 0, "merges is negative");
  r.value.output.estimates.reserve(m.estimates().size());
  std::int64_t members_total = 0;  // original obstacles in the batch: the merges' sums stay below
  for (const msg::ObstacleEstimate& e : m.estimates()) {
    Obstacle o;
    o.id = e.id();
    o.center = c.vec(e.center(), n, "estimates.center");
    o.velocity = c.vec(e.velocity(), n, "estimates.velocity");
    o.radius = c.positive(e.radius(), "estimates.radius");
    o.members = e.members();
    c.require(o.members >= 1, "estimates.members must be >= 1");
    members_total += o.members;
    c.require(members_total <= std::numeric_limits<std::int32_t>::max(),
              "estimates.members total " + std::to_string(members_total) +
                  " exceeds 2147483647 (the batch's count of original obstacles is int32)");
    r.value.output.estimates.push_back(std::move(o));
  }
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<TubeSample>> FromMsg(const msg::Tube& m, int n, DropCounter& drops) {
  Check c(kTubeTopic);
  Received<TubeSample> r{c.header(m, kWorldFrame), {}};
  TubeSample& s = r.value;
  s.t = c.finite(m.t(), "t");
  s.center = c.vec(m.center(), n, "center");
  s.center_rate = c.vec(m.center_rate(), n, "center_rate");
  // r <= 0 is a usable (if alarming) tube: the controller brakes on it (kControlNonFiniteTube).
  s.radius = c.finite(m.radius(), "radius");
  s.radius_rate = c.finite(m.radius_rate(), "radius_rate");
  c.require(m.mode() == msg::Tube_Constants::TUBE_MODE_GOAL ||
                m.mode() == msg::Tube_Constants::TUBE_MODE_AVOID,
            "mode " + std::to_string(m.mode()) + " is not a TUBE_MODE_*");
  s.mode = m.mode() == msg::Tube_Constants::TUBE_MODE_AVOID ? TubeMode::kAvoid : TubeMode::kGoal;
  s.nearest_obstacle = m.nearest_obstacle();
  s.nearest_distance = c.not_nan(m.nearest_distance(), "nearest_distance");  // +inf: none
  s.reached = m.reached();
  s.merges = m.merges();
  c.require(m.acting_sets() >= 0 && m.crowded() >= 0, "negative acting_sets or crowded count");
  s.acting_sets = m.acting_sets();
  s.crowded = m.crowded();
  s.lambda_clamped = m.lambda_clamped();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<CommandSample>> FromMsg(const msg::Command& m, int n, DropCounter& drops) {
  Check c(kCommandTopic);
  Received<CommandSample> r{c.header(m, kWorldFrame), {}};
  ControlOutput& u = r.value.control;
  r.value.t = c.finite(m.t(), "t");
  u.tau = c.vec(m.tau(), n, "tau");
  u.e1 = c.not_nan(m.e1(), "e1");
  u.v_r = c.optional_vec(m.v_r(), n, "v_r");
  u.e_v = c.optional_vec(m.e_v(), n, "e_v");
  u.rho_v = c.optional_vec(m.rho_v(), n, "rho_v");
  u.eps_v = c.optional_vec(m.eps_v(), n, "eps_v");
  u.flags = m.flags();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<SimEvent>> FromMsg(const msg::SimEvent& m, DropCounter& drops) {
  Check c(kSimEventsTopic);
  Received<SimEvent> r{c.header(m, kNoFrame), {}};
  r.value.t = c.finite(m.t(), "t");
  c.require(m.kind() <= msg::SimEvent_Constants::SIM_EVENT_RUN_ABORTED,
            "kind " + std::to_string(m.kind()) + " is not a SIM_EVENT_*");
  r.value.kind = static_cast<SimEventKind>(m.kind());
  r.value.obstacle_id = m.obstacle_id();
  r.value.value = c.not_nan(m.value(), "value");
  r.value.detail = m.detail();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<RunControlEvent>> FromMsg(const msg::RunControl& m, DropCounter& drops) {
  Check c(kRunControlTopic);
  Received<RunControlEvent> r{c.header(m, kNoFrame), {}};
  r.value.t = c.finite(m.t(), "t");
  c.require(m.kind() >= msg::RunControl_Constants::RUN_STARTED &&
                m.kind() <= msg::RunControl_Constants::RUN_ABORTED,
            "kind " + std::to_string(m.kind()) + " is not a RUN_*");
  r.value.kind = static_cast<RunControlKind>(m.kind());
  r.value.detail = m.detail();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<HealthReport>> FromMsg(const msg::Health& m, DropCounter& drops) {
  Check c(kHealthTopic);
  Received<HealthReport> r{c.header(m, kNoFrame), {}};
  HealthReport& h = r.value;
  h.node = m.node();
  c.require(!h.node.empty(), "node is empty");
  c.require(m.state() <= msg::Health_Constants::HEALTH_STOPPING,
            "state " + std::to_string(m.state()) + " is not a HEALTH_*");
  h.state = static_cast<HealthState>(m.state());
  h.processed = m.processed();
  h.dropped = m.dropped();
  h.stale = m.stale();
  h.deadline_missed = m.deadline_missed();
  h.flags = m.flags();
  h.input_age = c.not_nan(m.input_age(), "input_age");  // +inf: never received
  h.detail = m.detail();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

OdometrySample OdometryFromMsg(const nav_msgs::msg::Odometry& m) {
  const auto& q = m.pose().pose().orientation();
  OdometrySample s;
  s.t = static_cast<double>(m.header().stamp().sec()) +
        static_cast<double>(m.header().stamp().nanosec()) * 1e-9;
  s.pose = UnicyclePose{m.pose().pose().position().x(), m.pose().pose().position().y(),
                        std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                                   1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()))};
  s.twist = UnicycleTwist{m.twist().twist().linear().x(), m.twist().twist().angular().z()};
  return s;
}

UnicycleTwist TwistFromMsg(const geometry_msgs::msg::Twist& m) {
  return UnicycleTwist{m.linear().x(), m.angular().z()};
}

}  // namespace stt::dds
