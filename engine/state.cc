#include "engine/state.h"

#include <limits>

#include "engine/step.h"
#include "kernels/polygon.h"
#include "kernels/samples.h"

namespace mrcov::engine {
namespace {

// Uniform samples come from the run's own stream, drawn once, with their density weights.
void DrawUniformSamples(const Model& model, uint64_t seed, State& state) {
  const Eigen::Index n = model.n_samples;
  Rng rng(seed, Stream::kSamples);
  Eigen::ArrayXd u_triangle(n);
  Eigen::ArrayXd u_a(n);
  Eigen::ArrayXd u_b(n);
  for (Eigen::Index s = 0; s < n; ++s) {
    u_triangle[s] = rng.Uniform();
    u_a[s] = rng.Uniform();
    u_b[s] = rng.Uniform();
  }
  state.sample_x.resize(n);
  state.sample_y.resize(n);
  kernels::UniformSamples(model.bound, u_triangle, u_a, u_b, state.sample_x, state.sample_y);
  state.sample_inside_static =
      SamplesInside(model.static_obstacles, state.sample_x, state.sample_y);
}

// Navigation: the starts and goals of this run, moved by the task's noise (its own stream, so
// the obstacles' and the sensing noise stay what they are) and kept inside the bound.
void PlaceNavigationTask(const Model& model, uint64_t seed, State& state) {
  state.goal_x = model.task_goal_x;
  state.goal_y = model.task_goal_y;
  if (model.start_noise == 0.0 && model.goal_noise == 0.0) return;
  Rng rng(seed, Stream::kTask);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    state.x[i] += model.start_noise * rng.Normal();
    state.y[i] += model.start_noise * rng.Normal();
    state.goal_x[i] += model.goal_noise * rng.Normal();
    state.goal_y[i] += model.goal_noise * rng.Normal();
    kernels::ProjectInto(model.bound, state.x[i], state.y[i]);
    kernels::ProjectInto(model.bound, state.goal_x[i], state.goal_y[i]);
    // Inside the world's limits as Move keeps the robots there, or at the start as written.
    if (model.world_limits) {
      ConfineMove(model, model.start_x[i], model.start_y[i], state.x[i], state.y[i]);
    }
    PushOut(model.static_obstacles, 0.0, state.goal_x[i], state.goal_y[i]);
  }
  state.previous_x = state.x;
  state.previous_y = state.y;
}

// Coverage: the starts of this run, moved by the task's start noise (the stream of a navigation
// task's noise) and kept inside the bound and the world's limits, so that a study's seeds vary
// where its robots begin even when nothing else in the run is random.
void MoveCoverageStarts(const Model& model, uint64_t seed, State& state) {
  Rng rng(seed, Stream::kTask);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    state.x[i] += model.start_noise * rng.Normal();
    state.y[i] += model.start_noise * rng.Normal();
    kernels::ProjectInto(model.bound, state.x[i], state.y[i]);
    if (model.world_limits) {
      ConfineMove(model, model.start_x[i], model.start_y[i], state.x[i], state.y[i]);
    }
  }
  state.previous_x = state.x;
  state.previous_y = state.y;
  state.goal_x = state.x;
  state.goal_y = state.y;
}

}  // namespace

const Eigen::ArrayXi& SamplesInsideStatic(const Model& model, const State& state) {
  return model.sample_kind == SampleKind::kUniform ? state.sample_inside_static
                                                   : model.grid_samples->inside_static;
}

void ZeroInsideStatic(const Eigen::ArrayXi& inside, Eigen::ArrayXd& weight) {
  for (const int s : inside) weight[s] = 0.0;
}

SampleView Samples(const Model& model, const State& state) {
  const bool own_points = model.sample_kind == SampleKind::kUniform;
  const bool own_weights = own_points || model.density_varies;
  return {own_points ? state.sample_x : model.grid_samples->x,
          own_points ? state.sample_y : model.grid_samples->y,
          own_weights ? state.sample_weight : model.grid_samples->weight};
}

const kernels::SampleTiles* TilesOf(const Model& model, const State& state) {
  const bool own = model.sample_kind == SampleKind::kUniform || model.density_varies;
  return own ? &state.tiles : model.sample_tiles.get();
}

