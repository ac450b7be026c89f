// The indexed Voronoi partition against brute force (kernels::AssignNearest and
// kernels::AssignAndAccumulate): owners equal exactly, sums within 1e-12 relative, on generic,
// clustered, far-away and exactly tied robots.

#include "kernels/partition_indexed.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/rng.h"
#include "kernels/partition.h"
#include "kernels/partition_route.h"
#include "kernels/partition_simd.h"  // internal: the kernel the indexed route runs on each tile

namespace mrcov::kernels {
namespace {

struct Problem {
  Eigen::ArrayXd sx, sy, w, rx, ry;
};

// Samples uniform in [0, 10]^2 with positive weights; robots as the caller sets them.
Problem UniformSamples(uint64_t seed, Eigen::Index n_samples) {
  engine::Rng rng(seed, engine::Stream::kSamples);
  Problem p;
  p.sx.resize(n_samples);
  p.sy.resize(n_samples);
  p.w.resize(n_samples);
  for (Eigen::Index s = 0; s < n_samples; ++s) {
    p.sx[s] = 10.0 * rng.Uniform();
    p.sy[s] = 10.0 * rng.Uniform();
    p.w[s] = 0.1 + rng.Uniform();
  }
  return p;
}

void UniformRobots(uint64_t seed, Eigen::Index n, double lo, double hi, Problem& p) {
  engine::Rng rng(seed, engine::Stream::kObstacleMotion);
  p.rx.resize(n);
  p.ry.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    p.rx[j] = lo + (hi - lo) * rng.Uniform();
    p.ry[j] = lo + (hi - lo) * rng.Uniform();
  }
}

void ExpectNear(double actual, double expected, const char* what, Eigen::Index robot) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected)) << what << ", robot " << robot;
}

// Owners exactly brute force's, sums within 1e-12 relative (the terms are positive: samples in
// the positive quadrant, positive weights; only the order of the additions differs), empty
// cells exactly where brute force has them, for the default tile size and two others.
void ExpectIndexedEqualsBruteForce(const Problem& p) {
  const Eigen::Index n = p.rx.size();
  Eigen::ArrayXi expected(p.sx.size());
  AssignNearest(p.sx, p.sy, p.rx, p.ry, expected);
  Eigen::ArrayXd mass(n), mx(n), my(n);
  const double objective = AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});

  RobotIndex robots;
  robots.Reserve(n);
  robots.Build(p.rx, p.ry);
  for (Eigen::Index tile_size :
       {DefaultTileSize(p.sx.size(), n), Eigen::Index{32}, Eigen::Index{1000}}) {
    SCOPED_TRACE(testing::Message() << "tile size " << tile_size);
    SampleTiles tiles;
    MakeSampleTiles(p.sx, p.sy, p.w, tile_size, tiles);
    IndexedScratch scratch;
    scratch.Reserve(n, tiles);
    Eigen::ArrayXi owner = Eigen::ArrayXi::Constant(p.sx.size(), -1);
    AssignNearestIndexed(tiles, robots, p.rx, p.ry, scratch, owner);
    for (Eigen::Index s = 0; s < p.sx.size(); ++s) {
      ASSERT_EQ(owner[s], expected[s]) << "sample " << s;
    }
    Eigen::ArrayXd imass(n), imx(n), imy(n);
    const double iobjective =
        AssignAndAccumulateIndexed(tiles, robots, p.rx, p.ry, scratch, {imass, imx, imy});
    ExpectNear(iobjective, objective, "objective", -1);
    for (Eigen::Index j = 0; j < n; ++j) {
      ExpectNear(imass[j], mass[j], "mass", j);
      ExpectNear(imx[j], mx[j], "moment_x", j);
      ExpectNear(imy[j], my[j], "moment_y", j);
      EXPECT_EQ(imass[j] == 0.0, mass[j] == 0.0) << "robot " << j;
    }
  }
}

