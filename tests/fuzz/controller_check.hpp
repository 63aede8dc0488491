// The core check shared by the plant-state and tube targets: the controller stage, fed an
// accepted sample, commands a finite tau within the input bound |tau_i| <= tau_max_i.
#pragma once

#include "message_harness.hpp"
#include "stt/stages.hpp"

namespace stt::fuzz {

struct ControllerFixture {
  explicit ControllerFixture(int n)
      : scenario(ScenarioOfDimension(n)), controller(scenario), tubes(scenario) {
    nominal_tube = tubes.Evaluate(tubes.InitialState(), 0.0, TrackerOutput{});
    nominal_state.t = 0.0;
    nominal_state.x = scenario.initial_set.center;
    nominal_state.v = Vec::Zero(n);
  }
  const Scenario& scenario;
  ControllerStage controller;
  TubeStage tubes;
  TubeSample nominal_tube;
  PlantState nominal_state;
};

inline const ControllerFixture& Controller(int n) {
  static const ControllerFixture planar(2), spatial(3);
  return n == 2 ? planar : spatial;
}

inline void ExpectWithinInputBound(const char* target, const Vec& tau, const ControllerFixture& f,
                                   const char* what) {
  const Vec& tau_max = f.scenario.bounds.tau_max;
  Expect(FiniteOfLength(tau, static_cast<int>(tau_max.size())), target,
         std::string(what) + ": tau is not finite of length n");
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    Expect(std::abs(tau[i]) <= tau_max[i] * (1.0 + 1e-12), target,
           std::string(what) + ": |tau_" + std::to_string(i) +
               "| = " + std::to_string(std::abs(tau[i])) +
               " exceeds tau_max = " + std::to_string(tau_max[i]));
  }
}

}  // namespace stt::fuzz
