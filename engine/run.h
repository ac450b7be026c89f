#pragma once
// One run: a pure function of (model, seed), MODEL.md §4 from k = 0 to K.

#include <cstdint>
#include <vector>

#include "engine/model.h"
#include "engine/step.h"

namespace mrcov::engine {

// Every metric of MODEL.md §4 step 8 and the run summary. Per-robot vectors have n_robots
// entries, in the scenario's robot order.
struct RunSummary {
  uint64_t seed = 0;
  std::vector<int> collisions;         // iterations in contact with an obstacle
  std::vector<int> events;             // entries into contact with an obstacle
  std::vector<int> robot_contacts;     // iterations overlapping another robot
  std::vector<double> min_separation;  // smallest surface gap to an obstacle (< 0: overlap)
  std::vector<double> path_length;
  // Smallest surface gap to another robot (< 0: overlap), capped at one robot diameter: the
  // contact check looks no further.
  std::vector<double> robot_min_gap;
  std::vector<int> swept_collisions;      // steps in contact with an obstacle at some instant
  std::vector<int> swept_robot_contacts;  // steps overlapping another robot at some instant
  // Mean |heading change| per step (radians), over the steps with a heading before and after;
  // NaN when there were none.
  std::vector<double> heading_change;
  std::vector<double> mean_squared_acceleration;  // mean over the K steps of |dv / dt|^2
  int total_collisions = 0;
  int total_events = 0;
  int robots_in_collision = 0;  // robots with at least one collision
  double final_position_error = 0.0;
  double final_objective = 0.0;
  bool coverage_complete = false;
  int completion_iteration = -1;     // first k after which the error stays < epsilon; -1: never
  int obstacle_exit_iteration = -1;  // when the last obstacle left the bound; -1: never
  // Navigation only (coverage runs leave them empty and -1); coverage_complete,
  // completion_iteration and final_objective mean nothing in a navigation run.
  bool navigation = false;
  std::vector<int> arrival_iteration;  // first k within the goal tolerance; -1: never
  int all_arrived_iteration = -1;      // first k with every robot there at once; -1: never
  std::vector<double> path_ratio;      // path length over the straight start-goal distance
  // Unicycle robots only (holonomic runs leave it empty): the mean over the K steps of
  // |applied - chosen velocity|, how far the kinematics kept each robot from its avoidance.
  std::vector<double> tracking_error;
  double compute_seconds = 0.0;   // wall time of the run (not part of its results)
  double decision_seconds = 0.0;  // its avoidance stage's wall time per robot-step (likewise)
  // With static obstacles or robots.keep_body_inside (else empty): iterations with the robot's
  // body crossing the bound's edge and overlapping a static obstacle, and its smallest surface
  // gap to a static obstacle (+infinity without any).
  std::vector<int> wall_contacts;
  std::vector<int> static_overlaps;
  std::vector<double> min_static_gap;
  // Each per-robot metric's statistics over the robots (engine/metrics.h, OverRobots), row-major
  // (per-robot metric, statistic); NaN where no robot has a value.
  std::vector<double> over_robots;
};

// Per-iteration record, rows k = 0..K, flattened row-major: entry (k, i) of a per-robot field
// is at k * n_robots + i.
struct Trace {
  Eigen::Index n_robots = 0;
  Eigen::Index n_obstacles = 0;
  std::vector<int> iteration;
  std::vector<double> robot_x, robot_y, goal_x, goal_y;  // (rows * n_robots)
  std::vector<unsigned char> in_collision;               // (rows * n_robots)
  std::vector<double> obstacle_x, obstacle_y;            // (rows * n_obstacles) true
  std::vector<double> observed_x, observed_y;            // (rows * n_obstacles)
  std::vector<unsigned char> obstacle_active;            // (rows * n_obstacles)
  std::vector<double> position_error, objective;         // (rows)
  std::vector<double> heading;  // (rows * n_robots) unicycle runs only, else empty
};

RunSummary Run(const Model& model, uint64_t seed, Trace* trace = nullptr,
               StageProfile* profile = nullptr);

}  // namespace mrcov::engine
