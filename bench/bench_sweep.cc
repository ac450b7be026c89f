// Sweep layer: the reference study (studies/existing_vs_modified.json, both algorithms) run by
// the oneTBB runner at 1 and 2 threads, each result folded into its cell's aggregate in job
// order as `mrcov sweep` does (files aside). Counter: runs/s of wall time; the 2-thread rate
// over the 1-thread rate is the parallel efficiency bench/summarise.py prints.

#include <benchmark/benchmark.h>

#include "bench/bench_common.h"
#include "engine/aggregate.h"
#include "engine/io/study_json.h"
#include "engine/sweep.h"

namespace mrcov::bench {
namespace {

// Seeds per algorithm in one benchmark iteration: 2 x 64 runs of 5-15 ms, about 1.2 s on one
// thread, so that the last run to finish idles the other thread for about 1% of the sweep.
constexpr int kSeedsPerIteration = 64;

void Sweep(benchmark::State& state) {
  engine::Study study = io::LoadStudy(MRCOV_SOURCE_DIR "/studies/existing_vs_modified.json");
  study.seed_count = kSeedsPerIteration;
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  engine::SweepOptions options;
  options.threads = static_cast<int>(state.range(0));
  size_t runs = 0;
  for (auto _ : state) {
    std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
    options.on_result = [&](const engine::JobResult& r) {
      cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
    };
    const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
    runs = outcome.finished;
    benchmark::DoNotOptimize(cells.data());
  }
  Rate(state, "runs/s", static_cast<double>(runs));
}

BENCHMARK(Sweep)
    ->Name("Sweep/existing_vs_modified")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mrcov::bench
