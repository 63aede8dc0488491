#include "design.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>

#include "stt/closed_loop.hpp"
#include "stt/enum_names.hpp"
#include "stt/feasibility.hpp"
#include "stt/parameters.hpp"
#include "stt/stages.hpp"
#include "stt/step_clock.hpp"
#include "stt/world.hpp"

namespace stt::design {
namespace {

constexpr int kCoordinates = 10;
// The optimizer sees every condition tightened by this relative amount, so that a point NLopt
// accepts within its own tolerance still passes the certificate's exact test.
constexpr double kConstraintSafety = 1e-6;
// A constraint value for a condition the certificate could not evaluate (NaN, or missing because
// the tube or the controller refused the parameters): clearly violated, but finite for COBYLA.
constexpr double kUnevaluated = 1.0;

double Scale(double required, double available) {
  const double s = std::max(std::fabs(required), std::fabs(available));
  return s > 1e-300 ? s : 1.0;
}

double RelativeMargin(const FeasibilityCondition& c) {
  return c.margin / Scale(c.required, c.available);
}

// The ten coordinates in Tuning's order.
const char* const kKeys[kCoordinates] = {
    "tube.k1",          "tube.k2",         "tube.k3",        "tube.epsilon",   "tube.nu",
    "controller.v_max", "controller.mu_v", "controller.p_v", "controller.q_v", "controller.psi_a"};

// The input's values; p_v and q_v are factors on the input's vectors, 1 there.
std::vector<double> Values(const Tuning& t) {
  return {t.k1, t.k2, t.k3, t.epsilon, t.nu, t.v_max, t.mu_v, 1.0, 1.0, t.psi_a};
}

std::string Join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

constexpr EnumName<nlopt::result> kResultNames[] = {
    {nlopt::FAILURE, "failure"},
    {nlopt::INVALID_ARGS, "invalid arguments"},
    {nlopt::OUT_OF_MEMORY, "out of memory"},
    {nlopt::ROUNDOFF_LIMITED, "roundoff limited"},
    {nlopt::FORCED_STOP, "forced stop"},
    {nlopt::SUCCESS, "success"},
    {nlopt::STOPVAL_REACHED, "stopval reached"},
    {nlopt::FTOL_REACHED, "ftol reached"},
    {nlopt::XTOL_REACHED, "xtol reached"},
    {nlopt::MAXEVAL_REACHED, "evaluation budget used"},
    {nlopt::MAXTIME_REACHED, "time limit"},
};
const char* ResultName(nlopt::result r) { return NameOf(kResultNames, r); }

// What a phase of the search minimizes.
enum class Goal {
  // -k1 with k2 = k3 = k1 / sqrt(2) (so c_bar = k1): the widest tube rate the certificate accepts,
  // over nu and the controller keys. Certificate evaluations only, no tube runs.
  kWidestTube,
  // The tube's reach time (a tube run per evaluation), over the tube's k1, k2, k3 and epsilon.
  kFastestTube,
};

// The objective and the constraints of one search vector, evaluated together and remembered,
// since NLopt asks for them in separate calls at the same point. A phase searches a subset of the
// ten coordinates (`free`); the others keep the values of `base`.
class Problem {
 public:
  Problem(const Scenario& input, const SearchOptions& options, SearchSpace space)
      : input_(input), options_(options), space_(std::move(space)) {
    dt_ = SearchDt(input, options);
    // The constraint rows: every condition of the input's report, scaled by its size there so
    // that each row is a smooth function of the design (the scale does not move).
    const CertificateFigures at_input = Certify(input);
    for (const FeasibilityCondition& c : at_input.report.conditions) {
      rows_.push_back({c.name, Scale(c.required, c.available)});
    }
    for (const FeasibilityCondition& c : CheckLimits(input, at_input.report, options.limits)) {
      rows_.push_back({c.name, Scale(c.required, c.available)});
    }
    // The input's reach estimate sets the scale of the objective and the cap of every tube run:
    // a candidate slower than twice the input is of no interest.
    const TubeRun tube = RunTube(input, dt_, input.sim.duration);
    const bool in = tube.center_in_target;
    cap_ = in ? std::min(input.sim.duration, 2.0 * tube.center_entry_time) : input.sim.duration;
    scale_ = in ? std::max(tube.center_entry_time, input.sim.dt) : input.sim.duration;
  }

