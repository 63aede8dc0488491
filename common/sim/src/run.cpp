#include "stt/run.hpp"

#include <cmath>
#include <limits>

#include "stt/run_outputs.hpp"

namespace stt {
namespace {

bool Inside(const Ball& ball, const Vec& x) { return (x - ball.center).norm() <= ball.radius; }

}  // namespace

const std::vector<RunOutcomeInfo>& RunOutcomeTable() {
  static const std::vector<RunOutcomeInfo> kTable = {
      {RunOutcome::kTaskMet, "task_met",
       "task met: reached T, never left the tube, no collision, |tau_i| <= tau_max_i"},
      {RunOutcome::kInfeasible, "infeasible",
       "infeasible design refused by the feasibility check (nothing ran)"},
      {RunOutcome::kBadInput, "bad_input",
       "malformed scenario, option or DDS profile (nothing ran)"},
      {RunOutcome::kTaskNotMet, "task_not_met", "the run finished without meeting the task"},
      {RunOutcome::kFault, "fault",
       "the run was aborted: a stage stopped answering, a DDS or I/O error, or a signal"},
  };
  return kTable;
}

const char* ToString(RunOutcome outcome) {
  for (const RunOutcomeInfo& row : RunOutcomeTable()) {
    if (row.outcome == outcome) return row.name;
  }
  return "?";
}

TaskCriteria JudgeTask(const RunSummary& s) {
  TaskCriteria c;
  c.reached = s.reached;
  c.stayed_in_tube = s.tube_exits == 0;
  c.collision_free = s.collisions == 0;
  // The input bound is part of the task for every method: the baseline's excess fails it too.
  c.within_input_bound = WithinInputBound(s.max_tau_ratio);
  c.certificate_exceeded = s.certificate.exceeded();
  return c;
}

std::vector<std::string> UnmetCriteria(const RunSummary& s) {
  TaskCriteria c = JudgeTask(s);
  std::vector<std::string> unmet;
  if (!c.reached) unmet.push_back("not reached");
  if (!c.stayed_in_tube) unmet.push_back("left the tube");
  if (!c.collision_free) unmet.push_back("collision");
  if (!c.within_input_bound) unmet.push_back("|tau| > tau_max");
  for (std::string& exceeded : c.certificate_exceeded) unmet.push_back(std::move(exceeded));
  return unmet;
}

void JudgeRun(RunSummary& s, const std::string& fault) {
  if (!fault.empty()) {
    s.outcome = RunOutcome::kFault;
    s.unmet = {fault};
    return;
  }
  s.unmet = UnmetCriteria(s);
  s.outcome = s.unmet.empty() ? RunOutcome::kTaskMet : RunOutcome::kTaskNotMet;
}

std::optional<Vec> PlantInputBound(const Scenario& scenario) {
  if (scenario.method == Method::kRtStt) return std::nullopt;
  return scenario.bounds.tau_max;
}

std::int64_t LastStep(const Scenario& scenario) {
  return static_cast<std::int64_t>(std::ceil(scenario.sim.duration / scenario.sim.dt - 1e-9));
}

SummaryAccumulator::SummaryAccumulator(const Scenario& scenario, const FeasibilityReport& report)
    : monitor_(scenario, report), target_(scenario.target_set) {
  s_.scenario = scenario.name;
  s_.method = ToString(scenario.method);
  s_.feasible = report.feasible();
  s_.required_v = report.required_v;
  s_.v_max = scenario.controller.v_max;
  s_.required_tau = report.required_tau;
  s_.tau_max = scenario.bounds.tau_max;
  s_.min_clearance = std::numeric_limits<double>::infinity();
  s_.min_radius = std::numeric_limits<double>::infinity();
}

void SummaryAccumulator::add(const StepRecord& r) {
  const double t = r.state.t;
  ++s_.steps;
  s_.sim_time = t;
  s_.max_tau_ratio = WorseTauRatio(s_.max_tau_ratio, TauRatio(r.control.tau, s_.tau_max));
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
  if (r.tube.merges > 0) ++s_.merged_steps;
  if (r.tube.crowded > 0) ++s_.crowded_steps;
  if (r.tube.lambda_clamped) ++s_.clamped_steps;
  if (r.control.flags & kControlErrorFlags) ++s_.flagged_commands;
  monitor_.add(r);

  const bool inside = Inside(target_, r.state.x);
  if (inside && !in_target_) entered_target_at_ = t;
  in_target_ = inside;
}

RunSummary SummaryAccumulator::finish(double wall_time_s) const {
  RunSummary out = s_;
  out.wall_time = wall_time_s;
  out.certificate = monitor_.report();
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

RunRecorder::RunRecorder(const Scenario& scenario, const FeasibilityReport& report,
                         const std::string& out_dir, OutputOptions options)
    : summary_(scenario, report),
      settle_(scenario),
      last_step_(LastStep(scenario)),
      options_(options) {
  if (!out_dir.empty()) {
    writer_ = std::make_unique<RunOutputWriter>(
        out_dir, scenario.dimension, options,
        scenario.plant.model == PlantModel::kSpacecraft ? scenario.plant.inertia : Vec());
  }
}

RunRecorder::~RunRecorder() = default;

bool RunRecorder::Record(const StepRecord& record, const std::vector<Obstacle>& truth) {
  summary_.add(record);
  if (writer_) writer_->write_step(record, truth);
  // The settle detector sees every step (its timer must not skip one).
  const bool settled = settle_.update(record);
  return settled || record.k >= last_step_;
}

RunSummary RunRecorder::Finish(double wall_time_s, const std::string& fault) {
  RunSummary summary = summary_.finish(wall_time_s);
  JudgeRun(summary, fault);
  if (writer_) writer_->write_summary(summary);
  return summary;
}

}  // namespace stt
