// The "unknown" plant a scenario configures, as plain data: read by the simulator only, never by
// the controller. Header-only (target stt_plant_config) so that both the YAML loader and the
// Bullet plants use it without depending on each other. Keys and ranges: docs/SCENARIO.md.
#pragma once

#include <cstdint>

#include "stt/enum_names.hpp"
#include "stt/types.hpp"

namespace stt {

enum class PlantModel { kPlanarBody, kQuadrotor, kSpacecraft };

// plant.model: the YAML spelling of each model.
inline constexpr EnumName<PlantModel> kPlantModelNames[] = {
    {PlantModel::kPlanarBody, "planar_body"},
    {PlantModel::kQuadrotor, "quadrotor"},
    {PlantModel::kSpacecraft, "spacecraft"},
};

inline const char* ToString(PlantModel m) { return NameOf(kPlantModelNames, m); }

struct DisturbanceConfig {
  Vec bound;  // |d_i(t)| <= bound_i (N or N m); empty = no disturbance
  std::uint64_t seed = 0;
};

struct PlantConfig {
  PlantModel model = PlantModel::kPlanarBody;
  double mass = 0.0;  // kg (planar_body, quadrotor)
  Vec inertia;        // kg m^2, principal moments (spacecraft)
  // N m, spacecraft: the actuators' limit on each body-torque axis, |(J T(q) J^-1 tau)_i| <=
  // body_torque_max_i (the allocator's output, not the generalized command); empty = not stated.
  // Read by the certificate (condition body_torque[i]) and the run's monitor, not by the plant.
  Vec body_torque_max;
  double damping = 0.0;  // N s/m or N m s/rad, viscous
  DisturbanceConfig disturbance;
  Vec x0;  // configuration at t = 0
  Vec v0;  // velocity at t = 0
};

}  // namespace stt
