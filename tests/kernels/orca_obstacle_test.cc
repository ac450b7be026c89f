// ORCA obstacle lines of a convex polygon: which edges give lines, that every velocity the lines
// permit keeps the swept disc out of the polygon over the horizon (on grids of velocities from
// positions all around it), that rejected velocities straight at it do collide, the overlapping
// cases (edge, vertex, centre inside) and the polygon's orientation.

#include "kernels/orca_obstacle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace mrcov::kernels {
namespace {

constexpr double kTau = 5.0;
constexpr double kReach = 0.5;
constexpr double kFar = 1e9;  // a range that keeps every edge

double Violation(const OrcaLine& line, Vec2d v) {
  return line.direction.x * (line.point.y - v.y) - line.direction.y * (line.point.x - v.x);
}

bool Permitted(const std::vector<OrcaLine>& lines, Vec2d v, double tolerance = 0.0) {
  return std::all_of(lines.begin(), lines.end(),
                     [&](const OrcaLine& line) { return Violation(line, v) <= tolerance; });
}

ConvexPolygon Polygon(std::vector<double> x, std::vector<double> y) {
  return MakeConvexPolygon(Eigen::Map<const Eigen::ArrayXd>(x.data(), Eigen::Index(x.size())),
                           Eigen::Map<const Eigen::ArrayXd>(y.data(), Eigen::Index(y.size())));
}

// The square [-1, 1]^2, counter-clockwise from (-1, -1): edge 1 faces +x, edge 2 faces +y.
ConvexPolygon Square() { return Polygon({-1, 1, 1, -1}, {-1, -1, 1, 1}); }
ConvexPolygon Triangle() { return Polygon({-1.5, 2.0, -0.5}, {-1.0, 0.0, 1.5}); }

std::vector<OrcaLine> Lines(const ConvexPolygon& polygon, Vec2d position, Vec2d velocity,
                            double range = kFar) {
  std::vector<OrcaLine> lines;
  AppendPolygonObstacleLines(polygon, {position, velocity, kReach}, kTau, range, 0, lines);
  return lines;
}

// The distance from point q to the segment [a, b].
double PointSegment(Vec2d q, Vec2d a, Vec2d b) {
  const double ex = b.x - a.x;
  const double ey = b.y - a.y;
  const double length2 = ex * ex + ey * ey;
  double s = length2 > 0.0 ? ((q.x - a.x) * ex + (q.y - a.y) * ey) / length2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(q.x - a.x - s * ex, q.y - a.y - s * ey);
}

bool Cross(Vec2d a, Vec2d b, Vec2d c, Vec2d d) {
  auto side = [](Vec2d p, Vec2d q, Vec2d r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  return side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0;
}

// The least distance between the polygon and the robot's centre moving from p at v over
// [0, kTau]: 0 when the path enters it.
double SweptGap(const ConvexPolygon& polygon, Vec2d p, Vec2d v) {
  const Vec2d end{p.x + kTau * v.x, p.y + kTau * v.y};
  if (Contains(polygon, p.x, p.y) || Contains(polygon, end.x, end.y)) return 0.0;
  double gap = std::numeric_limits<double>::infinity();
  const Eigen::Index n = polygon.x.size();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vec2d a{polygon.x[k], polygon.y[k]};
    const Vec2d b{polygon.x[(k + 1) % n], polygon.y[(k + 1) % n]};
    if (Cross(p, end, a, b)) return 0.0;
    gap = std::min({gap, PointSegment(a, p, end), PointSegment(p, a, b), PointSegment(end, a, b)});
  }
  return gap;
}

TEST(OrcaObstacleLines, FarSquareGivesLinesForFacingEdgesOnly) {
  const ConvexPolygon square = Square();
  // Straight in front of edge 1, at rest: that edge's cut-off line alone, parallel to it.
  const std::vector<OrcaLine> lines = Lines(square, {10.0, 0.0}, {0.0, 0.0});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].direction.x, 0.0, 1e-12);
  EXPECT_NEAR(lines[0].direction.y, -1.0, 1e-12);
  // Relative to the robot the edge is at x = -9, the cut-off at (-9 + reach) / tau.
  EXPECT_NEAR(lines[0].point.x, (-9.0 + kReach) / kTau, 1e-12);
  // Facing the corner (1, 1) on its diagonal: the line tangent to the corner's cut-off disc,
  // normal to the diagonal, which covers the other edge meeting there; the back edges add
  // nothing.
  const std::vector<OrcaLine> corner = Lines(square, {8.0, 8.0}, {-0.2, -0.2});
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_NEAR(corner[0].direction.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(corner[0].direction.y, -std::sqrt(0.5), 1e-12);
  // Beyond range: nothing, in front of an edge or a corner.
  EXPECT_TRUE(Lines(square, {10.0, 0.0}, {0.0, 0.0}, 8.9).empty());
  EXPECT_TRUE(Lines(square, {8.0, 8.0}, {0.0, 0.0}, 9.8).empty());
  EXPECT_EQ(Lines(square, {10.0, 0.0}, {0.0, 0.0}, 9.1).size(), 1u);
}

