// The vectorised partition kernels agree with the scalar reference: owners exactly (ties to the
// lowest index included), float64 sums to 1e-12 relative, float32 sums to kF32SumTolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bench/datasets.h"
#include "bench/scalar_reference.h"
#include "kernels/partition.h"
#include "kernels/partition_f32.h"
#include "kernels/partition_grid.h"
#include "kernels/polygon.h"
#include "kernels/samples.h"

namespace mrcov {
namespace {

struct Cells {
  explicit Cells(Eigen::Index n)
      : mass(Eigen::ArrayXd::Constant(n, -1.0)),
        moment_x(Eigen::ArrayXd::Constant(n, -1.0)),
        moment_y(Eigen::ArrayXd::Constant(n, -1.0)) {}
  kernels::CellMomentsRef Ref() { return {mass, moment_x, moment_y}; }
  Eigen::ArrayXd mass, moment_x, moment_y;
};

// |fast - reference| <= tolerance * |reference| elementwise; every term is positive here (weights
// > 0, coordinates in [0, 10]), so |reference| is the sum of the terms' magnitudes.
void ExpectRelative(const Eigen::ArrayXd& fast, const Eigen::ArrayXd& reference, double tolerance,
                    const char* what) {
  ASSERT_EQ(fast.size(), reference.size());
  for (Eigen::Index i = 0; i < fast.size(); ++i) {
    EXPECT_LE(std::abs(fast[i] - reference[i]), tolerance * std::abs(reference[i]))
        << what << "[" << i << "]: " << fast[i] << " vs " << reference[i];
  }
}

// Sizes around every block and lane boundary, robot counts on both sides of the register path.
const std::vector<Eigen::Index> kSampleCounts = {1, 3, 15, 16, 17, 63, 64, 65, 1000, 4099, 20011};
const std::vector<Eigen::Index> kRobotCounts = {1, 2, 3, 5, 7, 8, 9, 16, 50, 257, 500, 1100};

TEST(PartitionKernel, OwnersEqualScalarReference) {
  for (Eigen::Index s : kSampleCounts) {
    for (Eigen::Index n : kRobotCounts) {
      const datasets::Partition p = datasets::MakePartition(s, n, 7 + s * 31 + n);
      Eigen::ArrayXi fast(s), reference(s);
      kernels::AssignNearest(p.sample_x, p.sample_y, p.robot_x, p.robot_y, fast);
      scalar_reference::AssignNearest(p.sample_x, p.sample_y, p.robot_x, p.robot_y, reference);
      ASSERT_TRUE((fast == reference).all()) << "S = " << s << ", n = " << n;
    }
  }
}

TEST(PartitionKernel, FusedSumsWithin1e12OfScalarReference) {
  for (Eigen::Index s : kSampleCounts) {
    for (Eigen::Index n : kRobotCounts) {
      const datasets::Partition p = datasets::MakePartition(s, n, 11 + s * 31 + n);
      Cells fast(n), reference(n);
      const double h_fast = kernels::AssignAndAccumulate(p.sample_x, p.sample_y, p.sample_weight,
                                                         p.robot_x, p.robot_y, fast.Ref());
      const double h_reference = scalar_reference::AssignAndAccumulate(
          p.sample_x, p.sample_y, p.sample_weight, p.robot_x, p.robot_y, reference.Ref());
      SCOPED_TRACE("S = " + std::to_string(s) + ", n = " + std::to_string(n));
      ExpectRelative(fast.mass, reference.mass, 1e-12, "mass");
      ExpectRelative(fast.moment_x, reference.moment_x, 1e-12, "moment_x");
      ExpectRelative(fast.moment_y, reference.moment_y, 1e-12, "moment_y");
      EXPECT_LE(std::abs(h_fast - h_reference), 1e-12 * h_reference);
      // An empty cell is exactly zero (so Centroids keeps its robot in place).
      for (Eigen::Index i = 0; i < n; ++i) {
        if (reference.mass[i] == 0.0) {
          EXPECT_EQ(fast.mass[i], 0.0);
        }
      }
    }
  }
}

TEST(PartitionKernel, ObjectiveWithin1e12OfScalarReference) {
  for (Eigen::Index s : kSampleCounts) {
    for (Eigen::Index n : kRobotCounts) {
      const datasets::Partition p = datasets::MakePartition(s, n, 13 + s * 31 + n);
      const double fast =
          kernels::Objective(p.sample_x, p.sample_y, p.sample_weight, p.robot_x, p.robot_y);
      const double reference = scalar_reference::Objective(p.sample_x, p.sample_y, p.sample_weight,
                                                           p.robot_x, p.robot_y);
      EXPECT_LE(std::abs(fast - reference), 1e-12 * reference) << "S = " << s << ", n = " << n;
    }
  }
}

// Exact ties: grid cell centres at k + 0.5 and robots on integer points, so many samples are at
// exactly the same distance from two or four robots; robots repeated at the same position tie
// everywhere. Every tie must go to the lowest index, in both precisions and both paths.
TEST(PartitionKernel, TiesGoToTheLowestIndex) {
  Eigen::ArrayXd square_x(4), square_y(4);
  square_x << 0.0, 8.0, 8.0, 0.0;
  square_y << 0.0, 0.0, 8.0, 8.0;
  const kernels::SamplePoints grid =
      kernels::GridSamples(kernels::MakeConvexPolygon(square_x, square_y), 8, 8);
  const Eigen::ArrayXd weight = Eigen::ArrayXd::Constant(grid.x.size(), 0.25);
  for (int n : {4, 6, 8, 12, 30}) {
    Eigen::ArrayXd rx(n), ry(n);
    for (int i = 0; i < n; ++i) {
      rx[i] = static_cast<double>((3 * i) % 9);
      ry[i] = static_cast<double>((i / 3) % 9);
    }
    rx[n - 1] = rx[0];  // a repeated robot: never owns anything
    ry[n - 1] = ry[0];
    Eigen::ArrayXi fast(grid.x.size()), reference(grid.x.size());
    kernels::AssignNearest(grid.x, grid.y, rx, ry, fast);
    scalar_reference::AssignNearest(grid.x, grid.y, rx, ry, reference);
    EXPECT_TRUE((fast == reference).all()) << "n = " << n;
    EXPECT_FALSE((fast == n - 1).any());

    Cells cells(n), cells_reference(n);
    kernels::AssignAndAccumulate(grid.x, grid.y, weight, rx, ry, cells.Ref());
    scalar_reference::AssignAndAccumulate(grid.x, grid.y, weight, rx, ry, cells_reference.Ref());
    // Sums of multiples of 1/4 and of 1/8: exact in any order.
    EXPECT_TRUE((cells.mass == cells_reference.mass).all()) << "n = " << n;
    EXPECT_TRUE((cells.moment_x == cells_reference.moment_x).all()) << "n = " << n;
    EXPECT_EQ(cells.mass[n - 1], 0.0);

    const Eigen::ArrayXf gx = grid.x.cast<float>(), gy = grid.y.cast<float>();
    const Eigen::ArrayXf fx = rx.cast<float>(), fy = ry.cast<float>();
    Eigen::ArrayXi fast32(grid.x.size());
    kernels::AssignNearestF32(gx, gy, fx, fy, fast32);
    EXPECT_TRUE((fast32 == reference).all()) << "n = " << n;
  }
}

TEST(PartitionKernel, Float32OwnersEqualScalarFloat32Reference) {
  for (Eigen::Index s : kSampleCounts) {
    for (Eigen::Index n : kRobotCounts) {
      const datasets::PartitionF32 p =
          datasets::ToF32(datasets::MakePartition(s, n, 17 + s * 31 + n));
      Eigen::ArrayXi fast(s), reference(s);
      kernels::AssignNearestF32(p.sample_x, p.sample_y, p.robot_x, p.robot_y, fast);
      scalar_reference::AssignNearestF32(p.sample_x, p.sample_y, p.robot_x, p.robot_y, reference);
      ASSERT_TRUE((fast == reference).all()) << "S = " << s << ", n = " << n;
    }
  }
}

TEST(PartitionKernel, Float32SumsWithinStatedBound) {
  for (Eigen::Index s : kSampleCounts) {
    for (Eigen::Index n : kRobotCounts) {
      const datasets::PartitionF32 p =
          datasets::ToF32(datasets::MakePartition(s, n, 19 + s * 31 + n));
      Cells fast(n), reference(n);
      const double h_fast = kernels::AssignAndAccumulateF32(p.sample_x, p.sample_y, p.sample_weight,
                                                            p.robot_x, p.robot_y, fast.Ref());
      const double h_reference = scalar_reference::AssignAndAccumulateF32(
          p.sample_x, p.sample_y, p.sample_weight, p.robot_x, p.robot_y, reference.Ref());
      SCOPED_TRACE("S = " + std::to_string(s) + ", n = " + std::to_string(n));
      const double bound = kernels::kF32SumTolerance;
      ExpectRelative(fast.mass, reference.mass, bound, "mass");
      ExpectRelative(fast.moment_x, reference.moment_x, bound, "moment_x");
      ExpectRelative(fast.moment_y, reference.moment_y, bound, "moment_y");
      EXPECT_LE(std::abs(h_fast - h_reference), bound * h_reference);
    }
  }
}

// Non-finite distances: a sample at +infinity is at +infinity from every robot and, as in the
// scalar loop, goes to robot 0.
TEST(PartitionKernel, UnreachableSamplesGoToRobotZero) {
  Eigen::ArrayXd sx = Eigen::ArrayXd::LinSpaced(40, 0.0, 10.0);
  Eigen::ArrayXd sy = Eigen::ArrayXd::LinSpaced(40, 10.0, 0.0);
  sx[5] = std::numeric_limits<double>::infinity();
  sy[17] = -std::numeric_limits<double>::infinity();
  for (int n : {3, 20}) {
    const datasets::Partition robots = datasets::MakePartition(1, n, 3);
    Eigen::ArrayXi fast(40), reference(40);
    kernels::AssignNearest(sx, sy, robots.robot_x, robots.robot_y, fast);
    scalar_reference::AssignNearest(sx, sy, robots.robot_x, robots.robot_y, reference);
    EXPECT_TRUE((fast == reference).all()) << "n = " << n;
    EXPECT_EQ(fast[5], 0);
    EXPECT_EQ(fast[17], 0);
  }
}

}  // namespace
}  // namespace mrcov

