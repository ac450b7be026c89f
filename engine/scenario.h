#pragma once
// The scenario: every parameter of the reference model (MODEL.md) with its default. A default
// Scenario is the reference scenario of the report's Table 4.1. Plain aggregates; the JSON
// form lives in engine/io.

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace mrcov::engine {

using Vec2 = std::array<double, 2>;

// One component of the Gaussian-mixture density (eq. 3.9).
struct DensityComponent {
  double weight = 1.0;
  Vec2 mean = {5.0, 5.0};
  Vec2 sigma = {2.0, 2.0};          // standard deviations along x and y, > 0
  double rho = 0.0;                 // correlation, |rho| < 1
  Vec2 mean_velocity = {0.0, 0.0};  // drift per time unit (the report's Appendix C)

  bool operator==(const DensityComponent&) const = default;
};

enum class SampleKind { kGrid, kUniform };

// How the Voronoi partition of the samples is computed. Every route gives the same owners; the
// sums agree to about 1e-13 relative, so a run's trajectory depends on the route only through
// the last bits (deterministic for a given route). `auto` picks the fastest for the case
// (kernels::FastestRoute).
enum class PartitionRoute {
  kAuto,
  kBruteForce,  // every sample against every robot, vectorised
  kGridRows,    // grid samples of a static density: rows crossing convex cells in intervals
  kRobotIndex,  // any samples: tiles of samples against the robots near them only
};

struct SamplesDef {
  SampleKind kind = SampleKind::kGrid;
  std::array<int, 2> grid_cells = {100, 100};  // grid: cells along x and y over the bounding box
  int uniform_count = 10000;                   // uniform: points drawn once per run
  PartitionRoute partition = PartitionRoute::kAuto;

  bool operator==(const SamplesDef&) const = default;
};

// How a robot turns the velocity its avoidance chose into motion (docs/model.md, "Kinematics").
// One switch in engine/kinematics.cc.
enum class KinematicsModel {
  kHolonomic,  // the chosen velocity is applied as it is (the report's robots)
  kUnicycle,   // eqs. 3.13-3.15: forward speed along a heading, bounded turn rate and acceleration
};

struct KinematicsDef {
  KinematicsModel model = KinematicsModel::kHolonomic;
  // Unicycle: |heading rate| <= turn_rate_max (radians per time unit), |d speed / dt| <=
  // acceleration_max (speed units per time unit); the forward speed stays in [0, speed_max].
  double turn_rate_max = 1.0;
  double acceleration_max = 0.5;
  // The heading at k = 0, one per robot in the order of `starts` (radians from +x); empty: every
  // robot faces +x. Robots start at rest.
  std::vector<double> headings;

  bool operator==(const KinematicsDef&) const = default;
};

struct RobotsDef {
  double radius = 1.0;
  double speed_max = 1.5;  // per time unit
  double gain = 0.4;       // u* = gain (C_i - x_i) / dt (Table 4.1)
  std::vector<Vec2> starts = {{0.2, 0.4}, {0.4, 0.5}, {0.8, 0.3}, {0.2, 0.6}, {0.7, 0.65}};
  // The share of a pairwise avoidance a robot takes against a partner of responsibility r_B:
  // r_A / (r_A + r_B) (rvo, hrvo, orca). Two robots of 0.5 share it evenly, as RVO and ORCA
  // do; against the report's obstacle (0) a robot takes all of it; a robot of 0 never avoids.
  double responsibility = 0.5;
  // One responsibility per robot, in the order of `starts`, replacing `responsibility`; empty:
  // every robot has `responsibility`.
  std::vector<double> responsibilities;
  KinematicsDef kinematics;
  // Whether the robots' bodies (discs of `radius`), not only their centres, are kept inside the
  // bound and out of the static obstacles when they move: false, the report's model, keeps the
  // centres alone.
  bool keep_body_inside = false;

  bool operator==(const RobotsDef&) const = default;
};

// How an obstacle moves (docs/model.md, section 9). One switch in engine/obstacle_motion.cc;
// the line with jitter, the report's, first so that it stays the default.
enum class ObstacleMotion {
  kLineJitter,  // "line_jitter": the nominal line p0 + v t plus fresh jitter (eqs. 3.22-3.24)
  kRandomWalk,  // "random_walk": the velocity takes a Gaussian step each iteration, capped
  kUnicycle,    // "unicycle": constant speed |v|, heading turned by a bounded random rate
  kBounce,      // "bounce": a straight line at v, reflected by the bound's edges
  kPursuer,     // "pursuer": at speed |v| towards the nearest robot of x(k)
  kWaypoints,   // "waypoints": at speed |v| round a closed polygonal path
};

// What an obstacle does when its next (noise-free) position would leave the bound.
enum class ObstacleAtBound {
  kStop,    // "stop": it stays where it is and is inactive from then on (the report's)
  kBounce,  // "bounce": reflected by the edge it crosses, its velocity too
  kWrap,    // "wrap": re-enters at the opposite edge (axis-aligned rectangular bounds only)
  kLeave,   // "leave": it takes the step out of the bound and is inactive from then on
};

// random_walk: v(k+1) = v(k) + N(0, step_std^2 I), clipped to speed_max; v(0) = velocity.
struct RandomWalkDef {
  double step_std = 0.01;  // velocity units, per iteration
  double speed_max = 0.1;  // per time unit

  bool operator==(const RandomWalkDef&) const = default;
};

// unicycle (eqs. 3.16-3.18 with a random turn rate): psi(k+1) = psi(k) + r dt with r uniform
// in [-turn_rate_max, turn_rate_max]; psi(0) is the heading of velocity, the speed is |velocity|.
struct UnicycleDef {
  double turn_rate_max = 0.2;  // radians per time unit

  bool operator==(const UnicycleDef&) const = default;
};

struct ObstacleDef {
  double radius = 0.5;
  Vec2 start = {1.0, 4.0};
  Vec2 velocity = {0.05, 0.0};              // nominal, per time unit
  double aggressiveness = 1.0;              // a: the noise is N(0, (a sigma_a)^2 I) each iteration
  double noise_per_aggressiveness = 0.008;  // sigma_a, calibrated: results/CALIBRATION.md
  // Whether contact with the obstacle still counts after its nominal path has left the bound
  // and it has stopped; MODEL.md calls it "no longer a threat", so by default it is gone.
  bool collides_after_exit = false;
  // Its share of a pairwise avoidance (see RobotsDef::responsibility): a robot assumes this
  // share of the work is done by the obstacle, and above 0 the obstacle does it, avoiding the
  // robots with ORCA (engine/obstacle_avoidance.h); 0, the report's obstacle, never avoids and
  // leaves all of it to the robot.
  double responsibility = 0.0;
  // How it moves and what it does at the bound; each model reads only its own parameters.
  ObstacleMotion motion = ObstacleMotion::kLineJitter;
  ObstacleAtBound at_bound = ObstacleAtBound::kStop;
  RandomWalkDef random_walk;
  UnicycleDef unicycle;
  // waypoints: the corners of the closed path, visited in order from the start (at least 2).
  std::vector<Vec2> waypoints;

  bool operator==(const ObstacleDef&) const = default;
};

// The shape of a static obstacle.
enum class StaticShape { kDisc, kPolygon };

// An obstacle that never moves: a disc, or a convex polygon (vertices in either orientation).
// It may overlap the bound or lie partly outside it. Samples inside carry no density, robot
// centres never enter it, and every avoidance method treats it as a threat at rest.
struct StaticObstacleDef {
  StaticShape shape = StaticShape::kDisc;
  Vec2 centre = {5.0, 5.0};    // disc
  double radius = 1.0;         // disc
  std::vector<Vec2> vertices;  // polygon, at least 3

  bool operator==(const StaticObstacleDef&) const = default;
};

enum class VelocityEstimator { kFiniteDifference, kLeastSquares, kKalman };

// Who observes the obstacles: one observation per obstacle and iteration that every robot
// uses (the report's), or one per robot, obstacle and iteration, each robot estimating the
// velocities from its own observations.
enum class ObstacleObservation { kShared, kPerRobot };

struct SensingDef {
  // Standard deviation of the Gaussian noise on each observed obstacle position (0: exact).
  // One observation per obstacle and iteration, shared by all robots.
  double position_noise = 0.0;
  VelocityEstimator velocity_estimator = VelocityEstimator::kFiniteDifference;
  int window = 5;  // least squares: number of most recent observations fitted
  // Standard deviations of the Gaussian noise on each robot's observation of another robot's
  // position and velocity (0: exact). Independent per observer, observed robot and iteration,
  // drawn from counter-based streams, so the noise does not depend on the robots' order.
  double robot_position_noise = 0.0;
  double robot_velocity_noise = 0.0;
  // What each robot can sense: threats (obstacles and other robots) whose centres are within
  // `range` of its centre and within `field_of_view` degrees centred on its heading. Infinity
  // ("unlimited" in JSON) and 360: everything, as the report assumes.
  double range = std::numeric_limits<double>::infinity();
  double field_of_view = 360.0;
  ObstacleObservation obstacle_observation = ObstacleObservation::kShared;
  // Standard deviation of the Gaussian noise added to each estimated obstacle velocity.
  double velocity_noise = 0.0;
  // kalman: the standard deviation of the white acceleration of its constant-velocity model,
  // and the smallest measurement standard deviation it assumes (position_noise otherwise).
  double kalman_process_noise = 0.01;
  double kalman_measurement_floor = 1e-3;

  bool operator==(const SensingDef&) const = default;
};

struct PatrolDef {
  bool enabled = true;           // the `existing` preset turns it off
  double radius = 0.5;           // r_patrol
  double speed = 0.5;            // v_patrol, tangent speed
  double settle_fraction = 0.1;  // K_settle = settle_fraction * K
  // Whether a robot patrols only while it senses an active obstacle (sensing.range and
  // field_of_view) rather than while any obstacle is active anywhere.
  bool requires_sight = false;

  bool operator==(const PatrolDef&) const = default;
};

// How a robot turns its preferred velocity u* into the velocity it applies (docs/model.md,
// "Avoidance"). One switch in engine/avoidance.cc; each method's parameters are its own.
enum class AvoidanceMethod {
  kNone,                     // u* unchanged (the `existing` preset)
  kVelocityObstacle,         // "vo": the report's sampled VO (eqs. 3.19-3.21, Appendix D)
  kReciprocal,               // "rvo": sampled, the apex moved by the robot's share
  kHybridReciprocal,         // "hrvo": sampled, RVO on one side and VO on the other
  kOptimalReciprocal,        // "orca": half-planes and a linear program (RVO2's semantics)
  kArtificialPotentialField  // "apf": repulsion within an influence distance added to u*
};

// Every method, in the order above: what a test or benchmark of "each method" runs.
inline constexpr AvoidanceMethod kEveryAvoidanceMethod[] = {
    AvoidanceMethod::kNone,
    AvoidanceMethod::kVelocityObstacle,
    AvoidanceMethod::kReciprocal,
    AvoidanceMethod::kHybridReciprocal,
    AvoidanceMethod::kOptimalReciprocal,
    AvoidanceMethod::kArtificialPotentialField};

// How orca bounds a static convex polygon (docs/avoidance.md, "orca"). One switch in
// engine/avoidance_orca.cc.
enum class OrcaPolygonLines {
  kSupporting,  // "supporting": one line, the polygon's supporting line nearest the robot
  kRvo2         // "rvo2": RVO2's obstacle lines, edge by edge (kernels/orca_obstacle.h)
};

// ORCA's parameters, named as RVO2 names them (its examples' values by default).
struct OrcaDef {
  double neighbor_dist = 15.0;     // robots and obstacles within this centre distance count
  int max_neighbors = 10;          // the nearest this many robots among them
  double time_horizon = 5.0;       // against robots and moving obstacles (reactive ones too)
  double time_horizon_obst = 5.0;  // against static obstacles (RVO2's obstacles)
  OrcaPolygonLines polygon_lines = OrcaPolygonLines::kSupporting;

  bool operator==(const OrcaDef&) const = default;
};

// The potential field's repulsion (Khatib 1986): a threat whose surface is nearer than
// `influence` adds gain (1/d - 1/influence) / d^2 along the direction away from it.
struct PotentialFieldDef {
  double influence = 2.0;  // d_0, surface distance
  double gain = 1.0;       // eta, velocity units times distance^3

  bool operator==(const PotentialFieldDef&) const = default;
};

struct AvoidanceDef {
  AvoidanceMethod method = AvoidanceMethod::kVelocityObstacle;
  // vo, rvo, hrvo and apf: the threats considered and their clearance.
  double safety_margin = 5.0;  // d_safe: a threat whose centre is nearer than this is avoided
  double clearance = 0.25;     // c, added to the sum of radii (all methods)
  // vo, rvo, hrvo: the sampled cones.
  double horizon = 10.0;  // t_lim against obstacles, time units
  // t_lim against other robots. Extrapolating a slow robot's approach to its goal over the
  // obstacle horizon carries it into its settled neighbours and deadlocks it short of the
  // goal; robots re-plan every step, so a short look-ahead suffices between them.
  double robot_horizon = 2.0;
  int speeds = 8;                  // candidate grid: speeds in (0, v_max] ...
  int headings = 32;               // ... times headings
  bool robots_are_threats = true;  // other robots count as moving obstacles too (all methods)
  // vo, rvo, hrvo, apf: only the nearest this many robots within safety_margin are threats
  // (ties in index order); 0, "all" in JSON, keeps every one. orca has its own, orca below.
  int max_neighbors = 0;
  OrcaDef orca;
  PotentialFieldDef apf;

  bool operator==(const AvoidanceDef&) const = default;
};

struct CoverageDef {
  double epsilon = 0.05;  // coverage is complete once the position error stays below this

  bool operator==(const CoverageDef&) const = default;
};

// What the robots are asked to do: cover the density (the report's task), or reach fixed goals.
enum class TaskKind { kCoverage, kNavigation };

struct TaskDef {
  TaskKind kind = TaskKind::kCoverage;
  // Navigation: one goal per robot; the preferred velocity is the vector to it clipped to
  // preferred_speed, as in RVO2's examples.
  std::vector<Vec2> goals;
  double preferred_speed = 1.0;
  // A robot has arrived within this distance of its goal; 0 means its radius.
  double goal_tolerance = 0.0;
  // Per run, every start and goal moves by Gaussian noise of this standard deviation per axis
  // (Douthwaite et al.'s ring-to-ring trials), from a stream of its own.
  double start_noise = 0.0;
  double goal_noise = 0.0;
  // Each step, each preferred velocity moves by up to this much in a random direction (RVO2's
  // examples do the same with 1e-4): a perfectly symmetric crowd, such as agents evenly on a
  // circle, otherwise stays symmetric under ORCA and can stall in the middle.
  double preferred_jitter = 0.0;

  bool operator==(const TaskDef&) const = default;
};

struct Scenario {
  std::vector<Vec2> bound = {{0.0, 0.0}, {0.0, 10.0}, {10.0, 10.0}, {10.0, 0.0}};
  double dt = 1.0;
  int iterations = 500;  // K
  std::vector<DensityComponent> density = {DensityComponent{}};
  SamplesDef samples;
  RobotsDef robots;
  std::vector<ObstacleDef> obstacles = {ObstacleDef{}};
  SensingDef sensing;
  PatrolDef patrol;
  AvoidanceDef avoidance;
  CoverageDef coverage;
  TaskDef task;
  std::vector<StaticObstacleDef> static_obstacles;  // none: the report's world

  bool operator==(const Scenario&) const = default;
};

// What a scenario has beyond the report's world, decided once here for every metric, column
// and stage that depends on it.
// Static obstacles or bodies kept inside: the runs measure bodies against those limits.
inline bool HasWorldLimits(const Scenario& s) {
  return !s.static_obstacles.empty() || s.robots.keep_body_inside;
}
inline bool IsUnicycle(const Scenario& s) {
  return s.robots.kinematics.model == KinematicsModel::kUnicycle;
}

// The two algorithms of the report, as presets over the scenario: `existing` is Lloyd's
// algorithm alone (avoidance.method "none", patrol off); `modified` runs the scenario as it
// is written (by default the report's VO with patrol). ApplyAlgorithm gives the scenario a
// preset runs.
enum class Algorithm { kExisting, kModified };

Scenario ApplyAlgorithm(Scenario scenario, Algorithm algorithm);

const char* AlgorithmName(Algorithm algorithm);
bool ParseAlgorithm(const std::string& name, Algorithm& algorithm);

}  // namespace mrcov::engine
