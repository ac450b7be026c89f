// The bucket grids the step shares between its stages: the one builder of the obstacles' grid
// (engine/obstacle_grid.h), the robots' grid built once for every stage (engine/robot_grid.h),
// and the reactive obstacles' search on it (engine/obstacle_avoidance.cc), the same as the loop.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/avoidance.h"
#include "engine/obstacle_avoidance.h"
#include "engine/obstacle_grid.h"
#include "engine/rng.h"
#include "engine/robot_grid.h"
#include "engine/step.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

using Rig = test::EngineRig;

// `robots` robots and `obstacles` obstacles of responsibility 0.5 scattered over a square of
// side `side`: enough of both for the grids to be in use.
Scenario Scattered(int robots, int obstacles, double side) {
  Scenario s;
  s.iterations = 20;
  s.bound = {{0.0, 0.0}, {0.0, side}, {side, side}, {side, 0.0}};
  s.density[0].mean = {0.5 * side, 0.5 * side};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  Rng rng(5, Stream::kSamples);
  s.robots.starts.clear();
  for (int i = 0; i < robots; ++i) {
    s.robots.starts.push_back({side * rng.Uniform(), side * rng.Uniform()});
  }
  s.obstacles.clear();
  for (int o = 0; o < obstacles; ++o) {
    ObstacleDef obstacle;
    obstacle.start = {side * rng.Uniform(), side * rng.Uniform()};
    obstacle.velocity = {0.2, 0.1};
    obstacle.responsibility = 0.5;
    s.obstacles.push_back(obstacle);
  }
  return s;
}

TEST(ObstacleGrid, HoldsExactlyTheKeptObstaclesInIndexOrder) {
  Rig rig(Scattered(5, 40, 30.0));
  ASSERT_TRUE(rig.model.index_obstacle_contacts);
  Rng rng(17, Stream::kSamples);
  Eigen::ArrayXd x(40), y(40);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<bool> keep(40);
    std::vector<int> kept;
    for (int o = 0; o < 40; ++o) {
      x[o] = 30.0 * rng.Uniform();
      y[o] = 30.0 * rng.Uniform();
      keep[static_cast<size_t>(o)] = rng.Uniform() < 0.6;
      if (keep[static_cast<size_t>(o)]) kept.push_back(o);
    }
    const auto holds =
        trial % 2 ? ObstacleGridHolds::kTruePositions : ObstacleGridHolds::kObservations;
    ASSERT_TRUE(IndexObstacles(
        rig.model, rig.scratch, x, y, [&](Eigen::Index o) { return keep[static_cast<size_t>(o)]; },
        trial % 3 == 0 ? 0.0 : 4.0, holds));
    EXPECT_EQ(rig.scratch.obstacle_grid_holds, holds);
    const Eigen::Index count = rig.scratch.obstacle_index.n_points;
    ASSERT_EQ(count, static_cast<Eigen::Index>(kept.size()));
    for (Eigen::Index e = 0; e < count; ++e) {
      const int o = kept[static_cast<size_t>(e)];
      EXPECT_EQ(rig.scratch.indexed_obstacle[e], o);
      EXPECT_EQ(rig.scratch.indexed_obstacle_x[e], x[o]);
      EXPECT_EQ(rig.scratch.indexed_obstacle_y[e], y[o]);
    }
    // A query of every point answers the grid's entries, each a kept obstacle once.
    const Eigen::Index found =
        kernels::Neighbours(rig.scratch.obstacle_index, 15.0, 15.0,
                            std::numeric_limits<double>::infinity(), -1, rig.scratch.near_obstacle);
    ASSERT_EQ(found, count);
    for (Eigen::Index e = 0; e < found; ++e) EXPECT_EQ(rig.scratch.near_obstacle[e], e);
  }
}