  void Configure(Goal goal, std::vector<int> free, std::vector<double> base,
                 std::vector<double> lower, std::vector<double> upper) {
    goal_ = goal;
    free_ = std::move(free);
    base_ = std::move(base);
    lower_ = std::move(lower);
    upper_ = std::move(upper);
    has_last_ = false;
  }
  Goal goal() const { return goal_; }
  void set_phase_name(const char* name) { phase_ = name; }
  std::size_t dimension() const { return free_.size(); }
  std::size_t constraint_count() const { return rows_.size(); }
  const std::vector<double>& lower() const { return lower_; }  // of the free coordinates
  const std::vector<double>& upper() const { return upper_; }
  int tube_runs() const { return tube_runs_; }
  int certificate_evaluations() const { return certificate_evaluations_; }
  const std::vector<Candidate>& certified() const { return certified_; }
  const std::vector<Candidate>& widest() const { return widest_; }
  const SearchSpace& space() const { return space_; }
  double best() const { return best_; }

  // The full search vector of a point of this phase.
  std::vector<double> Full(const std::vector<double>& free_x) const {
    std::vector<double> x = base_;
    for (std::size_t i = 0; i < free_.size(); ++i)
      x[static_cast<std::size_t>(free_[i])] = free_x[i];
    if (goal_ == Goal::kWidestTube) x[1] = x[2] = x[0] - 0.5 * std::log(2.0);
    return x;
  }
  std::vector<double> Free(const std::vector<double>& full) const {
    std::vector<double> x;
    for (const int i : free_) x.push_back(full[static_cast<std::size_t>(i)]);
    return x;
  }

  double Objective(const std::vector<double>& free_x) {
    Evaluate(Full(free_x));
    return last_objective_;
  }
  // Constraint values, <= 0 where the condition holds.
  void Constraints(const std::vector<double>& free_x, double* out) {
    Evaluate(Full(free_x));
    std::copy(last_constraints_.begin(), last_constraints_.end(), out);
  }

  // The candidate at the full vector x, evaluated once.
  Candidate Evaluate(const std::vector<double>& x) {
    if (has_last_ && x == last_x_) return last_candidate_;
    Candidate c;
    c.x = x;
    c.tuning = space_.TuningAt(x);
    const Scenario s = WithTuning(input_, c.tuning);
    c.certificate = Certify(s);
    ++certificate_evaluations_;
    c.limits = CheckLimits(s, c.certificate.report, options_.limits);
    c.within_limits = std::all_of(c.limits.begin(), c.limits.end(),
                                  [](const FeasibilityCondition& f) { return f.holds; });
    last_constraints_.assign(rows_.size(), kUnevaluated);
    std::map<std::string, const FeasibilityCondition*> by_name;
    for (const FeasibilityCondition& f : c.certificate.report.conditions) by_name[f.name] = &f;
    for (const FeasibilityCondition& f : c.limits) by_name[f.name] = &f;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (const auto it = by_name.find(rows_[i].name); it != by_name.end()) {
        const double g = -it->second->margin / rows_[i].scale;
        if (std::isfinite(g)) last_constraints_[i] = g;
      }
      last_constraints_[i] += kConstraintSafety;
    }
    const bool passes = c.certificate.feasible && c.within_limits;
    if (goal_ == Goal::kWidestTube) {
      // Maximize k1 relative to the input's.
      last_objective_ = -c.tuning.k1 / space_.input.k1;
      if (passes) widest_.push_back(c);
    } else {
      TubeRun tube;
      try {
        tube = RunTube(s, dt_, cap_);
      } catch (const std::invalid_argument&) {  // the tube law refused the parameters
        tube.distance_left = (input_.tube.start - input_.tube.target).norm();
      }
      ++tube_runs_;
      c.tube_reach_time = tube.reach_time;
      c.reach_estimate = tube.center_in_target ? tube.center_entry_time : -1.0;
      // Not reached within the cap: the cap plus the time the goal speed k1 would still need,
      // so that slower candidates stay comparable.
      last_objective_ = (tube.center_in_target ? tube.center_entry_time
                                               : cap_ + tube.distance_left / c.tuning.k1) /
                        scale_;
      if (passes && tube.center_in_target) {
        certified_.push_back(c);
        if (best_ < 0.0 || c.reach_estimate < best_) best_ = c.reach_estimate;
      }
    }
    if (options_.on_evaluation) {
      const double seconds = goal_ == Goal::kWidestTube ? 1.0 : scale_;
      options_.on_evaluation(phase_, c, last_objective_ * seconds);
    }
    last_x_ = x;
    last_candidate_ = c;
    has_last_ = true;
    return c;
  }

