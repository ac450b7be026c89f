// Engine layer: one full engine::Step (MODEL.md §4, all eight stages) on the reference model
// and on variants with n = 50 and 500 robots, for both algorithms. Each benchmark steps through
// whole runs (K = 500 steps, state reset outside the timing), so a step is the average step of
// a run (H computed at k = K only, as in a run without a trace; a model compiled alone, without
// the nominal path a sweep gives it). Counters: steps/s, robot-steps/s, and the microseconds per
// step of each stage.

#include <benchmark/benchmark.h>

#include <string>

#include "bench/bench_common.h"
#include "bench/scenarios.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::bench {
namespace {

const char* const kStageNames[engine::kStageCount] = {"sense_us",    "partition_us", "preferred_us",
                                                      "patrol_us",   "avoid_us",     "move_us",
                                                      "obstacle_us", "measure_us"};

void Step(benchmark::State& bench_state) {
  const int n = static_cast<int>(bench_state.range(0));
  const auto algorithm =
      bench_state.range(1) == 0 ? engine::Algorithm::kExisting : engine::Algorithm::kModified;
  const engine::Model model = engine::Compile(ReferenceWithRobots(n), algorithm);
  engine::State state = engine::MakeState(model, 1);
  state.objective_each_step = false;  // as in a run without a trace: H at k = K only
  engine::Scratch scratch = engine::MakeScratch(model);
  engine::PartitionAndGoals(model, state, scratch);
  engine::StageProfile profile;
  uint64_t seed = 1;
  for (auto _ : bench_state) {
    engine::Step(model, state, scratch, &profile);
    if (state.k == model.iterations) {
      bench_state.PauseTiming();
      state = engine::MakeState(model, ++seed);
      state.objective_each_step = false;
      engine::PartitionAndGoals(model, state, scratch);
      bench_state.ResumeTiming();
    }
  }
  bench_state.SetLabel(engine::AlgorithmName(algorithm));
  Rate(bench_state, "steps/s", 1.0);
  Rate(bench_state, "robot-steps/s", n);
  for (int s = 0; s < engine::kStageCount; ++s) {
    bench_state.counters[kStageNames[s]] =
        1e6 * profile.seconds[static_cast<size_t>(s)] / static_cast<double>(profile.steps);
  }
}

BENCHMARK(Step)
    ->Name("Step")
    ->ArgNames({"n", "modified"})
    ->ArgsProduct({{5, 50, 500}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mrcov::bench
