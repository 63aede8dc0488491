# The paper's 3-D quadrotor case study (Section VI-B).
# From the paper: tau_bar = [10, 10, 10] N, S = B([1,1,1], 1), T = B([8,8,8], 1), 4 random
# moving obstacles with v_o = 0.1 m/s, k1 = 0.4, k2 = k3 = 1, r_a = 0.6, r_max = 0.54,
# r_min = 0.42 m, mu_v = 0.1, p_v = 0.1, q_v = 0.05.
# CHANGED from the paper: k2 = k3 = 0.2 instead of 1 (still > v_o = 0.1), so c_bar = 0.4 and
# v_bar = 1.1 m/s (eqn:v_bar_feas needs >= 1.073) instead of 3.15. Why: the paper's gains need
# v_bar >= 3.10, and the bound Lemma 3's proof derives grows with v_bar^2 (the paper's statement
# drops a factor v_bar, docs/CERTIFICATE.md): a_r = 110 m/s^2 and 23.0 / 25.1 N per axis against
# 10 N. The paper's gains are kept, refused, in quadrotor_3d_paper_gains.yaml. k1 = 0.4 (the
# goal speed) is the paper's, so the reach time is not worse (50.5 s here, 66.9 s in the paper).
# Chosen here: epsilon = 0.3, nu = 50, a = 1.
# Plant: translational dynamics WITH gravity (the paper's required tau of [9.06]*3 has no
# gravity term); the controller is model-free, so gravity enters V_M^max on z, the binding axis.
# Mass 0.2 kg, designer's bounds m = 4.8 (mass up to 0.208 kg), m_i = 5.2,
# V_M^max = [0.2, 0.2, 10.0] (drag 0.01 N s/m at <= 3.3 m/s; gravity 9.81 on z), d_bar = 0.05 N.
# stt-check (sound bound): required tau = [2.91, 2.91, 4.95] N < 10 N (a_r = 13.5 m/s^2; the
# paper's statement gives a_r = 12.3 and [2.65, 2.65, 4.69] N).
name: quadrotor_3d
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
  k2: 0.2
  k3: 0.2
  epsilon: 0.3
  acting_radius: 0.6
  r_max: 0.54
  r_min: 0.42
  nu: 50.0
controller:
  v_max: 1.1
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