TEST(ObstacleGrid, HoldsNothingWhenAKeptPositionIsNotFinite) {
  Rig rig(Scattered(5, 40, 30.0));
  Eigen::ArrayXd x = Eigen::ArrayXd::Constant(40, 3.0);
  Eigen::ArrayXd y = Eigen::ArrayXd::Constant(40, 4.0);
  x[7] = std::numeric_limits<double>::quiet_NaN();
  auto all = [](Eigen::Index) { return true; };
  auto but_seven = [](Eigen::Index o) { return o != 7; };
  EXPECT_FALSE(
      IndexObstacles(rig.model, rig.scratch, x, y, all, 0.0, ObstacleGridHolds::kObservations));
  EXPECT_EQ(rig.scratch.obstacle_grid_holds, ObstacleGridHolds::kNothing);
  // Not kept, it does not matter.
  EXPECT_TRUE(IndexObstacles(rig.model, rig.scratch, x, y, but_seven, 0.0,
                             ObstacleGridHolds::kTruePositions));
  EXPECT_EQ(rig.scratch.obstacle_grid_holds, ObstacleGridHolds::kTruePositions);
  EXPECT_EQ(rig.scratch.obstacle_index.n_points, 39);
  // A later failure forgets what the grid held.
  EXPECT_FALSE(
      IndexObstacles(rig.model, rig.scratch, x, y, all, 0.0, ObstacleGridHolds::kObservations));
  EXPECT_EQ(rig.scratch.obstacle_grid_holds, ObstacleGridHolds::kNothing);
}

// A mark the builder overwrites: whether IndexRobots rebuilt the grid.
constexpr double kMark = -12345.0;

TEST(RobotGrid, RebuiltOnlyWhenThePositionsChange) {
  Rig rig(Scattered(150, 0, 60.0));
  ASSERT_TRUE(rig.model.index_neighbours);
  const kernels::RobotIndex& index = IndexRobots(rig.model, rig.state, rig.scratch);
  EXPECT_EQ(&index, &rig.scratch.robot_index);
  EXPECT_TRUE((index.x.head(150) == rig.state.x).all());
  EXPECT_TRUE((index.y.head(150) == rig.state.y).all());
  rig.scratch.robot_index.origin_x = kMark;
  IndexRobots(rig.model, rig.state, rig.scratch);
  EXPECT_EQ(rig.scratch.robot_index.origin_x, kMark) << "the same positions: kept";
  rig.state.y[149] = std::nextafter(rig.state.y[149], 100.0);
  IndexRobots(rig.model, rig.state, rig.scratch);
  EXPECT_NE(rig.scratch.robot_index.origin_x, kMark) << "one robot moved: rebuilt";
  EXPECT_EQ(rig.scratch.robot_index.y[149], rig.state.y[149]);
}

TEST(RobotGrid, AStepLeavesTheGridOfTheNewPositionsForTheNext) {
  Rig rig(Scattered(150, 0, 60.0));
  Step(rig.model, rig.state, rig.scratch);
  rig.scratch.robot_index.origin_x = kMark;
  IndexRobots(rig.model, rig.state, rig.scratch);
  EXPECT_EQ(rig.scratch.robot_index.origin_x, kMark);
}

