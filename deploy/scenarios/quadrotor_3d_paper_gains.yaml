# The paper's 3-D quadrotor case study (Section VI-B) with the paper's gains, REFUSED by stt-check:
# kept to show where the paper's statement of Lemma 3 and the bound its proof derives disagree
# (docs/CERTIFICATE.md). `stt-check --bound paper` certifies it (required tau = [7.37, 7.37,
# 9.41] N); the sound bound (default) needs a_r = 110 m/s^2 and [23.0, 23.0, 25.1] N against
# 10 N: with v_bar = 3.15 > 1 the stated a_r is not an upper bound. quadrotor_3d.yaml is the
# certified version (k2 = k3 = 0.2, v_bar = 1.1).
# From the paper: tau_bar = [10, 10, 10] N, S = B([1,1,1], 1), T = B([8,8,8], 1), 4 random
# moving obstacles with v_o = 0.1 m/s, k1 = 0.4, k2 = k3 = 1, r_a = 0.6, r_max = 0.54,
# r_min = 0.42 m, mu_v = 0.1, p_v = 0.1, q_v = 0.05.
# Chosen here: v_bar = 3.15 m/s (feasibility needs >= 3.10), epsilon = 0.3, nu = 50, a = 1.
# Plant: translational dynamics WITH gravity (the paper's required tau of [9.06]*3 has no
# gravity term); the controller is model-free, so gravity enters V_M^max on z. That makes the
# z-axis the binding one: with a_r = 34.9 m/s^2 the bound tau_z >= (g + ... + a_r) / m forces a
# light vehicle: mass 0.2 kg, designer's bounds m = 4.8 (mass up to 0.208 kg), m_i = 5.2,
# V_M^max = [0.2, 0.2, 10.0] (drag 0.01 N s/m at <= 3.3 m/s; gravity 9.81 on z), d_bar = 0.05 N.
# The paper's statement of Lemma 3: required tau = [7.37, 7.37, 9.41] N < 10 N.
name: quadrotor_3d_paper_gains
method: input_constrained
plant:
  model: quadrotor
  mass: 0.2
  damping: 0.01
  disturbance: {bound: [0.05, 0.05, 0.05], seed: 11}
  x0: [1.0, 1.0, 1.0]
  v0: [0.0, 0.0, 0.0]
bounds:
  tau_max: [10.0, 10.0, 10.0]
  m_lower: 4.8
  m_i: 5.2
  d_max: [0.05, 0.05, 0.05]
  vm_max: [0.2, 0.2, 10.0]
task:
  initial: {center: [1.0, 1.0, 1.0], radius: 1.0}
  target: {center: [8.0, 8.0, 8.0], radius: 1.0}
tube:
  k1: 0.4
  k2: 1.0
  k3: 1.0
  epsilon: 0.3
  acting_radius: 0.6
  r_max: 0.54
  r_min: 0.42
  nu: 50.0
controller:
  v_max: 3.15
  mu_v: 0.1
  p_v: [0.1, 0.1, 0.1]
  q_v: [0.05, 0.05, 0.05]
  psi_a: 1.0
obstacles:
  speed_bound: 0.1
  random: {count: 4, seed: 5, radius: [0.2, 0.6], region: {min: [2.5, 2.5, 2.5], max: [6.5, 6.5, 6.5]}, min_gap: 1.2}
sim:
  dt: 0.001
  duration: 200.0
  clock: lockstep
