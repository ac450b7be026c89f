// `mrcov sweep` and `mrcov validate` as a user runs them: outputs identical across thread
// counts and repeats, a row of runs.csv reproduced by `mrcov run`, SIGINT leaving the previous
// results and a valid partial runs.csv beside them without a summary, and validation that runs
// nothing.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "engine/io/files.h"
#include "engine/io/runs_csv.h"

namespace mrcov {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path TestDir() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MRCOV_TEST_TMP) / "sweep_cli" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string Quote(const std::string& text) { return "'" + text + "'"; }

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs `mrcov <args>` through the shell in `cwd`, capturing both streams.
Outcome Mrcov(const std::string& args, const fs::path& cwd) {
  const fs::path out = cwd / "stdout.txt";
  const fs::path err = cwd / "stderr.txt";
  const std::string command = "cd " + Quote(cwd.string()) + " && " + Quote(MRCOV_BINARY) + " " +
                              args + " >" + Quote(out.string()) + " 2>" + Quote(err.string());
  const int status = std::system(command.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = ReadText(out);
  o.err = ReadText(err);
  fs::remove(out);
  fs::remove(err);
  return o;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  bool ends_with_newline = false;

  size_t Column(const std::string& name) const {
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv ReadCsv(const fs::path& path) {
  const std::string text = ReadText(path);
  Csv csv;
  csv.ends_with_newline = !text.empty() && text.back() == '\n';
  std::istringstream lines(text);
  std::string line;
  if (std::getline(lines, line)) csv.header = io::SplitCsvLine(line);
  while (std::getline(lines, line)) csv.rows.push_back(io::SplitCsvLine(line));
  return csv;
}

// The small determinism study: the reference scenario shortened to 60 iterations, two obstacle
// starts (a quoted CSV column), both algorithms, 8 seeds: 32 runs.
constexpr const char* kSmallStudy = R"({
  "name": "det",
  "description": "determinism check",
  "algorithms": ["existing", "modified"],
  "seeds": {"count": 8, "base": 3},
  "overrides": {"iterations": 60},
  "grid": {"obstacles[0].start": [[1, 4], [2, 3]]}
})";

json SummaryWithoutRunInfo(const fs::path& folder) {
  json j = json::parse(ReadText(folder / "summary.json"));
  EXPECT_TRUE(j.contains("run_info"));
  j.erase("run_info");
  return j;
}

TEST(SweepCliTest, OutputsAreIdenticalAcrossThreadsAndRepeats) {
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  const Outcome one = Mrcov("sweep det.json --threads 1 --out a", dir);
  ASSERT_EQ(one.code, 0) << one.err;
  const Outcome two = Mrcov("sweep det.json --threads 2 --out b", dir);
  ASSERT_EQ(two.code, 0) << two.err;
  const Outcome again = Mrcov("sweep det.json --threads 2 --out c", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(one.err.find("det: 32/32 runs (100%)"), std::string::npos) << one.err;

  const fs::path a = dir / "a" / "det";
  const std::string runs = ReadText(a / "runs.csv");
  ASSERT_FALSE(runs.empty());
  for (const fs::path& other : {dir / "b" / "det", dir / "c" / "det"}) {
    SCOPED_TRACE(other.string());
    EXPECT_EQ(ReadText(other / "runs.csv"), runs);
    EXPECT_EQ(ReadText(other / "summary.csv"), ReadText(a / "summary.csv"));
    EXPECT_EQ(ReadText(other / "summary.md"), ReadText(a / "summary.md"));
    EXPECT_EQ(SummaryWithoutRunInfo(other).dump(), SummaryWithoutRunInfo(a).dump());
    EXPECT_FALSE(fs::exists(other / "runs.csv.partial"));
    EXPECT_TRUE(fs::exists(other / "timing.csv"));
  }
  EXPECT_EQ(json::parse(ReadText(a / "summary.json"))["run_info"]["threads"], 1);
  EXPECT_EQ(json::parse(ReadText(dir / "b" / "det" / "summary.json"))["run_info"]["threads"], 2);

  // 32 rows sorted by (point, algorithm, seed), every row as wide as the header.
  const Csv csv = ReadCsv(a / "runs.csv");
  ASSERT_EQ(csv.rows.size(), 32u);
  EXPECT_TRUE(csv.ends_with_newline);
  const size_t point = csv.Column("point"), start = csv.Column("obstacles[0].start"),
               algorithm = csv.Column("algorithm"), seed = csv.Column("seed");
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const std::vector<std::string>& row = csv.rows[r];
    ASSERT_EQ(row.size(), csv.header.size()) << "row " << r;
    EXPECT_EQ(row[point], std::to_string(r / 16));
    EXPECT_EQ(row[start], r < 16 ? "[1,4]" : "[2,3]");
    EXPECT_EQ(row[algorithm], (r / 8) % 2 == 0 ? "existing" : "modified");
    EXPECT_EQ(row[seed], std::to_string(r % 8));
  }
}

TEST(SweepCliTest, SummaryAgreesWithRunsCsv) {
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  ASSERT_EQ(Mrcov("sweep det.json --threads 2 --out out", dir).code, 0);
  const fs::path folder = dir / "out" / "det";
  const Csv csv = ReadCsv(folder / "runs.csv");
  const json summary = json::parse(ReadText(folder / "summary.json"));
  EXPECT_EQ(summary["complete"], true);
  EXPECT_EQ(summary["seeds"]["count"], 8);
  EXPECT_EQ(summary["study"]["name"], "det");
  EXPECT_EQ(summary["study"]["sha256"].get<std::string>().size(), 64u);
  ASSERT_EQ(summary["points"].size(), 2u);
  ASSERT_EQ(summary["results"].size(), 4u);
  for (const json& cell : summary["results"]) {
    const size_t p = cell["point"];
    const std::string algorithm = cell["algorithm"];
    EXPECT_EQ(cell["runs"], 8);
    for (const json& m : cell["metrics"]) {
      if (!m["robot"].is_null()) continue;
      const std::string name = m["name"];
      if (name != "total_collisions" && name != "final_position_error") continue;
      SCOPED_TRACE(name + " point " + std::to_string(p) + " " + algorithm);
      std::vector<double> values;
      for (const auto& row : csv.rows) {
        if (row[csv.Column("point")] == std::to_string(p) &&
            row[csv.Column("algorithm")] == algorithm) {
          values.push_back(std::strtod(row[csv.Column(name)].c_str(), nullptr));
        }
      }
      ASSERT_EQ(values.size(), 8u);
      double sum = 0.0, low = values[0], high = values[0];
      int nonzero = 0;
      for (double v : values) {
        sum += v;
        low = std::min(low, v);
        high = std::max(high, v);
        nonzero += v != 0.0;
      }
      const double mean = sum / 8.0;
      EXPECT_EQ(m["n"], 8);
      EXPECT_NEAR(m["mean"].get<double>(), mean, 1e-12 * std::max(1.0, std::abs(mean)));
      EXPECT_EQ(m["min"].get<double>(), low);
      EXPECT_EQ(m["max"].get<double>(), high);
      if (name == "total_collisions") {
        EXPECT_EQ(m["any_fraction"].get<double>(), nonzero / 8.0);
      }
    }
  }
}

TEST(SweepCliTest, JobRunAloneEqualsTheRowInTheBatch) {
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  ASSERT_EQ(Mrcov("sweep det.json --threads 2 --out out", dir).code, 0);
  const fs::path folder = dir / "out" / "det";
  const Csv csv = ReadCsv(folder / "runs.csv");
  const json summary = json::parse(ReadText(folder / "summary.json"));
  ASSERT_EQ(csv.rows.size(), 32u);
  for (size_t p = 0; p < summary["points"].size(); ++p) {
    WriteText(dir / ("point" + std::to_string(p) + ".json"),
              summary["points"][p]["scenario"].dump(2));
  }

  // One row of each (point, algorithm) cell.
  for (size_t r : {size_t{2}, size_t{13}, size_t{16}, size_t{31}}) {
    SCOPED_TRACE("row " + std::to_string(r));
    const std::vector<std::string>& row = csv.rows[r];
    auto field = [&](const std::string& name) { return row[csv.Column(name)]; };
    const Outcome run = Mrcov("run point" + field("point") + ".json --seed " + field("run_seed") +
                                  " --algorithm " + field("algorithm") + " --json alone.json",
                              dir);
    ASSERT_EQ(run.code, 0) << run.err;
    const json alone = json::parse(ReadText(dir / "alone.json"));
    EXPECT_EQ(alone["algorithm"], field("algorithm"));
    EXPECT_EQ(std::to_string(alone["seed"].get<uint64_t>()), field("run_seed"));

    // Integers as text; doubles as the same value and the same shortest round-trip text.
    auto expect_int = [&](const json& value, const std::string& column) {
      EXPECT_EQ(std::to_string(value.get<int>()), field(column)) << column;
    };
    auto expect_double = [&](const json& value, const std::string& column) {
      const std::string text = field(column);
      if (value.is_null()) {
        EXPECT_EQ(text, "inf") << column;
        return;
      }
      EXPECT_EQ(value.get<double>(), std::strtod(text.c_str(), nullptr)) << column;
      EXPECT_EQ(io::FormatDouble(value.get<double>()), text) << column;
    };
    const size_t robots = alone["collisions"].size();
    ASSERT_EQ(robots, 5u);
    for (size_t i = 0; i < robots; ++i) {
      const std::string n = std::to_string(i + 1);
      expect_int(alone["collisions"][i], "collisions_" + n);
      expect_int(alone["events"][i], "events_" + n);
      expect_int(alone["robot_contacts"][i], "robot_contacts_" + n);
      expect_double(alone["min_separation"][i], "min_separation_" + n);
      expect_double(alone["path_length"][i], "path_length_" + n);
    }
    expect_int(alone["total_collisions"], "total_collisions");
    expect_int(alone["total_events"], "total_events");
    expect_int(alone["robots_in_collision"], "robots_in_collision");
    expect_double(alone["final_position_error"], "final_position_error");
    expect_double(alone["final_objective"], "final_objective");
    EXPECT_EQ(alone["coverage_complete"].get<bool>() ? "1" : "0", field("coverage_complete"));
    expect_int(alone["completion_iteration"], "completion_iteration");
    expect_int(alone["obstacle_exit_iteration"], "obstacle_exit_iteration");
  }
}

// Starts `mrcov <args...>` in `cwd` without a shell, streams to files; returns its pid.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> argv_text = {MRCOV_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (cwd / "stdout.txt").string();
  const std::string err = (cwd / "stderr.txt").string();
  const pid_t pid = fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd < 0 || err_fd < 0) _exit(127);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to `seconds` for `pid`; kills it and returns -1 on timeout.
