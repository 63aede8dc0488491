// The spacecraft's body-torque condition (body_torque[i], docs/CERTIFICATE.md, "Spacecraft body
// torque") and its report in the run: the trace's tau_body columns and the certificate block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "stt/certificate_monitor.hpp"
#include "stt/closed_loop.hpp"
#include "stt/plant/spacecraft_allocation.hpp"
#include "stt/scenario.hpp"

namespace stt {
namespace {

Scenario Spacecraft() {
  return LoadScenario(std::string(STT_SOURCE_DIR) + "/deploy/scenarios/spacecraft_attitude.yaml");
}

const FeasibilityCondition* Row(const FeasibilityReport& r, const std::string& name) {
  for (const FeasibilityCondition& c : r.conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TEST(BodyTorque, TheConditionRefusesATauMaxWhoseAllocationCanExceedTheLimitWithItsNumbers) {
  Scenario s = Spacecraft();
  ASSERT_EQ(s.plant.body_torque_max.size(), 3);
  const FeasibilityReport shipped = CheckScenarioFeasibility(s);
  ASSERT_TRUE(shipped.feasible()) << shipped.failure_message();
  // rho = m_i / m_lower = 2: axis 1 needs tau_1 + 2 tau_0 <= 0.23, so 0.08 N m is too much.
  EXPECT_DOUBLE_EQ(s.bounds.m_i / s.bounds.m_lower, 2.0);
  s.bounds.tau_max = Vec::Constant(3, 0.08);
  const FeasibilityReport r = CheckScenarioFeasibility(s);
  EXPECT_FALSE(r.feasible());
  ASSERT_NE(r.first_failure(), nullptr);
  EXPECT_EQ(r.first_failure()->name, "body_torque[1]") << r.failure_message();
  EXPECT_NEAR(r.first_failure()->required, 0.08 + 2.0 * 0.08, 1e-15);
  EXPECT_DOUBLE_EQ(r.first_failure()->available, 0.23);
  const FeasibilityCondition* axis0 = Row(r, "body_torque[0]");
  ASSERT_NE(axis0, nullptr);
  EXPECT_NEAR(axis0->required, std::hypot(0.08, 0.16), 1e-15);
  EXPECT_TRUE(axis0->holds);  // 0.179 <= 0.23
  // Without the key there is no such row.
  s.plant.body_torque_max = Vec();
  EXPECT_EQ(Row(CheckScenarioFeasibility(s), "body_torque[1]"), nullptr);
}

TEST(BodyTorque, TheBoundIsTheSupremumOfTheAllocationOverAttitudesAndInertias) {
  const Vec tau_bar = Vec::Constant(3, 1.0);
  const Vec bound = SpacecraftBodyTorqueBound(tau_bar, 2.0);
  Vec worst = Vec::Zero(3);
  // Extreme commands and inertias (J_i / J_k at 2 or 1/2) over a grid of attitudes.
  for (const double j0 : {1.0, 2.0}) {
    for (const double j2 : {1.0, 2.0}) {
      Vec inertia(3);
      inertia << j0, 2.0, j2;  // J_1 / J_0 up to 2
      for (int a = 0; a <= 64; ++a) {
        for (int b = -31; b <= 31; ++b) {
          Vec q(3);
          q << 0.3, -M_PI + a * M_PI / 32.0, b * (M_PI / 2.0) / 32.0;
          for (int sign = 0; sign < 8; ++sign) {
            Vec tau(3);
            tau << ((sign & 1) ? 1.0 : -1.0), ((sign & 2) ? 1.0 : -1.0), ((sign & 4) ? 1.0 : -1.0);
            const Eigen::Vector3d body = plant::AllocatedBodyTorque(inertia, q, tau);
            for (int i = 0; i < 3; ++i) worst[i] = std::max(worst[i], std::fabs(body[i]));
          }
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(worst[i], bound[i] * (1.0 + 1e-12)) << i;
    EXPECT_GT(worst[i], 0.99 * bound[i]) << i;  // and attained (to the grid)
  }
}

// The trace's row for step k: the values of its columns by name.
std::vector<double> TraceColumn(const std::filesystem::path& trace, const std::string& name) {
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::size_t column = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) column = i;
  }
  std::vector<double> out;
  if (column == header.size()) return out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column; ++i) std::getline(row, cell, ',');
    out.push_back(std::stod(cell));
  }
  return out;
}

TEST(BodyTorque, ARunReportsItsBodyTorqueInTheTraceAndStaysUnderTheCertificatesBound) {
  Scenario s = Spacecraft();
  s.sim.duration = 5.0;
  const FeasibilityReport report = CheckScenarioFeasibility(s);
  ASSERT_TRUE(report.feasible()) << report.failure_message();
  const auto dir = std::filesystem::temp_directory_path() / "stt_body_torque_test";
  std::filesystem::remove_all(dir);
  std::vector<Eigen::Vector3d> expected;
  ClosedLoopCallbacks callbacks;
  callbacks.on_step = [&](const StepRecord& r, const std::vector<Obstacle>&) {
    expected.push_back(plant::AllocatedBodyTorque(s.plant.inertia, r.state.x, r.control.tau));
  };
  RunRecorder recorder(s, report, dir.string());
  const RunSummary summary = RunClosedLoop(s, recorder, callbacks);
  const BodyTorqueCheck& b = summary.certificate.body_torque;
  ASSERT_TRUE(b.present);
  EXPECT_EQ(b.samples, summary.steps);
  EXPECT_EQ(b.exceedances, 0);
  EXPECT_TRUE(b.holds());
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(b.observed[i], 0.0) << i;
    EXPECT_LE(b.observed[i], b.bound[i]) << i;
    EXPECT_DOUBLE_EQ(b.bound[i], report.body_torque_bound[i]);
    EXPECT_DOUBLE_EQ(b.limit[i], 0.23);
  }
  // The trace columns are the allocation of the same step, to the last bit.
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> column =
        TraceColumn(dir / "trace.csv", "tau_body" + std::to_string(i));
    ASSERT_EQ(column.size(), expected.size()) << i;
    double largest = 0.0;
    for (std::size_t k = 0; k < column.size(); ++k) {
      ASSERT_EQ(column[k], expected[k][i]) << "axis " << i << " step " << k;
      largest = std::max(largest, std::fabs(column[k]));
    }
    EXPECT_EQ(largest, b.observed[i]);
  }
  std::filesystem::remove_all(dir);
}

TEST(BodyTorque, TheMonitorFailsACertifiedRunWhoseBodyTorqueExceedsTheBound) {
  // A bound the run exceeds (as if the derivation were wrong): the monitor must say so.
  Scenario s = Spacecraft();
  s.sim.duration = 2.0;
  FeasibilityReport report = CheckScenarioFeasibility(s);
  ASSERT_TRUE(report.feasible());
  report.body_torque_bound *= 1e-6;
  RunRecorder recorder(s, report, "");
  const RunSummary summary = RunClosedLoop(s, recorder);
  EXPECT_GT(summary.certificate.body_torque.exceedances, 0);
  EXPECT_FALSE(summary.certificate.body_torque.holds());
  const std::vector<std::string> exceeded = summary.certificate.exceeded();
  EXPECT_NE(std::find(exceeded.begin(), exceeded.end(), "certificate exceeded: body_torque"),
            exceeded.end());
  // Not a spacecraft with the key: no entry.
  s.plant.body_torque_max = Vec();
  RunRecorder plain(s, CheckScenarioFeasibility(s), "");
  EXPECT_FALSE(RunClosedLoop(s, plain).certificate.body_torque.present);
}

}  // namespace
}  // namespace stt
