// EvaluateDensity (eq. 3.9) against closed forms: pointwise values, total mass, symmetry.

#include "kernels/density.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/rng.h"
#include "kernels/partition.h"
#include "kernels/polygon.h"
#include "kernels/samples.h"

namespace mrcov::kernels {
namespace {

GaussianMixture OneComponent(double mx, double my, double sx, double sy, double rho) {
  GaussianMixture g;
  g.weight = Eigen::ArrayXd::Constant(1, 1.0);
  g.mean_x = Eigen::ArrayXd::Constant(1, mx);
  g.mean_y = Eigen::ArrayXd::Constant(1, my);
  g.sigma_x = Eigen::ArrayXd::Constant(1, sx);
  g.sigma_y = Eigen::ArrayXd::Constant(1, sy);
  g.rho = Eigen::ArrayXd::Constant(1, rho);
  return g;
}

// Two correlated, anisotropic components whose weights sum to 1: a mixture that exercises
// every term of eq. 3.9.
GaussianMixture TwoComponents() {
  GaussianMixture g;
  g.weight.resize(2);
  g.mean_x.resize(2);
  g.mean_y.resize(2);
  g.sigma_x.resize(2);
  g.sigma_y.resize(2);
  g.rho.resize(2);
  g.weight << 0.3, 0.7;
  g.mean_x << -2.0, 1.0;
  g.mean_y << 1.0, -1.0;
  g.sigma_x << 1.0, 0.8;
  g.sigma_y << 1.5, 1.2;
  g.rho << 0.6, -0.4;
  return g;
}

ConvexPolygon Square(double lo, double hi) {
  Eigen::ArrayXd x(4), y(4);
  x << lo, hi, hi, lo;
  y << lo, lo, hi, hi;
  return MakeConvexPolygon(x, y);
}

// eq. 3.9 written out for one point, independently of the vectorised kernel.
double ScalarDensity(const GaussianMixture& g, double qx, double qy) {
  double sum = 0.0;
  for (Eigen::Index c = 0; c < g.weight.size(); ++c) {
    const double dx = (qx - g.mean_x[c]) / g.sigma_x[c];
    const double dy = (qy - g.mean_y[c]) / g.sigma_y[c];
    const double r = g.rho[c];
    const double q = (dx * dx - 2.0 * r * dx * dy + dy * dy) / (1.0 - r * r);
    sum += g.weight[c] * std::exp(-0.5 * q) /
           (2.0 * std::numbers::pi * g.sigma_x[c] * g.sigma_y[c] * std::sqrt(1.0 - r * r));
  }
  return sum;
}

TEST(EvaluateDensity, PeakAndOneSigmaPointMatchClosedForm) {
  const GaussianMixture g = OneComponent(5.0, 5.0, 2.0, 0.5, 0.0);
  Eigen::ArrayXd x(3), y(3), d(3);
  x << 5.0, 7.0, 5.0;
  y << 5.0, 5.0, 5.5;
  EvaluateDensity(g, x, y, d);
  const double peak = 1.0 / (2.0 * std::numbers::pi * 2.0 * 0.5);
  EXPECT_NEAR(d[0], peak, 1e-15);
  // One standard deviation along either axis: the peak times exp(-1/2).
  EXPECT_NEAR(d[1], peak * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(d[2], peak * std::exp(-0.5), 1e-15);
}

TEST(EvaluateDensity, CorrelatedMixtureMatchesScalarFormula) {
  const GaussianMixture g = TwoComponents();
  constexpr int kPoints = 257;  // not a multiple of the vector width
  engine::Rng rng(1, engine::Stream::kSamples);
  Eigen::ArrayXd x(kPoints), y(kPoints), d(kPoints);
  for (int s = 0; s < kPoints; ++s) {
    x[s] = -6.0 + 12.0 * rng.Uniform();
    y[s] = -6.0 + 12.0 * rng.Uniform();
  }
  EvaluateDensity(g, x, y, d);
  for (int s = 0; s < kPoints; ++s) {
    // Same formula, different operation order. The exponent (up to about 100 in magnitude here)
    // differs by a few ulps, about 1e-14 absolute, which exp turns into that much relative
    // error: 1e-12 relative bounds it with margin.
    EXPECT_NEAR(d[s], ScalarDensity(g, x[s], y[s]), 1e-12 * ScalarDensity(g, x[s], y[s]))
        << "at (" << x[s] << ", " << y[s] << ")";
  }
}

TEST(EvaluateDensity, OverwritesItsOutput) {
  const GaussianMixture g = OneComponent(0.0, 0.0, 1.0, 1.0, 0.0);
  Eigen::ArrayXd x = Eigen::ArrayXd::Zero(2), y = Eigen::ArrayXd::Zero(2);
  Eigen::ArrayXd d = Eigen::ArrayXd::Constant(2, 123.0);
  EvaluateDensity(g, x, y, d);
  EXPECT_DOUBLE_EQ(d[0], 1.0 / (2.0 * std::numbers::pi));
}

// Every edge of the square [-15, 15]^2 is at least 9 marginal standard deviations from both
// means, so the mass outside it is below 1e-18: the integral over it is the sum of the
// weights, 1. On a 300 x 300 grid (h = 0.1, under 0.15 of the smallest principal standard
// deviation, 0.70) the midpoint rule is exponentially accurate for a Gaussian.
TEST(EvaluateDensity, MassOverLargeSquareIsOneOnGrid) {
  const ConvexPolygon square = Square(-15.0, 15.0);
  const SamplePoints grid = GridSamples(square, 300, 300);
  ASSERT_EQ(grid.x.size(), 300 * 300);
  Eigen::ArrayXd d(grid.x.size());
  EvaluateDensity(TwoComponents(), grid.x, grid.y, d);
  const double area = 30.0 * 30.0;
  const double mass = d.sum() * area / static_cast<double>(d.size());
  EXPECT_NEAR(mass, 1.0, 1e-6);
}

// Uniform samples: the Monte Carlo estimate A mean(phi) is unbiased with standard error
// A sd(phi) / sqrt(S), estimated from the same samples. 5 seeds x 100000 samples, each
// estimate within 3 standard errors: a correct kernel fails one seed with probability 0.27%,
// so the whole test with about 1.3%; the seeds are fixed, so the outcome is reproducible.
TEST(EvaluateDensity, MassOverLargeSquareIsOneWithUniformSamples) {
  const ConvexPolygon square = Square(-15.0, 15.0);
  constexpr Eigen::Index kSamples = 100000;
  const double area = 30.0 * 30.0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    engine::Rng rng(seed, engine::Stream::kSamples);
    Eigen::ArrayXd ut(kSamples), ua(kSamples), ub(kSamples);
    for (Eigen::Index s = 0; s < kSamples; ++s) {
      ut[s] = rng.Uniform();
      ua[s] = rng.Uniform();
      ub[s] = rng.Uniform();
    }
    Eigen::ArrayXd x(kSamples), y(kSamples), d(kSamples);
    UniformSamples(square, ut, ua, ub, x, y);
    EvaluateDensity(TwoComponents(), x, y, d);
    const double mean = d.mean();
    const double sd = std::sqrt((d - mean).square().sum() / (kSamples - 1));
    const double standard_error = area * sd / std::sqrt(static_cast<double>(kSamples));
    EXPECT_NEAR(area * mean, 1.0, 3.0 * standard_error) << "seed " << seed;
  }
}

// A mixture symmetric about c (components at c +- d with equal weights and covariances) on a
// square centred at c: with a single robot owning every sample, the weighted centroid is c.
// The grid is symmetric about c too, so only summation rounding separates the two
// (90000 terms of size ~1: well below 1e-10).
TEST(EvaluateDensity, CentroidOfPointSymmetricMixtureIsTheCentre) {
  const double cx = 1.5;
  const double cy = -0.5;
  GaussianMixture g;
  g.weight = Eigen::ArrayXd::Constant(2, 0.5);
  g.mean_x.resize(2);
  g.mean_y.resize(2);
  g.mean_x << cx + 2.0, cx - 2.0;
  g.mean_y << cy + 1.0, cy - 1.0;
  g.sigma_x = Eigen::ArrayXd::Constant(2, 1.2);
  g.sigma_y = Eigen::ArrayXd::Constant(2, 0.9);
  g.rho = Eigen::ArrayXd::Constant(2, 0.5);

  Eigen::ArrayXd bx(4), by(4);
  bx << cx - 10, cx + 10, cx + 10, cx - 10;
  by << cy - 10, cy - 10, cy + 10, cy + 10;
  const SamplePoints grid = GridSamples(MakeConvexPolygon(bx, by), 300, 300);
  Eigen::ArrayXd w(grid.x.size());
  EvaluateDensity(g, grid.x, grid.y, w);

  Eigen::ArrayXd robot_x = Eigen::ArrayXd::Constant(1, 7.0);
  Eigen::ArrayXd robot_y = Eigen::ArrayXd::Constant(1, 3.0);
  Eigen::ArrayXd mass(1), mx(1), my(1), goal_x(1), goal_y(1);
  CellMomentsRef cells{mass, mx, my};
  AssignAndAccumulate(grid.x, grid.y, w, robot_x, robot_y, cells);
  Centroids(cells, robot_x, robot_y, goal_x, goal_y);
  EXPECT_NEAR(goal_x[0], cx, 1e-10);
  EXPECT_NEAR(goal_y[0], cy, 1e-10);
}

// The reference density (one component at (5, 5)) on the reference square, which is
// symmetric about (5, 5): a single robot's goal is the centre of the square.
TEST(EvaluateDensity, CentroidOfReferenceDensityIsTheCentre) {
  Eigen::ArrayXd bx(4), by(4);
  bx << 0, 0, 10, 10;
  by << 0, 10, 10, 0;
  const SamplePoints grid = GridSamples(MakeConvexPolygon(bx, by), 100, 100);
  Eigen::ArrayXd w(grid.x.size());
  EvaluateDensity(OneComponent(5.0, 5.0, 2.0, 2.0, 0.0), grid.x, grid.y, w);
  Eigen::ArrayXd robot_x = Eigen::ArrayXd::Constant(1, 0.2);
  Eigen::ArrayXd robot_y = Eigen::ArrayXd::Constant(1, 0.4);
  Eigen::ArrayXd mass(1), mx(1), my(1), goal_x(1), goal_y(1);
  CellMomentsRef cells{mass, mx, my};
  AssignAndAccumulate(grid.x, grid.y, w, robot_x, robot_y, cells);
  Centroids(cells, robot_x, robot_y, goal_x, goal_y);
  EXPECT_NEAR(goal_x[0], 5.0, 1e-10);
  EXPECT_NEAR(goal_y[0], 5.0, 1e-10);
}

}  // namespace
}  // namespace mrcov::kernels
