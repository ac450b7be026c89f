// The study page end to end: `mrcov sweep` on a tiny study writes replays/, figures/ and
// index.html; the figures parse and count right; `mrcov plot <folder>` draws the same bytes;
// in headless Chromium the page logs nothing, holds every figure and its replays advance.

#include <gtest/gtest.h>

#include <set>

#include "tests/cli/process.h"
#include "tests/plot/chromium.h"
#include "tests/plot/xml.h"

namespace mrcov::test {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++count;
  }
  return count;
}

std::string LastLine(const std::string& text) {
  const size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return {};
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

constexpr const char* kTinyStudy = R"({
  "name": "tiny",
  "description": "A tiny study <for> the page test: two aggressiveness values.",
  "algorithms": ["existing", "modified"],
  "seeds": {"count": 4, "base": 0},
  "scenario": {"iterations": 40},
  "grid": {"obstacles[0].aggressiveness": [1, 9]}
})";

// The tiny study swept into `dir`/results (each test in its own folder: ctest runs them in
// parallel); returns the study's folder.
fs::path Sweep(const fs::path& dir) {
  WriteText(dir / "tiny.json", kTinyStudy);
  const Process p = RunMrcov({"sweep", (dir / "tiny.json").string(), "--threads", "2", "--out",
                              (dir / "results").string()},
                             dir);
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(LastLine(p.err), "tiny: page " + (dir / "results" / "tiny" / "index.html").string())
      << p.err;
  return dir / "results" / "tiny";
}

