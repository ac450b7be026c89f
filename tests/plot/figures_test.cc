// The figures of one run: well-formed SVG with the marks the report's figures need, and
// byte-identical output for the same input.

#include "engine/plot/figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/plot/palette.h"
#include "engine/run.h"
#include "kernels/polygon.h"
#include "tests/plot/xml.h"

namespace mrcov::plot {
namespace {

struct RunData {
  engine::Model model;
  engine::Trace trace;
  engine::RunSummary summary;
};

RunData RunOf(const engine::Scenario& scenario, engine::Algorithm algorithm, uint64_t seed = 0) {
  RunData r{engine::Compile(scenario, algorithm), {}, {}};
  r.summary = engine::Run(r.model, seed, &r.trace);
  return r;
}

const RunData& Existing() {
  static const RunData r = RunOf(engine::Scenario{}, engine::Algorithm::kExisting);
  return r;
}

const RunData& Modified() {
  static const RunData r = RunOf(engine::Scenario{}, engine::Algorithm::kModified);
  return r;
}

// Seven robots (colours cycle), two obstacles, a pentagon, 80 iterations.
const RunData& Crowded() {
  static const RunData r = [] {
    engine::Scenario s;
    s.bound = {{0, 0}, {12, 0}, {14, 7}, {6, 12}, {-2, 7}};
    s.iterations = 80;
    s.robots.starts = {{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}, {7, 1}};
    s.robots.radius = 0.4;
    engine::ObstacleDef a;
    a.start = {1, 4};
    a.velocity = {0.2, 0.0};
    engine::ObstacleDef b;
    b.start = {6, 10};
    b.velocity = {0.0, -0.3};
    s.obstacles = {a, b};
    return RunOf(s, engine::Algorithm::kModified, 3);
  }();
  return r;
}

std::unique_ptr<test::XmlNode> Parse(const std::string& svg) { return test::XmlParser::Parse(svg); }

void ExpectTitledAndLabelled(const test::XmlNode& root) {
  EXPECT_EQ(root.tag, "svg");
  ASSERT_EQ(root.ByClass("title").size(), 1u);
  EXPECT_FALSE(root.ByClass("title")[0]->text.empty());
  EXPECT_GE(root.ByClass("axis-label").size(), 2u);
  EXPECT_GE(root.ByClass("tick-label").size(), 6u);
}

std::vector<std::string> Texts(const std::vector<const test::XmlNode*>& nodes) {
  std::vector<std::string> out;
  for (const auto* n : nodes) out.push_back(n->AllText());
  return out;
}

TEST(ObstacleExitRow, FirstRowWithEveryObstacleInactive) {
  engine::Trace t;
  t.n_obstacles = 2;
  t.iteration = {0, 1, 2, 3};
  t.obstacle_active = {1, 1, 0, 1, 0, 0, 0, 0};
  EXPECT_EQ(ObstacleExitRow(t), 2);
  t.obstacle_active = {1, 1, 0, 1, 0, 1, 0, 1};
  EXPECT_EQ(ObstacleExitRow(t), -1);
  t.n_obstacles = 0;
  t.obstacle_active.clear();
  EXPECT_EQ(ObstacleExitRow(t), -1);
  EXPECT_EQ(ObstacleExitRow(Existing().trace), Existing().summary.obstacle_exit_iteration);
}

TEST(ArenaSvg, OneTrajectoryCellDiscAndGoalPerRobot) {
  for (const RunData* r : {&Existing(), &Modified(), &Crowded()}) {
    const auto root = Parse(ArenaSvg(r->model, r->trace));
    ExpectTitledAndLabelled(*root);
    const auto n = static_cast<size_t>(r->model.n_robots);
    const auto trajectories = root->ByClass("trajectory");
    ASSERT_EQ(trajectories.size(), n);
    for (size_t i = 0; i < n; ++i) {
      EXPECT_EQ(trajectories[i]->tag, "polyline");
      EXPECT_EQ(trajectories[i]->Attr("stroke"), RobotColour(i));
      EXPECT_EQ(trajectories[i]->Attr("data-robot"), std::to_string(i + 1));
    }
    const auto cells = root->ByClass("voronoi-cell");
    EXPECT_EQ(cells.size(), n);
    for (const auto* c : cells) EXPECT_EQ(c->tag, "polygon");
    EXPECT_EQ(root->ByClass("start").size(), n);
    EXPECT_EQ(root->ByClass("goal").size(), n);
    EXPECT_EQ(root->ByClass("robot-final").size(), n);
    const auto m = static_cast<size_t>(r->model.n_obstacles);
    EXPECT_EQ(root->ByClass("obstacle-path").size(), m);
    EXPECT_EQ(root->ByClass("obstacle-final").size(), m);
    EXPECT_EQ(root->ByClass("bound").size(), 1u);
    EXPECT_EQ(root->ByClass("heat-map").size(), 1u);
    EXPECT_FALSE(root->ByClass("contour").empty());
    EXPECT_GE(root->ByClass("legend-entry").size(), std::min<size_t>(n, 10) + 5);
    EXPECT_EQ(static_cast<int>(root->ByClass("collision").size()), r->summary.total_collisions);
  }
}

TEST(ArenaSvg, FinalDiscsHaveTheTrueRadius) {
  const RunData& r = Existing();
  const auto root = Parse(ArenaSvg(r.model, r.trace));
  const auto discs = root->ByClass("robot-final");
  const auto obstacle = root->ByClass("obstacle-final");
  ASSERT_EQ(discs.size(), 5u);
  ASSERT_EQ(obstacle.size(), 1u);
  // Robot radius 1 and obstacle radius 0.5 at the same scale.
  const double robot = std::stod(discs[0]->Attr("r"));
  EXPECT_NEAR(std::stod(obstacle[0]->Attr("r")), 0.5 * robot, 0.01);
  for (const auto* d : discs) EXPECT_EQ(d->Attr("r"), discs[0]->Attr("r"));
  // The x axis spans the bound: pixels per distance unit = r / 1.
  EXPECT_GT(robot, 20.0);
}

TEST(ArenaSvg, IdsArePrefixedForPagesWithSeveralRuns) {
  const RunData& r = Modified();
  const std::string a = ArenaSvg(r.model, r.trace, {.id = "point-3", .subtitle = ""});
  EXPECT_NE(a.find("id=\"point-3-arena-bound\""), std::string::npos);
  EXPECT_NE(a.find("url(#point-3-arena-bound)"), std::string::npos);
  const std::string b = ArenaSvg(r.model, r.trace, {.id = "a b<c", .subtitle = ""});
  EXPECT_NE(b.find("id=\"a-b-c-arena-bound\""), std::string::npos);
}

TEST(FinalVoronoiCells, PartitionTheBound) {
  for (const RunData* r : {&Modified(), &Crowded()}) {
    const std::vector<Polygon> cells = FinalVoronoiCells(r->model, r->trace);
    ASSERT_EQ(cells.size(), static_cast<size_t>(r->model.n_robots));
    double total = 0.0;
    for (const Polygon& c : cells) {
      if (c.x.empty()) continue;
      total += kernels::SignedArea(Eigen::Map<const Eigen::ArrayXd>(c.x.data(), c.x.size()),
                                   Eigen::Map<const Eigen::ArrayXd>(c.y.data(), c.y.size()));
    }
    EXPECT_NEAR(total, r->model.bound_area, 1e-9 * r->model.bound_area);
  }
}

TEST(DensitySvg, HeatMapContoursAndColourBar) {
  const auto root = Parse(DensitySvg(Modified().model));
  ExpectTitledAndLabelled(*root);
  EXPECT_EQ(root->ByClass("heat-map").size(), 1u);
  EXPECT_EQ(root->ByClass("contour").size(), 4u);
  EXPECT_EQ(root->ByClass("colour-bar").size(), 1u);
  EXPECT_EQ(root->ByClass("density-mean").size(), 1u);
  EXPECT_LE(root->ByClass("heat-map")[0]->ByTag("path").size(), 24u);
}

TEST(DensityGrid, PeaksAtTheMeanAndDrifts) {
  const engine::Model& model = Modified().model;
  const Grid g = DensityGrid(model, 10, 10);
  ASSERT_EQ(g.value.size(), 100u);
  // Mean (5, 5): the four centre cells are the largest, and equal.
  const double centre = g.At(4, 4);
  EXPECT_DOUBLE_EQ(centre, g.At(5, 5));
  for (const double v : g.value) EXPECT_LE(v, centre);
  engine::Scenario s;
  s.density[0].mean_velocity = {0.01, 0.0};
  const engine::Model drifting = engine::Compile(s, engine::Algorithm::kModified);
  const Grid later = DensityGrid(drifting, 10, 10, 200.0);  // mean at (7, 5)
  EXPECT_GT(later.At(6, 4), later.At(4, 4));
}

TEST(PositionErrorSvg, SeriesAxesAndMarkers) {
  const RunData& r = Existing();
  const auto root = Parse(PositionErrorSvg(r.model, r.trace));
  ExpectTitledAndLabelled(*root);
  const auto labels = Texts(root->ByClass("axis-label"));
  EXPECT_EQ(labels[0], "time t = k\u00b7dt (time units)");
  EXPECT_EQ(labels[1], "position error (distance)");
  EXPECT_EQ(root->ByClass("series").size(), 1u);
  const auto exits = root->ByClass("obstacle-exit");
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_NE(exits[0]->AllText().find("k = " + std::to_string(r.summary.obstacle_exit_iteration)),
            std::string::npos);
  ASSERT_TRUE(r.summary.coverage_complete);
  const auto complete = root->ByClass("coverage-complete");
  ASSERT_EQ(complete.size(), 1u);
  EXPECT_NE(complete[0]->AllText().find("k = " + std::to_string(r.summary.completion_iteration)),
            std::string::npos);
  EXPECT_EQ(root->ByClass("epsilon").size(), 1u);
  EXPECT_GE(root->ByClass("legend-entry").size(), 3u);
}

TEST(ObjectiveSvg, SeriesAndExitMarker) {
  const RunData& r = Modified();
  const auto root = Parse(ObjectiveSvg(r.model, r.trace));
  ExpectTitledAndLabelled(*root);
  EXPECT_EQ(root->ByClass("series").size(), 1u);
  EXPECT_EQ(root->ByClass("obstacle-exit").size(), 1u);
  EXPECT_TRUE(root->ByClass("epsilon").empty());
}

TEST(CollisionsSvg, OneCumulativeLinePerRobotEndingAtTheSummaryCount) {
  for (const RunData* r : {&Existing(), &Modified(), &Crowded()}) {
    const auto root = Parse(CollisionsSvg(r->model, r->trace));
    ExpectTitledAndLabelled(*root);
    const auto lines = root->ByClass("collision-series");
    ASSERT_EQ(lines.size(), static_cast<size_t>(r->model.n_robots));
    const auto entries = Texts(root->ByClass("legend-entry"));
    for (size_t i = 0; i < lines.size() && i < 10; ++i) {
      EXPECT_EQ(entries[i], "robot " + std::to_string(i + 1) + " (" +
                                std::to_string(r->summary.collisions[i]) + ")");
    }
    EXPECT_EQ(root->ByClass("note").size(), r->summary.total_collisions == 0 ? 1u : 0u);
  }
}

TEST(CollisionsSvg, WholeTicksForSmallCounts) {
  const RunData& r = Modified();
  const auto root = Parse(CollisionsSvg(r.model, r.trace));
  for (const std::string& t : Texts(root->ByClass("y-axis")[0]->ByClass("tick-label"))) {
    EXPECT_EQ(t.find('.'), std::string::npos) << t;
  }
}

TEST(RunFigures, FiveNamedFiguresDeterministicAndTraceRoundTripExact) {
  const RunData& r = Existing();
  const FigureOptions options{.id = "run", .subtitle = "reference, existing, seed 0"};
  const std::vector<NamedFigure> first = RunFigures(r.model, r.trace, options);
  ASSERT_EQ(first.size(), 5u);
  const std::vector<std::string> names = {"arena", "density", "error", "objective", "collisions"};
  // Another run of the same seed, and the trace read back from its CSV, draw the same bytes.
  const RunData again = RunOf(engine::Scenario{}, engine::Algorithm::kExisting);
  const engine::Trace reread = io::TraceFromCsv(io::TraceToCsv(again.trace), "trace.csv");
  const std::vector<NamedFigure> second = RunFigures(again.model, again.trace, options);
  const std::vector<NamedFigure> third = RunFigures(again.model, reread, options);
  for (size_t f = 0; f < 5; ++f) {
    EXPECT_EQ(first[f].name, names[f]);
    EXPECT_FALSE(first[f].caption.empty());
    EXPECT_NO_THROW(Parse(first[f].svg)) << names[f];
    EXPECT_EQ(first[f].svg, second[f].svg) << names[f];
    EXPECT_EQ(first[f].svg, third[f].svg) << names[f];
    EXPECT_NE(first[f].svg.find("reference, existing, seed 0"), std::string::npos) << names[f];
  }
  // A different seed draws a different arena.
  const RunData other = RunOf(engine::Scenario{}, engine::Algorithm::kExisting, 1);
  EXPECT_NE(ArenaSvg(other.model, other.trace, options), first[0].svg);
}

TEST(RunFigures, ReasonableSizes) {
  const RunData& r = Modified();
  for (const NamedFigure& f : RunFigures(r.model, r.trace)) {
    EXPECT_LT(f.svg.size(), 200u * 1024) << f.name;
  }
}

TEST(CheckTrace, RejectsAMismatchedTrace) {
  const RunData& r = Modified();
  engine::Trace t = r.trace;
  t.n_robots = 4;
  EXPECT_THROW(ArenaSvg(r.model, t), std::invalid_argument);
  engine::Trace empty;
  empty.n_robots = r.model.n_robots;
  empty.n_obstacles = r.model.n_obstacles;
  EXPECT_THROW(CollisionsSvg(r.model, empty), std::invalid_argument);
  t = r.trace;
  t.goal_x.pop_back();
  EXPECT_THROW(PositionErrorSvg(r.model, t), std::invalid_argument);
}

// An independent XML parser agrees that every figure is well-formed SVG.
TEST(RunFigures, PythonXmlParserAcceptsEveryFigure) {
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3 not found: the independent XML check is skipped";
  }
  const std::filesystem::path dir = std::filesystem::path(MRCOV_TEST_TMP) / "python_xml";
  std::filesystem::create_directories(dir);
  std::string files;
  for (const RunData* r : {&Existing(), &Crowded()}) {
    for (const NamedFigure& f : RunFigures(r->model, r->trace)) {
      const std::filesystem::path path =
          dir / (f.name + std::to_string(r->model.n_robots) + ".svg");
      std::ofstream(path, std::ios::binary) << f.svg;
      files += " '" + path.string() + "'";
    }
  }
  const std::string command =
      "python3 -c 'import sys, xml.etree.ElementTree as E\n"
      "for f in sys.argv[1:]:\n"
      "  r = E.parse(f).getroot()\n"
      "  assert r.tag == \"{http://www.w3.org/2000/svg}svg\", f\n'" +
      files;
  EXPECT_EQ(std::system(command.c_str()), 0);
}

}  // namespace
}  // namespace mrcov::plot
