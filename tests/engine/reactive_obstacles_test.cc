// Reactive obstacles (engine/obstacle_avoidance.cc): an obstacle of responsibility above 0
// avoids the robots with ORCA, taking its share, decided from the state at k.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/obstacle_avoidance.h"
#include "engine/run.h"
#include "engine/step.h"
#include "engine/validate.h"
#include "kernels/orca.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

using Rig = test::EngineRig;

// One robot standing on its goal at (5, 5) (navigation, no patrol) and one noise-free obstacle
// heading straight at it from the left (past it by k = 50 when it avoids).
Scenario StandingRobot(AvoidanceMethod method, double robot_responsibility,
                       double obstacle_responsibility) {
  Scenario s;
  s.iterations = 60;
  s.task.kind = TaskKind::kNavigation;
  s.robots.starts = {{5.0, 5.0}};
  s.task.goals = {{5.0, 5.0}};
  s.robots.responsibility = robot_responsibility;
  s.patrol.enabled = false;
  s.avoidance.method = method;
  s.obstacles[0].start = {1.0, 5.05};
  s.obstacles[0].velocity = {0.2, 0.0};
  s.obstacles[0].aggressiveness = 0.0;
  s.obstacles[0].responsibility = obstacle_responsibility;
  return s;
}

// The smallest centre distance between robot i and obstacle o over the rows of a trace.
double SmallestDistance(const Trace& trace, Eigen::Index i, Eigen::Index o) {
  double smallest = std::numeric_limits<double>::infinity();
  for (size_t row = 0; row < trace.iteration.size(); ++row) {
    const size_t r = row * static_cast<size_t>(trace.n_robots) + static_cast<size_t>(i);
    const size_t b = row * static_cast<size_t>(trace.n_obstacles) + static_cast<size_t>(o);
    smallest = std::min(smallest, std::hypot(trace.robot_x[r] - trace.obstacle_x[b],
                                             trace.robot_y[r] - trace.obstacle_y[b]));
  }
  return smallest;
}

Trace RunTrace(const Scenario& s, uint64_t seed = 1) {
  const std::optional<Problem> problem = Validate(s);
  EXPECT_FALSE(problem) << problem->path << ": " << problem->found;
  const Model model = Compile(s, Algorithm::kModified);
  Trace trace;
  engine::Run(model, seed, &trace);
  return trace;
}

// A robot that does not avoid (method none, whatever its responsibility, or orca at
// responsibility 0) leaves the whole avoidance to an obstacle of responsibility 1: it passes
// the robot, never nearer than the combined radius. With responsibility 0 it runs into it.
TEST(ReactiveObstacles, TakeTheWholeAvoidanceFromARobotThatDoesNotAvoid) {
  const std::pair<AvoidanceMethod, double> robots[] = {{AvoidanceMethod::kNone, 0.5},
                                                       {AvoidanceMethod::kOptimalReciprocal, 0.0}};
  for (const auto& [method, responsibility] : robots) {
    const std::string name = "method " + std::to_string(static_cast<int>(method));
    const Scenario reactive = StandingRobot(method, responsibility, 1.0);
    const double combined =
        reactive.robots.radius + reactive.obstacles[0].radius + reactive.avoidance.clearance;
    const Trace avoided = RunTrace(reactive);
    ASSERT_EQ(avoided.iteration.size(), 61u) << name;
    EXPECT_GE(SmallestDistance(avoided, 0, 0), combined - 1e-9) << name;
    // It got past the robot, off its line.
    EXPECT_GT(avoided.obstacle_x.back(), 5.0 + combined) << name;
    // The robot never moved.
    for (size_t e = 0; e < avoided.robot_x.size(); ++e) {
      ASSERT_EQ(avoided.robot_x[e], 5.0) << name;
      ASSERT_EQ(avoided.robot_y[e], 5.0) << name;
    }
    const Trace passive = RunTrace(StandingRobot(method, responsibility, 0.0));
    EXPECT_LT(SmallestDistance(passive, 0, 0),
              reactive.robots.radius + reactive.obstacles[0].radius)
        << name;
  }
}

