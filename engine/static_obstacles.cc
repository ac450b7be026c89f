#include "engine/static_obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrcov::engine {

StaticObstacles CompileStaticObstacles(const std::vector<StaticObstacleDef>& defs) {
  StaticObstacles o;
  Eigen::Index discs = 0;
  for (const StaticObstacleDef& d : defs) discs += d.shape == StaticShape::kDisc ? 1 : 0;
  o.disc_x.resize(discs);
  o.disc_y.resize(discs);
  o.disc_radius.resize(discs);
  Eigen::Index disc = 0;
  for (const StaticObstacleDef& d : defs) {
    if (d.shape == StaticShape::kDisc) {
      o.disc_x[disc] = d.centre[0];
      o.disc_y[disc] = d.centre[1];
      o.disc_radius[disc] = d.radius;
      ++disc;
      continue;
    }
    Eigen::ArrayXd x(static_cast<Eigen::Index>(d.vertices.size()));
    Eigen::ArrayXd y(x.size());
    for (size_t v = 0; v < d.vertices.size(); ++v) {
      x[static_cast<Eigen::Index>(v)] = d.vertices[v][0];
      y[static_cast<Eigen::Index>(v)] = d.vertices[v][1];
    }
    o.polygons.push_back(kernels::MakeConvexPolygon(x, y));
  }
  return o;
}

SurfacePoint NearestOnDisc(double cx, double cy, double radius, double qx, double qy) {
  const double dx = qx - cx;
  const double dy = qy - cy;
  const double d = std::hypot(dx, dy);
  SurfacePoint p;
  // At the centre every direction is nearest; +x is taken.
  if (d > 0.0) {
    p.normal_x = dx / d;
    p.normal_y = dy / d;
  }
  p.x = cx + radius * p.normal_x;
  p.y = cy + radius * p.normal_y;
  p.distance = d - radius;
  return p;
}

SurfacePoint NearestOnPolygon(const kernels::ConvexPolygon& polygon, double qx, double qy) {
  const Eigen::Index n = polygon.x.size();
  SurfacePoint p;
  // Inside, the nearest surface point is on the nearest edge's line; outside, it is the best
  // projection on an edge segment.
  double least = std::numeric_limits<double>::infinity();
  Eigen::Index nearest = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    const double depth = polygon.normal_x[v] * qx + polygon.normal_y[v] * qy - polygon.offset[v];
    if (depth < least) {
      least = depth;
      nearest = v;
    }
  }
  if (least > 0.0) {
    p.normal_x = -polygon.normal_x[nearest];
    p.normal_y = -polygon.normal_y[nearest];
    p.x = qx - least * polygon.normal_x[nearest];
    p.y = qy - least * polygon.normal_y[nearest];
    p.distance = -least;
    return p;
  }
  const double best_d2 = kernels::NearestBoundaryPoint(polygon, qx, qy, p.x, p.y);
  p.distance = std::sqrt(best_d2);
  if (p.distance > 0.0) {
    p.normal_x = (qx - p.x) / p.distance;
    p.normal_y = (qy - p.y) / p.distance;
  } else {
    p.normal_x = -polygon.normal_x[nearest];  // on the surface: out through the nearest edge
    p.normal_y = -polygon.normal_y[nearest];
  }
  return p;
}

bool InsideAny(const StaticObstacles& obstacles, double qx, double qy) {
  for (Eigen::Index d = 0; d < obstacles.disc_x.size(); ++d) {
    const double dx = qx - obstacles.disc_x[d];
    const double dy = qy - obstacles.disc_y[d];
    if (dx * dx + dy * dy < obstacles.disc_radius[d] * obstacles.disc_radius[d]) return true;
  }
  for (const kernels::ConvexPolygon& polygon : obstacles.polygons) {
    bool inside = true;
    for (Eigen::Index v = 0; v < polygon.x.size() && inside; ++v) {
      inside = polygon.normal_x[v] * qx + polygon.normal_y[v] * qy > polygon.offset[v];
    }
    if (inside) return true;
  }
  return false;
}

double SurfaceGap(const StaticObstacles& obstacles, double qx, double qy, double body) {
  double gap = std::numeric_limits<double>::infinity();
  for (Eigen::Index d = 0; d < obstacles.disc_x.size(); ++d) {
    gap = std::min(gap, std::hypot(qx - obstacles.disc_x[d], qy - obstacles.disc_y[d]) -
                            obstacles.disc_radius[d]);
  }
  for (const kernels::ConvexPolygon& polygon : obstacles.polygons) {
    gap = std::min(gap, NearestOnPolygon(polygon, qx, qy).distance);
  }
  return gap - body;
}

void PushOut(const StaticObstacles& obstacles, double body, double& qx, double& qy) {
  auto out_of = [&](const SurfacePoint& p) {
    if (!(p.distance < body)) return;
    qx = p.x + body * p.normal_x;
    qy = p.y + body * p.normal_y;
  };
  for (Eigen::Index d = 0; d < obstacles.disc_x.size(); ++d) {
    out_of(
        NearestOnDisc(obstacles.disc_x[d], obstacles.disc_y[d], obstacles.disc_radius[d], qx, qy));
  }
  for (const kernels::ConvexPolygon& polygon : obstacles.polygons) {
    out_of(NearestOnPolygon(polygon, qx, qy));
  }
}

