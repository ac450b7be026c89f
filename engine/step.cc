#include "engine/step.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "kernels/density.h"
#include "kernels/partition.h"
#include "kernels/partition_route.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

void ClipToSpeed(double speed_max, double& vx, double& vy) {
  const double speed = std::hypot(vx, vy);
  if (speed > speed_max) {
    vx *= speed_max / speed;
    vy *= speed_max / speed;
  }
}

bool AnyObstacleActive(const State& state) { return state.obstacle_active.any(); }

// Least-squares slope of the last `count` observations against time (one per dt).
double FittedSlope(const Eigen::ArrayXXd& history, Eigen::Index obstacle, int newest, int count,
                   double dt) {
  const int length = static_cast<int>(history.rows());
  const double mean_t = 0.5 * (count - 1);
  double mean_p = 0.0;
  for (int j = 0; j < count; ++j) mean_p += history((newest - j + length) % length, obstacle);
  mean_p /= count;
  double numerator = 0.0;
  double denominator = 0.0;
  for (int j = 0; j < count; ++j) {
    const double t = (count - 1 - j) - mean_t;  // the newest observation is the latest time
    numerator += t * (history((newest - j + length) % length, obstacle) - mean_p);
    denominator += t * t;
  }
  return numerator / (denominator * dt);
}

// Navigation: who is within the goal tolerance at k.
void MeasureArrivals(const Model& model, State& state) {
  const double tolerance2 = model.goal_tolerance * model.goal_tolerance;
  bool all = true;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const double dx = state.x[i] - state.goal_x[i];
    const double dy = state.y[i] - state.goal_y[i];
    const bool there = dx * dx + dy * dy <= tolerance2;
    if (there && state.arrival_iteration[i] < 0) state.arrival_iteration[i] = state.k;
    all = all && there;
  }
  if (all && state.all_arrived_iteration < 0) state.all_arrived_iteration = state.k;
}

}  // namespace

void Sense(const Model& model, State& state) {
  const int length = model.history_length;
  const int newest = state.observation_count % length;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    double ox = state.obstacle_x[o];
    double oy = state.obstacle_y[o];
    if (model.observation_noise > 0.0) {
      ox += model.observation_noise * state.sensing_rng.Normal();
      oy += model.observation_noise * state.sensing_rng.Normal();
    }
    state.history_x(newest, o) = ox;
    state.history_y(newest, o) = oy;
    state.observed_x[o] = ox;
    state.observed_y[o] = oy;
  }
  ++state.observation_count;
  const int count = std::min(state.observation_count, length);
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (count < 2) {
      state.estimated_velocity_x[o] = 0.0;
      state.estimated_velocity_y[o] = 0.0;
    } else if (model.velocity_estimator == VelocityEstimator::kFiniteDifference) {
      const int previous = (newest - 1 + length) % length;
      state.estimated_velocity_x[o] =
          (state.history_x(newest, o) - state.history_x(previous, o)) / model.dt;
      state.estimated_velocity_y[o] =
          (state.history_y(newest, o) - state.history_y(previous, o)) / model.dt;
    } else {
      state.estimated_velocity_x[o] = FittedSlope(state.history_x, o, newest, count, model.dt);
      state.estimated_velocity_y[o] = FittedSlope(state.history_y, o, newest, count, model.dt);
    }
  }
}

namespace {

// Whether x(k) is bit for bit (x, y), n_robots doubles each.
bool SamePositions(const State& state, const double* x, const double* y) {
  const auto bytes = static_cast<size_t>(state.x.size()) * sizeof(double);
  return std::memcmp(state.x.data(), x, bytes) == 0 && std::memcmp(state.y.data(), y, bytes) == 0;
}

// Takes the partition of x(k) from the nominal path while x(k) is bit for bit the path's; on
// the first step off it, forgets the path and returns false.
bool PartitionFromNominalPath(State& state) {
  const NominalPath& path = *state.nominal_path;
  if (state.k >= path.x.cols() ||
      !SamePositions(state, path.x.col(state.k).data(), path.y.col(state.k).data())) {
    state.nominal_path.reset();
    return false;
  }
  state.goal_x = path.goal_x.col(state.k);
  state.goal_y = path.goal_y.col(state.k);
  state.objective = path.objective[state.k];
  state.position_error = path.position_error[state.k];
  return true;
}

// Repeats the last partition when x(k) is bit for bit the one it was computed for (and it has
// the objective, if asked for).
bool RepeatLastPartition(State& state, bool objective) {
  if (!state.has_partition || (objective && std::isnan(state.partitioned_objective)) ||
      !SamePositions(state, state.partitioned_x.data(), state.partitioned_y.data())) {
    return false;
  }
  state.goal_x = state.partitioned_goal_x;
  state.goal_y = state.partitioned_goal_y;
  state.objective = state.partitioned_objective;
  state.position_error = state.partitioned_error;
  return true;
}

void RememberPartition(State& state) {
  state.has_partition = true;
  state.partitioned_x = state.x;
  state.partitioned_y = state.y;
  state.partitioned_goal_x = state.goal_x;
  state.partitioned_goal_y = state.goal_y;
  state.partitioned_objective = state.objective;
  state.partitioned_error = state.position_error;
}

}  // namespace

