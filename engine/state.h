#pragma once
// The mutable state of one run and its scratch buffers. Allocated once at the start of a run;
// the step allocates nothing.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "engine/model.h"
#include "engine/rng.h"
#include "engine/velocity_kalman.h"
#include "kernels/density.h"
#include "kernels/orca.h"
#include "kernels/partition_indexed.h"
#include "kernels/robot_index.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::engine {

struct State {
  int k = 0;          // iteration; time is k * dt
  uint64_t seed = 0;  // the run seed: counter-based noise is a function of it

  Eigen::ArrayXd start_x;       // (n_robots) x_i(0), after the task's start noise
  Eigen::ArrayXd start_y;       // (n_robots)
  Eigen::ArrayXd x;             // (n_robots) positions x_i(k)
  Eigen::ArrayXd y;             // (n_robots)
  Eigen::ArrayXd previous_x;    // (n_robots) x_i(k - 1): robots estimate each other's velocity
  Eigen::ArrayXd previous_y;    // (n_robots)
  Eigen::ArrayXd goal_x;        // (n_robots) C_i of the partition of x(k)
  Eigen::ArrayXd goal_y;        // (n_robots)
  Eigen::ArrayXd velocity_x;    // (n_robots) the velocity applied in the last step
  Eigen::ArrayXd velocity_y;    // (n_robots)
  double position_error = 0.0;  // of x(k) against C(x(k))
  double objective = 0.0;       // H(x(k)), eq. 3.10; NaN when not computed at this k
  // Whether H is computed at every k (a trace shows it) or only at k = K (the summary's).
  bool objective_each_step = true;

  Eigen::ArrayXd obstacle_x;                              // (n_obstacles) true position p(k)
  Eigen::ArrayXd obstacle_y;                              // (n_obstacles)
  Eigen::ArrayXd previous_obstacle_x;                     // (n_obstacles) p(k - 1)
  Eigen::ArrayXd previous_obstacle_y;                     // (n_obstacles)
  Eigen::Array<bool, Eigen::Dynamic, 1> obstacle_active;  // (n_obstacles) nominal path in bound
  Eigen::ArrayXi obstacle_exit_iteration;                 // (n_obstacles) -1 while active
  // The last history_length observations per obstacle, newest at row (count - 1) % length.
  Eigen::ArrayXXd history_x;  // (history_length, n_obstacles)
  Eigen::ArrayXXd history_y;  // (history_length, n_obstacles)
  int observation_count = 0;
  Eigen::ArrayXd observed_x;            // (n_obstacles) newest observation
  Eigen::ArrayXd observed_y;            // (n_obstacles)
  Eigen::ArrayXd estimated_velocity_x;  // (n_obstacles) v-hat
  Eigen::ArrayXd estimated_velocity_y;  // (n_obstacles)
  // The arrays of observations above have one column per track, model.n_tracks: one per
  // obstacle (shared observation), or robot i's of obstacle o at i * n_obstacles + o.
  // kalman: each track's filter; empty for the other estimators.
  KalmanTracks kalman;

  // Samples drawn for this run (uniform kind) or weights of a drifting density; empty when the
  // model's static samples are used.
  Eigen::ArrayXd sample_x;       // (n_samples)
  Eigen::ArrayXd sample_y;       // (n_samples)
  Eigen::ArrayXd sample_weight;  // (n_samples)
  // Of the run's own samples (uniform kind), those inside a static obstacle: zero weight.
  Eigen::ArrayXi sample_inside_static;
  // The same samples in tiles when the indexed route partitions them (see TilesOf).
  kernels::SampleTiles tiles;

  // The last partition computed, for a step whose x(k) is bit for bit the same: robots at rest
  // (Lloyd's iteration reaches a fixed point in floating point) repeat it. Static densities
  // only; the samples are the run's for its whole length.
  bool has_partition = false;
  Eigen::ArrayXd partitioned_x;       // (n_robots) the x(k) it was computed for
  Eigen::ArrayXd partitioned_y;       // (n_robots)
  Eigen::ArrayXd partitioned_goal_x;  // (n_robots)
  Eigen::ArrayXd partitioned_goal_y;  // (n_robots)
  double partitioned_error = 0.0;
  double partitioned_objective = 0.0;  // NaN when not computed

