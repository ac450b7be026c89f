// The obstacles' motion models, their behaviour at the bound and their random streams
// (engine/obstacle_motion.cc), each driven through DecideObstacles and MoveObstacles.

#include "engine/obstacle_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/model.h"
#include "engine/state.h"
#include "engine/step.h"
#include "engine/validate.h"

namespace mrcov::engine {
namespace {

// A scenario with one robot, few samples and one obstacle of `motion`, in the bound given.
Scenario Alone(ObstacleMotion motion,
               std::vector<Vec2> bound = {{0, 0}, {0, 10}, {10, 10}, {10, 0}}) {
  Scenario s;
  s.bound = std::move(bound);
  s.samples.grid_cells = {8, 8};
  s.robots.starts = {{5.0, 5.0}};
  s.obstacles[0].motion = motion;
  s.obstacles[0].start = {2.0, 3.0};
  s.obstacles[0].aggressiveness = 0.0;
  return s;
}

// The obstacles alone: `steps` decisions and moves, the robots where they are.
void MoveOnly(const Model& model, State& state, int steps) {
  Scratch scratch = MakeScratch(model);
  for (int k = 0; k < steps; ++k) {
    DecideObstacles(model, state, scratch);
    MoveObstacles(model, state);
    ++state.k;
  }
}

double WrappedAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

TEST(ObstacleRng, ObstacleZeroKeepsTheRunsObstacleStream) {
  Rng zero = ObstacleRng(77, 0);
  Rng stream(77, Stream::kObstacleMotion);
  for (int i = 0; i < 8; ++i) ASSERT_EQ(zero.Next(), stream.Next());
  Rng one = ObstacleRng(77, 1);
  Rng two = ObstacleRng(77, 2);
  EXPECT_NE(one.Next(), two.Next());
}

// The velocity's Gaussian steps, capped, forget the velocity within a few iterations, so the
// position diffuses: its variance grows linearly in time. Test: the variance of the x and y
// displacements at k = 400 against k = 200, from 2000 seeds (4000 displacements each), is
// 2 within 10%; each variance has a relative standard error of sqrt(2 / 4000) = 2.2% and the
// ratio about as much (the two are correlated), so 10% is 4.5 standard errors (a false
// failure about 1 in 10^5). Quadratic growth (a constant random velocity) would give 4.
TEST(RandomWalk, PositionVarianceGrowsLinearly) {
  Scenario s = Alone(ObstacleMotion::kRandomWalk, {{-50, -50}, {-50, 50}, {50, 50}, {50, -50}});
  s.density[0] = {.mean = {0, 0}, .sigma = {20, 20}};  // mass in the large bound
  s.obstacles[0].velocity = {0.0, 0.0};
  s.obstacles[0].random_walk = {.step_std = 0.05, .speed_max = 0.05};
  ASSERT_FALSE(Validate(s));
  const Model model = Compile(s, Algorithm::kModified);
  const int seeds = 2000;
  double sum2_200 = 0.0;
  double sum2_400 = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    State state = MakeState(model, static_cast<uint64_t>(seed));
    MoveOnly(model, state, 200);
    sum2_200 += std::pow(state.obstacle_x[0] - 2.0, 2) + std::pow(state.obstacle_y[0] - 3.0, 2);
    MoveOnly(model, state, 200);
    sum2_400 += std::pow(state.obstacle_x[0] - 2.0, 2) + std::pow(state.obstacle_y[0] - 3.0, 2);
    ASSERT_TRUE(state.obstacle_active[0]);
  }
  EXPECT_NEAR(sum2_400 / sum2_200, 2.0, 0.2);
  EXPECT_GT(sum2_200 / (2 * seeds), 0.3);  // it did move: 0.73 per axis at t = 200
}

TEST(RandomWalk, SpeedStaysCapped) {
  Scenario s = Alone(ObstacleMotion::kRandomWalk);
  s.obstacles[0].at_bound = ObstacleAtBound::kBounce;
  s.obstacles[0].random_walk = {.step_std = 0.2, .speed_max = 0.1};
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 5);
  for (int k = 0; k < 500; ++k) {
    const double x = state.obstacle_x[0];
    const double y = state.obstacle_y[0];
    MoveOnly(model, state, 1);
    ASSERT_LE(std::hypot(state.obstacle_x[0] - x, state.obstacle_y[0] - y), 0.1 + 1e-12);
  }
}

