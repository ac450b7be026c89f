// `mrcov run --plot DIR` and `mrcov plot TRACE.csv`, through the real binary.

#include <gtest/gtest.h>

#include "tests/cli/process.h"
#include "tests/plot/xml.h"

namespace mrcov::test {
namespace {

const std::vector<std::string> kFigureFiles = {"arena.svg", "collisions.svg", "density.svg",
                                               "error.svg", "objective.svg",  "run.html"};

void ExpectFigures(const fs::path& dir, size_t n_robots) {
  ASSERT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(Listing(dir), kFigureFiles);
  for (const std::string& name : kFigureFiles) {
    if (name == "run.html") continue;
    const auto root = XmlParser::Parse(ReadText(dir / name));
    EXPECT_EQ(root->tag, "svg") << name;
  }
  const auto arena = XmlParser::Parse(ReadText(dir / "arena.svg"));
  EXPECT_EQ(arena->ByClass("trajectory").size(), n_robots);
  EXPECT_EQ(arena->ByClass("voronoi-cell").size(), n_robots);
  const std::string page = ReadText(dir / "run.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("class=\"mrcov-replay\""), std::string::npos);
}

TEST(RunPlot, WritesTheFiguresAndPageWithoutTrace) {
  const fs::path dir = TestDirectory();
  const Process p =
      RunMrcov({"run", "--algorithm", "existing", "--plot", (dir / "figs").string()}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  ExpectFigures(dir / "figs", 5);
  EXPECT_NE(p.out.find("figures written to " + (dir / "figs").string()), std::string::npos);
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{"figs"}));  // no trace file appeared
  // Deterministic: the same run draws the same bytes.
  const Process again =
      RunMrcov({"run", "--algorithm", "existing", "--plot", (dir / "again").string()}, dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const std::string& name : kFigureFiles) {
    EXPECT_EQ(ReadText(dir / "figs" / name), ReadText(dir / "again" / name)) << name;
  }
}

TEST(RunPlot, RefusesAFileAsDirectoryBeforeRunning) {
  const fs::path dir = TestDirectory();
  WriteText(dir / "taken", "x");
  const Process p = RunMrcov(
      {"run", "--plot", (dir / "taken").string(), "--trace", (dir / "t.csv").string()}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--plot: expected a directory"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
}

TEST(PlotCommand, DrawsATraceLikeRunPlot) {
  const fs::path dir = TestDirectory();
  const fs::path trace = dir / "trace.csv";
  ASSERT_EQ(RunMrcov({"run", "--seed", "4", "--trace", trace.string()}, dir).exit_code, 0);
  const Process p = RunMrcov({"plot", trace.string(), "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  ExpectFigures(dir / "out", 5);
  EXPECT_NE(p.out.find((dir / "out" / "arena.svg").string()), std::string::npos) << p.out;
  // Without --out: beside the trace.
  const Process q = RunMrcov({"plot", trace.string(), "--algorithm", "modified"}, dir);
  ASSERT_EQ(q.exit_code, 0) << q.err;
  ExpectFigures(dir / "trace_figures", 5);
  EXPECT_NE(ReadText(dir / "trace_figures" / "arena.svg").find("algorithm modified"),
            std::string::npos);
}

TEST(PlotCommand, UsesTheScenarioGiven) {
  const fs::path dir = TestDirectory();
  WriteText(dir / "three.json",
            "{\"iterations\": 40, \"robots\": {\"starts\": [[1, 1], [2, 1], [3, 1]]}}");
  const fs::path trace = dir / "three.csv";
  const Process run =
      RunMrcov({"run", (dir / "three.json").string(), "--trace", trace.string()}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Process p = RunMrcov({"plot", trace.string(), "--scenario", (dir / "three.json").string(),
                              "--out", (dir / "out").string()},
                             dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  ExpectFigures(dir / "out", 3);
  // The reference scenario has five robots: refused, nothing written.
  const Process mismatch =
      RunMrcov({"plot", trace.string(), "--out", (dir / "refused").string()}, dir);
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.err.find("expected 5 robots and 1 obstacles, as in the reference scenario, "
                              "found 3 robots and 1 obstacles"),
            std::string::npos)
      << mismatch.err;
  EXPECT_FALSE(fs::exists(dir / "refused"));
}

TEST(PlotCommand, MalformedTraceIsExitTwoNamingFileAndLine) {
  const fs::path dir = TestDirectory();
  const fs::path trace = dir / "trace.csv";
  ASSERT_EQ(RunMrcov({"run", "--trace", trace.string()}, dir).exit_code, 0);
  std::string text = ReadText(trace);
  const size_t third = text.find('\n', text.find('\n') + 1) + 1;
  text.insert(third, "oops,");
  WriteText(dir / "bad.csv", text);
  const Process p = RunMrcov({"plot", (dir / "bad.csv").string()}, dir);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find((dir / "bad.csv").string() + ": line 3"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "bad_figures"));
}

TEST(PlotCommand, BadArguments) {
  const fs::path dir = TestDirectory();
  EXPECT_EQ(RunMrcov({"plot"}, dir).exit_code, 2);
  EXPECT_EQ(RunMrcov({"plot", (dir / "missing.csv").string()}, dir).exit_code, 2);
  const Process directory = RunMrcov({"plot", dir.string()}, dir);
  EXPECT_EQ(directory.exit_code, 2);
  EXPECT_NE(directory.err.find("found the directory"), std::string::npos) << directory.err;
  EXPECT_EQ(RunMrcov({"plot", "x.csv", "--algorithm", "best"}, dir).exit_code, 2);
  EXPECT_EQ(RunMrcov({"plot", "x.csv", "--colour", "red"}, dir).exit_code, 2);
}

}  // namespace
}  // namespace mrcov::test
