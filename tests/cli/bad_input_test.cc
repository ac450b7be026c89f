// Bad input to `mrcov run FILE --json OUT --trace OUT2`, one test per kind: exit code 2, one
// line on standard error naming the file, the JSON path, what was expected and what was found,
// nothing on standard output, and no output file created or truncated.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

constexpr const char* kPrevious = "{\"left\": \"by an earlier run\"}\n";

class BadInput : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDirectory();
    summary_ = (dir_ / "summary.json").string();
    trace_ = (dir_ / "trace.csv").string();
    scenario_ = (dir_ / "scenario.json").string();
    // An existing summary must survive a refused run untouched; the trace must not appear.
    WriteText(summary_, kPrevious);
  }

  // Writes `text` as the scenario file and runs it, with `extra` arguments after the outputs.
  Process RunScenario(const std::string& text, const std::vector<std::string>& extra = {}) {
    WriteText(scenario_, text);
    return RunFile(scenario_, extra);
  }

  Process RunFile(const std::string& file, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", file, "--json", summary_, "--trace", trace_};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunMrcov(args, dir_);
  }

  // Refused before any work, nothing written.
  void ExpectRefused(const Process& p) {
    EXPECT_EQ(p.exit_code, 2);
    EXPECT_EQ(std::count(p.err.begin(), p.err.end(), '\n'), 1) << "not one line: " << p.err;
    EXPECT_TRUE(!p.err.empty() && p.err.back() == '\n') << p.err;
    EXPECT_EQ(p.out, "");
    EXPECT_EQ(ReadText(summary_), kPrevious);
    EXPECT_FALSE(fs::exists(trace_));
    std::vector<std::string> expected = {"summary.json"};
    if (fs::exists(scenario_)) expected.insert(expected.begin(), "scenario.json");
    EXPECT_EQ(Listing(dir_), expected) << "a file appeared beside the outputs";
  }

  // Refused with exactly "mrcov: <file>: <path>: expected <expected>, found <found>".
  void ExpectRefused(const Process& p, const std::string& path, const std::string& expected,
                     const std::string& found) {
    ExpectRefused(p);
    EXPECT_EQ(p.err, "mrcov: " + scenario_ + ": " + path + ": expected " + expected + ", found " +
                         found + "\n");
  }

  // Refused with a message that starts with "mrcov: <file>: <path>: expected " and says what
  // was found; for the kinds whose exact wording is the engine's to choose.
  void ExpectRefusedAt(const Process& p, const std::string& path) {
    ExpectRefused(p);
    const std::string prefix = "mrcov: " + scenario_ + ": " + path + ": expected ";
    EXPECT_EQ(p.err.rfind(prefix, 0), 0u) << p.err;
    EXPECT_NE(p.err.find(", found ", prefix.size()), std::string::npos) << p.err;
  }

  fs::path dir_;
  std::string summary_;
  std::string trace_;
  std::string scenario_;
};

// The reference robots' starts followed by one more.
std::string StartsPlus(const std::string& extra) {
  return R"({"robots": {"starts": [[0.2, 0.4], [0.4, 0.5], [0.8, 0.3], [0.2, 0.6], [0.7, 0.65], )" +
         extra + "]}}";
}

TEST_F(BadInput, ValidFileRunsAndWritesBothOutputs) {
  // The fixture itself: with good input the same command succeeds and replaces the summary.
  const Process p = RunScenario(R"({"iterations": 20})");
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(ReadText(summary_), kPrevious);
  EXPECT_TRUE(fs::exists(trace_));
}

TEST_F(BadInput, UnknownTopLevelKey) {
  ExpectRefused(RunScenario(R"({"iteration": 10})"), "iteration", "a known key", "an unknown key");
}

TEST_F(BadInput, UnknownNestedKey) {
  ExpectRefused(RunScenario(R"({"robots": {"radiuss": 1}})"), "robots.radiuss", "a known key",
                "an unknown key");
}

