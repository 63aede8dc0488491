#include "stt/certificate_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "../test_vec.hpp"
#include "stt/run.hpp"
#include "stt/run_outputs.hpp"

// Counts the heap allocations made while `g_count_allocations` is set, for the test that the
// monitor does not allocate per step: every allocation in this binary goes through malloc
// (operator new included; stt::Vec has a fixed capacity and never allocates).
#if defined(__SANITIZE_ADDRESS__)
#define STT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STT_TEST_ASAN 1
#endif
#endif
namespace {
bool g_count_allocations = false;
std::size_t g_allocations = 0;
}  // namespace
#ifdef STT_TEST_ASAN
// Under AddressSanitizer its allocator owns malloc: a malloc of our own would hand glibc
// memory ASan did not allocate (the runtime aborted at start-up, "CHECK failed: asan_posix.cpp:124
// tsd_key_inited", freeing dlerror's string), so the count uses the sanitizer's allocation hook.
// Declared here: gcc ships no sanitizer headers; the runtime (gcc's and clang's) has it.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void OnMalloc(const volatile void* /*ptr*/, std::size_t /*size*/) {
  if (g_count_allocations) ++g_allocations;
}
void OnFree(const volatile void* /*ptr*/) {}
[[maybe_unused]] const int kAllocationHooks =
    __sanitizer_install_malloc_and_free_hooks(&OnMalloc, &OnFree);
}  // namespace
#else
// Here forwarded to glibc's own.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_count_allocations) ++g_allocations;
  return __libc_malloc(size);
}
#endif

