#pragma once
// A study's runs, in parallel, delivered in job order. Every (grid point, algorithm, seed
// index) is an independent job whose run seed is RunSeedOf: DeriveCommonRunSeed(study seed,
// seed index) with common streams (the default), DeriveRunSeed(study seed, point, algorithm,
// seed index) with independent ones. Results do not depend on thread count, scheduling or
// which jobs run.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "engine/aggregate.h"
#include "engine/model.h"
#include "engine/run.h"
#include "engine/study.h"

namespace mrcov::engine {

struct JobResult {
  size_t job = 0;
  JobIndex index;
  uint64_t run_seed = 0;
  RunSummary summary;
};

// A half-open range of job numbers that did not run.
struct JobRange {
  size_t begin = 0;
  size_t end = 0;
};

// Runs made by earlier sweeps of the same process (the studies of a suite before this one), by
// model and run seed. A run is a pure function of (scenario, algorithm, run seed), so a job
// whose scenario, algorithm and run seed were run before takes that summary instead of running
// again: the report suite's studies share a point (the reference scenario) and its seeds.
class RunMemo {
 public:
  using Runs = std::unordered_map<uint64_t, RunSummary>;
  // The runs recorded for the model's scenario and algorithm, by run seed; null when none.
  const Runs* RunsOf(const Model& model) const;
  // Records a run, while fewer than kMaxRuns are kept.
  void Add(const Model& model, uint64_t run_seed, const RunSummary& summary);
  static constexpr size_t kMaxRuns = 100000;

 private:
  struct Entry {
    Scenario scenario;
    Algorithm algorithm;
    Runs runs;
  };
  std::vector<std::unique_ptr<Entry>> entries_;
  size_t runs_ = 0;
};

struct SweepOutcome;

struct SweepOptions {
  // The jobs to run (clipped to the study's): all of them, or one shard's.
  JobRange jobs = {0, std::numeric_limits<size_t>::max()};
  int threads = 0;                          // 0: all cores
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop starting runs
  size_t chunk = 1024;                      // jobs in flight between two in-order deliveries
  // Called on the calling thread, in job order, once per finished job.
  std::function<void(const JobResult&)> on_result;
  // Called from a worker now and then (at most every 0.2 s) with the finished count.
  std::function<void(size_t done, size_t total)> on_progress;
  // Called from the worker that finished a job, with the count finished so far: a point at
  // which a test can stop a sweep exactly (e.g. set `stop` after 30 runs).
  std::function<void(size_t done)> on_finished;
  // Runs made before, taken instead of running them again (unchanged during the sweep).
  const RunMemo* earlier = nullptr;
  // Set (e.g. by a second SIGINT) to stop waiting for the runs in progress: within 20 ms the
  // calling thread delivers the finished runs of the chunk, in job order, and calls on_abort
  // with the outcome so far (and what on_result threw, if it did), while the runs in progress
  // go on. on_abort must end the process.
  const std::atomic<bool>* abort = nullptr;
  std::function<void(const SweepOutcome&, std::exception_ptr)> on_abort;
};

struct SweepOutcome {
  size_t total = 0;  // jobs asked for
  size_t finished = 0;
  std::vector<JobRange> missing;  // empty when the sweep completed
};

// `models` holds one compiled model per (point, algorithm), point-major.
std::vector<Model> CompileStudy(const Study& study);

uint64_t RunSeedOf(const Study& study, const JobIndex& index);

// One empty Aggregate per (point, algorithm), point-major, sized to each point's robots.
std::vector<Aggregate> EmptyCells(const Study& study);

SweepOutcome RunSweep(const Study& study, const std::vector<Model>& models,
                      const SweepOptions& options);

}  // namespace mrcov::engine
