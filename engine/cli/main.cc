// mrcov: multi-robot coverage with dynamic-obstacle avoidance, simulated by the hundred
// thousand.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/cli/commands.h"
#include "engine/io/input_error.h"
#include "engine/model.h"

namespace {

constexpr const char* kUsage =
    "usage: mrcov <command> [arguments]\n"
    "\n"
    "commands:\n"
    "  run [scenario.json] [--seed N] [--algorithm existing|modified]\n"
    "      [--trace trace.csv] [--json summary.json] [--plot DIR] [--memory-limit BYTES]\n"
    "      one run of a scenario (the reference scenario without a file)\n"
    "  scenario --print-default\n"
    "      write the reference scenario as JSON, a complete file to start from\n"
    "  sweep STUDY.json [--seeds N] [--threads T] [--out DIR] [--shard I/K] [--memory-limit B]\n"
    "      [--resume] [PATH=VALUE | PATH=V1,V2 ...]\n"
    "      run a study (or a suite of studies) in parallel; results in DIR/<study>/\n"
    "      (DIR: results/sweeps). PATH=VALUE overrides a base-scenario field, PATH=V1,V2 adds an\n"
    "      axis.\n"
    "      --shard I/K runs only the I-th of K parts, into DIR/<study>/shard-I-of-K/\n"
    "      --resume takes the runs an interrupted or killed sweep journaled (same arguments)\n"
    "      and runs only the rest\n"
    "      mpirun -np R mrcov sweep ... (mrcov built with -DMRCOV_WITH_MPI=ON) spreads the runs\n"
    "      over R processes, with the same outputs\n"
    "  merge STUDY.json [--seeds N] [--out DIR] [PATH=VALUE ...]\n"
    "      merge the K finished shards of a sweep (same study arguments and --out, same\n"
    "      build) into what the unsharded sweep writes, byte for byte\n"
    "  validate STUDY.json [--seeds N] [--threads T] [--memory-limit B] [PATH=VALUE ...]\n"
    "      check a study file and print its job count without running anything\n"
    "  check STUDY.json --reference SUMMARY.json [--seeds N] [--alpha A] [PATH=VALUE ...]\n"
    "      rerun a study on fresh seeds and test every mean against reference statistics;\n"
    "      exit 1 when a metric moved\n"
    "  --memory-limit BYTES|unlimited (run, sweep, validate, check): refuse scenarios whose\n"
    "      estimated memory exceeds it (default 4G; suffixes K, M, G, T)\n"
    "  report [--reference DIR] [--out FILE]\n"
    "      write results/REPORT.md: the report's tables and findings against the reference\n"
    "      statistics in DIR (results/reference)\n"
    "  plot TRACE.csv [--scenario S.json] [--algorithm A] [--out DIR]\n"
    "      figures (SVG) and a replay page (run.html) of a run traced by run --trace\n"
    "  plot DIR/<study>/\n"
    "      a sweep's study page (index.html, figures/) again, from its summary.json and\n"
    "      replays/; refused, like a sweep, while another mrcov writes into DIR\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  // `mrcov <command> --help` prints the usage rather than refusing an unknown option.
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  try {
    if (command == "run") return mrcov::cli::RunCommand(args);
    if (command == "scenario") return mrcov::cli::ScenarioCommand(args);
    if (command == "sweep") return mrcov::cli::SweepCommand(args);
    if (command == "merge") return mrcov::cli::MergeCommand(args);
    if (command == "validate") return mrcov::cli::ValidateCommand(args);
    if (command == "check") return mrcov::cli::CheckCommand(args);
    if (command == "report") return mrcov::cli::ReportCommand(args);
    if (command == "plot") return mrcov::cli::PlotCommand(args);
    std::fprintf(stderr, "mrcov: unknown command \"%s\"\n\n%s", mrcov::io::Visible(command).c_str(),
                 kUsage);
    return 2;
  } catch (const mrcov::io::InputError& e) {
    std::fprintf(stderr, "mrcov: %s\n", e.what());
    return 2;
  } catch (const mrcov::engine::RunError& e) {
    // A scenario that validated but cannot be run: bad input too.
    std::fprintf(stderr, "mrcov: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrcov: error: %s\n", mrcov::io::Visible(e.what()).c_str());
    return 1;
  }
}
