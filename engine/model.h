#pragma once
// The immutable model: a validated scenario compiled into flat arrays and derived constants,
// shared const by every run of it.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/nominal_path.h"
#include "engine/obstacle_motion.h"
#include "engine/scenario.h"
#include "engine/static_obstacles.h"
#include "kernels/density.h"
#include "kernels/partition_route.h"
#include "kernels/polygon.h"

namespace mrcov::engine {

// From this many robots on, the robots' bucket grid is taken for the threat search and the
// contact check. bench_partition's RobotNeighbours (results/bench/amd-epyc): at 50 robots the
// all-pairs loop is faster (1.5 against 1.0 G pairs/s), at 500 the grid (12 against 1.2 G).
inline constexpr Eigen::Index kIndexNeighboursFrom = 100;

// From this many obstacles on, the contact check and (obstacles observed in common,
// sensing.obstacle_observation "shared") the threat search take the obstacles near each robot
// from a bucket grid instead of looping over all of them for each robot: 100 obstacles cost a
// 1000-robot orca step about a fifth of its avoidance and half its contact check in the loops
// (bench_scale).
inline constexpr Eigen::Index kIndexObstaclesFrom = 32;

// Grid samples with their weights, computed once and never changed.
struct WeightedSamples {
  Eigen::ArrayXd x;       // (n_samples)
  Eigen::ArrayXd y;       // (n_samples)
  Eigen::ArrayXd weight;  // (n_samples) phi(q) A / S
  // The samples inside a static obstacle, whose weight is zero (a drifting density's too).
  Eigen::ArrayXi inside_static;
};

struct Model {
  Scenario scenario;  // the source, kept for provenance and output
  Algorithm algorithm = Algorithm::kModified;

  double dt = 1.0;
  int iterations = 0;  // K

  kernels::ConvexPolygon bound;
  double bound_area = 0.0;

  kernels::GaussianMixture density;
  Eigen::ArrayXd density_drift_x;  // (n_components) mean velocity
  Eigen::ArrayXd density_drift_y;  // (n_components)
  bool density_varies = false;     // any component drifts: weights are recomputed each step

  SampleKind sample_kind = SampleKind::kGrid;
  Eigen::Index n_samples = 0;
  // Grid samples are identical for every run and computed here, with their weights when the
  // density is static. Uniform samples are drawn per run and this stays null. The largest part
  // of a model (with the tiles below, about 0.5 MB at 100 x 100 cells), so models of the same
  // samples share them (Compile's `like`).
  std::shared_ptr<const WeightedSamples> grid_samples;
  // How PartitionAndGoals computes the partition (samples.partition, `auto` resolved), and the
  // route's set-up shared by every run: the grid rows with their weights' prefix sums (grid
  // walk), or the grid samples in tiles (indexed route; uniform samples are tiled per run).
  kernels::Route partition_route = kernels::Route::kBruteForce;
  std::shared_ptr<const kernels::GridRows> grid_rows;
  std::shared_ptr<const kernels::SampleTiles> sample_tiles;
  Eigen::Index tile_size = 0;  // samples per tile of the indexed route

  Eigen::Index n_robots = 0;
  Eigen::ArrayXd robot_radius;  // (n_robots)
  // Whether the threat search and the contact check query a bucket grid of the robots instead
  // of looping over all pairs: both give the same robots in the same order (see
  // kernels/robot_index.h), so this changes the speed only. On from kIndexNeighboursFrom robots.
  bool index_neighbours = false;
  // Likewise for the obstacles in the threat search (the same obstacles in the same order): on
  // from kIndexObstaclesFrom obstacles observed in common.
  bool index_obstacles = false;
  // And in the contact check, from kIndexObstaclesFrom obstacles however observed.
  bool index_obstacle_contacts = false;
  Eigen::ArrayXd start_x;  // (n_robots)
  Eigen::ArrayXd start_y;  // (n_robots)
  double speed_max = 0.0;
  double gain = 0.0;

  Eigen::Index n_obstacles = 0;
  Eigen::ArrayXd obstacle_radius;                                      // (n_obstacles)
  Eigen::ArrayXd obstacle_start_x;                                     // (n_obstacles)
  Eigen::ArrayXd obstacle_start_y;                                     // (n_obstacles)
  Eigen::ArrayXd obstacle_velocity_x;                                  // (n_obstacles) nominal
  Eigen::ArrayXd obstacle_velocity_y;                                  // (n_obstacles)
  Eigen::ArrayXd obstacle_noise;                                       // (n_obstacles) a * sigma_a
  Eigen::Array<bool, Eigen::Dynamic, 1> obstacle_collides_after_exit;  // (n_obstacles)
  // Each obstacle's motion model and what it does at the bound (engine/obstacle_motion.h).
  ObstacleMotionModel obstacle_motion;

  double observation_noise = 0.0;
  VelocityEstimator velocity_estimator = VelocityEstimator::kFiniteDifference;
  int history_length = 2;  // observations kept per obstacle
  double robot_position_noise = 0.0;
  double robot_velocity_noise = 0.0;

