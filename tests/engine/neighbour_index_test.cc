// The robots' bucket grid in the threat search and the contact check, and the obstacles' in
// the threat search, change the speed only: a run gives the same results, bit for bit, with the
// grids and with the loops.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

#include "engine/rng.h"
#include "engine/run.h"

namespace mrcov::engine {
namespace {

// 120 robots of radius 0.3 scattered over the 10 x 10 bound: they touch each other and are each
// other's threats from the first steps.
Scenario Crowd() {
  Scenario s;
  s.iterations = 60;
  s.robots.radius = 0.3;
  s.avoidance.safety_margin = 2.0;
  s.robots.starts.clear();
  Rng rng(99, Stream::kSamples);
  for (int i = 0; i < 120; ++i) {
    s.robots.starts.push_back({0.5 + 9.0 * rng.Uniform(), 0.5 + 9.0 * rng.Uniform()});
  }
  return s;
}

TEST(NeighbourIndex, OnFromAHundredRobots) {
  EXPECT_TRUE(Compile(Crowd(), Algorithm::kModified).index_neighbours);
  EXPECT_FALSE(Compile(Scenario{}, Algorithm::kModified).index_neighbours);
}

TEST(NeighbourIndex, SameRunWithAndWithoutTheGrid) {
  Model indexed = Compile(Crowd(), Algorithm::kModified);
  Model looped = indexed;
  looped.index_neighbours = false;
  for (uint64_t seed : {1u, 2u}) {
    const RunSummary a = engine::Run(indexed, seed);
    const RunSummary b = engine::Run(looped, seed);
    int contacts = 0;
    for (int c : a.robot_contacts) contacts += c;
    EXPECT_GT(contacts, 0) << "the crowd must touch for the contact check to be exercised";
    EXPECT_EQ(a.robot_contacts, b.robot_contacts) << "seed " << seed;
    EXPECT_EQ(a.collisions, b.collisions) << "seed " << seed;
    EXPECT_EQ(a.path_length, b.path_length) << "seed " << seed;
    EXPECT_EQ(a.min_separation, b.min_separation) << "seed " << seed;
    EXPECT_EQ(a.final_objective, b.final_objective) << "seed " << seed;
  }
}

// 40 obstacles (the first from which the threat search indexes them), half of the report's
// line_jitter kind that stop and go inactive when their paths leave the bound, a quarter
// bouncing, a quarter random walks; 12 robots among them.
Scenario ManyObstacles(AvoidanceMethod method) {
  Scenario s;
  s.iterations = 150;
  s.avoidance.method = method;
  s.obstacles.clear();
  Rng rng(7, Stream::kSamples);
  for (int o = 0; o < 40; ++o) {
    ObstacleDef obstacle;
    obstacle.radius = 0.2;
    obstacle.start = {0.5 + 9.0 * rng.Uniform(), 0.5 + 9.0 * rng.Uniform()};
    const double angle = 2.0 * std::numbers::pi * rng.Uniform();
    obstacle.velocity = {0.08 * std::cos(angle), 0.08 * std::sin(angle)};
    if (o % 4 == 1) obstacle.motion = ObstacleMotion::kBounce;
    if (o % 4 == 3) obstacle.motion = ObstacleMotion::kRandomWalk;
    s.obstacles.push_back(obstacle);
  }
  s.robots.starts.clear();
  for (int i = 0; i < 12; ++i) {
    s.robots.starts.push_back({1.0 + 8.0 * rng.Uniform(), 1.0 + 8.0 * rng.Uniform()});
  }
  return s;
}

TEST(ObstacleIndex, OnFromThirtyTwoObstaclesObservedInCommon) {
  EXPECT_TRUE(Compile(ManyObstacles(AvoidanceMethod::kVelocityObstacle), Algorithm::kModified)
                  .index_obstacles);
  Scenario fewer = ManyObstacles(AvoidanceMethod::kVelocityObstacle);
  fewer.obstacles.resize(kIndexObstaclesFrom - 1);
  EXPECT_FALSE(Compile(fewer, Algorithm::kModified).index_obstacles);
  Scenario own = ManyObstacles(AvoidanceMethod::kVelocityObstacle);
  own.sensing.obstacle_observation = ObstacleObservation::kPerRobot;
  EXPECT_FALSE(Compile(own, Algorithm::kModified).index_obstacles);
}

// Every method, with unlimited and with limited sight: the same run and the same contact metrics
// with the obstacles' grids as with the loops over them, while obstacles leave the bound and go
// inactive.
TEST(ObstacleIndex, SameRunWithAndWithoutTheGrid) {
  int total_collisions = 0;
  for (const AvoidanceMethod method : kEveryAvoidanceMethod) {
    if (method == AvoidanceMethod::kNone) continue;
    for (const bool limited : {false, true}) {
      Scenario s = ManyObstacles(method);
      if (limited) {
        s.sensing.range = 1.5;
        s.sensing.field_of_view = 180.0;
      }
      Model indexed = Compile(s, Algorithm::kModified);
      ASSERT_TRUE(indexed.index_obstacles);
      ASSERT_TRUE(indexed.index_obstacle_contacts);
      Model looped = indexed;
      looped.index_obstacles = false;
      looped.index_obstacle_contacts = false;
      Trace a, b;
      const RunSummary on_grid = engine::Run(indexed, 3, &a);
      const RunSummary in_loop = engine::Run(looped, 3, &b);
      const std::string where = "method " + std::to_string(static_cast<int>(method)) +
                                (limited ? ", limited sight" : ", unlimited sight");
      const auto last_row = a.obstacle_active.end() - static_cast<std::ptrdiff_t>(a.n_obstacles);
      EXPECT_LT(std::count(last_row, a.obstacle_active.end(), 1), a.n_obstacles)
          << where << ": obstacles must leave for the inactive ones to be skipped";
      EXPECT_EQ(a.robot_x, b.robot_x) << where;
      EXPECT_EQ(a.robot_y, b.robot_y) << where;
      // The contact check's metrics, bit for bit (the avoidance keeps robots clear of the
      // obstacles it sees, so collisions come with limited sight).
      EXPECT_EQ(on_grid.collisions, in_loop.collisions) << where;
      EXPECT_EQ(on_grid.events, in_loop.events) << where;
      EXPECT_EQ(on_grid.swept_collisions, in_loop.swept_collisions) << where;
      EXPECT_EQ(on_grid.min_separation, in_loop.min_separation) << where;
      if (limited) total_collisions += on_grid.total_collisions;
      // The obstacles matter: without avoidance the robots move otherwise.
      Scenario blind = s;
      blind.avoidance.method = AvoidanceMethod::kNone;
      Trace c;
      engine::Run(Compile(blind, Algorithm::kModified), 3, &c);
      EXPECT_NE(a.robot_x, c.robot_x) << where;
    }
  }
  EXPECT_GT(total_collisions, 0) << "collisions must happen for the contact check to be tested";
}

}  // namespace
}  // namespace mrcov::engine
