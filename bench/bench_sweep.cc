// Sweep layer: the reference study (studies/existing_vs_modified.json, both algorithms) run by
// the oneTBB runner at 1 and 2 threads, each result folded into its cell's aggregate in job
// order as `mrcov sweep` does (files aside). Counters: runs/s of wall time (the 2-thread rate
// over the 1-thread rate is the parallel speed-up bench/summarise.py prints), busy and
// ms_per_run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "bench/bench_common.h"
#include "engine/aggregate.h"
#include "engine/batch.h"
#include "engine/io/study_json.h"
#include "engine/sweep.h"

namespace mrcov::bench {
namespace {

// Seeds per algorithm in one benchmark iteration: 2 x 200 runs of 2.5 ms (existing) and 13 ms
// (modified), about 3 s on one thread, so that the last run to finish idles the other thread
// for under 1% of the sweep.
constexpr int kSeedsPerIteration = 200;

void Sweep(benchmark::State& state) {
  engine::Study study = io::LoadStudy(MRCOV_SOURCE_DIR "/studies/existing_vs_modified.json");
  study.seed_count = kSeedsPerIteration;
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  engine::SweepOptions options;
  options.threads = static_cast<int>(state.range(0));
  size_t runs = 0;
  double run_seconds = 0.0;   // the runs' own compute time, summed
  double wall_seconds = 0.0;  // the sweeps' wall time
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
    options.on_result = [&](const engine::JobResult& r) {
      cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
      run_seconds += r.summary.compute_seconds;
    };
    const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
    runs = outcome.finished;
    benchmark::DoNotOptimize(cells.data());
    wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Rate(state, "runs/s", static_cast<double>(runs));
  // Separates the runner's losses from the machine's: the fraction of the threads' wall time
  // spent inside runs (1: no idle thread, no overhead), and the mean compute time of a run,
  // which grows when two busy cores slow each other down.
  state.counters["busy"] =
      run_seconds / (wall_seconds * engine::EffectiveThreadCount(options.threads));
  state.counters["ms_per_run"] =
      1e3 * run_seconds / (static_cast<double>(runs) * static_cast<double>(state.iterations()));
}

// Wall seconds of one sweep on `threads` threads.
double TimedSweep(const engine::Study& study, const std::vector<engine::Model>& models,
                  int threads) {
  engine::SweepOptions options;
  options.threads = threads;
  std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
  options.on_result = [&](const engine::JobResult& r) {
    cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
  };
  const auto start = std::chrono::steady_clock::now();
  engine::RunSweep(study, models, options);
  benchmark::DoNotOptimize(cells.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The parallel speed-up measured in pairs: each iteration times the sweep on 1 thread, then at
// once on 2, and the counter is the median of the iterations' ratios. Two sweeps seconds apart
// see the same machine; rates measured minutes apart on this virtual machine differ by up to
// 20% whatever the thread count.
void SweepSpeedUp(benchmark::State& state) {
  engine::Study study = io::LoadStudy(MRCOV_SOURCE_DIR "/studies/existing_vs_modified.json");
  study.seed_count = kSeedsPerIteration;
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  std::vector<double> ratios;
  for (auto _ : state) {
    const double one = TimedSweep(study, models, 1);
    ratios.push_back(one / TimedSweep(study, models, 2));
  }
  std::sort(ratios.begin(), ratios.end());
  state.counters["speedup"] = ratios[ratios.size() / 2];
}

BENCHMARK(Sweep)
    ->Name("Sweep/existing_vs_modified")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(SweepSpeedUp)
    ->Name("Sweep/existing_vs_modified/paired")
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mrcov::bench