  // What each robot senses (engine/sensing.h). limited_sight: a finite range or a field of view
  // below 360 degrees; otherwise every threat is seen and no test is made.
  bool limited_sight = false;
  double sensing_range = 0.0;  // infinite when unlimited
  bool limited_field_of_view = false;
  double cos_half_field_of_view = -1.0;  // a threat is seen when cos(angle off heading) >= this
  ObstacleObservation obstacle_observation = ObstacleObservation::kShared;
  // Columns of the obstacle tracks (State::history_x): one per obstacle, shared by the robots,
  // or one per robot and obstacle, robot i's of obstacle o at i * n_obstacles + o.
  Eigen::Index n_tracks = 0;
  // per_robot: each robot's word as an observer in the kObstacleObservation stream, a hash of
  // its start (robots.starts), so that a robot meets the same noise wherever it is listed.
  std::vector<uint64_t> observer_word;  // (n_robots), empty when shared
  double obstacle_velocity_noise = 0.0;
  double kalman_process_noise = 0.0;         // q, acceleration
  double kalman_measurement_variance = 0.0;  // R = max(position_noise, floor)^2
  bool patrol_requires_sight = false;

  bool patrol_enabled = false;  // patrol.enabled, off in the `existing` preset
  double patrol_radius = 0.0;
  double patrol_speed = 0.0;
  int patrol_until = 0;  // patrol only while k < K - K_settle

  // avoidance.method, "none" in the `existing` preset. Each method reads its own fields below.
  AvoidanceMethod avoidance = AvoidanceMethod::kNone;
  double safety_margin = 0.0;
  double clearance = 0.0;
  double horizon = 0.0;
  double robot_horizon = 0.0;
  bool robots_are_threats = true;
  Eigen::Index max_neighbors = 0;          // vo, rvo, hrvo, apf: robot threats kept, 0 for all
  Eigen::ArrayXd robot_responsibility;     // (n_robots)
  Eigen::ArrayXd obstacle_responsibility;  // (n_obstacles)
  OrcaDef orca;
  PotentialFieldDef apf;
  // Candidate velocities: [u* (filled per decision), 0, polar set]. (n_candidates)
  Eigen::ArrayXd candidate_x;
  Eigen::ArrayXd candidate_y;

  double epsilon = 0.0;

  // robots.kinematics: how the chosen velocity becomes motion (engine/kinematics.h).
  KinematicsModel kinematics = KinematicsModel::kHolonomic;
  double turn_step = 0.0;          // unicycle: the largest heading change of a step, r_max dt
  double speed_step = 0.0;         // unicycle: the largest speed change of a step, a_max dt
  Eigen::ArrayXd initial_heading;  // (n_robots)

  // Navigation (task.kind): fixed goals instead of centroids, no partition at all.
  bool navigation = false;
  Eigen::ArrayXd task_goal_x;  // (n_robots) before the run's goal noise
  Eigen::ArrayXd task_goal_y;  // (n_robots)
  double preferred_speed = 0.0;
  double goal_tolerance = 0.0;  // task.goal_tolerance, or the robots' radius when 0
  double start_noise = 0.0;
  double goal_noise = 0.0;
  double preferred_jitter = 0.0;

  // The static obstacles, and whether Move keeps the robots' bodies inside `body_bound` (the
  // bound shrunk by their radius) and clear of them, or only the centres inside the bound and
  // out of them. world_limits: either is in use, and Move and Measure check them.
  StaticObstacles static_obstacles;
  bool keep_body_inside = false;
  kernels::ConvexPolygon body_bound;
  bool world_limits = false;

  // Where the runs of a sweep find the model's nominal path (engine/nominal_path.h), shared by
  // them and filled by the first; null (a model compiled alone): every run partitions itself.
  // Set by CompileStudy where NominalPathApplies. Speed only: results are the same either way.
  std::shared_ptr<NominalPathCache> nominal_path;
};

// A scenario that passed Validate() but cannot be run: its density has no mass in the bound on
// the samples actually drawn, or a run's state became non-finite. `field` names the scenario
// field at fault when one is ("density"), else is empty. The CLI reports it as bad input.
class RunError : public std::runtime_error {
 public:
  RunError(std::string field, const std::string& message)
      : std::runtime_error(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Throws RunError unless the samples' weights, summed, are finite and at least
// kMinMassFraction of the components' weights (eq. 3.9 integrates to their sum over the plane):
// below that the density has no mass in the bound, only what rounding leaves. A drifting
// density is checked at every iteration (`iteration` >= 0): its means may carry it out.
void CheckDensityMass(double total_weight, Eigen::Index n_samples, const Scenario& scenario,
                      int iteration = -1);

// Whether two scenarios give the same grid samples and weights: the same bound, density and
// samples fields.
bool SameSamples(const Scenario& a, const Scenario& b);

// Compiles a scenario that passed Validate(); throws std::invalid_argument otherwise. `like`, a
// model compiled before: when its scenario has SameSamples, the grid samples and rows are
// `like`'s, shared rather than computed again, and so are the tiles when the tile size is the
// same. The model is the same either way.
Model Compile(const Scenario& scenario, Algorithm algorithm, const Model* like = nullptr);

}  // namespace mrcov::engine
