#include "engine/python/in_process_sweep.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "engine/aggregate.h"
#include "engine/batch.h"
#include "engine/comparison.h"
#include "engine/io/provenance.h"
#include "engine/io/runs_csv.h"
#include "engine/io/sweep_output.h"
#include "engine/study_totals.h"
#include "engine/sweep.h"

namespace mrcov::python {
namespace py = pybind11;

namespace {

// How often the waiting thread takes the GIL back: Ctrl-C answers within this.
constexpr std::chrono::milliseconds kPoll{50};

// What the worker thread shares with the waiting one.
struct Shared {
  std::mutex mutex;
  std::condition_variable ended;
  bool done = false;
  std::exception_ptr error;
  std::atomic<bool> stop{false};
  std::atomic<size_t> finished{0};
};

}  // namespace

SweepRows SweepInProcess(const engine::Study& study, int threads, const py::object& progress) {
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  const io::RunsCsv csv(study);
  engine::StudyTotals totals(study);
  SweepRows out;
  out.header = csv.Header().substr(0, csv.Header().size() - 1);
  const size_t total = engine::JobCount(study);
  out.rows.reserve(total);

  Shared shared;
  engine::SweepOptions options;
  options.threads = engine::EffectiveThreadCount(threads);
  options.stop = &shared.stop;
  options.on_result = [&](const engine::JobResult& r) {
    std::string row = csv.Row(r);
    row.pop_back();  // the newline
    out.rows.push_back(std::move(row));
    totals.Add(r);
  };
  options.on_progress = [&](size_t done, size_t) { shared.finished.store(done); };
  const auto start = std::chrono::steady_clock::now();
  engine::SweepOutcome outcome;
  std::thread worker([&] {
    try {
      outcome = engine::RunSweep(study, models, options);
    } catch (...) {
      shared.error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(shared.mutex);
    shared.done = true;
    shared.ended.notify_all();
  });
  // Waits for the worker without the GIL, so other Python threads go on meanwhile.
  auto wait = [&](std::chrono::milliseconds limit) {
    const py::gil_scoped_release unlocked;
    std::unique_lock<std::mutex> lock(shared.mutex);
    return shared.ended.wait_for(lock, limit, [&] { return shared.done; });
  };
  try {
    // Progress is reported once before the first wait, so a caller always hears of a sweep
    // under way (and may stop it there) however short the sweep.
    do {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) progress(shared.finished.load(), total);
    } while (!wait(kPoll));
  } catch (...) {
    // The runs in flight end before the error reaches Python: nothing outlives the call.
    shared.stop.store(true);
    {
      const py::gil_scoped_release unlocked;
      worker.join();
    }
    throw;
  }
  worker.join();
  if (shared.error) std::rethrow_exception(shared.error);
  // A signal that came as the last run ended still interrupts, as it would have a moment before.
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (!progress.is_none()) progress(outcome.finished, total);

  io::RunInfo info;
  info.threads = options.threads;
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.runs = outcome.finished;
  info.peak_resident_bytes = io::PeakResidentBytes();
  const std::vector<engine::ComparisonResult> compared = totals.comparisons.Results();
  out.summary_json = io::SummaryJson({study, totals.cells, info, compared}).dump();
  return out;
}

}  // namespace mrcov::python
