#pragma once
// Geometry for drawing: exact Voronoi cells of a convex bound, and contour lines of a scalar
// field sampled on a regular grid (marching squares).

#include <Eigen/Core>
#include <vector>

#include "kernels/polygon.h"

namespace mrcov::plot {

// A polygon as vertex lists (counter-clockwise for the cells below); empty when it vanished.
struct Polygon {
  std::vector<double> x;
  std::vector<double> y;
};

// The part of `polygon` where normal_x * x + normal_y * y <= offset (Sutherland-Hodgman
// against one half-plane). Convex in, convex out.
Polygon ClipByHalfPlane(const Polygon& polygon, double normal_x, double normal_y, double offset);

// The Voronoi cell of every site within the convex bound: the bound clipped by the
// perpendicular-bisector half-plane of each other site (eq. 3.2, exact). Sites at the same
// position give the whole shared cell to the lowest index, as kernels::AssignNearest does;
// the others get an empty polygon. One polygon per site, in order.
std::vector<Polygon> VoronoiCells(const kernels::ConvexPolygon& bound,
                                  const std::vector<double>& site_x,
                                  const std::vector<double>& site_y);

// A scalar field at the centres of a regular grid: value[j * nx + i] at
// (x0 + (i + 0.5) dx, y0 + (j + 0.5) dy). NaN marks a cell with no value.
struct Grid {
  int nx = 0;
  int ny = 0;
  double x0 = 0.0;
  double y0 = 0.0;
  double dx = 1.0;
  double dy = 1.0;
  std::vector<double> value;  // (ny * nx)

  double CentreX(int i) const { return x0 + (i + 0.5) * dx; }
  double CentreY(int j) const { return y0 + (j + 0.5) * dy; }
  double At(int i, int j) const { return value[static_cast<size_t>(j) * nx + i]; }
};

// A straight piece of a contour line, in data coordinates.
struct Segment {
  double x0, y0, x1, y1;
};

// The contour line value == level, as segments, by marching squares over the square of each
// four neighbouring cell centres with linear interpolation along edges; a saddle is resolved
// by the mean of its four corners. Squares touching a NaN are skipped.
std::vector<Segment> ContourSegments(const Grid& grid, double level);

}  // namespace mrcov::plot
