#pragma once
// The subcommands of `mrcov`. Each returns the process exit code; bad input is thrown as
// io::InputError and becomes exit code 2 in main.

#include <string>
#include <vector>

namespace mrcov::cli {

int RunCommand(const std::vector<std::string>& args);
int ScenarioCommand(const std::vector<std::string>& args);
int SweepCommand(const std::vector<std::string>& args);
int ValidateCommand(const std::vector<std::string>& args);

}  // namespace mrcov::cli
