#include "engine/plot/geometry.h"

#include <cmath>

namespace mrcov::plot {

Polygon ClipByHalfPlane(const Polygon& polygon, double normal_x, double normal_y, double offset) {
  Polygon out;
  const size_t n = polygon.x.size();
  for (size_t v = 0; v < n; ++v) {
    const size_t next = (v + 1) % n;
    const double ax = polygon.x[v];
    const double ay = polygon.y[v];
    const double bx = polygon.x[next];
    const double by = polygon.y[next];
    // Signed excess over the line: <= 0 is kept.
    const double fa = normal_x * ax + normal_y * ay - offset;
    const double fb = normal_x * bx + normal_y * by - offset;
    if (fa <= 0.0) {
      out.x.push_back(ax);
      out.y.push_back(ay);
    }
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const double t = fa / (fa - fb);
      out.x.push_back(ax + t * (bx - ax));
      out.y.push_back(ay + t * (by - ay));
    }
  }
  if (out.x.size() < 3) return {};
  return out;
}

std::vector<Polygon> VoronoiCells(const kernels::ConvexPolygon& bound,
                                  const std::vector<double>& site_x,
                                  const std::vector<double>& site_y) {
  Polygon whole;
  whole.x.assign(bound.x.data(), bound.x.data() + bound.x.size());
  whole.y.assign(bound.y.data(), bound.y.data() + bound.y.size());
  const size_t n = std::min(site_x.size(), site_y.size());
  std::vector<Polygon> cells(n);
  for (size_t i = 0; i < n; ++i) {
    Polygon cell = whole;
    for (size_t j = 0; j < n && !cell.x.empty(); ++j) {
      if (j == i) continue;
      const double nx = site_x[j] - site_x[i];
      const double ny = site_y[j] - site_y[i];
      if (nx == 0.0 && ny == 0.0) {
        // Coincident sites: the lower index owns the cell.
        if (j < i) cell = {};
        continue;
      }
      // Points nearer site i: (q - midpoint) . (s_j - s_i) <= 0.
      const double offset = nx * 0.5 * (site_x[i] + site_x[j]) + ny * 0.5 * (site_y[i] + site_y[j]);
      cell = ClipByHalfPlane(cell, nx, ny, offset);
    }
    cells[i] = std::move(cell);
  }
  return cells;
}

namespace {

// The point where the field crosses `level` on the edge from a (value fa) to b (value fb).
void Crossing(double ax, double ay, double fa, double bx, double by, double fb, double level,
              double& x, double& y) {
  const double t = (fa == fb) ? 0.5 : (level - fa) / (fb - fa);
  x = ax + t * (bx - ax);
  y = ay + t * (by - ay);
}

}  // namespace

std::vector<Segment> ContourSegments(const Grid& grid, double level) {
  std::vector<Segment> segments;
  for (int j = 0; j + 1 < grid.ny; ++j) {
    for (int i = 0; i + 1 < grid.nx; ++i) {
      // Corners counter-clockwise from the lower left.
      const double f[4] = {grid.At(i, j), grid.At(i + 1, j), grid.At(i + 1, j + 1),
                           grid.At(i, j + 1)};
      if (std::isnan(f[0]) || std::isnan(f[1]) || std::isnan(f[2]) || std::isnan(f[3])) continue;
      const double cx[4] = {grid.CentreX(i), grid.CentreX(i + 1), grid.CentreX(i + 1),
                            grid.CentreX(i)};
      const double cy[4] = {grid.CentreY(j), grid.CentreY(j), grid.CentreY(j + 1),
                            grid.CentreY(j + 1)};
      int code = 0;
      for (int c = 0; c < 4; ++c) code |= (f[c] >= level ? 1 : 0) << c;
      if (code == 0 || code == 15) continue;
      // Crossing points on the four edges (edge e runs from corner e to corner e+1).
      double ex[4], ey[4];
      bool crossed[4];
      for (int e = 0; e < 4; ++e) {
        const int a = e;
        const int b = (e + 1) % 4;
        crossed[e] = (f[a] >= level) != (f[b] >= level);
        if (crossed[e]) Crossing(cx[a], cy[a], f[a], cx[b], cy[b], f[b], level, ex[e], ey[e]);
      }
      const auto add = [&](int e1, int e2) {
        segments.push_back({ex[e1], ey[e1], ex[e2], ey[e2]});
      };
      if (code == 5 || code == 10) {
        // Saddle: all four edges crossed; pair them by the centre's side.
        const double centre = 0.25 * (f[0] + f[1] + f[2] + f[3]);
        const bool centre_high = centre >= level;
        const bool corner0_high = code == 5;
        if (centre_high == corner0_high) {
          add(0, 1);
          add(2, 3);
        } else {
          add(3, 0);
          add(1, 2);
        }
        continue;
      }
      int first = -1;
      for (int e = 0; e < 4; ++e) {
        if (!crossed[e]) continue;
        if (first < 0) {
          first = e;
        } else {
          add(first, e);
        }
      }
    }
  }
  return segments;
}

}  // namespace mrcov::plot
