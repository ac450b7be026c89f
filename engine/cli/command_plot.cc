// `mrcov plot`: the figures and replay page of one run, from a trace CSV of `mrcov run
// --trace`, or a sweep's study page again from its folder; and the figure files shared with
// `mrcov run --plot`.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/cli/arguments.h"
#include "engine/cli/commands.h"
#include "engine/cli/study_page.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/output_folder.h"
#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/plot/figures.h"
#include "engine/plot/replay.h"
#include "engine/run.h"

namespace mrcov::cli {

void CheckFigureDirectory(const std::string& directory, const std::string& option) {
  std::error_code error;
  if (std::filesystem::exists(directory, error) &&
      !std::filesystem::is_directory(directory, error)) {
    throw io::InputError("command line: " + option + ": expected a directory, found the file \"" +
                         directory + "\"");
  }
}

std::vector<std::pair<std::string, std::string>> RunFigureFiles(const std::string& directory,
                                                                const engine::Model& model,
                                                                const engine::Trace& trace,
                                                                const std::string& title) {
  const std::filesystem::path dir(directory);
  std::vector<std::pair<std::string, std::string>> files;
  for (plot::NamedFigure& figure :
       plot::RunFigures(model, trace, {.id = "run", .subtitle = title})) {
    files.emplace_back((dir / (figure.name + ".svg")).string(), std::move(figure.svg));
  }
  files.emplace_back(
      (dir / "run.html").string(),
      plot::RunPage(model, trace,
                    {.title = "mrcov run: " + title,
                     .description = "One run of mrcov: the animated replay (play/pause, time "
                                    "slider) and the figures of the report's Figs. 4.1-4.6. "
                                    "Self-contained: this file needs no network.",
                     .id = "run"}));
  return files;
}

int PlotCommand(const std::vector<std::string>& args) {
  const Arguments a(args, {"--scenario", "--algorithm", "--out"}, {});
  if (a.positional().size() != 1) {
    throw io::InputError("command line: plot: expected one trace CSV file, found " +
                         std::to_string(a.positional().size()) + " arguments");
  }
  const std::string trace_path = a.positional()[0];
  std::error_code error;
  if (std::filesystem::is_directory(trace_path, error)) {
    // A sweep's folder: its study page again, from summary.json and replays/.
    if (a.Value("--scenario") || a.Value("--algorithm") || a.Value("--out")) {
      throw io::InputError(
          "command line: plot: a study folder takes no --scenario, --algorithm or --out "
          "(the page is drawn into it)");
    }
    // One writer per folder, as for sweep and merge (io/output_folder.h): the lock of the output
    // folder the study's folder is in, before anything is written. A folder without a
    // summary.json is no sweep's: RedrawStudyPage refuses it, and no lock is made beside it.
    std::optional<io::FolderLock> lock;
    if (std::filesystem::exists(std::filesystem::path(trace_path) / "summary.json", error)) {
      std::string command = "mrcov plot";
      for (const std::string& arg : args) command += " " + arg;
      const std::string out = io::OutputFolderOf(trace_path);
      lock.emplace(io::LockFile(out), out, io::FolderLock::Mode::kExclusive, command);
    }
    const std::vector<std::string> files = RedrawStudyPage(trace_path);
    std::printf("mrcov plot: %zu files written:\n", files.size());
    for (const std::string& file : files) std::printf("  %s\n", file.c_str());
    return 0;
  }
  const std::optional<std::string> scenario_path = a.Value("--scenario");
  const engine::Scenario scenario =
      scenario_path ? io::LoadScenario(*scenario_path) : engine::Scenario{};
  const std::string scenario_name = scenario_path ? *scenario_path : "the reference scenario";
  engine::Algorithm algorithm = engine::Algorithm::kModified;
  const std::optional<std::string> algorithm_name = a.Value("--algorithm");
  if (algorithm_name && !engine::ParseAlgorithm(*algorithm_name, algorithm)) {
    throw io::InputError(
        "command line: --algorithm: expected \"existing\" or \"modified\", found \"" +
        *algorithm_name + "\"");
  }
  std::filesystem::path default_out(trace_path);
  default_out.replace_extension();
  const std::string out = a.Value("--out").value_or(default_out.string() + "_figures");
  CheckFigureDirectory(out, "--out");

  const engine::Trace trace =
      io::TraceFromCsv(io::ReadFile(trace_path, io::kMaxLargeInputBytes), trace_path);
  const engine::Model model = engine::Compile(scenario, algorithm);
  if (trace.n_robots != model.n_robots || trace.n_obstacles != model.n_obstacles) {
    throw io::InputError(trace_path + ": expected " + std::to_string(model.n_robots) +
                         " robots and " + std::to_string(model.n_obstacles) + " obstacles, as in " +
                         scenario_name + ", found " + std::to_string(trace.n_robots) +
                         " robots and " + std::to_string(trace.n_obstacles) +
                         " obstacles (pass the trace's scenario with --scenario)");
  }
  if (static_cast<int>(trace.iteration.size()) != model.iterations + 1) {
    std::fprintf(
        stderr, "mrcov plot: note: the trace has %zu rows, %s has %d iterations (%d rows)\n",
        trace.iteration.size(), scenario_name.c_str(), model.iterations, model.iterations + 1);
  }
  std::string title = std::filesystem::path(trace_path).filename().string();
  if (algorithm_name) title += ", algorithm " + *algorithm_name;
  // Drawn in memory, then written all or none.
  const std::vector<std::pair<std::string, std::string>> files =
      RunFigureFiles(out, model, trace, title);
  io::WriteFilesAtomically(files);
  std::printf("mrcov plot: %zu files written:\n", files.size());
  for (const auto& file : files) std::printf("  %s\n", file.first.c_str());
  return 0;
}

}  // namespace mrcov::cli
