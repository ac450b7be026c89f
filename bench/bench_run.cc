// Engine layer: one full run (MODEL.md §4 from k = 0 to K = 500, set-up included) of the
// reference scenario, existing and modified, and of the 50-robot variant: a model compiled
// alone (`mrcov run`), and one as a sweep compiles it (sweep 1), whose runs take the partitions
// of its nominal path while they are on it (the path computed before the timing, as the first
// run of a sweep's model does once). Counters: runs/s and steps/s.

#include <benchmark/benchmark.h>

#include "bench/bench_common.h"
#include "bench/scenarios.h"
#include "engine/model.h"
#include "engine/nominal_path.h"
#include "engine/run.h"

namespace mrcov::bench {
namespace {

void Run(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto algorithm =
      state.range(1) == 0 ? engine::Algorithm::kExisting : engine::Algorithm::kModified;
  engine::Model model = engine::Compile(ReferenceWithRobots(n), algorithm);
  if (state.range(2) == 1) {
    model.nominal_path = std::make_shared<engine::NominalPathCache>();
    model.nominal_path->Get(model);
  }
  uint64_t seed = 0;
  for (auto _ : state) {
    const engine::RunSummary summary = engine::Run(model, ++seed);
    benchmark::DoNotOptimize(summary.total_collisions);
  }
  state.SetLabel(engine::AlgorithmName(algorithm));
  Rate(state, "runs/s", 1.0);
  Rate(state, "steps/s", model.iterations);
}

BENCHMARK(Run)
    ->Name("Run")
    ->ArgNames({"n", "modified", "sweep"})
    ->ArgsProduct({{5, 50}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mrcov::bench