// Obstacles of every motion model, each far from every robot (beyond neighbor_dist): reactive
// or not, every position of the run is the same, bit for bit.
TEST(ReactiveObstacles, BeyondNeighborDistMoveExactlyAsTheirModels) {
  Scenario s;
  s.iterations = 60;
  s.samples.grid_cells = {12, 12};
  s.task.kind = TaskKind::kNavigation;
  s.robots.starts = {{9.2, 9.2}};
  s.task.goals = {{9.2, 9.2}};
  s.patrol.enabled = false;
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.avoidance.orca.neighbor_dist = 2.0;
  s.obstacles.clear();
  const ObstacleMotion motions[] = {ObstacleMotion::kLineJitter, ObstacleMotion::kRandomWalk,
                                    ObstacleMotion::kUnicycle, ObstacleMotion::kBounce,
                                    ObstacleMotion::kWaypoints};
  double y = 0.8;
  for (ObstacleMotion motion : motions) {
    ObstacleDef o;
    o.motion = motion;
    o.radius = 0.2;
    o.start = {1.0, y};
    o.velocity = {0.07, 0.013};
    o.at_bound =
        motion == ObstacleMotion::kBounce ? ObstacleAtBound::kStop : ObstacleAtBound::kBounce;
    if (motion == ObstacleMotion::kWaypoints) o.waypoints = {{1.0, y}, {4.0, y}, {4.0, y + 0.7}};
    s.obstacles.push_back(o);
    y += 1.0;
  }
  const Trace passive = RunTrace(s, 5);
  for (ObstacleDef& o : s.obstacles) o.responsibility = 1.0;
  const Trace reactive = RunTrace(s, 5);
  ASSERT_EQ(passive.obstacle_x.size(), reactive.obstacle_x.size());
  for (size_t e = 0; e < passive.obstacle_x.size(); ++e) {
    ASSERT_EQ(passive.obstacle_x[e], reactive.obstacle_x[e]) << "entry " << e;
    ASSERT_EQ(passive.obstacle_y[e], reactive.obstacle_y[e]) << "entry " << e;
  }
  for (size_t e = 0; e < passive.robot_x.size(); ++e) {
    ASSERT_EQ(passive.robot_x[e], reactive.robot_x[e]) << "entry " << e;
    ASSERT_EQ(passive.robot_y[e], reactive.robot_y[e]) << "entry " << e;
  }
  // Nothing came near: the obstacles stayed more than neighbor_dist from the robot.
  for (Eigen::Index o = 0; o < reactive.n_obstacles; ++o) {
    EXPECT_GT(SmallestDistance(reactive, 0, o), s.avoidance.orca.neighbor_dist);
  }
}

// The robots as the obstacle reads them: positions and velocities.
struct RobotsAt {
  Eigen::ArrayXd x, y, vx, vy;
};

// Obstacle o's step from (ox, oy) at velocity (ovx, ovy) towards `preferred`, computed here from
// the kernels alone against `robots`: nearest first within neighbor_dist, at most max_neighbors.
kernels::Vec2d OrcaStepByHand(const Model& model, const RobotsAt& robots, Eigen::Index o, double ox,
                              double oy, double ovx, double ovy, kernels::Vec2d preferred) {
  std::vector<std::pair<double, Eigen::Index>> near;
  for (Eigen::Index j = 0; j < robots.x.size(); ++j) {
    const double d2 =
        (robots.x[j] - ox) * (robots.x[j] - ox) + (robots.y[j] - oy) * (robots.y[j] - oy);
    if (d2 < model.orca.neighbor_dist * model.orca.neighbor_dist) near.emplace_back(d2, j);
  }
  std::sort(near.begin(), near.end());
  near.resize(std::min(near.size(), static_cast<size_t>(model.orca.max_neighbors)));
  std::vector<kernels::OrcaLine> lines;
  for (const auto& [d2, j] : near) {
    kernels::AgentPair pair;
    pair.rel_position = {robots.x[j] - ox, robots.y[j] - oy};
    pair.velocity_a = {ovx, ovy};
    pair.velocity_b = {robots.vx[j], robots.vy[j]};
    pair.combined_radius = model.obstacle_radius[o] + model.robot_radius[j] + model.clearance;
    const double own = model.obstacle_responsibility[o];
    pair.share = own / (own + model.robot_responsibility[j]);
    lines.push_back(kernels::AgentLine(pair, model.orca.time_horizon, model.dt));
  }
  std::vector<kernels::OrcaLine> projected;
  projected.reserve(lines.size());
  return kernels::SolveOrca(lines, 0, std::hypot(preferred.x, preferred.y), preferred, projected);
}

