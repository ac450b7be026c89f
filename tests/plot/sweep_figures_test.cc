// The sweep figures: every SVG parses as XML, one error bar per (point, algorithm) in each
// metric-against-axis figure, one histogram panel per (point, algorithm), a bar per robot per
// column, categorical axes labelled by their values, and deterministic bytes.

#include "engine/plot/sweep_figures.h"

#include <gtest/gtest.h>

#include "tests/plot/xml.h"

namespace mrcov::plot {
namespace {

// A synthetic sweep: `values` of one axis (none when empty), two algorithms, three robots.
SweepData Synthetic(const std::vector<std::string>& values) {
  SweepData d;
  d.study = "synthetic";
  d.algorithms = {"existing", "modified"};
  d.seed_count = 10;
  const size_t n_points = values.empty() ? 1 : values.size();
  if (!values.empty()) d.axes = {"obstacles[0].aggressiveness"};
  for (size_t p = 0; p < n_points; ++p) {
    if (values.empty()) {
      d.point_labels.push_back("reference");
      d.axis_values.push_back({});
    } else {
      d.point_labels.push_back("aggressiveness=" + values[p]);
      d.axis_values.push_back({values[p]});
    }
    for (size_t a = 0; a < 2; ++a) {
      SweepCell cell;
      cell.point = p;
      cell.algorithm = a;
      cell.n_robots = 3;
      cell.runs = 10;
      const double base = 1.0 + static_cast<double>(p) + 3.0 * static_cast<double>(a);
      for (int i = 0; i < 3; ++i) {
        cell.metrics.push_back({.name = "collisions",
                                .robot = i,
                                .n = 10,
                                .mean = base + i,
                                .ci_low = base + i - 0.5,
                                .ci_high = base + i + 0.5});
      }
      cell.metrics.push_back({.name = "total_collisions",
                              .n = 10,
                              .mean = 3 * base,
                              .ci_low = 3 * base - 1,
                              .ci_high = 3 * base + 1,
                              .any_fraction = 0.7,
                              .any_low = 0.35,
                              .any_high = 0.93});
      for (const char* name :
           {"min_separation", "path_length", "final_position_error", "completion_iteration"}) {
        cell.metrics.push_back(
            {.name = name, .n = 10, .mean = base, .ci_low = base - 0.2, .ci_high = base + 0.2});
      }
      cell.collision_histogram = {{0, 3}, {2, 4}, {static_cast<int>(5 + p), 3}};
      d.cells.push_back(std::move(cell));
    }
  }
  return d;
}

TEST(SweepFigures, MetricAgainstANumericAxisHasOneErrorBarPerPointAndAlgorithm) {
  const SweepData d = Synthetic({"1", "5", "9"});
  for (const SweepMetric& metric : KeyMetrics()) {
    const auto svg = test::XmlParser::Parse(MetricAgainstAxisSvg(d, metric, 0));
    EXPECT_EQ(svg->tag, "svg");
    EXPECT_EQ(svg->ByClass("error-bar").size(), 3u * 2u) << metric.name;
    EXPECT_EQ(svg->ByClass("marker").size(), 3u * 2u) << metric.name;
    EXPECT_EQ(svg->ByClass("series").size(), 2u);
    EXPECT_EQ(svg->ByClass("legend-entry").size(), 2u);
    EXPECT_EQ(svg->ByClass("title").size(), 1u);
    EXPECT_EQ(svg->ByClass("axis-label").size(), 2u);
    std::vector<std::string> ticks;
    for (const auto* t : svg->ByClass("x-axis")[0]->ByClass("tick-label"))
      ticks.push_back(t->AllText());
    EXPECT_EQ(ticks, (std::vector<std::string>{"1", "5", "9"}));
  }
}

TEST(SweepFigures, NonNumericAxisValuesAreLabelledCategories) {
  const SweepData d = Synthetic({"[1,4]", "[2,3]"});
  const auto svg = test::XmlParser::Parse(MetricAgainstAxisSvg(d, KeyMetrics()[0], 0));
  EXPECT_EQ(svg->ByClass("error-bar").size(), 2u * 2u);
  std::vector<std::string> ticks;
  for (const auto* t : svg->ByClass("x-axis")[0]->ByClass("tick-label"))
    ticks.push_back(t->AllText());
  EXPECT_EQ(ticks, (std::vector<std::string>{"[1,4]", "[2,3]"}));
}

TEST(SweepFigures, AStudyWithoutAxesIsOneCategory) {
  const SweepData d = Synthetic({});
  const std::vector<NamedFigure> figures = SweepFigures(d);
  ASSERT_EQ(figures.size(), KeyMetrics().size() + 2);
  EXPECT_EQ(figures[0].name, "total_collisions");
  const auto svg = test::XmlParser::Parse(figures[0].svg);
  EXPECT_EQ(svg->ByClass("error-bar").size(), 2u);
  EXPECT_EQ(svg->ByClass("x-axis")[0]->ByClass("tick-label").size(), 1u);
}

TEST(SweepFigures, HistogramPanelPerPointAndAlgorithm) {
  const SweepData d = Synthetic({"1", "5", "9"});
  const auto svg = test::XmlParser::Parse(CollisionHistogramsSvg(d));
  const auto panels = svg->ByClass("histogram");
  ASSERT_EQ(panels.size(), 3u * 2u);
  for (const auto* panel : panels) {
    EXPECT_EQ(panel->ByClass("histogram-bar").size(), 3u);  // values 0, 2 and 5 + p
  }
  EXPECT_EQ(panels[5]->Attr("data-point"), "2");
  EXPECT_EQ(panels[5]->Attr("data-algorithm"), "modified");
}

TEST(SweepFigures, ManyValuesAreBinned) {
  SweepData d = Synthetic({"1"});
  d.cells[0].collision_histogram.clear();
  for (int v = 0; v < 400; v += 3) d.cells[0].collision_histogram.push_back({v, 1});
  const auto svg = test::XmlParser::Parse(CollisionHistogramsSvg(d));
  EXPECT_LE(svg->ByClass("histogram")[0]->ByClass("histogram-bar").size(), 40u);
}

TEST(SweepFigures, BarsPerRobotPerColumn) {
  const SweepData d = Synthetic({"1", "5"});
  const auto svg = test::XmlParser::Parse(CollisionsPerRobotSvg(d));
  EXPECT_EQ(svg->ByClass("robot-bar").size(), 2u * 2u * 3u);
  EXPECT_EQ(svg->ByClass("error-bar").size(), 2u * 2u * 3u);
  EXPECT_EQ(svg->ByClass("legend-entry").size(), 3u);
}

TEST(SweepFigures, CellsWithoutValuesDrawNoBar) {
  SweepData d = Synthetic({"1", "5"});
  for (CellMetric& m : d.cells[1].metrics) {
    if (m.name == "completion_iteration") m = {.name = m.name, .n = 0};
  }
  const auto svg = test::XmlParser::Parse(MetricAgainstAxisSvg(d, KeyMetrics()[5], 0));
  EXPECT_EQ(svg->ByClass("error-bar").size(), 3u);
}

TEST(SweepFigures, Deterministic) {
  const std::vector<NamedFigure> a = SweepFigures(Synthetic({"1", "5", "9"}));
  const std::vector<NamedFigure> b = SweepFigures(Synthetic({"1", "5", "9"}));
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].name, b[f].name);
    EXPECT_EQ(a[f].svg, b[f].svg) << a[f].name;
    EXPECT_NO_THROW(test::XmlParser::Parse(a[f].svg)) << a[f].name;
  }
}

}  // namespace
}  // namespace mrcov::plot
