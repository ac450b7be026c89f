// `mrcov run` and `mrcov scenario` as a user runs them, checked against the engine in process.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "engine/io/run_json.h"
#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/run.h"
#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

using nlohmann::json;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct Row {
  int robot = 0, collisions = 0, events = 0, contacts = 0;
  double min_separation = 0, path_length = 0;
};

// The per-robot table of the human summary: the rows between the header and the totals.
std::vector<Row> Table(const std::string& out) {
  std::vector<Row> rows;
  bool in_table = false;
  for (const std::string& line : Lines(out)) {
    if (line.rfind("robot ", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("total ", 0) == 0) break;
    std::istringstream in(line);
    Row r;
    in >> r.robot >> r.collisions >> r.events >> r.min_separation >> r.path_length >> r.contacts;
    EXPECT_TRUE(in) << "unreadable row: " << line;
    rows.push_back(r);
  }
  return rows;
}

engine::RunSummary InProcess(engine::Algorithm algorithm, uint64_t seed,
                             engine::Trace* trace = nullptr) {
  return engine::Run(engine::Compile(engine::Scenario{}, algorithm), seed, trace);
}

// The printed table is the run's: counts exactly, separations and lengths to the digits shown.
void ExpectTableOf(const std::string& out, const engine::RunSummary& s) {
  const std::vector<Row> rows = Table(out);
  ASSERT_EQ(rows.size(), s.collisions.size()) << out;
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].robot, static_cast<int>(i) + 1);
    EXPECT_EQ(rows[i].collisions, s.collisions[i]) << "robot " << i + 1;
    EXPECT_EQ(rows[i].events, s.events[i]) << "robot " << i + 1;
    EXPECT_EQ(rows[i].contacts, s.robot_contacts[i]) << "robot " << i + 1;
    EXPECT_NEAR(rows[i].min_separation, s.min_separation[i], 0.5e-4) << "robot " << i + 1;
    EXPECT_NEAR(rows[i].path_length, s.path_length[i], 0.5e-3) << "robot " << i + 1;
  }
  std::ostringstream totals;
  totals << "total collisions " << s.total_collisions << ", events " << s.total_events
         << ", robots in collision " << s.robots_in_collision;
  EXPECT_NE(out.find(totals.str()), std::string::npos) << out;
}

TEST(RunCommand, WithoutFileRunsTheReferenceScenarioAndPrintsCollisionsPerRobot) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"run"}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.err, "");
  EXPECT_EQ(Lines(p.out).at(0), "mrcov run: reference scenario, algorithm modified, seed 0");
  ExpectTableOf(p.out, InProcess(engine::Algorithm::kModified, 0));
}

TEST(RunCommand, ExistingAlgorithmPrintsItsCollisions) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"run", "--algorithm", "existing", "--seed", "4"}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(Lines(p.out).at(0), "mrcov run: reference scenario, algorithm existing, seed 4");
  const engine::RunSummary s = InProcess(engine::Algorithm::kExisting, 4);
  ASSERT_GT(s.total_collisions, 0);  // so that the table has non-zero counts to compare
  ExpectTableOf(p.out, s);
  EXPECT_NE(
      p.out.find("coverage complete from iteration " + std::to_string(s.completion_iteration)),
      std::string::npos)
      << p.out;
}

TEST(RunCommand, JsonSummaryMatchesTheEngine) {
  const fs::path dir = TestDirectory();
  const std::string file = (dir / "summary.json").string();
  ASSERT_EQ(
      RunMrcov({"run", "--algorithm", "existing", "--seed", "3", "--json", file}, dir).exit_code,
      0);
  const json j = json::parse(ReadText(file));
  const json expected = io::RunSummaryToJson(InProcess(engine::Algorithm::kExisting, 3), false);
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    EXPECT_EQ(j.at(it.key()), it.value()) << it.key();
  }
  EXPECT_EQ(j.at("algorithm"), "existing");
  EXPECT_EQ(j.at("scenario"), io::ScenarioToJson(engine::Scenario{}));
  EXPECT_TRUE(j.at("compute_seconds").is_number());
}

TEST(RunCommand, TraceMatchesTheEngineByteForByte) {
  const fs::path dir = TestDirectory();
  const std::string file = (dir / "trace.csv").string();
  ASSERT_EQ(RunMrcov({"run", "--seed", "6", "--trace", file}, dir).exit_code, 0);
  engine::Trace trace;
  InProcess(engine::Algorithm::kModified, 6, &trace);
  EXPECT_EQ(ReadText(file), io::TraceToCsv(trace));
}

TEST(RunCommand, InlineOptionValues) {
  const fs::path dir = TestDirectory();
  const std::string a = (dir / "a.json").string();
  const std::string b = (dir / "b.json").string();
  ASSERT_EQ(RunMrcov({"run", "--seed", "5", "--algorithm", "existing", "--json", a}, dir).exit_code,
            0);
  ASSERT_EQ(RunMrcov({"run", "--seed=5", "--algorithm=existing", "--json=" + b}, dir).exit_code, 0);
  json ja = json::parse(ReadText(a));
  json jb = json::parse(ReadText(b));
  ja.erase("compute_seconds");
  jb.erase("compute_seconds");
  ja.erase("decision_seconds");
  jb.erase("decision_seconds");
  EXPECT_EQ(ja, jb);
}

