#include "engine/sweep.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/batch.h"
#include "engine/rng.h"

namespace mrcov::engine {
namespace {

// The first of `models` compiled from a scenario with the same samples and robot count as
// `scenario` (so the same tiles too), or null.
const Model* ModelOfSameSamples(const std::vector<Model>& models, const std::vector<size_t>& firsts,
                                const Scenario& scenario) {
  for (size_t m : firsts) {
    const Scenario& other = models[m].scenario;
    if (SameSamples(other, scenario) &&
        other.robots.starts.size() == scenario.robots.starts.size()) {
      return &models[m];
    }
  }
  return nullptr;
}

// "study.json: grid point 2 (dt=0.5), algorithm modified": where a run error came from.
std::string PlaceOf(const Study& study, size_t point, Algorithm algorithm) {
  std::string place = study.file + ": grid point " + std::to_string(point);
  std::string label;
  for (size_t a = 0; a < study.axes.size() && a < study.points[point].axis_values.size(); ++a) {
    label += (label.empty() ? "" : ", ") + study.axes[a] + "=" + study.points[point].axis_values[a];
  }
  if (!label.empty()) place += " (" + label + ")";
  return place + ", algorithm " + AlgorithmName(algorithm);
}

}  // namespace

std::vector<Model> CompileStudy(const Study& study) {
  std::vector<Model> models;
  models.reserve(study.points.size() * study.algorithms.size());
  // Points share their samples where they can: a study of thousands of points would otherwise
  // hold thousands of copies of the same samples (about 0.5 MB each).
  std::vector<size_t> firsts;  // the models that compiled their own samples
  for (size_t p = 0; p < study.points.size(); ++p) {
    const StudyPoint& point = study.points[p];
    for (Algorithm algorithm : study.algorithms) {
      const Model* like = ModelOfSameSamples(models, firsts, point.scenario);
      if (!like) firsts.push_back(models.size());
      try {
        models.push_back(Compile(point.scenario, algorithm, like));
      } catch (const RunError& e) {
        throw RunError(e.field(), PlaceOf(study, p, algorithm) + ": " + e.what());
      }
      // One seed: the path would cost a run of its own for the one run that takes it.
      if (study.seed_count > 1 && NominalPathApplies(models.back())) {
        models.back().nominal_path = std::make_shared<NominalPathCache>();
      }
    }
  }
  return models;
}

std::vector<Aggregate> EmptyCells(const Study& study) {
  std::vector<Aggregate> cells;
  for (const StudyPoint& point : study.points) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      cells.emplace_back(static_cast<int>(point.scenario.robots.starts.size()), point.scenario,
                         study.robot_metrics);
    }
  }
  return cells;
}

uint64_t RunSeedOf(const Study& study, const JobIndex& index) {
  const auto seed_index = static_cast<uint64_t>(index.seed_index);
  if (study.streams == Streams::kCommon) return DeriveCommonRunSeed(study.base_seed, seed_index);
  return DeriveRunSeed(study.base_seed, index.point,
                       static_cast<uint64_t>(study.algorithms[index.algorithm]), seed_index);
}

const RunMemo::Runs* RunMemo::RunsOf(const Model& model) const {
  for (const std::unique_ptr<Entry>& e : entries_) {
    if (e->algorithm == model.algorithm && e->scenario == model.scenario) return &e->runs;
  }
  return nullptr;
}

void RunMemo::Add(const Model& model, uint64_t run_seed, const RunSummary& summary) {
  if (runs_ >= kMaxRuns) return;
  // Read back from a study that keeps its per-robot metrics only over robots, a run has lost
  // each robot's values, which a later study may want.
  if (summary.collisions.empty()) return;
  Entry* entry = nullptr;
  for (const std::unique_ptr<Entry>& e : entries_) {
    if (e->algorithm == model.algorithm && e->scenario == model.scenario) entry = e.get();
  }
  if (!entry) {
    entries_.push_back(std::make_unique<Entry>(Entry{model.scenario, model.algorithm, {}}));
    entry = entries_.back().get();
  }
  runs_ += entry->runs.emplace(run_seed, summary).second ? 1 : 0;
}