State MakeState(const Model& model, uint64_t seed) {
  const Eigen::Index n = model.n_robots;
  const Eigen::Index m = model.n_obstacles;
  State state;
  state.seed = seed;
  state.x = model.start_x;
  state.y = model.start_y;
  state.previous_x = model.start_x;
  state.previous_y = model.start_y;
  state.goal_x = model.start_x;
  state.goal_y = model.start_y;
  state.velocity_x.setZero(n);
  state.velocity_y.setZero(n);
  if (model.navigation) {
    PlaceNavigationTask(model, seed, state);
  } else if (model.start_noise > 0.0) {
    MoveCoverageStarts(model, seed, state);
  }
  state.start_x = state.x;
  state.start_y = state.y;

  state.obstacle_x = model.obstacle_start_x;
  state.obstacle_y = model.obstacle_start_y;
  state.previous_obstacle_x = model.obstacle_start_x;
  state.previous_obstacle_y = model.obstacle_start_y;
  state.obstacle_active.setConstant(m, true);
  state.obstacle_exit_iteration.setConstant(m, -1);
  // One track per obstacle, or per robot and obstacle (model.n_tracks).
  const Eigen::Index tracks = model.n_tracks;
  const Eigen::Index copies = m > 0 ? tracks / m : 0;
  state.history_x.setZero(model.history_length, tracks);
  state.history_y.setZero(model.history_length, tracks);
  state.observed_x = model.obstacle_start_x.replicate(copies, 1);
  state.observed_y = model.obstacle_start_y.replicate(copies, 1);
  state.estimated_velocity_x.setZero(tracks);
  state.estimated_velocity_y.setZero(tracks);
  if (model.velocity_estimator == VelocityEstimator::kKalman) state.kalman.Resize(tracks);

  if (model.nominal_path) state.nominal_path = model.nominal_path->Get(model);

  state.obstacle_motion = MakeObstacleMotionState(model, seed);
  state.sensing_rng = Rng(seed, Stream::kSensing);
  state.jitter_rng = Rng(seed, Stream::kPreferredJitter);

  // Navigation never partitions: no samples of its own.
  const bool own_samples = !model.navigation && model.sample_kind == SampleKind::kUniform;
  if (own_samples) DrawUniformSamples(model, seed, state);
  if (!model.navigation && (own_samples || model.density_varies)) {
    state.sample_weight.resize(model.n_samples);
    const SampleView samples = Samples(model, state);
    kernels::EvaluateDensity(model.density, samples.x, samples.y, state.sample_weight);
    state.sample_weight *= model.bound_area / static_cast<double>(model.n_samples);
    ZeroInsideStatic(SamplesInsideStatic(model, state), state.sample_weight);
    if (model.sample_kind == SampleKind::kUniform) {
      CheckDensityMass(state.sample_weight.sum(), model.n_samples, model.scenario);
    }
  }
  if (!model.navigation && model.partition_route == kernels::Route::kIndexed) {
    if (model.sample_kind == SampleKind::kUniform) {
      kernels::MakeSampleTiles(state.sample_x, state.sample_y, state.sample_weight, model.tile_size,
                               state.tiles);
    } else if (model.density_varies) {
      state.tiles = *model.sample_tiles;  // the weights change, the layout does not
    }
  }

  for (Eigen::ArrayXd* a : {&state.partitioned_x, &state.partitioned_y, &state.partitioned_goal_x,
                            &state.partitioned_goal_y}) {
    a->setZero(n);
  }
  state.collisions.setZero(n);
  state.events.setZero(n);
  state.robot_contacts.setZero(n);
  state.in_collision.setConstant(n, false);
  state.min_separation.setConstant(n, std::numeric_limits<double>::infinity());
  state.path_length.setZero(n);
  state.robot_min_gap.setConstant(n, 2.0 * model.scenario.robots.radius);
  state.arrival_iteration.setConstant(n, -1);
  state.swept_collisions.setZero(n);
  state.swept_robot_contacts.setZero(n);
  state.heading_change_sum.setZero(n);
  state.heading_steps.setZero(n);
  state.squared_acceleration.setZero(n);
  state.heading = model.initial_heading;
  const bool unicycle = model.kinematics == KinematicsModel::kUnicycle;
  state.speed.setZero(unicycle ? n : 0);
  state.tracking_error_sum.setZero(unicycle ? n : 0);
  if (model.world_limits) {
    state.wall_contacts.setZero(n);
    state.static_overlaps.setZero(n);
    state.min_static_gap.setConstant(n, std::numeric_limits<double>::infinity());
  }
  return state;
}

