// Convex polygon geometry: convexity, containment, projection, orientation.

#include "kernels/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

struct Vertices {
  Eigen::ArrayXd x, y;
};

Vertices Make(std::initializer_list<std::pair<double, double>> points) {
  Vertices v;
  v.x.resize(static_cast<Eigen::Index>(points.size()));
  v.y.resize(static_cast<Eigen::Index>(points.size()));
  Eigen::Index i = 0;
  for (const auto& [px, py] : points) {
    v.x[i] = px;
    v.y[i] = py;
    ++i;
  }
  return v;
}

Vertices Reversed(const Vertices& v) { return {v.x.reverse(), v.y.reverse()}; }

bool Convex(const Vertices& v) { return IsStrictlyConvex(v.x, v.y); }
ConvexPolygon Polygon(const Vertices& v) { return MakeConvexPolygon(v.x, v.y); }

// The reference bound of Table 4.1, given clockwise as in the report.
const Vertices kSquareClockwise = Make({{0, 0}, {0, 10}, {10, 10}, {10, 0}});
const Vertices kTriangle = Make({{0, 0}, {4, 0}, {0, 4}});

TEST(SignedArea, ShoelaceWithOrientation) {
  EXPECT_EQ(SignedArea(kSquareClockwise.x, kSquareClockwise.y), -100.0);
  const Vertices ccw = Reversed(kSquareClockwise);
  EXPECT_EQ(SignedArea(ccw.x, ccw.y), 100.0);
  EXPECT_EQ(SignedArea(kTriangle.x, kTriangle.y), 8.0);
}

TEST(IsStrictlyConvex, AcceptsConvexPolygonsInBothOrientations) {
  EXPECT_TRUE(Convex(kSquareClockwise));
  EXPECT_TRUE(Convex(Reversed(kSquareClockwise)));
  EXPECT_TRUE(Convex(kTriangle));
  EXPECT_TRUE(Convex(Reversed(kTriangle)));
  // A regular hexagon, small and far from the origin: the test must not depend on units.
  Vertices hexagon;
  hexagon.x.resize(6);
  hexagon.y.resize(6);
  for (int k = 0; k < 6; ++k) {
    hexagon.x[k] = 1e3 + 1e-3 * std::cos(k * M_PI / 3);
    hexagon.y[k] = -1e3 + 1e-3 * std::sin(k * M_PI / 3);
  }
  EXPECT_TRUE(Convex(hexagon));
}

// Many vertices each turn a little: a circle of 1e5 turns by 6e-5 radians at each corner, and
// its corners' areas are far below any tolerance relative to the whole polygon's size.
TEST(IsStrictlyConvex, AcceptsCirclesOfManyVertices) {
  for (const int n : {1000, 100000, 1000000}) {
    for (const double radius : {1e-3, 1.0, 1e3}) {
      Vertices circle;
      circle.x.resize(n);
      circle.y.resize(n);
      for (int k = 0; k < n; ++k) {
        circle.x[k] = 10 + radius * std::cos(2 * M_PI * k / n);
        circle.y[k] = radius * std::sin(2 * M_PI * k / n);
      }
      EXPECT_TRUE(Convex(circle)) << n << " vertices, radius " << radius;
      EXPECT_TRUE(Convex(Reversed(circle))) << n << " vertices, radius " << radius;
      // One vertex pushed in beyond the chord of its neighbours (three times as far) is a dent.
      const double sagitta = radius * (1 - std::cos(2 * M_PI / n));
      circle.x[n / 3] -= (circle.x[n / 3] - 10) * 3 * sagitta / radius;
      circle.y[n / 3] -= circle.y[n / 3] * 3 * sagitta / radius;
      EXPECT_FALSE(Convex(circle)) << n << " vertices, radius " << radius;
    }
  }
}

TEST(IsStrictlyConvex, RejectsNonConvex) {
  // A square with one corner pushed in.
  EXPECT_FALSE(Convex(Make({{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}})));
  EXPECT_FALSE(Convex(Make({{0, 0}, {10, 0}, {10, 10}, {5, 5}, {0, 10}})));
}

TEST(IsStrictlyConvex, RejectsStar) {
  // A pentagram: every corner turns the same way, but the boundary winds round twice.
  Vertices star;
  star.x.resize(5);
  star.y.resize(5);
  for (int k = 0; k < 5; ++k) {
    const double angle = M_PI / 2 + 2 * M_PI * (2 * k % 5) / 5;
    star.x[k] = std::cos(angle);
    star.y[k] = std::sin(angle);
  }
  EXPECT_FALSE(Convex(star));
  EXPECT_FALSE(Convex(Reversed(star)));
}

