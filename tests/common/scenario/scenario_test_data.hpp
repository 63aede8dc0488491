// Valid scenario texts shared by the scenario tests.
#pragma once

#include <string>

namespace stt::test {

// The 2-D case study's tube and controller sections, in both 2-D texts below.
inline const std::string kTubeAndController2d = R"(tube:
  k1: 0.06
  k2: 0.03
  k3: 0.03
  epsilon: 0.1
  acting_radius: 0.5
  r_max: 0.45
  r_min: 0.4
  nu: 50.0
controller:
  v_max: 0.25
  mu_v: 0.5
  p_v: [0.05, 0.05]
  q_v: [0.005, 0.005]
  psi_a: 1.0
)";

// The starting design's example scenario (the paper's 2-D case study), minus the two entries that
// example shows only to document the schema and that are refused in a real file: plant.inertia
// (spacecraft only) and rt_stt (only with method: rt_stt). Every other key, optional ones included,
// is present. One key per line so that table-driven tests can mutate a single line.
inline const std::string kValid2d = R"(name: mobile_robot_2d
method: input_constrained
plant:
  model: planar_body
  mass: 4.0
  damping: 0.2
  disturbance: {bound: [0.1, 0.1], seed: 7}
  x0: [0.0, -0.3]
  v0: [0.01, 0.02]
bounds:
  tau_max: [13.0, 13.0]
  m_lower: 0.25
  m_i: 0.25
  d_max: [0.1, 0.1]
  vm_max: [0.05, 0.05]
  domain: {min: [-20.0, -20.0], max: [20.0, 20.0]}
task:
  initial: {center: [0.0, -0.3], radius: 0.8}
  target:  {center: [3.0, 3.0], radius: 0.8}
)" + kTubeAndController2d + R"(obstacles:
  speed_bound: 0.025
  measurement_noise: 0.002
  measurement_seed: 11
  list:
    - {center: [1.0, 1.2], radius: 0.2, velocity: [0.01, -0.02]}
    - {center: [2.0, 0.5], radius: 0.3, velocity: [0.0, 0.0]}
  random: {count: 20, seed: 3, radius: [0.1, 0.25], region: {min: [-1, -1], max: [4, 4]}}
sim:
  dt: 0.001
  duration: 400.0
  clock: realtime
  settle_time: 2.5
)";

// Only the required keys: every optional key takes its default.
inline const std::string kMinimal2d = R"(name: minimal
plant:
  model: quadrotor
  mass: 1.2
  damping: 0.0
  x0: [0.0, 0.0]
bounds:
  tau_max: [13.0, 12.0]
  m_lower: 0.25
  m_i: 0.5
  d_max: [0.0, 0.0]
  vm_max: [0.0, 0.0]
task:
  initial: {center: [0.0, 0.0], radius: 0.8}
  target: {center: [3.0, 3.0], radius: 0.7}
)" + kTubeAndController2d + R"(obstacles:
  speed_bound: 0.0
sim:
  dt: 0.01
  duration: 100.0
)";

// A 3-D spacecraft run with the RT-STT baseline.
inline const std::string kValid3dRtStt = R"(name: spacecraft_rt_stt
method: rt_stt
plant:
  model: spacecraft
  inertia: [1.5, 1.2, 1.0]
  body_torque_max: [5.0, 5.0, 5.0]
  damping: 0.05
  x0: [0.1, 0.0, -0.1]
bounds:
  tau_max: [2.0, 2.0, 1.5]
  m_lower: 0.6
  m_i: 0.9
  d_max: [0.01, 0.01, 0.01]
  vm_max: [0.02, 0.02, 0.02]
task:
  initial: {center: [0.0, 0.0, 0.0], radius: 0.5}
  target: {center: [1.0, 1.0, 1.0], radius: 0.4}
tube:
  k1: 0.05
  k2: 0.02
  k3: 0.02
  epsilon: 0.1
  acting_radius: 0.3
  r_max: 0.3
  r_min: 0.2
  nu: 40.0
controller:
  v_max: 0.2
  mu_v: 0.4
  p_v: [0.05, 0.06, 0.07]
  q_v: [0.005, 0.006, 0.007]
  psi_a: 2.0
rt_stt:
  t_c: 200.0
  gain: 10.0
obstacles:
  speed_bound: 0.01
  list:
    - {center: [0.5, 0.5, 0.5], radius: 0.1, velocity: [0.0, 0.0, 0.01]}
  random: {count: 5, seed: 9, radius: [0.05, 0.05], region: {min: [-1, -1, -1], max: [2, 2, 2]}}
sim:
  dt: 0.002
  duration: 300.0
  clock: lockstep
)";

}  // namespace stt::test
