#include "bridge.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "stt/input_bound.hpp"

namespace stt::dds {

DiffDriveBridge::DiffDriveBridge(const Scenario& scenario, const ServiceOptions& o,
                                 const BridgeOptions& opt, spdlog::logger& log)
    : scenario_(scenario),
      o_(o),
      opt_(opt),
      log_(log),
      robot_(scenario.bridge->robot),
      tau_max_(scenario.bounds.tau_max),
      dt_(1.0 / scenario.bridge->command_rate_hz),
      max_point_speed_(MaxPointSpeed(robot_.limits, robot_.offset)),
      participant_(kDiffDriveBridgeNode, o.domain),
      robot_side_(kDiffDriveBridgeNode, o.domain, ""),
      odom_(robot_side_, kOdomTopic, QosProfileName(kOdomTopic, true, Endpoint::kReader),
            decltype(odom_)::Mode::kMailbox),
      commands_(participant_, kCommandTopic, QosProfileName(kCommandTopic, true, Endpoint::kReader),
                decltype(commands_)::Mode::kMailbox),
      tubes_(participant_, kTubeTopic, QosProfileName(kTubeTopic, true, Endpoint::kReader),
             decltype(tubes_)::Mode::kMailbox),
      cmd_vel_(robot_side_, kCmdVelTopic, QosProfileName(kCmdVelTopic, true, Endpoint::kWriter)),
      states_(participant_, kPlantStateTopic,
              QosProfileName(kPlantStateTopic, true, Endpoint::kWriter)),
      run_control_(participant_, kRunControlTopic,
                   QosProfileName(kRunControlTopic, true, Endpoint::kWriter)),
      health_(participant_, kDiffDriveBridgeNode, o.health_period) {}

int DiffDriveBridge::run() {
  health_.update(report_, 0, 0, true);
  // The robot (odometry, cmd_vel) and the stack (tube generator and controller read the state).
  if (const std::string unmatched =
          WaitForMatches({{&odom_, 1}, {&cmd_vel_, 1}, {&states_, 2}, {&commands_, 1}},
                         o_.match_timeout, StopFlag());
      !unmatched.empty()) {
    log_.error("{}", unmatched);
    return StopRequested() ? kExitOk : kExitFault;
  }
  AnnounceReady(kDiffDriveBridgeNode, o_.out, "matched");
  start_ = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt_));
  auto next_tick = start_;
  while (!StopRequested()) {
    std::this_thread::sleep_until(next_tick);
    next_tick += period;
    const auto now = Clock::now();
    read_odometry();
    read_tube();
    read_command();
    const bool stale = step(now);
    // Write: cmd_vel.
    geometry_msgs::msg::Twist m = ToMsg(twist_);
    if (!cmd_vel_.write(m)) log_.warn("cmd_vel not written");
    report_health(stale, now);
    if (finished()) break;
  }
  stop_robot();
  static_cast<void>(run_control_.wait_for_acknowledgments(2.0));
  report_.state = HealthState::kStopping;
  health_.update(report_, stamp_, seq_, true);
  log_.info(
      "{}; max tracking error {:.4f} m/s; reached {}, tube exits {} of {} checked samples "
      "(max e1 {:.3f})",
      report_.detail, n_.max_tracking_error, n_.reached, n_.tube_exits, n_.tubes_checked,
      n_.max_e1);
  // The one verdict (stt/run.hpp JudgeRun) on what the bridge measures: reached, the control
  // point's tube exits, the controller's |tau|/tau_max; no collision test here (the robot's).
  RunSummary verdict;
  verdict.reached = n_.reached;
  verdict.tube_exits = static_cast<std::int64_t>(n_.tube_exits);
  verdict.max_tau_ratio = n_.max_tau_ratio;
  JudgeRun(verdict, "");
  write_counts(verdict);
  if (StopRequested()) return kExitOk;
  return ExitCode(verdict.outcome);
}

// Read: the newest odometry -> the control point's state.
void DiffDriveBridge::read_odometry() {
  const auto* latest = odom_.latest();
  if (!latest || latest->count == odom_count_) return;
  odom_count_ = latest->count;
  const OdometrySample sample = OdometryFromMsg(latest->msg);
  const OdometryCheck check = CheckOdometry(sample, last_odom_, robot_);
  if (check != OdometryCheck::kOk) {
    ++n_.odom_rejected;
    drops_.drop(kOdomTopic, ToString(check));
    log_.warn("odometry rejected ({}) at t = {:.6f} s", ToString(check), sample.t);
    return;
  }
  if (!started_) {
    started_ = true;
    first_t_ = sample.t;
    announce(RunControlKind::kStarted, sample.t, "first odometry");
  }
  last_odom_ = sample;
  point_ = ControlPointOf(sample.pose, sample.twist, robot_.offset);
  stt_msgs::msg::PlantState m = ToMsg(PlantState{sample.t, point_.position, point_.velocity},
                                      Meta{TimeToNs(sample.t), seq_, kDiffDriveBridgeNode});
  stamp_ = NsFromStamp(m.header().stamp());
  if (!states_.write(m)) log_.warn("plant state {} not written", seq_);
  recent_[static_cast<std::size_t>(seq_) % recent_.size()] = {seq_, point_.position};
  ++seq_;
  ++report_.processed;
  // The guarantee rests on the tracking error staying within its bound.
  if (braking_) return;
  const double error = (point_.velocity - u_).norm();
  n_.max_tracking_error = std::max(n_.max_tracking_error, error);
  const bool exceeded = error > robot_.tracking_error_bound;
  if (exceeded && !tracking_exceeded_) {
    ++n_.tracking_exceedances;
    const std::string what = "velocity-tracking error " + std::to_string(error) +
                             " m/s beyond bridge.tracking_error_bound " +
                             std::to_string(robot_.tracking_error_bound) + " m/s";
    log_.warn("{} at t = {:.3f} s", what, sample.t);
    announce(RunControlKind::kFault, sample.t, what);
  }
  tracking_exceeded_ = exceeded;
}

