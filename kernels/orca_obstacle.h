#pragma once
// ORCA against a static convex polygon, edge by edge, with the semantics of RVO2 2.0's obstacle
// lines (the first part of its Agent::computeNewVelocity), computed in double where RVO2 uses
// float. Each edge near the robot gives at most one half-plane of velocities (OrcaLine, its
// permitted side on the left) that keeps the robot's disc out of the edge's velocity obstacle
// truncated at the obstacle horizon: the cone of tangents from the robot to the edge grown by
// the robot's reach, cut off by the edge grown by reach, both scaled by 1 / horizon. Together
// the lines of a polygon forbid its truncated cone, not the half-plane beyond its nearest
// surface point, so that a robot may pass close to a corner.

#include <cstddef>
#include <vector>

#include "kernels/orca.h"
#include "kernels/polygon.h"

namespace mrcov::kernels {

// The robot as its obstacle lines see it.
struct ObstacleAgent {
  Vec2d position;      // its centre, in the polygon's frame
  Vec2d velocity;      // its current velocity: the point each line is chosen nearest to
  double reach = 0.0;  // the distance its centre keeps from the polygon: its radius + clearance
};

// Appends to `lines` the lines of the polygon's edges (counter-clockwise polygon, the robot
// meant to be outside: RVO2's convention for obstacles) that face the robot (its centre strictly
// on their outer side) and whose segments are nearer its centre than `range`, nearest edge first
// (ties in edge order), as RVO2 orders its obstacle neighbours. An edge is skipped when one of the
// lines from `covered_from` on already forbids both of its ends' cut-off discs, so that a polygon's
// edges behind its nearest do not each add a line; pass the index of the first obstacle line of
// this robot to let earlier polygons cover later ones too, as RVO2 does across its obstacles.
//
// An edge the robot's disc already overlaps (its centre within `reach` of it) gives a line
// through the zero velocity: no velocity that approaches it further, at its nearer end or along
// its outward normal. A robot whose centre is inside the polygon or on its surface gets one such
// line, against the edge nearest it, and no other. As in RVO2, a velocity exactly at an end's
// cut-off centre (vertex - position) / time_horizon_obst has no direction to push in, and its line
// is NaN. Returns how many lines were appended; allocates nothing when `lines` has the capacity for
// one more line per edge.
std::size_t AppendPolygonObstacleLines(const ConvexPolygon& polygon, const ObstacleAgent& agent,
                                       double time_horizon_obst, double range,
                                       std::size_t covered_from, std::vector<OrcaLine>& lines);

}  // namespace mrcov::kernels
