// RunSweep in process: results delivered in job order and independent of thread count, chunk
// size, which other jobs run and interruption; job i run alone equals job i in the batch.

#include "engine/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "engine/rng.h"

namespace mrcov::engine {
namespace {

// The reference scenario, shortened, with the obstacle's aggressiveness as the one axis.
Study SmallStudy(int seeds,
                 std::vector<Algorithm> algorithms = {Algorithm::kExisting, Algorithm::kModified}) {
  Study s;
  s.name = "small";
  s.algorithms = std::move(algorithms);
  s.seed_count = seeds;
  s.base_seed = 7;
  s.axes = {"obstacles[0].aggressiveness"};
  for (double a : {1.0, 9.0}) {
    StudyPoint p;
    p.axis_values = {a == 1.0 ? "1" : "9"};
    p.scenario.iterations = 40;
    p.scenario.obstacles[0].aggressiveness = a;
    s.points.push_back(p);
  }
  return s;
}

std::vector<JobResult> Sweep(const Study& study, int threads, size_t chunk = 1024,
                             SweepOutcome* outcome = nullptr,
                             const std::atomic<bool>* stop = nullptr,
                             std::function<void(size_t)> on_finished = {}) {
  const std::vector<Model> models = CompileStudy(study);
  std::vector<JobResult> results;
  SweepOptions options;
  options.threads = threads;
  options.chunk = chunk;
  options.stop = stop;
  options.on_finished = std::move(on_finished);
  options.on_result = [&](const JobResult& r) { results.push_back(r); };
  const SweepOutcome o = RunSweep(study, models, options);
  if (outcome) *outcome = o;
  return results;
}

// Every result field; the compute time is not a result.
void ExpectSameRun(const RunSummary& a, const RunSummary& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.robot_contacts, b.robot_contacts);
  EXPECT_EQ(a.min_separation, b.min_separation);
  EXPECT_EQ(a.path_length, b.path_length);
  EXPECT_EQ(a.total_collisions, b.total_collisions);
  EXPECT_EQ(a.total_events, b.total_events);
  EXPECT_EQ(a.robots_in_collision, b.robots_in_collision);
  EXPECT_EQ(a.final_position_error, b.final_position_error);
  EXPECT_EQ(a.final_objective, b.final_objective);
  EXPECT_EQ(a.coverage_complete, b.coverage_complete);
  EXPECT_EQ(a.completion_iteration, b.completion_iteration);
  EXPECT_EQ(a.obstacle_exit_iteration, b.obstacle_exit_iteration);
}

void ExpectSameResults(const std::vector<JobResult>& a, const std::vector<JobResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t j = 0; j < a.size(); ++j) {
    SCOPED_TRACE("job " + std::to_string(a[j].job));
    EXPECT_EQ(a[j].job, b[j].job);
    EXPECT_EQ(a[j].run_seed, b[j].run_seed);
    ExpectSameRun(a[j].summary, b[j].summary);
  }
}

TEST(SweepTest, DeliversEveryJobInOrderWithItsDerivedSeed) {
  const Study study = SmallStudy(3);
  SweepOutcome outcome;
  const std::vector<JobResult> results = Sweep(study, 2, 1024, &outcome);
  EXPECT_EQ(outcome.total, 12u);
  EXPECT_EQ(outcome.finished, 12u);
  EXPECT_TRUE(outcome.missing.empty());
  ASSERT_EQ(results.size(), 12u);
  for (size_t j = 0; j < results.size(); ++j) {
    const JobResult& r = results[j];
    EXPECT_EQ(r.job, j);
    const JobIndex expected = JobAt(study, j);
    EXPECT_EQ(r.index.point, expected.point);
    EXPECT_EQ(r.index.algorithm, expected.algorithm);
    EXPECT_EQ(r.index.seed_index, expected.seed_index);
    EXPECT_EQ(r.run_seed, RunSeedOf(study, r.index));
    // Common streams (the default): the seed index alone picks the run seed.
    EXPECT_EQ(r.run_seed, DeriveCommonRunSeed(7, static_cast<uint64_t>(r.index.seed_index)));
    EXPECT_EQ(r.summary.seed, r.run_seed);
  }
  // Distinct seed indices, distinct streams; every cell shares them.
  for (size_t i = 0; i < results.size(); ++i) {
    for (size_t j = i + 1; j < results.size(); ++j) {
      EXPECT_EQ(results[i].run_seed == results[j].run_seed,
                results[i].index.seed_index == results[j].index.seed_index);
    }
  }
}

