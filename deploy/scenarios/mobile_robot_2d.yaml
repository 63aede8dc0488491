# The paper's 2-D mobile robot case study (Section VI-A, "Simulation Results for 2-D").
# From the paper: m = 4 kg, tau_bar = [13, 13] N, d_bar = 0.1, S = B([0,-0.3], 0.8),
# T = B([3,3], 0.8), 20 random moving obstacles with v_o = 0.025 m/s, k1 = 0.06, k2 = k3 = 0.03,
# r_a = 0.5, r_max = 0.45, r_min = 0.4 m, mu_v = 0.5, p_v = 0.05, q_v = 0.005.
# Chosen here (the paper leaves them out): v_bar = 0.25 m/s (feasibility needs >= 0.216),
# epsilon = 0.1, nu = 50 (> ln2 / r_min = 1.73), Psi exponent a = 1, damping 0.2 N s/m, the
# designer's bounds m = m_i = 1/4 (exact mass), V_M^max = 0.05 (damping/m times a 1 m/s speed
# bound, well above the |v| <= v_bar + ||p_v|| the controller allows), the random obstacle draw
# (seed, radii, region).
# stt-check (sound bound of Lemma 3, docs/CERTIFICATE.md): required tau = [3.26, 3.26] N < 13 N.
# No parameter changed for the sound certificate: with v_bar = 0.25 < 1 the paper's statement of
# Lemma 3 (a_r = 2.86, 11.82 N) overstates the bound its proof derives (a_r = 0.72).
# Assumption 4 for the whole run: obstacles.random.gap_horizon = 400 s (= sim.duration) keeps the
# random obstacles' surfaces >= min_gap = 2 r_a apart over the whole run for their constant
# velocities (a draw whose closest approach is nearer is redrawn). With the gap at t = 0 only, 3313
# of 120197 samples had two sets closer than 2 r_a acting at once (docs/CERTIFICATE.md,
# "Assumption 4 in the 2-D case"); now 0 crowded, merged or clamped samples. The draw is a new
# obstacle field: reached at 116.6 s (108.4 s with the old field).
name: mobile_robot_2d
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
  target: {center: [3.0, 3.0], radius: 0.8}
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
  random: {count: 20, seed: 3, radius: [0.1, 0.25], region: {min: [-1.5, -1.5], max: [5.0, 5.0]}, min_gap: 1.0, gap_horizon: 400.0}
sim:
  dt: 0.001
  duration: 400.0
  clock: lockstep
