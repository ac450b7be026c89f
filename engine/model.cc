#include "engine/model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "engine/rng.h"
#include "engine/validate.h"
#include "kernels/samples.h"

namespace mrcov::engine {
namespace {

void CompileDensity(const Scenario& s, Model& m) {
  const auto n = static_cast<Eigen::Index>(s.density.size());
  kernels::GaussianMixture& g = m.density;
  for (Eigen::ArrayXd* a : {&g.weight, &g.mean_x, &g.mean_y, &g.sigma_x, &g.sigma_y, &g.rho,
                            &m.density_drift_x, &m.density_drift_y}) {
    a->resize(n);
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    const DensityComponent& d = s.density[static_cast<size_t>(c)];
    g.weight[c] = d.weight;
    g.mean_x[c] = d.mean[0];
    g.mean_y[c] = d.mean[1];
    g.sigma_x[c] = d.sigma[0];
    g.sigma_y[c] = d.sigma[1];
    g.rho[c] = d.rho;
    m.density_drift_x[c] = d.mean_velocity[0];
    m.density_drift_y[c] = d.mean_velocity[1];
  }
  m.density_varies = (m.density_drift_x != 0.0).any() || (m.density_drift_y != 0.0).any();
}

// The grid samples with their weights, or `shared`'s (a model of the same samples, or null).
void CompileSamples(const Scenario& s, const Model* shared, Model& m) {
  m.sample_kind = s.samples.kind;
  if (s.samples.kind == SampleKind::kUniform) {
    m.n_samples = s.samples.uniform_count;
    return;
  }
  if (shared) {
    m.n_samples = shared->n_samples;
    m.grid_samples = shared->grid_samples;
    return;
  }
  kernels::SamplePoints grid =
      kernels::GridSamples(m.bound, s.samples.grid_cells[0], s.samples.grid_cells[1]);
  m.n_samples = grid.x.size();
  if (m.n_samples == 0) {
    throw std::invalid_argument("samples.grid_cells: no grid cell centre falls inside the bound");
  }
  auto samples = std::make_shared<WeightedSamples>();
  samples->x = std::move(grid.x);
  samples->y = std::move(grid.y);
  samples->weight.resize(m.n_samples);
  kernels::EvaluateDensity(m.density, samples->x, samples->y, samples->weight);
  samples->weight *= m.bound_area / static_cast<double>(m.n_samples);
  samples->inside_static = SamplesInside(m.static_obstacles, samples->x, samples->y);
  for (const int inside : samples->inside_static) samples->weight[inside] = 0.0;
  CheckDensityMass(samples->weight.sum(), m.n_samples, s);
  m.grid_samples = std::move(samples);
}

// The rows of the grid samples, or null when they form none: `shared`'s when it kept them.
std::shared_ptr<const kernels::GridRows> GridRowsOf(const Model* shared, const Model& m) {
  if (shared && shared->grid_rows) return shared->grid_rows;
  auto rows = std::make_shared<kernels::GridRows>();
  const WeightedSamples& samples = *m.grid_samples;
  if (!kernels::MakeGridRows(samples.x, samples.y, samples.weight, *rows)) return nullptr;
  return rows;
}

// Resolves samples.partition for the compiled samples and robots and builds what the route
// needs once, or takes it from `shared` (a model of the same samples).
void CompilePartition(const Scenario& s, const Model* shared, Model& m) {
  const bool grid = m.sample_kind == SampleKind::kGrid;
  std::shared_ptr<const kernels::GridRows> rows;
  if (grid && !m.density_varies &&
      (s.samples.partition == PartitionRoute::kAuto ||
       s.samples.partition == PartitionRoute::kGridRows)) {
    rows = GridRowsOf(shared, m);
  }
  switch (s.samples.partition) {
    case PartitionRoute::kAuto:
      m.partition_route = kernels::FastestRoute(rows.get(), m.n_samples, m.n_robots);
      break;
    case PartitionRoute::kBruteForce:
      m.partition_route = kernels::Route::kBruteForce;
      break;
    case PartitionRoute::kGridRows:
      if (!rows) throw std::invalid_argument("samples.partition: the grid samples form no rows");
      m.partition_route = kernels::Route::kGridRows;
      break;
    case PartitionRoute::kRobotIndex:
      m.partition_route = kernels::Route::kIndexed;
      break;
  }
  if (m.partition_route == kernels::Route::kGridRows) m.grid_rows = std::move(rows);
  if (m.partition_route != kernels::Route::kIndexed) return;
  m.tile_size = kernels::DefaultTileSize(m.n_samples, m.n_robots);
  if (!grid) return;
  if (shared && shared->sample_tiles && shared->tile_size == m.tile_size) {
    m.sample_tiles = shared->sample_tiles;
    return;
  }
  auto tiles = std::make_shared<kernels::SampleTiles>();
  const WeightedSamples& samples = *m.grid_samples;
  kernels::MakeSampleTiles(samples.x, samples.y, samples.weight, m.tile_size, *tiles);
  m.sample_tiles = std::move(tiles);
}

void CompileCandidates(const AvoidanceDef& a, double speed_max, Model& m) {
  const Eigen::Index n = 2 + static_cast<Eigen::Index>(a.speeds) * a.headings;
  m.candidate_x.setZero(n);
  m.candidate_y.setZero(n);
  Eigen::Index c = 2;
  for (int speed = 1; speed <= a.speeds; ++speed) {
    const double magnitude = speed_max * speed / a.speeds;
    for (int heading = 0; heading < a.headings; ++heading) {
      const double angle = 2.0 * std::numbers::pi * heading / a.headings;
      m.candidate_x[c] = magnitude * std::cos(angle);
      m.candidate_y[c] = magnitude * std::sin(angle);
      ++c;
    }
  }
}

void CompileKinematics(const Scenario& s, Model& m) {
  const KinematicsDef& k = s.robots.kinematics;
  m.kinematics = k.model;
  m.turn_step = k.turn_rate_max * s.dt;
  m.speed_step = k.acceleration_max * s.dt;
  m.initial_heading.setZero(m.n_robots);
  for (size_t i = 0; i < k.headings.size(); ++i) {
    m.initial_heading[static_cast<Eigen::Index>(i)] = k.headings[i];
  }
}

void CompileStaticWorld(const Scenario& s, Model& m) {
  m.static_obstacles = CompileStaticObstacles(s.static_obstacles);
  m.keep_body_inside = s.robots.keep_body_inside;
  if (m.keep_body_inside) m.body_bound = ShrunkBound(m.bound, s.robots.radius);
  m.world_limits = HasWorldLimits(s);
}

}  // namespace

void CheckDensityMass(double total_weight, Eigen::Index n_samples, const Scenario& scenario,
                      int iteration) {
  const double share = total_weight / DensityWeight(scenario);
  if (share >= kMinMassFraction && std::isfinite(total_weight)) return;
  char text[64];
  std::snprintf(text, sizeof text, "%g (%g of its weights)", total_weight, share);
  const std::string when =
      iteration < 0 ? std::string()
                    : " at iteration " + std::to_string(iteration) +
                          ": the drifting means (density[].mean_velocity) carried it out";
  throw RunError("density",
                 "density: expected a density with mass in the bound (at least 1e-200 "
                 "of its weights), found a sum of " +
                     std::string(text) + " over its " + std::to_string(n_samples) + " samples" +
                     when);
}

bool SameSamples(const Scenario& a, const Scenario& b) {
  return a.bound == b.bound && a.density == b.density && a.samples == b.samples &&
         a.static_obstacles == b.static_obstacles;
}

namespace {

// The fields of sensing's range, field of view, per-robot observation and Kalman filter.
void CompileSensingLimits(const Scenario& s, Model& m) {
  const SensingDef& d = s.sensing;
  m.sensing_range = d.range;
  m.limited_field_of_view = d.field_of_view < 360.0;
  m.cos_half_field_of_view = std::cos(0.5 * d.field_of_view * std::numbers::pi / 180.0);
  m.limited_sight = std::isfinite(d.range) || m.limited_field_of_view;
  m.obstacle_observation = d.obstacle_observation;
  m.n_tracks = d.obstacle_observation == ObstacleObservation::kPerRobot ? m.n_robots * m.n_obstacles
                                                                        : m.n_obstacles;
  if (d.obstacle_observation == ObstacleObservation::kPerRobot) {
    // Robots listed in any order meet the same noise; robots starting at the same point are
    // told apart by how many such came before them.
    for (size_t i = 0; i < s.robots.starts.size(); ++i) {
      const Vec2& start = s.robots.starts[i];
      const auto same = std::count(s.robots.starts.begin(), s.robots.starts.begin() + i, start);
      m.observer_word.push_back(
          HashWords({std::bit_cast<uint64_t>(start[0]), std::bit_cast<uint64_t>(start[1]),
                     static_cast<uint64_t>(same)}));
    }
  }
  m.obstacle_velocity_noise = d.velocity_noise;
  m.kalman_process_noise = d.kalman_process_noise;
  const double sigma = std::max(d.position_noise, d.kalman_measurement_floor);
  m.kalman_measurement_variance = sigma * sigma;
  m.patrol_requires_sight = s.patrol.requires_sight;
}

}  // namespace

Model Compile(const Scenario& s, Algorithm algorithm, const Model* like) {
  if (std::optional<Problem> problem = Validate(s)) {
    throw std::invalid_argument(problem->path + ": expected " + problem->expected + ", found " +
                                problem->found);
  }
  const Model* shared =
      like && like->grid_samples && SameSamples(s, like->scenario) ? like : nullptr;
  Model m;
  m.scenario = s;
  m.algorithm = algorithm;
  m.dt = s.dt;
  m.iterations = s.iterations;

  Eigen::ArrayXd bx(s.bound.size());
  Eigen::ArrayXd by(s.bound.size());
  for (size_t v = 0; v < s.bound.size(); ++v) {
    bx[static_cast<Eigen::Index>(v)] = s.bound[v][0];
    by[static_cast<Eigen::Index>(v)] = s.bound[v][1];
  }
  m.bound = kernels::MakeConvexPolygon(bx, by);
  m.bound_area = kernels::SignedArea(m.bound.x, m.bound.y);

  CompileDensity(s, m);
  CompileStaticWorld(s, m);
  CompileSamples(s, shared, m);

  m.n_robots = static_cast<Eigen::Index>(s.robots.starts.size());
  m.robot_radius.setConstant(m.n_robots, s.robots.radius);
  m.index_neighbours = m.n_robots >= kIndexNeighboursFrom;
  m.start_x.resize(m.n_robots);
  m.start_y.resize(m.n_robots);
  for (Eigen::Index i = 0; i < m.n_robots; ++i) {
    m.start_x[i] = s.robots.starts[static_cast<size_t>(i)][0];
    m.start_y[i] = s.robots.starts[static_cast<size_t>(i)][1];
  }
  m.speed_max = s.robots.speed_max;
  m.gain = s.robots.gain;
  CompilePartition(s, shared, m);

  m.n_obstacles = static_cast<Eigen::Index>(s.obstacles.size());
  for (Eigen::ArrayXd* a : {&m.obstacle_radius, &m.obstacle_start_x, &m.obstacle_start_y,
                            &m.obstacle_velocity_x, &m.obstacle_velocity_y, &m.obstacle_noise}) {
    a->resize(m.n_obstacles);
  }
  m.obstacle_collides_after_exit.resize(m.n_obstacles);
  for (Eigen::Index o = 0; o < m.n_obstacles; ++o) {
    const ObstacleDef& d = s.obstacles[static_cast<size_t>(o)];
    m.obstacle_radius[o] = d.radius;
    m.obstacle_start_x[o] = d.start[0];
    m.obstacle_start_y[o] = d.start[1];
    m.obstacle_velocity_x[o] = d.velocity[0];
    m.obstacle_velocity_y[o] = d.velocity[1];
    m.obstacle_noise[o] = d.aggressiveness * d.noise_per_aggressiveness;
    m.obstacle_collides_after_exit[o] = d.collides_after_exit;
  }
  m.obstacle_motion = CompileObstacleMotion(s);

  m.observation_noise = s.sensing.position_noise;
  m.robot_position_noise = s.sensing.robot_position_noise;
  m.robot_velocity_noise = s.sensing.robot_velocity_noise;
  m.velocity_estimator = s.sensing.velocity_estimator;
  m.history_length =
      s.sensing.velocity_estimator == VelocityEstimator::kLeastSquares ? s.sensing.window : 2;
  CompileSensingLimits(s, m);
  m.index_obstacles = m.n_obstacles >= kIndexObstaclesFrom &&
                      m.obstacle_observation == ObstacleObservation::kShared;
  m.index_obstacle_contacts = m.n_obstacles >= kIndexObstaclesFrom;

  const Scenario preset = ApplyAlgorithm(s, algorithm);
  m.patrol_enabled = preset.patrol.enabled;
  m.patrol_radius = s.patrol.radius;
  m.patrol_speed = s.patrol.speed;
  m.patrol_until =
      s.iterations - static_cast<int>(std::lround(s.patrol.settle_fraction * s.iterations));

  m.avoidance = preset.avoidance.method;
  m.safety_margin = s.avoidance.safety_margin;
  m.clearance = s.avoidance.clearance;
  m.horizon = s.avoidance.horizon;
  m.robot_horizon = s.avoidance.robot_horizon;
  m.robots_are_threats = s.avoidance.robots_are_threats;
  m.max_neighbors = s.avoidance.max_neighbors;
  m.robot_responsibility.setConstant(m.n_robots, s.robots.responsibility);
  for (size_t i = 0; i < s.robots.responsibilities.size(); ++i) {
    m.robot_responsibility[static_cast<Eigen::Index>(i)] = s.robots.responsibilities[i];
  }
  m.obstacle_responsibility.resize(m.n_obstacles);
  for (Eigen::Index o = 0; o < m.n_obstacles; ++o) {
    m.obstacle_responsibility[o] = s.obstacles[static_cast<size_t>(o)].responsibility;
  }
  m.orca = s.avoidance.orca;
  m.apf = s.avoidance.apf;
  CompileCandidates(s.avoidance, s.robots.speed_max, m);

  m.epsilon = s.coverage.epsilon;

  m.navigation = s.task.kind == TaskKind::kNavigation;
  m.task_goal_x.resize(m.navigation ? m.n_robots : 0);
  m.task_goal_y.resize(m.navigation ? m.n_robots : 0);
  for (Eigen::Index i = 0; i < m.task_goal_x.size(); ++i) {
    m.task_goal_x[i] = s.task.goals[static_cast<size_t>(i)][0];
    m.task_goal_y[i] = s.task.goals[static_cast<size_t>(i)][1];
  }
  m.preferred_speed = s.task.preferred_speed;
  m.goal_tolerance = s.task.goal_tolerance > 0.0 ? s.task.goal_tolerance : s.robots.radius;
  m.start_noise = s.task.start_noise;
  m.goal_noise = s.task.goal_noise;
  m.preferred_jitter = s.task.preferred_jitter;
  CompileKinematics(s, m);
  return m;
}

Scenario ApplyAlgorithm(Scenario scenario, Algorithm algorithm) {
  if (algorithm == Algorithm::kExisting) {
    scenario.avoidance.method = AvoidanceMethod::kNone;
    scenario.patrol.enabled = false;
  }
  return scenario;
}

const char* AlgorithmName(Algorithm algorithm) {
  return algorithm == Algorithm::kExisting ? "existing" : "modified";
}

bool ParseAlgorithm(const std::string& name, Algorithm& algorithm) {
  if (name == "existing") {
    algorithm = Algorithm::kExisting;
    return true;
  }
  if (name == "modified") {
    algorithm = Algorithm::kModified;
    return true;
  }
  return false;
}

}  // namespace mrcov::engine