int WaitFor(pid_t pid, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(SweepCliTest, InterruptKeepsSortedFinishedRunsAndNoSummary) {
  // 2 algorithms (not in name order) x 100 000 seeds of the reference scenario shortened to 100
  // iterations, minutes of work on two cores, interrupted by the sweep's test hook
  // (MRCOV_SIGNAL_AFTER_RUNS, engine/cli/interrupt.h) when its 300th run finishes: an exact
  // point, no timing.
  const fs::path dir = TestDir();
  WriteText(dir / "intr.json", R"({"name": "intr", "algorithms": ["modified", "existing"],
    "seeds": {"count": 100000}, "overrides": {"iterations": 100}})");
  constexpr size_t kTotal = 200000;
  constexpr size_t kSignalAfter = 300;
  const fs::path folder = dir / "out" / "intr";

  // A complete sweep first leaves results that the interrupted one must leave as they are.
  const Outcome complete = Mrcov("sweep intr.json --seeds 2 --threads 2 --out out", dir);
  ASSERT_EQ(complete.code, 0) << complete.err;
  ASSERT_TRUE(fs::exists(folder / "summary.json"));
  const std::string complete_runs = ReadText(folder / "runs.csv");

  ASSERT_EQ(setenv("MRCOV_SIGNAL_AFTER_RUNS", (std::to_string(kSignalAfter) + ":INT").c_str(), 1),
            0);
  const pid_t pid = Spawn({"sweep", "intr.json", "--threads", "2", "--out", "out"}, dir);
  unsetenv("MRCOV_SIGNAL_AFTER_RUNS");
  ASSERT_GT(pid, 0);
  const fs::path partial = dir / "out" / ("intr.new-" + std::to_string(pid)) / "runs.csv.partial";
  EXPECT_EQ(WaitFor(pid, 120.0), 130);
  const std::string err = ReadText(dir / "stderr.txt");

  // The complete results are as they were; the finished runs are in intr.partial, without a
  // summary, and no new folder is left.
  EXPECT_TRUE(fs::exists(folder / "summary.json"));
  EXPECT_EQ(ReadText(folder / "runs.csv"), complete_runs);
  const fs::path kept = dir / "out" / "intr.partial";
  for (const char* name : {"summary.json", "summary.csv", "summary.md", "index.html"}) {
    EXPECT_FALSE(fs::exists(kept / name)) << name;
  }
  ASSERT_TRUE(fs::exists(kept / "runs.csv"));
  EXPECT_FALSE(fs::exists(kept / "runs.csv.partial"));
  EXPECT_TRUE(fs::exists(kept / "timing.csv"));
  EXPECT_FALSE(fs::exists(partial.parent_path()));

  const Csv csv = ReadCsv(kept / "runs.csv");
  EXPECT_TRUE(csv.ends_with_newline);
  ASSERT_FALSE(csv.header.empty());
  EXPECT_GE(csv.rows.size(), kSignalAfter);
  EXPECT_LE(csv.rows.size(), kSignalAfter + 2);  // and the runs in progress on the two threads
  const size_t point = csv.Column("point"), algorithm = csv.Column("algorithm"),
               seed = csv.Column("seed");
  const std::map<std::string, int> order = {{"modified", 0}, {"existing", 1}};
  std::tuple<int, int, int> previous{-1, -1, -1};
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const std::vector<std::string>& row = csv.rows[r];
    ASSERT_EQ(row.size(), csv.header.size()) << "row " << r;
    ASSERT_EQ(order.count(row[algorithm]), 1u) << row[algorithm];
    const std::tuple<int, int, int> key{std::stoi(row[point]), order.at(row[algorithm]),
                                        std::stoi(row[seed])};
    EXPECT_LT(previous, key) << "row " << r << " out of order or repeated";
    previous = key;
  }

  // Stderr says how many finished and which runs are missing, adding up to the total.
  const std::string finished =
      std::to_string(csv.rows.size()) + " of " + std::to_string(kTotal) + " runs finished";
  EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
  EXPECT_NE(err.find(finished), std::string::npos) << err;
  EXPECT_NE(err.find("no summary written"), std::string::npos) << err;
  const size_t missing_at = err.find("Missing:");
  ASSERT_NE(missing_at, std::string::npos) << err;
  std::istringstream lines(err.substr(missing_at));
  std::string line;
  std::getline(lines, line);
  size_t missing = 0;
  while (std::getline(lines, line)) {
    if (line.find(" runs from point ") == std::string::npos) continue;
    missing += std::stoul(line);
  }
  EXPECT_EQ(missing, kTotal - csv.rows.size()) << err;
}