 private:
  struct Row {
    std::string name;
    double scale;
  };
  const Scenario& input_;
  const SearchOptions& options_;
  SearchSpace space_;
  std::vector<Row> rows_;
  double dt_ = 0.0;
  double cap_ = 0.0;
  double scale_ = 1.0;
  Goal goal_ = Goal::kFastestTube;
  const char* phase_ = "input";
  std::vector<int> free_;
  std::vector<double> base_;
  std::vector<double> lower_;
  std::vector<double> upper_;
  int tube_runs_ = 0;
  int certificate_evaluations_ = 0;
  double best_ = -1.0;
  std::vector<Candidate> certified_;
  std::vector<Candidate> widest_;
  bool has_last_ = false;
  std::vector<double> last_x_;
  Candidate last_candidate_;
  double last_objective_ = 0.0;
  std::vector<double> last_constraints_;
};

struct Phase {
  Problem* problem;
  const SearchOptions* options;
  const char* name;
  int budget;
};

double ObjectiveThunk(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  (void)gradient;  // derivative-free algorithms only
  Phase& phase = *static_cast<Phase*>(data);
  const double f = phase.problem->Objective(x);
  if (phase.options->on_progress) {
    Progress p;
    p.phase = phase.name;
    const bool widest = phase.problem->goal() == Goal::kWidestTube;
    p.evaluations = widest ? phase.problem->certificate_evaluations() : phase.problem->tube_runs();
    p.budget = phase.budget;
    p.best_reach_estimate = phase.problem->best();
    if (widest && !phase.problem->widest().empty()) {
      p.widest_k1 = std::max_element(phase.problem->widest().begin(), phase.problem->widest().end(),
                                     [](const Candidate& a, const Candidate& b) {
                                       return a.tuning.k1 < b.tuning.k1;
                                     })
                        ->tuning.k1;
    }
    phase.options->on_progress(p);
  }
  return f;
}

void ConstraintThunk(unsigned m, double* result, unsigned n, const double* x, double* gradient,
                     void* data) {
  (void)m;
  (void)gradient;
  Phase& phase = *static_cast<Phase*>(data);
  phase.problem->Constraints(std::vector<double>(x, x + n), result);
}

// Runs one NLopt phase from the free vector x; returns NLopt's result as text.
std::string RunPhase(nlopt::algorithm algorithm, Phase& phase, std::vector<double> x,
                     int max_evaluations) {
  Problem& problem = *phase.problem;
  problem.set_phase_name(phase.name);
  nlopt::opt opt(algorithm, static_cast<unsigned>(problem.dimension()));
  const std::vector<double>& lower = problem.lower();
  const std::vector<double>& upper = problem.upper();
  std::vector<double> step;
  for (std::size_t i = 0; i < lower.size(); ++i) {
    // ln 2: the first simplex halves or doubles each value.
    step.push_back(std::min(std::log(2.0), 0.25 * (upper[i] - lower[i])));
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(ObjectiveThunk, &phase);
  const std::vector<double> tolerances(problem.constraint_count(), 1e-9);
  opt.add_inequality_mconstraint(ConstraintThunk, &phase, tolerances);
  opt.set_maxeval(std::max(1, max_evaluations));
  opt.set_xtol_abs(1e-4);  // ln units: 0.01 % of a value
  // Reach times to 1e-6; the widest tube by xtol only (COBYLA stops on ftol while still
  // infeasible when it starts outside the certified set).
  if (problem.goal() == Goal::kFastestTube) opt.set_ftol_rel(1e-6);
  if (algorithm == nlopt::LN_COBYLA) opt.set_initial_step(step);
  if (algorithm == nlopt::GN_ISRES) {
    // A small population, so that a few hundred evaluations are many generations.
    opt.set_population(static_cast<unsigned>(4 * (problem.dimension() + 1)));
  }
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  double f = 0.0;
  try {
    return ResultName(opt.optimize(x, f));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff limited";
  } catch (const nlopt::forced_stop&) {
    return "forced stop";
  } catch (const std::runtime_error& e) {  // nlopt::FAILURE
    return std::string("failure: ") + e.what();
  }
}

}  // namespace

double CertifiedSpeed(const Tuning& t) { return t.v_max + t.p_v.norm(); }

double SearchDt(const Scenario& s, const SearchOptions& options) {
  if (options.search_dt > 0.0) return options.search_dt;
  return std::max(s.sim.dt, std::min(0.01, 10.0 * s.sim.dt));
}

std::vector<FeasibilityCondition> CheckLimits(const Scenario& s,
                                              const FeasibilityReport& /*report*/,
                                              const DesignLimits& limits) {
  std::vector<FeasibilityCondition> rows;
  auto add = [&rows](std::string name, std::string description, double required, double available) {
    rows.push_back(MakeCondition(std::move(name), std::move(description), required, available));
  };
  if (limits.max_speed > 0.0) {
    add("max_speed",
        "design limit (stt-design --max-speed): v_max + ||p_v|| within the speed bounds.vm_max "
        "holds for",
        CertifiedSpeed(TuningOf(s)), limits.max_speed);
  }
  return rows;
}

Tuning TuningOf(const Scenario& s) {
  Tuning t;
  t.k1 = s.tube.k1;
  t.k2 = s.tube.k2;
  t.k3 = s.tube.k3;
  t.epsilon = s.tube.epsilon;
  t.nu = s.tube.nu;
  t.v_max = s.controller.v_max;
  t.mu_v = s.controller.mu_v;
  t.p_v = s.controller.p_v;
  t.q_v = s.controller.q_v;
  t.psi_a = s.controller.psi_a;
  return t;
}

Scenario WithTuning(Scenario s, const Tuning& t) {
  s.tube.k1 = t.k1;
  s.tube.k2 = t.k2;
  s.tube.k3 = t.k3;
  s.tube.epsilon = t.epsilon;
  s.tube.nu = t.nu;
  s.controller.v_max = t.v_max;
  s.controller.mu_v = t.mu_v;
  s.controller.p_v = t.p_v;
  s.controller.q_v = t.q_v;
  s.controller.psi_a = t.psi_a;
  return s;
}

Tuning SearchSpace::TuningAt(const std::vector<double>& x) const {
  if (x.size() != coordinates.size()) {
    throw std::logic_error("SearchSpace::TuningAt: wrong number of coordinates");
  }
  Tuning t = input;
  t.k1 = std::exp(x[0]);
  t.k2 = std::exp(x[1]);
  t.k3 = std::exp(x[2]);
  t.epsilon = std::exp(x[3]);
  t.nu = std::exp(x[4]);
  t.v_max = std::exp(x[5]);
  t.mu_v = std::exp(x[6]);
  t.p_v = std::exp(x[7]) * input.p_v;
  t.q_v = std::exp(x[8]) * input.q_v;
  t.psi_a = std::exp(x[9]);
  return t;
}

std::vector<double> SearchSpace::Start() const {
  std::vector<double> x;
  for (const SearchCoordinate& c : coordinates) x.push_back(c.start);
  return x;
}

SearchSpace MakeSearchSpace(const Scenario& input, double spread) {
  if (!(spread > 1.0) || !std::isfinite(spread)) {
    throw std::invalid_argument("--spread: " + std::to_string(spread) + " must be > 1");
  }
  SearchSpace space;
  space.input = TuningOf(input);
  const std::vector<double> values = Values(space.input);
  for (int i = 0; i < kCoordinates; ++i) {
    const params::Parameter& p = params::Get(kKeys[i]);
    const double factor = p.key == std::string("controller.psi_a") ? std::sqrt(spread) : spread;
    double lo = values[i] / factor;
    double hi = values[i] * factor;
    // The table's range: every tuned key is > 0 (the log keeps it so); an upper bound or a
    // relation (nu > ln 2 / r_min) narrows the box so that the tube law accepts every point.
    if (p.upper.kind != params::Bound::Kind::kNone) hi = std::min(hi, p.upper.value);
    if (params::HasRelation(p) && p.relation.numerator != 0.0 &&
        p.relation.compare == params::Compare::kGreater) {
      lo = std::max(lo, params::RelationBound(p, input.tube.r_min) * (1.0 + 1e-6));
      hi = std::max(hi, lo * factor);
    }
    SearchCoordinate c;
    c.key = p.key;
    c.lower = std::log(lo);
    c.upper = std::log(hi);
    c.start = std::clamp(std::log(values[i]), c.lower, c.upper);
    space.coordinates.push_back(c);
  }
  return space;
}

TubeRun RunTube(const Scenario& scenario, double dt_s, double cap_s) {
  TubeChain chain(scenario);
  const std::int64_t last = static_cast<std::int64_t>(std::ceil(cap_s / dt_s - 1e-9));
  TubeRun out;
  for (std::int64_t k = 0;; ++k) {
    const TubeChain::Step step = chain.evaluate(k, dt_s);
    const TubeSample& sample = step.tube;
    out.steps = k + 1;
    out.distance_left = (sample.center - scenario.tube.target).norm();
    const bool inside = out.distance_left <= scenario.target_set.radius;
    if (inside && !out.center_in_target) out.center_entry_time = step.t;
    if (!inside) out.center_entry_time = -1.0;
    out.center_in_target = inside;
    if (sample.reached) {
      out.reached = true;
      out.reach_time = step.t;
      return out;
    }
    if (k >= last || !sample.center.allFinite()) return out;
    chain.advance(sample, dt_s);
  }
}

CertificateFigures Certify(const Scenario& scenario) {
  CertificateFigures out;
  out.report = CheckScenarioFeasibility(scenario);
  out.feasible = out.report.feasible();
  out.failure = out.report.failure_message();
  double smallest = std::numeric_limits<double>::infinity();
  for (const FeasibilityCondition& c : out.report.conditions) {
    const double m = RelativeMargin(c);
    if (!(m >= smallest)) {  // NaN counts as the smallest
      smallest = m;
      out.binding = c.name;
    }
  }
  out.binding_margin = smallest;
  std::vector<std::pair<double, std::string>> active;
  for (const FeasibilityCondition& c : out.report.conditions) {
    const double m = RelativeMargin(c);
    if (m < kActiveMargin) active.emplace_back(m, c.name);
  }
  std::sort(active.begin(), active.end());
  for (const auto& a : active) out.active.push_back(a.second);
  return out;
}

SearchResult SearchDesign(const Scenario& input, const SearchOptions& options) {
  if (input.method != Method::kInputConstrained) {
    throw std::invalid_argument(std::string("method: ") + ToString(input.method) +
                                " has no feasibility certificate to design against; only "
                                "input_constrained can be designed");
  }
  if (options.evaluations < 2) {
    throw std::invalid_argument("--evaluations: " + std::to_string(options.evaluations) +
                                " must be >= 2");
  }
  if (!(options.global_fraction >= 0.0 && options.global_fraction < 1.0)) {
    throw std::invalid_argument("global fraction must be in [0, 1)");
  }
  if (options.search_dt > 0.1) {
    throw std::invalid_argument("--search-dt: " + ShortestText(options.search_dt) +
                                " is out of range: must be in (0, 0.1] s (sim.dt's range)");
  }

  Problem problem(input, options, MakeSearchSpace(input, options.spread));
  SearchResult result;
  result.space = problem.space();
  const std::vector<double> x0 = result.space.Start();
  result.input = problem.Evaluate(x0);

  // A failing condition that no tuned key moves cannot be fixed by the search: refuse now. It is
  // found by moving every coordinate to both ends of its box and watching the margin.
  for (const FeasibilityCondition& c : result.input.certificate.report.conditions) {
    if (c.holds) continue;
    bool moves = false;
    for (std::size_t i = 0; i < x0.size() && !moves; ++i) {
      for (const double end :
           {result.space.coordinates[i].lower, result.space.coordinates[i].upper}) {
        std::vector<double> probe = x0;
        probe[i] = end;
        const FeasibilityReport r =
            CheckScenarioFeasibility(WithTuning(input, result.space.TuningAt(probe)));
        for (const FeasibilityCondition& d : r.conditions) {
          if (d.name == c.name && d.margin != c.margin) moves = true;
        }
      }
    }
    if (!moves) {
      throw std::invalid_argument(
          "no tuned key can make the design feasible: " + result.input.certificate.failure +
          " (it depends only on keys stt-design does not change)");
    }
  }

  // Phase 1, the widest certified tube: the certificate depends on the tube's gains only through
  // c_bar = max(k1, sqrt(k2^2 + k3^2)) (Lemma 2) and on k2 > v_o, and every condition gets
  // harder as c_bar grows; so the largest c_bar it accepts, over nu and the controller keys,
  // bounds every gain of every certified tube. Searched with k2 = k3 = k1 / sqrt(2) (c_bar = k1).
  const std::vector<SearchCoordinate>& box = result.space.coordinates;
  auto Box = [&box](const std::vector<int>& free, std::vector<double>& lo,
                    std::vector<double>& hi) {
    lo.clear();
    hi.clear();
    for (const int i : free) {
      lo.push_back(box[static_cast<std::size_t>(i)].lower);
      hi.push_back(box[static_cast<std::size_t>(i)].upper);
    }
  };
  std::vector<double> lo;
  std::vector<double> hi;
  const std::vector<int> widest_free = {0, 4, 5, 6, 7, 8, 9};
  Box(widest_free, lo, hi);
  problem.Configure(Goal::kWidestTube, widest_free, x0, lo, hi);
  Phase widest{&problem, &options, "widest", options.certificate_evaluations};
  result.widest_status =
      RunPhase(nlopt::LN_COBYLA, widest, problem.Free(x0), options.certificate_evaluations);
  result.widest_evaluations = problem.certificate_evaluations() - 1;
  if (problem.widest().empty()) {
    result.certificate_evaluations = problem.certificate_evaluations();
    return result;  // no certified design: the caller refuses
  }
  result.widest = *std::max_element(
      problem.widest().begin(), problem.widest().end(),
      [](const Candidate& a, const Candidate& b) { return a.tuning.k1 < b.tuning.k1; });

  // Phase 2, the fastest tube: k1, k2, k3 and epsilon, with nu and the controller keys of the
  // widest tube, every gain at most its c_bar and k2 above v_o; the certificate's conditions are
  // still the constraints (so a point NLopt proposes outside the certified set is refused).
  const std::vector<int> fastest_free = {0, 1, 2, 3};
  Box(fastest_free, lo, hi);
  // The gains in [c_bar / 20, c_bar] (k1: [c_bar / 4, c_bar]; a slower goal speed is not what
  // a fastest tube needs), so that the global phase samples where the reach times are.
  const double c_bar = std::log(result.widest.tuning.k1);
  for (std::size_t i = 0; i < 3; ++i) {
    hi[i] = c_bar;
    lo[i] = c_bar - std::log(i == 0 ? 4.0 : 20.0);
  }
  if (input.obstacles.speed_bound > 0.0) {
    lo[1] = std::max(lo[1], std::log(input.obstacles.speed_bound * (1.0 + 1e-6)));
  }
  problem.Configure(Goal::kFastestTube, fastest_free, result.widest.x, lo, hi);
  problem.set_phase_name("start");
  problem.Evaluate(result.widest.x);  // the widest tube is the first candidate
  const int global_budget = static_cast<int>(options.global_fraction * options.evaluations);
  nlopt::srand(options.seed);
  if (global_budget > 0) {
    Phase global{&problem, &options, "global", options.evaluations};
    result.global_status =
        RunPhase(options.global_algorithm == "direct" ? nlopt::GN_ORIG_DIRECT_L : nlopt::GN_ISRES,
                 global, problem.Free(result.widest.x), global_budget);
  } else {
    result.global_status = "skipped";
  }
  // The local polish starts from the best certified candidate so far.
  std::vector<double> start = result.widest.x;
  if (!problem.certified().empty()) {
    start = std::min_element(problem.certified().begin(), problem.certified().end(),
                             [](const Candidate& a, const Candidate& b) {
                               return a.reach_estimate < b.reach_estimate;
                             })
                ->x;
  }
  Phase local{&problem, &options, "local", options.evaluations};
  const int remaining = options.evaluations - problem.tube_runs();
  result.local_status = remaining > 0
                            ? RunPhase(nlopt::LN_COBYLA, local, problem.Free(start), remaining)
                            : "no evaluations left";

  result.evaluations = problem.tube_runs();
  result.certificate_evaluations = problem.certificate_evaluations();
  result.candidates = problem.certified();
  std::stable_sort(
      result.candidates.begin(), result.candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.reach_estimate < b.reach_estimate; });
  return result;
}