TEST_F(BadInput, UnknownKeyInAnArrayElement) {
  ExpectRefused(RunScenario(R"({"obstacles": [{"radius": 0.5, "sped": 1}]})"), "obstacles[0].sped",
                "a known key", "an unknown key");
}

TEST_F(BadInput, StringWhereANumberIsExpected) {
  ExpectRefused(RunScenario(R"({"robots": {"radius": "1"}})"), "robots.radius", "a finite number",
                "the string \"1\"");
}

TEST_F(BadInput, ObjectWhereAnArrayIsExpected) {
  ExpectRefused(RunScenario(R"({"robots": {"starts": {"x": 1}}})"), "robots.starts",
                "an array of points [[x, y], ...]", "an object");
}

TEST_F(BadInput, ObjectWhereAnArrayOfObjectsIsExpected) {
  ExpectRefused(RunScenario(R"({"obstacles": {"radius": 0.5}})"), "obstacles",
                "an array of objects", "an object");
}

TEST_F(BadInput, TopLevelNotAnObject) {
  ExpectRefused(RunScenario("[1, 2]"), "(top level)", "an object", "an array of 2 elements");
}

TEST_F(BadInput, RobotRadiusZero) {
  ExpectRefused(RunScenario(R"({"robots": {"radius": 0}})"), "robots.radius", "a number > 0", "0");
}

TEST_F(BadInput, RobotRadiusNegative) {
  ExpectRefused(RunScenario(R"({"robots": {"radius": -1}})"), "robots.radius", "a number > 0",
                "-1");
}

TEST_F(BadInput, RobotSpeedMaxZero) {
  ExpectRefused(RunScenario(R"({"robots": {"speed_max": 0}})"), "robots.speed_max", "a number > 0",
                "0");
}

TEST_F(BadInput, RobotSpeedMaxNegative) {
  ExpectRefused(RunScenario(R"({"robots": {"speed_max": -1.5}})"), "robots.speed_max",
                "a number > 0", "-1.5");
}

TEST_F(BadInput, ObstacleRadiusZero) {
  ExpectRefused(RunScenario(R"({"obstacles": [{"radius": 0}]})"), "obstacles[0].radius",
                "a number > 0", "0");
}

TEST_F(BadInput, NonConvexBound) {
  ExpectRefused(RunScenario(R"({"bound": [[0, 0], [10, 0], [5, 2], [10, 10], [0, 10]]})"), "bound",
                "the vertices of a convex polygon with non-zero area, in order",
                "a non-convex or degenerate polygon");
}

TEST_F(BadInput, DegenerateBoundCollinear) {
  ExpectRefused(RunScenario(R"({"bound": [[0, 0], [5, 5], [10, 10]]})"), "bound",
                "the vertices of a convex polygon with non-zero area, in order",
                "a non-convex or degenerate polygon");
}

TEST_F(BadInput, DegenerateBoundTwoPoints) {
  ExpectRefused(RunScenario(R"({"bound": [[0, 0], [10, 10]]})"), "bound", "at least 3 vertices",
                "2 vertices");
}

TEST_F(BadInput, RobotStartOutsideTheBound) {
  ExpectRefused(RunScenario(StartsPlus("[11, 5]")), "robots.starts[5]", "a point inside the bound",
                "[11, 5]");
}

TEST_F(BadInput, ObstacleStartOutsideTheBound) {
  ExpectRefused(RunScenario(R"({"obstacles": [{"start": [-1, 4]}]})"), "obstacles[0].start",
                "a point inside the bound", "[-1, 4]");
}

TEST_F(BadInput, SigmaZero) {
  ExpectRefused(RunScenario(R"({"density": [{"sigma": [0, 2]}]})"), "density[0].sigma[0]",
                "a number > 0", "0");
}

TEST_F(BadInput, SigmaNegative) {
  ExpectRefused(RunScenario(R"({"density": [{}, {"sigma": [2, -1]}]})"), "density[1].sigma[1]",
                "a number > 0", "-1");
}

