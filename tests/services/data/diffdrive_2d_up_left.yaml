# The second scenario of the diff-drive stack test (tests/services/diffdrive_run.sh): the robot of
# deploy/scenarios/mobile_robot_2d_diffdrive.yaml (same bridge, bounds, tube and controller) on
# another task: up and to the left, past an obstacle moving down across its path (stt-sim settles
# at 43 s, 29 s without the obstacle).
name: diffdrive_2d_up_left
method: input_constrained
plant:
  model: planar_body
  mass: 4.0
  damping: 0.2
  disturbance: {bound: [0.1, 0.1], seed: 7}
  x0: [0.2, -0.2]
  v0: [0.0, 0.0]
bounds:
  tau_max: [13.0, 13.0]
  m_lower: 0.25
  m_i: 0.25
  d_max: [0.1, 0.1]
  vm_max: [0.05, 0.05]
task:
  initial: {center: [0.2, -0.2], radius: 0.8}
  target:  {center: [-1.0, 1.3], radius: 0.8}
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
  measurement_noise: 0.01
  measurement_seed: 11
  list:
    - {center: [-0.7, 0.5], radius: 0.15, velocity: [0.0, -0.01]}
sim:
  dt: 0.001
  duration: 90.0
  settle_time: 2.0
  clock: realtime
bridge:
  offset: 0.1
  virtual_mass: 4.0
  v_max: 0.5
  omega_max: 4.0
  a_max: 1.0
  alpha_max: 8.0
  watchdog_time: 0.1
  tracking_error_bound: 0.05
  odom_jump: 0.05
  command_rate: 100.0
