// Sweep layer: the report suite (studies/report.json: the five studies of the report's chapter
// 4) run by the oneTBB runner at 1 and 2 threads, study after study, each result folded into
// its cell's aggregate in job order as `mrcov sweep` does (files aside). Counters: runs/s of
// wall time (the 2-thread rate over the 1-thread rate is the parallel speed-up
// bench/summarise.py prints), busy and ms_per_run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "bench/bench_common.h"
#include "engine/aggregate.h"
#include "engine/batch.h"
#include "engine/io/study_json.h"
#include "engine/sweep.h"

namespace mrcov::bench {
namespace {

// Seeds per study in one benchmark iteration: 5 studies, 2800 runs, as `./scripts/main` runs
// them; a few seconds on one thread, so that the last run to finish idles the other thread for
// a negligible part of the sweep.
constexpr int kSeedsPerIteration = 200;

// One study of the suite at kSeedsPerIteration seeds, compiled.
struct CompiledStudy {
  engine::Study study;
  std::vector<engine::Model> models;
};
using ReferenceSweep = std::vector<CompiledStudy>;

ReferenceSweep LoadReferenceSweep() {
  ReferenceSweep suite;
  for (const std::string& file : io::StudyFilesOf(MRCOV_SOURCE_DIR "/studies/report.json")) {
    CompiledStudy c{io::LoadStudy(file), {}};
    c.study.seed_count = kSeedsPerIteration;
    c.models = engine::CompileStudy(c.study);
    suite.push_back(std::move(c));
  }
  return suite;
}

struct SweepTiming {
  size_t runs = 0;
  double wall_seconds = 0.0;
  double run_seconds = 0.0;  // the runs' own compute time, summed
};

// The suite's sweeps on `threads` threads, every result folded into its cell's aggregate in job
// order.
SweepTiming TimedSweep(const ReferenceSweep& suite, int threads) {
  SweepTiming timing;
  const auto start = std::chrono::steady_clock::now();
  for (const CompiledStudy& r : suite) {
    engine::SweepOptions options;
    options.threads = threads;
    std::vector<engine::Aggregate> cells = engine::EmptyCells(r.study);
    options.on_result = [&](const engine::JobResult& result) {
      cells[result.index.point * r.study.algorithms.size() + result.index.algorithm].Add(
          result.summary);
      timing.run_seconds += result.summary.compute_seconds;
    };
    timing.runs += engine::RunSweep(r.study, r.models, options).finished;
    benchmark::DoNotOptimize(cells.data());
  }
  timing.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return timing;
}

void Sweep(benchmark::State& state) {
  const ReferenceSweep r = LoadReferenceSweep();
  const int threads = static_cast<int>(state.range(0));
  SweepTiming total;
  for (auto _ : state) {
    const SweepTiming timing = TimedSweep(r, threads);
    total.runs = timing.runs;
    total.wall_seconds += timing.wall_seconds;
    total.run_seconds += timing.run_seconds;
  }
  Rate(state, "runs/s", static_cast<double>(total.runs));
  // Separates the runner's losses from the machine's: the fraction of the threads' wall time
  // spent inside runs (1: no idle thread, no overhead), and the mean compute time of a run,
  // which grows when two busy cores slow each other down.
  state.counters["busy"] =
      total.run_seconds / (total.wall_seconds * engine::EffectiveThreadCount(threads));
  state.counters["ms_per_run"] =
      1e3 * total.run_seconds /
      (static_cast<double>(total.runs) * static_cast<double>(state.iterations()));
}

// The parallel speed-up measured in pairs: each iteration times the sweep on 1 thread, then at
// once on 2, and the counter is the median of the iterations' ratios. Two sweeps seconds apart
// see the same machine; rates measured minutes apart on this virtual machine differ by up to
// 20% whatever the thread count.
void SweepSpeedUp(benchmark::State& state) {
  const ReferenceSweep r = LoadReferenceSweep();
  std::vector<double> ratios;
  for (auto _ : state) {
    const double one = TimedSweep(r, 1).wall_seconds;
    ratios.push_back(one / TimedSweep(r, 2).wall_seconds);
  }
  std::sort(ratios.begin(), ratios.end());
  state.counters["speedup"] = ratios[ratios.size() / 2];
}

BENCHMARK(Sweep)
    ->Name("Sweep/report")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(SweepSpeedUp)
    ->Name("Sweep/report/paired")
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mrcov::bench
