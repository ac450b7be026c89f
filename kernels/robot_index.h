#pragma once
// A uniform bucket grid over 2-D points (the robots), rebuilt every step, and the fixed-radius
// neighbour query on it: the threat search of engine/avoidance.cc (GatherThreats) and the
// robot-contact check of engine/step.cc (Measure) in O(n k) per step instead of O(n^2), k the
// number of robots near each robot, and the candidate search of kernels/partition_indexed.h.
//
// Cells are squares of side `cell_size` over the points' bounding box, numbered row by row
// (c = cy * cells_x + cx). A counting sort puts the point indices in cell order, increasing
// within each cell, so the cells of one row of a query rectangle are one contiguous range of
// the sorted arrays. Coordinates must be finite.

#include <Eigen/Core>

namespace mrcov::kernels {

struct RobotIndex {
  // The automatic cell size aims at this many points per cell: a query then visits few empty
  // cells and few far points. One or two measured alike on bench_partition's RobotNeighbours
  // and IndexedPartition benchmarks, four 10-35% slower on the partition; fewer cells are
  // cheaper to build and to clear.
  static constexpr double kPointsPerCell = 2.0;

  // Sizes the storage for up to `max_points` points and `max_cells` cells (0: four per point,
  // at least 16). Allocates: set-up only.
  void Reserve(Eigen::Index max_points, Eigen::Index max_cells = 0);

  // Rebuilds the grid over the points (x_i, y_i), at most the reserved count. `cell_size` <= 0
  // chooses it from the bounding box and the count, about kPointsPerCell points per cell (the
  // partition's choice); a positive `cell_size` (e.g. a query radius, so that a query visits
  // about 3 x 3 cells) is used as given unless the bounding box would then need more cells than
  // reserved, in which case cells grow until it fits. Allocates nothing.
  void Build(const Eigen::Ref<const Eigen::ArrayXd>& x, const Eigen::Ref<const Eigen::ArrayXd>& y,
             double cell_size = 0.0);

  // Cell column or row of a coordinate, clamped into the grid (NaN gives 0). Monotone in the
  // coordinate: the queries rely on it to cover every cell a point in a rectangle can be in.
  int CellX(double x) const { return Clamp((x - origin_x) * inverse_cell, cells_x - 1); }
  int CellY(double y) const { return Clamp((y - origin_y) * inverse_cell, cells_y - 1); }

  Eigen::Index n_points = 0;
  int cells_x = 1;
  int cells_y = 1;
  double origin_x = 0.0;  // lower-left corner of the bounding box
  double origin_y = 0.0;
  double cell_size = 0.0;     // side of a cell
  double inverse_cell = 0.0;  // 1 / cell_size, 0 when there is a single cell

  // Sorted storage: the points of cell c are entries cell_start[c] .. cell_start[c + 1] - 1.
  Eigen::ArrayXi cell_start;  // (max_cells + 1), first cells_x * cells_y + 1 in use
  Eigen::ArrayXi id;          // (max_points) point index of each entry, in cell order
  Eigen::ArrayXd sorted_x;    // (max_points) x of each entry
  Eigen::ArrayXd sorted_y;    // (max_points)
  // Point order: copies of the inputs, and the cell of each point (the sort's scratch).
  Eigen::ArrayXd x;        // (max_points)
  Eigen::ArrayXd y;        // (max_points)
  Eigen::ArrayXi cell_of;  // (max_points)

 private:
  static int Clamp(double c, int last) {
    return c >= 0.0 ? (c < static_cast<double>(last) ? static_cast<int>(c) : last) : 0;
  }
};

// The points j != skip with dx*dx + dy*dy < r*r, where dx = x_j - qx and dy = y_j - qy: the test
// of engine/avoidance.cc's GatherThreats and engine/step.cc's Measure, operation for operation,
// so the set is exactly that of their brute-force loops (r = 0 gives none, an infinite r all).
// Written to `out` (capacity: the number of points) in increasing index order, the loops' order;
// returns the count. Pass skip = -1 to keep every point. Allocates nothing.
//
// Exactness of the cells visited: if the test passes, fl(dx*dx) <= fl(d2) < fl(r*r) (rounding
// is monotone), so |fl(x_j - qx)| < |r|, and as |r| is a double, |x_j - qx| < |r| exactly. The
// query rectangle's edges fl(qx -+ |r|) then bracket x_j (monotone rounding again), and CellX is
// monotone, so the rectangle's columns include x_j's. Likewise in y.
Eigen::Index Neighbours(const RobotIndex& index, double qx, double qy, double r, Eigen::Index skip,
                        Eigen::Ref<Eigen::ArrayXi> out);

// The same set in no particular order (the grid's, or index order when the query scans every
// point): for callers that order it themselves, e.g. nearest first, and need not pay the sort.
Eigen::Index NeighboursInAnyOrder(const RobotIndex& index, double qx, double qy, double r,
                                  Eigen::Index skip, Eigen::Ref<Eigen::ArrayXi> out);

}  // namespace mrcov::kernels