TEST(SweepTest, IndependentStreamsDeriveEachJobsSeed) {
  Study study = SmallStudy(3);
  study.streams = Streams::kIndependent;
  for (const JobResult& r : Sweep(study, 2)) {
    EXPECT_EQ(r.run_seed, DeriveRunSeed(7, r.index.point,
                                        static_cast<uint64_t>(study.algorithms[r.index.algorithm]),
                                        static_cast<uint64_t>(r.index.seed_index)));
    EXPECT_EQ(r.summary.seed, r.run_seed);
  }
}

TEST(SweepTest, ResultsDoNotDependOnThreadsOrChunks) {
  const Study study = SmallStudy(4);
  const std::vector<JobResult> serial = Sweep(study, 1);
  ExpectSameResults(serial, Sweep(study, 2));
  ExpectSameResults(serial, Sweep(study, 3, 5));
  ExpectSameResults(serial, Sweep(study, 2, 1));
}

// The models of points that differ in fields other than the samples and the robot count hold
// one set of samples, rows and tiles; a point of another density has its own.
TEST(SweepTest, ModelsOfTheSameSamplesShareThem) {
  Study study = SmallStudy(1);
  StudyPoint other = study.points[0];
  other.axis_values = {"5"};
  other.scenario.density[0].sigma = {1.5, 1.5};
  study.points.push_back(other);
  const std::vector<Model> models = CompileStudy(study);
  ASSERT_EQ(models.size(), 6u);
  ASSERT_NE(models[0].grid_samples, nullptr);
  for (size_t m = 1; m < 4; ++m) {
    EXPECT_EQ(models[m].grid_samples, models[0].grid_samples) << m;
    EXPECT_EQ(models[m].grid_rows, models[0].grid_rows) << m;
    EXPECT_EQ(models[m].sample_tiles, models[0].sample_tiles) << m;
  }
  EXPECT_NE(models[4].grid_samples, models[0].grid_samples);
  EXPECT_EQ(models[5].grid_samples, models[4].grid_samples);
}

TEST(SweepTest, JobAloneEqualsJobInTheBatch) {
  const Study study = SmallStudy(3);
  const std::vector<Model> models = CompileStudy(study);
  ASSERT_EQ(models.size(), study.points.size() * study.algorithms.size());
  const std::vector<JobResult> batch = Sweep(study, 2);
  for (size_t job : {size_t{0}, size_t{4}, size_t{7}, size_t{11}}) {
    SCOPED_TRACE("job " + std::to_string(job));
    const JobIndex index = JobAt(study, job);
    const Model alone =
        Compile(study.points[index.point].scenario, study.algorithms[index.algorithm]);
    ExpectSameRun(engine::Run(alone, RunSeedOf(study, index)), batch[job].summary);
  }
}

TEST(SweepTest, ResultsDoNotDependOnWhichOtherJobsRun) {
  // More seeds: the first ones are the same runs. One algorithm: the same runs as its column
  // in a study of both.
  const std::vector<JobResult> both = Sweep(SmallStudy(3), 2);
  const std::vector<JobResult> more = Sweep(SmallStudy(6), 2);
  const std::vector<JobResult> modified = Sweep(SmallStudy(3, {Algorithm::kModified}), 2);
  size_t m = 0;
  for (const JobResult& r : both) {
    SCOPED_TRACE("job " + std::to_string(r.job));
    const JobResult& same =
        more[(r.index.point * 2 + r.index.algorithm) * 6 + static_cast<size_t>(r.index.seed_index)];
    EXPECT_EQ(same.run_seed, r.run_seed);
    ExpectSameRun(same.summary, r.summary);
    if (r.index.algorithm == 1) {
      ASSERT_LT(m, modified.size());
      EXPECT_EQ(modified[m].run_seed, r.run_seed);
      ExpectSameRun(modified[m].summary, r.summary);
      ++m;
    }
  }
  EXPECT_EQ(m, modified.size());

  // Another study seed gives other runs.
  Study other = SmallStudy(3);
  other.base_seed = 8;
  const std::vector<JobResult> reseeded = Sweep(other, 2);
  EXPECT_NE(reseeded[0].run_seed, both[0].run_seed);
}

