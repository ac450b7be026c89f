// The replay fragment and the standalone run page: structure, composability, and, in headless
// Chromium, no console errors and a replay that advances when played.

#include "engine/plot/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>

#include "engine/model.h"
#include "engine/run.h"
#include "tests/cli/process.h"
#include "tests/plot/chromium.h"
#include "tests/plot/xml.h"

namespace mrcov::plot {
namespace {

namespace fs = std::filesystem;

struct RunData {
  engine::Model model;
  engine::Trace trace;
};

const RunData& Reference() {
  static const RunData r = [] {
    RunData d{engine::Compile(engine::Scenario{}, engine::Algorithm::kExisting), {}};
    engine::Run(d.model, 0, &d.trace);
    return d;
  }();
  return r;
}

const RunData& Small() {
  static const RunData r = [] {
    engine::Scenario s;
    s.iterations = 60;
    s.robots.starts = {{1, 1}, {2, 2}, {8, 1}};
    RunData d{engine::Compile(s, engine::Algorithm::kModified), {}};
    engine::Run(d.model, 1, &d.trace);
    return d;
  }();
  return r;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++count;
  }
  return count;
}

// The text between the first `open` and the next `close`, both included.
std::string Between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t start = text.find(open);
  if (start == std::string::npos) return {};
  const size_t end = text.find(close, start);
  return end == std::string::npos ? std::string() : text.substr(start, end + close.size() - start);
}

TEST(ReplayFragment, ContainerViewControlsAndData) {
  const RunData& r = Reference();
  const std::string html = ReplayFragment(r.model, r.trace, "run-replay");
  EXPECT_EQ(html.rfind("<div class=\"mrcov-replay\" id=\"run-replay\" data-frame=\"0\" "
                       "data-frames=\"501\"",
                       0),
            0u);
  const auto view = test::XmlParser::Parse(Between(html, "<svg", "</svg>"));
  EXPECT_EQ(view->ByClass("mrcov-replay-live").size(), 1u);
  EXPECT_EQ(view->ByClass("heat-map").size(), 1u);
  EXPECT_EQ(view->ByClass("bound").size(), 1u);
  EXPECT_NE(html.find("class=\"mrcov-replay-play\""), std::string::npos);
  EXPECT_NE(html.find("class=\"mrcov-replay-slider\" min=\"0\" max=\"500\""), std::string::npos);
  EXPECT_NE(html.find("mrcovReplays"), std::string::npos);
  EXPECT_EQ(Count(html, "<script>"), 1u);
  // No network: nothing is loaded from anywhere.
  EXPECT_EQ(html.find("http:"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https:"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_LT(html.size(), 150u * 1024);
  // Deterministic.
  EXPECT_EQ(html, ReplayFragment(r.model, r.trace, "run-replay"));
}

TEST(ReplayFragment, LongTracesAreSubsampledKeepingTheLastRowAndEveryContact) {
  const RunData& r = Reference();  // 501 rows; robots are in contact in some of them
  const std::string html = ReplayFragment(r.model, r.trace, "short", 100);
  // Stride ceil(500 / 99) = 6: rows 0, 6, ..., 498 and the last, 500.
  EXPECT_NE(html.find("data-frames=\"85\""), std::string::npos);
  EXPECT_NE(html.find("k:[0,6,12,"), std::string::npos);
  EXPECT_NE(html.find(",492,498,500],"), std::string::npos);
  const std::string hits = Between(html, "hit:[", "]");
  const std::string full = Between(ReplayFragment(r.model, r.trace, "full"), "hit:[", "]");
  // A robot in contact in the full replay is in contact in the short one.
  ASSERT_EQ(std::count(hits.begin(), hits.end(), ','), 4);
  EXPECT_NE(full.find('1'), std::string::npos);
  size_t a = 0;
  size_t b = 0;
  for (int robot = 0; robot < 5; ++robot) {
    const size_t a_end = hits.find('"', hits.find('"', a) + 1);
    const size_t b_end = full.find('"', full.find('"', b) + 1);
    const std::string short_flags = hits.substr(a, a_end - a);
    const std::string full_flags = full.substr(b, b_end - b);
    EXPECT_EQ(short_flags.find('1') != std::string::npos, full_flags.find('1') != std::string::npos)
        << "robot " << robot + 1;
    a = a_end + 1;
    b = b_end + 1;
  }
}

TEST(ReplayFragment, IdsAreSanitisedAndDistinctPerFragment) {
  const RunData& r = Small();
  const std::string a = ReplayFragment(r.model, r.trace, "point 1\"><script>");
  EXPECT_NE(a.find("id=\"point-1---script-\""), std::string::npos);
  EXPECT_EQ(Count(a, "<script>"), 1u);
  const std::string b = ReplayFragment(r.model, r.trace, "point-2");
  EXPECT_NE(b.find("id=\"point-2-replay-bound\""), std::string::npos);
}

TEST(RunPage, TitleAssetsReplayAndFigures) {
  const RunData& r = Reference();
  const std::string page =
      RunPage(r.model, r.trace, {.title = "A & B", .description = "<desc>", .id = "run"});
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<title>A &amp; B</title>"), std::string::npos);
  EXPECT_NE(page.find("<p class=\"description\">&lt;desc&gt;</p>"), std::string::npos);
  EXPECT_EQ(Count(page, "class=\"mrcov-replay\""), 1u);
  EXPECT_EQ(Count(page, "<figure "), 5u);
  EXPECT_EQ(Count(page, "window.mrcovReplay = init"), 1u);
  // Every inline figure is well-formed.
  size_t at = 0;
  int figures = 0;
  while ((at = page.find("<figure ", at)) != std::string::npos) {
    const std::string svg = Between(page.substr(at), "<svg", "</svg>\n<figcaption>");
    ASSERT_FALSE(svg.empty());
    EXPECT_NO_THROW(test::XmlParser::Parse(svg.substr(0, svg.size() - 12)));
    ++figures;
    ++at;
  }
  EXPECT_EQ(figures, 5);
  EXPECT_EQ(page,
            RunPage(r.model, r.trace, {.title = "A & B", .description = "<desc>", .id = "run"}));
}

TEST(ReplayInChromium, DetectsAPageError) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = test::TestDirectory();
  test::WriteText(dir / "broken.html",
                  "<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>");
  const test::Browser b = test::OpenInChromium(dir / "broken.html", "", 500, "--dump-dom", dir);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_EQ(test::ConsoleLines(b.log).size(), 1u) << b.log;
}

TEST(ReplayInChromium, RunPageHasNoConsoleErrorsAndAdvancesWhenPlayed) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = test::TestDirectory();
  const RunData& r = Reference();
  test::WriteText(dir / "run.html", RunPage(r.model, r.trace,
                                            {.title = "reference, existing, seed 0",
                                             .description = "The replay test page.",
                                             .id = "run"}));
  // Not played: frame 0.
  const test::Browser still = test::OpenInChromium(dir / "run.html", "", 1000, "--dump-dom", dir);
  ASSERT_EQ(still.exit_code, 0) << still.log;
  EXPECT_TRUE(test::ConsoleLines(still.log).empty()) << still.log;
  EXPECT_EQ(test::ReplayFrames(still.dom), (std::vector<int>{0}));
  EXPECT_NE(still.dom.find("k = 0 / 500"), std::string::npos);
  // Played (#autoplay): about 2 frames per 40 ms tick at the default speed.
  const test::Browser played =
      test::OpenInChromium(dir / "run.html", "#autoplay", 3000, "--dump-dom", dir);
  ASSERT_EQ(played.exit_code, 0) << played.log;
  EXPECT_TRUE(test::ConsoleLines(played.log).empty()) << played.log;
  const std::vector<int> frames = test::ReplayFrames(played.dom);
  ASSERT_EQ(frames.size(), 1u) << played.dom.substr(0, 2000);
  EXPECT_GT(frames[0], 20);
  EXPECT_LE(frames[0], 500);
  EXPECT_NE(played.dom.find("data-playing=\"true\""), std::string::npos);
  // The page drew one cell, trail and disc per robot into the live layer.
  EXPECT_EQ(Count(played.dom, "<polygon class=\"cell\""), 5u);
  EXPECT_EQ(Count(played.dom, "<polyline class=\"trail\""), 5u);
  EXPECT_EQ(Count(played.dom, "<circle class=\"robot"), 5u);
  EXPECT_EQ(Count(played.dom, "<circle class=\"obstacle"), 1u);
  EXPECT_EQ(Count(played.dom, "<polyline class=\"obstacle-path\""), 1u);
}