SweepOutcome RunSweep(const Study& study, const std::vector<Model>& models,
                      const SweepOptions& options) {
  SweepOutcome outcome;
  const size_t first = std::min(options.jobs.begin, JobCount(study));
  const size_t last = std::max(first, std::min(options.jobs.end, JobCount(study)));
  outcome.total = last - first;
  const size_t chunk = std::max<size_t>(options.chunk, 1);
  std::vector<std::optional<JobResult>> slots(std::min(chunk, outcome.total));
  // Each model's runs made before, looked up once.
  std::vector<const RunMemo::Runs*> earlier(models.size(), nullptr);
  for (size_t m = 0; m < models.size() && options.earlier; ++m) {
    earlier[m] = options.earlier->RunsOf(models[m]);
  }
  std::atomic<size_t> done{0};
  // Each model's jobs still to run: the last to finish drops the model's nominal path, which
  // would otherwise stay until its chunk is delivered (a chunk of 1024 one-seed models holds
  // 90 MB of them).
  const auto seeds = static_cast<size_t>(study.seed_count);
  std::vector<std::atomic<size_t>> jobs_left(models.size());
  for (size_t job = first; job < last; ++job) ++jobs_left[job / seeds];
  std::mutex progress_mutex;
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_progress = Clock::now();

  // A slot is read while others are written only when aborting: each says when it is done.
  std::vector<std::atomic<bool>> ready(slots.size());
  // The missing jobs so far and, at an interruption, the rest of [end, last).
  auto note_missing = [&](size_t from, size_t to) {
    if (from >= to) return;
    if (!outcome.missing.empty() && outcome.missing.back().end == from) {
      outcome.missing.back().end = to;
    } else {
      outcome.missing.push_back({from, to});
    }
  };
  // Delivers the finished slots of [begin, end) in job order, up to the first that is not: what
  // is delivered stays a prefix of the jobs, as the journal must be to be resumed. (Jobs start
  // in index order, so past that first gap are only runs that finished while it was in
  // progress, when a second interruption abandons it: at most threads - 1 runs.)
  auto deliver = [&](size_t begin, size_t end) {
    for (size_t job = begin; job < end; ++job) {
      if (!ready[job - begin].load(std::memory_order_acquire)) {
        note_missing(job, end);
        return;
      }
      ++outcome.finished;
      if (options.on_result) options.on_result(*slots[job - begin]);
    }
  };

  for (size_t begin = first; begin < last; begin += chunk) {
    const size_t end = std::min(begin + chunk, last);
    for (auto& slot : slots) slot.reset();
    for (auto& flag : ready) flag.store(false, std::memory_order_relaxed);
    auto run_chunk = [&] {
      ParallelFor(begin, end, options.threads, options.stop, [&](size_t job) {
        JobResult result;
        result.job = job;
        result.index = JobAt(study, job);
        result.run_seed = RunSeedOf(study, result.index);
        const size_t m = result.index.point * study.algorithms.size() + result.index.algorithm;
        const RunMemo::Runs* made = earlier[m];
        const auto found = made ? made->find(result.run_seed) : RunMemo::Runs::const_iterator{};
        try {
          result.summary =
              made && found != made->end() ? found->second : Run(models[m], result.run_seed);
        } catch (const RunError& e) {
          throw RunError(
              e.field(),
              PlaceOf(study, result.index.point, study.algorithms[result.index.algorithm]) +
                  ", seed index " + std::to_string(result.index.seed_index) + ": " + e.what());
        }
        if (jobs_left[m].fetch_sub(1) == 1 && models[m].nominal_path) {
          models[m].nominal_path->Release();
        }
        slots[job - begin] = std::move(result);
        ready[job - begin].store(true, std::memory_order_release);
        const size_t finished = done.fetch_add(1) + 1;
        if (options.on_finished) options.on_finished(finished);
        if (options.on_progress && progress_mutex.try_lock()) {
          const Clock::time_point now = Clock::now();
          if (now - last_progress > std::chrono::milliseconds(200) || finished == outcome.total) {
            last_progress = now;
            options.on_progress(finished, outcome.total);
          }
          progress_mutex.unlock();
        }
      });
    };
    if (!options.abort) {
      run_chunk();
    } else {
      // The chunk runs on a thread of its own while this one watches for an abort.
      std::mutex mutex;
      std::condition_variable chunk_done;
      bool finished = false;
      std::exception_ptr error;
      std::thread runner([&] {
        try {
          run_chunk();
        } catch (...) {
          error = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        finished = true;
        chunk_done.notify_one();
      });
      std::unique_lock<std::mutex> lock(mutex);
      while (true) {
        // A second signal during the chunk ends the sweep this way even when the chunk has
        // finished since, so that what it does does not depend on when the runs in progress end.
        // An error of a chunk that has ended comes first: the sweep fails with it.
        if (options.abort->load() && !(finished && error)) {
          lock.unlock();
          std::exception_ptr delivery_error;
          try {
            deliver(begin, end);
          } catch (...) {
            delivery_error = std::current_exception();
          }
          note_missing(end, last);
          if (options.on_abort) options.on_abort(outcome, delivery_error);
          std::terminate();  // on_abort must not return: the runner still uses this frame
        }
        if (finished) break;
        chunk_done.wait_for(lock, std::chrono::milliseconds(20));
      }
      lock.unlock();
      runner.join();
      if (error) std::rethrow_exception(error);
    }
    // Deliver in job order; note the jobs an interruption left out.
    deliver(begin, end);
    if (options.stop && options.stop->load()) {
      note_missing(end, last);
      break;
    }
  }
  if (options.on_progress) options.on_progress(outcome.finished, outcome.total);
  return outcome;
}

}  // namespace mrcov::engine