// Read: the newest tube; the point of the same seq must be inside it.
void DiffDriveBridge::read_tube() {
  const auto* latest = tubes_.latest();
  if (!latest || latest->count == tube_count_) return;
  tube_count_ = latest->count;
  const auto in = FromMsg(latest->msg, 2, drops_);
  if (!in) return;
  const auto& [s, p] = recent_[static_cast<std::size_t>(in->meta.seq) % recent_.size()];
  if (s == in->meta.seq && p.size() == 2) {
    const double e1 = (p - in->value.center).norm() / in->value.radius;
    n_.max_e1 = std::max(n_.max_e1, e1);
    ++n_.tubes_checked;
    if (e1 >= 1.0) {
      ++n_.tube_exits;
      log_.warn("control point outside the tube (e1 = {:.3f}) at seq {}", e1, s);
    }
  }
  const bool in_target = last_odom_ && (point_.position - scenario_.target_set.center).norm() <=
                                           scenario_.target_set.radius;
  if (in->value.reached && in_target) {
    if (!settled_) settled_since_t_ = last_odom_->t;
    settled_ = true;
  } else {
    settled_ = false;
  }
}

// Read: the newest command, checked once.
void DiffDriveBridge::read_command() {
  const auto* latest = commands_.latest();
  if (!latest || latest->count == command_count_) return;
  command_count_ = latest->count;
  const auto in = FromMsg(latest->msg, 2, drops_);
  if (!in) {
    ++n_.commands_rejected;
    log_.warn("command rejected: {}", drops_.last_reason());
  } else if (in->meta.source != opt_.controller) {
    ++n_.foreign_commands;
    drops_.drop(kCommandTopic, "from '" + in->meta.source + "', not " + opt_.controller);
    log_.warn("command from an unexpected writer '{}' rejected", in->meta.source);
  } else {
    const Vec& commanded = in->value.control.tau;
    n_.max_tau_ratio = WorseTauRatio(n_.max_tau_ratio, TauRatio(commanded, tau_max_));
    if (const CommandCheck c = CheckCommand(commanded, tau_max_); c != CommandCheck::kOk) {
      ++n_.commands_rejected;
      drops_.drop(kCommandTopic, ToString(c));
      log_.warn("command rejected: {}", ToString(c));
    } else {
      tau_ = commanded;
      last_valid_command_ = latest->arrival;
    }
  }
}

// Step: the watchdog's brake, or tau through the virtual mass into (v, omega).
bool DiffDriveBridge::step(Clock::time_point now) {
  const std::optional<double> last_s =
      last_valid_command_ ? std::optional<double>(Seconds(*last_valid_command_ - start_))
                          : std::nullopt;
  const bool stale = CommandStale(last_s, Seconds(now - start_), robot_.watchdog_time);
  if (stale) {
    if (!braking_ && last_valid_command_) {
      ++n_.watchdog_brakes;
      log_.warn("no valid command for {:.3f} s: braking to a stop", robot_.watchdog_time);
      if (last_odom_) announce(RunControlKind::kFault, last_odom_->t, "command watchdog: braking");
    }
    ++n_.watchdog_cycles;
    if (!braking_ && last_valid_command_ && last_odom_) {
      brake_active_ = true;
      brake_began_s_ = Seconds(*last_valid_command_ - start_);
      brake_began_at_ = point_.position;
      brake_speed_ = std::abs(last_odom_->twist.v);
      brake_turn_ = std::abs(last_odom_->twist.omega);
    }
    if (brake_active_ && last_odom_ && std::abs(last_odom_->twist.v) < 1e-3 &&
        std::abs(last_odom_->twist.omega) < 1e-2) {
      // Measured from odometry: how long and how far since the last valid command. The brake
      // takes max(v / a_max, |omega| / alpha_max); the point travels at most the axle's braking
      // distance plus L omega^2 / (2 alpha_max) of its turn about the axle.
      const double brake_time =
          std::max(brake_speed_ / robot_.limits.a_max, brake_turn_ / robot_.limits.alpha_max);
      const double brake_distance =
          BrakingDistance(brake_speed_, robot_.limits) +
          robot_.offset * brake_turn_ * brake_turn_ / (2.0 * robot_.limits.alpha_max);
      log_.warn(
          "watchdog: robot stopped {:.3f} s after the last valid command, {:.4f} m from where "
          "the brake began (limits: watchdog {:.3f} s + brake {:.3f} s; braking distance "
          "{:.4f} m)",
          Seconds(now - start_) - brake_began_s_, (point_.position - brake_began_at_).norm(),
          robot_.watchdog_time, brake_time, brake_distance);
      brake_active_ = false;
    }
    twist_ = BrakeTwist(twist_, dt_, robot_.limits);
    // Resume from the point's measured velocity (no wind-up of u during the brake).
    if (last_odom_) u_ = point_.velocity;
  } else {
    if (braking_) log_.info("valid commands: driving");
    u_ = IntegrateVirtualMass(u_, tau_, robot_.virtual_mass, dt_, max_point_speed_);
    const double theta = last_odom_ ? last_odom_->pose.theta : 0.0;
    twist_ =
        LimitTwist(TwistForPointVelocity(u_, theta, robot_.offset), twist_, dt_, robot_.limits);
  }
  braking_ = stale;
  return stale;
}

