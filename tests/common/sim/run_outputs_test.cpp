#include "stt/run_outputs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace stt {
namespace {

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunOutputWriter, WritesTheContractedColumnsAndSummaryKeys) {
  const auto dir = std::filesystem::temp_directory_path() / "stt_run_outputs_test";
  std::filesystem::remove_all(dir);
  {
    RunOutputWriter writer(dir.string(), 2, OutputOptions{1, 1});
    StepRecord r;
    r.k = 0;
    r.state.t = 0.5;
    r.state.x = Vec::Zero(2);
    r.state.x << 0.1, 0.2;
    r.state.v = Vec::Zero(2);
    r.tube.center = Vec::Zero(2);
    r.tube.radius = 0.45;
    r.control.tau = Vec::Zero(2);
    r.control.tau << 1.0 / 3.0, -2.0;
    r.control.e1 = 0.25;
    r.clearance = 1.5;
    Obstacle o;
    o.id = 7;
    o.center = Vec::Zero(2);
    o.radius = 0.2;
    writer.write_step(r, {o});
    RunSummary s;
    s.scenario = "demo";
    s.required_tau = Vec::Zero(2);
    s.tau_max = Vec::Constant(2, 13.0);
    s.min_clearance = 1.5;
    JudgeRun(s, "");
    writer.write_summary(s);
  }
  const std::string trace = Slurp(dir / "trace.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')),
            "t,x0,x1,v0,v1,c0,c1,r,tau0,tau1,e1,clearance,crowded,clamped");
  // Shortest round-trip text: 1/3 reads back exactly.
  EXPECT_NE(trace.find("0.3333333333333333,-2,0.25,1.5,0,0\n"), std::string::npos) << trace;
  const std::string obstacles = Slurp(dir / "obstacles.csv");
  EXPECT_EQ(obstacles, "t,id,o0,o1,radius\n0.5,7,0,0,0.2\n");
  const std::string summary = Slurp(dir / "summary.json");
  for (const char* key :
       {"scenario",      "feasible",   "required_v",       "v_max",         "required_tau",
        "tau_max",       "reached",    "reach_time",       "max_tau_ratio", "tube_exits",
        "min_clearance", "collisions", "max_funnel_ratio", "steps",         "sim_time",
        "wall_time",     "task_met",   "outcome",          "exit_code",     "unmet"}) {
    EXPECT_NE(summary.find("\"" + std::string(key) + "\":"), std::string::npos) << key;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stt
