#include "kernels/robot_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrcov::kernels {
namespace {

using Index = Eigen::Index;

// A query whose rectangle holds at least 1 / kScanFraction of all points scans them all in index
// order instead: no sort, and a linear pass is as cheap as visiting that many cell entries.
constexpr Index kScanFraction = 8;

// The smallest cell side s with (w / s + 1) (h / s + 1) <= cells, the positive root of
// (cells - 1) s^2 - (w + h) s - w h = 0; infinite when one cell must do.
double SideForCells(double w, double h, double cells) {
  if (!(cells > 1.0) || !(w + h > 0.0)) return std::numeric_limits<double>::infinity();
  const double sum = w + h;
  return (sum + std::sqrt(sum * sum + 4.0 * (cells - 1.0) * w * h)) / (2.0 * (cells - 1.0));
}

}  // namespace

void RobotIndex::Reserve(Index max_points, Index max_cells) {
  if (max_cells <= 0) max_cells = std::max<Index>(16, 4 * max_points);
  cell_start.resize(max_cells + 1);
  for (Eigen::ArrayXi* a : {&id, &cell_of}) a->resize(max_points);
  for (Eigen::ArrayXd* a : {&sorted_x, &sorted_y, &x, &y}) a->resize(max_points);
  n_points = 0;
  cells_x = cells_y = 1;
  cell_start.head(2).setZero();
}

void RobotIndex::Build(const Eigen::Ref<const Eigen::ArrayXd>& x_in,
                       const Eigen::Ref<const Eigen::ArrayXd>& y_in, double requested_cell) {
  const Index n = x_in.size();
  eigen_assert(n <= id.size() && y_in.size() == n);
  n_points = n;
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  if (n > 0) {
    x0 = x1 = x_in[0];
    y0 = y1 = y_in[0];
  }
  for (Index i = 0; i < n; ++i) {
    x[i] = x_in[i];
    y[i] = y_in[i];
    x0 = std::min(x0, x[i]);
    x1 = std::max(x1, x[i]);
    y0 = std::min(y0, y[i]);
    y1 = std::max(y1, y[i]);
  }
  origin_x = x0;
  origin_y = y0;
  const double w = x1 - x0;
  const double h = y1 - y0;

  // The side: about kPointsPerCell points per cell, or the caller's, never more cells than
  // reserved.
  const double capacity = static_cast<double>(cell_start.size() - 1);
  const double fit = SideForCells(w, h, capacity);
  double side =
      requested_cell > 0.0
          ? std::max(requested_cell, fit)
          : SideForCells(w, h, std::min(capacity, static_cast<double>(n) / kPointsPerCell));
  double columns = 1.0, rows = 1.0;
  if (std::isfinite(side)) {
    columns = std::floor(w / side) + 1.0;
    rows = std::floor(h / side) + 1.0;
    // The root is exact only up to rounding: widen the last bit until the grid fits.
    while (columns * rows > capacity) {
      side *= 1.0 + 1e-9;
      columns = std::floor(w / side) + 1.0;
      rows = std::floor(h / side) + 1.0;
    }
  }
  cells_x = static_cast<int>(columns);
  cells_y = static_cast<int>(rows);
  const bool single = cells_x == 1 && cells_y == 1;
  cell_size = single ? std::max(w, h) : side;
  inverse_cell = single ? 0.0 : 1.0 / side;

  // Counting sort: counts, inclusive prefix sums (each cell's end), then the points placed from
  // the last to the first, each cell's cursor moving down to its start, so that indices increase
  // within a cell.
  const int cells = cells_x * cells_y;
  cell_start.head(cells + 1).setZero();
  for (Index i = 0; i < n; ++i) {
    const int c = CellY(y[i]) * cells_x + CellX(x[i]);
    cell_of[i] = c;
    ++cell_start[c];
  }
  int running = 0;
  for (int c = 0; c < cells; ++c) {
    running += cell_start[c];
    cell_start[c] = running;
  }
  cell_start[cells] = static_cast<int>(n);
  for (Index i = n - 1; i >= 0; --i) {
    const int at = --cell_start[cell_of[i]];
    id[at] = static_cast<int>(i);
    sorted_x[at] = x[i];
    sorted_y[at] = y[i];
  }
}

Index NeighboursInAnyOrder(const RobotIndex& index, double qx, double qy, double r, Index skip,
                           Eigen::Ref<Eigen::ArrayXi> out) {
  const double r2 = r * r;
  const Index n = index.n_points;
  if (!(r2 > 0.0) || n == 0) return 0;  // nothing is nearer than 0 (or a NaN radius)
  const double reach = std::abs(r);
  const int cx0 = index.CellX(qx - reach);
  const int cx1 = index.CellX(qx + reach);
  const int cy0 = index.CellY(qy - reach);
  const int cy1 = index.CellY(qy + reach);
  const int* start = index.cell_start.data();
  int* found = out.data();
  Index in_rows = 0;
  for (int cy = cy0; cy <= cy1; ++cy) {
    in_rows += start[cy * index.cells_x + cx1 + 1] - start[cy * index.cells_x + cx0];
  }
  // Both loops below are branch-free (whether a point passes is unpredictable): every entry is
  // written, and the count advances on a pass; it never exceeds the entries visited before, so
  // the writes stay within the n entries of `out`.
  Index count = 0;
  if (in_rows * kScanFraction >= n) {
    for (Index j = 0; j < n; ++j) {
      const double dx = index.x[j] - qx;
      const double dy = index.y[j] - qy;
      found[count] = static_cast<int>(j);
      count += (dx * dx + dy * dy < r2) & (j != skip) ? 1 : 0;
    }
    return count;
  }
  // Each row of the rectangle is one contiguous range of entries.
  for (int cy = cy0; cy <= cy1; ++cy) {
    const int end = start[cy * index.cells_x + cx1 + 1];
    for (int e = start[cy * index.cells_x + cx0]; e < end; ++e) {
      const double dx = index.sorted_x[e] - qx;
      const double dy = index.sorted_y[e] - qy;
      found[count] = index.id[e];
      count += (dx * dx + dy * dy < r2) & (index.id[e] != skip) ? 1 : 0;
    }
  }
  return count;
}

Index Neighbours(const RobotIndex& index, double qx, double qy, double r, Index skip,
                 Eigen::Ref<Eigen::ArrayXi> out) {
  const Index count = NeighboursInAnyOrder(index, qx, qy, r, skip, out);
  // A scan of every point finds them in index order already.
  if (!std::is_sorted(out.data(), out.data() + count)) std::sort(out.data(), out.data() + count);
  return count;
}

}  // namespace mrcov::kernels