namespace stt {
namespace {

using test::Vec2;

constexpr double kDt = 0.001;  // s
constexpr double kCBar = 0.1;  // units/s
constexpr double kRBar = 0.2;  // units/s
constexpr double kAr = 0.5;    // units/s^2
constexpr double kRLo = 0.3;   // units

std::vector<double> g_probe;  // escapes, so its allocation cannot be optimised away

Scenario TestScenario() {
  Scenario s;
  s.name = "monitor_test";
  s.dimension = 2;
  s.method = Method::kInputConstrained;
  s.bounds.tau_max = Vec::Constant(2, 2.0);
  s.sim.dt = kDt;
  s.sim.clock = ClockMode::kLockstep;
  s.target_set = Ball{Vec::Constant(2, 3.0), 0.5};
  return s;
}

FeasibilityReport TestReport(bool feasible = true) {
  FeasibilityReport r;
  r.rates.center_rate = kCBar;
  r.rates.radius_rate = kRBar;
  r.reference_acceleration = kAr;
  r.minimum_radius = kRLo;
  if (!feasible) {
    FeasibilityCondition refused;
    refused.name = "tau_bar[0]";
    refused.holds = false;
    r.conditions.push_back(refused);
  }
  return r;
}

// Step k of a tube at rest (radius 0.4) and a command with v_r = 0, all within every bound.
StepRecord Step(std::int64_t k) {
  StepRecord r;
  r.k = k;
  r.state.t = static_cast<double>(k) * kDt;
  r.state.x = Vec::Zero(2);
  r.state.v = Vec::Zero(2);
  r.tube.t = r.state.t;
  r.tube.center = Vec::Zero(2);
  r.tube.center_rate = Vec::Zero(2);
  r.tube.radius = 0.4;
  r.control.tau = Vec::Zero(2);
  r.control.v_r = Vec::Zero(2);
  r.control.eps_v = Vec::Zero(2);
  return r;
}

const CertificateEntry& Entry(const CertificateMonitor& m, CertifiedQuantity q) {
  return m.report().entry(q);
}

TEST(CertificateMonitor, CatchesAJumpInTheRadiusThatTheAnalyticRateHides) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  for (std::int64_t k = 0; k < 10; ++k) {
    StepRecord r = Step(k);
    if (k >= 5) r.tube.radius = 0.39;  // a 1 cm jump in one step: 10 units/s, radius_rate = 0
    monitor.add(r);
  }
  const CertificateEntry& e = Entry(monitor, CertifiedQuantity::kRadiusRate);
  EXPECT_EQ(e.inside.samples, 9);
  EXPECT_EQ(e.inside.exceedances, 1);
  EXPECT_NEAR(e.inside.observed, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.inside.t, 5 * kDt);
  EXPECT_NEAR(e.ratio(), 10.0 / kRBar, 1e-6);
  EXPECT_FALSE(e.holds());
  EXPECT_EQ(e.analytic, 0.0);
  EXPECT_EQ(monitor.report().exceeded(),
            std::vector<std::string>{"certificate exceeded: radius_rate"});
}

TEST(CertificateMonitor, HoldsAReferenceRampAtExactlyTheBoundAndFailsOneAboveIt) {
  for (const double slope : {kAr, kAr * (1.0 + 1e-7)}) {
    CertificateMonitor monitor(TestScenario(), TestReport());
    // Not at the origin, so the differences carry rounding: the tolerance must absorb it.
    for (std::int64_t k = 0; k < 2000; ++k) {
      StepRecord r = Step(k);
      r.control.v_r = Vec2(0.6, -0.8) * (0.3 + slope * r.state.t);
      monitor.add(r);
    }
    const CertificateEntry& e = Entry(monitor, CertifiedQuantity::kReferenceAcceleration);
    EXPECT_EQ(e.inside.samples, 1999);
    EXPECT_NEAR(e.ratio(), slope / kAr, 1e-10);
    if (slope == kAr) {
      EXPECT_TRUE(e.holds()) << "observed " << e.inside.observed;
      EXPECT_TRUE(monitor.report().exceeded().empty());
    } else {
      EXPECT_FALSE(e.holds());
      EXPECT_GT(e.inside.exceedances, 1000);
      EXPECT_EQ(monitor.report().exceeded(),
                std::vector<std::string>{"certificate exceeded: reference_acceleration"});
    }
  }
}

TEST(CertificateMonitor, DoesNotDifferenceTheFirstStep) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  // The first step starts far from zero in every differenced quantity; only its successor moves
  // (within the bounds).
  StepRecord first = Step(0);
  first.tube.center = Vec2(5.0, 5.0);
  first.control.v_r = Vec2(0.25, 0.0);
  monitor.add(first);
  EXPECT_EQ(monitor.report().tube_pairs, 0);
  EXPECT_EQ(monitor.report().reference_pairs, 0);
  EXPECT_EQ(Entry(monitor, CertifiedQuantity::kCenterRate).inside.samples, 0);
  EXPECT_TRUE(std::isnan(Entry(monitor, CertifiedQuantity::kCenterRate).ratio()));
  StepRecord second = Step(1);
  second.tube.center = Vec2(5.0 + 0.5 * kCBar * kDt, 5.0);
  second.control.v_r = Vec2(0.25 + 0.5 * kAr * kDt, 0.0);
  monitor.add(second);
  EXPECT_EQ(monitor.report().tube_pairs, 1);
  EXPECT_EQ(monitor.report().reference_pairs, 1);
  EXPECT_NEAR(Entry(monitor, CertifiedQuantity::kCenterRate).ratio(), 0.5, 1e-9);
  EXPECT_NEAR(Entry(monitor, CertifiedQuantity::kReferenceAcceleration).ratio(), 0.5, 1e-9);
  EXPECT_TRUE(monitor.report().exceeded().empty());
}

TEST(CertificateMonitor, DoesNotDifferenceACommandThatIsNotTheLaws) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  for (std::int64_t k = 0; k < 6; ++k) {
    StepRecord r = Step(k);
    r.control.v_r = Vec2(0.2, 0.0);
    if (k == 2) {  // the stale brake: v_r = 0, a jump of 200 units/s^2 each way
      r.control.v_r = Vec::Zero(2);
      r.control.flags = kControlStaleInput;
    }
    if (k == 4) r.control.flags = kControlNonFiniteTube;
    monitor.add(r);
  }
  // Pairs (0,1) differenced; (1,2), (2,3), (3,4), (4,5) not.
  EXPECT_EQ(monitor.report().reference_pairs, 1);
  EXPECT_EQ(monitor.report().flagged_pairs, 4);
  EXPECT_TRUE(Entry(monitor, CertifiedQuantity::kReferenceAcceleration).holds());
  EXPECT_EQ(Entry(monitor, CertifiedQuantity::kReferenceAcceleration).inside.observed, 0.0);
  // Their eps_v (0) is no measurement of the funnel; their tau is applied, so it is one.
  EXPECT_EQ(Entry(monitor, CertifiedQuantity::kFunnel).inside.samples, 4);
  EXPECT_EQ(Entry(monitor, CertifiedQuantity::kInput).inside.samples, 6);
}