  // The model's nominal path while x(k) is still on it (null once it has left, or without one):
  // PartitionAndGoals takes the partition of x(k) from there.
  std::shared_ptr<const NominalPath> nominal_path;

  // The obstacles' motion: each obstacle's own stream, its model's state and its decided step.
  ObstacleMotionState obstacle_motion;
  Rng sensing_rng;
  Rng jitter_rng;  // navigation's preferred_jitter

  // Metrics accumulated over iterations 1..K (MODEL.md §4 step 8).
  Eigen::ArrayXi collisions;      // (n_robots) iterations in contact with an obstacle
  Eigen::ArrayXi events;          // (n_robots) entries into contact
  Eigen::ArrayXi robot_contacts;  // (n_robots) iterations overlapping another robot
  Eigen::Array<bool, Eigen::Dynamic, 1> in_collision;  // (n_robots) at the current iteration
  Eigen::ArrayXd min_separation;  // (n_robots) smallest surface gap to an obstacle
  Eigen::ArrayXd path_length;     // (n_robots)
  Eigen::ArrayXd robot_min_gap;   // (n_robots) smallest surface gap to a robot, capped at 2r
  // Contacts at any instant of a step, the discs moving linearly from k to k + 1: steps in
  // contact with an obstacle, and with another robot.
  Eigen::ArrayXi swept_collisions;      // (n_robots)
  Eigen::ArrayXi swept_robot_contacts;  // (n_robots)
  // Smoothness: the summed |heading change| over steps whose velocity before and after both
  // have a heading, and how many those were; the summed |v(k + 1) - v(k)|^2 / dt^2.
  Eigen::ArrayXd heading_change_sum;    // (n_robots)
  Eigen::ArrayXi heading_steps;         // (n_robots)
  Eigen::ArrayXd squared_acceleration;  // (n_robots)
  // Wall time of stage 5 summed over the run (a timing, not a result).
  double avoidance_seconds = 0.0;
  int last_iteration_above_epsilon = -1;
  // Navigation: the first k at which each robot was within the goal tolerance (-1: not yet),
  // and at which all of them were at once.
  Eigen::ArrayXi arrival_iteration;  // (n_robots)
  int all_arrived_iteration = -1;

  // Kinematics (engine/kinematics.h). Every robot's heading, radians in [-pi, pi]: a holonomic
  // robot's is the direction of its last applied velocity whose speed exceeded 1e-9 v_max
  // (unchanged otherwise), a unicycle's is its own state. A unicycle's forward speed, and the
  // summed |applied - chosen velocity| over its steps.
  Eigen::ArrayXd heading;             // (n_robots)
  Eigen::ArrayXd speed;               // (n_robots) unicycle only, else empty
  Eigen::ArrayXd tracking_error_sum;  // (n_robots) unicycle only, else empty
  // With static obstacles or robots.keep_body_inside (model.world_limits): iterations with the
  // robot's body crossing the bound's edge, and overlapping a static obstacle, and its smallest
  // surface gap to a static obstacle. Empty otherwise.
  Eigen::ArrayXi wall_contacts;    // (n_robots)
  Eigen::ArrayXi static_overlaps;  // (n_robots)
  Eigen::ArrayXd min_static_gap;   // (n_robots)
};

// What the obstacles' bucket grid of the scratch holds: nothing usable (not built, or a kept
// obstacle's position was not finite), the active obstacles' observations, or the true
// positions of the obstacles that count for contact.
enum class ObstacleGridHolds { kNothing, kObservations, kTruePositions };

