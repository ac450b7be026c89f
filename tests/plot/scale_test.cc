// Scales, ticks and palettes.

#include "engine/plot/scale.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/plot/palette.h"

namespace mrcov::plot {
namespace {

TEST(LinearScale, MapsDomainOntoRange) {
  const LinearScale s{{0, 10}, {100, 300}};
  EXPECT_DOUBLE_EQ(s(0), 100);
  EXPECT_DOUBLE_EQ(s(5), 200);
  EXPECT_DOUBLE_EQ(s(10), 300);
  EXPECT_DOUBLE_EQ(s.Slope(), 20);
}

TEST(LinearScale, RunsBackwardsForScreenY) {
  const LinearScale s{{0, 1}, {400, 100}};
  EXPECT_DOUBLE_EQ(s(0), 400);
  EXPECT_DOUBLE_EQ(s(1), 100);
  EXPECT_DOUBLE_EQ(s.Slope(), -300);
}

TEST(LinearScale, ZeroWidthDomainMapsToTheMiddle) {
  const LinearScale s{{2, 2}, {0, 100}};
  EXPECT_DOUBLE_EQ(s(2), 50);
  EXPECT_DOUBLE_EQ(s(7), 50);
}

TEST(NiceStep, OneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceStep(10, 5), 2);
  EXPECT_DOUBLE_EQ(NiceStep(500, 6), 100);
  EXPECT_DOUBLE_EQ(NiceStep(3, 6), 0.5);
  EXPECT_DOUBLE_EQ(NiceStep(0.07, 6), 0.01);
  EXPECT_DOUBLE_EQ(NiceStep(0, 6), 1);
}

TEST(NiceTicks, MultiplesOfTheStepInsideTheInterval) {
  const std::vector<double> ticks = NiceTicks({0, 10}, 5);
  EXPECT_EQ(ticks, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> inner = NiceTicks({-0.3, 2.7}, 6);
  EXPECT_EQ(inner, (std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5}));
  EXPECT_EQ(NiceTicks({3, 3}, 5), (std::vector<double>{3}));
}

TEST(NiceTicks, NoNegativeZeroFromRounding) {
  for (const double t : NiceTicks({-1, 1}, 4)) {
    if (t == 0.0) {
      EXPECT_FALSE(std::signbit(t));
    }
  }
}

TEST(NiceInterval, WidensToStepMultiples) {
  const Interval i = NiceInterval({0.2, 9.3}, 5);
  EXPECT_DOUBLE_EQ(i.min, 0);
  EXPECT_DOUBLE_EQ(i.max, 10);
  const Interval degenerate = NiceInterval({4, 4}, 5);
  EXPECT_LT(degenerate.min, 4);
  EXPECT_GT(degenerate.max, 4);
}

TEST(DecimalsForStep, EnoughForEveryMultiple) {
  EXPECT_EQ(DecimalsForStep(100), 0);
  EXPECT_EQ(DecimalsForStep(1), 0);
  EXPECT_EQ(DecimalsForStep(0.5), 1);
  EXPECT_EQ(DecimalsForStep(0.2), 1);
  EXPECT_EQ(DecimalsForStep(0.01), 2);
  EXPECT_EQ(DecimalsForStep(0.005), 3);
}

TEST(Palette, RobotsUseTheReportsTable42ColoursThenCycle) {
  EXPECT_EQ(RobotColour(0), "#00ffff");  // cyan
  EXPECT_EQ(RobotColour(1), "#ff0000");  // red
  EXPECT_EQ(RobotColour(2), "#00ff00");  // green
  EXPECT_EQ(RobotColour(3), "#ffff00");  // yellow
  EXPECT_EQ(RobotColour(4), "#ff00ff");  // magenta
  EXPECT_EQ(RobotColour(5), RobotColour(0));
}

TEST(Palette, SeriesUseOkabeItoWithoutItsYellow) {
  EXPECT_EQ(SeriesColour(0), "#e69f00");
  EXPECT_EQ(SeriesColour(1), "#56b4e9");
  for (size_t i = 0; i < 20; ++i) EXPECT_NE(SeriesColour(i), "#f0e442");
  EXPECT_EQ(SeriesColour(7), SeriesColour(0));
}

TEST(ColourRamp, InterpolatesBetweenStops) {
  const ColourRamp ramp{{{0, 0, 0}, {200, 100, 50}}};
  EXPECT_EQ(HexColour(ramp.At(0)), "#000000");
  EXPECT_EQ(HexColour(ramp.At(1)), "#c86432");
  EXPECT_EQ(HexColour(ramp.At(0.5)), "#643219");
  EXPECT_EQ(HexColour(ramp.At(-3)), "#000000");
  EXPECT_EQ(HexColour(ramp.At(7)), "#c86432");
  EXPECT_EQ(HexColour(ViridisRamp().At(0)), "#440154");
  EXPECT_EQ(HexColour(ViridisRamp().At(1)), "#fde725");
}

}  // namespace
}  // namespace mrcov::plot