void StopAtFirstEntry(const StaticObstacles& obstacles, double body, double from_x, double from_y,
                      double& qx, double& qy) {
  const double dx = qx - from_x;
  const double dy = qy - from_y;
  const double dd = dx * dx + dy * dy;
  if (!(dd > 0.0)) return;
  // The moves that cross an interior by less than this fraction of the step only graze it.
  constexpr double kGraze = 1e-12;
  double first = 1.0;
  for (Eigen::Index d = 0; d < obstacles.disc_x.size(); ++d) {
    const double reach = obstacles.disc_radius[d] + body;
    const double ax = from_x - obstacles.disc_x[d];
    const double ay = from_y - obstacles.disc_y[d];
    if ((qx - obstacles.disc_x[d]) * (qx - obstacles.disc_x[d]) +
            (qy - obstacles.disc_y[d]) * (qy - obstacles.disc_y[d]) <
        reach * reach) {
      continue;  // ends inside: PushOut's
    }
    const double b = ax * dx + ay * dy;
    const double discriminant = b * b - dd * (ax * ax + ay * ay - reach * reach);
    if (!(discriminant > 0.0)) continue;
    const double root = std::sqrt(discriminant);
    const double t_in = std::max((-b - root) / dd, 0.0);
    const double t_out = std::min((-b + root) / dd, 1.0);
    if (t_out - t_in > kGraze) first = std::min(first, t_in);
  }
  for (const kernels::ConvexPolygon& polygon : obstacles.polygons) {
    if (NearestOnPolygon(polygon, qx, qy).distance < body) continue;  // ends inside: PushOut's
    double t_in = 0.0;
    double t_out = 1.0;
    for (Eigen::Index v = 0; v < polygon.x.size() && t_out - t_in > kGraze; ++v) {
      // Inside edge v's grown half-plane where f0 + t fd > 0.
      const double f0 =
          polygon.normal_x[v] * from_x + polygon.normal_y[v] * from_y - polygon.offset[v] + body;
      const double fd = polygon.normal_x[v] * dx + polygon.normal_y[v] * dy;
      if (fd == 0.0) {
        if (!(f0 > 0.0)) t_out = -1.0;
      } else if (fd > 0.0) {
        t_in = std::max(t_in, -f0 / fd);
      } else {
        t_out = std::min(t_out, -f0 / fd);
      }
    }
    if (t_out - t_in > kGraze) first = std::min(first, t_in);
  }
  if (first < 1.0) {
    qx = from_x + first * dx;
    qy = from_y + first * dy;
  }
}

Eigen::ArrayXi SamplesInside(const StaticObstacles& obstacles, const Eigen::ArrayXd& x,
                             const Eigen::ArrayXd& y) {
  Eigen::Index count = 0;
  for (Eigen::Index s = 0; s < x.size(); ++s) count += InsideAny(obstacles, x[s], y[s]) ? 1 : 0;
  Eigen::ArrayXi inside(count);
  Eigen::Index k = 0;
  for (Eigen::Index s = 0; s < x.size(); ++s) {
    if (InsideAny(obstacles, x[s], y[s])) inside[k++] = static_cast<int>(s);
  }
  return inside;
}

kernels::ConvexPolygon ShrunkBound(const kernels::ConvexPolygon& bound, double body) {
  const Eigen::Index n = bound.x.size();
  Eigen::ArrayXd x(n);
  Eigen::ArrayXd y(n);
  // Vertex v of the shrunk bound: where the moved lines of edges v - 1 and v meet.
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Index before = (v + n - 1) % n;
    const double a1 = bound.normal_x[before];
    const double b1 = bound.normal_y[before];
    const double c1 = bound.offset[before] + body;
    const double a2 = bound.normal_x[v];
    const double b2 = bound.normal_y[v];
    const double c2 = bound.offset[v] + body;
    const double det = a1 * b2 - a2 * b1;
    x[v] = (c1 * b2 - c2 * b1) / det;
    y[v] = (a1 * c2 - a2 * c1) / det;
  }
  const double scale = std::max({bound.x.abs().maxCoeff(), bound.y.abs().maxCoeff(), body});
  // Every vertex must lie on the right side of every moved edge (else an edge vanished), and
  // the vertices must still turn counter-clockwise.
  bool valid = x.allFinite() && y.allFinite() && kernels::IsStrictlyConvex(x, y) &&
               kernels::SignedArea(x, y) > 0.0;
  for (Eigen::Index v = 0; v < n && valid; ++v) {
    for (Eigen::Index e = 0; e < n && valid; ++e) {
      valid = bound.normal_x[e] * x[v] + bound.normal_y[e] * y[v] - bound.offset[e] - body >=
              -1e-9 * scale;
    }
  }
  if (!valid) return {};
  return kernels::MakeConvexPolygon(x, y);
}

double DepthInside(const kernels::ConvexPolygon& bound, double qx, double qy) {
  double depth = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < bound.x.size(); ++v) {
    depth = std::min(depth, bound.normal_x[v] * qx + bound.normal_y[v] * qy - bound.offset[v]);
  }
  return depth;
}

}  // namespace mrcov::engine