Scratch MakeScratch(const Model& model) {
  const Eigen::Index n = model.n_robots;
  const Eigen::Index c = model.candidate_x.size();
  const Eigen::Index threats = n - 1 + model.n_obstacles + StaticThreats(model.static_obstacles);
  Scratch scratch;
  for (Eigen::ArrayXd* a :
       {&scratch.mass, &scratch.moment_x, &scratch.moment_y, &scratch.preferred_x,
        &scratch.preferred_y, &scratch.next_velocity_x, &scratch.next_velocity_y}) {
    a->setZero(n);
  }
  scratch.candidate_x = model.candidate_x;
  scratch.candidate_y = model.candidate_y;
  scratch.candidate_free.setConstant(c, false);
  scratch.candidate_gap.setZero(c);
  scratch.candidate_first_contact.setZero(c);
  scratch.candidate_inside.setConstant(c, false);
  scratch.candidate_d2.setZero(c);
  const Eigen::Index groups = (c + kernels::kCandidateGroup - 1) / kernels::kCandidateGroup;
  scratch.group_heap.resize(static_cast<size_t>(groups));
  scratch.robot_free.setConstant(c, false);
  scratch.robot_gap.setZero(c);
  scratch.robot_first_contact.setZero(c);
  // orca's agent lines read a vector's worth past the last threat.
  for (Eigen::ArrayXd* a : {&scratch.threat_rel_x, &scratch.threat_rel_y, &scratch.threat_vel_x,
                            &scratch.threat_vel_y, &scratch.threat_radius, &scratch.threat_share}) {
    a->setZero(threats + kernels::kAgentLinesPadding);
  }
  // Every threat and every edge of the bound.
  const auto lines = static_cast<size_t>(threats + model.bound.x.size());
  scratch.orca_lines.reserve(lines);
  scratch.orca_projected.reserve(lines);
  // orca's "rvo2" polygon lines: one per polygon edge at most, not one per polygon.
  if (model.avoidance == AvoidanceMethod::kOptimalReciprocal &&
      model.orca.polygon_lines == OrcaPolygonLines::kRvo2) {
    size_t edges = 0;
    for (const kernels::ConvexPolygon& polygon : model.static_obstacles.polygons) {
      edges += static_cast<size_t>(polygon.x.size());
    }
    scratch.orca_lines.reserve(lines + edges);
    scratch.orca_projected.reserve(lines + edges);
  }
  // NearestRobots's buffer, an entry per robot, for every caller of GatherThreats whatever
  // cap it passes. Reactive obstacles choose their nearest robots in the same buffer, and
  // their lines (at most one per robot, fewer than the threats above) in orca_lines.
  scratch.nearest_robots.resize(static_cast<size_t>(n));
  scratch.density_now = model.density;
  if (model.index_neighbours) scratch.robot_index.Reserve(n);
  if (model.index_obstacles || model.index_obstacle_contacts) {
    const Eigen::Index m = model.n_obstacles;
    scratch.indexed_obstacle_x.setZero(m);
    scratch.indexed_obstacle_y.setZero(m);
    scratch.indexed_obstacle.setZero(m);
    scratch.near_obstacle.setZero(m);
    scratch.obstacle_index.Reserve(m);
  }
  if (model.partition_route == kernels::Route::kIndexed) {
    scratch.indexed.Reserve(n, kernels::MaxTileSlots(model.tile_size));
  }
  scratch.neighbour.setZero(n);
  scratch.obstacle_step.setZero(model.n_obstacles);
  scratch.candidate_reachable.setConstant(model.kinematics == KinematicsModel::kUnicycle ? c : 0,
                                          true);
  return scratch;
}

}  // namespace mrcov::engine
