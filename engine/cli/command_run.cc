// `mrcov run`: one run of one scenario, with a human summary and optional trace and JSON.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>

#include "engine/cli/arguments.h"
#include "engine/cli/commands.h"
#include "engine/cli/study_arguments.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/run_json.h"
#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/resources.h"
#include "engine/run.h"

namespace mrcov::cli {
namespace {

void PrintSummary(const std::string& source, const engine::Model& model,
                  const engine::RunSummary& s) {
  std::printf("mrcov run: %s, algorithm %s, seed %llu\n", source.c_str(),
              engine::AlgorithmName(model.algorithm), static_cast<unsigned long long>(s.seed));
  std::printf("%-6s %11s %7s %15s %12s %15s %14s\n", "robot", "collisions", "events",
              "min_separation", "path_length", "robot_contacts", "robot_min_gap");
  for (size_t i = 0; i < s.collisions.size(); ++i) {
    std::printf("%-6zu %11d %7d %15.4f %12.3f %15d %14.4f\n", i + 1, s.collisions[i], s.events[i],
                s.min_separation[i], s.path_length[i], s.robot_contacts[i], s.robot_min_gap[i]);
  }
  std::printf("total collisions %d, events %d, robots in collision %d\n", s.total_collisions,
              s.total_events, s.robots_in_collision);
  std::printf("smallest gap between robots %.4f (centre distance %.4f)\n",
              *std::min_element(s.robot_min_gap.begin(), s.robot_min_gap.end()),
              *std::min_element(s.robot_min_gap.begin(), s.robot_min_gap.end()) +
                  2.0 * model.robot_radius[0]);
  if (s.navigation) {
    std::printf("final mean distance to the goals %.6g\n", s.final_position_error);
    int arrived = 0;
    for (int k : s.arrival_iteration) arrived += k >= 0 ? 1 : 0;
    std::printf("%d of %zu robots reached their goals (tolerance %g)\n", arrived,
                s.arrival_iteration.size(), model.goal_tolerance);
    if (s.all_arrived_iteration >= 0) {
      std::printf("all there at iteration %d (t = %g)\n", s.all_arrived_iteration,
                  s.all_arrived_iteration * model.dt);
    } else {
      std::printf("not all there at once within %d iterations\n", model.iterations);
    }
  } else {
    std::printf("final position error %.6g, objective %.6g\n", s.final_position_error,
                s.final_objective);
  }
  if (!s.navigation && s.coverage_complete) {
    std::printf("coverage complete from iteration %d (epsilon %g)\n", s.completion_iteration,
                model.epsilon);
  } else if (!s.navigation) {
    std::printf("coverage incomplete after %d iterations (epsilon %g)\n", model.iterations,
                model.epsilon);
  }
  if (s.obstacle_exit_iteration >= 0) {
    std::printf("obstacles left the bound at iteration %d\n", s.obstacle_exit_iteration);
  }
  std::printf("compute time %.2f ms\n", s.compute_seconds * 1e3);
}

// "a character device": what a file that is neither regular nor a folder is, for messages.
std::string SpecialFileKind(std::filesystem::file_type type) {
  using std::filesystem::file_type;
  switch (type) {
    case file_type::character:
      return "a character device";
    case file_type::block:
      return "a block device";
    case file_type::fifo:
      return "a pipe";
    case file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

// Throws InputError unless `path` (given by `option`) can be written: not a folder, in a folder
// that exists and is writable, or can be made in one that is.
void CheckOutputFile(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  const std::string where = "command line: " + option + ": ";
  if (path.empty()) throw io::InputError(where + "expected a file name, found \"\"");
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) {
    throw io::InputError(where + "expected a file, found the folder \"" + path + "\"");
  }
  // An output is written beside its target and renamed over it: over a device, a pipe or a
  // socket that would replace the special file itself (as root, /dev/null with it).
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw io::InputError(where + "expected a regular file or a new one, found \"" + path +
                         "\", which is " + SpecialFileKind(status.type()));
  }
  // The nearest folder that exists: the file's, or the one its missing folders are made in.
  fs::path folder = fs::path(path).parent_path();
  while (!folder.empty() && !fs::exists(folder, error)) folder = folder.parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, error)) {
    throw io::InputError(where + "\"" + path + "\" cannot be written: \"" + folder.string() +
                         "\" is not a folder");
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw io::InputError(where + "\"" + path + "\" cannot be written: \"" + folder.string() +
                         "\": " + std::strerror(errno));
  }
}

// Whether two paths name one file (an existing one by its device and inode, through links).
bool SameFile(const std::string& a, const std::string& b) {
  std::error_code error, error_a, error_b;
  if (std::filesystem::equivalent(a, b, error)) return true;
  const std::filesystem::path canonical_a = std::filesystem::weakly_canonical(a, error_a);
  const std::filesystem::path canonical_b = std::filesystem::weakly_canonical(b, error_b);
  return !error_a && !error_b && canonical_a == canonical_b;
}