TEST_F(BadInput, RhoOne) {
  ExpectRefused(RunScenario(R"({"density": [{"rho": 1}]})"), "density[0].rho",
                "a correlation with |rho| < 1", "1");
}

TEST_F(BadInput, RhoBelowMinusOne) {
  ExpectRefused(RunScenario(R"({"density": [{"rho": -1.5}]})"), "density[0].rho",
                "a correlation with |rho| < 1", "-1.5");
}

TEST_F(BadInput, NoRobots) {
  ExpectRefused(RunScenario(R"({"robots": {"starts": []}})"), "robots.starts", "at least one robot",
                "none");
}

TEST_F(BadInput, ZeroIterations) {
  ExpectRefused(RunScenario(R"({"iterations": 0})"), "iterations", "an integer >= 1", "0");
}

TEST_F(BadInput, ZeroGridCells) {
  ExpectRefused(RunScenario(R"({"samples": {"grid_cells": [0, 100]}})"), "samples.grid_cells[0]",
                "an integer >= 1", "0");
}

TEST_F(BadInput, ZeroUniformSamples) {
  ExpectRefused(RunScenario(R"({"samples": {"kind": "uniform", "uniform_count": 0}})"),
                "samples.uniform_count", "an integer >= 1", "0");
}

// Zero samples by another road: a valid grid none of whose cell centres is in the (valid,
// thin) bound. The triangle between y = 0.98 x and y = x / 0.98 misses all 2 x 3 centres.
TEST_F(BadInput, GridWithNoCellCentreInTheBound) {
  ExpectRefusedAt(RunScenario(R"({"bound": [[0, 0], [10, 9.8], [9.8, 10]],
                                  "samples": {"grid_cells": [2, 3]},
                                  "robots": {"starts": [[5, 5]]}, "obstacles": []})"),
                  "samples.grid_cells");
}

// JSON has no infinity; 1e999 overflows a double.
TEST_F(BadInput, NonFiniteNumber) {
  ExpectRefusedAt(RunScenario(R"({"robots": {"radius": 1e999}})"), "robots.radius");
}

// A syntax error has no JSON path; the message names the file, the position and what the
// parser expected there.
TEST_F(BadInput, InvalidJsonSyntax) {
  const Process p = RunScenario(R"({"dt": 1,})");
  ExpectRefused(p);
  EXPECT_EQ(p.err.rfind("mrcov: " + scenario_ + ": ", 0), 0u) << p.err;
  EXPECT_NE(p.err.find("byte 10"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("expected"), std::string::npos) << p.err;
}

TEST_F(BadInput, MissingFile) {
  const std::string missing = (dir_ / "absent.json").string();
  const Process p = RunFile(missing);
  ExpectRefused(p);
  EXPECT_EQ(p.err, "mrcov: " + missing + ": cannot be read (no such file, or no permission)\n");
}

TEST_F(BadInput, UnknownCommandLineOption) {
  const Process p = RunScenario("{}", {"--frobnicate"});
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: command line: --frobnicate: expected one of the command's options (see "
            "--help), found an unknown option\n");
}

TEST_F(BadInput, SeedNotANumber) {
  const Process p = RunScenario("{}", {"--seed", "abc"});
  ExpectRefused(p);
  EXPECT_EQ(p.err, "mrcov: command line: --seed: expected a non-negative integer, found \"abc\"\n");
}

TEST_F(BadInput, SeedNegative) {
  const Process p = RunScenario("{}", {"--seed", "-1"});
  ExpectRefused(p);
  EXPECT_EQ(p.err, "mrcov: command line: --seed: expected a non-negative integer, found \"-1\"\n");
}

TEST_F(BadInput, SeedFractional) {
  const Process p = RunScenario("{}", {"--seed=1.5"});
  ExpectRefused(p);
  EXPECT_EQ(p.err, "mrcov: command line: --seed: expected a non-negative integer, found \"1.5\"\n");
}

