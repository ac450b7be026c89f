#pragma once
// Static obstacles compiled (scenario.static_obstacles): discs and convex polygons that never
// move, with the geometry every stage asks of them — whether a point is inside, the nearest
// surface point, how deep a robot's body reaches in, and how to move a point back out.

#include <Eigen/Core>
#include <vector>

#include "engine/scenario.h"
#include "kernels/polygon.h"

namespace mrcov::engine {

struct StaticObstacles {
  Eigen::ArrayXd disc_x;                         // (n_discs) centres
  Eigen::ArrayXd disc_y;                         // (n_discs)
  Eigen::ArrayXd disc_radius;                    // (n_discs)
  std::vector<kernels::ConvexPolygon> polygons;  // counter-clockwise

  bool empty() const { return disc_x.size() == 0 && polygons.empty(); }
};

// How many threats the obstacles give a robot at most: one per shape.
inline Eigen::Index StaticThreats(const StaticObstacles& obstacles) {
  return obstacles.disc_x.size() + static_cast<Eigen::Index>(obstacles.polygons.size());
}

// In the scenario's order within each shape: its discs, then its polygons.
StaticObstacles CompileStaticObstacles(const std::vector<StaticObstacleDef>& defs);

// The point of an obstacle's surface nearest to q, and q's signed distance to the surface
// (< 0 inside), with the unit normal pointing out of the obstacle at that point.
struct SurfacePoint {
  double x = 0.0;
  double y = 0.0;
  double distance = 0.0;
  double normal_x = 1.0;
  double normal_y = 0.0;
};

SurfacePoint NearestOnDisc(double cx, double cy, double radius, double qx, double qy);
SurfacePoint NearestOnPolygon(const kernels::ConvexPolygon& polygon, double qx, double qy);

// Whether q is strictly inside an obstacle (a point on the surface is not): a sample there
// carries no density.
bool InsideAny(const StaticObstacles& obstacles, double qx, double qy);

// The smallest signed distance from q to a surface minus `body`: the surface gap of a disc of
// radius `body` at q (< 0: it overlaps one). +infinity without obstacles.
double SurfaceGap(const StaticObstacles& obstacles, double qx, double qy, double body);

// Moves q, obstacle by obstacle in order, to the nearest point at `body` from the obstacle's
// surface when it is nearer than that (or inside).
void PushOut(const StaticObstacles& obstacles, double body, double& qx, double& qy);

// A move from `from` to q that passes through an obstacle (grown by `body`) and ends outside it
// stops where it first enters one: q is moved back along the move to that point. Without this
// a step longer than an obstacle is thick would tunnel through it. A polygon is grown by
// moving its edges out by `body` (its corners mitred, not rounded): near a corner the move may
// stop a little early.
void StopAtFirstEntry(const StaticObstacles& obstacles, double body, double from_x, double from_y,
                      double& qx, double& qy);

// The indices of the points (x, y) inside an obstacle, ascending.
Eigen::ArrayXi SamplesInside(const StaticObstacles& obstacles, const Eigen::ArrayXd& x,
                             const Eigen::ArrayXd& y);

// The bound with every edge moved inwards by `body`: where a disc of that radius has its centre
// while the whole disc is inside. Empty vertices when an edge vanishes or nothing is left.
kernels::ConvexPolygon ShrunkBound(const kernels::ConvexPolygon& bound, double body);

// The signed distance of q inside the bound (the least over its edges; < 0 outside).
double DepthInside(const kernels::ConvexPolygon& bound, double qx, double qy);

}  // namespace mrcov::engine
