# The 2-D case study's task on a differential-drive robot (docs/BRIDGE.md): the stack controls the
# virtual control point L = 0.1 m ahead of the axle of the Bullet robot stt-diffdrive-sim through
# stt-diffdrive-bridge (deploy/launch.sh THIS --plant diffdrive-sim). Realtime (a robot has no
# lockstep), started close to the target, with one moving obstacle the tube bends around (stt-sim
# settles at 41 s, 31 s with the obstacle out of the way), so a run takes under a minute of wall
# time; sim.duration leaves room for the robot's lag. The point mass
# the stack designs for is the bridge's virtual mass (4 kg = 1 / bounds.m_lower); plant.x0 is the
# control point's start (the robot faces the target). The robot's limits allow a point speed of
# min(v_max, L omega_max) = 0.4 m/s > controller.v_max + |p_v| = 0.32 m/s.
name: mobile_robot_2d_diffdrive
method: input_constrained
plant:
  model: planar_body
  mass: 4.0
  damping: 0.2
  disturbance: {bound: [0.1, 0.1], seed: 7}
  x0: [0.0, -0.3]
  v0: [0.0, 0.0]
bounds:
  tau_max: [13.0, 13.0]
  m_lower: 0.25
  m_i: 0.25
  d_max: [0.1, 0.1]
  vm_max: [0.05, 0.05]
task:
  initial: {center: [0.0, -0.3], radius: 0.8}
  target:  {center: [1.2, 1.4], radius: 0.8}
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
    - {center: [0.3, 0.7], radius: 0.15, velocity: [-0.01, 0.0]}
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
