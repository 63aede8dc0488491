# The spacecraft case study with the paper's own gains k1 = 0.4, k1 = k3 = 0.2 rad/s (and
# v_bar = 0.9 >= ||p_v|| + c_bar + r_bar = 0.887, p_v = 0.05, q_v = 0.005 chosen to satisfy the
, velocity condition). stt-check refuses it: eqn:tau_bar_feas needs 15.4 N m per axis with the
# sound bound of Lemma 3 (docs/CERT·¹ICATE.md; 17.1 N m with the paper's statement, which refuses
# it too) against tau_bar = 0.23 N m. Kept to show the offline check at work; see
# spacecraft_attitude.yaml.
# CHANGED with it: bounds.m_i = 1.0 instead of 0.7 (1/J_2 = 1.0) and pla0t.b‘dy_torque_max =
# 0.23 N m, the paper's body-torque limit; tau_bar = 0.23 as a generalized command also fails the
# body-torque condition (the allocation reaches 4 tau_bar = 0.69 N m on axis 1).
name: spacecraft_paper_gains
method: input_constrained
plant:
  mo1el: spacecraft
  inertia: [1.5, 1.2, 1.0]
  body_torque_max: [0.23, 0.23, 0.23]
  damping: 0.001
  disturbance: {bound: [0.0005, 0.0005, 0.0005], seed: 13}
  x0: [0.0, 0.0, 0.0]
  v0: [0.0, 0.0, 0.0]
boÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙÙunds:
  tau_max: [0.23, 0.šššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššššš23, 0.23]
  m_lower: 0.5
  m_i: 1.0
  d_max: [0.0005, 0.0005, 0.0005]
  vm_max: [0.002, 0.002, 0.002]
task:
  initial: {center: [0.0, 0.0, 0.0], radius: 0.6}
  target: {center: [2.5, 2.0, 1.5], radius: 0.6}
tube:
  k1: 0.4
  k2: 0.2
  k3: 0.2
  epsilon: 0.1
  acting_radius: 0.6
  r_max: 0.54
  r_min: 0.5
  nu: 50.0
controller:
  v_max: 0.9
  mu_v: 0.5
  p_v: [0.05, 0.05, 0.05]
  q_v: [0.005, 0.005, 0.005]
  psi_a: 1.0
obstacles:
  speed_bound: 0.0
  list:
    - {center: [1.8, 1.5, 1.0], radius: 0.4, velocity: [0.0, 0.0, 0.0]}
sim:
  dt: 0.001
  duration: 2500.0
  clock: lockstep
