// Voronoi cells by half-plane clipping, and marching-squares contours.

#include "engine/plot/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kernels/partition.h"
#include "kernels/polygon.h"
#include "kernels/samples.h"

namespace mrcov::plot {
namespace {

double Area(const Polygon& p) {
  if (p.x.empty()) return 0.0;
  return kernels::SignedArea(Eigen::Map<const Eigen::ArrayXd>(p.x.data(), p.x.size()),
                             Eigen::Map<const Eigen::ArrayXd>(p.y.data(), p.y.size()));
}

bool Inside(const Polygon& p, double x, double y, double tolerance = 1e-9) {
  const size_t n = p.x.size();
  if (n < 3) return false;
  for (size_t v = 0; v < n; ++v) {
    const size_t w = (v + 1) % n;
    const double cross = (p.x[w] - p.x[v]) * (y - p.y[v]) - (p.y[w] - p.y[v]) * (x - p.x[v]);
    if (cross < -tolerance) return false;
  }
  return true;
}

kernels::ConvexPolygon Square(double size) {
  Eigen::ArrayXd x(4), y(4);
  x << 0, size, size, 0;
  y << 0, 0, size, size;
  return kernels::MakeConvexPolygon(x, y);
}

TEST(ClipByHalfPlane, KeepsTheNegativeSide) {
  const Polygon square{{0, 2, 2, 0}, {0, 0, 2, 2}};
  const Polygon left = ClipByHalfPlane(square, 1, 0, 1);  // x <= 1
  EXPECT_NEAR(Area(left), 2.0, 1e-12);
  for (const double x : left.x) EXPECT_LE(x, 1.0 + 1e-12);
  EXPECT_TRUE(ClipByHalfPlane(square, 1, 0, -1).x.empty());
  EXPECT_NEAR(Area(ClipByHalfPlane(square, 1, 0, 5)), 4.0, 1e-12);
}

TEST(VoronoiCells, TwoSitesSplitTheSquareAtTheBisector) {
  const std::vector<Polygon> cells = VoronoiCells(Square(10), {2, 8}, {5, 5});
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_NEAR(Area(cells[0]), 50.0, 1e-9);
  EXPECT_NEAR(Area(cells[1]), 50.0, 1e-9);
  for (const double x : cells[0].x) EXPECT_LE(x, 5.0 + 1e-12);
}

TEST(VoronoiCells, PartitionTheBoundAndAgreeWithNearestAssignment) {
  const kernels::ConvexPolygon bound = Square(10);
  const std::vector<double> sx = {0.2, 0.4, 0.8, 0.2, 0.7, 5.0, 9.1};
  const std::vector<double> sy = {0.4, 0.5, 0.3, 0.6, 0.65, 5.0, 2.2};
  const std::vector<Polygon> cells = VoronoiCells(bound, sx, sy);
  ASSERT_EQ(cells.size(), sx.size());
  double total = 0.0;
  for (size_t i = 0; i < cells.size(); ++i) {
    total += Area(cells[i]);
    EXPECT_GT(Area(cells[i]), 0.0) << "counter-clockwise and not empty, site " << i;
    EXPECT_TRUE(Inside(cells[i], sx[i], sy[i])) << "site " << i;
  }
  EXPECT_NEAR(total, 100.0, 1e-9);
  // Every grid sample lies in the cell of the robot kernels::AssignNearest gives it.
  const kernels::SamplePoints samples = kernels::GridSamples(bound, 40, 40);
  const Eigen::Map<const Eigen::ArrayXd> rx(sx.data(), sx.size());
  const Eigen::Map<const Eigen::ArrayXd> ry(sy.data(), sy.size());
  Eigen::ArrayXi owner(samples.x.size());
  kernels::AssignNearest(samples.x, samples.y, rx, ry, owner);
  for (Eigen::Index s = 0; s < samples.x.size(); ++s) {
    EXPECT_TRUE(Inside(cells[static_cast<size_t>(owner[s])], samples.x[s], samples.y[s], 1e-7))
        << "sample " << s;
  }
}

TEST(VoronoiCells, CoincidentSitesGoToTheLowestIndex) {
  const std::vector<Polygon> cells = VoronoiCells(Square(4), {1, 1, 3}, {1, 1, 3});
  EXPECT_GT(Area(cells[0]), 0.0);
  EXPECT_TRUE(cells[1].x.empty());
  EXPECT_NEAR(Area(cells[0]) + Area(cells[2]), 16.0, 1e-9);
}

TEST(VoronoiCells, TriangularBound) {
  Eigen::ArrayXd x(3), y(3);
  x << 0, 6, 0;
  y << 0, 0, 6;
  const kernels::ConvexPolygon triangle = kernels::MakeConvexPolygon(x, y);
  const std::vector<Polygon> cells = VoronoiCells(triangle, {1, 3, 1}, {1, 1, 3});
  double total = 0.0;
  for (const Polygon& c : cells) total += Area(c);
  EXPECT_NEAR(total, 18.0, 1e-9);
}

Grid RadialGrid(int n) {
  Grid g;
  g.nx = g.ny = n;
  g.x0 = g.y0 = -1.0;
  g.dx = g.dy = 2.0 / n;
  g.value.resize(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      g.value[static_cast<size_t>(j) * n + i] = std::hypot(g.CentreX(i), g.CentreY(j));
    }
  }
  return g;
}

TEST(ContourSegments, FollowALevelSetOfARadialField) {
  const Grid grid = RadialGrid(50);
  const std::vector<Segment> segments = ContourSegments(grid, 0.5);
  ASSERT_GT(segments.size(), 50u);
  double length = 0.0;
  for (const Segment& s : segments) {
    EXPECT_NEAR(std::hypot(s.x0, s.y0), 0.5, 2e-3);
    EXPECT_NEAR(std::hypot(s.x1, s.y1), 0.5, 2e-3);
    length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  }
  EXPECT_NEAR(length, 2 * M_PI * 0.5, 0.01);
  EXPECT_TRUE(ContourSegments(grid, 5.0).empty());
}

TEST(ContourSegments, ResolvesASaddleAndSkipsNan) {
  Grid g;
  g.nx = g.ny = 2;
  g.value = {1, 0, 0, 1};  // corners (0,0) and (1,1) high
  EXPECT_EQ(ContourSegments(g, 0.5).size(), 2u);
  g.value = {1, 0, std::nan(""), 1};
  EXPECT_TRUE(ContourSegments(g, 0.5).empty());
}

}  // namespace
}  // namespace mrcov::plot
