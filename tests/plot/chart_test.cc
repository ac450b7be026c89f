// Chart pieces: frames, axes, legends, marks, heat maps.

#include "engine/plot/chart.h"

#include <gtest/gtest.h>

#include "tests/plot/xml.h"

namespace mrcov::plot {
namespace {

std::unique_ptr<test::XmlNode> Parsed(const Element& e) {
  Element svg = SvgRoot(400, 300);
  svg.Add(e);
  return test::XmlParser::Parse(svg.ToString());
}

TEST(Frame, MapsDataIntoTheAreaWithYUp) {
  const Frame f = MakeFrame({.left = 10, .top = 20, .width = 100, .height = 50}, {0, 10}, {0, 5});
  EXPECT_DOUBLE_EQ(f.X(0), 10);
  EXPECT_DOUBLE_EQ(f.X(10), 110);
  EXPECT_DOUBLE_EQ(f.Y(0), 70);
  EXPECT_DOUBLE_EQ(f.Y(5), 20);
}

TEST(Frame, EqualAspectKeepsUnitsSquareAndCentres) {
  const Frame f =
      MakeEqualAspectFrame({.left = 0, .top = 0, .width = 200, .height = 100}, {0, 10}, {0, 10});
  EXPECT_DOUBLE_EQ(f.x.Slope(), -f.y.Slope());
  EXPECT_DOUBLE_EQ(f.area.width, 100);
  EXPECT_DOUBLE_EQ(f.area.left, 50);
}

TEST(Axes, TicksLabelsAndAxisTitles) {
  const Frame f = MakeFrame({.left = 50, .top = 20, .width = 300, .height = 200}, {0, 500}, {0, 3});
  AxisDef x;
  x.label = "time (time units)";
  AxisDef y;
  y.label = "position error (distance)";
  const auto root = Parsed(Axes(f, x, y));
  const auto labels = root->ByClass("axis-label");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0]->text, "time (time units)");
  EXPECT_EQ(labels[1]->text, "position error (distance)");
  std::vector<std::string> ticks;
  for (const auto* t : root->ByClass("tick-label")) ticks.push_back(t->text);
  EXPECT_EQ(ticks, (std::vector<std::string>{"0", "100", "200", "300", "400", "500", "0", "0.5",
                                             "1", "1.5", "2", "2.5", "3"}));
  EXPECT_EQ(root->ByClass("x-axis").size(), 1u);
  EXPECT_EQ(root->ByClass("y-axis").size(), 1u);
}

TEST(Legend, OneEntryPerItem) {
  const auto root = Parsed(Legend({{"robot 1", "#00ffff", Symbol::kLine},
                                   {"goal", "#000000", Symbol::kCross},
                                   {"start", "#000000", Symbol::kSquare}},
                                  10, 10));
  const auto entries = root->ByClass("legend-entry");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[1]->AllText(), "goal");
}

TEST(Title, TitleAndSubtitle) {
  const auto root = Parsed(Title("Arena & cells", 200, 20, "seed 0"));
  EXPECT_EQ(root->ByClass("title")[0]->text, "Arena & cells");
  EXPECT_EQ(root->ByClass("subtitle")[0]->text, "seed 0");
  EXPECT_TRUE(Parsed(Title("x", 1, 1))->ByClass("subtitle").empty());
}

TEST(Simplify, DropsCollinearPointsWithinTolerance) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 4, 4};
  const std::vector<double> y = {0, 0, 0.01, 0, 0, 1, 2};
  EXPECT_EQ(Simplify(x, y, 0.05), (std::vector<size_t>{0, 4, 6}));
  EXPECT_EQ(Simplify(x, y, 0.001).size(), 6u);  // the middle of the vertical run still goes
  EXPECT_EQ(Simplify({1}, {2}, 0.1), (std::vector<size_t>{0}));
}

TEST(Polyline, SkipsNonFinitePointsAndKeepsEnds) {
  const Frame f = MakeFrame({.left = 0, .top = 0, .width = 100, .height = 100}, {0, 10}, {0, 10});
  const Element line = Polyline(f, {0, 5, std::nan(""), 10}, {0, 5, 1, 10}, Stroke{});
  EXPECT_EQ(line.Get("points"), "0,100 100,0");
}

TEST(ErrorBar, OnePathWithCaps) {
  const Frame f = MakeFrame({.left = 0, .top = 0, .width = 100, .height = 100}, {0, 10}, {0, 10});
  const Element bar = ErrorBar(f, 5, 2, 8, 6, "#0072b2");
  EXPECT_EQ(bar.Get("class"), "error-bar");
  EXPECT_EQ(bar.Get("d"), "M50 80L50 20M47 20h6M47 80h6");
}

TEST(Marker, EverySymbolIsWellFormed) {
  Element g("g");
  for (const Symbol s : {Symbol::kLine, Symbol::kDashedLine, Symbol::kDisc, Symbol::kRing,
                         Symbol::kCross, Symbol::kSquare, Symbol::kDiamond, Symbol::kSwatch}) {
    g.Add(Marker(s, 10, 10, 8, "#123456"));
  }
  EXPECT_EQ(Parsed(g)->children[0]->children.size(), 8u);
}

TEST(HeatMap, OnePathPerBandAndNanCellsLeftOut) {
  Grid grid;
  grid.nx = 4;
  grid.ny = 2;
  grid.x0 = 0;
  grid.y0 = 0;
  grid.dx = grid.dy = 1;
  grid.value = {0, 0, 1, std::nan(""), 0, 0.4, 0.9, 1};
  const Frame f = MakeFrame({.left = 0, .top = 0, .width = 40, .height = 20}, {0, 4}, {0, 2});
  const auto root = Parsed(HeatMap(f, grid, ViridisRamp(), {0, 1}, 2));
  const auto heat = root->ByClass("heat-map");
  ASSERT_EQ(heat.size(), 1u);
  const auto paths = heat[0]->ByTag("path");
  ASSERT_EQ(paths.size(), 2u);  // two bands
  // Low band: (0..2, row 0) and (0..2, row 1) runs; high band: (2..3, row 0), (2..4, row 1).
  EXPECT_EQ(paths[0]->Attr("d"), "M0 10h20v10h-20zM0 0h20v10h-20z");
  EXPECT_EQ(paths[1]->Attr("d"), "M20 10h10v10h-10zM20 0h20v10h-20z");
}

TEST(ColourBar, SwatchesTicksAndLabel) {
  const auto root = Parsed(ColourBar({.left = 10, .top = 10, .width = 10, .height = 100},
                                     ViridisRamp(), {0, 0.04}, 8, "density"));
  EXPECT_EQ(root->ByClass("colour-bar").size(), 1u);
  EXPECT_EQ(root->ByClass("axis-label")[0]->text, "density");
  EXPECT_GE(root->ByClass("tick-label").size(), 3u);
  EXPECT_EQ(root->ByTag("rect").size(), 9u);  // 8 swatches and the frame
}

}  // namespace
}  // namespace mrcov::plot