void DiffDriveBridge::report_health(bool stale, Clock::time_point now) {
  report_.state = stale ? HealthState::kDegraded : HealthState::kRunning;
  report_.dropped = drops_.total();
  report_.stale = n_.watchdog_cycles;
  report_.deadline_missed = odom_.deadline_missed() + commands_.deadline_missed();
  report_.input_age = last_valid_command_ ? Seconds(now - *last_valid_command_) : 1e300;
  report_.detail = "odom rejected " + std::to_string(n_.odom_rejected) + ", commands rejected " +
                   std::to_string(n_.commands_rejected) + ", foreign commands " +
                   std::to_string(n_.foreign_commands) + ", watchdog brakes " +
                   std::to_string(n_.watchdog_brakes) + ", tracking exceedances " +
                   std::to_string(n_.tracking_exceedances);
  health_.update(report_, stamp_, seq_);
}

bool DiffDriveBridge::finished() {
  if (settled_ && last_odom_ && last_odom_->t - settled_since_t_ >= scenario_.sim.settle_time) {
    n_.reached = true;
    log_.info("run finished: in the target for sim.settle_time {} s", scenario_.sim.settle_time);
    announce(RunControlKind::kFinished, last_odom_->t, "reached");
    return true;
  }
  if (started_ && last_odom_ && last_odom_->t - first_t_ >= scenario_.sim.duration) {
    // As stt-sim and the simulator judge it: reached when the point ends inside the target.
    n_.reached =
        (point_.position - scenario_.target_set.center).norm() <= scenario_.target_set.radius;
    log_.info("run finished: sim.duration {} s after the first odometry", scenario_.sim.duration);
    announce(RunControlKind::kFinished, last_odom_->t, "duration reached");
    return true;
  }
  return false;
}

// Stop the robot within its limits before leaving.
void DiffDriveBridge::stop_robot() {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt_));
  for (int i = 0; i < 100000 && (twist_.v != 0.0 || twist_.omega != 0.0); ++i) {
    twist_ = BrakeTwist(twist_, dt_, robot_.limits);
    geometry_msgs::msg::Twist m = ToMsg(twist_);
    static_cast<void>(cmd_vel_.write(m));
    std::this_thread::sleep_for(period);
  }
}

void DiffDriveBridge::write_counts(const RunSummary& verdict) const {
  if (o_.out.empty()) return;
  nlohmann::ordered_json j;
  j["reached"] = n_.reached;
  j["tube_exits"] = n_.tube_exits;
  j["tubes_checked"] = n_.tubes_checked;
  j["max_e1"] = n_.max_e1;
  j["max_tau_ratio"] = n_.max_tau_ratio;  // NaN is written as null
  j["tracking_exceedances"] = n_.tracking_exceedances;
  j["max_tracking_error"] = n_.max_tracking_error;
  j["watchdog_brakes"] = n_.watchdog_brakes;
  j["odom_rejected"] = n_.odom_rejected;
  j["commands_rejected"] = n_.commands_rejected;
  j["foreign_commands"] = n_.foreign_commands;
  j["outcome"] = ToString(verdict.outcome);
  j["unmet"] = verdict.unmet;
  std::ofstream(o_.out + "/stt-diffdrive-bridge.json") << j.dump(2) << "\n";
}

void DiffDriveBridge::announce(RunControlKind kind, double t, const std::string& detail) {
  stt_msgs::msg::RunControl m =
      ToMsg(RunControlEvent{t, kind, detail}, Meta{TimeToNs(t), seq_, kDiffDriveBridgeNode});
  if (!run_control_.write(m)) log_.warn("run control '{}' not written", detail);
}

}  // namespace stt::dds
