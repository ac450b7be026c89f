#include "engine/run.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "engine/metrics.h"
#include "engine/state.h"

namespace mrcov::engine {
namespace {

void Reserve(const Model& model, Trace& trace) {
  const auto rows = static_cast<size_t>(model.iterations + 1);
  const auto n = rows * static_cast<size_t>(model.n_robots);
  const auto m = rows * static_cast<size_t>(model.n_obstacles);
  trace = Trace{};
  trace.n_robots = model.n_robots;
  trace.n_obstacles = model.n_obstacles;
  trace.iteration.reserve(rows);
  for (auto* v : {&trace.robot_x, &trace.robot_y, &trace.goal_x, &trace.goal_y}) v->reserve(n);
  trace.in_collision.reserve(n);
  for (auto* v : {&trace.obstacle_x, &trace.obstacle_y, &trace.observed_x, &trace.observed_y}) {
    v->reserve(m);
  }
  trace.obstacle_active.reserve(m);
  trace.position_error.reserve(rows);
  trace.objective.reserve(rows);
  if (model.kinematics == KinematicsModel::kUnicycle) trace.heading.reserve(n);
}

void Record(const Model& model, const State& state, Trace& trace) {
  trace.iteration.push_back(state.k);
  for (Eigen::Index i = 0; i < model.n_robots; ++i) {
    trace.robot_x.push_back(state.x[i]);
    trace.robot_y.push_back(state.y[i]);
    trace.goal_x.push_back(state.goal_x[i]);
    trace.goal_y.push_back(state.goal_y[i]);
    trace.in_collision.push_back(state.in_collision[i] ? 1 : 0);
  }
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    trace.obstacle_x.push_back(state.obstacle_x[o]);
    trace.obstacle_y.push_back(state.obstacle_y[o]);
    trace.observed_x.push_back(state.observed_x[o]);
    trace.observed_y.push_back(state.observed_y[o]);
    trace.obstacle_active.push_back(state.obstacle_active[o] ? 1 : 0);
  }
  trace.position_error.push_back(state.position_error);
  trace.objective.push_back(state.objective);
  if (model.kinematics == KinematicsModel::kUnicycle) {
    for (Eigen::Index i = 0; i < model.n_robots; ++i) trace.heading.push_back(state.heading[i]);
  }
}

RunSummary Summarise(const Model& model, const State& state, uint64_t seed) {
  RunSummary s;
  s.seed = seed;
  const auto n = static_cast<size_t>(model.n_robots);
  s.collisions.resize(n);
  s.events.resize(n);
  s.robot_contacts.resize(n);
  s.min_separation.resize(n);
  s.path_length.resize(n);
  s.robot_min_gap.resize(n);
  s.swept_collisions.resize(n);
  s.swept_robot_contacts.resize(n);
  s.heading_change.resize(n);
  s.mean_squared_acceleration.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    s.collisions[i] = state.collisions[e];
    s.events[i] = state.events[e];
    s.robot_contacts[i] = state.robot_contacts[e];
    s.min_separation[i] = state.min_separation[e];
    s.path_length[i] = state.path_length[e];
    s.robot_min_gap[i] = state.robot_min_gap[e];
    s.swept_collisions[i] = state.swept_collisions[e];
    s.swept_robot_contacts[i] = state.swept_robot_contacts[e];
    s.heading_change[i] = state.heading_steps[e] > 0
                              ? state.heading_change_sum[e] / state.heading_steps[e]
                              : std::numeric_limits<double>::quiet_NaN();
    s.mean_squared_acceleration[i] = state.squared_acceleration[e] / model.iterations;
    s.total_collisions += state.collisions[e];
    s.total_events += state.events[e];
    s.robots_in_collision += state.collisions[e] > 0 ? 1 : 0;
  }
  s.navigation = model.navigation;
  if (model.navigation) {
    s.arrival_iteration.assign(state.arrival_iteration.begin(), state.arrival_iteration.end());
    s.all_arrived_iteration = state.all_arrived_iteration;
    s.path_ratio.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      const double straight =
          std::hypot(state.goal_x[e] - state.start_x[e], state.goal_y[e] - state.start_y[e]);
      s.path_ratio[i] = straight > 0.0 ? state.path_length[e] / straight
                                       : std::numeric_limits<double>::quiet_NaN();
    }
  }
  s.tracking_error.resize(static_cast<size_t>(state.tracking_error_sum.size()));
  for (size_t i = 0; i < s.tracking_error.size(); ++i) {
    s.tracking_error[i] = state.tracking_error_sum[static_cast<Eigen::Index>(i)] / model.iterations;
  }
  if (model.world_limits) {
    s.wall_contacts.assign(state.wall_contacts.begin(), state.wall_contacts.end());
    s.static_overlaps.assign(state.static_overlaps.begin(), state.static_overlaps.end());
    s.min_static_gap.assign(state.min_static_gap.begin(), state.min_static_gap.end());
  }
  s.final_position_error = state.position_error;
  s.final_objective = state.objective;
  s.coverage_complete = !model.navigation && state.last_iteration_above_epsilon < model.iterations;
  s.completion_iteration = s.coverage_complete ? state.last_iteration_above_epsilon + 1 : -1;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (state.obstacle_exit_iteration[o] < 0) {
      s.obstacle_exit_iteration = -1;
      break;
    }
    s.obstacle_exit_iteration =
        std::max(s.obstacle_exit_iteration, state.obstacle_exit_iteration[o]);
  }
  return s;
}

// Once per iteration: the position error is the mean distance of every robot to its goal, so
// it is finite exactly when every position and goal is.
void CheckFinite(const State& state, uint64_t seed, const char* what, double value) {
  if (std::isfinite(value)) return;
  throw RunError("", "seed " + std::to_string(seed) + ": the run's " + what +
                         " is not finite at iteration " + std::to_string(state.k) + " (" +
                         (std::isnan(value) ? "nan" : "inf") +
                         "): positions or goals overflowed (dt, the density's weights or the "
                         "bound's scale too extreme for double precision)");
}

}  // namespace

RunSummary Run(const Model& model, uint64_t seed, Trace* trace, StageProfile* profile) {
  const auto start = std::chrono::steady_clock::now();
  State state = MakeState(model, seed);
  state.objective_each_step = trace != nullptr;  // else H at k = K alone, for the summary
  Scratch scratch = MakeScratch(model);
  Sense(model, state);
  PartitionAndGoals(model, state, scratch);
  CheckFinite(state, seed, "position error", state.position_error);
  if (trace) {
    Reserve(model, *trace);
    Record(model, state, *trace);
  }
  for (int k = 0; k < model.iterations; ++k) {
    Step(model, state, scratch, profile);
    CheckFinite(state, seed, "position error", state.position_error);
    if (trace) Record(model, state, *trace);
  }
  if (!model.navigation) CheckFinite(state, seed, "objective", state.objective);
  RunSummary summary = Summarise(model, state, seed);
  SummariseOverRobots(summary);
  summary.decision_seconds =
      state.avoidance_seconds / (static_cast<double>(model.iterations) * model.n_robots);
  summary.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace mrcov::engine