TEST(CertificateMonitor, CountsStepsOutsideAssumption4ApartAndTheyDoNotFailTheRun) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  for (std::int64_t k = 0; k < 10; ++k) {
    StepRecord r = Step(k);
    if (k >= 5) r.tube.radius = 0.2;  // below r_lo, and a jump
    if (k == 5) r.tube.merges = 1;
    if (k >= 6) r.tube.crowded = 1;
    monitor.add(r);
  }
  const CertificateReport& report = monitor.report();
  EXPECT_EQ(report.outside_steps, 5);
  const CertificateEntry& rate = report.entry(CertifiedQuantity::kRadiusRate);
  EXPECT_EQ(rate.inside.samples, 4);  // pairs (0,1) .. (3,4); (4,5) has the merge at its end
  EXPECT_EQ(rate.outside.samples, 5);
  EXPECT_EQ(rate.outside.exceedances, 1);
  EXPECT_NEAR(rate.outside_ratio(), 200.0 / kRBar, 1e-6);
  const CertificateEntry& radius = report.entry(CertifiedQuantity::kRadius);
  EXPECT_EQ(radius.outside.exceedances, 5);
  EXPECT_DOUBLE_EQ(radius.outside.observed, 0.2);
  EXPECT_DOUBLE_EQ(radius.inside.observed, 0.4);
  EXPECT_TRUE(rate.holds());
  EXPECT_TRUE(radius.holds());
  EXPECT_TRUE(report.exceeded().empty());
}

TEST(CertificateMonitor, ChecksEachPerStepBoundInItsDirection) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  for (std::int64_t k = 0; k < 4; ++k) {
    StepRecord r = Step(k);
    r.tube.radius = kRLo * (1.0 - 1e-6);                         // below r_lo
    if (k == 2) r.control.eps_v = Vec2(-1.0 - 1e-6, 0.1);        // outside the funnel
    if (k == 3) r.control.tau = Vec2(0.5, -2.0 * (1.0 + 1e-6));  // beyond tau_max_1
    monitor.add(r);
  }
  const CertificateReport& report = monitor.report();
  EXPECT_NEAR(report.entry(CertifiedQuantity::kRadius).ratio(), 1.0 + 1e-6, 1e-9);
  EXPECT_NEAR(report.entry(CertifiedQuantity::kFunnel).ratio(), 1.0 + 1e-6, 1e-12);
  EXPECT_NEAR(report.entry(CertifiedQuantity::kInput).ratio(), 1.0 + 1e-6, 1e-12);
  EXPECT_EQ(report.exceeded(), (std::vector<std::string>{"certificate exceeded: radius",
                                                         "certificate exceeded: funnel",
                                                         "certificate exceeded: input"}));
  // At the bounds exactly: holds.
  CertificateMonitor at_bounds(TestScenario(), TestReport());
  StepRecord r = Step(0);
  r.tube.radius = kRLo;
  r.control.eps_v = Vec2(1.0, -1.0);
  r.control.tau = Vec2(2.0, -2.0);
  at_bounds.add(r);
  EXPECT_TRUE(at_bounds.report().exceeded().empty());
}

TEST(CertificateMonitor, CountsANonFiniteValueAsBeyondItsBound) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  for (std::int64_t k = 0; k < 3; ++k) {
    StepRecord r = Step(k);
    if (k == 1) r.tube.radius = std::numeric_limits<double>::quiet_NaN();
    monitor.add(r);
  }
  const CertificateEntry& radius = Entry(monitor, CertifiedQuantity::kRadius);
  EXPECT_EQ(radius.inside.exceedances, 1);
  EXPECT_TRUE(std::isnan(radius.inside.observed));
  EXPECT_EQ(Entry(monitor, CertifiedQuantity::kRadiusRate).inside.exceedances, 2);
}

TEST(CertificateMonitor, ReportsAnUncertifiedRunWithoutFailingIt) {
  Scenario rt = TestScenario();
  rt.method = Method::kRtStt;
  for (const auto& [scenario, report] :
       {std::pair{TestScenario(), TestReport(false)}, std::pair{rt, TestReport()}}) {
    CertificateMonitor monitor(scenario, report);
    StepRecord r = Step(0);
    r.control.tau = Vec2(20.0, 0.0);
    monitor.add(r);
    EXPECT_FALSE(monitor.report().certified);
    EXPECT_FALSE(monitor.report().entry(CertifiedQuantity::kInput).holds());
    EXPECT_TRUE(monitor.report().exceeded().empty());
  }
}

