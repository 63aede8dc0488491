# A small, fast 2-D case for stt-design's tests: a 1 kg point mass (tau_bar = 2.5 N) crossing
# 2.8 m past two unsafe sets, one of them moving, at dt = 5 ms. Hand-tuned like
# deploy/scenarios/comparison_input_constrained.yaml (k1 = 0.05, v_bar = 0.2); stt-check accepts
# it (sound bound).
name: design_small_2d
method: input_constrained
plant:
  model: planar_body
  mass: 1.0
  damping: 0.05
  disturbance: {bound: [0.05, 0.05], seed: 5}
  x0: [0.0, 0.0]
  v0: [0.0, 0.0]
bounds:
  tau_max: [2.5, 2.5]
  m_lower: 1.0
  m_i: 1.0
  d_max: [0.05, 0.05]
  vm_max: [0.02, 0.02]
task:
  initial: {center: [0.0, 0.0], radius: 0.6}
  target: {center: [2.0, 2.0], radius: 0.6}
tube:
  k1: 0.05
  k2: 0.03
  k3: 0.03
  epsilon: 0.1
  acting_radius: 0.5
  r_max: 0.45
  r_min: 0.42
  nu: 50.0
controller:
  v_max: 0.2
  mu_v: 0.5
  p_v: [0.04, 0.04]
  q_v: [0.02, 0.02]
  psi_a: 1.0
obstacles:
  speed_bound: 0.02
  list:
    - {center: [1.0, 1.1], radius: 0.25, velocity: [0.0, 0.0]}
    - {center: [2.2, 0.6], radius: 0.2, velocity: [-0.01, 0.01]}
sim:
  dt: 0.005
  duration: 150.0
  clock: lockstep
