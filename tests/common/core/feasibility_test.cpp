#include "stt/feasibility.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MobileRobot2DDesign;
using test::V2;

const FeasibilityCondition& Find(const FeasibilityReport& r, const std::string& name) {
  for (const auto& c : r.conditions) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no condition " + name);
}

TEST(TubeRateBounds, MatchLemmaSttBound) {
  const TubeRateBounds b = ComputeTubeRateBounds(0.06, 0.03, 0.04, 0.025);
  EXPECT_DOUBLE_EQ(b.center_rate, 0.06);
  EXPECT_DOUBLE_EQ(b.radius_rate, 0.085);
  EXPECT_DOUBLE_EQ(ComputeTubeRateBounds(0.01, 0.03, 0.04, 0.0).center_rate, 0.05);
}

TEST(ReferenceAccelerationBound, MatchesLemmaArByHand) {
  const BoundedTransformConstants psi{1.5, 1.0, 1.25};
  const TubeRateBounds rates{0.06, 0.085};
  // (alpha + theta) (0.25 + 0.1 + 0.06) / 0.4 + beta 0.085 / 0.4
  const double expected = 2.75 * 0.41 / 0.4 + 0.085 / 0.4;
  EXPECT_NEAR(ReferenceAccelerationBound(psi, 0.25, 0.1, rates, 0.4), expected, 1e-14);
}

TEST(CheckFeasibility, FindsTheArchitectureExampleFeasibleNeedingAbout11Point8Newtons) {
  const FeasibilityReport r = CheckFeasibility(MobileRobot2DDesign());
  ASSERT_TRUE(r.feasible()) << (r.first_failure() ? r.first_failure()->name : "");
  // By hand with alpha 1.534, beta 0.956, theta 1.256 (a = 1):
  // c_bar 0.06, r_bar 0.085, ||p_v|| = 0.0707; required v = 0.2157;
  // a_r = 2.790 * 0.3807 / 0.4 + 0.956 * 0.085 / 0.4 = 2.859; tau = 4 (0.05 + 0.025 + 0.0225 + a_r)
  EXPECT_NEAR(r.required_v, 0.05 * std::sqrt(2.0) + 0.06 + 0.085, 1e-12);
  EXPECT_NEAR(r.reference_acceleration, 2.859, 2e-3);
  EXPECT_NEAR(r.required_tau[0], 11.82, 1e-2);
  EXPECT_NEAR(r.required_tau[1], r.required_tau[0], 1e-12);
  EXPECT_NEAR(Find(r, "tau_bar[0]").margin, 13.0 - r.required_tau[0], 1e-12);
}

TEST(CheckFeasibility, RefusesTooLittleTorqueNamingTheAxisAndTheNumbers) {
  DesignInputs d = MobileRobot2DDesign();
  d.controller.tau_max = V2(13.0, 11.0);
  const FeasibilityReport r = CheckFeasibility(d);
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.first_failure()->name, "tau_bar[1]");
  EXPECT_NEAR(r.first_failure()->required, 11.82, 1e-2);
  EXPECT_DOUBLE_EQ(r.first_failure()->available, 11.0);
  EXPECT_TRUE(Find(r, "tau_bar[0]").holds);
}

TEST(CheckFeasibility, RefusesEachSideConditionWhenBroken) {
  struct Case {
    const char* name;
    void (*breaks)(DesignInputs&);
  };
  const Case cases[] = {
      {"v_bar", [](DesignInputs& d) { d.controller.v_max = 0.2; }},
      {"nu", [](DesignInputs& d) { d.tube.nu = 1.5; }},  // ln 2 / 0.4 = 1.733
      {"r_max<=d_S", [](DesignInputs& d) { d.initial_set.radius = 0.4; }},
      {"r_max<=d_T", [](DesignInputs& d) { d.target_set.radius = 0.4; }},
      {"r_max<=r_a", [](DesignInputs& d) { d.tube.acting_radius = 0.44; }},
      {"k2>=v_o", [](DesignInputs& d) { d.speed_bound = 0.031; }},
      {"q_v<p_v[0]", [](DesignInputs& d) { d.controller.q_v[0] = 0.05; }},
      {"x(0)_in_Gamma(0)", [](DesignInputs& d) { d.initial_state.x[0] += 0.44; }},
      {"|e_v(0)|<p_v[1]", [](DesignInputs& d) { d.initial_state.v[1] = 0.06; }},
  };
  for (const Case& c : cases) {
    DesignInputs d = MobileRobot2DDesign();
    c.breaks(d);
    const FeasibilityReport r = CheckFeasibility(d);
    EXPECT_FALSE(Find(r, c.name).holds) << c.name;
    EXPECT_FALSE(r.feasible()) << c.name;
  }
}

TEST(CheckFeasibility, RequiresTheStartToBeClearOfTheInitialUnsafeSets) {
  DesignInputs d = MobileRobot2DDesign();
  Obstacle o;
  o.center = V2(0.5, -0.3);
  o.radius = 0.2;
  o.velocity = V2(0.0, 0.0);
  d.initial_obstacles = {o};  // clearance 0.3 < r_min 0.4
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_FALSE(Find(r, "start_clear").holds);
  EXPECT_NEAR(Find(r, "start_clear").available, 0.3, 1e-15);
}

}  // namespace
}  // namespace stt