const Eigen::Index kRobotCounts[] = {1, 2, 5, 50, 500, 3000};

TEST(PartitionIndexed, EqualsBruteForceOnRandomInputs) {
  for (Eigen::Index n : kRobotCounts) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    Problem p = UniformSamples(static_cast<uint64_t>(n), 20011);
    UniformRobots(static_cast<uint64_t>(n), n, -1.0, 11.0, p);
    ExpectIndexedEqualsBruteForce(p);
  }
}

// Sample counts around the tiles' vector groups, down to a single sample.
TEST(PartitionIndexed, EqualsBruteForceForAnySampleCount) {
  for (Eigen::Index s : {1, 31, 32, 33, 65, 1000}) {
    SCOPED_TRACE(testing::Message() << s << " samples");
    Problem p = UniformSamples(static_cast<uint64_t>(s) + 7, s);
    UniformRobots(static_cast<uint64_t>(s), 40, 0.0, 10.0, p);
    ExpectIndexedEqualsBruteForce(p);
  }
}

// All robots in a small cluster (a corner of the samples), some of them coincident.
TEST(PartitionIndexed, EqualsBruteForceOnClusteredRobots) {
  for (Eigen::Index n : kRobotCounts) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    Problem p = UniformSamples(100 + static_cast<uint64_t>(n), 20011);
    UniformRobots(static_cast<uint64_t>(n), n, 1.0, 1.3, p);
    if (n >= 5) {
      p.rx.tail(n / 5) = p.rx.head(n / 5);
      p.ry.tail(n / 5) = p.ry.head(n / 5);
    }
    ExpectIndexedEqualsBruteForce(p);
  }
}

// Robots far outside the sample region, on one side and all around.
TEST(PartitionIndexed, EqualsBruteForceOnRobotsOutsideTheSamples) {
  for (Eigen::Index n : kRobotCounts) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    Problem p = UniformSamples(200 + static_cast<uint64_t>(n), 20011);
    UniformRobots(static_cast<uint64_t>(n), n, 30.0, 60.0, p);
    ExpectIndexedEqualsBruteForce(p);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
      p.rx[j] = 5.0 + 40.0 * std::cos(angle);
      p.ry[j] = 5.0 + 40.0 * std::sin(angle);
    }
    ExpectIndexedEqualsBruteForce(p);
  }
}

// Samples clustered too (a Gaussian blob and a thin line): the tiles follow the samples.
TEST(PartitionIndexed, EqualsBruteForceOnClusteredSamples) {
  engine::Rng rng(5, engine::Stream::kSamples);
  Problem p = UniformSamples(6, 20000);
  for (Eigen::Index s = 0; s < 15000; ++s) {
    p.sx[s] = 3.0 + 0.2 * rng.Normal();
    p.sy[s] = 7.0 + 0.2 * rng.Normal();
  }
  p.sy.tail(2000).setConstant(9.5);
  for (Eigen::Index n : kRobotCounts) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    UniformRobots(300 + static_cast<uint64_t>(n), n, 0.0, 10.0, p);
    ExpectIndexedEqualsBruteForce(p);
  }
}

