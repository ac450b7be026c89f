// Grid and uniform sample sets (§3.2.3).

#include "kernels/samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

ConvexPolygon FromVertices(std::initializer_list<std::pair<double, double>> points) {
  Eigen::ArrayXd x(static_cast<Eigen::Index>(points.size()));
  Eigen::ArrayXd y(static_cast<Eigen::Index>(points.size()));
  Eigen::Index i = 0;
  for (const auto& [px, py] : points) {
    x[i] = px;
    y[i] = py;
    ++i;
  }
  return MakeConvexPolygon(x, y);
}

const ConvexPolygon kReferenceSquare = FromVertices({{0, 0}, {0, 10}, {10, 10}, {10, 0}});

TEST(GridSamples, ReferenceSquareHasTenThousandCellCentres) {
  const SamplePoints g = GridSamples(kReferenceSquare, 100, 100);
  ASSERT_EQ(g.x.size(), 10000);
  ASSERT_EQ(g.y.size(), 10000);
  EXPECT_NEAR(g.x.minCoeff(), 0.05, 1e-12);
  EXPECT_NEAR(g.x.maxCoeff(), 9.95, 1e-12);
  EXPECT_NEAR(g.y.minCoeff(), 0.05, 1e-12);
  EXPECT_NEAR(g.y.maxCoeff(), 9.95, 1e-12);
  // Symmetric about the centre of the square.
  EXPECT_NEAR(g.x.mean(), 5.0, 1e-12);
  EXPECT_NEAR(g.y.mean(), 5.0, 1e-12);
}

TEST(GridSamples, NonSquareGridCountsEachAxis) {
  const SamplePoints g = GridSamples(kReferenceSquare, 40, 25);
  ASSERT_EQ(g.x.size(), 1000);
  // Rows from the bottom, columns left to right: sample 41 is row 1, column 1.
  EXPECT_NEAR(g.x[41], 1.5 * 10.0 / 40, 1e-12);
  EXPECT_NEAR(g.y[41], 1.5 * 10.0 / 25, 1e-12);
}

// On the triangle x, y >= 0, x + y <= 10 with 100 x 50 cells, centre (c, r) lies at
// x + y = (c + 2r + 1.5) / 10, never on the hypotenuse: it is kept when c <= 98 - 2r, which
// leaves 99 - 2r centres in row r and 2500 in all.
TEST(GridSamples, ClipsToThePolygon) {
  const ConvexPolygon triangle = FromVertices({{0, 0}, {10, 0}, {0, 10}});
  const SamplePoints g = GridSamples(triangle, 100, 50);
  EXPECT_EQ(g.x.size(), 2500);
  for (Eigen::Index s = 0; s < g.x.size(); ++s) ASSERT_LE(g.x[s] + g.y[s], 10.0);
}

TEST(GridSamples, IsDeterministic) {
  const ConvexPolygon pentagon = FromVertices({{0, 0}, {6, -1}, {9, 4}, {4, 8}, {-1, 5}});
  const SamplePoints a = GridSamples(pentagon, 77, 61);
  const SamplePoints b = GridSamples(pentagon, 77, 61);
  EXPECT_TRUE((a.x == b.x).all() && (a.y == b.y).all());
}

struct Moments {
  double area, cx, cy;
};

// Area and centroid of a polygon by the shoelace formulas.
Moments PolygonMoments(const ConvexPolygon& p) {
  double a = 0, cx = 0, cy = 0;
  for (Eigen::Index v = 0; v < p.x.size(); ++v) {
    const Eigen::Index n = (v + 1) % p.x.size();
    const double cross = p.x[v] * p.y[n] - p.x[n] * p.y[v];
    a += cross;
    cx += (p.x[v] + p.x[n]) * cross;
    cy += (p.y[v] + p.y[n]) * cross;
  }
  return {0.5 * a, cx / (3 * a), cy / (3 * a)};
}

