#pragma once
// Stage 5, avoidance, inside the engine: the threat-gathering stage every method shares and the
// methods themselves, one file each. Step calls Avoid (engine/step.h), which switches on
// model.avoidance.

#include <Eigen/Core>

#include "engine/model.h"
#include "engine/nearest_robots.h"
#include "engine/state.h"

namespace mrcov::engine {

// The threats of one robot in the scratch threat arrays (threat_*): obstacles in
// [0, obstacles), robots in [obstacles, obstacles + robots), each in index order (the robots
// nearest first when GatherThreats is asked for that order).
struct ThreatCounts {
  Eigen::Index obstacles = 0;
  Eigen::Index robots = 0;
  // Of the obstacles, the last ones are the static obstacles (at rest, share 1): discs, then
  // `static_polygons` polygons, each as the nearest point of its surface with radius
  // r_i + clearance.
  Eigen::Index static_obstacles = 0;
  Eigen::Index static_polygons = 0;
};

// The threats of robot i whose centres are nearer than `range`: active obstacles as observed
// (position and estimated velocity), then other robots (positions and last velocities) when
// model.robots_are_threats. Relative positions p_B - x_i; radius r_i + r_B + clearance; share
// the part of the avoidance robot i takes (RobotsDef::responsibility). Static obstacles come
// after the moving ones, within `range` of their surfaces. IndexThreats(range) must have been
// called for this step's state. With
// `max_robots` > 0 only the nearest that many robots stay, by observed distance with ties to the
// lower index, in index order or, with RobotOrder::kNearestFirst, nearest first (RVO2's order of
// neighbours).
ThreatCounts GatherThreats(const Model& model, const State& state, Scratch& scratch, Eigen::Index i,
                           double range, Eigen::Index max_robots = 0,
                           RobotOrder order = RobotOrder::kIndex);

// Builds the bucket grids GatherThreats queries for this step's threats within `range`: the
// robots' (model.index_neighbours, robots being threats; engine/robot_grid.h, kept when it holds
// x(k) already) and the observed obstacles' (model.index_obstacles). Allocates nothing.
void IndexThreats(const Model& model, const State& state, Scratch& scratch, double range);

// vo, rvo, hrvo: the sampled velocity obstacles.
void AvoidSampled(const Model& model, State& state, Scratch& scratch);
// orca.
void AvoidOrca(const Model& model, State& state, Scratch& scratch);
// apf.
void AvoidPotentialField(const Model& model, State& state, Scratch& scratch);

}  // namespace mrcov::engine
