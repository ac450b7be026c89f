#include "engine/step.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "engine/hypot_exceeds.h"
#include "engine/kinematics.h"
#include "engine/obstacle_grid.h"
#include "engine/robot_grid.h"
#include "engine/sensing.h"
#include "kernels/density.h"
#include "kernels/partition.h"
#include "kernels/partition_route.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

void ClipToSpeed(double speed_max, double& vx, double& vy) {
  if (!HypotExceeds(vx, vy, speed_max)) return;  // only a clip needs the speed itself
  const double speed = std::hypot(vx, vy);
  vx *= speed_max / speed;
  vy *= speed_max / speed;
}

bool AnyObstacleActive(const State& state) { return state.obstacle_active.any(); }

// The change from robot i's last velocity to (vx, vy): its heading change when both have a
// heading (a speed above 1e-9 v_max; a robot at rest has none), and its squared acceleration.
void AccumulateSmoothness(const Model& model, State& state, Eigen::Index i, double vx, double vy) {
  const double ox = state.velocity_x[i];
  const double oy = state.velocity_y[i];
  const double ax = (vx - ox) / model.dt;
  const double ay = (vy - oy) / model.dt;
  state.squared_acceleration[i] += ax * ax + ay * ay;
  const double still = 1e-9 * model.speed_max;
  if (HypotExceeds(ox, oy, still) && HypotExceeds(vx, vy, still)) {
    // The angle between the two, in [0, pi].
    state.heading_change_sum[i] += std::abs(std::atan2(ox * vy - oy * vx, ox * vx + oy * vy));
    ++state.heading_steps[i];
  }
}

// Whether two discs whose centres differ by d0 at the start of a step and d1 at its end, both
// moving linearly, overlap at some instant of it: come nearer than `reach` by more than 1e-9 of
// it. ORCA moves agents exactly onto the boundary of their velocity obstacles, to touch at the
// horizon, and the rounding of that closest approach (1 - 1e-16 of the reach) is not contact.
bool SweptContact(double d0x, double d0y, double d1x, double d1y, double reach) {
  const double mx = d1x - d0x;
  const double my = d1y - d0y;
  const double mm = mx * mx + my * my;
  double t = mm > 0.0 ? -(d0x * mx + d0y * my) / mm : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double cx = d0x + t * mx;
  const double cy = d0y + t * my;
  const double overlap = reach * (1.0 - 1e-9);
  return cx * cx + cy * cy < overlap * overlap;
}

// Whether robot i and obstacle o are so far apart at k + 1 that measuring them changes nothing:
// not in contact, no contact during the step (the centres' distance shrank by at most the two
// moves), and a surface gap above the robot's smallest so far. Decided on the squared distance
// with a margin of 1e-9 (relative, at least absolute) far above the rounding of the exact test,
// so that the metrics are bit for bit those of measuring every pair.
bool FarFromObstacle(const Model& model, const State& state, const Scratch& scratch, Eigen::Index i,
                     Eigen::Index o, double robot_step) {
  const double reach = model.robot_radius[i] + model.obstacle_radius[o];
  const double dx = state.x[i] - state.obstacle_x[o];
  const double dy = state.y[i] - state.obstacle_y[o];
  const double smallest = state.min_separation[i];  // +inf until the first measurement
  const double needed =
      std::max(smallest + reach, reach + robot_step + scratch.obstacle_step[o]) * (1.0 + 1e-9) +
      1e-9;
  return dx * dx + dy * dy > needed * needed;
}

// With model.index_obstacle_contacts, the true positions at k + 1 of the obstacles that count
// for contact (active, or colliding after their exit) on the obstacles' bucket grid, for
// Measure; false without (Measure loops over them).
bool IndexObstaclesThatCount(const Model& model, const State& state, Scratch& scratch) {
  if (!model.index_obstacle_contacts) return false;
  return IndexObstacles(
      model, scratch, state.obstacle_x, state.obstacle_y,
      [&](Eigen::Index o) {
        return state.obstacle_active[o] || model.obstacle_collides_after_exit[o];
      },
      0.0, ObstacleGridHolds::kTruePositions);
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

// Robot i's body against the bound's edges and the static obstacles at k: overlaps by more
// than 1e-9 of its radius count (a body Move holds against a limit touches it up to rounding).
void MeasureWorldLimits(const Model& model, State& state, Eigen::Index i) {
  const double r = model.robot_radius[i];
  const double allowance = 1e-9 * r;
  state.wall_contacts[i] +=
      DepthInside(model.bound, state.x[i], state.y[i]) < r - allowance ? 1 : 0;
  const double gap = SurfaceGap(model.static_obstacles, state.x[i], state.y[i], r);
  state.static_overlaps[i] += gap < -allowance ? 1 : 0;
  state.min_static_gap[i] = std::min(state.min_static_gap[i], gap);
}

}  // namespace

