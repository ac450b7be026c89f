// The partition routes of samples.partition: the grid walk gives brute force's goals along a
// whole run, `auto` takes it only where it wins, and the reference scenario stays on brute force
// (so its reference statistics keep their trajectories).

#include <gtest/gtest.h>

#include <cmath>

#include "engine/run.h"
#include "engine/step.h"
#include "kernels/partition_grid.h"

namespace mrcov::engine {
namespace {

// Grid rows long enough for the walk to win at 5 robots (see kernels::GridRouteWins).
Scenario FineGrid(PartitionRoute route) {
  Scenario s;
  s.samples.grid_cells = {400, 400};
  s.samples.partition = route;
  return s;
}

double RelativeGap(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

// Along a modified run partitioned by brute force, the grid walk's goals and objective on every
// state agree with brute force's to 1e-12 relative (the walk's sums are differences of prefix
// sums, within about 1e-13 of the direct sums; its owners are exactly brute force's).
TEST(PartitionRoute, GridRowsGiveBruteForceGoalsAlongARun) {
  const Model brute = Compile(FineGrid(PartitionRoute::kBruteForce), Algorithm::kModified);
  const Model grid = Compile(FineGrid(PartitionRoute::kGridRows), Algorithm::kModified);
  ASSERT_NE(grid.grid_rows, nullptr);
  State state = MakeState(brute, 7);
  Scratch scratch = MakeScratch(brute);
  Scratch grid_scratch = MakeScratch(grid);
  Sense(brute, state);
  PartitionAndGoals(brute, state, scratch);
  for (int k = 0; k < 80; ++k) {
    State probe = state;
    PartitionAndGoals(grid, probe, grid_scratch);
    for (Eigen::Index i = 0; i < brute.n_robots; ++i) {
      EXPECT_LT(RelativeGap(probe.goal_x[i], state.goal_x[i]), 1e-12) << "k " << k << " i " << i;
      EXPECT_LT(RelativeGap(probe.goal_y[i], state.goal_y[i]), 1e-12) << "k " << k << " i " << i;
    }
    EXPECT_LT(RelativeGap(probe.objective, state.objective), 1e-12) << "k " << k;
    Step(brute, state, scratch);
  }
}

TEST(PartitionRoute, AutoTakesTheGridWalkWhereItWins) {
  const Model fine = Compile(FineGrid(PartitionRoute::kAuto), Algorithm::kExisting);
  ASSERT_NE(fine.grid_rows, nullptr);
  EXPECT_TRUE(kernels::GridRouteWins(*fine.grid_rows, fine.n_robots));

  const Model reference = Compile(Scenario{}, Algorithm::kExisting);
  ASSERT_NE(reference.grid_rows, nullptr);
  EXPECT_FALSE(kernels::GridRouteWins(*reference.grid_rows, reference.n_robots));
}

TEST(PartitionRoute, NoGridRowsWhereTheWalkCannotApply) {
  Scenario uniform;
  uniform.samples.kind = SampleKind::kUniform;
  EXPECT_EQ(Compile(uniform, Algorithm::kExisting).grid_rows, nullptr);

  Scenario drifting = FineGrid(PartitionRoute::kAuto);
  drifting.density[0].mean_velocity = {0.01, 0.0};
  EXPECT_EQ(Compile(drifting, Algorithm::kExisting).grid_rows, nullptr);

  EXPECT_EQ(Compile(FineGrid(PartitionRoute::kBruteForce), Algorithm::kExisting).grid_rows,
            nullptr);
}

// `auto` on the reference grid (100 x 100, 5 robots) is brute force: the same run bit for bit.
TEST(PartitionRoute, ReferenceScenarioRunsOnBruteForce) {
  Scenario forced;
  forced.samples.partition = PartitionRoute::kBruteForce;
  const RunSummary automatic = engine::Run(Compile(Scenario{}, Algorithm::kModified), 11);
  const RunSummary brute = engine::Run(Compile(forced, Algorithm::kModified), 11);
  EXPECT_EQ(automatic.final_objective, brute.final_objective);
  EXPECT_EQ(automatic.final_position_error, brute.final_position_error);
  EXPECT_EQ(automatic.path_length, brute.path_length);
}

}  // namespace
}  // namespace mrcov::engine