// Integer samples and robots: squared distances are exact, so samples on a bisector are exactly
// tied, and must go to the lowest index. Robots on even coordinates, so bisectors pass through
// samples; some duplicated, in any index order.
TEST(PartitionIndexed, ExactTiesGoToTheLowestIndex) {
  Problem p;
  const int side = 81;
  p.sx.resize(side * side);
  p.sy.resize(side * side);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      p.sx[r * side + c] = c;
      p.sy[r * side + c] = r;
    }
  }
  p.w = Eigen::ArrayXd::Ones(side * side);
  for (Eigen::Index n : kRobotCounts) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    engine::Rng rng(400 + static_cast<uint64_t>(n), engine::Stream::kSamples);
    p.rx.resize(n);
    p.ry.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      p.rx[j] = 2.0 * std::floor(41.0 * rng.Uniform());
      p.ry[j] = 2.0 * std::floor(41.0 * rng.Uniform());
    }
    if (n >= 5) {
      p.rx.tail(n / 5) = p.rx.head(n / 5).reverse();
      p.ry.tail(n / 5) = p.ry.head(n / 5).reverse();
    }
    ExpectIndexedEqualsBruteForce(p);
  }
  // The hand-made case: x = 2 is the bisector of robots 1 (at 0) and 0 (at 4).
  p.rx.resize(2);
  p.ry.resize(2);
  p.rx << 4.0, 0.0;
  p.ry << 0.0, 0.0;
  RobotIndex robots;
  robots.Reserve(2);
  robots.Build(p.rx, p.ry);
  SampleTiles tiles;
  MakeSampleTiles(p.sx, p.sy, p.w, 64, tiles);
  IndexedScratch scratch;
  scratch.Reserve(2, tiles);
  Eigen::ArrayXi owner(p.sx.size());
  AssignNearestIndexed(tiles, robots, p.rx, p.ry, scratch, owner);
  for (int r = 0; r < side; ++r) EXPECT_EQ(owner[r * side + 2], 0) << "y = " << r;
  EXPECT_EQ(owner[1], 1);
  EXPECT_EQ(owner[3], 0);
}

// Samples at infinity are at infinite distance from every robot: brute force's strict
// comparison never moves them off robot 0, and the tiles holding them keep every robot.
TEST(PartitionIndexed, UnreachableSamplesGoToRobotZero) {
  Problem p = UniformSamples(13, 3000);
  UniformRobots(13, 50, 0.0, 10.0, p);
  const double inf = std::numeric_limits<double>::infinity();
  p.sx[10] = inf;
  p.sy[700] = -inf;
  p.sx[2999] = -inf;
  p.sy[2999] = inf;
  Eigen::ArrayXi expected(p.sx.size());
  AssignNearest(p.sx, p.sy, p.rx, p.ry, expected);
  RobotIndex robots;
  robots.Reserve(50);
  robots.Build(p.rx, p.ry);
  SampleTiles tiles;
  MakeSampleTiles(p.sx, p.sy, p.w, 128, tiles);
  IndexedScratch scratch;
  scratch.Reserve(50, tiles);
  Eigen::ArrayXi owner(p.sx.size());
  AssignNearestIndexed(tiles, robots, p.rx, p.ry, scratch, owner);
  for (Eigen::Index s = 0; s < p.sx.size(); ++s) ASSERT_EQ(owner[s], expected[s]) << "sample " << s;
  EXPECT_EQ(owner[10], 0);
  EXPECT_EQ(owner[700], 0);
  EXPECT_EQ(owner[2999], 0);
}

// A drifting density changes the weights only: SetTileWeights refreshes them.
TEST(PartitionIndexed, SetTileWeightsFollowsNewWeights) {
  Problem p = UniformSamples(9, 5000);
  UniformRobots(9, 100, 0.0, 10.0, p);
  SampleTiles tiles;
  MakeSampleTiles(p.sx, p.sy, p.w, DefaultTileSize(5000, 100), tiles);
  p.w = (p.sx * 0.3).sin() + 1.5;
  SetTileWeights(p.w, tiles);
  RobotIndex robots;
  robots.Reserve(100);
  robots.Build(p.rx, p.ry);
  IndexedScratch scratch;
  scratch.Reserve(100, tiles);
  Eigen::ArrayXd mass(100), mx(100), my(100), imass(100), imx(100), imy(100);
  const double h = AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});
  const double ih =
      AssignAndAccumulateIndexed(tiles, robots, p.rx, p.ry, scratch, {imass, imx, imy});
  ExpectNear(ih, h, "objective", -1);
  for (Eigen::Index j = 0; j < 100; ++j) ExpectNear(imass[j], mass[j], "mass", j);
}