void Sense(const Model& model, State& state) {
  const int length = model.history_length;
  const int newest = state.observation_count % length;
  switch (model.obstacle_observation) {
    case ObstacleObservation::kShared:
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
      break;
    case ObstacleObservation::kPerRobot:
      ObservePerRobot(model, state, newest);
      break;
  }
  ++state.observation_count;
  for (Eigen::Index t = 0; t < model.n_tracks; ++t) {
    EstimateVelocity(model, state, t, newest, state.observation_count);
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
    ZeroInsideStatic(SamplesInsideStatic(model, state), state.sample_weight);
    // Without mass the centroids are 0/0 and H is 0: "coverage complete" would be a lie.
    CheckDensityMass(state.sample_weight.sum(), model.n_samples, model.scenario, state.k);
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
    if (HypotExceeds(ex, ey, model.patrol_radius)) continue;
    const double distance = std::hypot(ex, ey);
    if (model.patrol_requires_sight && !SeesActiveObstacle(model, state, i)) continue;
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
  Track(model, state, scratch);
  const bool holonomic = model.kinematics == KinematicsModel::kHolonomic;
  const double still2 = 1e-18 * model.speed_max * model.speed_max;  // (1e-9 v_max)^2
  state.previous_x = state.x;
  state.previous_y = state.y;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    double nx = state.x[i] + scratch.next_velocity_x[i] * model.dt;
    double ny = state.y[i] + scratch.next_velocity_y[i] * model.dt;
    kernels::ProjectInto(model.bound, nx, ny);
    if (model.world_limits) ConfineMove(model, state.x[i], state.y[i], nx, ny);
    state.path_length[i] += std::hypot(nx - state.x[i], ny - state.y[i]);
    state.x[i] = nx;
    state.y[i] = ny;
    const double vx = (nx - state.previous_x[i]) / model.dt;
    const double vy = (ny - state.previous_y[i]) / model.dt;
    AccumulateSmoothness(model, state, i, vx, vy);
    state.velocity_x[i] = vx;
    state.velocity_y[i] = vy;
    // A holonomic robot faces where it last moved; a unicycle's heading is Track's.
    if (holonomic && vx * vx + vy * vy > still2) state.heading[i] = std::atan2(vy, vx);
  }
}

void ConfineMove(const Model& model, double from_x, double from_y, double& x, double& y) {
  const kernels::ConvexPolygon& limit = model.keep_body_inside ? model.body_bound : model.bound;
  const double body = model.keep_body_inside ? model.robot_radius[0] : 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    kernels::ProjectInto(limit, x, y);
    PushOut(model.static_obstacles, body, x, y);
  }
  // Last, so that neither a long step nor a push out through the far side of an obstacle (its
  // nearest surface there) takes the robot across it: the move from `from` stops at the first
  // surface it meets, inside the convex limit as both its ends are.
  StopAtFirstEntry(model.static_obstacles, body, from_x, from_y, x, y);
  // The projections land on the limits up to rounding; anything beyond that is a real overlap.
  const double tolerance = 1e-12 * (1.0 + std::abs(x) + std::abs(y) + body);
  if (DepthInside(limit, x, y) < -tolerance ||
      SurfaceGap(model.static_obstacles, x, y, body) < -tolerance) {
    x = from_x;
    y = from_y;
  }
}

