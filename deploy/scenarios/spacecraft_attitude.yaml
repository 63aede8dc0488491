# The paper's spacecraft attitude case study (Section VI-C), made feasible.
# From the paper: J = diag(1.5, 1.2, 1.0) kg m^2, tau_bar = [0.23]*3 N m (body torque), q(0) = 0,
# q_d = [2.5, 2.0, 1.5] rad, one static unsafe attitude B([1.8, 1.5, 1.0], 0.4 rad), r_a = 0.6,
# r_max = 0.54 rad.
# NOT from the paper: its gains k1 = 0.4, k2 = k3 = 0.2 do not satisfy its own condition
# eqn:tau_bar_feas with these tau_bar and J: they need 15.4 N m per axis with the sound bound of
# Lemma 3 (17.1 N m with the paper's statement; see spacecraft_paper_gains.yaml, which stt-check
# refuses). The gains below were chosen as the largest round ones passing the paper's statement:
# k1 = 0.004, k2 = k3 = 0.002 rad/s, v_bar = 0.0105 rad/s, p_v = 0.001, q_v = 0.0002 rad/s,
# mu_v = 0.5, r_min = 0.5 rad, epsilon = 0.1, nu = 50, a = 1; so the manoeuvre takes ~30 min
# instead of the paper's 202 s.
# CHANGED for the sound certificate: bounds.tau_max = 0.075 N m instead of the paper's 0.23
# (0.12 before the body-torque condition). The paper's 0.23 N m bounds the body torque of Euler's
# equations, now stated as plant.body_torque_max; the controller's tau is the generalized command,
# which the allocator turns into the body torque J T(q) J^-1 tau. Over every attitude and every
# inertia the designer's bounds allow (J_i / J_k <= m_i / m_lower = 2) that is up to
# [2.236, 3, 2.236] tau_bar (condition body_torque[i], docs/CERTIFICATE.md), so tau_bar = 0.075
# keeps the body torque <= [0.168, 0.225, 0.168] N m < 0.23 N m for every run.
# CHANGED: bounds.m_i = 1.0 instead of 0.7: m_i bounds M^-1 = J^-1 from above, and 1/J_2 = 1.0
# (0.7 was below it, so the certificate's m_i d_bar and the sampled-data jump used too small an
# authority).
# stt-check (sound bound, sampled at dt): required tau = [0.0076]*3 N m < 0.075. The paper's
# statement of Lemma 3 would need [0.202]*3 and refuses it (it divides by r_min without the
# factor v_bar).
# Caveat (docs/CERTIFICATE.md): q_d has psi = 1.5, 0.07 rad from the Euler singularity
# psi = pi/2, and the tube around q_d reaches past it, where V_M is unbounded; V_M^max below holds
# on the trajectory this scenario produces (|q_ddot - J^-1 tau| <= 5e-4), not on the whole tube.
# Plant: Euler angles in the sequence R = Rx(phi) Rz(psi) Ry(theta), singular at psi = +-pi/2,
# which this manoeuvre does not cross; tau is a per-axis command that the torque allocator maps
# to body torque J T(q) J^-1 tau, so q_ddot = J^-1 tau + V_M (see common/plant/.../plant.hpp).
# Designer's bounds: m = 0.5 (M^-1 = J^-1 >= 1/1.5, with margin), m_i = 1.0, V_M^max = 0.002
# rad/s^2 (gyroscopic and Euler-rate terms at these rates), d_bar = 0.0005 N m.
# S = B(0, 0.6) and T = B(q_d, 0.6) (radii >= r_max).
name: spacecraft_attitude
method: input_constrained
plant:
  model: spacecraft
  inertia: [1.5, 1.2, 1.0]
  body_torque_max: [0.23, 0.23, 0.23]
  damping: 0.001
  disturbance: {bound: [0.0005, 0.0005, 0.0005], seed: 13}
  x0: [0.0, 0.0, 0.0]
  v0: [0.0, 0.0, 0.0]
bounds:
  tau_max: [0.075, 0.075, 0.075]
  m_lower: 0.5
  m_i: 1.0
  d_max: [0.0005, 0.0005, 0.0005]
  vm_max: [0.002, 0.002, 0.002]
task:
  initial: {center: [0.0, 0.0, 0.0], radius: 0.6}
  target: {center: [2.5, 2.0, 1.5], radius: 0.6}
tube:
  k1: 0.004
  k2: 0.002
  k3: 0.002
  epsilon: 0.1
  acting_radius: 0.6
  r_max: 0.54
  r_min: 0.5
  nu: 50.0
controller:
  v_max: 0.0105
  mu_v: 0.5
  p_v: [0.001, 0.001, 0.001]
  q_v: [0.0002, 0.0002, 0.0002]
  psi_a: 1.0
obstacles:
  speed_bound: 0.0
  list:
    - {center: [1.8, 1.5, 1.0], radius: 0.4, velocity: [0.0, 0.0, 0.0]}
sim:
  dt: 0.001
  duration: 2500.0
  clock: lockstep