// A pentagon, not a rectangle: the reflection works off any edge of a convex bound.
TEST(Bounce, StaysInsideTheBoundOverALongRun) {
  Scenario s = Alone(ObstacleMotion::kBounce, {{0, 0}, {8, 0}, {10, 6}, {4, 10}, {-2, 5}});
  s.obstacles[0].velocity = {0.7, 0.31};
  ASSERT_FALSE(Validate(s));
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 1);
  int reflections = 0;
  double vx = 0.7;
  double vy = 0.31;
  for (int k = 0; k < 20000; ++k) {
    MoveOnly(model, state, 1);
    ASSERT_TRUE(state.obstacle_active[0]) << "k = " << k;
    ASSERT_TRUE(kernels::Contains(model.bound, state.obstacle_x[0], state.obstacle_y[0]))
        << "k = " << k;
    const ObstacleMotionState& m = state.obstacle_motion;
    // A reflection keeps the speed.
    ASSERT_NEAR(std::hypot(m.velocity_x[0], m.velocity_y[0]), std::hypot(0.7, 0.31), 1e-9);
    if (m.velocity_x[0] != vx || m.velocity_y[0] != vy) ++reflections;
    vx = m.velocity_x[0];
    vy = m.velocity_y[0];
  }
  EXPECT_GT(reflections, 1000);  // about one per 10 to 20 steps
}

TEST(AtBound, LineJitterBouncesAndWrapsAndLeaves) {
  for (ObstacleAtBound rule :
       {ObstacleAtBound::kBounce, ObstacleAtBound::kWrap, ObstacleAtBound::kLeave}) {
    Scenario s = Alone(ObstacleMotion::kLineJitter);
    s.obstacles[0].velocity = {0.3, 0.1};
    s.obstacles[0].aggressiveness = 1.0;
    s.obstacles[0].at_bound = rule;
    ASSERT_FALSE(Validate(s));
    const Model model = Compile(s, Algorithm::kModified);
    State state = MakeState(model, 2);
    MoveOnly(model, state, 1000);
    const double margin = 0.1;  // the jitter, 0.008, goes past the nominal point's bound
    const bool inside = state.obstacle_x[0] >= -margin && state.obstacle_x[0] <= 10 + margin &&
                        state.obstacle_y[0] >= -margin && state.obstacle_y[0] <= 10 + margin;
    if (rule == ObstacleAtBound::kLeave) {
      EXPECT_FALSE(state.obstacle_active[0]);
      EXPECT_GT(state.obstacle_x[0], 10.0);             // it took the step out
      EXPECT_EQ(state.obstacle_exit_iteration[0], 27);  // 2 + 0.3 t > 10 from t = 27
    } else {
      EXPECT_TRUE(state.obstacle_active[0]);
      EXPECT_TRUE(inside) << state.obstacle_x[0] << ", " << state.obstacle_y[0];
    }
  }
}

TEST(AtBound, WrapReentersAtTheOppositeEdge) {
  Scenario s = Alone(ObstacleMotion::kBounce);
  s.obstacles[0].motion = ObstacleMotion::kLineJitter;
  s.obstacles[0].velocity = {0.5, 0.0};
  s.obstacles[0].at_bound = ObstacleAtBound::kWrap;
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 0);
  MoveOnly(model, state, 17);  // 2 + 8.5 = 10.5: 0.5 past the right edge
  EXPECT_DOUBLE_EQ(state.obstacle_x[0], 0.5);
  EXPECT_EQ(state.obstacle_y[0], 3.0);
  MoveOnly(model, state, 1);
  EXPECT_DOUBLE_EQ(state.obstacle_x[0], 1.0);
}

// Against a robot that does not move, the distance falls by exactly its speed each step and
// never grows, down to 0.
TEST(Pursuer, ClosesOnAStillRobotMonotonically) {
  Scenario s = Alone(ObstacleMotion::kPursuer);
  s.robots.starts = {{8.0, 8.0}, {9.5, 0.5}};
  s.obstacles[0].velocity = {0.1, 0.0};  // speed 0.1
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 0);
  double distance = std::hypot(8.0 - 2.0, 8.0 - 3.0);  // robot 0 is the nearer
  for (int k = 0; k < 200; ++k) {
    MoveOnly(model, state, 1);
    const double now = std::hypot(8.0 - state.obstacle_x[0], 8.0 - state.obstacle_y[0]);
    ASSERT_NEAR(now, std::max(distance - 0.1, 0.0), 1e-9) << "k = " << k;
    ASSERT_LE(now, distance);
    distance = now;
  }
  EXPECT_EQ(distance, 0.0);
}

// In a whole step the pursuer heads for where the robots were at k, not where they moved.
TEST(Pursuer, DecidesFromTheRobotsBeforeTheyMove) {
  Scenario s = Alone(ObstacleMotion::kPursuer);
  s.robots.starts = {{8.0, 8.0}};
  s.obstacles[0].velocity = {0.1, 0.0};
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 0);
  Scratch scratch = MakeScratch(model);
  Sense(model, state);
  PartitionAndGoals(model, state, scratch);
  for (int k = 0; k < 20; ++k) {
    const double rx = state.x[0];
    const double ry = state.y[0];
    const double ox = state.obstacle_x[0];
    const double oy = state.obstacle_y[0];
    Step(model, state, scratch);
    ASSERT_NE(state.x[0], rx);  // the robot moved in the step
    const double d = std::hypot(rx - ox, ry - oy);
    ASSERT_NEAR(state.obstacle_x[0], ox + 0.1 * (rx - ox) / d, 1e-12) << "k = " << k;
    ASSERT_NEAR(state.obstacle_y[0], oy + 0.1 * (ry - oy) / d, 1e-12) << "k = " << k;
  }
}