TEST(IsStrictlyConvex, RejectsCollinearVertices) {
  EXPECT_FALSE(Convex(Make({{0, 0}, {5, 5}, {10, 10}})));
  // A square with an extra vertex in the middle of an edge: a zero-area corner.
  EXPECT_FALSE(Convex(Make({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}})));
}

TEST(IsStrictlyConvex, RejectsRepeatedVertex) {
  EXPECT_FALSE(Convex(Make({{0, 0}, {10, 0}, {10, 0}, {10, 10}, {0, 10}})));
  // The first vertex repeated at the end, as a closed-ring format would write it.
  EXPECT_FALSE(Convex(Make({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}})));
}

TEST(IsStrictlyConvex, RejectsFewerThanThreeVertices) {
  EXPECT_FALSE(Convex(Make({})));
  EXPECT_FALSE(Convex(Make({{1, 1}})));
  EXPECT_FALSE(Convex(Make({{0, 0}, {10, 10}})));
}

TEST(IsStrictlyConvex, RejectsAllPointsEqual) {
  EXPECT_FALSE(Convex(Make({{2, 2}, {2, 2}, {2, 2}})));
}

// Clockwise and counter-clockwise input describe the same polygon: both come out
// counter-clockwise with the same vertices, edges and half-planes, up to a cyclic rotation.
TEST(MakeConvexPolygon, OrientationOfInputDoesNotMatter) {
  for (const Vertices& v : {kSquareClockwise, kTriangle}) {
    const ConvexPolygon a = Polygon(v);
    const ConvexPolygon b = Polygon(Reversed(v));
    const Eigen::Index n = a.x.size();
    ASSERT_EQ(b.x.size(), n);
    EXPECT_GT(SignedArea(a.x, a.y), 0.0);
    EXPECT_GT(SignedArea(b.x, b.y), 0.0);
    Eigen::Index shift = 0;
    while (shift < n && !(b.x[shift] == a.x[0] && b.y[shift] == a.y[0])) ++shift;
    ASSERT_LT(shift, n) << "vertex 0 of one polygon is missing from the other";
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index j = (i + shift) % n;
      EXPECT_EQ(a.x[i], b.x[j]);
      EXPECT_EQ(a.y[i], b.y[j]);
      EXPECT_EQ(a.normal_x[i], b.normal_x[j]);
      EXPECT_EQ(a.normal_y[i], b.normal_y[j]);
      EXPECT_EQ(a.offset[i], b.offset[j]);
    }
  }
}

TEST(MakeConvexPolygon, NormalsAreInwardUnitVectors) {
  const ConvexPolygon p = Polygon(kTriangle);
  const double cx = 4.0 / 3.0;  // centroid of the triangle
  const double cy = 4.0 / 3.0;
  for (Eigen::Index v = 0; v < p.x.size(); ++v) {
    EXPECT_NEAR(std::hypot(p.normal_x[v], p.normal_y[v]), 1.0, 1e-15);
    EXPECT_GT(p.normal_x[v] * cx + p.normal_y[v] * cy, p.offset[v]);
  }
}

TEST(Contains, Square) {
  const ConvexPolygon p = Polygon(kSquareClockwise);
  EXPECT_TRUE(Contains(p, 5, 5));
  EXPECT_TRUE(Contains(p, 0.2, 0.4));
  // The boundary belongs to the polygon.
  EXPECT_TRUE(Contains(p, 0, 5));
  EXPECT_TRUE(Contains(p, 10, 10));
  EXPECT_FALSE(Contains(p, -1e-9, 5));
  EXPECT_FALSE(Contains(p, 5, 10.000001));
  EXPECT_FALSE(Contains(p, 11, 5));
  EXPECT_FALSE(Contains(p, -1, -1));
}

TEST(Contains, Triangle) {
  const ConvexPolygon p = Polygon(kTriangle);
  EXPECT_TRUE(Contains(p, 1, 1));
  EXPECT_TRUE(Contains(p, 1.9, 1.9));
  EXPECT_FALSE(Contains(p, 2.1, 2.1));  // beyond the hypotenuse x + y = 4
  EXPECT_FALSE(Contains(p, 3, 3));
  EXPECT_FALSE(Contains(p, -0.1, 1));
  EXPECT_FALSE(Contains(p, 1, -0.1));
  // The same answers from the clockwise description.
  const ConvexPolygon q = Polygon(Reversed(kTriangle));
  EXPECT_TRUE(Contains(q, 1.9, 1.9));
  EXPECT_FALSE(Contains(q, 2.1, 2.1));
}

