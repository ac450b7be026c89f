#include "kernels/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mrcov::kernels {

double SignedArea(const Eigen::Ref<const Eigen::ArrayXd>& x,
                  const Eigen::Ref<const Eigen::ArrayXd>& y) {
  const Eigen::Index n = x.size();
  double twice_area = 0.0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index next = (v + 1) % n;
    twice_area += x[v] * y[next] - x[next] * y[v];
  }
  return 0.5 * twice_area;
}

bool IsStrictlyConvex(const Eigen::Ref<const Eigen::ArrayXd>& x,
                      const Eigen::Ref<const Eigen::ArrayXd>& y) {
  const Eigen::Index n = x.size();
  if (n < 3) return false;
  const double scale = std::max((x.maxCoeff() - x.minCoeff()), (y.maxCoeff() - y.minCoeff()));
  if (!(scale > 0.0)) return false;
  // The largest coordinate, which bounds the rounding of each edge vector.
  const double magnitude = std::max(x.abs().maxCoeff(), y.abs().maxCoeff());
  int sign = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index a = v;
    const Eigen::Index b = (v + 1) % n;
    const Eigen::Index c = (v + 2) % n;
    const double e1x = x[b] - x[a];
    const double e1y = y[b] - y[a];
    const double e2x = x[c] - x[b];
    const double e2y = y[c] - y[b];
    const double cross = e1x * e2y - e1y * e2x;
    // A corner is flat when it turns by less than 1e-12 radians (relative to its own edges, so
    // that the test depends neither on units nor on how many vertices share the turning: a
    // circle of 1e5 vertices turns by 6e-5 at each), or by less than the rounding of its edge
    // vectors could make it appear to.
    const double l1 = std::hypot(e1x, e1y);
    const double l2 = std::hypot(e2x, e2y);
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * magnitude * (l1 + l2);
    const double tolerance = std::max(1e-12 * l1 * l2, rounding);
    if (!(std::abs(cross) > tolerance)) return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  // Turning the same way at every corner is not enough: a star turns one way twice round.
  double turning = 0.0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index b = (v + 1) % n;
    const Eigen::Index c = (v + 2) % n;
    const double h1 = std::atan2(y[b] - y[v], x[b] - x[v]);
    const double h2 = std::atan2(y[c] - y[b], x[c] - x[b]);
    double d = h2 - h1;
    while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    turning += d;
  }
  return std::abs(std::abs(turning) - 2 * std::numbers::pi) < 1e-6;
}

ConvexPolygon MakeConvexPolygon(const Eigen::Ref<const Eigen::ArrayXd>& x,
                                const Eigen::Ref<const Eigen::ArrayXd>& y) {
  const Eigen::Index n = x.size();
  ConvexPolygon polygon;
  polygon.x.resize(n);
  polygon.y.resize(n);
  const bool counter_clockwise = SignedArea(x, y) > 0.0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index source = counter_clockwise ? v : (n - 1 - v);
    polygon.x[v] = x[source];
    polygon.y[v] = y[source];
  }
  polygon.normal_x.resize(n);
  polygon.normal_y.resize(n);
  polygon.offset.resize(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index next = (v + 1) % n;
    const double ex = polygon.x[next] - polygon.x[v];
    const double ey = polygon.y[next] - polygon.y[v];
    const double length = std::hypot(ex, ey);
    // Left of a counter-clockwise edge is inside.
    polygon.normal_x[v] = -ey / length;
    polygon.normal_y[v] = ex / length;
    polygon.offset[v] = polygon.normal_x[v] * polygon.x[v] + polygon.normal_y[v] * polygon.y[v];
  }
  return polygon;
}

bool Contains(const ConvexPolygon& polygon, double qx, double qy) {
  for (Eigen::Index v = 0; v < polygon.x.size(); ++v) {
    if (polygon.normal_x[v] * qx + polygon.normal_y[v] * qy < polygon.offset[v]) return false;
  }
  return true;
}

void InsideAfterStep(const ConvexPolygon& polygon, double x, double y,
                     const Eigen::Ref<const Eigen::ArrayXd>& vx,
                     const Eigen::Ref<const Eigen::ArrayXd>& vy, double dt,
                     Eigen::Ref<Eigen::Array<bool, Eigen::Dynamic, 1>> inside) {
  inside.setConstant(true);
  for (Eigen::Index v = 0; v < polygon.x.size(); ++v) {
    // Contains's products and sum, element by element: the point first, then its projection.
    inside = inside && !(polygon.normal_x[v] * (x + vx * dt) + polygon.normal_y[v] * (y + vy * dt) <
                         polygon.offset[v]);
  }
}

void ProjectInto(const ConvexPolygon& polygon, double& qx, double& qy) {
  if (Contains(polygon, qx, qy)) return;
  // Outside a convex polygon the closest point lies on the boundary: the best edge projection.
  NearestBoundaryPoint(polygon, qx, qy, qx, qy);
}

double NearestBoundaryPoint(const ConvexPolygon& polygon, double qx, double qy, double& px,
                            double& py) {
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_x = qx;
  double best_y = qy;
  const Eigen::Index n = polygon.x.size();
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index next = (v + 1) % n;
    const double ex = polygon.x[next] - polygon.x[v];
    const double ey = polygon.y[next] - polygon.y[v];
    double t = ((qx - polygon.x[v]) * ex + (qy - polygon.y[v]) * ey) / (ex * ex + ey * ey);
    t = std::clamp(t, 0.0, 1.0);
    const double ox = polygon.x[v] + t * ex;
    const double oy = polygon.y[v] + t * ey;
    const double d2 = (qx - ox) * (qx - ox) + (qy - oy) * (qy - oy);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_x = ox;
      best_y = oy;
    }
  }
  px = best_x;
  py = best_y;
  return best_d2;
}

}  // namespace mrcov::kernels
