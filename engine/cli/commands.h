#pragma once
// The subcommands of `mrcov`. Each returns the process exit code; bad input is thrown as
// io::InputError and becomes exit code 2 in main.

#include <string>
#include <utility>
#include <vector>

namespace mrcov::engine {
struct Model;
struct Trace;
}  // namespace mrcov::engine

namespace mrcov::cli {

int RunCommand(const std::vector<std::string>& args);
int ScenarioCommand(const std::vector<std::string>& args);
int SweepCommand(const std::vector<std::string>& args);
int MergeCommand(const std::vector<std::string>& args);
int ValidateCommand(const std::vector<std::string>& args);
int CheckCommand(const std::vector<std::string>& args);
int ReportCommand(const std::vector<std::string>& args);
int PlotCommand(const std::vector<std::string>& args);

// The figures of one run (arena, density, error, objective, collisions as SVG) and its
// standalone page run.html, drawn in memory as (path in `directory`, content) pairs for
// io::WriteFilesAtomically. Shared by `run --plot` and `plot`.
std::vector<std::pair<std::string, std::string>> RunFigureFiles(const std::string& directory,
                                                                const engine::Model& model,
                                                                const engine::Trace& trace,
                                                                const std::string& title);
// Throws InputError when `directory` exists and is not a directory (named by `option`).
void CheckFigureDirectory(const std::string& directory, const std::string& option);

}  // namespace mrcov::cli
