// `mrcov sweep` and `mrcov validate`: a study's runs in parallel, aggregated into summaries.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "engine/batch.h"
#include "engine/cli/arguments.h"
#include "engine/cli/commands.h"
#include "engine/cli/interrupt.h"
#include "engine/cli/progress.h"
#include "engine/cli/study_arguments.h"
#include "engine/cli/study_page.h"
#include "engine/io/input_error.h"
#include "engine/io/provenance.h"
#include "engine/io/study_json.h"
#include "engine/io/sweep_output.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

std::string Describe(const engine::Study& study, const engine::JobRange& range) {
  const engine::JobIndex first = engine::JobAt(study, range.begin);
  const engine::JobIndex last = engine::JobAt(study, range.end - 1);
  auto name = [&](const engine::JobIndex& j) {
    return "point " + std::to_string(j.point) + " " +
           engine::AlgorithmName(study.algorithms[j.algorithm]) + " seed " +
           std::to_string(j.seed_index);
  };
  return std::to_string(range.end - range.begin) + " runs from " + name(first) + " to " +
         name(last);
}

// Runs one study; returns false when it was interrupted.
bool SweepOne(const engine::Study& study, const StudyArguments& a, const std::atomic<bool>* stop) {
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  const std::string folder = a.out + "/" + study.name;
  io::RemoveSummaries(folder);
  io::RunsWriter writer(folder, study);
  std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
  Progress progress(study.name);
  engine::SweepOptions options;
  options.threads = engine::EffectiveThreadCount(a.threads);
  if (a.threads > options.threads) {
    std::fprintf(stderr, "%s: --threads %d: this machine runs at most %d\n", study.name.c_str(),
                 a.threads, options.threads);
  }
  options.stop = stop;
  options.on_result = [&](const engine::JobResult& r) {
    writer.Write(r);
    cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
  };
  options.on_progress = [&](size_t done, size_t total) { progress.Update(done, total); };
  const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
  writer.Finish();
  const double wall = progress.Elapsed();

  if (!outcome.missing.empty()) {
    std::fprintf(stderr,
                 "\n%s: interrupted: %zu of %zu runs finished and are in %s/runs.csv; no "
                 "summary written. Missing:\n",
                 study.name.c_str(), outcome.finished, outcome.total, folder.c_str());
    for (const engine::JobRange& range : outcome.missing) {
      std::fprintf(stderr, "  %s\n", Describe(study, range).c_str());
    }
    return false;
  }
  const io::SweepReport report{
      study, cells, {options.threads, wall, outcome.finished, io::PeakResidentBytes()}};
  io::WriteSummaries(folder, report);
  std::cout << io::SummaryMarkdown(report) << "\n";
  std::fprintf(stderr, "%s: %zu runs in %.1f s (%.0f runs/s, %d threads); results in %s/\n",
               study.name.c_str(), outcome.finished, wall, outcome.finished / wall, options.threads,
               folder.c_str());
  // The study page: representative runs, figures and index.html, after the summaries.
  const std::string page = WriteStudyPage(folder, study, models);
  std::fprintf(stderr, "%s: page %s\n", study.name.c_str(), page.c_str());
  return true;
}

}  // namespace

int SweepCommand(const std::vector<std::string>& args) {
  const StudyArguments a = ParseStudyArguments(args, "sweep");
  // Every study is read and checked before the first run starts.
  const std::vector<engine::Study> studies = LoadStudies(a);
  const std::atomic<bool>* stop = StopOnInterrupt();
  for (const engine::Study& study : studies) {
    if (!SweepOne(study, a, stop)) return 130;
  }
  return 0;
}

int ValidateCommand(const std::vector<std::string>& args) {
  const StudyArguments a = ParseStudyArguments(args, "validate");
  size_t total = 0;
  for (const engine::Study& study : LoadStudies(a)) {
    const size_t jobs = engine::JobCount(study);
    total += jobs;
    std::printf("%s: %zu points x %zu algorithms x %d seeds = %zu runs\n", study.name.c_str(),
                study.points.size(), study.algorithms.size(), study.seed_count, jobs);
  }
  std::printf("total: %zu runs\n", total);
  return 0;
}

}  // namespace mrcov::cli
