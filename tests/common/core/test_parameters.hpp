// Parameter sets of the shipped case studies and small value builders, shared by the core tests
// and tests/benchmarks/bench_core.cpp. Each set is the scenario file it names, copied by hand:
// when a scenario changes, change its set here (the hand-computed numbers of the tests rest on
// them, so a silent drift would show up as failing tests, not as wrong figures).
#pragma once

#include "stt/controller.hpp"
#include "stt/feasibility.hpp"
#include "stt/rt_stt.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"

namespace stt::test {

inline Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

inline Vec V3(double a, double b, double c) {
  Vec v(3);
  v << a, b, c;
  return v;
}

// --- deploy/scenarios/mobile_robot_2d.yaml (the paper's 2-D case study, Section VI-A) ---------

inline TubeParameters MobileRobot2DTube() {
  TubeParameters p;
  p.start = V2(0.0, -0.3);
  p.target = V2(3.0, 3.0);
  p.target_radius = 0.8;
  p.k1 = 0.06;
  p.k2 = 0.03;
  p.k3 = 0.03;
  p.epsilon = 0.1;
  p.acting_radius = 0.5;
  p.r_max = 0.45;
  p.r_min = 0.4;
  p.nu = 50.0;
  return p;
}

// bounds.tau_max, the plant's input bound the controller is constructed with.
inline Vec MobileRobot2DTauMax() { return V2(13.0, 13.0); }

inline ControllerParameters MobileRobot2DController() {
  ControllerParameters p;
  p.v_max = 0.25;
  p.mu_v = 0.5;
  p.p_v = V2(0.05, 0.05);
  p.q_v = V2(0.005, 0.005);
  p.psi_a = 1.0;
  return p;
}

inline PlantBounds MobileRobot2DBounds() {
  PlantBounds b;
  b.tau_max = MobileRobot2DTauMax();
  b.m_lower = 0.25;
  b.m_i = 0.25;
  b.d_max = V2(0.1, 0.1);
  b.vm_max = V2(0.05, 0.05);
  return b;
}

// The whole design of the scenario but its obstacles (stt-check: required tau = 11.82 N).
inline DesignInputs MobileRobot2DDesign() {
  DesignInputs d;
  d.tube = MobileRobot2DTube();
  d.controller = MobileRobot2DController();
  d.bounds = MobileRobot2DBounds();
  d.speed_bound = 0.025;
  d.initial_set = Ball{V2(0.0, -0.3), 0.8};
  d.target_set = Ball{V2(3.0, 3.0), 0.8};
  d.initial_state = PlantState{0.0, V2(0.0, -0.3), V2(0.0, 0.0)};
  d.sample_period = 0.001;  // sim.dt of the scenario
  return d;
}

// --- deploy/scenarios/quadrotor_3d.yaml ---------------------------------------------------------

inline TubeParameters Quadrotor3DTube() {
  TubeParameters p;
  p.start = V3(1.0, 1.0, 1.0);
  p.target = V3(8.0, 8.0, 8.0);
  p.target_radius = 1.0;
  p.k1 = 0.4;
  p.k2 = 1.0;
  p.k3 = 1.0;
  p.epsilon = 0.3;
  p.acting_radius = 0.6;
  p.r_max = 0.54;
  p.r_min = 0.42;
  p.nu = 50.0;
  return p;
}

// bounds.tau_max, the plant's input bound the controller is constructed with.
inline Vec Quadrotor3DTauMax() { return V3(10.0, 10.0, 10.0); }

inline ControllerParameters Quadrotor3DController() {
  ControllerParameters p;
  p.v_max = 3.15;
  p.mu_v = 0.1;
  p.p_v = V3(0.1, 0.1, 0.1);
  p.q_v = V3(0.05, 0.05, 0.05);
  p.psi_a = 1.0;
  return p;
}

// --- deploy/scenarios/spacecraft_attitude.yaml (Section VI-C, the thin tube the certificate takes)

inline TubeParameters SpacecraftAttitudeTube() {
  TubeParameters p;
  p.start = V3(0.0, 0.0, 0.0);
  p.target = V3(2.5, 2.0, 1.5);
  p.target_radius = 0.6;
  p.k1 = 0.003;
  p.k2 = 0.0015;
  p.k3 = 0.0015;
  p.epsilon = 0.1;
  p.acting_radius = 0.06;
  p.r_max = 0.05;
  p.r_min = 0.04;
  p.nu = 300.0;
  return p;
}

// bounds.tau_max, the plant's input bound the controller is constructed with.
inline Vec SpacecraftAttitudeTauMax() { return V3(0.075, 0.075, 0.075); }

inline ControllerParameters SpacecraftAttitudeController() {
  ControllerParameters p;
  p.v_max = 0.008;
  p.mu_v = 0.5;
  p.p_v = V3(0.001, 0.001, 0.001);
  p.q_v = V3(0.0002, 0.0002, 0.0002);
  p.psi_a = 1.0;
  return p;
}

inline PlantBounds SpacecraftAttitudeBounds() {
  PlantBounds b;
  b.tau_max = SpacecraftAttitudeTauMax();
  b.m_lower = 0.5;
  b.m_i = 1.0;
  b.d_max = V3(0.0005, 0.0005, 0.0005);
  b.vm_max = V3(0.0155, 0.0155, 0.00025);
  b.domain_lower = V3(-1000.0, -1000.0, -1.555);
  b.domain_upper = V3(1000.0, 1000.0, 1.555);
  return b;
}

// The whole design, with its unsafe attitude, body-torque limit and Euler-angle model.
inline DesignInputs SpacecraftAttitudeDesign() {
  DesignInputs d;
  d.tube = SpacecraftAttitudeTube();
  d.controller = SpacecraftAttitudeController();
  d.bounds = SpacecraftAttitudeBounds();
  d.initial_set = Ball{d.tube.start, 0.6};
  d.target_set = Ball{d.tube.target, 0.6};
  d.initial_state = PlantState{0.0, V3(0.0, 0.0, 0.0), V3(0.0, 0.0, 0.0)};
  Obstacle sun;
  sun.id = 0;
  sun.center = V3(1.8, 1.5, 1.0);
  sun.radius = 0.4;
  sun.velocity = V3(0.0, 0.0, 0.0);
  d.initial_obstacles = {sun};
  d.sample_period = 0.001;  // sim.dt
  d.horizon = 2500.0;       // sim.duration
  d.body_torque_max = V3(0.23, 0.23, 0.23);
  d.spacecraft = SpacecraftModel{0.001};  // plant.damping
  return d;
}

// --- deploy/scenarios/comparison_rt_stt.yaml (the Real-Time STT baseline, Section VII-A) -------

inline TubeParameters ComparisonTube() {
  TubeParameters p;
  p.start = V2(0.0, 0.0);
  p.target = V2(4.0, 4.0);
  p.target_radius = 0.6;
  p.k1 = 0.05;
  p.k2 = 0.03;
  p.k3 = 0.03;
  p.epsilon = 0.1;
  p.acting_radius = 0.5;
  p.r_max = 0.45;
  p.r_min = 0.42;
  p.nu = 50.0;
  return p;
}

// bounds.tau_max, the plant's input bound the controller is constructed with.
inline Vec ComparisonTauMax() { return V2(2.5, 2.5); }

inline ControllerParameters ComparisonController() {
  ControllerParameters p;
  p.v_max = 0.2;
  p.mu_v = 0.5;
  p.p_v = V2(0.04, 0.04);
  p.q_v = V2(0.004, 0.004);
  p.psi_a = 1.0;
  return p;
}

inline RtSttParameters ComparisonRtStt() {
  RtSttParameters rt;
  rt.t_c = 200.0;
  rt.gain = 1.0;
  return rt;
}

// --- value builders ---------------------------------------------------------------------------

inline Obstacle MakeObstacle(int id, const Vec& center, double radius, const Vec& velocity) {
  Obstacle o;
  o.id = id;
  o.center = center;
  o.radius = radius;
  o.velocity = velocity;
  return o;
}

// A tube sample at rest: centre c, radius r, zero rates.
inline TubeSample TubeAt(const Vec& center, double radius) {
  TubeSample s;
  s.center = center;
  s.center_rate = Vec::Zero(center.size());
  s.radius = radius;
  return s;
}

}  // namespace stt::test
