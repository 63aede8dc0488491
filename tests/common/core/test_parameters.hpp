// Parameter sets of the shipped case studies and small value builders, shared by the core tests
// and tests/benchmarks/bench_core.cpp. Each set is read from the scenario file it names (the
// scenario loader is a test dependency only; the core links no YAML): the hand-computed numbers of
// the tests rest on those files, so a scenario edited shows up as failing tests, not as tests of
// values no file holds any more.
#pragma once

#include <map>
#include <string>

#include "../test_vec.hpp"
#include "stt/controller.hpp"
#include "stt/feasibility.hpp"
#include "stt/rt_stt.hpp"
#include "stt/scenario.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"

namespace stt::test {

// The parameter sets of a shipped scenario, loaded once per file.
inline const Scenario& Shipped(const std::string& file) {
  static std::map<std::string, Scenario> loaded;
  auto it = loaded.find(file);
  if (it == loaded.end()) {
    it = loaded
             .emplace(file, LoadScenario(std::string(STT_SOURCE_DIR) + "/deploy/scenarios/" + file))
             .first;
  }
  return it->second;
}

// --- deploy/scenarios/mobile_robot_2d.yaml (the paper's 2-D case study, Section VI-A) ---------

inline TubeParameters MobileRobot2DTube() { return Shipped("mobile_robot_2d.yaml").tube; }
inline ControllerParameters MobileRobot2DController() {
  return Shipped("mobile_robot_2d.yaml").controller;
}
// bounds.tau_max, the plant's input bound the controller is constructed with.
inline Vec MobileRobot2DTauMax() { return Shipped("mobile_robot_2d.yaml").bounds.tau_max; }

// The whole design of the scenario but its obstacles and horizon (stt-check: required tau =
// 11.82 N).
inline DesignInputs MobileRobot2DDesign() {
  DesignInputs d = DesignFromScenario(Shipped("mobile_robot_2d.yaml"));
  d.initial_obstacles.clear();
  d.horizon = 0.0;
  return d;
}

// --- deploy/scenarios/quadrotor_3d_paper_gains.yaml (the paper's gains: v_bar = 3.15 m/s) ------

inline TubeParameters Quadrotor3DTube() { return Shipped("quadrotor_3d_paper_gains.yaml").tube; }
inline ControllerParameters Quadrotor3DController() {
  return Shipped("quadrotor_3d_paper_gains.yaml").controller;
}
inline Vec Quadrotor3DTauMax() { return Shipped("quadrotor_3d_paper_gains.yaml").bounds.tau_max; }

// --- deploy/scenarios/spacecraft_attitude.yaml (Section VI-C, the thin tube the certificate takes)

inline TubeParameters SpacecraftAttitudeTube() { return Shipped("spacecraft_attitude.yaml").tube; }
inline ControllerParameters SpacecraftAttitudeController() {
  return Shipped("spacecraft_attitude.yaml").controller;
}

// The whole design, with its unsafe attitude, body-torque limit, Euler-angle model and horizon.
inline DesignInputs SpacecraftAttitudeDesign() {
  return DesignFromScenario(Shipped("spacecraft_attitude.yaml"));
}

// --- deploy/scenarios/comparison_rt_stt.yaml (the Real-Time STT baseline, Section VII-A) -------

inline TubeParameters ComparisonTube() { return Shipped("comparison_rt_stt.yaml").tube; }
inline ControllerParameters ComparisonController() {
  return Shipped("comparison_rt_stt.yaml").controller;
}
inline RtSttParameters ComparisonRtStt() { return *Shipped("comparison_rt_stt.yaml").rt_stt; }
inline Vec ComparisonTauMax() { return Shipped("comparison_rt_stt.yaml").bounds.tau_max; }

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
