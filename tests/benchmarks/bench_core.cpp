// Cost of one control step of the method: one tube evaluation (eqn:cen_dyn, eqn:rad_sol, with the
// acting-set search over all unsafe sets) followed by one controller evaluation
// (eqn:control_law), for n = 2 and n = 3 and 1, 20, 100, 1000 unsafe sets. The Real-Time STT
// baseline is measured on the identical scene in the same process so that every figure has a
// baseline taken under the same machine load.
//
// Scene (fixed per size, seeded): the tube centre c sits at t = 10 s part-way to the target. Up to
// two unsafe sets are planted in the acting shell around c (0 < d = ||c - o|| - r_o - r_min < r_a,
// so the avoidance branch and the smooth-min radius always act); the others are drawn uniformly in
// a box around c whose size grows with the count (constant density), redrawn when they would
// cover B(c, r_max + r_min). The plant state is inside the tube (e1 = 0.3) with a small velocity.
// Items: one item = one step (evaluate + compute).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "stt/controller.hpp"
#include "stt/rt_stt.hpp"
#include "stt/tube.hpp"
#include "stt/types.hpp"
#include "test_parameters.hpp"

namespace {

using stt::Vec;

// The case studies' parameters (tests/common/core/test_parameters.hpp):
// deploy/scenarios/mobile_robot_2d.yaml (n = 2) and deploy/scenarios/quadrotor_3d.yaml (n = 3).
stt::TubeParameters TubeParams(int n) {
  return n == 2 ? stt::test::MobileRobot2DTube() : stt::test::Quadrotor3DTube();
}

stt::Vec TauMax(int n) {
  return n == 2 ? stt::test::MobileRobot2DTauMax() : stt::test::Quadrotor3DTauMax();
}

stt::ControllerParameters ControllerParams(int n) {
  return n == 2 ? stt::test::MobileRobot2DController() : stt::test::Quadrotor3DController();
}

// As in deploy/scenarios/comparison_rt_stt.yaml.
stt::RtSttParameters RtParams() { return stt::test::ComparisonRtStt(); }

struct Scene {
  stt::TubeState tube_state;
  std::vector<stt::Obstacle> obstacles;
  stt::PlantState plant;
  int acting = 0;  // unsafe sets with d <= r_a at c
};

// Plain loop: GCC 12 reports a false -Warray-bounds for Eigen's vectorised norm() on locally
// filled fixed-max-size vectors (setup code only; the measured code is the library's).
double Norm(const Vec& v) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) sum += v(i) * v(i);
  return std::sqrt(sum);
}

Vec RandomUnit(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec u(n);
  do {
    for (int i = 0; i < n; ++i) u(i) = g(rng);
  } while (Norm(u) < 1e-9);
  return u / Norm(u);
}

Scene MakeScene(int n, int count, const stt::TubeParameters& tp, const stt::TubeLaw& law) {
  Scene s;
  std::mt19937_64 rng(0x5177u + static_cast<std::uint64_t>(n * 10007 + count));
  std::uniform_real_distribution<double> radius(0.1, 0.25);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> speed(0.0, n == 2 ? 0.025 : 0.1);

  s.tube_state.t = 10.0;
  s.tube_state.center = tp.start + 0.3 * (tp.target - tp.start);
  const Vec& c = s.tube_state.center;

  auto make_obstacle = [&](int id, const Vec& center, double r) {
    stt::Obstacle o;
    o.id = id;
    o.center = center;
    o.radius = r;
    o.velocity = speed(rng) * RandomUnit(n, rng);
    return o;
  };

  // Planted in the acting shell, on two well separated bearings so that they do not overlap.
  const int planted = std::min(count, 2);
  for (int j = 0; j < planted; ++j) {
    const double angle = j == 0 ? 0.3 : 2.8;
    Vec dir = Vec::Zero(n);
    dir(0) = std::cos(angle);
    dir(1) = std::sin(angle);
    if (n == 3) dir(2) = j == 0 ? 0.3 : -0.3;
    dir /= Norm(dir);
    const double r = radius(rng);
    const double dist = r + tp.r_min + (0.3 + 0.4 * unit(rng)) * tp.acting_radius;
    s.obstacles.push_back(make_obstacle(j, c + dist * dir, r));
  }
  // The rest: uniform in a box around c at constant density (4 m^2 resp. 8 m^3 per set).
  const double half = std::max(
      2.0, n == 2 ? std::sqrt(static_cast<double>(count)) : std::cbrt(static_cast<double>(count)));
  std::uniform_real_distribution<double> coord(-half, half);
  for (int j = planted; j < count; ++j) {
    const double r = radius(rng);
    Vec o(n);
    do {
      for (int i = 0; i < n; ++i) o(i) = c(i) + coord(rng);
    } while (Norm(o - c) < r + tp.r_min + tp.r_max);
    s.obstacles.push_back(make_obstacle(j, o, r));
  }
  for (const auto& o : s.obstacles) {
    if (Norm(c - o.center) - o.radius - tp.r_min <= tp.acting_radius) ++s.acting;
  }

  const stt::TubeSample sample = law.evaluate(s.tube_state, s.obstacles);
  s.plant.t = s.tube_state.t;
  s.plant.x = c + 0.3 * sample.radius * RandomUnit(n, rng);
  s.plant.v = sample.center_rate + 0.01 * RandomUnit(n, rng);
  return s;
}