TEST(RunCommand, MoreThanOneScenarioFileIsRefused) {
  const fs::path dir = TestDirectory();
  WriteText(dir / "a.json", "{}");
  const Process p = RunMrcov({"run", (dir / "a.json").string(), (dir / "a.json").string()}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.err, "mrcov: command line: expected at most one scenario file, found 2\n");
}

TEST(RunCommand, OutputsThatCannotAllBeWrittenAreRefusedBeforeAnyIs) {
  const fs::path dir = TestDirectory();
  fs::create_directories(dir / "folder");
  WriteText(dir / "file", "x");
  const std::string trace = (dir / "ok.csv").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--trace", trace, "--json", (dir / "folder").string()},
       "--json: expected a file, found the folder \"" + (dir / "folder").string() + "\""},
      {{"--trace", trace, "--json", trace},
       "--trace and --json name the same file \"" + trace + "\""},
      {{"--trace", trace, "--json", (dir / "." / "ok.csv").string()},
       "--trace and --json name the same file"},
      {{"--json", (dir / "file" / "s.json").string(), "--trace", trace},
       "--json: \"" + (dir / "file" / "s.json").string() + "\" cannot be written: \"" +
           (dir / "file").string() + "\" is not a folder"},
      {{"--trace", (dir / "folder").string(), "--plot", (dir / "figs").string()},
       "--trace: expected a file, found the folder"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"run"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Process p = RunMrcov(args, dir);
    EXPECT_EQ(p.exit_code, 2) << c.message << "\n" << p.err;
    EXPECT_NE(p.err.find(c.message), std::string::npos) << p.err;
    EXPECT_EQ(p.out, "") << "ran although its outputs could not be written";
    EXPECT_EQ(Listing(dir), (std::vector<std::string>{"file", "folder"})) << c.message;
    EXPECT_EQ(Listing(dir / "folder"), std::vector<std::string>{}) << c.message;
  }
}

TEST(ScenarioCommand, PrintDefaultIsTheReferenceScenarioAsJson) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"scenario", "--print-default"}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.err, "");
  const json j = json::parse(p.out);  // throws, failing the test, if it is not JSON
  EXPECT_EQ(j, io::ScenarioToJson(engine::Scenario{}));
  EXPECT_EQ(io::ScenarioToJson(io::ScenarioFromJson(j, "stdout")), j);
}

// The printed default, saved and run as a file, is the reference scenario: the run's summary
// carries it unchanged and prints the same table as `mrcov run` without a file.
TEST(ScenarioCommand, PrintedDefaultLoadsBackAndRunsLikeNoFile) {
  const fs::path dir = TestDirectory();
  const Process printed = RunMrcov({"scenario", "--print-default"}, dir);
  ASSERT_EQ(printed.exit_code, 0);
  const std::string file = (dir / "default.json").string();
  WriteText(file, printed.out);
  const std::string summary = (dir / "summary.json").string();
  const Process from_file = RunMrcov({"run", file, "--json", summary}, dir);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(json::parse(ReadText(summary)).at("scenario"), io::ScenarioToJson(engine::Scenario{}));
  const Process no_file = RunMrcov({"run"}, dir);
  ASSERT_EQ(no_file.exit_code, 0);
  const std::vector<std::string> a = Lines(from_file.out);
  const std::vector<std::string> b = Lines(no_file.out);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], "mrcov run: " + file + ", algorithm modified, seed 0");
  // Everything but the source line and the compute time is the same.
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i].rfind("compute time", 0) == 0) continue;
    EXPECT_EQ(a[i], b[i]);
  }
}

TEST(ScenarioCommand, WithoutPrintDefaultIsRefused) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"scenario"}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.out, "");
  EXPECT_EQ(p.err, "mrcov: command line: scenario: expected --print-default, found nothing\n");
}

TEST(Main, NoCommandPrintsUsageAndFails) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.err.rfind("usage: mrcov", 0), 0u) << p.err;
}

TEST(Main, HelpPrintsUsageAndSucceeds) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"--help"}, dir);
  EXPECT_EQ(p.exit_code, 0);
  EXPECT_EQ(p.out.rfind("usage: mrcov", 0), 0u) << p.out;
  EXPECT_NE(p.out.find("scenario --print-default"), std::string::npos);
}

TEST(Main, CommandHelpPrintsUsageAndSucceeds) {
  const fs::path dir = TestDirectory();
  for (const char* command : {"run", "sweep", "check", "plot"}) {
    const Process p = RunMrcov({command, "--help"}, dir);
    EXPECT_EQ(p.exit_code, 0) << command;
    EXPECT_EQ(p.out.rfind("usage: mrcov", 0), 0u) << command << ": " << p.out;
  }
}

TEST(Main, UnknownCommandFails) {
  const fs::path dir = TestDirectory();
  const Process p = RunMrcov({"frob"}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_EQ(p.err.rfind("mrcov: unknown command \"frob\"", 0), 0u) << p.err;
}

}  // namespace
}  // namespace mrcov::test
