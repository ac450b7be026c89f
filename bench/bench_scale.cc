// Engine layer at scale: one engine::Step against the number of robots (5 ... 1000) and of
// obstacles (0 ... 100), for each avoidance method, with the indexed partition. The world keeps
// the reference's density per robot: robots, obstacles, speeds and every distance of the
// reference scenario, in a square of side 10 sqrt(n / 5) with the density's sigma scaled alike
// and at least 100 grid samples per robot. Robots start uniform in the square and obstacles
// too, with the reference's speed in random directions (fixed seeds), so that most stay active
// over the K = 100 steps of a run. Each benchmark steps through whole runs (state reset outside
// the timing); counters: steps/s, robot-steps/s and the microseconds per step of each stage.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bench/step_through_runs.h"
#include "engine/model.h"
#include "engine/rng.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::bench {
namespace {

constexpr const char* kMethodNames[] = {"none", "vo", "rvo", "hrvo", "orca", "apf"};

engine::Scenario ScaledWorld(int robots, int obstacles, engine::AvoidanceMethod method) {
  engine::Scenario s;
  const double side = 10.0 * std::sqrt(robots / 5.0);
  s.bound = {{0.0, 0.0}, {0.0, side}, {side, side}, {side, 0.0}};
  s.iterations = 100;
  s.density[0].mean = {0.5 * side, 0.5 * side};
  s.density[0].sigma = {0.2 * side, 0.2 * side};
  const int cells = std::max(100, static_cast<int>(std::ceil(std::sqrt(100.0 * robots))));
  s.samples.grid_cells = {cells, cells};
  s.samples.partition = engine::PartitionRoute::kRobotIndex;
  s.avoidance.method = method;
  engine::Rng rng(2025, engine::Stream::kSamples);
  auto inside = [&] { return 0.02 * side + 0.96 * side * rng.Uniform(); };
  s.robots.starts.clear();
  for (int i = 0; i < robots; ++i) s.robots.starts.push_back({inside(), inside()});
  const double speed = std::hypot(s.obstacles[0].velocity[0], s.obstacles[0].velocity[1]);
  s.obstacles.clear();
  for (int o = 0; o < obstacles; ++o) {
    engine::ObstacleDef obstacle;
    obstacle.start = {inside(), inside()};
    const double angle = 2.0 * std::numbers::pi * rng.Uniform();
    obstacle.velocity = {speed * std::cos(angle), speed * std::sin(angle)};
    s.obstacles.push_back(obstacle);
  }
  return s;
}

void Step(benchmark::State& bench_state) {
  const int robots = static_cast<int>(bench_state.range(0));
  const int obstacles = static_cast<int>(bench_state.range(1));
  const auto method = static_cast<size_t>(bench_state.range(2));
  const engine::Model model =
      engine::Compile(ScaledWorld(robots, obstacles, engine::kEveryAvoidanceMethod[method]),
                      engine::Algorithm::kModified);
  bench_state.SetLabel(kMethodNames[method]);
  StepThroughRuns(bench_state, model);
}

BENCHMARK(Step)
    ->Name("ScaleStep")
    ->ArgNames({"n", "obstacles", "method"})
    ->ArgsProduct({{5, 50, 200, 1000}, {0, 10, 100}, {0, 1, 2, 3, 4, 5}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mrcov::bench