TEST(ReplayInChromium, SeveralReplaysOnOnePageAssetsLast) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = test::TestDirectory();
  const RunData& a = Reference();
  const RunData& b = Small();
  const std::string page = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>two</title>" +
                           PageStyle() + "</head><body>" + ReplayFragment(a.model, a.trace, "p1") +
                           ReplayFragment(b.model, b.trace, "p2") +
                           RunFiguresHtml(b.model, b.trace, {.id = "p2", .subtitle = "small"}) +
                           ReplayAssets() + "</body></html>";
  test::WriteText(dir / "two.html", page);
  const test::Browser played =
      test::OpenInChromium(dir / "two.html", "#autoplay", 2000, "--dump-dom", dir);
  ASSERT_EQ(played.exit_code, 0) << played.log;
  EXPECT_TRUE(test::ConsoleLines(played.log).empty()) << played.log;
  const std::vector<int> frames = test::ReplayFrames(played.dom);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_GT(frames[0], 10);
  EXPECT_EQ(frames[1], 60);  // the 61-frame run played to its end and stopped
  EXPECT_EQ(Count(played.dom, "<polygon class=\"cell\""), 5u + 3u);
}

TEST(ReplayInChromium, ScreenshotOfTheRunPage) {
  SKIP_WITHOUT_CHROMIUM();
  const fs::path dir = test::TestDirectory();
  const RunData& r = Reference();
  test::WriteText(dir / "run.html",
                  RunPage(r.model, r.trace,
                          {.title = "mrcov run: reference scenario, existing, seed 0",
                           .description = "Screenshot of the run page, mid-replay.",
                           .id = "run"}));
  const fs::path shots = fs::path(MRCOV_TEST_TMP) / "screenshots";
  fs::create_directories(shots);
  const fs::path png = shots / "run_page.png";
  fs::remove(png);
  const test::Browser b = test::OpenInChromium(
      dir / "run.html", "#autoplay", 2500,
      "--window-size=1200,900 --screenshot=" + test::ShellQuote(png.string()), dir);
  ASSERT_EQ(b.exit_code, 0) << b.log;
  EXPECT_TRUE(test::ConsoleLines(b.log).empty()) << b.log;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u);
  std::printf("screenshot: %s\n", png.string().c_str());
}

}  // namespace
}  // namespace mrcov::plot