namespace mrcov {
namespace {

// The grid route (kernels/partition_grid.h) gives brute force's owners and goals.
TEST(PartitionGrid, OwnersAndGoalsEqualBruteForce) {
  for (int side : {7, 32, 100, 317}) {
    for (Eigen::Index n : {1, 2, 3, 5, 8, 13, 50, 200}) {
      for (uint64_t seed = 1; seed <= 4; ++seed) {
        const datasets::Partition p = datasets::MakeGridPartition(side, n, seed * 101 + n);
        kernels::GridRows rows;
        ASSERT_TRUE(kernels::MakeGridRows(p.sample_x, p.sample_y, p.sample_weight, rows));
        const Eigen::Index s = p.sample_x.size();
        Eigen::ArrayXi grid(s), brute(s);
        kernels::AssignNearestGrid(rows, p.sample_x, p.sample_y, p.robot_x, p.robot_y, grid);
        scalar_reference::AssignNearest(p.sample_x, p.sample_y, p.robot_x, p.robot_y, brute);
        ASSERT_TRUE((grid == brute).all()) << "side " << side << ", n " << n << ", seed " << seed;

        Cells fast(n), reference(n);
        const double h = kernels::AssignAndAccumulateGrid(rows, p.sample_x, p.sample_y, p.robot_x,
                                                          p.robot_y, fast.Ref());
        const double h_reference = scalar_reference::AssignAndAccumulate(
            p.sample_x, p.sample_y, p.sample_weight, p.robot_x, p.robot_y, reference.Ref());
        Eigen::ArrayXd gx(n), gy(n), rx(n), ry(n);
        kernels::Centroids(fast.Ref(), p.robot_x, p.robot_y, gx, gy);
        kernels::Centroids(reference.Ref(), p.robot_x, p.robot_y, rx, ry);
        SCOPED_TRACE("side " + std::to_string(side) + ", n " + std::to_string(n));
        ExpectRelative(fast.mass, reference.mass, 1e-12, "mass");
        ExpectRelative(gx, rx, 1e-12, "goal_x");
        ExpectRelative(gy, ry, 1e-12, "goal_y");
        EXPECT_LE(std::abs(h - h_reference), 1e-10 * h_reference);
      }
    }
  }
}

// Exact ties on the grid: cell centres at k / 2 + 1 / 4, robots at 2 apart on the same
// lattice (bisectors through sample rows and columns), one robot repeated.
TEST(PartitionGrid, TiesGoToTheLowestIndex) {
  const datasets::Partition base = datasets::MakeGridPartition(20, 1, 1);
  for (int n : {4, 9, 16}) {
    Eigen::ArrayXd rx(n), ry(n);
    for (int i = 0; i < n; ++i) {
      rx[i] = 0.25 + static_cast<double>((2 * i) % 10);
      ry[i] = 0.25 + static_cast<double>((3 * i) % 10);
    }
    rx[n - 1] = rx[1];
    ry[n - 1] = ry[1];
    kernels::GridRows rows;
    ASSERT_TRUE(kernels::MakeGridRows(base.sample_x, base.sample_y, base.sample_weight, rows));
    const Eigen::Index s = base.sample_x.size();
    Eigen::ArrayXi grid(s), brute(s);
    kernels::AssignNearestGrid(rows, base.sample_x, base.sample_y, rx, ry, grid);
    scalar_reference::AssignNearest(base.sample_x, base.sample_y, rx, ry, brute);
    EXPECT_TRUE((grid == brute).all()) << "n = " << n;
  }
}

TEST(PartitionGrid, NotAGridIsRefused) {
  const datasets::Partition p = datasets::MakePartition(1000, 5, 3);
  kernels::GridRows rows;
  EXPECT_FALSE(kernels::MakeGridRows(p.sample_x, p.sample_y, p.sample_weight, rows));
}

}  // namespace
}  // namespace mrcov
