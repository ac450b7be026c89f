#pragma once
// The points of a bucket grid (kernels/robot_index.h) nearest first, roughly: the cells in
// rings around the query's cell, so that a search for the k nearest can stop once no point
// left can be nearer than the k-th it has. The points' set and the caller's choice among them
// are those of a full scan; only how many points are visited changes.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "kernels/robot_index.h"

namespace mrcov::kernels {

// Calls visit(j, x_j, y_j) (the grid's copies of the point's coordinates, bit for bit the
// inputs) for the points of `index` ring by ring around the cell of (qx, qy) (ring m: the
// cells at Chebyshev distance m from it, in no particular order within a ring), and after each
// ring calls stop(lower2), lower2 a lower bound of dx*dx + dy*dy (dx = x_j - qx, dy = y_j - qy,
// as computed in doubles) over every point not visited yet; returns when stop says so or every
// cell has been visited. Coordinates must be finite. Allocates nothing.
//
// The bound: a point not visited after ring m is in a column (or row) more than m away from
// the query's, so |x_j - qx| is at least m cells, up to the rounding of the cells' computation
// (CellX, whose clamping only moves the query's cell towards the points), which the margins of
// 1e-9 (relative, and absolute in the coordinates' magnitude) exceed by far.
template <class Visit, class Stop>
void VisitInRings(const RobotIndex& index, double qx, double qy, Visit&& visit, Stop&& stop) {
  if (index.n_points == 0) return;
  const int cx = index.CellX(qx);
  const int cy = index.CellY(qy);
  const int last_x = index.cells_x - 1;
  const int last_y = index.cells_y - 1;
  const int* start = index.cell_start.data();
  const int stride = index.cells_x;
  auto visit_range = [&](int row, int c0, int c1) {
    const int end = start[row * stride + c1 + 1];
    for (int e = start[row * stride + c0]; e < end; ++e)
      visit(static_cast<Eigen::Index>(index.id[e]), index.sorted_x[e], index.sorted_y[e]);
  };
  const double magnitude = std::abs(index.origin_x) + std::abs(index.origin_y) + std::abs(qx) +
                           std::abs(qy) + (index.cells_x + index.cells_y) * index.cell_size;
  for (int m = 0;; ++m) {
    const int c0 = std::max(cx - m, 0);
    const int c1 = std::min(cx + m, last_x);
    if (cy - m >= 0) visit_range(cy - m, c0, c1);
    if (m > 0 && cy + m <= last_y) visit_range(cy + m, c0, c1);
    if (m > 0) {
      const int r0 = std::max(cy - m + 1, 0);
      const int r1 = std::min(cy + m - 1, last_y);
      for (int row = r0; row <= r1; ++row) {
        if (cx - m >= 0) visit_range(row, cx - m, cx - m);
        if (cx + m <= last_x) visit_range(row, cx + m, cx + m);
      }
    }
    if (cx - m <= 0 && cx + m >= last_x && cy - m <= 0 && cy + m >= last_y) return;
    const double lower = m * index.cell_size * (1.0 - 1e-9) - 1e-9 * magnitude;
    if (stop(lower > 0.0 ? lower * lower * (1.0 - 1e-9) : 0.0)) return;
  }
}

}  // namespace mrcov::kernels