// Every sample lands in exactly one tile, inside the tile's box; tiles hold at most the tile
// size (plus padding of zero weight), padded to the kernel's groups.
TEST(PartitionIndexed, TilesPartitionTheSamples) {
  const Problem p = UniformSamples(10, 10007);
  SampleTiles tiles;
  MakeSampleTiles(p.sx, p.sy, p.w, 200, tiles);
  std::vector<int> seen(10007, 0);
  for (Eigen::Index t = 0; t + 1 < tiles.begin.size(); ++t) {
    const Eigen::Index size = tiles.begin[t + 1] - tiles.begin[t];
    EXPECT_LE(size, 256);
    EXPECT_EQ(size % 4, 0);
    for (Eigen::Index s = tiles.begin[t]; s < tiles.begin[t + 1]; ++s) {
      EXPECT_GE(tiles.x[s], tiles.min_x[t]);
      EXPECT_LE(tiles.x[s], tiles.max_x[t]);
      EXPECT_GE(tiles.y[s], tiles.min_y[t]);
      EXPECT_LE(tiles.y[s], tiles.max_y[t]);
      if (tiles.source[s] < 0) {
        EXPECT_EQ(tiles.weight[s], 0.0);
        continue;
      }
      ++seen[static_cast<size_t>(tiles.source[s])];
      EXPECT_EQ(tiles.x[s], p.sx[tiles.source[s]]);
      EXPECT_EQ(tiles.weight[s], p.w[tiles.source[s]]);
    }
  }
  for (int count : seen) ASSERT_EQ(count, 1);
}

TEST(PartitionIndexed, AutoChoosesAndMatchesBruteForce) {
  for (Eigen::Index n : {2, 5, 500}) {
    Problem p = UniformSamples(11, 20000);
    UniformRobots(12, n, 0.0, 10.0, p);
    SampleTiles tiles;
    MakeSampleTiles(p.sx, p.sy, p.w, DefaultTileSize(20000, n), tiles);
    IndexedScratch scratch;
    scratch.Reserve(n, tiles);
    Eigen::ArrayXd mass(n), mx(n), my(n), amass(n), amx(n), amy(n);
    const double h = AssignAndAccumulate(p.sx, p.sy, p.w, p.rx, p.ry, {mass, mx, my});
    const RouteData data{nullptr, &tiles, &scratch};
    const double ah = AssignAndAccumulateBy(FastestRoute(nullptr, tiles.n_samples, n), data, p.sx,
                                            p.sy, p.w, p.rx, p.ry, {amass, amx, amy});
    ExpectNear(ah, h, "objective", -1);
    for (Eigen::Index j = 0; j < n; ++j) ExpectNear(amass[j], mass[j], "mass", j);
    EXPECT_EQ(IndexedRouteWins(tiles.n_samples, n), n >= kIndexedMinRobots);  // S n >= 1e5 here
    // Few samples: brute force until S n reaches kIndexedMinPairs.
    SampleTiles few;
    MakeSampleTiles(p.sx.head(1000), p.sy.head(1000), p.w.head(1000), 128, few);
    EXPECT_FALSE(IndexedRouteWins(few.n_samples, 8));
    EXPECT_TRUE(IndexedRouteWins(few.n_samples, 12));
    // Brute force by that route, bit for bit.
    EXPECT_EQ(AssignAndAccumulateBy(Route::kBruteForce, data, p.sx, p.sy, p.w, p.rx, p.ry,
                                    {amass, amx, amy}),
              h);
  }
}

}  // namespace
}  // namespace mrcov::kernels