TEST(CertificateMonitor, DifferencesARealtimeRunOverTheTubeSamplesOwnTimes) {
  Scenario s = TestScenario();
  s.sim.clock = ClockMode::kRealtime;
  CertificateMonitor monitor(s, TestReport());
  // The tube answers every other step: each sample is held for two steps and moves the centre
  // by 0.9 c_bar over its 2 dt, and so does the held command's v_r.
  for (std::int64_t k = 0; k < 10; ++k) {
    StepRecord r = Step(k);
    const std::int64_t sample = k / 2;
    r.tube.t = static_cast<double>(2 * sample) * kDt;
    r.tube.center = Vec2(0.9 * kCBar * r.tube.t, 0.0);
    r.control.v_r = Vec2(0.9 * kAr * r.tube.t, 0.0);
    monitor.add(r);
  }
  const CertificateReport& report = monitor.report();
  EXPECT_EQ(report.tube_pairs, 4);
  EXPECT_EQ(report.reference_pairs, 4);
  EXPECT_EQ(report.held_samples, 10);  // 5 tube samples and 5 commands repeated
  EXPECT_NEAR(report.entry(CertifiedQuantity::kCenterRate).ratio(), 0.9, 1e-9);
  EXPECT_NEAR(report.entry(CertifiedQuantity::kReferenceAcceleration).ratio(), 0.9, 1e-9);
  // Held commands carry no time of their own: dv_r/dt is reported, not judged, in realtime.
  EXPECT_FALSE(report.entry(CertifiedQuantity::kReferenceAcceleration).judged);
  EXPECT_TRUE(report.entry(CertifiedQuantity::kCenterRate).judged);
}

TEST(CertificateMonitor, DoesNotAllocatePerStep) {
  CertificateMonitor monitor(TestScenario(), TestReport());
  std::vector<StepRecord> records;
  for (std::int64_t k = 0; k < 100; ++k) {
    records.push_back(Step(k));
    records.back().tube.center = Vec2(0.05 * records.back().state.t, 0.0);
    records.back().control.v_r = Vec2(0.1 * records.back().state.t, 0.0);
  }
  g_allocations = 0;
  g_count_allocations = true;
  for (const StepRecord& r : records) monitor.add(r);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 0u);
  EXPECT_EQ(monitor.report().tube_pairs, 99);
  // The counter works: a vector kept beyond the test allocates.
  g_count_allocations = true;
  g_probe.assign(64, 0.0);
  g_count_allocations = false;
  EXPECT_GE(g_allocations, 1u);
}

TEST(CertificateMonitor, FailsTheRunThroughTheSummaryAndWritesItsBlock) {
  const Scenario s = TestScenario();
  SummaryAccumulator acc(s, TestReport());
  for (std::int64_t k = 0; k < 5; ++k) {
    StepRecord r = Step(k);
    if (k >= 3) r.tube.center = Vec2(1.0, 0.0);  // a jump of the centre
    acc.add(r);
  }
  RunSummary summary = acc.finish(0.0);
  JudgeRun(summary, "");
  EXPECT_EQ(summary.outcome, RunOutcome::kTaskNotMet);
  EXPECT_NE(
      std::find(summary.unmet.begin(), summary.unmet.end(), "certificate exceeded: center_rate"),
      summary.unmet.end());
  const nlohmann::ordered_json j = SummaryToJson(summary, OutputOptions{})["certificate"];
  EXPECT_EQ(j["certified"], true);
  EXPECT_EQ(j["tube_pairs"], 4);
  EXPECT_EQ(j["center_rate"]["holds"], false);
  EXPECT_EQ(j["center_rate"]["exceedances"], 1);
  EXPECT_DOUBLE_EQ(j["center_rate"]["bound"].get<double>(), kCBar);
  EXPECT_EQ(j["radius"]["kind"], "lower");
  EXPECT_TRUE(j["radius_rate"]["outside"]["observed"].is_null());  // nothing outside
  EXPECT_FALSE(j["funnel"].contains("analytic"));
  for (const char* key :
       {"center_rate", "radius_rate", "reference_acceleration", "radius", "funnel", "input"}) {
    for (const char* field : {"observed", "bound", "ratio", "holds", "exceedances", "outside"}) {
      EXPECT_TRUE(j[key].contains(field)) << key << "." << field;
    }
  }
}

}  // namespace
}  // namespace stt