// The point at arc length `a` of the closed square path from its first corner.
Vec2 OnSquare(double a) {
  const Vec2 corners[] = {{2, 3}, {8, 3}, {8, 9}, {2, 9}};
  a = std::fmod(a, 24.0);
  const int side = static_cast<int>(a / 6.0);
  const double f = (a - 6.0 * side) / 6.0;
  const Vec2& p = corners[side];
  const Vec2& q = corners[(side + 1) % 4];
  return {p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])};
}

// From its first corner, it is at arc length speed * t of the path at every step, so it visits
// each corner and laps at constant speed, cutting no corner (0.35 is no divisor of a side).
TEST(Waypoints, VisitsItsPointsAtConstantSpeed) {
  Scenario s = Alone(ObstacleMotion::kWaypoints);
  s.obstacles[0].velocity = {0.0, 0.35};
  s.obstacles[0].waypoints = {{8, 3}, {8, 9}, {2, 9}, {2, 3}};  // starting at (2, 3)
  ASSERT_FALSE(Validate(s));
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 0);
  for (int k = 1; k <= 300; ++k) {  // more than 4 laps
    MoveOnly(model, state, 1);
    const Vec2 p = OnSquare(0.35 * k);
    ASSERT_NEAR(state.obstacle_x[0], p[0], 1e-9) << "k = " << k;
    ASSERT_NEAR(state.obstacle_y[0], p[1], 1e-9) << "k = " << k;
  }
  EXPECT_TRUE(state.obstacle_active[0]);
}

// Eqs. 3.16-3.18: the speed is |velocity| and each step turns the heading by at most
// turn_rate_max dt; dt = 0.5 checks the dt.
TEST(Unicycle, HeadingChangePerStepIsWithinTheBound) {
  Scenario s =
      Alone(ObstacleMotion::kUnicycle, {{-150, -150}, {-150, 150}, {150, 150}, {150, -150}});
  s.density[0] = {.mean = {0, 0}, .sigma = {100, 100}};  // mass in the large bound
  s.dt = 0.5;
  s.obstacles[0].velocity = {0.06, 0.08};  // speed 0.1
  s.obstacles[0].unicycle.turn_rate_max = 0.4;
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, 9);
  double heading = std::atan2(0.08, 0.06);
  double largest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double x = state.obstacle_x[0];
    const double y = state.obstacle_y[0];
    MoveOnly(model, state, 1);
    const double dx = state.obstacle_x[0] - x;
    const double dy = state.obstacle_y[0] - y;
    ASSERT_NEAR(std::hypot(dx, dy), 0.1 * 0.5, 1e-12);
    const double turn = std::abs(WrappedAngle(std::atan2(dy, dx) - heading));
    ASSERT_LE(turn, 0.4 * 0.5 + 1e-9) << "k = " << k;
    largest = std::max(largest, turn);
    heading = std::atan2(dy, dx);
  }
  EXPECT_GT(largest, 0.19);  // the bound is reached, not just respected
}

// Each obstacle draws from its own stream: a second obstacle, or an obstacle before it
// leaving the bound early, leaves an obstacle's trajectory as it was, bit for bit, in whole
// runs with avoidance.
TEST(Streams, AnotherObstacleLeavesATrajectoryUnchanged) {
  Scenario one;
  one.iterations = 300;
  one.obstacles[0].aggressiveness = 5.0;
  one.obstacles[0].velocity = {0.02, 0.0};
  Scenario two = one;
  ObstacleDef walker;
  walker.motion = ObstacleMotion::kRandomWalk;
  walker.start = {8.0, 8.0};
  walker.at_bound = ObstacleAtBound::kBounce;
  two.obstacles.push_back(walker);
  // The same second obstacle behind a first one that leaves at once, and one that does not.
  Scenario early = two;
  early.obstacles[0].velocity = {-2.0, 0.0};
  auto trajectory = [](const Scenario& s, Eigen::Index o) {
    const Model model = Compile(s, Algorithm::kModified);
    State state = MakeState(model, 11);
    Scratch scratch = MakeScratch(model);
    Sense(model, state);
    PartitionAndGoals(model, state, scratch);
    std::vector<double> path;
    for (int k = 0; k < s.iterations; ++k) {
      Step(model, state, scratch);
      path.push_back(state.obstacle_x[o]);
      path.push_back(state.obstacle_y[o]);
    }
    return path;
  };
  EXPECT_EQ(trajectory(one, 0), trajectory(two, 0));
  EXPECT_EQ(trajectory(two, 1), trajectory(early, 1));
}

}  // namespace
}  // namespace mrcov::engine