TEST(SweepCliTest, ValidatePrintsJobCountsAndRunsNothing) {
  const fs::path dir = TestDir();
  const std::string report = Quote(MRCOV_SOURCE_DIR "/studies/report.json");
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = Mrcov("validate " + report, dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out,
            "existing_vs_modified: 1 points x 2 algorithms x 1000 seeds = 2000 runs\n"
            "aggressiveness: 3 points x 1 algorithms x 1000 seeds = 3000 runs\n"
            "start_position: 3 points x 1 algorithms x 1000 seeds = 3000 runs\n"
            "iterations: 3 points x 1 algorithms x 1000 seeds = 3000 runs\n"
            "safety_margin: 3 points x 1 algorithms x 1000 seeds = 3000 runs\n"
            "total: 14000 runs\n");
  EXPECT_LT(seconds, 10.0);
  // Nothing written: the folder holds nothing but what the test put there (nothing).
  EXPECT_TRUE(fs::is_empty(dir)) << fs::directory_iterator(dir)->path();

  const Outcome fewer = Mrcov("validate " + report + " --seeds 10", dir);
  ASSERT_EQ(fewer.code, 0) << fewer.err;
  EXPECT_NE(fewer.out.find("total: 140 runs\n"), std::string::npos) << fewer.out;

  WriteText(dir / "det.json", kSmallStudy);
  const Outcome axis = Mrcov("validate det.json iterations=50,60,70", dir);
  ASSERT_EQ(axis.code, 0) << axis.err;
  EXPECT_EQ(axis.out, "det: 6 points x 2 algorithms x 8 seeds = 96 runs\ntotal: 96 runs\n");
  EXPECT_FALSE(fs::exists(dir / "results"));
}

