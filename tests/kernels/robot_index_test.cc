// The bucket grid's neighbour query against the brute-force loop of engine/avoidance.cc's
// GatherThreats: the same indices in the same order, for every radius and layout.

#include "kernels/robot_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

struct Points {
  Eigen::ArrayXd x, y;
};

Points UniformPoints(uint64_t seed, Eigen::Index n, double lo, double hi) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Points p{Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    p.x[i] = lo + (hi - lo) * rng.Uniform();
    p.y[i] = lo + (hi - lo) * rng.Uniform();
  }
  return p;
}

// The loop the query replaces, in index order.
std::vector<int> BruteNeighbours(const Points& p, double qx, double qy, double r,
                                 Eigen::Index skip) {
  std::vector<int> found;
  const double r2 = r * r;
  for (Eigen::Index j = 0; j < p.x.size(); ++j) {
    if (j == skip) continue;
    const double dx = p.x[j] - qx;
    const double dy = p.y[j] - qy;
    if (dx * dx + dy * dy < r2) found.push_back(static_cast<int>(j));
  }
  return found;
}

std::vector<int> IndexedNeighbours(const RobotIndex& index, double qx, double qy, double r,
                                   Eigen::Index skip) {
  Eigen::ArrayXi out(std::max<Eigen::Index>(index.n_points, 1));
  const Eigen::Index count = Neighbours(index, qx, qy, r, skip, out);
  return std::vector<int>(out.data(), out.data() + count);
}

const double kRadii[] = {0.0, 1e-9, 1e-3, 0.05, 0.2, 0.5,  1.0,
                         2.5, 5.0,  14.2, 20.0, 1e6, -0.7, std::numeric_limits<double>::infinity()};

// Every point as the query (skipping itself, as the engine does) and some free query points,
// including far outside the points' bounding box.
void ExpectEqualsBruteForce(const Points& p, const RobotIndex& index) {
  engine::Rng rng(99, engine::Stream::kSamples);
  for (double r : kRadii) {
    for (Eigen::Index i = 0; i < p.x.size(); ++i) {
      ASSERT_EQ(IndexedNeighbours(index, p.x[i], p.y[i], r, i),
                BruteNeighbours(p, p.x[i], p.y[i], r, i))
          << "point " << i << ", r = " << r;
    }
    for (int q = 0; q < 50; ++q) {
      const double qx = -30.0 + 70.0 * rng.Uniform();
      const double qy = -30.0 + 70.0 * rng.Uniform();
      ASSERT_EQ(IndexedNeighbours(index, qx, qy, r, -1), BruteNeighbours(p, qx, qy, r, -1))
          << "query (" << qx << ", " << qy << "), r = " << r;
    }
  }
}

TEST(RobotIndex, NeighboursEqualBruteForceOnRandomPoints) {
  for (Eigen::Index n : {1, 2, 5, 50, 500, 3000}) {
    SCOPED_TRACE(testing::Message() << n << " points");
    const Points p = UniformPoints(static_cast<uint64_t>(n), n, 0.0, 10.0);
    RobotIndex index;
    index.Reserve(n);
    index.Build(p.x, p.y);
    ExpectEqualsBruteForce(p, index);
  }
}

// A cell side given by the caller (a query radius), and one so small that the reserved cells
// cannot hold the grid: the side then grows, and the answers stay the same.
TEST(RobotIndex, NeighboursEqualBruteForceForAnyCellSize) {
  const Points p = UniformPoints(3, 400, -5.0, 5.0);
  RobotIndex index;
  index.Reserve(400);
  for (double cell : {1e-6, 0.1, 0.7, 3.0, 100.0}) {
    SCOPED_TRACE(testing::Message() << "cell " << cell);
    index.Build(p.x, p.y, cell);
    EXPECT_LE(index.cells_x * index.cells_y, index.cell_start.size() - 1);
    ExpectEqualsBruteForce(p, index);
  }
}

// Coincident points, a cluster and points on a line (a degenerate bounding box).
TEST(RobotIndex, NeighboursEqualBruteForceOnDegenerateLayouts) {
  Points coincident{Eigen::ArrayXd::Constant(40, 2.5), Eigen::ArrayXd::Constant(40, -1.0)};
  Points cluster = UniformPoints(5, 300, 0.0, 1e-3);
  cluster.x.head(100) = 0.5e-3;  // many on one vertical line, some coincident
  Points line = UniformPoints(6, 200, 0.0, 10.0);
  line.y.setConstant(4.0);
  Points duplicated = UniformPoints(7, 100, 0.0, 10.0);
  duplicated.x.tail(50) = duplicated.x.head(50);
  duplicated.y.tail(50) = duplicated.y.head(50);
  for (const Points* p : {&coincident, &cluster, &line, &duplicated}) {
    RobotIndex index;
    index.Reserve(p->x.size());
    index.Build(p->x, p->y);
    ExpectEqualsBruteForce(*p, index);
  }
}