Verification VerifyDesign(const Scenario& scenario, const DesignLimits& limits) {
  Verification v;
  v.certificate = Certify(scenario);
  v.limits = CheckLimits(scenario, v.certificate.report, limits);
  std::vector<std::string> failures;
  if (!v.certificate.feasible) failures.push_back("certificate: " + v.certificate.failure);
  for (const FeasibilityCondition& c : v.limits) {
    if (c.holds) continue;
    std::ostringstream out;
    out << "condition " << c.name << " fails: required " << c.required << ", available "
        << c.available << " (margin " << c.margin << "); " << c.description;
    failures.push_back(out.str());
  }
  try {
    RunRecorder recorder(scenario, v.certificate.report, "");
    v.run = RunClosedLoop(scenario, recorder);
    v.ran = true;
  } catch (const std::invalid_argument& e) {  // the tube law or the controller refused it
    failures.push_back(std::string("closed loop: cannot run: ") + e.what());
  }
  if (v.ran && v.run.outcome != RunOutcome::kTaskMet) {
    std::ostringstream out;
    out << "closed loop (stt-sim at dt = " << scenario.sim.dt << " s): " << ToString(v.run.outcome)
        << ": " << Join(v.run.unmet, ", ") << " (tube exits " << v.run.tube_exits << ", collisions "
        << v.run.collisions << ", max |tau|/tau_max " << v.run.max_tau_ratio << ")";
    failures.push_back(out.str());
  }
  v.passed = failures.empty();
  v.failure = Join(failures, "; ");
  return v;
}