// The obstacle decides from the state at k: its step equals ORCA computed from the robots'
// x(k) and velocities before the Step, not from where they are after it.
TEST(ReactiveObstacles, DecideFromTheStateAtK) {
  Scenario s;
  s.iterations = 30;
  s.samples.grid_cells = {16, 16};
  s.robots.starts = {{3.0, 4.0}, {5.0, 6.0}, {6.5, 3.5}};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.patrol.enabled = false;
  s.obstacles[0].motion = ObstacleMotion::kBounce;
  s.obstacles[0].start = {1.0, 4.5};
  s.obstacles[0].velocity = {0.25, 0.05};
  s.obstacles[0].responsibility = 0.7;
  ASSERT_FALSE(Validate(s));
  Rig t(s);
  Sense(t.model, t.state);
  PartitionAndGoals(t.model, t.state, t.scratch);
  int deviated = 0;
  for (int k = 0; k < 12; ++k) {
    const State before = t.state;
    const double ox = before.obstacle_x[0];
    const double oy = before.obstacle_y[0];
    // The bounce's own step is its velocity; its last step is what it moved by.
    const kernels::Vec2d preferred{
        (ox + before.obstacle_motion.velocity_x[0] * t.model.dt - ox) / t.model.dt,
        (oy + before.obstacle_motion.velocity_y[0] * t.model.dt - oy) / t.model.dt};
    const double ovx =
        k == 0 ? s.obstacles[0].velocity[0] : (ox - before.previous_obstacle_x[0]) / t.model.dt;
    const double ovy =
        k == 0 ? s.obstacles[0].velocity[1] : (oy - before.previous_obstacle_y[0]) / t.model.dt;
    const RobotsAt at_k{before.x, before.y, before.velocity_x, before.velocity_y};
    const kernels::Vec2d expected = OrcaStepByHand(t.model, at_k, 0, ox, oy, ovx, ovy, preferred);
    Step(t.model, t.state, t.scratch);
    ASSERT_TRUE(t.state.obstacle_active[0]);
    ASSERT_NEAR(t.state.obstacle_x[0], ox + expected.x * t.model.dt, 1e-12) << "k " << k;
    ASSERT_NEAR(t.state.obstacle_y[0], oy + expected.y * t.model.dt, 1e-12) << "k " << k;
    // From the robots after their move the decision would have been another.
    const RobotsAt at_k1{t.state.x, t.state.y, t.state.velocity_x, t.state.velocity_y};
    const kernels::Vec2d moved = OrcaStepByHand(t.model, at_k1, 0, ox, oy, ovx, ovy, preferred);
    if (std::hypot(expected.x - preferred.x, expected.y - preferred.y) > 1e-6 &&
        std::hypot(moved.x - expected.x, moved.y - expected.y) > 1e-6) {
      ++deviated;
    }
  }
  // The check bites: at most steps the obstacle avoided, and x(k + 1) would have changed it.
  EXPECT_GE(deviated, 6);
}