// The test is strict: a point at exactly distance r (integer coordinates, exact squares) is out.
TEST(RobotIndex, PointsAtExactlyTheRadiusAreExcluded) {
  Points p{Eigen::ArrayXd(4), Eigen::ArrayXd(4)};
  p.x << 0.0, 3.0, 0.0, -4.0;
  p.y << 0.0, 4.0, 5.0, -3.0;
  RobotIndex index;
  index.Reserve(4);
  index.Build(p.x, p.y);
  EXPECT_EQ(IndexedNeighbours(index, 0.0, 0.0, 5.0, 0), std::vector<int>{});
  EXPECT_EQ(IndexedNeighbours(index, 0.0, 0.0, std::nextafter(5.0, 6.0), 0),
            (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(IndexedNeighbours(index, 0.0, 0.0, 5.0, -1), std::vector<int>{0});
}

// Points just inside the radius along an axis, on the near side of a cell boundary: the query
// rectangle must reach exactly as far as the radius to see them (cells of side 1 from 0).
TEST(RobotIndex, PointsJustInsideTheRadiusAcrossCellBoundaries) {
  std::vector<double> xs = {0.0, 10.0}, ys = {0.0, 10.0};
  std::vector<double> qx, qy, radius;
  for (int c = 1; c <= 9; ++c) {
    const double d = 0.3 + 0.1 * c;
    const double below = c - 0x1p-40;  // in cell c - 1, the boundary just above it
    // Left of the query along x, right of it along x, below it along y, above it along y.
    const double px[4] = {below, static_cast<double>(c), 5.5, 5.5};
    const double py[4] = {5.5, 5.5, below, static_cast<double>(c)};
    const double ox[4] = {d, -d, 0.0, 0.0};
    const double oy[4] = {0.0, 0.0, d, -d};
    for (int k = 0; k < 4; ++k) {
      xs.push_back(px[k]);
      ys.push_back(py[k]);
      qx.push_back(px[k] + ox[k]);
      qy.push_back(py[k] + oy[k]);
      const double dx = px[k] - qx.back();
      const double dy = py[k] - qy.back();
      radius.push_back(std::nextafter(std::sqrt(dx * dx + dy * dy), 1e9));
    }
  }
  const Points p{Eigen::Map<Eigen::ArrayXd>(xs.data(), static_cast<Eigen::Index>(xs.size())),
                 Eigen::Map<Eigen::ArrayXd>(ys.data(), static_cast<Eigen::Index>(ys.size()))};
  RobotIndex index;
  index.Reserve(p.x.size());
  index.Build(p.x, p.y, 1.0);
  ASSERT_EQ(index.cells_x, 11);
  ASSERT_EQ(index.inverse_cell, 1.0);
  for (size_t q = 0; q < qx.size(); ++q) {
    const std::vector<int> expected = BruteNeighbours(p, qx[q], qy[q], radius[q], -1);
    ASSERT_FALSE(expected.empty()) << "query " << q;
    ASSERT_EQ(IndexedNeighbours(index, qx[q], qy[q], radius[q], -1), expected) << "query " << q;
  }
}

// Rebuilding into the same storage with fewer, then more points (up to the reserve).
TEST(RobotIndex, RebuildsWithAnyCountUpToTheReserve) {
  RobotIndex index;
  index.Reserve(600);
  for (Eigen::Index n : {600, 0, 17, 1, 600, 250}) {
    const Points p = UniformPoints(static_cast<uint64_t>(n) + 11, n, 0.0, 10.0);
    index.Build(p.x, p.y);
    EXPECT_EQ(index.n_points, n);
    for (double r : {0.3, 2.0}) {
      for (Eigen::Index i = 0; i < n; i += 7) {
        ASSERT_EQ(IndexedNeighbours(index, p.x[i], p.y[i], r, i),
                  BruteNeighbours(p, p.x[i], p.y[i], r, i));
      }
    }
  }
}

// Every point sits in the cell CellX/CellY give it, cells in row order, indices increasing in
// each cell: the layout the queries and the partition's candidate search rely on.
TEST(RobotIndex, CellsHoldTheirPointsInIndexOrder) {
  const Points p = UniformPoints(8, 1000, -3.0, 7.0);
  RobotIndex index;
  index.Reserve(1000);
  index.Build(p.x, p.y);
  const int cells = index.cells_x * index.cells_y;
  EXPECT_EQ(index.cell_start[0], 0);
  EXPECT_EQ(index.cell_start[cells], 1000);
  // About kPointsPerCell points per cell.
  EXPECT_NEAR(1000.0 / cells, RobotIndex::kPointsPerCell, 0.5);
  for (int c = 0; c < cells; ++c) {
    for (int e = index.cell_start[c]; e < index.cell_start[c + 1]; ++e) {
      const int i = index.id[e];
      EXPECT_EQ(index.CellY(p.y[i]) * index.cells_x + index.CellX(p.x[i]), c);
      EXPECT_EQ(index.sorted_x[e], p.x[i]);
      EXPECT_EQ(index.sorted_y[e], p.y[i]);
      if (e > index.cell_start[c]) {
        EXPECT_LT(index.id[e - 1], i);
      }
    }
  }
}

}  // namespace
}  // namespace mrcov::kernels