struct Drawn {
  Eigen::ArrayXd x, y;
};

Drawn Draw(const ConvexPolygon& p, Eigen::Index n, uint64_t seed) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Eigen::ArrayXd ut(n), ua(n), ub(n);
  for (Eigen::Index s = 0; s < n; ++s) {
    ut[s] = rng.Uniform();
    ua[s] = rng.Uniform();
    ub[s] = rng.Uniform();
  }
  Drawn d{Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  UniformSamples(p, ut, ua, ub, d.x, d.y);
  return d;
}

// An irregular pentagon: its fan triangles have different areas, so a wrong triangle choice
// shifts the mean.
const ConvexPolygon kPentagon = FromVertices({{0, 0}, {6, -1}, {9, 4}, {4, 8}, {-1, 5}});

TEST(UniformSamples, AllInside) {
  for (const ConvexPolygon* p : {&kReferenceSquare, &kPentagon}) {
    const Drawn d = Draw(*p, 100000, 1);
    for (Eigen::Index s = 0; s < d.x.size(); ++s) {
      ASSERT_TRUE(Contains(*p, d.x[s], d.y[s])) << "(" << d.x[s] << ", " << d.y[s] << ")";
    }
  }
}

// The sample mean of each coordinate is within 3 standard errors (sd / sqrt(n), from the same
// samples) of the polygon's centroid: 100000 samples, one fixed seed per polygon, a false
// failure probability of 0.27% per coordinate.
TEST(UniformSamples, MeanIsNearThePolygonCentroid) {
  constexpr Eigen::Index kN = 100000;
  for (const ConvexPolygon* p : {&kReferenceSquare, &kPentagon}) {
    const Moments m = PolygonMoments(*p);
    const Drawn d = Draw(*p, kN, 2);
    for (const auto& [values, centre] : {std::pair{&d.x, m.cx}, std::pair{&d.y, m.cy}}) {
      const double mean = values->mean();
      const double sd = std::sqrt((*values - mean).square().sum() / (kN - 1));
      EXPECT_NEAR(mean, centre, 3.0 * sd / std::sqrt(static_cast<double>(kN)));
    }
  }
}

// The fraction of samples in a region is its share of the area, within 3 binomial standard
// errors: here the part of the pentagon left of x = 3 (its area by clipping, computed below).
TEST(UniformSamples, RegionFrequencyMatchesArea) {
  constexpr Eigen::Index kN = 100000;
  const Drawn d = Draw(kPentagon, kN, 3);
  // Sutherland-Hodgman clip of the pentagon to x <= 3.
  Eigen::ArrayXd cx(8), cy(8);
  Eigen::Index n = 0;
  const Eigen::Index m = kPentagon.x.size();
  for (Eigen::Index v = 0; v < m; ++v) {
    const Eigen::Index w = (v + 1) % m;
    const double ax = kPentagon.x[v], ay = kPentagon.y[v];
    const double bx = kPentagon.x[w], by = kPentagon.y[w];
    if (ax <= 3) {
      cx[n] = ax;
      cy[n++] = ay;
    }
    if ((ax <= 3) != (bx <= 3)) {
      const double t = (3 - ax) / (bx - ax);
      cx[n] = 3;
      cy[n++] = ay + t * (by - ay);
    }
  }
  const double left_area = std::abs(SignedArea(cx.head(n), cy.head(n)));
  const double share = left_area / PolygonMoments(kPentagon).area;
  const double observed = static_cast<double>((d.x <= 3).count()) / kN;
  EXPECT_NEAR(observed, share, 3.0 * std::sqrt(share * (1 - share) / kN));
}

TEST(UniformSamples, SameUniformsSamePoints) {
  const Drawn a = Draw(kPentagon, 1000, 9);
  const Drawn b = Draw(kPentagon, 1000, 9);
  EXPECT_TRUE((a.x == b.x).all() && (a.y == b.y).all());
}

}  // namespace
}  // namespace mrcov::kernels