std::string ShortestText(double value) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, r.ptr);
  if (std::isfinite(value) && text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string DesignYaml(const std::string& input_path, const Tuning& t,
                       const std::vector<std::string>& header, const std::string& name) {
  YAML::Node root = YAML::LoadFile(input_path);
  if (!name.empty()) root["name"] = name;
  YAML::Node tube = root["tube"];
  YAML::Node controller = root["controller"];
  tube["k1"] = ShortestText(t.k1);
  tube["k2"] = ShortestText(t.k2);
  tube["k3"] = ShortestText(t.k3);
  tube["epsilon"] = ShortestText(t.epsilon);
  tube["nu"] = ShortestText(t.nu);
  controller["v_max"] = ShortestText(t.v_max);
  controller["mu_v"] = ShortestText(t.mu_v);
  controller["psi_a"] = ShortestText(t.psi_a);
  for (const auto& [key, vec] : {std::pair<const char*, const Vec*>{"p_v", &t.p_v},
                                 std::pair<const char*, const Vec*>{"q_v", &t.q_v}}) {
    YAML::Node seq = controller[key];
    for (Eigen::Index i = 0; i < vec->size(); ++i) {
      seq[static_cast<std::size_t>(i)] = ShortestText((*vec)[i]);
    }
  }
  YAML::Emitter out;
  out << root;
  std::string text;
  for (const std::string& line : header) text += line.empty() ? "#\n" : "# " + line + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace stt::design