TEST_F(BadInput, SeedBeyond64Bits) {
  const Process p = RunScenario("{}", {"--seed", "18446744073709551616"});
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: command line: --seed: expected a non-negative integer, found "
            "\"18446744073709551616\"\n");
}

TEST_F(BadInput, SeedWithoutValue) {
  const Process p = RunScenario("{}", {"--seed"});
  ExpectRefused(p);
  EXPECT_EQ(p.err, "mrcov: command line: --seed: expected a value, found nothing\n");
}

TEST_F(BadInput, UnknownAlgorithm) {
  const Process p = RunScenario("{}", {"--algorithm", "lloyd"});
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: command line: --algorithm: expected \"existing\" or \"modified\", found "
            "\"lloyd\"\n");
}

TEST_F(BadInput, IntegerBeyond64Bits) {
  ExpectRefused(RunScenario(R"({"iterations": 18446744073709551615})"), "iterations",
                "an integer from -2147483648 to 2147483647", "18446744073709551615");
}

TEST_F(BadInput, RepeatedKey) {
  ExpectRefused(RunScenario(R"({"dt": 1, "dt": 2})"), "dt", "each key at most once in an object",
                "the key \"dt\" a second time");
}

TEST_F(BadInput, NestedTooDeep) {
  std::string path = "robots.starts";
  for (int d = 0; d < 62; ++d) path += "[0]";
  ExpectRefused(RunScenario(R"({"robots": {"starts": )" + std::string(100000, '[') +
                            std::string(100000, ']') + "}}"),
                path, "JSON nested at most 64 objects and arrays deep", "an array nested deeper");
}

TEST_F(BadInput, DirectoryForTheScenario) {
  const Process p = RunFile(dir_.string());
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: " + dir_.string() + ": (top level): expected a file, found a directory\n");
}

// Read in pieces up to the limit, so a file that never ends is refused rather than read until
// memory runs out.
TEST_F(BadInput, EndlessFile) {
  const Process p = RunFile("/dev/zero");
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: /dev/zero: (top level): expected a file of at most 64 MiB (the most mrcov "
            "reads), found more\n");
}

// A string from the command line is echoed as typed, but what a terminal would not show as
// itself is escaped.
TEST_F(BadInput, BytesThatAreNotUtf8AreEscaped) {
  const Process p = RunMrcov({"validate", "nowhere\xFF\r.json"}, dir_);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.err,
            "mrcov: nowhere\\xFF\\r.json: cannot be read (no such file, or no permission)\n");
  WriteText(dir_ / "study.json", R"({"name": "x"})");
  const Process value =
      RunMrcov({"validate", (dir_ / "study.json").string(), "samples.kind=\xC3\x28\x0A"}, dir_);
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_EQ(value.err,
            "mrcov: command line: samples.kind: expected one of \"grid\", \"uniform\", found the "
            "string \"\\xC3(\\n\"\n");
}

// The study of the issue's report: 150 000 deep in `overrides`, once a SIGSEGV.
TEST_F(BadInput, StudyNestedTooDeepIsRefusedNotCrashed) {
  const int d = 150000;
  WriteText(dir_ / "d.json", R"({"name":"x","overrides":{"iterations":)" + std::string(d, '[') +
                                 std::string(d, ']') + "}}");
  const std::string file = (dir_ / "d.json").string();
  const Process p = RunMrcov({"validate", file}, dir_);
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_EQ(p.out, "");
  EXPECT_EQ(p.err.rfind("mrcov: " + file + ": overrides.iterations[0][0]", 0), 0u) << p.err;
  EXPECT_NE(p.err.find(": expected JSON nested at most 64 objects and arrays deep, found an array "
                       "nested deeper\n"),
            std::string::npos)
      << p.err;
}