// Every obstacle's choice against robots in random places, with the grid and with the loop: the
// same answer, the same lines (so the same robots, in the same order), bit for bit. Some robots
// sit on a lattice around obstacle 0, at equal distances from it, for ties.
void ExpectSameChoiceOnGrid(int max_neighbors) {
  Rig rig(Scattered(200, 40, 50.0));
  rig.model.orca.max_neighbors = max_neighbors;
  ASSERT_TRUE(rig.model.index_neighbours);
  Rng rng(23, Stream::kSamples);
  int avoided = 0;
  for (int trial = 0; trial < 10; ++trial) {
    for (Eigen::Index j = 0; j < 200; ++j) {
      rig.state.x[j] = 50.0 * rng.Uniform();
      rig.state.y[j] = 50.0 * rng.Uniform();
      rig.state.velocity_x[j] = rng.Uniform() - 0.5;
      rig.state.velocity_y[j] = rng.Uniform() - 0.5;
    }
    for (Eigen::Index o = 0; o < 40; ++o) {
      rig.state.obstacle_x[o] = 50.0 * rng.Uniform();
      rig.state.obstacle_y[o] = 50.0 * rng.Uniform();
      rig.state.obstacle_motion.applied_velocity_x[o] = rng.Uniform() - 0.5;
      rig.state.obstacle_motion.applied_velocity_y[o] = rng.Uniform() - 0.5;
    }
    for (Eigen::Index j = 0; j < 24; ++j) {
      rig.state.x[j] = rig.state.obstacle_x[0] + 2.0 * static_cast<double>(j % 5 - 2);
      rig.state.y[j] = rig.state.obstacle_y[0] + 2.0 * static_cast<double>(j / 5 - 2);
    }
    const kernels::RobotIndex* robots = &IndexRobots(rig.model, rig.state, rig.scratch);
    for (Eigen::Index o = 0; o < 40; ++o) {
      const kernels::Vec2d preferred{rng.Uniform() - 0.5, rng.Uniform() - 0.5};
      kernels::Vec2d on_grid{7.0, 7.0};
      kernels::Vec2d looped{7.0, 7.0};
      const bool a =
          ObstacleAvoidsRobots(rig.model, rig.state, rig.scratch, robots, o, preferred, on_grid);
      const std::vector<kernels::OrcaLine> lines = rig.scratch.orca_lines;
      const bool b =
          ObstacleAvoidsRobots(rig.model, rig.state, rig.scratch, nullptr, o, preferred, looped);
      ASSERT_EQ(a, b) << "trial " << trial << " obstacle " << o;
      EXPECT_EQ(on_grid.x, looped.x);
      EXPECT_EQ(on_grid.y, looped.y);
      if (!a) continue;
      ++avoided;
      ASSERT_EQ(lines.size(), rig.scratch.orca_lines.size());
      for (size_t l = 0; l < lines.size(); ++l) {
        EXPECT_EQ(lines[l].point.x, rig.scratch.orca_lines[l].point.x);
        EXPECT_EQ(lines[l].point.y, rig.scratch.orca_lines[l].point.y);
        EXPECT_EQ(lines[l].direction.x, rig.scratch.orca_lines[l].direction.x);
        EXPECT_EQ(lines[l].direction.y, rig.scratch.orca_lines[l].direction.y);
      }
    }
  }
  EXPECT_GT(avoided, 100) << "most obstacles must have robots in range";
}

TEST(ReactiveObstacleOnGrid, SameNearestRobotsAsTheLoop) { ExpectSameChoiceOnGrid(10); }

TEST(ReactiveObstacleOnGrid, SameNearestRobotsAsTheLoopKeepingMany) {
  ExpectSameChoiceOnGrid(40);  // above NearestRobots::kInsertUpTo: selected at the end
}

// The threat search's nearest robots, found on the grid ring by ring until no robot left can be
// kept, against the loop over every robot: the same threats, bit for bit, for every cap and
// range. Half the robots sit on a lattice of the grid's cell spacing, on the cells' edges, at
// equal distances from each other.
TEST(ThreatSearchInRings, SameNearestRobotsAsTheLoop) {
  Scenario s = Scattered(300, 0, 80.0);
  for (size_t i = 0; i < 150; ++i) {
    s.robots.starts[i] = {5.0 * static_cast<double>(i % 15), 5.0 * static_cast<double>(i / 15)};
  }
  Rig rig(s);
  ASSERT_TRUE(rig.model.index_neighbours);
  Model looped_model = rig.model;
  looped_model.index_neighbours = false;
  Scratch looped = MakeScratch(looped_model);
  for (const double range : {3.0, 15.0, 200.0}) {
    IndexThreats(rig.model, rig.state, rig.scratch, range);
    for (const Eigen::Index keep : {1, 3, 10, 16}) {
      for (Eigen::Index i = 0; i < 300; i += 7) {
        const ThreatCounts a = GatherThreats(rig.model, rig.state, rig.scratch, i, range, keep,
                                             RobotOrder::kNearestFirst);
        const ThreatCounts b = GatherThreats(looped_model, rig.state, looped, i, range, keep,
                                             RobotOrder::kNearestFirst);
        ASSERT_EQ(a.robots, b.robots) << "robot " << i << ", range " << range;
        for (Eigen::Index t = 0; t < a.obstacles + a.robots; ++t) {
          EXPECT_EQ(rig.scratch.threat_rel_x[t], looped.threat_rel_x[t]);
          EXPECT_EQ(rig.scratch.threat_rel_y[t], looped.threat_rel_y[t]);
          EXPECT_EQ(rig.scratch.threat_vel_x[t], looped.threat_vel_x[t]);
          EXPECT_EQ(rig.scratch.threat_radius[t], looped.threat_radius[t]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