TEST(OrcaObstacleLines, PermittedVelocitiesKeepTheDiscOutOverTheHorizon) {
  // Positions all around each polygon, at several distances, and current velocities towards
  // it, along it and away: every velocity of the grid that the lines permit keeps the centre at
  // least the reach from the polygon over [0, tau].
  for (const ConvexPolygon& polygon : {Square(), Triangle()}) {
    int positions = 0;
    int permitted = 0;
    int rejected = 0;
    for (double distance : {0.8, 1.5, 3.0, 6.0}) {
      for (int a = 0; a < 24; ++a) {
        const double angle = 2.0 * std::numbers::pi * a / 24.0;
        // From the polygon's surface outwards along the angle.
        Vec2d p{std::cos(angle), std::sin(angle)};
        double t = 0.0;
        while (Contains(polygon, t * p.x, t * p.y)) t += 1e-3;
        p = {(t + distance) * p.x, (t + distance) * p.y};
        if (SweptGap(polygon, p, {0.0, 0.0}) <= kReach) continue;  // overlapping already
        ++positions;
        for (const Vec2d current : {Vec2d{-p.x / 4.0, -p.y / 4.0}, Vec2d{0.0, 0.0},
                                    Vec2d{-p.y / 3.0, p.x / 3.0}, Vec2d{p.x / 5.0, p.y / 5.0}}) {
          const std::vector<OrcaLine> lines = Lines(polygon, p, current);
          for (int ix = -40; ix <= 40; ++ix) {
            for (int iy = -40; iy <= 40; ++iy) {
              const Vec2d v{0.05 * ix, 0.05 * iy};
              if (Permitted(lines, v)) {
                ++permitted;
                EXPECT_GE(SweptGap(polygon, p, v), kReach - 1e-9)
                    << "from (" << p.x << ", " << p.y << ") at (" << v.x << ", " << v.y << ")";
              } else {
                ++rejected;
              }
            }
          }
        }
      }
    }
    EXPECT_GT(positions, 80);
    EXPECT_GT(permitted, 0);
    EXPECT_GT(rejected, 0);
  }
}

TEST(OrcaObstacleLines, RejectedVelocitiesStraightAtThePolygonCollide) {
  // In front of an edge, heading for its middle at the current velocity: the velocity is
  // nearest the cut-off segment, whose line is exact on that ray, so the lines reject exactly
  // the speeds that bring the centre within the reach of the polygon over the horizon (none
  // slower), from straight in front and from a little to either side.
  for (const ConvexPolygon& polygon : {Square(), Triangle()}) {
    const Eigen::Index n = polygon.x.size();
    for (Eigen::Index e = 0; e < n; ++e) {
      for (double offset : {-0.3, 0.0, 0.3}) {
        const double mx = 0.5 * (polygon.x[e] + polygon.x[(e + 1) % n]);
        const double my = 0.5 * (polygon.y[e] + polygon.y[(e + 1) % n]);
        // Along the edge's outward normal, shifted along the edge by `offset`.
        const Vec2d p{mx - 4.0 * polygon.normal_x[e] - offset * polygon.normal_y[e],
                      my - 4.0 * polygon.normal_y[e] + offset * polygon.normal_x[e]};
        const Vec2d unit{polygon.normal_x[e], polygon.normal_y[e]};
        const std::vector<OrcaLine> lines = Lines(polygon, p, {0.3 * unit.x, 0.3 * unit.y});
        int rejected = 0;
        for (int k = 0; k <= 100; ++k) {
          const double speed = 0.02 * k;
          const Vec2d v{speed * unit.x, speed * unit.y};
          const bool collides = SweptGap(polygon, p, v) < kReach - 1e-9;
          if (Permitted(lines, v)) {
            EXPECT_FALSE(collides) << "edge " << e << " speed " << speed;
          } else {
            ++rejected;
            EXPECT_LT(SweptGap(polygon, p, v), kReach + 1e-9)
                << "edge " << e << " offset " << offset << " speed " << speed;
          }
        }
        EXPECT_GT(rejected, 0);
      }
    }
  }
}