// Throws InputError when two outputs are one file.
void CheckDistinct(const std::vector<std::pair<std::string, std::string>>& files,
                   const std::vector<std::string>& options) {
  for (size_t i = 0; i < files.size(); ++i) {
    for (size_t j = i + 1; j < files.size(); ++j) {
      if (SameFile(files[i].first, files[j].first)) {
        throw io::InputError("command line: " + options[i] + " and " + options[j] +
                             " name the same file \"" + files[j].first +
                             "\": give each output a file of its own");
      }
    }
  }
}

}  // namespace

int RunCommand(const std::vector<std::string>& args) {
  const Arguments a(args,
                    {"--seed", "--algorithm", "--trace", "--json", "--plot", "--memory-limit"}, {});
  if (a.positional().size() > 1) {
    throw io::InputError("command line: expected at most one scenario file, found " +
                         std::to_string(a.positional().size()));
  }
  const std::string source =
      a.positional().empty() ? std::string("reference scenario") : a.positional()[0];
  const engine::Scenario scenario =
      a.positional().empty() ? engine::Scenario{} : io::LoadScenario(a.positional()[0]);
  engine::Algorithm algorithm = engine::Algorithm::kModified;
  if (const auto name = a.Value("--algorithm"); name && !engine::ParseAlgorithm(*name, algorithm)) {
    throw io::InputError(
        "command line: --algorithm: expected \"existing\" or \"modified\", found \"" + *name +
        "\"");
  }
  const uint64_t seed = a.Unsigned("--seed").value_or(0);
  const std::optional<std::string> trace_path = a.Value("--trace");
  const std::optional<std::string> json_path = a.Value("--json");
  // --plot draws from the trace, so it records one even without --trace.
  const std::optional<std::string> plot_dir = a.Value("--plot");
  // Every output is checked before the run, and written all or none after it.
  if (trace_path) CheckOutputFile(*trace_path, "--trace");
  if (json_path) CheckOutputFile(*json_path, "--json");
  if (plot_dir) {
    CheckFigureDirectory(*plot_dir, "--plot");
    CheckOutputFile((std::filesystem::path(*plot_dir) / "run.html").string(), "--plot");
  }
  if (trace_path && json_path) {
    CheckDistinct({{*trace_path, ""}, {*json_path, ""}}, {"--trace", "--json"});
  }
  // An output over the scenario read would replace it.
  if (!a.positional().empty()) {
    for (const auto& [output, option] : {std::pair{trace_path, "--trace"}, {json_path, "--json"}}) {
      if (output && SameFile(*output, a.positional()[0])) {
        throw io::InputError("command line: " + std::string(option) +
                             ": expected a file other than the scenario read (\"" +
                             a.positional()[0] + "\"), found the same file \"" + *output + "\"");
      }
    }
  }

  engine::ResourceLimits limits;
  if (const auto limit = a.Value("--memory-limit")) limits.memory_bytes = ParseMemoryLimit(*limit);
  if (const auto problem = engine::CheckResources(scenario, trace_path || plot_dir, 1, limits)) {
    throw io::InputError(source, problem->path, problem->expected, problem->found);
  }
  std::optional<engine::Model> compiled;
  engine::Trace trace;
  engine::RunSummary summary;
  try {
    compiled.emplace(engine::Compile(scenario, algorithm));
    summary = engine::Run(*compiled, seed, trace_path || plot_dir ? &trace : nullptr);
  } catch (const engine::RunError& e) {
    throw io::InputError(source + ": " + e.what());
  }
  const engine::Model& model = *compiled;

  // The trace, the summary and the figures are written together: all or none.
  std::vector<std::pair<std::string, std::string>> outputs;
  std::vector<std::string> options;  // of each output
  if (trace_path) {
    outputs.emplace_back(*trace_path, io::TraceToCsv(trace));
    options.push_back("--trace");
  }
  if (json_path) {
    outputs.emplace_back(*json_path, io::RunJson(summary, algorithm, scenario).dump(2) + "\n");
    options.push_back("--json");
  }
  if (plot_dir) {
    for (auto& file : RunFigureFiles(
             *plot_dir, model, trace,
             source + ", " + engine::AlgorithmName(algorithm) + ", seed " + std::to_string(seed))) {
      outputs.push_back(std::move(file));
      options.push_back("--plot");
    }
  }
  for (size_t i = 0; i < outputs.size(); ++i) CheckOutputFile(outputs[i].first, options[i]);
  CheckDistinct(outputs, options);
  io::WriteFilesAtomically(outputs);
  PrintSummary(source, model, summary);
  if (plot_dir) std::printf("figures written to %s/ (open run.html)\n", plot_dir->c_str());
  return 0;
}

int ScenarioCommand(const std::vector<std::string>& args) {
  const Arguments a(args, {}, {"--print-default"});
  if (!a.Has("--print-default") || !a.positional().empty()) {
    throw io::InputError("command line: scenario: expected --print-default, found " +
                         (args.empty() ? std::string("nothing") : "\"" + args[0] + "\""));
  }
  std::printf("%s\n", io::ScenarioToJson(engine::Scenario{}).dump(2).c_str());
  return 0;
}

}  // namespace mrcov::cli
