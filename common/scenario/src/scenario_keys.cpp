#include "scenario_keys.hpp"

#include <map>
#include <stdexcept>
#include <type_traits>

namespace stt::scenario_keys {
namespace {

using Kind = Applies::Kind;

// The getter and setter of a field `expr` of `s` (with `i`, the list entry) whose type is one of
// Value's alternatives.
#define STT_FIELD(expr)                                   \
  [](const Scenario& s, std::size_t i) -> Value {         \
    static_cast<void>(i);                                 \
    return Value(expr);                                   \
  },                                                      \
      [](Scenario& s, std::size_t i, const Value& v) {    \
        static_cast<void>(i);                             \
        expr = std::get<std::decay_t<decltype(expr)>>(v); \
      }

// The same for an enum field, through its YAML spellings `names`.
#define STT_ENUM(expr, names)                                                                      \
  [](const Scenario& s, std::size_t) -> Value { return std::string(NameOf(names, expr)); },        \
      [](Scenario& s, std::size_t, const Value& v) {                                               \
        const auto* value = ValueOf(names, std::get<std::string>(v));                              \
        if (value == nullptr) throw std::logic_error("no enum value " + std::get<std::string>(v)); \
        expr = *value;                                                                             \
      }

// An optional section held in a std::optional member.
#define STT_OPTIONAL(binding, member)                                           \
  binding.present = [](const Scenario& s) { return s.member.has_value(); };     \
  binding.create = [](Scenario& s) {                                            \
    /* assigned, not emplace()d: clang 14 takes a nested struct with member */  \
    /* initializers for not default-constructible inside its enclosing class */ \
    s.member = std::decay_t<decltype(*s.member)>{};                             \
  }

Applies Required(std::string why) { return {Kind::kRequired, std::move(why), true}; }
Applies Refused(std::string why, bool after_value = true) {
  return {Kind::kRefused, std::move(why), after_value};
}
Applies AsTheTableSays() { return {}; }

std::map<std::string, Binding, std::less<>> MakeBindings() {
  std::map<std::string, Binding, std::less<>> all;
  // Each block below binds one key: `b` is its binding.
  auto bind = [&all](const char* key) -> Binding& {
    if (all.count(key) != 0)
      throw std::logic_error(std::string("scenario keys: ") + key + " twice");
    return all[key];
  };
  auto leaf = [&bind](const char* key, decltype(Binding::get) get, decltype(Binding::set) set) {
    Binding& b = bind(key);
    b.get = get;
    b.set = set;
    return &b;
  };
  Binding* p = nullptr;

  leaf("name", STT_FIELD(s.name));
  leaf("method", STT_ENUM(s.method, kMethodNames));

  bind("plant");
  p = leaf("plant.model", STT_ENUM(s.plant.model, kPlantModelNames));
  p->check = [](const Scenario& s) -> std::string {
    if (s.plant.model != PlantModel::kSpacecraft || s.dimension == 3) return "";
    return "'spacecraft' needs a 3-D scenario, but task.initial.center has " +
           std::to_string(s.dimension) + " entries";
  };
  p = leaf("plant.mass", STT_FIELD(s.plant.mass));
  p->applies = [](const Scenario& s) {
    if (s.plant.model == PlantModel::kSpacecraft) {
      return Refused(" is not allowed for model spacecraft (it has plant.inertia, not plant.mass)");
    }
    return Required(std::string("(model ") + ToString(s.plant.model) + ")");
  };
  p = leaf("plant.inertia", STT_FIELD(s.plant.inertia));
  p->applies = [](const Scenario& s) {
    if (s.plant.model == PlantModel::kSpacecraft) return Required("(model spacecraft)");
    return Refused(std::string(" is not allowed for model ") + ToString(s.plant.model) +
                   " (it has plant.mass; plant.inertia is for spacecraft only)");
  };
  p = leaf("plant.body_torque_max", STT_FIELD(s.plant.body_torque_max));
  p->applies = [](const Scenario& s) {
    if (s.plant.model == PlantModel::kSpacecraft) return AsTheTableSays();
    return Refused(std::string(" is not allowed for model ") + ToString(s.plant.model) +
                   " (plant.body_torque_max is for spacecraft only)");
  };
  leaf("plant.damping", STT_FIELD(s.plant.damping));
  bind("plant.disturbance").present = [](const Scenario& s) {
    return s.plant.disturbance.bound.size() > 0;
  };
  leaf("plant.disturbance.bound", STT_FIELD(s.plant.disturbance.bound));
  leaf("plant.disturbance.seed", STT_FIELD(s.plant.disturbance.seed));
  leaf("plant.x0", STT_FIELD(s.plant.x0));
  leaf("plant.v0", STT_FIELD(s.plant.v0));

  bind("bounds");
  leaf("bounds.tau_max", STT_FIELD(s.bounds.tau_max));
  leaf("bounds.m_lower", STT_FIELD(s.bounds.m_lower));
  leaf("bounds.m_i", STT_FIELD(s.bounds.m_i));
  leaf("bounds.d_max", STT_FIELD(s.bounds.d_max));
  leaf("bounds.vm_max", STT_FIELD(s.bounds.vm_max));
  bind("bounds.domain").present = [](const Scenario& s) {
    return s.bounds.domain_lower.size() > 0 || s.bounds.domain_upper.size() > 0;
  };
  leaf("bounds.domain.min", STT_FIELD(s.bounds.domain_lower));
  leaf("bounds.domain.max", STT_FIELD(s.bounds.domain_upper));

  bind("task");
  bind("task.initial");
  leaf("task.initial.center", STT_FIELD(s.initial_set.center));
  leaf("task.initial.radius", STT_FIELD(s.initial_set.radius));
  bind("task.target");
  leaf("task.target.center", STT_FIELD(s.target_set.center));
  leaf("task.target.radius", STT_FIELD(s.target_set.radius));

  bind("tube");
  leaf("tube.k1", STT_FIELD(s.tube.k1));
  leaf("tube.k2", STT_FIELD(s.tube.k2));
  leaf("tube.k3", STT_FIELD(s.tube.k3));
  leaf("tube.epsilon", STT_FIELD(s.tube.epsilon));
  leaf("tube.acting_radius", STT_FIELD(s.tube.acting_radius));
  leaf("tube.r_max", STT_FIELD(s.tube.r_max));
  leaf("tube.r_min", STT_FIELD(s.tube.r_min));
  leaf("tube.nu", STT_FIELD(s.tube.nu));

  bind("controller");
  leaf("controller.v_max", STT_FIELD(s.controller.v_max));
  leaf("controller.mu_v", STT_FIELD(s.controller.mu_v));
  leaf("controller.p_v", STT_FIELD(s.controller.p_v));
  leaf("controller.q_v", STT_FIELD(s.controller.q_v));
  leaf("controller.psi_a", STT_FIELD(s.controller.psi_a));

  {
    Binding& rt = bind("rt_stt");
    STT_OPTIONAL(rt, rt_stt);
    rt.applies = [](const Scenario& s) {
      if (s.method == Method::kRtStt) return Required("(method is rt_stt)");
      return Refused(std::string(" is only allowed with method: rt_stt (method is ") +
                     ToString(s.method) + ")");
    };
  }
  leaf("rt_stt.t_c", STT_FIELD(s.rt_stt->t_c));
  leaf("rt_stt.gain", STT_FIELD(s.rt_stt->gain));

  bind("obstacles");
  leaf("obstacles.speed_bound", STT_FIELD(s.obstacles.speed_bound));
  {
    Binding& list = bind("obstacles.list");
    list.size = [](const Scenario& s) { return s.obstacles.list.size(); };
    list.resize = [](Scenario& s, std::size_t n) { s.obstacles.list.resize(n); };
  }
  leaf("obstacles.list[].center", STT_FIELD(s.obstacles.list[i].center));
  leaf("obstacles.list[].radius", STT_FIELD(s.obstacles.list[i].radius));
  leaf("obstacles.list[].velocity", STT_FIELD(s.obstacles.list[i].velocity));
  {
    Binding& random = bind("obstacles.random");
    STT_OPTIONAL(random, obstacles.random);
  }
  leaf(
      "obstacles.random.count",
      [](const Scenario& s, std::size_t) -> Value {
        if (s.obstacles.random->count < 0) {
          throw std::invalid_argument("obstacles.random.count: " +
                                      std::to_string(s.obstacles.random->count) + " is negative");
        }
        return static_cast<std::uint64_t>(s.obstacles.random->count);
      },
      [](Scenario& s, std::size_t, const Value& v) {
        // The table's range (at most 100000) keeps it within an int.
        s.obstacles.random->count = static_cast<int>(std::get<std::uint64_t>(v));
      });
  leaf("obstacles.random.seed", STT_FIELD(s.obstacles.random->seed));
  leaf(  // [min, max] in the file, two members in the struct
      "obstacles.random.radius",
      [](const Scenario& s, std::size_t) -> Value {
        Vec range(2);
        range << s.obstacles.random->radius_min, s.obstacles.random->radius_max;
        return range;
      },
      [](Scenario& s, std::size_t, const Value& v) {
        const Vec& range = std::get<Vec>(v);
        s.obstacles.random->radius_min = range(0);
        s.obstacles.random->radius_max = range(1);
      });
  bind("obstacles.random.region");
  leaf("obstacles.random.region.min", STT_FIELD(s.obstacles.random->region_min));
  leaf("obstacles.random.region.max", STT_FIELD(s.obstacles.random->region_max));
  leaf("obstacles.random.min_gap", STT_FIELD(s.obstacles.random->min_gap));
  leaf("obstacles.random.gap_horizon", STT_FIELD(s.obstacles.random->gap_horizon));
  leaf("obstacles.measurement_noise", STT_FIELD(s.obstacles.measurement_noise));
  leaf("obstacles.measurement_seed", STT_FIELD(s.obstacles.measurement_seed));

  bind("sim");
  leaf("sim.dt", STT_FIELD(s.sim.dt));
  leaf("sim.duration", STT_FIELD(s.sim.duration));
  leaf("sim.clock", STT_ENUM(s.sim.clock, kClockModeNames));
  leaf("sim.settle_time", STT_FIELD(s.sim.settle_time));

  {
    Binding& bridge = bind("bridge");
    STT_OPTIONAL(bridge, bridge);
    bridge.applies = [](const Scenario& s) {
      if (s.dimension == 2) return AsTheTableSays();
      return Refused(
          "a differential-drive robot controls a 2-D point, but the task has dimension " +
              std::to_string(s.dimension),
          false);
    };
  }
  leaf("bridge.offset", STT_FIELD(s.bridge->robot.offset));
  leaf("bridge.virtual_mass", STT_FIELD(s.bridge->robot.virtual_mass));
  leaf("bridge.v_max", STT_FIELD(s.bridge->robot.limits.v_max));
  leaf("bridge.omega_max", STT_FIELD(s.bridge->robot.limits.omega_max));
  leaf("bridge.a_max", STT_FIELD(s.bridge->robot.limits.a_max));
  leaf("bridge.alpha_max", STT_FIELD(s.bridge->robot.limits.alpha_max));
  leaf("bridge.watchdog_time", STT_FIELD(s.bridge->robot.watchdog_time));
  leaf("bridge.tracking_error_bound", STT_FIELD(s.bridge->robot.tracking_error_bound));
  leaf("bridge.odom_jump", STT_FIELD(s.bridge->robot.odom_jump));
  leaf("bridge.command_rate", STT_FIELD(s.bridge->command_rate_hz));
  return all;
}

#undef STT_FIELD
#undef STT_ENUM
#undef STT_OPTIONAL

// One binding per table key and no other; leaves have a getter and a setter, list sections a
// size, optional sections (but those whose presence follows from their values) a presence.
void Validate(const std::map<std::string, Binding, std::less<>>& all) {
  std::size_t keys = 0;
  for (const params::Parameter& p : params::Table()) {
    ++keys;
    const auto it = all.find(p.key);
    if (it == all.end())
      throw std::logic_error(std::string("scenario keys: no binding of ") + p.key);
    const Binding& b = it->second;
    const bool section = p.type == params::Type::kSection;
    const bool list = p.type == params::Type::kSectionList;
    if (!section && !list && (b.get == nullptr || b.set == nullptr)) {
      throw std::logic_error(std::string("scenario keys: leaf ") + p.key + " without get/set");
    }
    if (list && (b.size == nullptr || b.resize == nullptr)) {
      throw std::logic_error(std::string("scenario keys: list ") + p.key + " without size");
    }
  }
  if (keys != all.size()) throw std::logic_error("scenario keys: a binding of no table key");
}

}  // namespace

const Binding& BindingOf(std::string_view key) {
  static const std::map<std::string, Binding, std::less<>> all = [] {
    auto made = MakeBindings();
    Validate(made);
    return made;
  }();
  const auto it = all.find(key);
  if (it == all.end()) throw std::logic_error("scenario keys: no binding of " + std::string(key));
  return it->second;
}

}  // namespace stt::scenario_keys