TEST_F(BadInput, SuiteWithTwoStudiesOfOneName) {
  WriteText(dir_ / "a.json", R"({"name": "same"})");
  WriteText(dir_ / "b.json", R"({"name": "same", "overrides": {"iterations": 20}})");
  WriteText(dir_ / "suite.json", R"({"name": "s", "studies": ["a.json", "b.json"]})");
  const Process p = RunMrcov(
      {"sweep", (dir_ / "suite.json").string(), "--seeds", "1", "--out", (dir_ / "out").string()},
      dir_);
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_EQ(p.err, "mrcov: " + (dir_ / "suite.json").string() +
                       ": studies[1]: expected studies of different names (each writes the "
                       "folder of its name), found \"" +
                       (dir_ / "b.json").string() + "\", named \"same\" as \"" +
                       (dir_ / "a.json").string() + "\" is\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(BadInput, CommandLineFieldSetTwice) {
  WriteText(dir_ / "study.json", R"({"name": "x"})");
  const Process p = RunMrcov(
      {"validate", (dir_ / "study.json").string(), "iterations=10", "iterations=20"}, dir_);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.err,
            "mrcov: command line: iterations: expected a field that no other PATH=VALUE sets, "
            "found a second assignment to it\n");
}

// A density whose mass overflows gave NaN positions and "coverage complete from iteration 1".
TEST_F(BadInput, DensityWeightThatOverflows) {
  const Process p = RunScenario(R"({"density": [{"weight": 1e308}]})");
  ExpectRefusedAt(p, "density[0].weight");
}

// A subnormal dt gave NaN positions the same way.
TEST_F(BadInput, SubnormalDt) {
  const Process p = RunScenario(R"({"dt": 1e-310})");
  ExpectRefused(p, "dt", "a number in [1e-9, 1e9]", "1e-310");
}

// A density that underflows to 0 gave H = 0 and "complete at iteration 0", robots never moving.
TEST_F(BadInput, DensityThatUnderflows) {
  const Process p = RunScenario(R"({"density": [{"sigma": [1e300, 1e300]}]})");
  ExpectRefusedAt(p, "density");
}

// Uniform samples are drawn by the run: a density with no mass on them ends it, exit 2 naming
// the file and the cause.
TEST_F(BadInput, UniformSamplesWithoutMass) {
  const Process p = RunScenario(
      R"({"samples": {"kind": "uniform", "uniform_count": 1000}, "density": [{"mean": [1e4, 1e4]}]})");
  ExpectRefused(p);
  EXPECT_EQ(p.err.rfind("mrcov: " + scenario_ +
                            ": density: expected a density with mass in the "
                            "bound",
                        0),
            0u)
      << p.err;
}

// A 2e4 x 2e4 grid allocated 9.4 GB over 40 s before std::bad_alloc (exit 1, no path): now
// refused from its fields at once.
TEST_F(BadInput, GridThatDoesNotFitInMemory) {
  const auto start = std::chrono::steady_clock::now();
  const Process p = RunScenario(R"({"samples": {"grid_cells": [20000, 20000]}})");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
  ExpectRefusedAt(p, "samples.grid_cells");
  EXPECT_NE(p.err.find("memory limit of 4.0 GiB (--memory-limit BYTES|unlimited)"),
            std::string::npos)
      << p.err;
}

TEST_F(BadInput, CandidateSetThatDoesNotFitInMemory) {
  const Process p = RunScenario(R"({"avoidance": {"speeds": 100000, "headings": 100000}})");
  ExpectRefusedAt(p, "avoidance.speeds");
}

