# The paper's comparison (Section VII-A): a 1 kg point mass (Turtlebot3-like) with
# tau_bar = [2.5, 2.5] N among moving obstacles, one heading straight at the robot and one
# sitting in front of the target that moves away later; the robot starts 4.5 cm off the tube
# centre, within the funnel of the proposed design. The paper gives only tau_bar, the mass and
# t_c = 200 s for the baseline; everything else is chosen here so that the proposed design passes
# stt-check: sound bound of Lemma 3 (docs/CERTIFICATE.md) required tau = [0.53, 0.53] N; the
# paper's statement of the lemma gives [2.30, 2.30] N. Nothing changed for the sound certificate. The same tube and controller parameters drive the
# Real-Time STT baseline in comparison_rt_stt.yaml.
name: comparison_input_constrained
method: input_constrained
plant:
  model: planar_body
  mass: 1.0
  damping: 0.05
  disturbance: {bound: [0.05, 0.05], seed: 17}
  x0: [0.04, -0.02]   # starts 4.5 cm off the tube centre (e.g. a localisation offset)
  v0: [0.0, 0.0]
bounds:
  tau_max: [2.5, 2.5]
  m_lower: 1.0
  m_i: 1.0
  d_max: [0.05, 0.05]
  vm_max: [0.02, 0.02]
task:
  initial: {center: [0.0, 0.0], radius: 0.6}
  target: {center: [4.0, 4.0], radius: 0.6}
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
  q_v: [0.004, 0.004]
  psi_a: 1.0
obstacles:
  speed_bound: 0.025
  list:
    - {center: [1.3, 1.3], radius: 0.25, velocity: [-0.0176, -0.0176]}  # heads at the robot
    - {center: [3.2, 3.2], radius: 0.3, velocity: [0.0176, -0.0176]}    # uncovers the target
    - {center: [0.5, 3.0], radius: 0.3, velocity: [0.02, 0.0]}
sim:
  dt: 0.001
  duration: 400.0
  clock: lockstep
