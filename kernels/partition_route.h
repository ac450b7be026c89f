#pragma once
// The three ways to compute the Voronoi partition of the samples (eqs. 3.2-3.4, 3.10) and the
// choice of the fastest for a case. All three give brute force's owners exactly and its sums
// within 1e-12 relative; only their cost differs.

#include <Eigen/Core>

#include "kernels/partition.h"
#include "kernels/partition_grid.h"
#include "kernels/partition_indexed.h"

namespace mrcov::kernels {

enum class Route {
  kBruteForce,  // every sample against every robot, vectorised: O(S n)
  kGridRows,    // grid samples: rows crossing convex cells in intervals (partition_grid.h)
  kIndexed,     // any samples: tiles against nearby robots only (partition_indexed.h)
};

// The grid walk costs about 25-95 ns per row and robot, the indexed route about 0.5-1 ns per
// sample: the walk is the faster of the two while a row holds at least this many samples per
// robot. Measured on bench_partition's GridPartition benchmarks (core 1): at 5 robots the walk
// wins on 316 x 316 (37 against 55 us) and 1000 x 1000 grids (0.24 against 1.1 ms) and loses on
// 100 x 100 (11.4 against 6.6 us); at 50 and 500 robots the indexed route wins on every grid.
inline constexpr double kWalkRowSamplesPerRobot = 50.0;

// The fastest route for n_samples samples and n_robots robots; `rows` is the samples' row form
// when the grid walk applies (grid samples of a static density), else null.
Route FastestRoute(const GridRows* rows, Eigen::Index n_samples, Eigen::Index n_robots);

// The grid walk's and indexed route's set-up, whichever `route` needs (the other is unused).
struct RouteData {
  const GridRows* rows = nullptr;
  const SampleTiles* tiles = nullptr;
  IndexedScratch* scratch = nullptr;
};

// AssignAndAccumulate by `route`. Overwrites `cells`; allocates nothing. Without `objective`
// the indexed route may skip H and return NaN (the others compute it all the same); the cells'
// sums do not change.
double AssignAndAccumulateBy(Route route, const RouteData& data,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_y, CellMomentsRef cells,
                             bool objective = true);

}  // namespace mrcov::kernels
