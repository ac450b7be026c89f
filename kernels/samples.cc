#include "kernels/samples.h"

#include <cmath>
#include <vector>

namespace mrcov::kernels {

SamplePoints GridSamples(const ConvexPolygon& polygon, int cells_x, int cells_y) {
  const double x0 = polygon.x.minCoeff();
  const double y0 = polygon.y.minCoeff();
  const double cell_w = (polygon.x.maxCoeff() - x0) / cells_x;
  const double cell_h = (polygon.y.maxCoeff() - y0) / cells_y;
  std::vector<double> xs;
  std::vector<double> ys;
  xs.reserve(static_cast<size_t>(cells_x) * cells_y);
  ys.reserve(static_cast<size_t>(cells_x) * cells_y);
  // Row-major from the bottom row: the order the grid route of the partition relies on.
  for (int row = 0; row < cells_y; ++row) {
    const double qy = y0 + (row + 0.5) * cell_h;
    for (int col = 0; col < cells_x; ++col) {
      const double qx = x0 + (col + 0.5) * cell_w;
      if (Contains(polygon, qx, qy)) {
        xs.push_back(qx);
        ys.push_back(qy);
      }
    }
  }
  SamplePoints points;
  points.x = Eigen::Map<const Eigen::ArrayXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
  points.y = Eigen::Map<const Eigen::ArrayXd>(ys.data(), static_cast<Eigen::Index>(ys.size()));
  return points;
}

void UniformSamples(const ConvexPolygon& polygon,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_triangle,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_a,
                    const Eigen::Ref<const Eigen::ArrayXd>& u_b, Eigen::Ref<Eigen::ArrayXd> x,
                    Eigen::Ref<Eigen::ArrayXd> y) {
  const Eigen::Index n_triangles = polygon.x.size() - 2;
  // Cumulative fan areas; polygons have few vertices, so a small fixed buffer would do, but a
  // linear scan over the vertices costs nothing next to the samples.
  double total = 0.0;
  for (Eigen::Index t = 0; t < n_triangles; ++t) {
    total += 0.5 * ((polygon.x[t + 1] - polygon.x[0]) * (polygon.y[t + 2] - polygon.y[0]) -
                    (polygon.x[t + 2] - polygon.x[0]) * (polygon.y[t + 1] - polygon.y[0]));
  }
  for (Eigen::Index s = 0; s < x.size(); ++s) {
    const double target = u_triangle[s] * total;
    Eigen::Index t = 0;
    double cumulative = 0.0;
    for (; t < n_triangles - 1; ++t) {
      cumulative += 0.5 * ((polygon.x[t + 1] - polygon.x[0]) * (polygon.y[t + 2] - polygon.y[0]) -
                           (polygon.x[t + 2] - polygon.x[0]) * (polygon.y[t + 1] - polygon.y[0]));
      if (target < cumulative) break;
    }
    const double r = std::sqrt(u_a[s]);
    const double a = 1.0 - r;
    const double b = r * (1.0 - u_b[s]);
    const double c = r * u_b[s];
    x[s] = a * polygon.x[0] + b * polygon.x[t + 1] + c * polygon.x[t + 2];
    y[s] = a * polygon.y[0] + b * polygon.y[t + 1] + c * polygon.y[t + 2];
  }
}

}  // namespace mrcov::kernels
