#include "stt/feasibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../enum_names_check.hpp"
#include "stt/bounded_transform.hpp"

#include "test_parameters.hpp"

namespace stt {
namespace {

using test::MobileRobot2DDesign;
using test::V2;
using test::V3;

const FeasibilityCondition& Find(const FeasibilityReport& r, const std::string& name) {
  for (const auto& c : r.conditions) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no condition " + name);
}

TEST(TimeModelAndAccelerationBoundNames, NameEachValueOnce) {
  EXPECT_TRUE(
      test::NamesEachValueOnce(kTimeModelNames, TimeModel::kSampled, TimeModel::kContinuous));
  EXPECT_TRUE(test::NamesEachValueOnce(kAccelerationBoundNames, AccelerationBound::kSound,
                                       AccelerationBound::kPaper));
  EXPECT_STREQ(ToString(TimeModel::kContinuous), "continuous");
  EXPECT_STREQ(ToString(AccelerationBound::kPaper), "paper");
}

TEST(TubeRateBounds, MatchLemmaSttBound) {
  const TubeRateBounds b = ComputeTubeRateBounds(0.06, 0.03, 0.04, 0.025);
  EXPECT_DOUBLE_EQ(b.center_rate, 0.06);
  EXPECT_DOUBLE_EQ(b.radius_rate, 0.085);
  EXPECT_DOUBLE_EQ(ComputeTubeRateBounds(0.01, 0.03, 0.04, 0.0).center_rate, 0.05);
}

TEST(ReferenceAccelerationBound, PaperStatementMatchesLemmaArByHand) {
  const BoundedTransformConstants psi{1.5, 1.0, 1.25};
  const TubeRateBounds rates{0.06, 0.085};
  // (alpha + theta) (0.25 + 0.1 + 0.06) / 0.4 + beta 0.085 / 0.4
  const double expected = 2.75 * 0.41 / 0.4 + 0.085 / 0.4;
  EXPECT_NEAR(PaperReferenceAccelerationBound(psi, 0.25, 0.1, rates, 0.4), expected, 1e-14);
}

TEST(ReferenceAccelerationBound, SoundBoundKeepsTheFactorVbarAndDividesByTheGuaranteedRadius) {
  const BoundedTransformConstants psi{1.5, 1.0, 1.25};
  const TubeRateBounds rates{0.06, 0.085};
  // v_bar ((alpha + theta) (0.25 + 0.1 + 0.06) + beta 0.085) / r_lo
  const double expected = 0.25 * (2.75 * 0.41 + 0.085) / 0.39;
  EXPECT_NEAR(SoundReferenceAccelerationBound(psi, 0.25, 0.1, rates, 0.39), expected, 1e-14);
  EXPECT_EQ(SoundReferenceAccelerationBound(psi, 0.25, 0.1, rates, 0.0),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(SoundReferenceAccelerationBound(psi, 0.25, 0.1, rates, -0.1),
            std::numeric_limits<double>::infinity());
}

// v_r(t) = -v_bar Psi(||x - c|| / r) (x - c) / ||x - c|| along the straight motion x + t x_dot,
// c + t c_dot, r + t r_dot; its rate by central differences, independent of any derivation.
double ReferenceAccelerationByFiniteDifferences(const BoundedTransform& psi, double v_bar,
                                                const Vec& x, const Vec& x_dot, const Vec& c,
                                                const Vec& c_dot, double r, double r_dot) {
  auto v_r = [&](double t) -> Vec {
    const Vec z = (x + t * x_dot) - (c + t * c_dot);
    const double dist = z.norm();
    return (-v_bar * psi.value(dist / (r + t * r_dot)) / dist) * z;
  };
  const double h = 1e-6;
  return ((v_r(h) - v_r(-h)) / (2.0 * h)).norm();
}

struct MotionLimits {
  double v_bar, p_v_norm, c_bar, r_bar, r_lo, r_max;
};

// The largest ||dv_r/dt|| over random admissible motions (||x_dot|| <= v_bar + ||p_v||,
// ||c_dot|| <= c_bar, |r_dot| <= r_bar, r in [r_lo, r_max], x inside the tube), plus the
// aligned worst case: x_dot - c_dot outward along e1_hat at full speed, the tube shrinking at
// full rate at its smallest radius, e1 where Psi'(e1) (||z_dot|| + e1 r_bar) peaks.
double LargestReferenceAcceleration(const BoundedTransform& psi, const MotionLimits& m,
                                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  auto unit = [&](int n) {
    Vec v(n);
    for (int k = 0; k < n; ++k) v[k] = g(rng);
    return Vec(v / v.norm());
  };
  double largest = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const int n = 2 + i % 2;
    const double r = m.r_lo + (m.r_max - m.r_lo) * u(rng);
    const Vec c = unit(n);
    const Vec x = c + (r * (0.01 + 0.98 * u(rng))) * unit(n);
    const Vec x_dot = ((m.v_bar + m.p_v_norm) * u(rng)) * unit(n);
    const Vec c_dot = (m.c_bar * u(rng)) * unit(n);
    const double r_dot = m.r_bar * (2.0 * u(rng) - 1.0);
    largest = std::max(largest, ReferenceAccelerationByFiniteDifferences(psi, m.v_bar, x, x_dot, c,
                                                                         c_dot, r, r_dot));
  }
  for (int k = 1; k < 1000; ++k) {
    const double e1 = k / 1000.0;
    const Vec e = Vec::Unit(3, 0);
    const Vec c = Vec::Zero(3);
    const Vec x = (e1 * m.r_lo) * e;
    largest = std::max(largest, ReferenceAccelerationByFiniteDifferences(
                                    psi, m.v_bar, x, (m.v_bar + m.p_v_norm) * e, c, -m.c_bar * e,
                                    m.r_lo, -m.r_bar));
  }
  return largest;
}

TEST(ReferenceAccelerationBound, SoundBoundDominatesTheReferenceAccelerationOfAdmissibleMotions) {
  std::mt19937_64 rng(31);
  const BoundedTransform psi(1.0);
  // The 2-D case study (v_bar < 1) and the quadrotor with the paper's gains (v_bar > 1).
  for (const MotionLimits m : {MotionLimits{0.25, 0.0707, 0.06, 0.085, 0.3984, 0.45},
                               MotionLimits{3.15, 0.1732, 1.4142, 1.5142, 0.4200, 0.54}}) {
    const TubeRateBounds rates{m.c_bar, m.r_bar};
    const double bound =
        SoundReferenceAccelerationBound(psi.constants(), m.v_bar, m.p_v_norm, rates, m.r_lo);
    const double largest = LargestReferenceAcceleration(psi, m, rng);
    EXPECT_LE(largest, bound) << "v_bar " << m.v_bar;
    EXPECT_GT(largest, 0.4 * bound) << "v_bar " << m.v_bar << ": the bound is needlessly loose";
  }
}

// Lemma lemm:a_r as stated drops v_bar: for v_bar > 1 a motion the controller allows exceeds it.
TEST(ReferenceAccelerationBound, PaperStatementIsExceededWhenVbarIsAboveOne) {
  std::mt19937_64 rng(32);
  const BoundedTransform psi(1.0);
  const MotionLimits m{3.15, 0.1732, 1.4142, 1.5142, 0.4200, 0.54};
  const double stated = PaperReferenceAccelerationBound(psi.constants(), m.v_bar, m.p_v_norm,
                                                        TubeRateBounds{m.c_bar, m.r_bar}, 0.42);
  EXPECT_GT(LargestReferenceAcceleration(psi, m, rng), 1.5 * stated);
}

TEST(CheckFeasibility, FindsTheArchitectureExampleFeasibleNeedingAbout3Point3Newtons) {
  const FeasibilityReport r = CheckFeasibility(MobileRobot2DDesign());
  ASSERT_TRUE(r.feasible()) << (r.first_failure() ? r.first_failure()->name : "");
  EXPECT_EQ(r.bound, AccelerationBound::kSound);
  // By hand with alpha 1.534, beta 0.956, theta 1.256 (a = 1):
  // c_bar 0.06, r_bar 0.085, ||p_v|| = 0.0707; required v = 0.2157; r_lo = 0.3984;
  // sound a_r = 0.25 (2.790 * 0.3807 + 0.956 * 0.085) / 0.3984 = 0.7175;
  // tau = 4 (0.05 + 0.025 + 0.0225 + a_r) = 3.26. The paper's statement: a_r = 2.859, 11.82 N.
  EXPECT_NEAR(r.required_v, 0.05 * std::sqrt(2.0) + 0.06 + 0.085, 1e-12);
  EXPECT_NEAR(r.minimum_radius, -std::log(std::exp(-50 * 0.45) + std::exp(-50 * 0.4)) / 50, 1e-15);
  EXPECT_NEAR(r.reference_acceleration, 0.7175, 2e-4);
  EXPECT_NEAR(r.required_tau[0], 3.260, 1e-3);
  EXPECT_NEAR(r.required_tau[1], r.required_tau[0], 1e-12);
  EXPECT_NEAR(Find(r, "tau_bar[0]").margin, 13.0 - r.required_tau[0], 1e-12);
  EXPECT_EQ(r.sound.required_tau, r.required_tau);
  EXPECT_NEAR(r.paper.reference_acceleration, 2.859, 2e-3);
  EXPECT_NEAR(r.paper.required_tau[0], 11.82, 1e-2);
  EXPECT_TRUE(r.sound.feasible);
  EXPECT_TRUE(r.paper.feasible);
}

TEST(CheckFeasibility, UsesThePaperStatementOnlyWhenAskedAndReportsBothBounds) {
  const FeasibilityReport r = CheckFeasibility(MobileRobot2DDesign(), AccelerationBound::kPaper);
  EXPECT_EQ(r.bound, AccelerationBound::kPaper);
  EXPECT_NEAR(r.reference_acceleration, 2.859, 2e-3);
  EXPECT_NEAR(Find(r, "tau_bar[0]").required, 11.82, 1e-2);
  EXPECT_NEAR(r.sound.required_tau[0], 3.260, 1e-3);
}

// The shipped quadrotor of the paper's gains (v_bar = 3.15 m/s): the paper's statement of
// Lemma 3 certifies it, the bound its proof derives needs about 23 N per axis against 10 N.
DesignInputs QuadrotorPaperGains() {
  DesignInputs d;
  d.tube = test::Quadrotor3DTube();
  d.controller = test::Quadrotor3DController();
  d.bounds.tau_max = test::Quadrotor3DTauMax();
  d.bounds.m_lower = 4.8;
  d.bounds.m_i = 5.2;
  d.bounds.d_max = V3(0.05, 0.05, 0.05);
  d.bounds.vm_max = V3(0.2, 0.2, 10.0);
  d.speed_bound = 0.1;
  d.initial_set = Ball{V3(1.0, 1.0, 1.0), 1.0};
  d.target_set = Ball{V3(8.0, 8.0, 8.0), 1.0};
  d.initial_state = PlantState{0.0, V3(1.0, 1.0, 1.0), V3(0.0, 0.0, 0.0)};
  d.sample_period = 0.001;  // sim.dt of quadrotor_3d.yaml
  return d;
}

TEST(CheckFeasibility, RefusesTheQuadrotorWithThePaperGainsThatThePaperStatementCertifies) {
  const FeasibilityReport r = CheckFeasibility(QuadrotorPaperGains());
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.first_failure()->name, "tau_bar[0]");
  EXPECT_NEAR(r.required_tau[0], 23.01, 1e-2);
  EXPECT_NEAR(r.required_tau[2], 25.05, 1e-2);
  EXPECT_FALSE(r.sound.feasible);
  EXPECT_TRUE(r.paper.feasible);  // the paper's verdict, wrong
  EXPECT_NEAR(r.paper.required_tau[0], 7.371, 1e-3);
  // The paper's certificate is its bound in continuous time; sampled at dt even its bound refuses
  // (the sampled-data funnel, index ~2.5).
  EXPECT_TRUE(
      CheckFeasibility(QuadrotorPaperGains(), AccelerationBound::kPaper, TimeModel::kContinuous)
          .feasible());
  const FeasibilityReport sampled_paper =
      CheckFeasibility(QuadrotorPaperGains(), AccelerationBound::kPaper);
  EXPECT_FALSE(sampled_paper.feasible());
  EXPECT_EQ(sampled_paper.first_failure()->name.rfind("sampled_funnel[", 0), 0u)
      << sampled_paper.failure_message();
}

// exp(-nu r) underflows to 0 for nu r > ~745: the literal formula gave r_lo = +inf.
TEST(CheckFeasibility, KeepsTheGuaranteedRadiusFiniteForALargeNuAndRefusesAStartOutsideIt) {
  DesignInputs d = MobileRobot2DDesign();
  d.tube.nu = 2000.0;
  d.initial_state.x[0] += 0.44;  // inside S (0.8), outside every tube radius (<= 0.4)
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_TRUE(std::isfinite(r.minimum_radius));
  EXPECT_NEAR(r.minimum_radius, 0.4 - std::log1p(std::exp(-2000.0 * 0.05)) / 2000.0, 1e-15);
  EXPECT_FALSE(Find(r, "x(0)_in_Gamma(0)").holds);
  EXPECT_TRUE(Find(r, "x(0)_in_S").holds);
  EXPECT_FALSE(r.feasible());
  EXPECT_NEAR(GuaranteedTubeRadius(0.45, 0.4, 1e6), 0.4, 1e-15);
  EXPECT_NEAR(GuaranteedTubeRadius(0.4, 0.45, 1e6), 0.4, 1e-15);
}

// A start with v(0) != 0 that is inside the funnel when v_r(0) is taken at the guaranteed radius
// (0.398) but not at the radius the tube actually starts with (r_max = 0.45, no unsafe set):
// the controller's first step has |eps_v| = 1.43.
TEST(CheckFeasibility, ChecksTheInitialFunnelAtTheRadiusTheRunStartsFrom) {
  DesignInputs d = MobileRobot2DDesign();
  d.initial_state.x = d.tube.start + V2(0.3, 0.0);
  d.initial_state.v = V2(-0.28, 0.0);
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_DOUBLE_EQ(r.initial_radius, 0.45);
  EXPECT_TRUE(Find(r, "x(0)_in_Gamma(0)").holds);
  EXPECT_FALSE(Find(r, "|e_v(0)|<p_v[0]").holds);
  EXPECT_FALSE(r.feasible());
  // What the run does at step 0, with the same tube and controller.
  const TubeGenerator tube(d.tube);
  const TubeSample s0 = tube.evaluate(tube.initial_state(), {});
  const ControlOutput u0 =
      InputConstrainedController(d.controller, d.bounds.tau_max).compute(d.initial_state, s0);
  EXPECT_GT(std::fabs(u0.eps_v[0]), 1.0);
  EXPECT_NEAR(Find(r, "|e_v(0)|<p_v[0]").required, std::fabs(u0.e_v[0]), 1e-15);
}

// The run's tube starts from the tracker's estimates (inflated balls) or from unsafe sets the
// design does not list, so r(0) can be anything down to the guaranteed radius: a start inside the
// funnel at r(0) = r_max but outside it at r_lo is refused.
TEST(CheckFeasibility, ChecksTheInitialFunnelForEveryStartRadiusDownToTheGuaranteedOne) {
  DesignInputs d = MobileRobot2DDesign();
  d.controller.v_max = 1.0;
  const BoundedTransform psi(1.0);
  d.initial_state.x = d.tube.start + V2(0.2, 0.0);
  d.initial_state.v = V2(-psi.value(0.2 / 0.45), 0.0);  // e_v(0) = 0 at r(0) = r_max
  const FeasibilityReport r = CheckFeasibility(d);
  const FeasibilityCondition& funnel = Find(r, "|e_v(0)|<p_v[0]");
  EXPECT_FALSE(funnel.holds);
  EXPECT_NEAR(funnel.required, psi.value(0.2 / r.minimum_radius) - psi.value(0.2 / 0.45), 1e-15);
  EXPECT_GT(funnel.required, 0.06);
}

// The same start with the tube starting next to an unsafe set: r(0) is then the smooth minimum
// of r_max and d1(0), as the tube computes it.
TEST(CheckFeasibility, TakesTheInitialRadiusFromTheTubeAtTheUnsafeSetsOfTimeZero) {
  DesignInputs d = MobileRobot2DDesign();
  Obstacle o;
  o.id = 3;
  o.center = d.tube.start + V2(0.0, 0.65);
  o.radius = 0.2;
  o.velocity = V2(0.0, 0.0);
  d.initial_obstacles = {o};  // d1(0) = 0.45
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_NEAR(r.initial_radius, SmoothMinRadius(0.45, 0.45, 50.0).radius, 1e-15);
  EXPECT_TRUE(r.feasible()) << r.failure_message();
}

TEST(CheckFeasibility, RefusesTooLittleTorqueNamingTheAxisAndTheNumbers) {
  DesignInputs d = MobileRobot2DDesign();
  d.bounds.tau_max = V2(13.0, 3.0);
  const FeasibilityReport r = CheckFeasibility(d);
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.first_failure()->name, "tau_bar[1]");
  EXPECT_NEAR(r.first_failure()->required, 3.260, 1e-3);
  EXPECT_DOUBLE_EQ(r.first_failure()->available, 3.0);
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
      {"k2>v_o", [](DesignInputs& d) { d.speed_bound = 0.031; }},
      {"k2>v_o", [](DesignInputs& d) { d.speed_bound = 0.03; }},  // = k2: dJ/dt can be 0
      {"nu",
       [](DesignInputs& d) {  // r_max < r_min: ln 2 / r_min = 1.73 is not enough
         d.tube.r_max = 0.1;
         d.tube.nu = 2.0;
       }},
      {"r_a>r_min", [](DesignInputs& d) { d.tube.r_min = 0.5; }},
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

// sup over [0, 1] of k Psi(s) - s (sign +1) or s - k Psi(s) (sign -1) on a grid 100x finer than
// the certificate's: an independent estimate of what the index bounds from above.
double FineSup(const BoundedTransform& psi, double k, double sign) {
  double best = -1e300;
  for (int g = 0; g <= 400000; ++g) {
    const double s = g / 400000.0;
    best = std::max(best, sign * (k * psi.value(s) - s));
  }
  return best;
}

TEST(SampledDataFunnel, IsTheWorstOneStepExcursionPlusTheDriftInFunnelWidths) {
  DesignInputs d = MobileRobot2DDesign();
  d.sample_period = 0.002;
  d.controller.psi_a = 1.5;
  d.bounds.tau_max = V2(40.0, 13.0);
  d.controller.q_v = V2(0.01, 0.02);
  const FeasibilityReport r = CheckFeasibility(d);
  const BoundedTransform psi(1.5);
  const PlantBounds& b = d.bounds;
  const ControllerParameters& c = d.controller;
  // a_r,step: a_r plus v_bar (alpha + theta) dt ||m_i tau_bar + V_M^max + m_i d_bar|| / r_lo.
  const Vec accel = b.m_i * b.tau_max + b.vm_max + b.m_i * b.d_max;
  const double a_step = r.reference_acceleration + c.v_max * (r.psi.alpha + r.psi.theta) *
                                                       d.sample_period * accel.norm() /
                                                       r.minimum_radius;
  EXPECT_NEAR(r.sampled.reference_acceleration_step, a_step, 1e-12 * a_step);
  for (int i = 0; i < 2; ++i) {
    const double dt = d.sample_period;
    const double k_hi = dt * b.m_i * b.tau_max[i] / c.q_v[i];
    const double k_lo = dt * b.m_lower * b.tau_max[i] / c.q_v[i];
    const double drift =
        dt * (b.vm_max[i] + b.m_i * b.d_max[i] + c.mu_v * (c.p_v[i] - c.q_v[i]) + a_step) /
        c.q_v[i];
    EXPECT_NEAR(r.sampled.drift[i], drift, 1e-12);
    const double exact = std::max(FineSup(psi, k_hi, 1.0), FineSup(psi, k_lo, -1.0)) + drift;
    // An upper bound, and a close one.
    EXPECT_GE(r.sampled.index[i], exact) << i;
    EXPECT_LT(r.sampled.index[i], exact + 2e-3) << i;
  }
  // Axis 0 (K_hi = 0.002 * 4 * 40 / 0.01 = 32) can be thrown across the funnel in one step; axis 1
  // (K_hi = 5.2, q_v twice as wide) cannot... unless the jump is what decides: both are checked.
  EXPECT_GT(r.sampled.index[0], 1.0);
  EXPECT_FALSE(Find(r, "sampled_funnel[0]").holds);
  EXPECT_NEAR(Find(r, "sampled_funnel[0]").required, r.sampled.index[0], 0.0);
  EXPECT_EQ(Find(r, "sampled_funnel[0]").available, 1.0);
  EXPECT_FALSE(r.feasible());
  EXPECT_TRUE(r.sound.feasible);  // the continuous-time verdict accepts it
  // The continuous-time model drops the rows and accepts.
  const FeasibilityReport continuous =
      CheckFeasibility(d, AccelerationBound::kSound, TimeModel::kContinuous);
  EXPECT_TRUE(continuous.feasible()) << continuous.failure_message();
  for (const FeasibilityCondition& row : continuous.conditions) {
    EXPECT_NE(row.name.rfind("sampled_funnel", 0), 0u);
  }
  EXPECT_EQ(continuous.sampled.index, r.sampled.index);  // still computed, for the comparison
}

TEST(SampledDataFunnel, NeedsTauBarAboveTheOneStepRequirementAsDtShrinks) {
  // As dt -> 0 the jump vanishes and the index tends to 1 - (K_lo - D): from eps just below 1 the
  // held full command must beat the drift of one step, i.e. tau_bar > the requirement with
  // a_r,step. So a tau_bar at the continuous-time requirement fails, one a little above passes.
  DesignInputs d = MobileRobot2DDesign();
  d.sample_period = 1e-5;
  FeasibilityReport r = CheckFeasibility(d);
  ASSERT_TRUE(r.feasible()) << r.failure_message();
  EXPECT_LT(r.sampled.index.maxCoeff(), 1.0);
  EXPECT_GT(r.sampled.index.maxCoeff(), 0.95);
  d.bounds.tau_max = r.required_tau;
  r = CheckFeasibility(d);
  EXPECT_TRUE(r.sound.feasible);  // continuous time: tau_bar = required passes
  EXPECT_FALSE(r.sampled.holds);
  d.bounds.tau_max *= 1.001;
  EXPECT_TRUE(CheckFeasibility(d).feasible()) << CheckFeasibility(d).failure_message();
}

TEST(SampledDataFunnel, FailsWithoutASamplePeriod) {
  DesignInputs d = MobileRobot2DDesign();
  d.sample_period = 0.0;
  const FeasibilityReport r = CheckFeasibility(d);
  EXPECT_FALSE(r.feasible());
  EXPECT_FALSE(Find(r, "sampled_funnel[0]").holds);
  EXPECT_TRUE(CheckFeasibility(d, AccelerationBound::kSound, TimeModel::kContinuous).feasible());
}

}  // namespace
}  // namespace stt
