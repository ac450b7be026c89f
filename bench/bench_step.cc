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
#include "bench/step_through_runs.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::bench {
namespace {

void Step(benchmark::State& bench_state) {
  const int n = static_cast<int>(bench_state.range(0));
  const auto algorithm =
      bench_state.range(1) == 0 ? engine::Algorithm::kExisting : engine::Algorithm::kModified;
  const engine::Model model = engine::Compile(ReferenceWithRobots(n), algorithm);
  bench_state.SetLabel(engine::AlgorithmName(algorithm));
  StepThroughRuns(bench_state, model);
}

BENCHMARK(Step)
    ->Name("Step")
    ->ArgNames({"n", "modified"})
    ->ArgsProduct({{5, 50, 500}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mrcov::bench