template <typename Tube, typename Controller>
void RunStep(benchmark::State& state, const Tube& tube, const Controller& controller,
             const stt::TubeParameters& tp) {
  const int n = static_cast<int>(state.range(0));
  const int count = static_cast<int>(state.range(1));
  const Scene scene = MakeScene(n, count, tp, tube);
  std::int64_t avoid_steps = 0;
  for (auto _ : state) {
    stt::TubeSample sample = tube.evaluate(scene.tube_state, scene.obstacles);
    benchmark::DoNotOptimize(sample);
    stt::ControlOutput out = controller.compute(scene.plant, sample);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
    avoid_steps += sample.mode == stt::TubeMode::kAvoid ? 1 : 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["acting"] = scene.acting;
  state.counters["avoid"] = static_cast<double>(avoid_steps) /
                            static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

// The controller alone (one compute on a fixed tube sample): separates the constant per-step cost
// of the two control laws from the obstacle-dependent cost of the tube.
template <typename Tube, typename Controller>
void RunControllerOnly(benchmark::State& state, const Tube& tube, const Controller& controller,
                       const stt::TubeParameters& tp) {
  const int n = static_cast<int>(state.range(0));
  const int count = static_cast<int>(state.range(1));
  const Scene scene = MakeScene(n, count, tp, tube);
  const stt::TubeSample sample = tube.evaluate(scene.tube_state, scene.obstacles);
  for (auto _ : state) {
    stt::ControlOutput out = controller.compute(scene.plant, sample);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ControllerOnlyProposed(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const stt::TubeParameters tp = TubeParams(n);
  RunControllerOnly(state, stt::TubeGenerator(tp),
                    stt::InputConstrainedController(ControllerParams(n), TauMax(n)), tp);
}

void BM_ControllerOnlyRtSttBaseline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const stt::TubeParameters tp = TubeParams(n);
  RunControllerOnly(state, stt::RtSttTubeGenerator(tp, RtParams()),
                    stt::RtSttController(ControllerParams(n), TauMax(n), RtParams()), tp);
}

void BM_Proposed(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const stt::TubeParameters tp = TubeParams(n);
  const stt::TubeGenerator tube(tp);
  const stt::InputConstrainedController controller(ControllerParams(n), TauMax(n));
  RunStep(state, tube, controller, tp);
}

void BM_RtSttBaseline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const stt::TubeParameters tp = TubeParams(n);
  const stt::RtSttTubeGenerator tube(tp, RtParams());
  const stt::RtSttController controller(ControllerParams(n), TauMax(n), RtParams());
  RunStep(state, tube, controller, tp);
}

}  // namespace

// Registered interleaved (proposed, baseline, proposed, ...) so that each pair is measured
// back to back under the same machine load.
int main(int argc, char** argv) {
  for (int n : {2, 3}) {
    for (int count : {1, 20, 100, 1000}) {
      benchmark::RegisterBenchmark("BM_Proposed", BM_Proposed)
          ->ArgNames({"n", "obstacles"})
          ->Args({n, count});
      benchmark::RegisterBenchmark("BM_RtSttBaseline", BM_RtSttBaseline)
          ->ArgNames({"n", "obstacles"})
          ->Args({n, count});
    }
  }
  for (int n : {2, 3}) {
    benchmark::RegisterBenchmark("BM_ControllerOnlyProposed", BM_ControllerOnlyProposed)
        ->ArgNames({"n", "obstacles"})
        ->Args({n, 20});
    benchmark::RegisterBenchmark("BM_ControllerOnlyRtSttBaseline", BM_ControllerOnlyRtSttBaseline)
        ->ArgNames({"n", "obstacles"})
        ->Args({n, 20});
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