TEST(OrcaObstacleLines, OverlappingAnEdgePermitsOnlyLeavingIt) {
  // The centre 0.3 from edge 1, within the reach: its line first, through the zero velocity
  // along -y (vx >= 0 permitted); the edges on either side add their own lines after it.
  const std::vector<OrcaLine> lines = Lines(Square(), {1.3, 0.2}, {-0.5, 0.0});
  ASSERT_GE(lines.size(), 1u);
  EXPECT_EQ(lines[0].point.x, 0.0);
  EXPECT_EQ(lines[0].point.y, 0.0);
  EXPECT_NEAR(lines[0].direction.x, 0.0, 1e-12);
  EXPECT_NEAR(lines[0].direction.y, -1.0, 1e-12);
  EXPECT_TRUE(Permitted(lines, {0.5, 0.0}));
  EXPECT_TRUE(Permitted(lines, {1.0, 0.0}));
  EXPECT_FALSE(Permitted(lines, {-0.01, 0.0}));
}

TEST(OrcaObstacleLines, OverlappingAVertexPermitsOnlyLeavingIt) {
  // The centre 0.28 from the corner (1, 1): one line, normal to the corner's direction, through
  // the zero velocity; the edge ending there leaves it to the edge starting there.
  const std::vector<OrcaLine> lines = Lines(Square(), {1.2, 1.2}, {0.0, 0.0});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(Violation(lines[0], {0.0, 0.0}), 0.0, 1e-15);
  EXPECT_TRUE(Permitted(lines, {1.0, 1.0}));
  EXPECT_TRUE(Permitted(lines, {1.0, -1.0}));  // along the tangent at the corner
  EXPECT_FALSE(Permitted(lines, {-0.1, -0.1}));
}

TEST(OrcaObstacleLines, NearAVertexTheLinesAllowPassingTheCorner) {
  // Passing the corner (1, 1) diagonally from (2.2, 0.2): a velocity along +y clears it by more
  // than the reach, and is permitted; the supporting line at the nearest surface point (on edge
  // 1, x = 1) would forbid nothing here, but one step further round would. Heading into the
  // corner is rejected.
  const Vec2d p{1.0 + kReach + 0.1, -3.0};
  const std::vector<OrcaLine> lines = Lines(Square(), p, {0.0, 1.0});
  EXPECT_TRUE(Permitted(lines, {0.0, 1.0}));
  EXPECT_GE(SweptGap(Square(), p, {0.0, 1.0}), kReach);
  EXPECT_FALSE(Permitted(lines, {-0.3, 0.6}));
  EXPECT_LT(SweptGap(Square(), p, {-0.3, 0.6}), kReach);
}

TEST(OrcaObstacleLines, InsideTheLinePointsOutThroughTheNearestEdge) {
  // Centre inside, nearest edge 1 (x = 1): one line, permitting only velocities with vx >= 0.
  const std::vector<OrcaLine> inside = Lines(Square(), {0.6, 0.1}, {0.0, 0.0});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_TRUE(Permitted(inside, {0.5, 0.0}));
  EXPECT_FALSE(Permitted(inside, {-0.1, 0.0}));
  // Outside on the same side: towards the polygon rejected, away permitted.
  const std::vector<OrcaLine> outside = Lines(Square(), {3.0, 0.1}, {0.0, 0.0});
  EXPECT_TRUE(Permitted(outside, {0.5, 0.0}));
  EXPECT_FALSE(Permitted(outside, {-1.0, 0.0}));
}

