#include "stt/dds/adapters.hpp"

#include <cmath>

#include "stt/dds/topics.hpp"

namespace stt::dds {
namespace {

namespace msg = stt_msgs::msg;

std::vector<double> ToSeq(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

msg::MessageHeader ToHeader(const Meta& meta) {
  msg::MessageHeader h;
  h.stamp_ns(meta.stamp_ns);
  h.seq(meta.seq);
  h.source_id(meta.source);
  return h;
}

Meta FromHeader(const msg::MessageHeader& h) { return Meta{h.stamp_ns(), h.seq(), h.source_id()}; }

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
  void header(const msg::MessageHeader& h) { require(h.seq() >= 0, "header.seq is negative"); }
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

const char* ToString(HealthState s) {
  switch (s) {
    case HealthState::kStarting:
      return "starting";
    case HealthState::kReady:
      return "ready";
    case HealthState::kRunning:
      return "running";
    case HealthState::kDegraded:
      return "degraded";
    case HealthState::kFault:
      return "fault";
    case HealthState::kStopping:
      return "stopping";
  }
  return "unknown";
}

std::int64_t TimeToNs(double t) { return std::llround(t * 1e9); }

// ---------------------------------------------------------------- outgoing

msg::PlantState ToMsg(const PlantState& s, const Meta& meta) {
  msg::PlantState m;
  m.header(ToHeader(meta));
  m.t(s.t);
  m.x(ToSeq(s.x));
  m.v(ToSeq(s.v));
  return m;
}

msg::ObstacleMeasurements ToMsg(const MeasurementBatch& b, const Meta& meta) {
  msg::ObstacleMeasurements m;
  m.header(ToHeader(meta));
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
  m.header(ToHeader(meta));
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
  m.header(ToHeader(meta));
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
  m.header(ToHeader(meta));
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
  m.header(ToHeader(meta));
  m.t(e.t);
  m.kind(static_cast<std::uint8_t>(e.kind));
  m.obstacle_id(e.obstacle_id);
  m.value(e.value);
  m.detail(e.detail);
  return m;
}

msg::RunControl ToMsg(const RunControlEvent& e, const Meta& meta) {
  msg::RunControl m;
  m.header(ToHeader(meta));
  m.t(e.t);
  m.kind(static_cast<std::uint8_t>(e.kind));
  m.detail(e.detail);
  return m;
}

msg::Health ToMsg(const HealthReport& h, const Meta& meta) {
  msg::Health m;
  m.header(ToHeader(meta));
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
  c.header(m.header());
  Received<PlantState> r{FromHeader(m.header()), {}};
  r.value.t = c.finite(m.t(), "t");
  r.value.x = c.vec(m.x(), n, "x");
  r.value.v = c.vec(m.v(), n, "v");
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<MeasurementBatch>> FromMsg(const msg::ObstacleMeasurements& m, int n,
                                                  DropCounter& drops) {
  Check c(kObstacleMeasurementsTopic);
  c.header(m.header());
  Received<MeasurementBatch> r{FromHeader(m.header()), {}};
  r.value.t = c.finite(m.t(), "t");
  r.value.measurements.reserve(m.measurements().size());
  for (const msg::ObstacleMeasurement& e : m.measurements()) {
    ObstacleMeasurement z;
    z.id = e.id();
    c.require(z.id >= 0, "measurements.id is negative");
    z.t = c.finite(e.t(), "measurements.t");
    z.position = c.vec(e.position(), n, "measurements.position");
    z.radius = c.positive(e.radius(), "measurements.radius");
    r.value.measurements.push_back(std::move(z));
  }
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<EstimateBatch>> FromMsg(const msg::ObstacleEstimates& m, int n,
                                               DropCounter& drops) {
  Check c(kObstacleEstimatesTopic);
  c.header(m.header());
  Received<EstimateBatch> r{FromHeader(m.header()), {}};
  r.value.t = c.finite(m.t(), "t");
  r.value.output.merges = m.merges();
  c.require(m.merges() >= 0, "merges is negative");
  r.value.output.estimates.reserve(m.estimates().size());
  for (const msg::ObstacleEstimate& e : m.estimates()) {
    Obstacle o;
    o.id = e.id();
    o.center = c.vec(e.center(), n, "estimates.center");
    o.velocity = c.vec(e.velocity(), n, "estimates.velocity");
    o.radius = c.positive(e.radius(), "estimates.radius");
    o.members = e.members();
    c.require(o.members >= 1, "estimates.members must be >= 1");
    r.value.output.estimates.push_back(std::move(o));
  }
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<TubeSample>> FromMsg(const msg::Tube& m, int n, DropCounter& drops) {
  Check c(kTubeTopic);
  c.header(m.header());
  Received<TubeSample> r{FromHeader(m.header()), {}};
  TubeSample& s = r.value;
  s.t = c.finite(m.t(), "t");
  s.center = c.vec(m.center(), n, "center");
  s.center_rate = c.vec(m.center_rate(), n, "center_rate");
  // r <= 0 is a usable (if alarming) tube: the controller brakes on it (kControlNonFiniteTube).
  s.radius = c.finite(m.radius(), "radius");
  s.radius_rate = c.finite(m.radius_rate(), "radius_rate");
  c.require(m.mode() == stt_msgs::msg::TUBE_MODE_GOAL || m.mode() == stt_msgs::msg::TUBE_MODE_AVOID,
            "mode " + std::to_string(m.mode()) + " is not a TUBE_MODE_*");
  s.mode = m.mode() == stt_msgs::msg::TUBE_MODE_AVOID ? TubeMode::kAvoid : TubeMode::kGoal;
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
  c.header(m.header());
  Received<CommandSample> r{FromHeader(m.header()), {}};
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
  c.header(m.header());
  Received<SimEvent> r{FromHeader(m.header()), {}};
  r.value.t = c.finite(m.t(), "t");
  c.require(m.kind() <= stt_msgs::msg::SIM_EVENT_RUN_ABORTED,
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
  c.header(m.header());
  Received<RunControlEvent> r{FromHeader(m.header()), {}};
  r.value.t = c.finite(m.t(), "t");
  c.require(m.kind() >= stt_msgs::msg::RUN_STARTED && m.kind() <= stt_msgs::msg::RUN_ABORTED,
            "kind " + std::to_string(m.kind()) + " is not a RUN_*");
  r.value.kind = static_cast<RunControlKind>(m.kind());
  r.value.detail = m.detail();
  if (!c.done(drops)) return std::nullopt;
  return r;
}

std::optional<Received<HealthReport>> FromMsg(const msg::Health& m, DropCounter& drops) {
  Check c(kHealthTopic);
  c.header(m.header());
  Received<HealthReport> r{FromHeader(m.header()), {}};
  HealthReport& h = r.value;
  h.node = m.node();
  c.require(!h.node.empty(), "node is empty");
  c.require(m.state() <= stt_msgs::msg::HEALTH_STOPPING,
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

}  // namespace stt::dds
