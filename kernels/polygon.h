#pragma once
// Convex polygon geometry: the bound every robot, obstacle and sample lives in.

#include <Eigen/Core>

namespace mrcov::kernels {

// A convex polygon with counter-clockwise vertices, with each edge's inward half-plane
// precomputed: a point q is inside when normal_x*q.x + normal_y*q.y >= offset on every edge.
struct ConvexPolygon {
  Eigen::ArrayXd x;         // (n_vertices) counter-clockwise
  Eigen::ArrayXd y;         // (n_vertices)
  Eigen::ArrayXd normal_x;  // (n_vertices) inward unit normal of edge v -> v+1
  Eigen::ArrayXd normal_y;  // (n_vertices)
  Eigen::ArrayXd offset;    // (n_vertices)
};

// Signed area of a simple polygon (shoelace formula): positive when counter-clockwise.
double SignedArea(const Eigen::Ref<const Eigen::ArrayXd>& x,
                  const Eigen::Ref<const Eigen::ArrayXd>& y);

// True when the vertices form a strictly convex polygon in either orientation, with no
// repeated vertex and no zero-area corner.
bool IsStrictlyConvex(const Eigen::Ref<const Eigen::ArrayXd>& x,
                      const Eigen::Ref<const Eigen::ArrayXd>& y);

// Builds the half-plane form from convex vertices in either orientation.
ConvexPolygon MakeConvexPolygon(const Eigen::Ref<const Eigen::ArrayXd>& x,
                                const Eigen::Ref<const Eigen::ArrayXd>& y);

bool Contains(const ConvexPolygon& polygon, double qx, double qy);

// inside[c] = Contains(polygon, x + vx[c] dt, y + vy[c] dt): where each velocity takes a point
// in one step. Vectorised over c with the same roundings as Contains, so equal to it bit for
// bit. Allocates nothing.
void InsideAfterStep(const ConvexPolygon& polygon, double x, double y,
                     const Eigen::Ref<const Eigen::ArrayXd>& vx,
                     const Eigen::Ref<const Eigen::ArrayXd>& vy, double dt,
                     Eigen::Ref<Eigen::Array<bool, Eigen::Dynamic, 1>> inside);

// The closest point of the polygon to q (q itself when inside).
void ProjectInto(const ConvexPolygon& polygon, double& qx, double& qy);

// The point of the polygon's boundary nearest q, (px, py), the best projection of q on an edge
// segment (the first such edge on a tie); returns its squared distance to q.
double NearestBoundaryPoint(const ConvexPolygon& polygon, double qx, double qy, double& px,
                            double& py);

}  // namespace mrcov::kernels