TEST(OrcaObstacleLines, OrientationOfTheInputDoesNotMatter) {
  // Given clockwise, MakeConvexPolygon stores the square counter-clockwise: the same lines.
  const ConvexPolygon clockwise = Polygon({-1, -1, 1, 1}, {-1, 1, 1, -1});
  for (const Vec2d p : {Vec2d{3.0, 0.5}, Vec2d{-2.0, 2.5}, Vec2d{1.2, -1.3}}) {
    const std::vector<OrcaLine> a = Lines(Square(), p, {0.1, -0.2});
    const std::vector<OrcaLine> b = Lines(clockwise, p, {0.1, -0.2});
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k].point.x, b[k].point.x, 1e-12);
      EXPECT_NEAR(a[k].point.y, b[k].point.y, 1e-12);
      EXPECT_NEAR(a[k].direction.x, b[k].direction.x, 1e-12);
      EXPECT_NEAR(a[k].direction.y, b[k].direction.y, 1e-12);
    }
  }
}

TEST(OrcaObstacleLines, VelocityAtAVertexCutOffCentreGivesFiniteLines) {
  // RVO2 normalises the velocity's offset from a vertex's cut-off centre when the velocity is
  // nearest that end's disc, which would divide by zero at the centre itself. The offset is
  // exactly zero only there, where the cut-off and leg projections are exactly zero too and that
  // branch is not taken; a last-bit offset normalises finely. From positions all round the square
  // and triangle, the velocity at each vertex's cut-off centre (the vertex, relative, over the
  // horizon) gets finite lines.
  for (const ConvexPolygon& polygon : {Square(), Triangle()}) {
    for (int a = 0; a < 72; ++a) {
      const double angle = 2.0 * std::numbers::pi * a / 72.0;
      for (const double distance : {1.8, 3.0, 12.0}) {
        const Vec2d p{distance * std::cos(angle), distance * std::sin(angle)};
        if (Contains(polygon, p.x, p.y)) continue;
        for (Eigen::Index v = 0; v < polygon.x.size(); ++v) {
          // As the lines compute it, and rounded differently: a last-bit offset either way.
          const Vec2d relative{polygon.x[v] - p.x, polygon.y[v] - p.y};
          for (const Vec2d centre : {Vec2d{(1.0 / kTau) * relative.x, (1.0 / kTau) * relative.y},
                                     Vec2d{relative.x / kTau, relative.y / kTau}}) {
            for (const OrcaLine& line : Lines(polygon, p, centre)) {
              ASSERT_TRUE(std::isfinite(line.point.x) && std::isfinite(line.point.y) &&
                          std::isfinite(line.direction.x) && std::isfinite(line.direction.y))
                  << "at (" << p.x << ", " << p.y << "), vertex " << v;
            }
          }
        }
      }
    }
  }
}

TEST(OrcaObstacleLines, EarlierLinesCoverLaterEdgesAndNothingIsAllocated) {
  // A line already forbidding both ends of edge 1's cut-off (x = -1.8 relative, with 0.1 to
  // spare): counted, edge 1 adds nothing; from after it, edge 1 adds its line.
  std::vector<OrcaLine> lines;
  lines.reserve(8);
  lines.push_back({{-0.5, 0.0}, {0.0, 1.0}});   // permits vx <= -0.5: covers nothing
  lines.push_back({{-1.5, 0.0}, {0.0, -1.0}});  // permits vx >= -1.5: forbids the cut-off
  const OrcaLine* data = lines.data();
  EXPECT_EQ(
      AppendPolygonObstacleLines(Square(), {{10.0, 0.0}, {0.0, 0.0}, kReach}, kTau, kFar, 0, lines),
      0u);
  EXPECT_EQ(
      AppendPolygonObstacleLines(Square(), {{10.0, 0.0}, {0.0, 0.0}, kReach}, kTau, kFar, 2, lines),
      1u);
  EXPECT_EQ(lines.data(), data);
}

}  // namespace
}  // namespace mrcov::kernels
