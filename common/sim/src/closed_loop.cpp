#include "stt/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stt/plant/plant.hpp"
#include "stt/rt_stt.hpp"

namespace stt {
namespace {

// Error flags (as opposed to the informative outside-tube/outside-funnel ones).
constexpr std::uint32_t kErrorFlags =
    kControlNonFiniteState | kControlNonFiniteTube | kControlDimensionMismatch | kControlStaleInput;

bool Inside(const Ball& ball, const Vec& x) { return (x - ball.center).norm() <= ball.radius; }

// splitmix64: a counter-based generator, so a draw depends only on its key, never on how many
// draws came before (the plant simulator and stt-sim must agree bit for bit).
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double UnitOpen(std::uint64_t bits) {  // uniform in (0, 1)
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double StandardNormal(std::uint64_t key) {
  const double u1 = UnitOpen(Mix(key));
  const double u2 = UnitOpen(Mix(key ^ 0xD1B54A32D192ED03ull));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace

SummaryAccumulator::SummaryAccumulator(const Scenario& scenario, const FeasibilityReport& report)
    : target_(scenario.target_set), dt_(scenario.sim.dt) {
  s_.scenario = scenario.name;
  s_.method = ToString(scenario.method);
  s_.feasible = report.feasible();
  s_.required_v = report.required_v;
  s_.v_max = scenario.controller.v_max;
  s_.required_tau = report.required_tau;
  s_.tau_max = scenario.controller.tau_max;
  s_.min_clearance = std::numeric_limits<double>::infinity();
  s_.min_radius = std::numeric_limits<double>::infinity();
}

void SummaryAccumulator::add(const StepRecord& r) {
  const double t = r.state.t;
  ++s_.steps;
  s_.sim_time = t;
  for (Eigen::Index i = 0; i < r.control.tau.size(); ++i) {
    s_.max_tau_ratio = std::max(s_.max_tau_ratio, std::fabs(r.control.tau[i]) / s_.tau_max[i]);
  }
  if (r.control.eps_v.size() > 0) {
    s_.max_funnel_ratio = std::max(s_.max_funnel_ratio, r.control.eps_v.cwiseAbs().maxCoeff());
  }
  if (!(r.tube.center.size() == r.state.x.size() &&
        (r.state.x - r.tube.center).norm() <= r.tube.radius)) {
    ++s_.tube_exits;
  }
  s_.min_clearance = std::min(s_.min_clearance, r.clearance);
  if (r.clearance <= 0.0) ++s_.collisions;
  if (r.contact) ++s_.contact_steps;
  s_.min_radius = std::min(s_.min_radius, r.tube.radius);
  s_.obstacle_merges += r.tube.merges;
  if (r.control.flags & kErrorFlags) ++s_.flagged_commands;

  const bool inside = Inside(target_, r.state.x);
  if (inside && !in_target_) entered_target_at_ = t;
  in_target_ = inside;
}

RunSummary SummaryAccumulator::finish(double wall_time_s) const {
  RunSummary out = s_;
  out.wall_time = wall_time_s;
  out.reached = in_target_;
  out.reach_time = in_target_ ? entered_target_at_ : -1.0;
  return out;
}

SettleDetector::SettleDetector(const Scenario& scenario)
    : target_(scenario.target_set), settle_time_(scenario.sim.settle_time) {}

bool SettleDetector::update(const StepRecord& r) {
  const double t = r.state.t;
  if (Inside(target_, r.state.x) && r.tube.reached) {
    if (since_ < 0.0) since_ = t;
    return t - since_ >= settle_time_;
  }
  since_ = -1.0;
  return false;
}

std::unique_ptr<TubeLaw> MakeTubeLaw(const Scenario& s) {
  if (s.method == Method::kRtStt) {
    if (!s.rt_stt) throw std::invalid_argument("rt_stt: required with method rt_stt");
    return std::make_unique<RtSttTubeGenerator>(s.tube, *s.rt_stt);
  }
  return std::make_unique<TubeGenerator>(s.tube);
}

std::unique_ptr<ControlLaw> MakeControlLaw(const Scenario& s) {
  if (s.method == Method::kRtStt) {
    if (!s.rt_stt) throw std::invalid_argument("rt_stt: required with method rt_stt");
    return std::make_unique<RtSttController>(s.controller, *s.rt_stt);
  }
  return std::make_unique<InputConstrainedController>(s.controller);
}

TrackerParameters TrackerParametersFromScenario(const Scenario& s) {
  TrackerParameters p;
  p.position_noise = s.obstacles.measurement_noise;
  // Obstacles move at constant velocity; a small process noise keeps the filter responsive to
  // the bounded accelerations a real obstacle may have.
  p.acceleration_noise = 0.01;
  p.sigma_inflation = 3.0;
  p.speed_bound = s.obstacles.speed_bound;
  // No merging in the tracker: the tube generator merges the sets acting on its centre, and a
  // global merge of every pair closer than 2 r_a cascades (see FindActingUnsafeSet).
  p.acting_radius = 0.0;
  return p;
}

std::vector<Obstacle> TrueObstaclesAt(const std::vector<Obstacle>& initial, double t) {
  std::vector<Obstacle> out = initial;
  for (Obstacle& o : out) o.center = o.center + t * o.velocity;
  return out;
}

std::vector<ObstacleMeasurement> MeasureObstacles(const std::vector<Obstacle>& truth, double t,
                                                  std::int64_t k, double sigma,
                                                  std::uint64_t seed) {
  std::vector<ObstacleMeasurement> out;
  out.reserve(truth.size());
  for (const Obstacle& o : truth) {
    ObstacleMeasurement m;
    m.id = o.id;
    m.t = t;
    m.radius = o.radius;
    m.position = o.center;
    if (sigma > 0.0) {
      for (Eigen::Index i = 0; i < o.center.size(); ++i) {
        const std::uint64_t key =
            Mix(Mix(Mix(seed) ^ static_cast<std::uint64_t>(k)) ^
                (static_cast<std::uint64_t>(o.id) << 2 | static_cast<std::uint64_t>(i)));
        m.position[i] += sigma * StandardNormal(key);
      }
    }
    out.push_back(m);
  }
  return out;
}

double Clearance(const Vec& x, const std::vector<Obstacle>& truth) {
  double out = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : truth) out = std::min(out, (x - o.center).norm() - o.radius);
  return out;
}

RunSummary RunClosedLoop(const Scenario& scenario, const FeasibilityReport& report,
                         const ClosedLoopCallbacks& callbacks) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = scenario.sim.dt;
  const std::int64_t last_step =
      static_cast<std::int64_t>(std::ceil(scenario.sim.duration / dt - 1e-9));
  const std::int64_t progress_every = std::max<std::int64_t>(1, last_step / 100);

  const std::unique_ptr<TubeLaw> tube_law = MakeTubeLaw(scenario);
  const std::unique_ptr<ControlLaw> control_law = MakeControlLaw(scenario);
  const ObstacleTracker tracker(scenario.dimension, TrackerParametersFromScenario(scenario));
  const std::unique_ptr<plant::Plant> plant = plant::MakePlant(scenario.plant, scenario.dimension);
  const std::vector<Obstacle> initial = InitialObstacles(scenario);

  SummaryAccumulator summary(scenario, report);
  SettleDetector settle(scenario);
  TrackerState tracks;
  TubeState tube_state = tube_law->initial_state();
  std::vector<Ball> balls(initial.size());

  // Lockstep order (ARCHITECTURE.md): measure -> track -> tube -> control -> record -> step.
  for (std::int64_t k = 0;; ++k) {
    const double t = StepTime(k, dt);
    const std::vector<Obstacle> truth = TrueObstaclesAt(initial, t);
    tracks =
        tracker.update(tracks, MeasureObstacles(truth, t, k, scenario.obstacles.measurement_noise,
                                                scenario.obstacles.measurement_seed));
    const TrackerOutput estimates = tracker.estimates(tracks, t);

    tube_state.t = t;
    StepRecord record;
    record.k = k;
    record.tube = tube_law->evaluate(tube_state, estimates.estimates);
    record.tube.merges += estimates.merges;
    record.state = plant->state();
    record.state.t = t;
    record.control = control_law->compute(record.state, record.tube);
    record.clearance = Clearance(record.state.x, truth);
    for (std::size_t j = 0; j < truth.size(); ++j)
      balls[j] = Ball{truth[j].center, truth[j].radius};
    record.contact = plant->in_contact(balls);

    summary.add(record);
    if (callbacks.on_step) callbacks.on_step(record, truth);
    if (callbacks.on_progress && k % progress_every == 0) {
      callbacks.on_progress(static_cast<double>(k) / static_cast<double>(last_step), record);
    }
    if (settle.update(record) || k >= last_step) break;

    plant->step(record.control.tau, dt);
    tube_state = tube_law->advance(tube_state, record.tube, dt);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary.finish(wall);
}

}  // namespace stt
