// The spatial index's per-step functions allocate nothing (STYLE.md: no allocation after
// set-up): RobotIndex::Build, Neighbours, SetTileWeights and the indexed partition. A counter
// (tests/support/allocation_counter.h) armed around the calls must stay at zero.

#include <gtest/gtest.h>

#include "engine/rng.h"
#include "kernels/partition_indexed.h"
#include "kernels/partition_route.h"
#include "kernels/robot_index.h"
#include "tests/support/allocation_counter.h"

namespace mrcov::kernels {
namespace {

Eigen::ArrayXd Uniform(engine::Rng& rng, Eigen::Index n, double scale) {
  Eigen::ArrayXd a(n);
  for (Eigen::Index i = 0; i < n; ++i) a[i] = scale * rng.Uniform();
  return a;
}

TEST(IndexAllocation, CountingAllocatorSeesAllocations) {
  test_support::StartCountingAllocations();
  Eigen::ArrayXd* array = new Eigen::ArrayXd(100);  // operator new, then Eigen's malloc
  EXPECT_EQ(test_support::StopCountingAllocations(), 2);
  delete array;
}

TEST(IndexAllocation, PerStepFunctionsAllocateNothing) {
  engine::Rng rng(1, engine::Stream::kSamples);
  const Eigen::Index n_samples = 20000;
  const Eigen::Index n = 500;
  const Eigen::ArrayXd sx = Uniform(rng, n_samples, 10.0);
  const Eigen::ArrayXd sy = Uniform(rng, n_samples, 10.0);
  const Eigen::ArrayXd w = Uniform(rng, n_samples, 1.0);
  SampleTiles tiles;
  MakeSampleTiles(sx, sy, w, DefaultTileSize(n_samples, n), tiles);
  IndexedScratch scratch;
  scratch.Reserve(n, tiles);
  RobotIndex robots;
  robots.Reserve(n);
  Eigen::ArrayXd mass(n), mx(n), my(n);
  Eigen::ArrayXi owner(n_samples), found(n);
  long counted = 0;
  for (int step = 0; step < 5; ++step) {
    // Robots of different layouts (the grid's shape changes), up to the reserve.
    const Eigen::Index count = step == 2 ? 7 : n;
    const Eigen::ArrayXd rx = Uniform(rng, count, step == 3 ? 0.1 : 12.0);
    const Eigen::ArrayXd ry = Uniform(rng, count, 12.0);
    auto cells = CellMomentsRef{mass.head(count), mx.head(count), my.head(count)};
    test_support::StartCountingAllocations();
    robots.Build(rx, ry);
    robots.Build(rx, ry, 0.3);
    for (Eigen::Index i = 0; i < count; ++i) Neighbours(robots, rx[i], ry[i], 0.5, i, found);
    Neighbours(robots, 5.0, 5.0, 100.0, -1, found);  // the scan over all points
    SetTileWeights(w, tiles);
    robots.Build(rx, ry);
    AssignAndAccumulateIndexed(tiles, robots, rx, ry, scratch, cells);
    AssignNearestIndexed(tiles, robots, rx, ry, scratch, owner);
    AssignAndAccumulateBy(FastestRoute(nullptr, tiles.n_samples, rx.size()),
                          {nullptr, &tiles, &scratch}, sx, sy, w, rx, ry, cells);
    counted += test_support::StopCountingAllocations();
  }
  EXPECT_EQ(counted, 0);
}

}  // namespace
}  // namespace mrcov::kernels
