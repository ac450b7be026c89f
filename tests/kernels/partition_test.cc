// The fused Voronoi assignment and accumulation against a brute-force scalar loop, and the
// small partition kernels against hand-computed answers.

#include "kernels/partition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

struct BruteForce {
  std::vector<int> owner;
  std::vector<double> mass, moment_x, moment_y;
  double objective = 0.0;
};

// Eqs. 3.2-3.4 and 3.10 as the plainest loop: for each sample in order, the nearest robot by
// squared distance with a strict comparison (ties to the lowest index), then its sums.
BruteForce Reference(const Eigen::ArrayXd& sx, const Eigen::ArrayXd& sy, const Eigen::ArrayXd& w,
                     const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry) {
  BruteForce r;
  const auto n = static_cast<size_t>(rx.size());
  r.mass.assign(n, 0.0);
  r.moment_x.assign(n, 0.0);
  r.moment_y.assign(n, 0.0);
  for (Eigen::Index s = 0; s < sx.size(); ++s) {
    int best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < rx.size(); ++j) {
      const double dx = sx[s] - rx[j];
      const double dy = sy[s] - ry[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = static_cast<int>(j);
      }
    }
    r.owner.push_back(best);
    r.mass[best] += w[s];
    r.moment_x[best] += w[s] * sx[s];
    r.moment_y[best] += w[s] * sy[s];
    r.objective += w[s] * best_d2;
  }
  return r;
}

struct Problem {
  Eigen::ArrayXd sx, sy, w, rx, ry;
};

Problem RandomProblem(uint64_t seed, Eigen::Index n_samples, Eigen::Index n_robots) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Problem p;
  p.sx.resize(n_samples);
  p.sy.resize(n_samples);
  p.w.resize(n_samples);
  for (Eigen::Index s = 0; s < n_samples; ++s) {
    p.sx[s] = 10.0 * rng.Uniform();
    p.sy[s] = 10.0 * rng.Uniform();
    p.w[s] = rng.Uniform();
  }
  p.rx.resize(n_robots);
  p.ry.resize(n_robots);
  for (Eigen::Index j = 0; j < n_robots; ++j) {
    p.rx[j] = -1.0 + 12.0 * rng.Uniform();
    p.ry[j] = -1.0 + 12.0 * rng.Uniform();
  }
  return p;
}

// The kernel computes the same squared distances with the same operations (contraction is off
// in the build) and keeps the first minimum, so the owners must equal the scalar loop's exactly.
// The sums are not bit-identical: the vectorised kernel adds each lane's and block's partial
// sums separately, then combines them, a different order from the loop's. All terms are
// positive, so reordering changes a sum by at most (n - 1) eps relative, 5e-13 for the 4099
// samples below: hence 1e-12 relative.
void ExpectNear(double actual, double expected, const char* what, Eigen::Index robot) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected)) << what << ", robot " << robot;
}

void ExpectFusedEqualsBruteForce(const Problem& p) {
  const BruteForce ref = Reference(p.sx, p.sy, p.w, p.rx, p.ry);
  const Eigen::Index n = p.rx.size();
  Eigen::ArrayXi owner(p.sx.size());
  AssignNearest(p.sx, p.sy, p.rx, p.ry, owner);
  for (Eigen::Index s = 0; s < p.sx.size(); ++s) {
    ASSERT_EQ(owner[s], ref.owner[static_cast<size_t>(s)]) << "sample " << s;
  }
  Eigen::ArrayXd mass(n), mx(n), my(n);
  const double objective = AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});
  ExpectNear(objective, ref.objective, "objective", -1);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto u = static_cast<size_t>(j);
    ExpectNear(mass[j], ref.mass[u], "mass", j);
    ExpectNear(mx[j], ref.moment_x[u], "moment_x", j);
    ExpectNear(my[j], ref.moment_y[u], "moment_y", j);
    // A cell is empty exactly when the loop's is (no rounding can make a sum of positive
    // weights zero).
    EXPECT_EQ(mass[j] == 0.0, ref.mass[u] == 0.0) << "robot " << j;
  }
}

TEST(AssignAndAccumulate, EqualsBruteForceOnRandomInputs) {
  // Sample counts below, at and off the kernel's 64-sample block; one to many robots.
  const Eigen::Index sample_counts[] = {1, 63, 64, 65, 1000, 4099};
  const Eigen::Index robot_counts[] = {1, 2, 5, 17, 64};
  uint64_t seed = 0;
  for (Eigen::Index n_samples : sample_counts) {
    for (Eigen::Index n_robots : robot_counts) {
      SCOPED_TRACE(testing::Message() << n_samples << " samples, " << n_robots << " robots");
      ExpectFusedEqualsBruteForce(RandomProblem(seed++, n_samples, n_robots));
    }
  }
}

