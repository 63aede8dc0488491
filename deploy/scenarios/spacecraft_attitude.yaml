# The paper's spacecraft attitude case study (Section VI-C), made certifiable.
# From the paper: J = diag(1.5, 1.2, 1.0) kg m^2, tau_bar = [0.23]*3 N m (body torque), q(0) = 0,
# q_d = [2.5, 2.0, 1.5] rad, one static unsafe attitude B([1.8, 1.5, 1.0], 0.4 rad).
# NOT from the paper: its gains k1 = 0.4, k2 = k3 = 0.2 do not satisfy its own condition
# eqn:tau_bar_feas (15.4 N m per axis needed with the sound bound of Lemma 3; see
# spacecraft_paper_gains.yaml, which stt-check refuses), and its tube (r_a = 0.6, r_max = 0.54
# rad) cannot be certified at all: q_d has psi = 1.5 rad, 0.071 rad from the Euler singularity
# psi = pi/2 where V_M is unbounded, so any tube ball of radius 0.54 around q_d reaches past it
# (conditions domain[2] and vm_max[i], docs/CERTIFICATE.md, "Premises on the tube").
# CHANGED, the tube: a thin one that keeps every ball inside |psi| <= 1.555 rad: r_max = 0.05,
# r_min = 0.04, r_a = 0.06 rad (the unsafe attitude's acting region then reaches psi = 1.0 + 0.4
# + 0.04 + 0.06 = 1.50, plus r_max and a step: 1.550; the target's tube 1.5 + 0.05), nu = 300
# (guaranteed radius 0.0398 of r_min 0.04).
# CHANGED, the bounds: bounds.domain keeps |psi| <= 1.555 (phi and theta do not enter V_M and are
# left open); bounds.vm_max = [0.0155, 0.0155, 0.00025] rad/s^2 covers the certificate's bound of
# Euler's equations there (1 / cos 1.555 = 63.7 on axes 0 and 1) at ||q_dot|| <= v_bar + ||p_v||
# = 0.0097 rad/s, J in [1/m_i, 1/m_lower] = [1, 2] kg m^2 and damping 0.001 (rows vm_max[i]).
# CHANGED, the gains: k1 = 0.003, k2 = k3 = 0.0015 rad/s, v_bar = 0.008 rad/s (the speed V_M is
# bounded at); p_v = 0.001, q_v = 0.0002 rad/s, mu_v = 0.5, epsilon = 0.1, a = 1. stt-sim reaches
# T at about 1211 s (the paper: 202 s).
# bounds.tau_max = 0.075 N m, not the paper's 0.23: 0.23 N m bounds the body torque of Euler's
# equations, stated as plant.body_torque_max; the controller's tau is the generalized command,
# which the allocator turns into J T(q) J^-1 tau, up to [2.236, 3, 2.236] tau_bar over every
# attitude and inertia the bounds allow (J_i / J_k <= m_i / m_lower = 2; condition body_torque[i]).
# bounds.m_i = 1.0 (1/J_2 = 1.0 bounds M^-1 = J^-1 from above), m_lower = 0.5, d_bar = 0.0005 N m.
# stt-check (sound bound, sampled at dt): required tau = [0.0482, 0.0482, 0.0177] N m < 0.075.
# Plant: Euler angles in the sequence R = Rx(phi) Rz(psi) Ry(theta), singular at psi = +-pi/2;
# tau is a per-axis command that the torque allocator maps to body torque J T(q) J^-1 tau, so
# q_ddot = J^-1 tau + V_M (see common/plant/.../plant.hpp).
# S = B(0, 0.6) and T = B(q_d, 0.6).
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
  vm_max: [0.0155, 0.0155, 0.00025]
  domain: {min: [-1000, -1000, -1.555], max: [1000, 1000, 1.555]}
task:
  initial: {center: [0.0, 0.0, 0.0], radius: 0.6}
  target: {center: [2.5, 2.0, 1.5], radius: 0.6}
tube:
  k1: 0.003
  k2: 0.0015
  k3: 0.0015
  epsilon: 0.1
  acting_radius: 0.06
  r_max: 0.05
  r_min: 0.04
  nu: 300.0
controller:
  v_max: 0.008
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
