# Broken on purpose (a comment line that lost its '#': it begins with ','); see README.md.
, the rest of a comment whose line lost its '#'
name: mobile_robot_2d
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
task:
  initial: {center: [0.0, -0.3], radius: 0.8}
  target:  {center: [3.0, 3.0], radius: 0.8}
tube:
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
obstacles:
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