// 2^31 - 1 iterations: hours of work per run (and a trace of hundreds of GB).
// Static obstacles and a least-squares window count in the cap on a run's work: 30 000 small
// discs over 2e6 iterations, or a window of 2e6 observations per robot and obstacle, would
// take days.
TEST_F(BadInput, StaticObstaclesAndWindowsThatTakeForever) {
  std::string discs;
  for (int d = 0; d < 30000; ++d) {
    discs += std::string(d ? "," : "") + R"({"shape": "disc", "centre": [5, 5], "radius": 0.01})";
  }
  const Process statics =
      RunScenario(R"({"iterations": 900000, "static_obstacles": [)" + discs + "]}");
  ExpectRefusedAt(statics, "static_obstacles");
  EXPECT_NE(statics.err.find("operations"), std::string::npos) << statics.err;
  const Process window = RunScenario(
      R"({"iterations": 900000, "samples": {"grid_cells": [1, 1]}, "avoidance": {"method": "none"},
          "sensing": {"velocity_estimator": "least_squares", "window": 2000000,
                      "obstacle_observation": "per_robot"}})");
  ExpectRefusedAt(window, "sensing.window");
}

// An output is written beside its target and renamed over it: over a pipe or a device that
// would replace the special file, and over the scenario it would replace the input.
TEST_F(BadInput, OutputsThatAreSpecialFilesOrTheInput) {
  WriteText(scenario_, R"({"iterations": 5})");
  const fs::path pipe = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0644), 0);
  const Process fifo = RunMrcov({"run", scenario_, "--json", pipe.string()}, dir_);
  EXPECT_EQ(fifo.exit_code, 2) << fifo.err;
  EXPECT_EQ(fifo.err,
            "mrcov: command line: --json: expected a regular file or a new one, found \"" +
                pipe.string() + "\", which is a pipe\n");
  EXPECT_TRUE(fs::is_fifo(pipe));
  const Process device = RunMrcov({"run", scenario_, "--trace", "/dev/null"}, dir_);
  EXPECT_EQ(device.exit_code, 2) << device.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const Process same = RunMrcov({"run", scenario_, "--json", scenario_}, dir_);
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_EQ(same.err,
            "mrcov: command line: --json: expected a file other than the scenario read "
            "(\"" +
                scenario_ + "\"), found the same file \"" + scenario_ + "\"\n");
  EXPECT_EQ(ReadText(scenario_), R"({"iterations": 5})");
}

// A sweep replaces <out>/<study>: a study or scenario file inside it would go with the old
// results. And --out must be a folder or a new one.
TEST_F(BadInput, SweepWhoseResultsWouldReplaceItsInputsOrIntoAFile) {
  const fs::path inside = dir_ / "out" / "tiny";
  fs::create_directories(inside);
  const std::string scenario = R"({"iterations": 5, "samples": {"grid_cells": [10, 10]}})";
  WriteText(inside / "base.json", scenario);
  WriteText(inside / "study.json", R"({"name": "tiny", "scenario": "base.json",
    "algorithms": ["modified"], "seeds": {"count": 2}})");
  const Process p = RunMrcov({"sweep", (inside / "study.json").string(), "--out",
                              (dir_ / "out").string(), "--threads", "1"},
                             dir_);
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_NE(p.err.find("mrcov: command line: --out: expected a folder whose study folders hold "
                       "none of the files read, found \""),
            std::string::npos)
      << p.err;
  EXPECT_EQ(ReadText(inside / "base.json"), scenario);
  EXPECT_EQ(Listing(inside), (std::vector<std::string>{"base.json", "study.json"}));
  WriteText(dir_ / "afile", "");
  for (const fs::path& out : {dir_ / "afile", dir_ / "afile" / "sub"}) {
    const Process q =
        RunMrcov({"validate", (inside / "study.json").string(), "--out", out.string()}, dir_);
    EXPECT_EQ(q.exit_code, 2) << q.err;
    EXPECT_NE(q.err.find("mrcov: command line: --out: expected a folder or a new one, found \"" +
                         out.string() + "\""),
              std::string::npos)
        << q.err;
  }
}

