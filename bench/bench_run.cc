// Engine layer: one full run (MODEL.md §4 from k = 0 to K = 500, set-up included) of the
// reference scenario, existing and modified, and of the 50-robot variant. Counters: runs/s and
// steps/s.

#include <benchmark/benchmark.h>

#include "bench/bench_common.h"
#include "bench/scenarios.h"
#include "engine/model.h"
#include "engine/run.h"

namespace mrcov::bench {
namespace {

void Run(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto algorithm =
      state.range(1) == 0 ? engine::Algorithm::kExisting : engine::Algorithm::kModified;
  const engine::Model model = engine::Compile(ReferenceWithRobots(n), algorithm);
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
    ->ArgNames({"n", "modified"})
    ->ArgsProduct({{5, 50}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mrcov::bench