void Measure(const Model& model, State& state, Scratch& scratch) {
  // Robots are identical discs (robots.radius), so one reach serves every pair.
  const double reach = 2.0 * model.robot_radius[0];
  const bool indexed = model.index_neighbours;
  // Nothing beyond the search changes a metric.
  const double search = ContactSearch(model);
  if (indexed) IndexRobots(model, state, scratch);
  // How far each obstacle moved in the step: with the robot's own move, it bounds how near a
  // pair came during it, so that pairs too far apart to change any metric are skipped.
  double largest_step = 0.0;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    scratch.obstacle_step[o] = std::hypot(state.obstacle_x[o] - state.previous_obstacle_x[o],
                                          state.obstacle_y[o] - state.previous_obstacle_y[o]);
    largest_step = std::max(largest_step, scratch.obstacle_step[o]);
  }
  const bool obstacle_grid = IndexObstaclesThatCount(model, state, scratch);
  const double largest_radius = obstacle_grid ? model.obstacle_radius.maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    bool in_collision = false;
    bool swept_collision = false;
    const double robot_step =
        std::hypot(state.x[i] - state.previous_x[i], state.y[i] - state.previous_y[i]);
    auto measure = [&](Eigen::Index o) {
      if (FarFromObstacle(model, state, scratch, i, o, robot_step)) return;
      swept_collision =
          swept_collision ||
          SweptContact(state.previous_obstacle_x[o] - state.previous_x[i],
                       state.previous_obstacle_y[o] - state.previous_y[i],
                       state.obstacle_x[o] - state.x[i], state.obstacle_y[o] - state.y[i],
                       model.robot_radius[i] + model.obstacle_radius[o]);
      const double gap =
          std::hypot(state.x[i] - state.obstacle_x[o], state.y[i] - state.obstacle_y[o]) -
          model.robot_radius[i] - model.obstacle_radius[o];
      state.min_separation[i] = std::min(state.min_separation[i], gap);
      in_collision = in_collision || gap < 0.0;
    };
    // The obstacles FarFromObstacle may keep are within its largest `needed` of the robot; the
    // metrics are a minimum and two ors, the same in any order. Until the robot's first
    // measurement (min_separation infinite) every obstacle is measured.
    const double smallest = state.min_separation[i];
    if (obstacle_grid && std::isfinite(smallest)) {
      const double reach = model.robot_radius[i] + largest_radius;
      const double needed =
          std::max(smallest + reach, reach + robot_step + largest_step) * (1.0 + 1e-9) + 1e-9;
      const Eigen::Index near =
          kernels::NeighboursInAnyOrder(scratch.obstacle_index, state.x[i], state.y[i],
                                        needed * (1.0 + 1e-6) + 1e-9, -1, scratch.near_obstacle);
      for (Eigen::Index k = 0; k < near; ++k) {
        measure(scratch.indexed_obstacle[scratch.near_obstacle[k]]);
      }
    } else {
      for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
        if (state.obstacle_active[o] || model.obstacle_collides_after_exit[o]) measure(o);
      }
    }
    state.collisions[i] += in_collision ? 1 : 0;
    state.events[i] += (in_collision && !state.in_collision[i]) ? 1 : 0;
    state.in_collision[i] = in_collision;
    state.swept_collisions[i] += swept_collision ? 1 : 0;
    // The robots near enough to matter: contact (centres nearer than 2r), the smallest gap
    // (capped at 2r), and contact at some instant of the step.
    bool touching_robot = false;
    bool swept_robot = false;
    auto visit = [&](Eigen::Index j) {
      const double dx = state.x[j] - state.x[i];
      const double dy = state.y[j] - state.y[i];
      const double d2 = dx * dx + dy * dy;
      touching_robot = touching_robot || d2 < reach * reach;
      state.robot_min_gap[i] = std::min(state.robot_min_gap[i], std::sqrt(d2) - reach);
      swept_robot =
          swept_robot || SweptContact(state.previous_x[j] - state.previous_x[i],
                                      state.previous_y[j] - state.previous_y[i], dx, dy, reach);
    };
    if (indexed) {
      // A minimum and two ors: the same in any order, so the grid's order does.
      const Eigen::Index near = kernels::NeighboursInAnyOrder(
          scratch.robot_index, state.x[i], state.y[i], search, i, scratch.neighbour);
      for (Eigen::Index k = 0; k < near; ++k) visit(scratch.neighbour[k]);
    } else {
      for (Eigen::Index j = 0; j < model.n_robots; ++j) {
        if (j != i) visit(j);
      }
    }
    state.robot_contacts[i] += touching_robot ? 1 : 0;
    state.swept_robot_contacts[i] += swept_robot ? 1 : 0;
    if (model.world_limits) MeasureWorldLimits(model, state, i);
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
  if (model.avoidance == AvoidanceMethod::kNone) {
    Avoid(model, state, scratch);
  } else {
    // Decision time: every run measures its avoidance stage (a timing, never a result).
    const Clock::time_point start = Clock::now();
    Avoid(model, state, scratch);
    state.avoidance_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  lap(Stage::kAvoid);
  DecideObstacles(model, state, scratch);
  lap(Stage::kObstacle);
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