TEST(SweepCliTest, BadStudiesExitTwoNamingFileAndPathAndWriteNothing) {
  const fs::path dir = TestDir();
  WriteText(dir / "bad.json", R"({"name": "bad", "seeds": {"count": 2},
    "grid": {"avoidance.safety_margin": [1, -5]}})");
  for (const char* command : {"validate", "sweep"}) {
    SCOPED_TRACE(command);
    const Outcome o = Mrcov(std::string(command) + " bad.json --out out", dir);
    EXPECT_EQ(o.code, 2);
    EXPECT_NE(o.err.find("bad.json"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("grid[\"avoidance.safety_margin\"][1]"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_FALSE(fs::exists(dir / "results"));
  }

  // Command-line changes are checked before anything runs, too.
  WriteText(dir / "det.json", kSmallStudy);
  const Outcome path = Mrcov("sweep det.json --out out avoidance.nonexistent=3", dir);
  EXPECT_EQ(path.code, 2);
  EXPECT_NE(path.err.find("command line"), std::string::npos) << path.err;
  EXPECT_NE(path.err.find("avoidance.nonexistent"), std::string::npos) << path.err;
  const Outcome value = Mrcov("sweep det.json --out out avoidance.safety_margin=1,-5", dir);
  EXPECT_EQ(value.code, 2);
  EXPECT_NE(value.err.find("avoidance.safety_margin[1]"), std::string::npos) << value.err;
  const Outcome seeds = Mrcov("sweep det.json --out out --seeds 0", dir);
  EXPECT_EQ(seeds.code, 2);
  EXPECT_NE(seeds.err.find("--seeds"), std::string::npos) << seeds.err;
  const Outcome missing = Mrcov("validate nowhere.json", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nowhere.json"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A launcher that started several copies of a binary alone in its world (built without MPI, or
// with another MPI than the launcher's) would have each copy run the whole sweep into the same
// folder: refused as bad input, nothing written.
TEST(SweepCliTest, CopiesALauncherStartedAloneAreRefused) {
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    SCOPED_TRACE(variable);
    ::setenv(variable, "3", 1);
    const Outcome o = Mrcov("sweep det.json --out out", dir);
    ::unsetenv(variable);
    EXPECT_EQ(o.code, 2);
    EXPECT_NE(o.err.find("the launcher started 3 processes"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST(SweepCliTest, AnAxisInsideAFieldAnEarlierAxisReplacesIsNoCrash) {
  // The first group replaces the whole avoidance object (or obstacle list) with one lacking
  // the field the second group sets. Applying it on top or refusing it are both fine; a
  // crash is not. Run as a process: in process it would take the test program down.
  const fs::path dir = TestDir();
  WriteText(dir / "nested.json", R"({"name": "nested", "seeds": {"count": 1}, "grid": [
    {"avoidance": [{"safety_margin": 2}]}, {"avoidance.clearance": [0.1, 0.2]}]})");
  WriteText(dir / "list.json", R"({"name": "list", "seeds": {"count": 1}, "grid": [
    {"obstacles": [[{"radius": 1}]]}, {"obstacles[0].start": [[2, 2]]}]})");
  for (const char* file : {"nested.json", "list.json"}) {
    SCOPED_TRACE(file);
    const Outcome o = Mrcov(std::string("validate ") + file, dir);
    EXPECT_TRUE(o.code == 0 || o.code == 2) << "exit " << o.code << "\n" << o.err;
    if (o.code == 2) {
      EXPECT_NE(o.err.find(file), std::string::npos) << o.err;
    }
  }
}

TEST(SweepCliTest, CommandLineOverridesReachTheRuns) {
  // PATH=VALUE changes the base scenario of every point; PATH=V1,V2 adds a column.
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  const Outcome o = Mrcov(
      "sweep det.json --seeds 1 --threads 2 --out out iterations=30 "
      "avoidance.safety_margin=2,8",
      dir);
  ASSERT_EQ(o.code, 0) << o.err;
  const fs::path folder = dir / "out" / "det";
  const json summary = json::parse(ReadText(folder / "summary.json"));
  ASSERT_EQ(summary["points"].size(), 4u);
  EXPECT_EQ(summary["study"]["axes"],
            json::parse(R"(["obstacles[0].start", "avoidance.safety_margin"])"));
  for (size_t p = 0; p < 4; ++p) {
    const json& scenario = summary["points"][p]["scenario"];
    EXPECT_EQ(scenario["iterations"], 30);
    EXPECT_EQ(scenario["avoidance"]["safety_margin"].get<double>(), p % 2 == 0 ? 2.0 : 8.0);
  }
  const Csv csv = ReadCsv(folder / "runs.csv");
  ASSERT_EQ(csv.rows.size(), 8u);
  EXPECT_EQ(csv.rows[0][csv.Column("avoidance.safety_margin")], "2");
  EXPECT_EQ(csv.rows[2][csv.Column("avoidance.safety_margin")], "8");
}

TEST(SweepCliTest, WithoutOutTheResultsGoToTheFolderGitIgnores) {
  const fs::path dir = TestDir();
  WriteText(dir / "det.json", kSmallStudy);
  const Outcome o = Mrcov("sweep det.json --seeds 2", dir);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir / "results" / "sweeps" / "det" / "runs.csv"));
  // The same folder .gitignore names, so that sweeps leave the checkout clean.
  EXPECT_NE(ReadText(fs::path(MRCOV_SOURCE_DIR) / ".gitignore").find("\n/results/sweeps/\n"),
            std::string::npos);
}

}  // namespace
}  // namespace mrcov
