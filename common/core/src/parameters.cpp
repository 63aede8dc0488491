#include "stt/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <locale>
#include <set>
#include <sstream>
#include <stdexcept>

namespace stt::params {
namespace {

constexpr double kLn2 = 0.69314718055994530942;
constexpr std::uint64_t kAnySeed = std::numeric_limits<std::uint64_t>::max();

// Chainable construction of one table entry, so that each entry reads as one declaration.
class Entry {
 public:
  Entry(const char* key, Type type, const char* description) {
    p_.key = key;
    p_.type = type;
    p_.description = description;
  }
  Entry& Length(params::Length length, const char* note = "") {
    p_.length = length;
    p_.length_note = note;
    return *this;
  }
  Entry& Above(double value) {
    p_.lower = {Bound::Kind::kExclusive, value};
    return *this;
  }
  Entry& AtLeast(double value) {
    p_.lower = {Bound::Kind::kInclusive, value};
    return *this;
  }
  Entry& AtMost(double value) {
    p_.upper = {Bound::Kind::kInclusive, value};
    return *this;
  }
  Entry& UpTo(std::uint64_t whole_max) {
    p_.whole_max = whole_max;
    return *this;
  }
  Entry& Unit(const char* unit) {
    p_.unit = unit;
    return *this;
  }
  Entry& Choices(std::vector<const char*> choices) {
    p_.choices = std::move(choices);
    return *this;
  }
  Entry& Rule(Relation relation) {
    p_.relation = relation;
    return *this;
  }
  Entry& Optional(const char* default_text, double default_value = 0.0) {
    p_.presence = Presence::kOptional;
    p_.default_text = default_text;
    p_.default_value = default_value;
    return *this;
  }
  Entry& When(const char* condition) {
    p_.presence = Presence::kConditional;
    p_.condition = condition;
    return *this;
  }
  operator Parameter() const { return p_; }  // NOLINT: the point of the builder