TEST(SweepTest, AJobRangeRunsThoseJobsOfTheWholeSweep) {
  const Study study = SmallStudy(3);  // 12 jobs
  const std::vector<JobResult> all = Sweep(study, 2);
  const std::vector<Model> models = CompileStudy(study);
  for (const JobRange range : {JobRange{0, 5}, JobRange{5, 12}, JobRange{7, 7}, JobRange{10, 99}}) {
    SCOPED_TRACE("jobs [" + std::to_string(range.begin) + ", " + std::to_string(range.end) + ")");
    std::vector<JobResult> part;
    SweepOptions options;
    options.jobs = range;
    options.threads = 2;
    options.chunk = 2;
    options.on_result = [&](const JobResult& r) { part.push_back(r); };
    const SweepOutcome outcome = RunSweep(study, models, options);
    const size_t end = std::min<size_t>(range.end, all.size());
    EXPECT_EQ(outcome.total, end - range.begin);
    EXPECT_EQ(outcome.finished, end - range.begin);
    EXPECT_TRUE(outcome.missing.empty());
    ASSERT_EQ(part.size(), end - range.begin);
    for (size_t i = 0; i < part.size(); ++i) {
      EXPECT_EQ(part[i].job, range.begin + i);
      EXPECT_EQ(part[i].run_seed, all[range.begin + i].run_seed);
      ExpectSameRun(part[i].summary, all[range.begin + i].summary);
    }
  }
}

TEST(SweepTest, StoppedBeforeTheStartRunsNothing) {
  const Study study = SmallStudy(3);
  std::atomic<bool> stop{true};
  SweepOutcome outcome;
  const std::vector<JobResult> results = Sweep(study, 2, 1024, &outcome, &stop);
  EXPECT_TRUE(results.empty());
  EXPECT_EQ(outcome.finished, 0u);
  ASSERT_EQ(outcome.missing.size(), 1u);
  EXPECT_EQ(outcome.missing[0].begin, 0u);
  EXPECT_EQ(outcome.missing[0].end, 12u);
}

TEST(SweepTest, StopBetweenChunksKeepsTheFinishedChunks) {
  const Study study = SmallStudy(3);
  const std::vector<Model> models = CompileStudy(study);
  std::atomic<bool> stop{false};
  std::vector<JobResult> results;
  SweepOptions options;
  options.threads = 2;
  options.chunk = 4;
  options.stop = &stop;
  // Delivery runs between chunks: stopping during the second one ends the sweep after it.
  options.on_result = [&](const JobResult& r) {
    results.push_back(r);
    if (r.job == 5) stop = true;
  };
  const SweepOutcome outcome = RunSweep(study, models, options);
  EXPECT_EQ(outcome.finished, 8u);
  ASSERT_EQ(results.size(), 8u);
  for (size_t j = 0; j < 8; ++j) EXPECT_EQ(results[j].job, j);
  ASSERT_EQ(outcome.missing.size(), 1u);
  EXPECT_EQ(outcome.missing[0].begin, 8u);
  EXPECT_EQ(outcome.missing[0].end, 12u);
}