// InsideAfterStep is Contains at x + v dt, bit for bit: random velocities from points inside,
// on an edge and at a vertex, many of them landing on or a rounding away from an edge.
TEST(InsideAfterStep, EqualsContainsAtEachStep) {
  const ConvexPolygon square = Polygon(kSquareClockwise);
  const ConvexPolygon triangle = Polygon(kTriangle);
  engine::Rng rng(3, engine::Stream::kSamples);
  const Eigen::Index n = 259;  // a vector tail too
  Eigen::ArrayXd vx(n), vy(n);
  Eigen::Array<bool, Eigen::Dynamic, 1> inside(n);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolygon& p = trial % 2 ? square : triangle;
    const double x = trial % 3 == 0 ? p.x[0] : (trial % 3 == 1 ? 0.5 * (p.x[0] + p.x[1]) : 1.0);
    const double y = trial % 3 == 0 ? p.y[0] : (trial % 3 == 1 ? 0.5 * (p.y[0] + p.y[1]) : 1.0);
    for (Eigen::Index c = 0; c < n; ++c) {
      vx[c] = 3 * (2 * rng.Uniform() - 1);
      vy[c] = c % 4 == 0 ? 0.0 : 3 * (2 * rng.Uniform() - 1);  // along an axis-parallel edge
    }
    const double dt = trial % 5 == 0 ? 1.0 : 0.1 + rng.Uniform();
    InsideAfterStep(p, x, y, vx, vy, dt, inside);
    for (Eigen::Index c = 0; c < n; ++c) {
      ASSERT_EQ(inside[c], Contains(p, x + vx[c] * dt, y + vy[c] * dt))
          << "trial " << trial << ", velocity " << c;
    }
  }
}

void ExpectProjection(const ConvexPolygon& p, double qx, double qy, double ex, double ey) {
  ProjectInto(p, qx, qy);
  EXPECT_NEAR(qx, ex, 1e-12);
  EXPECT_NEAR(qy, ey, 1e-12);
}

TEST(ProjectInto, Square) {
  const ConvexPolygon p = Polygon(kSquareClockwise);
  ExpectProjection(p, 5, 5, 5, 5);          // inside: unchanged
  ExpectProjection(p, 12, 5, 10, 5);        // beyond an edge: perpendicular foot
  ExpectProjection(p, 3, -2, 3, 0);         //
  ExpectProjection(p, -3, -4, 0, 0);        // beyond a corner: the corner
  ExpectProjection(p, 10.5, 11, 10, 10);    //
  ExpectProjection(p, -0.25, 7.5, 0, 7.5);  //
}

TEST(ProjectInto, Triangle) {
  const ConvexPolygon p = Polygon(kTriangle);
  ExpectProjection(p, 1, 1, 1, 1);
  ExpectProjection(p, 3, 3, 2, 2);    // onto the hypotenuse
  ExpectProjection(p, 5, 1, 4, 0);    // the (4, 0) corner
  ExpectProjection(p, -1, 2, 0, 2);   // onto the vertical leg
  ExpectProjection(p, -1, -1, 0, 0);  // the right-angle corner
}

// The projection of any point is inside and no farther from any inside point than the point
// was (convex projection is non-expansive): checked on a ring of points around the triangle.
TEST(ProjectInto, LandsInsideAndNeverFarther) {
  const ConvexPolygon p = Polygon(kTriangle);
  for (int k = 0; k < 360; ++k) {
    const double qx = 1.0 + 6.0 * std::cos(k * M_PI / 180);
    const double qy = 1.0 + 6.0 * std::sin(k * M_PI / 180);
    double px = qx;
    double py = qy;
    ProjectInto(p, px, py);
    // Inside up to rounding: nudge towards the centroid by 1e-12.
    EXPECT_TRUE(Contains(p, px + 1e-12 * (4.0 / 3 - px), py + 1e-12 * (4.0 / 3 - py)))
        << "projection of (" << qx << ", " << qy << ") is (" << px << ", " << py << ")";
    EXPECT_LE(std::hypot(px - 1.0, py - 1.0), std::hypot(qx - 1.0, qy - 1.0));
  }
}

}  // namespace
}  // namespace mrcov::kernels