// Many robots: the replay shows fewer frames, so that the page holds at most 100 000 robot and
// obstacle positions per replay, while replays/ keeps every row of the run. 250 robots and one
// obstacle over 451 rows: at most 100 000 / 251 = 398 frames, every second row and the last.
TEST(StudyPage, ManyRobotsReplayFewerFrames) {
  const fs::path dir = TestDirectory();
  std::string starts;
  for (int i = 0; i < 250; ++i) {
    starts += std::string(i ? "," : "") + "[" + std::to_string(0.3 + 0.6 * (i % 16)) + "," +
              std::to_string(0.3 + 0.6 * (i / 16)) + "]";
  }
  WriteText(dir / "crowd.json", R"({"name": "crowd", "algorithms": ["existing"],
    "seeds": {"count": 1}, "robot_metrics": "over_robots",
    "scenario": {"iterations": 450, "robots": {"starts": [)" +
                                    starts + "]}}}");
  const Process p = RunMrcov({"sweep", (dir / "crowd.json").string(), "--out", dir.string()}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const std::string page = ReadText(dir / "crowd" / "index.html");
  EXPECT_EQ(Count(page, "data-frames=\"226\""), 1u) << page.substr(0, 2000);
  // A header and one line per row.
  EXPECT_EQ(Count(ReadText(dir / "crowd" / "replays" / "point0_existing.csv"), "\n"), 1u + 451u);
}

TEST(StudyPage, SweepWritesReplaysFiguresAndPage) {
  const fs::path folder = Sweep(TestDirectory());
  EXPECT_EQ(Listing(folder / "replays"),
            (std::vector<std::string>{"point0_existing.csv", "point0_modified.csv",
                                      "point1_existing.csv", "point1_modified.csv"}));
  const std::vector<std::string> figures = Listing(folder / "figures");
  EXPECT_EQ(figures.size(), 6u + 2u);
  const std::string page = ReadText(folder / "index.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<h1>mrcov study: tiny</h1>"), std::string::npos);
  EXPECT_NE(page.find("A tiny study &lt;for&gt; the page test"), std::string::npos);
  // Provenance and the tables of summary.md.
  for (const char* text : {"study sha256", "wall time", "host", "commit",
                           "Collisions per robot (iterations in contact with an obstacle)",
                           "Runs with at least one collision (fraction)", "Run metrics",
                           "aggressiveness=9 modified"}) {
    EXPECT_NE(page.find(text), std::string::npos) << text;
  }
  // Every figure inline, once, and one replay per (point, algorithm) with distinct ids.
  EXPECT_EQ(Count(page, "<figure class=\"mrcov-figure\""), figures.size());
  EXPECT_EQ(Count(page, "class=\"mrcov-replay\""), 4u);
  EXPECT_EQ(Count(page, "window.mrcovReplay = init"), 1u);
  std::set<std::string> ids;
  for (const char* id :
       {"point0-existing", "point0-modified", "point1-existing", "point1-modified"}) {
    EXPECT_NE(page.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 4u);
  // Nothing is fetched.
  EXPECT_EQ(page.find("https:"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(StudyPage, FiguresParseAndCountTheirMarks) {
  const fs::path folder = Sweep(TestDirectory());
  for (const std::string& name : Listing(folder / "figures")) {
    const auto svg = XmlParser::Parse(ReadText(folder / "figures" / name));
    EXPECT_EQ(svg->tag, "svg") << name;
    EXPECT_EQ(svg->ByClass("title").size(), 1u) << name;
    if (name.find("_vs_aggressiveness") != std::string::npos) {
      // 2 points x 2 algorithms; the modified runs of 40 iterations never complete coverage.
      const size_t expected = name.rfind("completion_iteration", 0) == 0 ? 2u : 4u;
      EXPECT_EQ(svg->ByClass("error-bar").size(), expected) << name;
      EXPECT_EQ(svg->ByClass("legend-entry").size(), 2u) << name;
    }
  }
  const auto histograms = XmlParser::Parse(ReadText(folder / "figures/collision_histograms.svg"));
  EXPECT_EQ(histograms->ByClass("histogram").size(), 4u);
  const auto robots = XmlParser::Parse(ReadText(folder / "figures/collisions_per_robot.svg"));
  EXPECT_EQ(robots->ByClass("robot-bar").size(), 4u * 5u);
}

TEST(StudyPage, PlotFolderRedrawsTheSameBytes) {
  const fs::path dir = TestDirectory();
  const fs::path folder = Sweep(dir);
  const fs::path copy = dir / "tiny";
  fs::copy(folder, copy, fs::copy_options::recursive);
  fs::remove_all(copy / "figures");
  fs::remove(copy / "index.html");
  const Process p = RunMrcov({"plot", copy.string() + "/"}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(ReadText(copy / "index.html"), ReadText(folder / "index.html"));
  EXPECT_EQ(Listing(copy / "figures"), Listing(folder / "figures"));
  for (const std::string& name : Listing(folder / "figures")) {
    EXPECT_EQ(ReadText(copy / "figures" / name), ReadText(folder / "figures" / name)) << name;
  }
}

TEST(StudyPage, PlotFolderRefusesMissingOrIncompleteInput) {
  const fs::path dir = TestDirectory();
  const fs::path folder = Sweep(dir);
  // No summary.json.
  fs::create_directories(dir / "empty");
  const Process empty = RunMrcov({"plot", (dir / "empty").string()}, dir);
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find((dir / "empty" / "summary.json").string() + ": not found"),
            std::string::npos)
      << empty.err;
  // An incomplete summary.json.
  fs::copy(folder, dir / "incomplete", fs::copy_options::recursive);
  std::string summary = ReadText(dir / "incomplete" / "summary.json");
  summary.replace(summary.find("\"complete\": true"), 16, "\"complete\": false");
  WriteText(dir / "incomplete" / "summary.json", summary);
  const Process incomplete = RunMrcov({"plot", (dir / "incomplete").string()}, dir);
  EXPECT_EQ(incomplete.exit_code, 2);
  EXPECT_NE(incomplete.err.find("summary.json: complete: expected true"), std::string::npos)
      << incomplete.err;
  // A missing replay.
  fs::copy(folder, dir / "noreplay", fs::copy_options::recursive);
  fs::remove(dir / "noreplay" / "replays" / "point1_modified.csv");
  const Process noreplay = RunMrcov({"plot", (dir / "noreplay").string()}, dir);
  EXPECT_EQ(noreplay.exit_code, 2);
  EXPECT_NE(noreplay.err.find("point1_modified.csv: not found"), std::string::npos) << noreplay.err;
}

TEST(StudyPageInChromium, NoConsoleErrorsFiguresPresentReplaysAdvance) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = TestDirectory();
  const fs::path folder = Sweep(dir);
  const Browser still = OpenInChromium(folder / "index.html", "", 1000, "--dump-dom", dir);
  ASSERT_EQ(still.exit_code, 0) << still.log;
  EXPECT_TRUE(ConsoleLines(still.log).empty()) << still.log;
  EXPECT_EQ(ReplayFrames(still.dom), (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(Count(still.dom, "<figure class=\"mrcov-figure\""), Listing(folder / "figures").size());
  EXPECT_EQ(Count(still.dom, "class=\"sweep-figure"), Listing(folder / "figures").size());

  const Browser played =
      OpenInChromium(folder / "index.html", "#autoplay", 1500, "--dump-dom", dir);
  ASSERT_EQ(played.exit_code, 0) << played.log;
  EXPECT_TRUE(ConsoleLines(played.log).empty()) << played.log;
  const std::vector<int> frames = ReplayFrames(played.dom);
  ASSERT_EQ(frames.size(), 4u);
  for (const int frame : frames) {
    EXPECT_GT(frame, 5);
    EXPECT_LE(frame, 40);
  }
  EXPECT_EQ(Count(played.dom, "<polygon class=\"cell\""), 4u * 5u);
}

TEST(StudyPageInChromium, Screenshot) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = TestDirectory();
  const fs::path folder = Sweep(dir);
  const fs::path shots = fs::path(MRCOV_TEST_TMP) / "screenshots";
  fs::create_directories(shots);
  const fs::path png = shots / "study_page.png";
  fs::remove(png);
  const Browser b =
      OpenInChromium(folder / "index.html", "#autoplay", 1500,
                     "--window-size=1400,5200 --screenshot=" + ShellQuote(png.string()), dir);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_TRUE(ConsoleLines(b.log).empty()) << b.log;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u);
  std::printf("screenshot: %s\n", png.string().c_str());
}

}  // namespace
}  // namespace mrcov::test
