#pragma once
// The Voronoi partition of grid samples (eqs. 3.2-3.4, 3.10) past brute force: every row of the
// grid crosses each robot's convex cell in one interval of columns, so a row costs a walk over
// its intervals instead of a visit to each sample, and each interval's sums are differences of
// per-row prefix sums. O(rows x intervals x n) per iteration instead of O(S x n).

#include <Eigen/Core>

#include "kernels/partition.h"

namespace mrcov::kernels {

// Grid samples in row form: rows of equally spaced samples sharing one y, consecutive in the
// sample arrays (the layout of GridSamples), with per-row prefix sums of the weighted moments.
struct GridRows {
  Eigen::ArrayXd y;      // (n_rows)
  Eigen::ArrayXd x0;     // (n_rows) x of the row's first sample
  Eigen::ArrayXi begin;  // (n_rows + 1) index of the row's first sample; last: n_samples
  double spacing = 0.0;  // x step between neighbours in a row
  // Per row r, entries begin[r] + r ... begin[r + 1] + r: 0, then the running sums over the
  // row's samples of w, w x, w y and w x^2.
  Eigen::ArrayXd prefix_w;    // (n_samples + n_rows)
  Eigen::ArrayXd prefix_wx;   // (n_samples + n_rows)
  Eigen::ArrayXd prefix_wy;   // (n_samples + n_rows)
  Eigen::ArrayXd prefix_wxx;  // (n_samples + n_rows)
};

// Builds the row form of a sample set; false when the samples are not laid out as such rows
// (then the grid route does not apply). Allocates (set-up only).
bool MakeGridRows(const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                  const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                  const Eigen::Ref<const Eigen::ArrayXd>& sample_weight, GridRows& rows);

// AssignAndAccumulate on the samples `rows` was built from, by walking each row's intervals.
// Owners are brute force's (each interval end is checked by the exact d2 = dx*dx + dy*dy
// comparison, ties to the lowest index); the sums are differences of prefix sums, within about
// 1e-13 relative of brute force's. Overwrites `cells`; allocates nothing.
double AssignAndAccumulateGrid(const GridRows& rows,
                               const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                               const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                               const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                               const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                               CellMomentsRef cells);

// The owners the grid walk assigns (for the tests: they must equal AssignNearest's).
void AssignNearestGrid(const GridRows& rows, const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                       const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                       const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                       const Eigen::Ref<const Eigen::ArrayXd>& robot_y,
                       Eigen::Ref<Eigen::ArrayXi> owner);

// Whether the grid walk is expected to beat the vectorised brute force: rows long enough
// against the number of robots.
// The walk scans the robots (vectorised) a few times per interval, and a row crosses more cells
// the more robots there are; the brute force costs S n vectorised pairs. Measured on
// bench_partition's GridPartition benchmarks, the walk wins when the mean row length is at least
// this constant times n^(1/4) (break-even near 100 samples per row at n = 5, 180 at n = 50 and
// 330 at n = 500).
inline constexpr double kGridRowLengthFactor = 70.0;
bool GridRouteWins(const GridRows& rows, Eigen::Index n_robots);

// Samples per row, on average.
double MeanRowLength(const GridRows& rows);

}  // namespace mrcov::kernels