// A grid is sized before it is expanded (three axes of 1000 values: 1e9 points), and a study's
// seeds.count has --seeds' range.
TEST_F(BadInput, StudyGridOrSeedCountBeyondReason) {
  std::string values;
  for (int v = 0; v < 1000; ++v) values += std::string(v ? "," : "") + std::to_string(1 + v);
  const fs::path grid = dir_ / "grid.json";
  WriteText(grid, R"({"name": "g", "grid": [{"iterations": [)" + values +
                      R"(]}, {"robots.gain": [)" + values + R"(]}, {"avoidance.speeds": [)" +
                      values + "]}]}");
  const auto start = std::chrono::steady_clock::now();
  const Process g = RunMrcov({"validate", grid.string()}, dir_);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30);
  EXPECT_EQ(g.exit_code, 2) << g.err;
  EXPECT_EQ(g.err, "mrcov: " + grid.string() +
                       ": grid: expected a grid of at most 100000 points (the product of its "
                       "axes' lengths; split a larger one into studies), found 1e+09 points\n");
  const fs::path seeds = dir_ / "seeds.json";
  WriteText(seeds, R"({"name": "s", "seeds": {"count": 2147483647}})");
  const Process s = RunMrcov({"validate", seeds.string()}, dir_);
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_EQ(s.err, "mrcov: " + seeds.string() +
                       ": seeds.count: expected an integer in [1, 1e8], found 2147483647\n");
}

TEST_F(BadInput, IterationsThatTakeForever) {
  const Process p = RunScenario(R"({"iterations": 2147483647})");
  ExpectRefusedAt(p, "iterations");
  EXPECT_NE(p.err.find("operations"), std::string::npos) << p.err;
}

// The limit is the caller's: the reference scenario under 1 KiB is refused, and
// --memory-limit unlimited lifts the limit.
TEST_F(BadInput, MemoryLimitFromTheCommandLine) {
  const Process p = RunScenario("{}", {"--memory-limit", "1K"});
  ExpectRefusedAt(p, "samples.grid_cells");
  EXPECT_NE(p.err.find("memory limit of 1.0 KiB"), std::string::npos) << p.err;
  fs::remove(summary_);
  const Process ok = RunScenario(R"({"iterations": 5})", {"--memory-limit", "unlimited"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(BadInput, MemoryLimitNotABytecount) {
  const Process p = RunScenario("{}", {"--memory-limit", "lots"});
  ExpectRefused(p);
  EXPECT_EQ(p.err,
            "mrcov: command line: --memory-limit: expected a byte count >= 1 (suffix K, M, G or "
            "T allowed) or \"unlimited\", found \"lots\"\n");
}

// `validate` reads a study from its fields: it allocated the 2e4 x 2e4 grid, and accepted a
// candidate set that `sweep` could not run.
TEST_F(BadInput, ValidateRefusesMemoryBombsAtOnce) {
  const fs::path study = dir_ / "study.json";
  WriteText(study, R"({"name": "bomb", "seeds": {"count": 2}})");
  const auto start = std::chrono::steady_clock::now();
  const Process grid = RunMrcov(
      {"validate", study.string(), "samples.grid_cells=[20000,20000]", "--threads", "1"}, dir_);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
  EXPECT_EQ(grid.exit_code, 2) << grid.err;
  EXPECT_EQ(grid.err.rfind("mrcov: " + study.string() +
                               ": grid point 0, scenario field samples.grid_cells: expected a "
                               "scenario whose runs fit in the memory limit",
                           0),
            0u)
      << grid.err;
  const Process candidates = RunMrcov(
      {"validate", study.string(), "avoidance.speeds=100000", "avoidance.headings=100000"}, dir_);
  EXPECT_EQ(candidates.exit_code, 2) << candidates.err;
  EXPECT_NE(candidates.err.find("scenario field avoidance.speeds: expected"), std::string::npos)
      << candidates.err;
  const Process fits = RunMrcov({"validate", study.string(), "samples.grid_cells=[20000,20000]",
                                 "--memory-limit", "unlimited"},
                                dir_);
  EXPECT_EQ(fits.exit_code, 0) << fits.err;
}

}  // namespace
}  // namespace mrcov::test