// Buffers reused by every step.
struct Scratch {
  Eigen::ArrayXd mass;             // (n_robots)
  Eigen::ArrayXd moment_x;         // (n_robots)
  Eigen::ArrayXd moment_y;         // (n_robots)
  Eigen::ArrayXd preferred_x;      // (n_robots) u*
  Eigen::ArrayXd preferred_y;      // (n_robots)
  Eigen::ArrayXd next_velocity_x;  // (n_robots) decided from the old state, committed together
  Eigen::ArrayXd next_velocity_y;  // (n_robots)
  Eigen::ArrayXd candidate_x;      // (n_candidates)
  Eigen::ArrayXd candidate_y;      // (n_candidates)
  Eigen::Array<bool, Eigen::Dynamic, 1> candidate_free;    // (n_candidates)
  Eigen::ArrayXd candidate_gap;                            // (n_candidates)
  Eigen::ArrayXd candidate_first_contact;                  // (n_candidates)
  Eigen::Array<bool, Eigen::Dynamic, 1> candidate_inside;  // (n_candidates) in bound after dt
  Eigen::ArrayXd candidate_d2;                             // (n_candidates) squared distance to u*
  // Avoid scores candidates in groups of kernels::kCandidateGroup, nearest to u* first.
  std::vector<std::pair<double, Eigen::Index>> group_heap;  // (n_groups) groups yet to score
  // Scores against the robot threats alone, merged into the ones above.
  Eigen::Array<bool, Eigen::Dynamic, 1> robot_free;  // (n_candidates)
  Eigen::ArrayXd robot_gap;                          // (n_candidates)
  Eigen::ArrayXd robot_first_contact;                // (n_candidates)
  Eigen::ArrayXd threat_rel_x;   // (n_robots - 1 + n_obstacles + statics + kAgentLinesPadding)
  Eigen::ArrayXd threat_rel_y;   // same
  Eigen::ArrayXd threat_vel_x;   // same
  Eigen::ArrayXd threat_vel_y;   // same
  Eigen::ArrayXd threat_radius;  // same
  Eigen::ArrayXd threat_share;   // same
  // orca: the half-planes of one robot, the fallback's projected lines.
  std::vector<kernels::OrcaLine> orca_lines;      // threats and bound edges at most
  std::vector<kernels::OrcaLine> orca_projected;  // same
  // NearestRobots's buffer: GatherThreats's candidate robots by distance, when it keeps only
  // the nearest, and a reactive obstacle's; sized for every robot whatever the method.
  std::vector<std::pair<double, Eigen::Index>> nearest_robots;  // (n_robots)
  kernels::GaussianMixture density_now;  // the mixture at the current time, drifting density
  // The robots' bucket grid for the threat search, the reactive obstacles and the contact check
  // (when model.index_neighbours; engine/robot_grid.h), and the indices a query returns.
  kernels::RobotIndex robot_index;
  // From kIndexObstaclesFrom obstacles on, a bucket grid of obstacles with their indices, in
  // index order, and the entries a query returns (engine/obstacle_grid.h): the active
  // obstacles' observed positions for the threat search (model.index_obstacles), then the true
  // positions of those that count for contact, for the contact check; obstacle_grid_holds says
  // which, set by the one function that builds it.
  Eigen::ArrayXd indexed_obstacle_x;  // (n_obstacles) with either index, else empty
  Eigen::ArrayXd indexed_obstacle_y;  // same
  Eigen::ArrayXi indexed_obstacle;    // same
  Eigen::ArrayXi near_obstacle;       // same
  kernels::RobotIndex obstacle_index;
  ObstacleGridHolds obstacle_grid_holds = ObstacleGridHolds::kNothing;
  kernels::IndexedScratch indexed;  // the indexed partition's buffers (model.partition_route)
  Eigen::ArrayXi neighbour;         // (n_robots)
  Eigen::ArrayXd obstacle_step;     // (n_obstacles) how far each obstacle moved in the step
  // Unicycle robots: which candidates the robot can reach in one step (engine/kinematics.h).
  Eigen::Array<bool, Eigen::Dynamic, 1> candidate_reachable;  // (n_candidates), else empty
};

// The samples a run integrates over: the model's, or the run's own.
struct SampleView {
  const Eigen::ArrayXd& x;
  const Eigen::ArrayXd& y;
  const Eigen::ArrayXd& weight;
};
SampleView Samples(const Model& model, const State& state);

// The samples of Samples() inside a static obstacle, whose weights are zero.
const Eigen::ArrayXi& SamplesInsideStatic(const Model& model, const State& state);

// Zeroes the weights of the samples inside a static obstacle.
void ZeroInsideStatic(const Eigen::ArrayXi& inside, Eigen::ArrayXd& weight);

// The samples in tiles for the indexed route: the model's, or the run's own (uniform samples,
// or a drifting density's weights).
const kernels::SampleTiles* TilesOf(const Model& model, const State& state);

// The state at k = 0 for a run seed, partitioned, with nothing measured yet.
State MakeState(const Model& model, uint64_t seed);
Scratch MakeScratch(const Model& model);

}  // namespace mrcov::engine