void PartitionAndGoals(const Model& model, State& state, Scratch& scratch) {
  if (model.navigation) {
    // The goals are fixed; the error is how far the robots are from them on average.
    state.objective = std::numeric_limits<double>::quiet_NaN();
    state.position_error = kernels::PositionError(state.x, state.y, state.goal_x, state.goal_y);
    MeasureArrivals(model, state);  // here, so that k = 0 counts too
    return;
  }
  const bool objective = state.objective_each_step || state.k == model.iterations;
  const bool reused = (state.nominal_path && PartitionFromNominalPath(state)) ||
                      (!model.density_varies && RepeatLastPartition(state, objective));
  if (reused) {
    if (state.position_error >= model.epsilon) state.last_iteration_above_epsilon = state.k;
    return;
  }
  if (model.density_varies) {
    // The mixture's means drift: phi(q, t) is re-evaluated on the samples at t = k dt.
    const double t = state.k * model.dt;
    kernels::GaussianMixture& now = scratch.density_now;
    now.mean_x = model.density.mean_x + model.density_drift_x * t;
    now.mean_y = model.density.mean_y + model.density_drift_y * t;
    const SampleView samples = Samples(model, state);
    kernels::EvaluateDensity(now, samples.x, samples.y, state.sample_weight);
    state.sample_weight *= model.bound_area / static_cast<double>(model.n_samples);
    if (model.partition_route == kernels::Route::kIndexed) {
      kernels::SetTileWeights(state.sample_weight, state.tiles);
    }
  }
  const SampleView samples = Samples(model, state);
  kernels::CellMomentsRef cells{scratch.mass, scratch.moment_x, scratch.moment_y};
  state.objective = kernels::AssignAndAccumulateBy(
      model.partition_route, {model.grid_rows.get(), TilesOf(model, state), &scratch.indexed},
      samples.x, samples.y, samples.weight, state.x, state.y, cells, objective);
  kernels::Centroids(cells, state.x, state.y, state.goal_x, state.goal_y);
  state.position_error = kernels::PositionError(state.x, state.y, state.goal_x, state.goal_y);
  if (state.position_error >= model.epsilon) state.last_iteration_above_epsilon = state.k;
  if (!model.density_varies) RememberPartition(state);
}

void PreferredVelocity(const Model& model, State& state, Scratch& scratch) {
  if (model.navigation) {
    // The vector to the goal clipped to the preferred speed, as RVO2's examples set it (and to
    // v_max, which every method's velocity respects).
    const double speed = std::min(model.preferred_speed, model.speed_max);
    for (Eigen::Index i = 0; i < model.n_robots; ++i) {
      double vx = state.goal_x[i] - state.x[i];
      double vy = state.goal_y[i] - state.y[i];
      ClipToSpeed(speed, vx, vy);
      if (model.preferred_jitter > 0.0) {
        const double angle = 2.0 * std::numbers::pi * state.jitter_rng.Uniform();
        const double length = model.preferred_jitter * state.jitter_rng.Uniform();
        vx += length * std::cos(angle);
        vy += length * std::sin(angle);
        ClipToSpeed(model.speed_max, vx, vy);
      }
      scratch.preferred_x[i] = vx;
      scratch.preferred_y[i] = vy;
    }
    return;
  }
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    double vx = model.gain * (state.goal_x[i] - state.x[i]) / model.dt;
    double vy = model.gain * (state.goal_y[i] - state.y[i]) / model.dt;
    ClipToSpeed(model.speed_max, vx, vy);
    scratch.preferred_x[i] = vx;
    scratch.preferred_y[i] = vy;
  }
}

void Patrol(const Model& model, State& state, Scratch& scratch) {
  if (!model.patrol_enabled || state.k >= model.patrol_until || !AnyObstacleActive(state)) return;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    const double ex = state.x[i] - state.goal_x[i];
    const double ey = state.y[i] - state.goal_y[i];
    const double distance = std::hypot(ex, ey);
    if (distance > model.patrol_radius) continue;
    // Unit radial direction; a robot exactly on its goal starts its circle along +x.
    const double rx = distance > 0.0 ? ex / distance : 1.0;
    const double ry = distance > 0.0 ? ey / distance : 0.0;
    // Counter-clockwise tangent, plus the radial correction back onto the circle.
    const double correction = model.gain * (model.patrol_radius - distance) / model.dt;
    double vx = -ry * model.patrol_speed + rx * correction;
    double vy = rx * model.patrol_speed + ry * correction;
    ClipToSpeed(model.speed_max, vx, vy);
    scratch.preferred_x[i] = vx;
    scratch.preferred_y[i] = vy;
  }
}