// Duplicate robot positions: the lowest index wins every sample, the copies own nothing.
TEST(AssignAndAccumulate, DuplicateRobotsGoToTheLowestIndex) {
  Problem p = RandomProblem(7, 2000, 6);
  p.rx[4] = p.rx[1];
  p.ry[4] = p.ry[1];
  p.rx[5] = p.rx[1];
  p.ry[5] = p.ry[1];
  ExpectFusedEqualsBruteForce(p);
  Eigen::ArrayXi owner(p.sx.size());
  AssignNearest(p.sx, p.sy, p.rx, p.ry, owner);
  EXPECT_GT((owner == 1).count(), 0);  // the duplicated robot does own some samples
  EXPECT_EQ((owner == 4).count(), 0);
  EXPECT_EQ((owner == 5).count(), 0);
}

// Samples on the bisector of two robots are exactly equidistant (integer coordinates, so the
// squared distances are exact): they go to the lower index, whichever robot comes first.
TEST(AssignAndAccumulate, ExactTiesGoToTheLowestIndex) {
  Problem p;
  p.rx.resize(3);
  p.ry.resize(3);
  p.rx << 4.0, 0.0, 2.0;
  p.ry << 0.0, 0.0, 5.0;
  // Points on x = 2 are equidistant from robots 0 and 1.
  p.sx = Eigen::ArrayXd::Constant(5, 2.0);
  p.sy.resize(5);
  p.sy << -3.0, -1.0, 0.0, 1.0, 2.0;
  p.w = Eigen::ArrayXd::Ones(5);
  ExpectFusedEqualsBruteForce(p);
  Eigen::ArrayXi owner(5);
  AssignNearest(p.sx, p.sy, p.rx, p.ry, owner);
  for (Eigen::Index s = 0; s < 5; ++s) EXPECT_EQ(owner[s], 0) << "y = " << p.sy[s];
}

TEST(AssignAndAccumulate, OverwritesPreviousSums) {
  const Problem p = RandomProblem(3, 100, 4);
  Eigen::ArrayXd mass = Eigen::ArrayXd::Constant(4, 99.0);
  Eigen::ArrayXd mx = Eigen::ArrayXd::Constant(4, 99.0);
  Eigen::ArrayXd my = Eigen::ArrayXd::Constant(4, 99.0);
  AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});
  // The cell masses partition the total weight.
  EXPECT_NEAR(mass.sum(), p.w.sum(), 1e-12 * p.w.sum());
}

TEST(Centroids, AreMomentsOverMass) {
  Eigen::ArrayXd mass(2), mx(2), my(2), rx(2), ry(2), gx(2), gy(2);
  mass << 2.0, 4.0;
  mx << 6.0, 2.0;
  my << -2.0, 10.0;
  rx << 0.0, 0.0;
  ry << 0.0, 0.0;
  Centroids({mass, mx, my}, rx, ry, gx, gy);
  EXPECT_EQ(gx[0], 3.0);
  EXPECT_EQ(gy[0], -1.0);
  EXPECT_EQ(gx[1], 0.5);
  EXPECT_EQ(gy[1], 2.5);
}

// A robot whose cell holds no sample (here: far outside the samples) keeps its own position.
TEST(Centroids, ZeroMassCellKeepsTheRobotPosition) {
  Problem p = RandomProblem(11, 500, 3);
  p.rx[2] = 1000.0;
  p.ry[2] = -1000.0;
  Eigen::ArrayXd mass(3), mx(3), my(3), gx(3), gy(3);
  AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});
  ASSERT_EQ(mass[2], 0.0);
  Centroids({mass, mx, my}, p.rx, p.ry, gx, gy);
  EXPECT_EQ(gx[2], 1000.0);
  EXPECT_EQ(gy[2], -1000.0);
  EXPECT_TRUE(std::isfinite(gx[0]) && std::isfinite(gy[0]));
}

TEST(Objective, HandComputed) {
  Eigen::ArrayXd sx(3), sy(3), w(3), rx(2), ry(2);
  sx << 1.0, 0.0, 10.0;
  sy << 0.0, 3.0, 0.0;
  w << 2.0, 1.0, 0.5;
  rx << 0.0, 9.0;
  ry << 0.0, 0.0;
  // 2 * 1^2 + 1 * 3^2 (robot 0) + 0.5 * 1^2 (robot 1).
  EXPECT_EQ(Objective(sx, sy, w, rx, ry), 11.5);
}

// Objective() sums each block with a vectorised reduction, whose order differs from the
// scalar loop: equal up to rounding (1e-12 relative), not bit for bit.
TEST(Objective, EqualsBruteForceOnRandomInputs) {
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Problem p = RandomProblem(100 + seed, 3001, 1 + static_cast<Eigen::Index>(seed) * 3);
    const double reference = Reference(p.sx, p.sy, p.w, p.rx, p.ry).objective;
    EXPECT_NEAR(Objective(p.sx, p.sy, p.w, p.rx, p.ry), reference, 1e-12 * reference);
  }
}

TEST(PositionError, IsTheMeanDistanceToTheGoals) {
  Eigen::ArrayXd rx(3), ry(3), gx(3), gy(3);
  rx << 0.0, 1.0, 5.0;
  ry << 0.0, 1.0, 5.0;
  gx << 3.0, 1.0, 5.0;
  gy << 4.0, 2.0, 5.0;
  // Distances 5, 1 and 0.
  EXPECT_DOUBLE_EQ(PositionError(rx, ry, gx, gy), 2.0);
}

}  // namespace
}  // namespace mrcov::kernels
