// The partition routes of samples.partition: the grid walk and the indexed route give brute
// force's goals along whole runs (grid and uniform samples, static and drifting densities), and
// `auto` takes the route kernels::FastestRoute measured fastest.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/rng.h"
#include "engine/step.h"

namespace mrcov::engine {
namespace {

double RelativeGap(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

struct RouteCase {
  std::string name;
  PartitionRoute route;
  int grid_side;  // grid samples of this many cells a side; 0: uniform samples
  int robots;     // 5: the reference starts; more: uniform starts
  bool drifting;  // the density's mean drifts
};

Scenario ScenarioOf(const RouteCase& c, PartitionRoute route) {
  Scenario s;
  if (c.grid_side > 0) {
    s.samples.grid_cells = {c.grid_side, c.grid_side};
  } else {
    s.samples.kind = SampleKind::kUniform;
  }
  if (c.robots != 5) {
    s.robots.radius = 0.3;
    s.robots.starts.clear();
    Rng rng(5, Stream::kSamples);
    for (int i = 0; i < c.robots; ++i) {
      s.robots.starts.push_back({0.1 + 9.8 * rng.Uniform(), 0.1 + 9.8 * rng.Uniform()});
    }
  }
  if (c.drifting) s.density[0].mean_velocity = {0.004, -0.003};
  s.samples.partition = route;
  return s;
}

class RouteAlongARun : public testing::TestWithParam<RouteCase> {};

// Along a modified run partitioned by brute force, the route's goals and objective on every
// state agree with brute force's to 1e-12 relative: its owners are exactly brute force's and its
// sums differ in their order only (the walk's are differences of prefix sums, within about
// 1e-13).
TEST_P(RouteAlongARun, GivesBruteForceGoals) {
  const RouteCase& c = GetParam();
  const Model brute = Compile(ScenarioOf(c, PartitionRoute::kBruteForce), Algorithm::kModified);
  const Model routed = Compile(ScenarioOf(c, c.route), Algorithm::kModified);
  ASSERT_EQ(brute.partition_route, kernels::Route::kBruteForce);
  ASSERT_NE(routed.partition_route, kernels::Route::kBruteForce);
  const uint64_t seed = 7;
  State state = MakeState(brute, seed);
  State probe = MakeState(routed, seed);  // the same uniform samples: the same run seed
  Scratch scratch = MakeScratch(brute);
  Scratch routed_scratch = MakeScratch(routed);
  Sense(brute, state);
  PartitionAndGoals(brute, state, scratch);
  for (int k = 0; k < 60; ++k) {
    probe.k = state.k;
    probe.x = state.x;
    probe.y = state.y;
    PartitionAndGoals(routed, probe, routed_scratch);
    for (Eigen::Index i = 0; i < brute.n_robots; ++i) {
      ASSERT_LT(RelativeGap(probe.goal_x[i], state.goal_x[i]), 1e-12) << "k " << k << " i " << i;
      ASSERT_LT(RelativeGap(probe.goal_y[i], state.goal_y[i]), 1e-12) << "k " << k << " i " << i;
    }
    ASSERT_LT(RelativeGap(probe.objective, state.objective), 1e-12) << "k " << k;
    Step(brute, state, scratch);
  }
}

INSTANTIATE_TEST_SUITE_P(
    PartitionRoute, RouteAlongARun,
    testing::Values(RouteCase{"GridRowsFineGrid", PartitionRoute::kGridRows, 400, 5, false},
                    RouteCase{"IndexReferenceGrid", PartitionRoute::kRobotIndex, 100, 5, false},
                    RouteCase{"IndexManyRobots", PartitionRoute::kRobotIndex, 100, 60, false},
                    RouteCase{"IndexUniformSamples", PartitionRoute::kRobotIndex, 0, 60, false},
                    RouteCase{"IndexDriftingDensity", PartitionRoute::kRobotIndex, 100, 60, true},
                    RouteCase{"IndexUniformDrifting", PartitionRoute::kRobotIndex, 0, 5, true}),
    [](const testing::TestParamInfo<RouteCase>& info) { return info.param.name; });

kernels::Route AutoRoute(int grid_side, int robots, bool drifting = false) {
  const RouteCase c{"", PartitionRoute::kAuto, grid_side, robots, drifting};
  return Compile(ScenarioOf(c, PartitionRoute::kAuto), Algorithm::kExisting).partition_route;
}

// kernels::FastestRoute's measured choices: the walk on long rows per robot, the indexed route
// from 4 robots otherwise, brute force for fewer.
TEST(PartitionRoute, AutoTakesTheFastestRoute) {
  EXPECT_EQ(AutoRoute(400, 5), kernels::Route::kGridRows);
  EXPECT_EQ(AutoRoute(100, 5), kernels::Route::kIndexed);  // the reference scenario
  EXPECT_EQ(AutoRoute(400, 60), kernels::Route::kIndexed);
  EXPECT_EQ(AutoRoute(400, 5, true), kernels::Route::kIndexed);  // drifting: no prefix sums
  EXPECT_EQ(AutoRoute(0, 60), kernels::Route::kIndexed);
  EXPECT_EQ(AutoRoute(100, 3), kernels::Route::kBruteForce);
}

TEST(PartitionRoute, OnlyTheChosenRoutesSetUpIsBuilt) {
  const Model walk =
      Compile(ScenarioOf({"", PartitionRoute::kGridRows, 400, 5, false}, PartitionRoute::kGridRows),
              Algorithm::kExisting);
  EXPECT_NE(walk.grid_rows, nullptr);
  EXPECT_EQ(walk.sample_tiles, nullptr);
  const Model indexed = Compile(Scenario{}, Algorithm::kExisting);
  EXPECT_EQ(indexed.grid_rows, nullptr);
  EXPECT_NE(indexed.sample_tiles, nullptr);
  Scenario forced;
  forced.samples.partition = PartitionRoute::kBruteForce;
  const Model brute = Compile(forced, Algorithm::kExisting);
  EXPECT_EQ(brute.grid_rows, nullptr);
  EXPECT_EQ(brute.sample_tiles, nullptr);
}

}  // namespace
}  // namespace mrcov::engine