 private:
  Parameter p_;
};

Entry Section(const char* key, const char* description) {
  return Entry(key, Type::kSection, description);
}
Entry SectionList(const char* key, const char* description) {
  return Entry(key, Type::kSectionList, description);
}
Entry Number(const char* key, const char* description) {
  return Entry(key, Type::kNumber, description);
}
Entry Vector(const char* key, Length length, const char* description) {
  return Entry(key, Type::kVector, description).Length(length);
}
Entry Whole(const char* key, std::uint64_t whole_max, const char* description) {
  return Entry(key, Type::kWholeNumber, description).UpTo(whole_max);
}
Entry Text(const char* key, const char* description) {
  return Entry(key, Type::kString, description);
}
Entry Choice(const char* key, std::vector<const char*> choices, const char* description) {
  return Entry(key, Type::kEnum, description).Choices(std::move(choices));
}

Relation Rel(Compare compare, const char* other, const char* why = "") {
  Relation r;
  r.compare = compare;
  r.other = other;
  r.why = why;
  return r;
}

// The key a relation names, without its index ("controller.p_v[i]" -> "controller.p_v").
std::string KeyOf(std::string_view name) {
  const auto bracket = name.find('[');
  return std::string(bracket == std::string_view::npos ? name : name.substr(0, bracket));
}

std::string Parent(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string() : std::string(key.substr(0, dot));
}

std::vector<Parameter> MakeTable() {
  using C = Compare;
  using L = Length;
  std::vector<Parameter> t;
  auto add = [&t](const Parameter& p) { t.push_back(p); };

  add(Text("name", "Scenario name, written to the run outputs."));
  add(Choice("method", {"input_constrained", "rt_stt"},
             "Control method: the paper's input-constrained STT, or the Real-Time STT baseline "
             "(which enforces no input bound).")
          .Optional("input_constrained"));

  add(Section("plant",
              "The simulated \"unknown\" plant: read by the simulator only, never by the "
              "controller."));
  add(Choice("plant.model", {"planar_body", "quadrotor", "spacecraft"},
             "planar_body (n = 2, point mass in the plane), quadrotor (n = 3, translational "
             "dynamics with gravity) or spacecraft (n = 3, attitude as Euler angles)."));
  add(Number("plant.mass", "Mass m (M = m I).")
          .Above(0)
          .Unit("kg")
          .When("model planar_body or quadrotor; refused for spacecraft"));
  add(Vector("plant.inertia", L::kThree, "Principal moments of inertia J = diag(inertia).")
          .Length(L::kThree, "principal moments of inertia")
          .Above(0)
          .Unit("kg m^2")
          .When("model spacecraft (always 3 entries); refused for the other models"));
  add(Vector("plant.body_torque_max", L::kThree,
             "Actuator limit of the body torque J T(q) J^-1 tau per body axis: the certificate "
             "refuses a tau_max whose allocation can exceed it at some attitude (condition "
             "body_torque[i], docs/CERTIFICATE.md). Model spacecraft only; refused for the other "
             "models.")
          .Length(L::kThree, "body axes")
          .Above(0)
          .Unit("N m")
          .Optional("none (no body-torque condition)"));
  add(Number("plant.damping", "Viscous damping: force -damping v (body torque for spacecraft).")
          .AtLeast(0)
          .Unit("N s/m | N m s/rad"));
  add(Section("plant.disturbance", "Seeded, smooth, bounded disturbance force d(t).")
          .Optional("none (no disturbance)"));
  add(Vector("plant.disturbance.bound", L::kDimension, "|d_i(t)| <= bound_i.")
          .AtLeast(0)
          .Unit("N | N m"));
  add(Whole("plant.disturbance.seed", kAnySeed,
            "Seed of the disturbance's frequencies and "
            "phases."));
  add(Vector("plant.x0", L::kDimension, "Configuration x(0) (Euler angles for spacecraft).")
          .Unit("u"));
  add(Vector("plant.v0", L::kDimension, "Velocity v(0) = dx/dt at t = 0.")
          .Unit("u/s")
          .Optional("[0, ..., 0]"));

  add(Section("bounds",
              "What the designer knows about the unknown plant (Assumptions 1-3); the "
              "feasibility report checks the design against these."));
  add(Vector("bounds.tau_max", L::kDimension,
             "Input bound \\bar tau per axis: |tau_i| <= "
             "tau_max_i.")
          .Above(0)
          .Unit("N | N m"));
  add(Number("bounds.m_lower", "\\underline m: M^-1 \\bar tau >= m_lower \\bar tau.")
          .Above(0)
          .Unit("1/kg | 1/(kg m^2)"));
  add(Number("bounds.m_i", "\\underline m_i: |M^-1 d| <= m_i \\bar d.")
          .Above(0)
          .Unit("1/kg | 1/(kg m^2)"));
  add(Vector("bounds.d_max", L::kDimension, "Disturbance bound \\bar d per axis.")
          .AtLeast(0)
          .Unit("N | N m"));
  add(Vector("bounds.vm_max", L::kDimension,
             "V_M^max: bound of the velocity-dependent term "
             "per axis.")
          .AtLeast(0)
          .Unit("u/s^2"));
  add(Section("bounds.domain",
              "The box of configurations where the bounds above hold: the certificate requires "
              "every tube ball to stay inside it (condition domain[i], docs/CERTIFICATE.md). A "
              "spacecraft needs one that keeps |psi| = |x2| below pi/2, where V_M is unbounded "
              "(condition vm_max[i]).")
          .Optional("everywhere (no domain[i] rows; a spacecraft is then refused by vm_max[i])"));
  add(Vector("bounds.domain.min", L::kDimension, "Lower corner.").Unit("u"));
  add(Vector("bounds.domain.max", L::kDimension, "Upper corner.")
          .Rule(Rel(C::kGreater, "bounds.domain.min[i]"))
          .Unit("u"));

  add(Section("task", "The reach-avoid task: start in S, reach T."));
  add(Section("task.initial", "The initial set S = B(center, radius)."));
  add(Vector("task.initial.center", L::kDefinesDimension,
             "Centre s of S; the tube starts here. Its length is the dimension n.")
          .Unit("u"));
  add(Number("task.initial.radius", "Radius of S.").Above(0).Unit("u"));
  add(Section("task.target", "The target set T = B(center, radius)."));
  add(Vector("task.target.center", L::kDimension, "Centre eta of T; the tube's target.").Unit("u"));
  add(Number("task.target.radius", "Radius of T (the tube has reached T when it lies inside).")
          .Above(0)
          .Unit("u"));

  add(Section("tube", "The spatiotemporal tube (Section III, eqn:cen_dyn and eqn:rad_sol)."));
  add(Number("tube.k1", "Goal gain k1.").Above(0).Unit("u/s"));
  add(Number("tube.k2", "Radial avoidance gain k2 (the feasibility report checks k2 >= v_o).")
          .Above(0)
          .Unit("u/s"));
  add(Number("tube.k3", "Tangential avoidance gain k3.").Above(0).Unit("u/s"));
  add(Number("tube.epsilon", "Smoothing epsilon of gamma near the target (eqn:gamma).")
          .Above(0)
          .Unit("u^(1/3)"));
  add(Number("tube.acting_radius",
             "Acting radius r_a: unsafe sets closer than this act on the "
             "tube.")
          .Above(0)
          .Unit("u"));
  add(Number("tube.r_max", "Maximum tube radius r_max.").Above(0).Unit("u"));
  add(Number("tube.r_min", "Minimum clearance r_min of the tube centre from an unsafe set.")
          .Above(0)
          .Rule(Rel(C::kLessEqual, "tube.r_max"))
          .Unit("u"));
  {
    Relation nu_rule =
        Rel(C::kGreater, "tube.r_min", "(Theorem 1 remark: otherwise the radius can reach 0)");
    nu_rule.numerator = kLn2;
    nu_rule.bound_name = "ln(2)/r_min";
    add(Number("tube.nu", "Smoothing nu of the min in eqn:rad_sol.")
            .Above(0)
            .Rule(nu_rule)
            .Unit("1/u"));
  }

  add(Section("controller", "The two-stage input-constrained controller (eqn:control_law)."));
  add(Number("controller.v_max", "Magnitude \\bar v of the stage-1 velocity reference.")
          .Above(0)
          .Unit("u/s"));
  add(Number("controller.mu_v", "Decay rate of the velocity funnel (eqn:funnel).")
          .Above(0)
          .Unit("1/s"));
  add(Vector("controller.p_v", L::kDimension, "Initial funnel width per axis.")
          .Above(0)
          .Unit("u/s"));
  add(Vector("controller.q_v", L::kDimension, "Steady-state funnel width per axis.")
          .Above(0)
          .Rule(Rel(C::kLess, "controller.p_v[i]", "(0 < q_v < p_v)"))
          .Unit("u/s"));
  add(Number("controller.psi_a", "Exponent a of the bounded transformation Psi (Appendix A).")
          .Above(0));

  add(Section("rt_stt", "Parameters of the Real-Time STT baseline.")
          .When("method rt_stt; refused with any other method"));
  add(Number("rt_stt.t_c", "Prescribed reaching time t_c.").Above(0).Unit("s"));
  add(Number("rt_stt.gain", "Gain k of the log-barrier laws of both stages.").Above(0));

  add(Section("obstacles", "The unsafe sets: an explicit list and/or seeded random ones."));
  add(Number("obstacles.speed_bound", "Speed bound v_o of every unsafe set.")
          .AtLeast(0)
          .Unit("u/s"));
  add(SectionList("obstacles.list", "Explicit unsafe sets, ids 0, 1, ... in list order.")
          .Optional("none"));
  add(Vector("obstacles.list[].center", L::kDimension, "Centre at t = 0.").Unit("u"));
  add(Number("obstacles.list[].radius", "Radius.").Above(0).Unit("u"));
  {
    Relation speed = Rel(C::kLessEqual, "obstacles.speed_bound");
    speed.subject = "norm";
    // A diagonal velocity written with a few decimals (0.0177, 0.0177 for v_o = 0.025) must not
    // be refused for rounding.
    speed.relative_slack = 1e-9;
    add(Vector("obstacles.list[].velocity", L::kDimension, "Constant velocity.")
            .Rule(speed)
            .Unit("u/s"));
  }
  add(Section("obstacles.random",
              "Seeded random unsafe sets, after the explicit ones; a draw touching "
              "B(s, r_max + r_min) or B(eta, r_max + r_min) is redrawn.")
          .Optional("none"));
  add(Whole("obstacles.random.count", 100000, "How many."));
  add(Whole("obstacles.random.seed", kAnySeed, "Seed of the draws (std::mt19937_64)."));
  {
    Relation ordered = Rel(C::kGreaterEqual, "obstacles.random.radius[0]");
    ordered.subject = "[1]";
    add(Vector("obstacles.random.radius", L::kTwo, "Radius range [min, max], drawn uniformly.")
            .Length(L::kTwo, "[min, max]")
            .Above(0)
            .Rule(ordered)
            .Unit("u"));
  }
  add(Section("obstacles.random.region", "Box the centres are drawn from, uniformly."));
  add(Vector("obstacles.random.region.min", L::kDimension, "Lower corner.").Unit("u"));
  add(Vector("obstacles.random.region.max", L::kDimension, "Upper corner.")
          .Rule(Rel(C::kGreater, "obstacles.random.region.min[i]"))
          .Unit("u"));
  add(Number("obstacles.random.min_gap",
             "Surfaces of the random obstacles are at least this far apart at t = 0 (2 r_a makes "
             "Assumption 4 hold at t = 0).")
          .AtLeast(0)
          .Unit("u")
          .Optional("0", 0.0));
  add(Number("obstacles.random.gap_horizon",
             "The min_gap holds over [0, gap_horizon] for the drawn constant velocities (a draw "
             "whose closest approach to another obstacle in that time is below min_gap is "
             "redrawn): Assumption 4 for the whole run when it covers the run. 0: at t = 0 only.")
          .AtLeast(0)
          .Unit("s")
          .Optional("0", 0.0));
  add(Number("obstacles.measurement_noise",
             "Standard deviation of the noise the simulator adds to measured obstacle centres.")
          .AtLeast(0)
          .Unit("u")
          .Optional("0", 0.0));
  add(Whole("obstacles.measurement_seed", kAnySeed, "Seed of that noise.").Optional("1", 1.0));

  add(Section("sim", "The simulation run."));
  add(Number("sim.dt",
             "Time step of the lockstep loop (coarser steps make the Euler-integrated "
             "tube meaningless).")
          .Above(0)
          .AtMost(0.1)
          .Unit("s"));
  add(Number("sim.duration", "Upper limit of the run's length.").Above(0).Unit("s"));
  add(Choice("sim.clock", {"lockstep", "realtime"},
             "lockstep: as fast as possible, every stage in step; realtime: paced by the wall "
             "clock.")
          .Optional("lockstep"));
  add(Number("sim.settle_time",
             "How long the state must stay in T (with the tube inside T) before a run may end "
             "early.")
          .Above(0)
          .Unit("s")
          .Optional("5", 5.0));

  add(Section("bridge",
              "A differential-drive robot behind stt-diffdrive-bridge (docs/BRIDGE.md): the "
              "2-D point the stack controls is a virtual control point ahead of the axle.")
          .Optional("none (the plant is a point mass)"));
  add(Number("bridge.offset", "Distance L of the control point ahead of the axle midpoint.")
          .Above(0)
          .Unit("m"));
  add(Number("bridge.virtual_mass",
             "Virtual mass m the bridge integrates the controller's force through "
             "(u += tau / m dt); the point mass the stack controls.")
          .Above(0)
          .Unit("kg"));
  add(Number("bridge.v_max", "The robot's forward speed limit |v|.").Above(0).Unit("m/s"));
  add(Number("bridge.omega_max", "The robot's yaw-rate limit |omega|.").Above(0).Unit("rad/s"));
  add(Number("bridge.a_max", "The robot's forward acceleration limit |dv/dt|.")
          .Above(0)
          .Unit("m/s^2"));
  add(Number("bridge.alpha_max", "The robot's yaw acceleration limit |domega/dt|.")
          .Above(0)
          .Unit("rad/s^2"));
  add(Number("bridge.watchdog_time",
             "No valid command for this long: the bridge brakes to a stop within the limits.")
          .Above(0)
          .Unit("s")
          .Optional("0.1", 0.1));
  add(Number("bridge.tracking_error_bound",
             "Bound on the robot's velocity-tracking error |dp/dt - u| that the disturbance "
             "bound covers; the bridge reports every exceedance.")
          .Above(0)
          .Unit("m/s"));
  add(Number("bridge.odom_jump",
             "Odometry whose position moved more than v_max dt plus this is rejected as a jump.")
          .Above(0)
          .Unit("m")
          .Optional("0.05", 0.05));
  add(Number("bridge.command_rate", "Rate of the bridge's rt/cmd_vel commands.")
          .Above(0)
          .Unit("Hz")
          .Optional("100", 100.0));
  return t;
}

// Internal invariants of the table, checked once when it is built: unique keys, every key below
// a section that precedes it, every relation naming a key of the table.
void Validate(const std::vector<Parameter>& table) {
  std::set<std::string> seen;
  for (const Parameter& p : table) {
    const std::string key = p.key;
    if (!seen.insert(key).second) throw std::logic_error("parameter table: duplicate " + key);
    std::string parent = Parent(key);
    if (parent.size() > 2 && parent.compare(parent.size() - 2, 2, "[]") == 0) {
      parent.resize(parent.size() - 2);
    }
    if (!parent.empty() && seen.count(parent) == 0) {
      throw std::logic_error("parameter table: " + key + " precedes its section " + parent);
    }
    if (HasRelation(p) && std::none_of(table.begin(), table.end(), [&](const Parameter& q) {
          return KeyOf(p.relation.other) == q.key;
        })) {
      throw std::logic_error("parameter table: " + key + " relates to unknown " + p.relation.other);
    }
    if ((p.type == Type::kVector) != (p.length != Length::kNone)) {
      throw std::logic_error("parameter table: " + key + " has a length iff it is a vector");
    }
    if (p.type == Type::kEnum && p.choices.empty()) {
      throw std::logic_error("parameter table: enum " + key + " has no choices");
    }
  }
}

const char* CompareText(Compare compare) { return NameOf(kCompareTexts, compare); }

std::string BoundName(const Parameter& p, int index) {
  std::string name = *p.relation.bound_name != '\0' ? p.relation.bound_name : p.relation.other;
  const auto at = name.find("[i]");
  if (at != std::string::npos && index >= 0) name.replace(at, 3, "[" + std::to_string(index) + "]");
  return name;
}

}  // namespace

const std::vector<Parameter>& Table() {
  static const std::vector<Parameter> table = [] {
    std::vector<Parameter> t = MakeTable();
    Validate(t);
    return t;
  }();
  return table;
}

const Parameter& Get(std::string_view key) {
  for (const Parameter& p : Table()) {
    if (key == p.key) return p;
  }
  throw std::logic_error("parameter table: no entry " + std::string(key));
}

std::vector<const Parameter*> Children(std::string_view section) {
  std::vector<const Parameter*> out;
  for (const Parameter& p : Table()) {
    if (Parent(p.key) == section) out.push_back(&p);
  }
  return out;
}

std::vector<std::string> ChildNames(std::string_view section) {
  std::vector<std::string> out;
  for (const Parameter* p : Children(section)) out.push_back(LastComponent(p->key));
  return out;
}

std::string LastComponent(std::string_view key) {
  const auto dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

const std::vector<const char*>& SchemaRules() {
  static const std::vector<const char*> rules = {
      "The dimension n is the length of `task.initial.center` and must be 2 or 3; every other "
      "vector has n entries, except `plant.inertia` (always 3, spacecraft only; spacecraft needs "
      "n = 3) and `obstacles.random.radius` ([min, max]).",
      "A vector written as a scalar is a shape error (no broadcasting), a quoted number ('1.0') "
      "is a string, an empty value is never a default, and duplicate keys are errors. Numbers "
      "must be finite (no .nan, .inf).",
      "`tube.start`, `tube.target` and `tube.target_radius` are not keys: they are "
      "`task.initial.center`, `task.target.center` and `task.target.radius`; the input bound is "
      "`bounds.tau_max` (there is no `controller.tau_max`).",
      "Only what makes the file meaningless is rejected. The paper's feasibility conditions "
      "(k2 >= v_o, r_max <= r_a, x0 in Gamma(0), eqn:v_bar_feas, ...) are the feasibility "
      "report's business, so an infeasible but well-formed design loads. The one paper-derived "
      "check kept is nu > ln(2) / r_min (remark after Theorem 1): below it the tube radius can "
      "reach zero, so the tube itself is undefined.",
      "An obstacle velocity may exceed `obstacles.speed_bound` by a relative 1e-9 so that a "
      "diagonal velocity written with a few decimals (0.0177, 0.0177 for v_o = 0.025) is not "
      "refused for rounding.",
      "Unit u is the configuration unit: m for planar_body and quadrotor, rad for spacecraft.",
      "Every error names the full dotted path of the offending entry (`controller.p_v[1]`, "
      "`obstacles.list[2].radius`), the value as written, the allowed range or shape, and the "
      "place in the file (file:line:column). Errors that belong to no key use `<file>` "
      "(unreadable file), `<yaml>` (syntax error, several documents) and `<root>` (the document "
      "is empty or not a map). The core's constructors (TubeGenerator, "
      "InputConstrainedController, the RT-STT laws, ObstacleTracker) check the same ranges and "
      "name the same keys when given hand-built parameters.",
  };
  return rules;
}

bool InRange(const Parameter& p, double value) {
  if (!std::isfinite(value)) return false;
  switch (p.lower.kind) {
    case Bound::Kind::kExclusive:
      if (!(value > p.lower.value)) return false;
      break;
    case Bound::Kind::kInclusive:
      if (!(value >= p.lower.value)) return false;
      break;
    case Bound::Kind::kNone:
      break;
  }
  switch (p.upper.kind) {
    case Bound::Kind::kExclusive:
      return value < p.upper.value;
    case Bound::Kind::kInclusive:
      return value <= p.upper.value;
    case Bound::Kind::kNone:
      break;
  }
  return true;
}

bool InWholeRange(const Parameter& p, std::uint64_t value) { return value <= p.whole_max; }

std::string RangeText(const Parameter& p) {
  if (p.type == Type::kWholeNumber) {
    return "a whole number in [0, " + std::to_string(p.whole_max) + "]";
  }
  const bool lower = p.lower.kind != Bound::Kind::kNone;
  const bool upper = p.upper.kind != Bound::Kind::kNone;
  const bool lower_open = p.lower.kind == Bound::Kind::kExclusive;
  const bool upper_open = p.upper.kind == Bound::Kind::kExclusive;
  if (lower && upper) {
    return std::string("in ") + (lower_open ? "(" : "[") + FormatNumber(p.lower.value) + ", " +
           FormatNumber(p.upper.value) + (upper_open ? ")" : "]");
  }
  if (lower) return std::string(lower_open ? "> " : ">= ") + FormatNumber(p.lower.value);
  if (upper) return std::string(upper_open ? "< " : "<= ") + FormatNumber(p.upper.value);
  return "any finite number";
}

std::string RangeRequirement(const Parameter& p) {
  std::string out = "must be " + RangeText(p);
  // A bound of 0 is 0 in every unit; any other bound needs its unit to be read.
  const bool nonzero_bound = (p.lower.kind != Bound::Kind::kNone && p.lower.value != 0.0) ||
                             (p.upper.kind != Bound::Kind::kNone && p.upper.value != 0.0);
  if (p.type != Type::kWholeNumber && nonzero_bound && *p.unit != '\0') {
    out += std::string(" ") + p.unit;
  }
  return out;
}

std::string OutOfRangeMessage(const Parameter& p, const std::string& value_text) {
  return value_text + " is out of range: " + RangeRequirement(p);
}

bool HasRelation(const Parameter& p) { return p.relation.compare != Compare::kNone; }

double RelationBound(const Parameter& p, double other_value) {
  return p.relation.numerator != 0.0 ? p.relation.numerator / other_value : other_value;
}

bool RelationHolds(const Parameter& p, double value, double other_value) {
  const double bound = RelationBound(p, other_value);
  const double relaxed = bound * (1.0 + p.relation.relative_slack);
  switch (p.relation.compare) {
    case Compare::kLess:
      return value < relaxed;
    case Compare::kLessEqual:
      return value <= relaxed;
    case Compare::kGreater:
      return value > bound;
    case Compare::kGreaterEqual:
      return value >= bound;
    case Compare::kNone:
      break;
  }
  return true;
}

std::string RelationRequirement(const Parameter& p, double other_value, int index) {
  std::string out = std::string("must be ") + CompareText(p.relation.compare) + " " +
                    BoundName(p, index) + " = " + FormatNumber(RelationBound(p, other_value));
  if (*p.relation.why != '\0') out += std::string(" ") + p.relation.why;
  return out;
}

std::string RelationText(const Parameter& p) {
  if (!HasRelation(p)) return "";
  std::string out;
  if (*p.relation.subject != '\0') out += std::string(p.relation.subject) + " ";
  out += std::string(CompareText(p.relation.compare)) + " " + BoundName(p, -1);
  if (p.relation.relative_slack != 0.0) {
    out += " (relative slack " + FormatNumber(p.relation.relative_slack) + ")";
  }
  return out;
}

std::string LengthText(const Parameter& p) { return NameOf(kLengthTexts, p.length, ""); }

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(4);
  out << value;
  return out.str();
}

}  // namespace stt::params