namespace mrcov::kernels {
namespace {

// The cells' sums are the same bit for bit whether H is computed or not: without it, tiles with
// a single candidate take their precomputed single-owner sums, and the others run the kernel
// without the objective. Few robots (the search among all robots) and many (the bucket grid).
TEST(IndexedPartition, SumsWithoutTheObjectiveAreTheSameBits) {
  for (Eigen::Index n : {1, 2, 3, 5, 8, 9, 40}) {
    SCOPED_TRACE(testing::Message() << n << " robots");
    Problem p = UniformSamples(90 + n, 20000);
    UniformRobots(91 + n, n, 0.0, 10.0, p);
    SampleTiles tiles;
    MakeSampleTiles(p.sx, p.sy, p.w, DefaultTileSize(p.sx.size(), n), tiles);
    ASSERT_TRUE(tiles.single_sums_valid);
    IndexedScratch scratch;
    scratch.Reserve(n, tiles);
    RobotIndex robots;
    robots.Reserve(n);
    robots.Build(p.rx, p.ry);
    Eigen::ArrayXd mass(n), mx(n), my(n), mass2(n), mx2(n), my2(n);
    const double h = AssignAndAccumulateIndexed(tiles, robots, p.rx, p.ry, scratch, {mass, mx, my});
    const double none = AssignAndAccumulateIndexed(tiles, robots, p.rx, p.ry, scratch,
                                                   {mass2, mx2, my2}, /*objective=*/false);
    EXPECT_TRUE(std::isfinite(h));
    EXPECT_TRUE(std::isnan(none));
    for (Eigen::Index j = 0; j < n; ++j) {
      EXPECT_EQ(std::bit_cast<uint64_t>(mass2[j]), std::bit_cast<uint64_t>(mass[j])) << j;
      EXPECT_EQ(std::bit_cast<uint64_t>(mx2[j]), std::bit_cast<uint64_t>(mx[j])) << j;
      EXPECT_EQ(std::bit_cast<uint64_t>(my2[j]), std::bit_cast<uint64_t>(my[j])) << j;
    }
    // A drifting density's new weights invalidate the precomputed sums.
    SetTileWeights(p.w, tiles);
    EXPECT_FALSE(tiles.single_sums_valid);
  }
}

// The register kernel's sums for the robots that own samples do not depend on which robots
// owning none are among its robots (up to kRegisterRobots): the premise of every candidate
// search of the indexed route, whose sets differ in such robots only.
TEST(IndexedPartition, RobotsOwningNoSampleChangeNoSum) {
  Problem p = UniformSamples(5, 4096);
  UniformRobots(6, 3, 0.0, 10.0, p);
  Eigen::ArrayXd rx(8), ry(8);
  // Robots 0, 2 and 5 are the problem's; the others far away, owning nothing.
  rx << p.rx[0], 1e3, p.rx[1], 2e3, -1e3, p.rx[2], 3e3, 1e4;
  ry << p.ry[0], 1e3, p.ry[1], -2e3, 5e2, p.ry[2], 3e3, 1e4;
  for (bool objective : {true, false}) {
    double few_sums[3][3] = {};
    simd::Sums few{few_sums[0], few_sums[1], few_sums[2]};
    simd::Fused(simd::Problem<double>{p.sx.data(), p.sy.data(), p.w.data(), p.sx.size(),
                                      p.rx.data(), p.ry.data(), 3},
                few, objective);
    double all_sums[3][8] = {};
    simd::Sums all{all_sums[0], all_sums[1], all_sums[2]};
    simd::Fused(simd::Problem<double>{p.sx.data(), p.sy.data(), p.w.data(), p.sx.size(), rx.data(),
                                      ry.data(), 8},
                all, objective);
    const int at[3] = {0, 2, 5};
    for (int sum = 0; sum < 3; ++sum) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(std::bit_cast<uint64_t>(all_sums[sum][at[j]]),
                  std::bit_cast<uint64_t>(few_sums[sum][j]))
            << "sum " << sum << ", robot " << j;
      }
      for (int j : {1, 3, 4, 6, 7}) EXPECT_EQ(all_sums[sum][j], 0.0) << "far robot " << j;
    }
    if (objective) {
      EXPECT_EQ(std::bit_cast<uint64_t>(all.objective), std::bit_cast<uint64_t>(few.objective));
    }
  }
}

}  // namespace
}  // namespace mrcov::kernels