void Move(const Model& model, State& state, Scratch& scratch) {
  state.previous_x = state.x;
  state.previous_y = state.y;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    double nx = state.x[i] + scratch.next_velocity_x[i] * model.dt;
    double ny = state.y[i] + scratch.next_velocity_y[i] * model.dt;
    kernels::ProjectInto(model.bound, nx, ny);
    state.path_length[i] += std::hypot(nx - state.x[i], ny - state.y[i]);
    state.x[i] = nx;
    state.y[i] = ny;
    state.velocity_x[i] = (nx - state.previous_x[i]) / model.dt;
    state.velocity_y[i] = (ny - state.previous_y[i]) / model.dt;
  }
}

void MoveObstacles(const Model& model, State& state) {
  const double t = (state.k + 1) * model.dt;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (!state.obstacle_active[o]) continue;
    const double nominal_x = model.obstacle_start_x[o] + model.obstacle_velocity_x[o] * t;
    const double nominal_y = model.obstacle_start_y[o] + model.obstacle_velocity_y[o] * t;
    if (!kernels::Contains(model.bound, nominal_x, nominal_y)) {
      // The nominal path has left the bound: the obstacle stops where it is.
      state.obstacle_active[o] = false;
      state.obstacle_exit_iteration[o] = state.k + 1;
      continue;
    }
    const double noise = model.obstacle_noise[o];
    const double nx = noise > 0.0 ? noise * state.obstacle_rng.Normal() : 0.0;
    const double ny = noise > 0.0 ? noise * state.obstacle_rng.Normal() : 0.0;
    state.obstacle_x[o] = nominal_x + nx;
    state.obstacle_y[o] = nominal_y + ny;
  }
}

void Measure(const Model& model, State& state, Scratch& scratch) {
  // Robots are identical discs (robots.radius), so one reach serves every pair.
  const double reach = 2.0 * model.robot_radius[0];
  const bool indexed = model.index_neighbours;
  if (indexed) scratch.robot_index.Build(state.x, state.y, 2.0 * reach);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    bool in_collision = false;
    for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
      if (!state.obstacle_active[o] && !model.obstacle_collides_after_exit[o]) continue;
      const double gap =
          std::hypot(state.x[i] - state.obstacle_x[o], state.y[i] - state.obstacle_y[o]) -
          model.robot_radius[i] - model.obstacle_radius[o];
      state.min_separation[i] = std::min(state.min_separation[i], gap);
      in_collision = in_collision || gap < 0.0;
    }
    state.collisions[i] += in_collision ? 1 : 0;
    state.events[i] += (in_collision && !state.in_collision[i]) ? 1 : 0;
    state.in_collision[i] = in_collision;
    // The robots within one diameter of touching: contact (centres nearer than 2r) and the
    // smallest gap, which is capped there.
    bool touching_robot = false;
    auto visit = [&](Eigen::Index j) {
      const double dx = state.x[j] - state.x[i];
      const double dy = state.y[j] - state.y[i];
      const double d2 = dx * dx + dy * dy;
      touching_robot = touching_robot || d2 < reach * reach;
      state.robot_min_gap[i] = std::min(state.robot_min_gap[i], std::sqrt(d2) - reach);
    };
    if (indexed) {
      const Eigen::Index near = kernels::Neighbours(scratch.robot_index, state.x[i], state.y[i],
                                                    2.0 * reach, i, scratch.neighbour);
      for (Eigen::Index k = 0; k < near; ++k) visit(scratch.neighbour[k]);
    } else {
      for (Eigen::Index j = 0; j < model.n_robots; ++j) {
        if (j != i) visit(j);
      }
    }
    state.robot_contacts[i] += touching_robot ? 1 : 0;
  }
}

void Step(const Model& model, State& state, Scratch& scratch, StageProfile* profile) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point mark = profile ? Clock::now() : Clock::time_point{};
  auto lap = [&](Stage stage) {
    if (!profile) return;
    const Clock::time_point now = Clock::now();
    profile->seconds[static_cast<int>(stage)] += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  // The observations and the goals of x(k) were made at the end of the previous step (or at
  // the start of the run), so every row of a trace shows one instant.
  PreferredVelocity(model, state, scratch);
  lap(Stage::kPreferred);
  Patrol(model, state, scratch);
  lap(Stage::kPatrol);
  Avoid(model, state, scratch);
  lap(Stage::kAvoid);
  Move(model, state, scratch);
  lap(Stage::kMove);
  MoveObstacles(model, state);
  lap(Stage::kObstacle);
  ++state.k;
  Sense(model, state);
  lap(Stage::kSense);
  Measure(model, state, scratch);
  lap(Stage::kMeasure);
  PartitionAndGoals(model, state, scratch);
  lap(Stage::kPartition);
  if (profile) ++profile->steps;
}

}  // namespace mrcov::engine
