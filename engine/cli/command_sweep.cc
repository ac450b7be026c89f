// `mrcov sweep` and `mrcov validate`: a study's runs in parallel, aggregated into summaries.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "engine/batch.h"
#include "engine/cli/arguments.h"
#include "engine/cli/commands.h"
#include "engine/io/input_error.h"
#include "engine/io/study_json.h"
#include "engine/io/sweep_output.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnInterrupt(int) {
  g_stop.store(true);
  // A second Ctrl-C ends the process at once.
  std::signal(SIGINT, SIG_DFL);
}

struct SweepArguments {
  std::string file;
  io::StudyChanges changes;
  int threads = 0;
  std::string out = "results";
};

SweepArguments ParseSweepArguments(const std::vector<std::string>& args, const char* command) {
  const Arguments a(args, {"--seeds", "--threads", "--out"}, {});
  SweepArguments parsed;
  for (const std::string& p : a.positional()) {
    if (p.find('=') != std::string::npos) {
      parsed.changes.assignments.push_back(p);
    } else if (parsed.file.empty()) {
      parsed.file = p;
    } else {
      throw io::InputError(std::string("command line: ") + command +
                           ": expected one study file and PATH=VALUE changes, found a second "
                           "file \"" +
                           p + "\"");
    }
  }
  if (parsed.file.empty()) {
    throw io::InputError(std::string("command line: ") + command +
                         ": expected a study file, found nothing");
  }
  if (const auto seeds = a.Unsigned("--seeds")) {
    if (*seeds < 1 || *seeds > 100000000) {
      throw io::InputError("command line: --seeds: expected an integer in [1, 1e8], found " +
                           std::to_string(*seeds));
    }
    parsed.changes.seed_count = static_cast<int>(*seeds);
  }
  if (const auto threads = a.Unsigned("--threads")) {
    if (*threads < 1 || *threads > 1024) {
      throw io::InputError("command line: --threads: expected an integer in [1, 1024], found " +
                           std::to_string(*threads));
    }
    parsed.threads = static_cast<int>(*threads);
  }
  if (const auto out = a.Value("--out")) parsed.out = *out;
  return parsed;
}

std::vector<engine::Study> LoadStudies(const SweepArguments& a) {
  std::vector<engine::Study> studies;
  for (const std::string& file : io::StudyFilesOf(a.file)) {
    studies.push_back(io::LoadStudy(file, a.changes));
  }
  return studies;
}

class Progress {
 public:
  explicit Progress(std::string name) : name_(std::move(name)), terminal_(::isatty(2) != 0) {}

  void Update(size_t done, size_t total) {
    const double elapsed = Elapsed();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 ? (total - done) / rate : 0.0;
    if (terminal_) {
      const int width = 30;
      const int filled = total ? static_cast<int>(width * done / total) : width;
      std::fprintf(stderr, "\r%s [%s%s] %zu/%zu runs, %.0f runs/s, ETA %.0f s ", name_.c_str(),
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                   total, rate, eta);
      if (done == total) std::fputc('\n', stderr);
      return;
    }
    // Not a terminal: one line per 10%.
    const size_t decile = total ? 10 * done / total : 10;
    if (decile > last_decile_) {
      last_decile_ = decile;
      std::fprintf(stderr, "%s: %zu/%zu runs (%zu%%), %.0f runs/s, ETA %.0f s\n", name_.c_str(),
                   done, total, decile * 10, rate, eta);
    }
  }

  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::string name_;
  bool terminal_;
  size_t last_decile_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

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
bool SweepOne(const engine::Study& study, const SweepArguments& a) {
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  const std::string folder = a.out + "/" + study.name;
  io::RemoveSummaries(folder);
  io::RunsWriter writer(folder, study);
  std::vector<engine::Aggregate> cells;
  for (const engine::StudyPoint& point : study.points) {
    for (size_t alg = 0; alg < study.algorithms.size(); ++alg) {
      cells.emplace_back(static_cast<int>(point.scenario.robots.starts.size()));
    }
  }
  Progress progress(study.name);
  engine::SweepOptions options;
  options.threads = a.threads > 0 ? a.threads : engine::DefaultThreadCount();
  options.stop = &g_stop;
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
  const io::SweepReport report{study, cells, {options.threads, wall, outcome.finished}};
  io::WriteSummaries(folder, report);
  std::cout << io::SummaryMarkdown(report) << "\n";
  std::fprintf(stderr, "%s: %zu runs in %.1f s (%.0f runs/s, %d threads); results in %s/\n",
               study.name.c_str(), outcome.finished, wall, outcome.finished / wall, options.threads,
               folder.c_str());
  return true;
}

}  // namespace

int SweepCommand(const std::vector<std::string>& args) {
  const SweepArguments a = ParseSweepArguments(args, "sweep");
  // Every study is read and checked before the first run starts.
  const std::vector<engine::Study> studies = LoadStudies(a);
  std::signal(SIGINT, OnInterrupt);
  for (const engine::Study& study : studies) {
    if (!SweepOne(study, a)) return 130;
  }
  return 0;
}

int ValidateCommand(const std::vector<std::string>& args) {
  const SweepArguments a = ParseSweepArguments(args, "validate");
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
