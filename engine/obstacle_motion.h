#pragma once
// Obstacle motion (docs/model.md, section 9): each obstacle's motion model compiled into flat
// arrays, and its per-run state. The stages that move the obstacles, DecideObstacles and
// MoveObstacles, are declared in engine/step.h and live in engine/obstacle_motion.cc.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/rng.h"
#include "engine/scenario.h"

namespace mrcov::engine {

struct ObstacleMotionModel {
  std::vector<ObstacleMotion> motion;     // (n_obstacles)
  std::vector<ObstacleAtBound> at_bound;  // (n_obstacles) `bounce` for the bounce motion
  Eigen::ArrayXd speed;                   // (n_obstacles) |velocity|
  Eigen::ArrayXd walk_step_std;           // (n_obstacles) random_walk.step_std
  Eigen::ArrayXd walk_speed_max;          // (n_obstacles) random_walk.speed_max
  Eigen::ArrayXd turn_rate_max;           // (n_obstacles) unicycle.turn_rate_max
  Eigen::ArrayXd waypoint_x;              // every obstacle's waypoints, one after the other
  Eigen::ArrayXd waypoint_y;              // same
  Eigen::ArrayXi waypoint_begin;  // (n_obstacles + 1) obstacle o's are [begin[o], begin[o+1])
  Eigen::ArrayXd loop_length;     // (n_obstacles) length of its closed path, 0 without
  // The bound's bounding box: wrap's rectangle (validation allows wrap in rectangles only).
  double box_x0 = 0.0;
  double box_y0 = 0.0;
  double box_width = 0.0;
  double box_height = 0.0;
};

ObstacleMotionModel CompileObstacleMotion(const Scenario& scenario);

struct ObstacleMotionState {
  // Obstacle o's own stream (ObstacleRng): one obstacle's draws never shift another's.
  std::vector<Rng> rng;  // (n_obstacles)
  // The noise-free position at k: the nominal point of line_jitter, the position otherwise.
  Eigen::ArrayXd reference_x;  // (n_obstacles)
  Eigen::ArrayXd reference_y;  // (n_obstacles)
  // line_jitter: the nominal point at t is anchor + velocity (t - anchor_time); the start at
  // t = 0 until a bounce or a wrap moves it.
  Eigen::ArrayXd anchor_x;     // (n_obstacles)
  Eigen::ArrayXd anchor_y;     // (n_obstacles)
  Eigen::ArrayXd anchor_time;  // (n_obstacles)
  // The model's velocity: the nominal one (line_jitter, bounce), the walk's, the unicycle's.
  Eigen::ArrayXd velocity_x;  // (n_obstacles) `velocity` at k = 0
  Eigen::ArrayXd velocity_y;  // (n_obstacles)
  Eigen::ArrayXd heading;     // (n_obstacles) unicycle: psi(k)
  Eigen::ArrayXi waypoint;    // (n_obstacles) waypoints: the index of the corner it heads for
  // Decided from the state at k by DecideObstacles, committed by MoveObstacles.
  Eigen::ArrayXd next_x;                              // (n_obstacles) p(k + 1)
  Eigen::ArrayXd next_y;                              // (n_obstacles)
  Eigen::ArrayXd next_reference_x;                    // (n_obstacles)
  Eigen::ArrayXd next_reference_y;                    // (n_obstacles)
  Eigen::Array<bool, Eigen::Dynamic, 1> next_active;  // (n_obstacles)
  // The velocity of the obstacle's last step, noise-free: (r(k) - r(k-1)) / dt, across the
  // torus for a wrap; the model's velocity at k = 0. A reactive obstacle's own velocity in its
  // ORCA lines (engine/obstacle_avoidance.h).
  Eigen::ArrayXd applied_velocity_x;       // (n_obstacles)
  Eigen::ArrayXd applied_velocity_y;       // (n_obstacles)
  Eigen::ArrayXd next_applied_velocity_x;  // (n_obstacles) decided with next_x
  Eigen::ArrayXd next_applied_velocity_y;  // (n_obstacles)
};

struct Model;

// The state at k = 0: at the model's starts, moving at their velocities.
ObstacleMotionState MakeObstacleMotionState(const Model& model, uint64_t seed);

}  // namespace mrcov::engine
