// The grid's points in rings of cells (kernels/robot_index_rings.h): every point once, and the
// bound given after each ring below every point not visited yet, for layouts that stress the
// cells' rounding (large coordinates, lattices on cell edges, queries off the grid).

#include "kernels/robot_index_rings.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/rng.h"

namespace mrcov::kernels {
namespace {

struct Layout {
  Eigen::ArrayXd x, y;
};

// n points: uniform over [lo, lo + side)^2, or on a lattice of spacing `side` / 20 from lo
// (points on the cells' edges when the cell is a multiple of the spacing).
Layout MakeLayout(uint64_t seed, Eigen::Index n, double lo, double side, bool lattice) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Layout p{Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    p.x[i] = lattice ? lo + side / 20.0 * static_cast<double>(i % 20) : lo + side * rng.Uniform();
    p.y[i] = lattice ? lo + side / 20.0 * static_cast<double>(i / 20) : lo + side * rng.Uniform();
  }
  return p;
}

TEST(RobotIndexRings, VisitsEveryPointOnceAndBoundsTheRest) {
  engine::Rng rng(3, engine::Stream::kSamples);
  int stops = 0;
  for (const bool lattice : {false, true}) {
    for (const double lo : {0.0, -50.0, 1e6}) {
      const Layout p = MakeLayout(lattice ? 1 : 2, 400, lo, 100.0, lattice);
      RobotIndex index;
      index.Reserve(400);
      for (const double cell : {0.0, 5.0, 2.5, 40.0, 1e3}) {
        index.Build(p.x, p.y, cell);
        for (int q = 0; q < 30; ++q) {
          // Inside the points' box, and now and then beyond it.
          const double qx = q == 0 ? p.x[7] : lo - 20.0 + 140.0 * rng.Uniform();
          const double qy = q == 0 ? p.y[7] : lo - 20.0 + 140.0 * rng.Uniform();
          std::vector<int> visits(400, 0);
          VisitInRings(
              index, qx, qy,
              [&](Eigen::Index j, double xj, double yj) {
                ++visits[static_cast<size_t>(j)];
                EXPECT_EQ(xj, p.x[j]);
                EXPECT_EQ(yj, p.y[j]);
              },
              [&](double lower2) {
                for (Eigen::Index j = 0; j < 400; ++j) {
                  if (visits[static_cast<size_t>(j)] > 0) continue;
                  const double dx = p.x[j] - qx;
                  const double dy = p.y[j] - qy;
                  EXPECT_GE(dx * dx + dy * dy, lower2) << "point " << j << ", cell " << cell;
                }
                ++stops;
                return false;  // on to the last ring
              });
          for (Eigen::Index j = 0; j < 400; ++j) {
            ASSERT_EQ(visits[static_cast<size_t>(j)], 1) << "point " << j << ", cell " << cell;
          }
        }
      }
    }
  }
  EXPECT_GT(stops, 1000) << "most queries must take several rings";
}

}  // namespace
}  // namespace mrcov::kernels