// An obstacle and an orca robot of responsibility 0.5 each, head-on: both take half, both
// deviate, and they never overlap (beyond 1e-9 of the radii).
TEST(ReactiveObstacles, ShareAHeadOnAvoidanceWithAnOrcaRobot) {
  Scenario s;
  s.iterations = 40;
  s.task.kind = TaskKind::kNavigation;
  s.task.preferred_speed = 0.3;
  s.robots.starts = {{8.5, 5.0}};
  s.task.goals = {{1.0, 5.0}};
  s.robots.responsibility = 0.5;
  s.patrol.enabled = false;
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.obstacles[0].start = {1.5, 5.02};
  s.obstacles[0].velocity = {0.3, 0.0};
  s.obstacles[0].aggressiveness = 0.0;
  s.obstacles[0].responsibility = 0.5;
  const Trace trace = RunTrace(s);
  const double radii = s.robots.radius + s.obstacles[0].radius;
  EXPECT_GE(SmallestDistance(trace, 0, 0), radii - 1e-9 * radii);
  double robot_off = 0.0;
  double obstacle_off = 0.0;
  for (size_t row = 0; row < trace.iteration.size(); ++row) {
    robot_off = std::max(robot_off, std::abs(trace.robot_y[row] - 5.0));
    obstacle_off = std::max(obstacle_off, std::abs(trace.obstacle_y[row] - 5.02));
  }
  EXPECT_GT(robot_off, 0.3);
  EXPECT_GT(obstacle_off, 0.3);
  // They passed each other.
  EXPECT_LT(trace.robot_x.back(), trace.obstacle_x.back());
}

// The model's own state keeps its course: a random walk's velocity, a unicycle's heading and a
// line_jitter's nominal velocity stay what the model made them, and once past the robot the
// obstacle moves on at that velocity, on a line beside its old one.
TEST(ReactiveObstacles, ModelStateKeepsItsCourse) {
  for (ObstacleMotion motion :
       {ObstacleMotion::kLineJitter, ObstacleMotion::kRandomWalk, ObstacleMotion::kUnicycle}) {
    const std::string name = "motion " + std::to_string(static_cast<int>(motion));
    Scenario s = StandingRobot(AvoidanceMethod::kNone, 0.5, 1.0);
    s.obstacles[0].motion = motion;
    s.obstacles[0].random_walk.step_std = 0.0;
    s.obstacles[0].random_walk.speed_max = 1.0;
    s.obstacles[0].unicycle.turn_rate_max = 0.0;
    ASSERT_FALSE(Validate(s)) << name;
    Rig t(s);
    Sense(t.model, t.state);
    PartitionAndGoals(t.model, t.state, t.scratch);
    const double heading = t.state.obstacle_motion.heading[0];
    double farthest_off = 0.0;
    for (int k = 0; k < 55; ++k) {
      Step(t.model, t.state, t.scratch);
      ASSERT_TRUE(t.state.obstacle_active[0]) << name << ", k " << k;
      ASSERT_EQ(t.state.obstacle_motion.velocity_x[0], 0.2) << name << ", k " << k;
      ASSERT_EQ(t.state.obstacle_motion.velocity_y[0], 0.0) << name << ", k " << k;
      if (motion == ObstacleMotion::kUnicycle) {
        ASSERT_EQ(t.state.obstacle_motion.heading[0], heading) << name;
      }
      farthest_off = std::max(farthest_off, std::abs(t.state.obstacle_y[0] - 5.05));
    }
    EXPECT_GT(farthest_off, 0.5) << name;  // it did avoid
    // Past the robot: at its model's velocity again, off its old line.
    const double last_x = t.state.obstacle_x[0] - t.state.previous_obstacle_x[0];
    const double last_y = t.state.obstacle_y[0] - t.state.previous_obstacle_y[0];
    EXPECT_NEAR(last_x, 0.2, 1e-12) << name;
    EXPECT_NEAR(last_y, 0.0, 1e-12) << name;
    EXPECT_GT(std::abs(t.state.obstacle_y[0] - 5.05), 0.1) << name;
  }
}

// The share: r_o / (r_o + r_j), the robot's responsibility read as 0 under method none.
TEST(ReactiveObstacles, ShareOfEachPair) {
  Scenario s = StandingRobot(AvoidanceMethod::kOptimalReciprocal, 0.25, 0.75);
  const Model orca = Compile(s, Algorithm::kModified);
  EXPECT_DOUBLE_EQ(ObstacleShare(orca, 0, 0), 0.75);
  const Model none = Compile(s, Algorithm::kExisting);
  EXPECT_EQ(ObstacleShare(none, 0, 0), 1.0);
}

}  // namespace
}  // namespace mrcov::engine