TEST(SweepTest, InterruptedSweepAccountsForEveryJob) {
  // Stopped by a worker in the middle of a chunk, once 30 of 160 runs have finished: whatever
  // finished is delivered in order, equal to the same jobs of a full sweep, and the missing
  // ranges cover the rest.
  const Study study = SmallStudy(40);
  const std::vector<JobResult> full = Sweep(study, 2);
  std::atomic<bool> stop{false};
  SweepOutcome outcome;
  const std::vector<JobResult> partial = Sweep(study, 2, 1024, &outcome, &stop, [&](size_t done) {
    if (done == 30) stop = true;
  });
  // The runs already started when the stop came may finish after it; no new one starts.
  EXPECT_GE(outcome.finished, 30u);
  EXPECT_LT(outcome.finished, outcome.total);

  EXPECT_EQ(outcome.total, full.size());
  EXPECT_EQ(outcome.finished, partial.size());
  std::vector<int> seen(outcome.total, 0);
  for (size_t i = 0; i < partial.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(partial[i - 1].job, partial[i].job);
    }
    ++seen[partial[i].job];
    EXPECT_EQ(partial[i].run_seed, full[partial[i].job].run_seed);
    ExpectSameRun(partial[i].summary, full[partial[i].job].summary);
  }
  size_t missing = 0;
  for (size_t r = 0; r < outcome.missing.size(); ++r) {
    const JobRange& range = outcome.missing[r];
    EXPECT_LT(range.begin, range.end);
    // Disjoint and merged: no two ranges touch.
    if (r > 0) {
      EXPECT_LT(outcome.missing[r - 1].end, range.begin);
    }
    for (size_t j = range.begin; j < range.end; ++j) ++seen[j];
    missing += range.end - range.begin;
  }
  EXPECT_EQ(outcome.finished + missing, outcome.total);
  for (size_t j = 0; j < seen.size(); ++j) EXPECT_EQ(seen[j], 1) << "job " << j;
  if (outcome.missing.empty()) {
    GTEST_LOG_(INFO) << "the sweep finished before the stop; nothing interrupted";
  }
}

// A memo of runs made before hands out exactly those runs, and only for the same scenario,
// algorithm and run seed: a job it holds is not run again (its compute time is the one
// recorded), every other job is.
TEST(SweepTest, RunsMadeBeforeAreTakenForTheSameScenarioAlgorithmAndSeed) {
  const Study study = SmallStudy(6);
  const std::vector<JobResult> plain = Sweep(study, 2);
  const std::vector<Model> models = CompileStudy(study);
  RunMemo memo;
  for (const JobResult& r : plain) {
    if (r.index.seed_index % 2 != 0) continue;  // every other seed only
    RunSummary marked = r.summary;
    marked.compute_seconds = -1.0;  // tells a memo hit from a run
    memo.Add(models[r.index.point * study.algorithms.size() + r.index.algorithm], r.run_seed,
             marked);
  }
  std::vector<JobResult> results;
  SweepOptions options;
  options.threads = 2;
  options.earlier = &memo;
  options.on_result = [&](const JobResult& r) { results.push_back(r); };
  RunSweep(study, models, options);
  ExpectSameResults(plain, results);
  for (const JobResult& r : results) {
    EXPECT_EQ(r.summary.compute_seconds < 0, r.index.seed_index % 2 == 0) << "job " << r.job;
  }
  // Another scenario with the same seeds takes nothing.
  Study other = study;
  for (StudyPoint& p : other.points) p.scenario.iterations = 41;
  const std::vector<Model> other_models = CompileStudy(other);
  for (const Model& m : other_models) EXPECT_EQ(memo.RunsOf(m), nullptr);
}

TEST(SweepTest, ProgressReportsTheFinalCount) {
  const Study study = SmallStudy(2);
  const std::vector<Model> models = CompileStudy(study);
  std::atomic<size_t> last_done{0};
  std::atomic<size_t> last_total{0};
  SweepOptions options;
  options.threads = 2;
  options.on_progress = [&](size_t done, size_t total) {
    last_done = done;
    last_total = total;
  };
  RunSweep(study, models, options);
  EXPECT_EQ(last_done.load(), 8u);
  EXPECT_EQ(last_total.load(), 8u);
}

// A run whose state turns non-finite fails the sweep with the place it happened: the study
// file, the grid point with its axis values, the algorithm and the seed index. (It once
// finished as "coverage complete" with NaN positions.)
TEST(SweepTest, NonFiniteRunNamesItsPointAndSeed) {
  Study study = SmallStudy(2, {Algorithm::kModified});
  study.file = "small.json";
  std::vector<Model> models = CompileStudy(study);
  models[1].dt = 1e-310;  // past Validate's range, as an overflow would be
  SweepOptions options;
  options.threads = 1;
  try {
    RunSweep(study, models, options);
    FAIL() << "the sweep finished";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("small.json: grid point 1 (obstacles[0].aggressiveness=9)"
                                          ", algorithm modified, seed index 0: seed ",
                                          0),
              0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("position error is not finite"), std::string::npos);
  }
}

}  // namespace
}  // namespace mrcov::engine
