// One run: the summary against the trace, invariants of every iteration, and what the seed does
// and does not change.

#include "engine/run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/validate.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

Scenario Short(int iterations = 120) {
  Scenario s;
  s.iterations = iterations;
  return s;
}

TEST(Run, SummaryHasOneEntryPerRobotAndConsistentTotals) {
  const Model m = Compile(Scenario{}, Algorithm::kExisting);
  const RunSummary s = engine::Run(m, 4);
  EXPECT_EQ(s.seed, 4u);
  for (size_t n : {s.collisions.size(), s.events.size(), s.robot_contacts.size(),
                   s.min_separation.size(), s.path_length.size()}) {
    EXPECT_EQ(n, 5u);
  }
  int total = 0, events = 0, robots = 0;
  for (size_t i = 0; i < 5; ++i) {
    total += s.collisions[i];
    events += s.events[i];
    robots += s.collisions[i] > 0;
    EXPECT_LE(s.events[i], s.collisions[i]);
    EXPECT_EQ(s.events[i] > 0, s.collisions[i] > 0);
    // A robot in collision overlapped the obstacle at some point.
    EXPECT_EQ(s.collisions[i] > 0, s.min_separation[i] < 0);
  }
  EXPECT_EQ(s.total_collisions, total);
  EXPECT_EQ(s.total_events, events);
  EXPECT_EQ(s.robots_in_collision, robots);
  EXPECT_EQ(s.coverage_complete, s.completion_iteration >= 0);
  EXPECT_GE(s.compute_seconds, 0.0);
}

TEST(Run, TraceHasOneRowPerIterationAndAgreesWithTheSummary) {
  const Model m = Compile(Scenario{}, Algorithm::kExisting);
  Trace t;
  const RunSummary s = engine::Run(m, 2, &t);
  const size_t rows = 501;
  ASSERT_EQ(t.iteration.size(), rows);
  for (size_t k = 0; k < rows; ++k) ASSERT_EQ(t.iteration[k], static_cast<int>(k));
  ASSERT_EQ(t.robot_x.size(), rows * 5);
  ASSERT_EQ(t.in_collision.size(), rows * 5);
  ASSERT_EQ(t.obstacle_x.size(), rows * 1);
  ASSERT_EQ(t.position_error.size(), rows);
  // Collisions are counted over k = 1..K: the flags of those rows.
  for (size_t i = 0; i < 5; ++i) {
    int flagged = 0, entries = 0;
    for (size_t k = 1; k < rows; ++k) {
      flagged += t.in_collision[k * 5 + i];
      entries += t.in_collision[k * 5 + i] && !t.in_collision[(k - 1) * 5 + i];
    }
    EXPECT_EQ(flagged, s.collisions[i]) << "robot " << i + 1;
    EXPECT_EQ(entries, s.events[i]) << "robot " << i + 1;
  }
  EXPECT_EQ(t.position_error.back(), s.final_position_error);
  EXPECT_EQ(t.objective.back(), s.final_objective);
  // Coverage completes at the first iteration after which the error stays below epsilon.
  ASSERT_TRUE(s.coverage_complete);
  const int c = s.completion_iteration;
  for (size_t k = static_cast<size_t>(c); k < rows; ++k) ASSERT_LT(t.position_error[k], 0.05);
  if (c > 0) {
    EXPECT_GE(t.position_error[static_cast<size_t>(c) - 1], 0.05);
  }
  // Path length is the sum of the steps.
  for (size_t i = 0; i < 5; ++i) {
    double length = 0;
    for (size_t k = 1; k < rows; ++k) {
      length += std::hypot(t.robot_x[k * 5 + i] - t.robot_x[(k - 1) * 5 + i],
                           t.robot_y[k * 5 + i] - t.robot_y[(k - 1) * 5 + i]);
    }
    EXPECT_NEAR(length, s.path_length[i], 1e-9 * length) << "robot " << i + 1;
  }
}

// Every iteration of both algorithms: robots stay in the bound and never move faster than
// v_max.
TEST(Run, RobotsStayInTheBoundAndUnderTopSpeed) {
  for (Algorithm a : {Algorithm::kExisting, Algorithm::kModified}) {
    const Model m = Compile(Scenario{}, a);
    Trace t;
    engine::Run(m, 1, &t);
    for (size_t e = 0; e < t.robot_x.size(); ++e) {
      ASSERT_TRUE(kernels::Contains(m.bound, t.robot_x[e], t.robot_y[e])) << "entry " << e;
    }
    for (size_t e = 5; e < t.robot_x.size(); ++e) {
      ASSERT_LE(std::hypot(t.robot_x[e] - t.robot_x[e - 5], t.robot_y[e] - t.robot_y[e - 5]),
                1.5 * (1 + 1e-12))
          << AlgorithmName(a) << ", entry " << e;
    }
  }
}

// The existing algorithm is Lloyd's alone: each step is x + clip(gain (C - x)), projected.
TEST(Run, ExistingAlgorithmStepsTowardsTheGoals) {
  const Model m = Compile(Short(30), Algorithm::kExisting);
  Trace t;
  engine::Run(m, 0, &t);
  for (size_t k = 0; k < 30; ++k) {
    for (size_t i = 0; i < 5; ++i) {
      const size_t e = k * 5 + i;
      double ux = 0.4 * (t.goal_x[e] - t.robot_x[e]);
      double uy = 0.4 * (t.goal_y[e] - t.robot_y[e]);
      const double speed = std::hypot(ux, uy);
      if (speed > 1.5) {
        ux *= 1.5 / speed;
        uy *= 1.5 / speed;
      }
      double x = t.robot_x[e] + ux;
      double y = t.robot_y[e] + uy;
      kernels::ProjectInto(m.bound, x, y);
      EXPECT_NEAR(t.robot_x[e + 5], x, 1e-12) << "k " << k << ", robot " << i + 1;
      EXPECT_NEAR(t.robot_y[e + 5], y, 1e-12) << "k " << k << ", robot " << i + 1;
    }
  }
}

TEST(Run, ObstacleFollowsItsNominalPathWithoutNoise) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  s.obstacles[0].velocity = {0.125, 0.0};  // exact in binary: leaves after t = 72
  const Model m = Compile(s, Algorithm::kModified);
  Trace t;
  const RunSummary r = engine::Run(m, 0, &t);
  for (size_t k = 0; k <= 72; ++k) {
    ASSERT_EQ(t.obstacle_x[k], 1.0 + 0.125 * static_cast<double>(k)) << "k " << k;
    ASSERT_EQ(t.obstacle_y[k], 4.0);
    ASSERT_EQ(t.obstacle_active[k], 1);
  }
  EXPECT_EQ(t.obstacle_active[73], 0);
  EXPECT_EQ(t.obstacle_x[500], 10.0);  // stopped where its path left the bound
  EXPECT_EQ(r.obstacle_exit_iteration, 73);
}

// Row k of the trace is iteration k (MODEL.md §4: the state at k holds p(k) and the robots'
// observations of it). Sensing is exact in the reference, so the observed and true positions
// of a row must agree; an observation one iteration old would differ by v_o dt.
TEST(Run, TraceObservationIsOfTheSameIteration) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  Trace t;
  engine::Run(Compile(s, Algorithm::kModified), 0, &t);
  for (size_t k = 0; k < t.iteration.size(); ++k) {
    ASSERT_EQ(t.observed_x[k], t.obstacle_x[k]) << "k " << k;
    ASSERT_EQ(t.observed_y[k], t.obstacle_y[k]) << "k " << k;
  }
}

// The reference obstacle moves at 0.05 from x = 1: its nominal path reaches x = 10 at t = 180
// and leaves the bound at 181 (MODEL.md: "after about iteration 180"), or at 180 if rounding
// puts 1 + 0.05 * 180 just beyond 10.
TEST(Run, ReferenceObstacleLeavesAfterAbout180Iterations) {
  const RunSummary r = engine::Run(Compile(Scenario{}, Algorithm::kModified), 0);
  EXPECT_GE(r.obstacle_exit_iteration, 180);
  EXPECT_LE(r.obstacle_exit_iteration, 181);
}

TEST(Run, ObstacleThatNeverLeavesReportsMinusOne) {
  Scenario s = Short();
  s.obstacles[0].velocity = {0.0, 0.0};
  EXPECT_EQ(engine::Run(Compile(s, Algorithm::kModified), 0).obstacle_exit_iteration, -1);
}

// Too few iterations to settle (MODEL.md §5, K = 50 study): coverage is incomplete.
TEST(Run, FewIterationsLeaveCoverageIncomplete) {
  Scenario s;
  s.iterations = 5;
  const RunSummary r = engine::Run(Compile(s, Algorithm::kExisting), 0);
  EXPECT_FALSE(r.coverage_complete);
  EXPECT_EQ(r.completion_iteration, -1);
  EXPECT_GE(r.final_position_error, 0.05);
}

// With no source of randomness in use (grid samples, no obstacle or sensing noise) the seed
// changes nothing.
TEST(Run, SeedIsIrrelevantWithoutNoise) {
  Scenario s = Short();
  s.obstacles[0].aggressiveness = 0;
  const Model m = Compile(s, Algorithm::kModified);
  Trace a, b;
  engine::Run(m, 0, &a);
  engine::Run(m, 987654321, &b);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_EQ(a.robot_y, b.robot_y);
  EXPECT_EQ(a.obstacle_x, b.obstacle_x);
}

// A coverage task's start noise: each seed its own starts, moved by about the noise, the same
// for one seed, and nothing else random in the run; 0 leaves the starts as written.
TEST(Run, CoverageStartNoiseMovesTheStartsPerSeed) {
  Scenario s = Short();
  s.obstacles[0].aggressiveness = 0;
  s.task.start_noise = 0.05;
  const Model m = Compile(s, Algorithm::kExisting);
  Trace a, b, again;
  engine::Run(m, 0, &a);
  engine::Run(m, 1, &b);
  engine::Run(m, 0, &again);
  EXPECT_EQ(a.robot_x, again.robot_x);
  const auto n = static_cast<size_t>(a.n_robots);
  double largest = 0.0;
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NE(a.robot_x[i], b.robot_x[i]) << i;
    const double moved =
        std::hypot(a.robot_x[i] - s.robots.starts[i][0], a.robot_y[i] - s.robots.starts[i][1]);
    largest = std::max(largest, moved);
    EXPECT_GT(moved, 0.0) << i;
  }
  EXPECT_LT(largest, 0.05 * 6.0);         // six sigma: a wrong scale, not chance, would fail this
  EXPECT_EQ(a.obstacle_x, b.obstacle_x);  // the obstacle's noise is its own, still none
  s.task.start_noise = 0.0;
  Trace plain;
  engine::Run(Compile(s, Algorithm::kExisting), 0, &plain);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(plain.robot_x[i], s.robots.starts[i][0]) << i;
}

TEST(Run, SeedChangesTheNoisyObstacle) {
  Scenario s = Short();
  const Model m = Compile(s, Algorithm::kModified);
  Trace a, b;
  engine::Run(m, 0, &a);
  engine::Run(m, 1, &b);
  EXPECT_NE(a.obstacle_x, b.obstacle_x);
}

// Uniform samples are drawn per run from the seed: equal for one seed, different across seeds,
// and the run still completes coverage on them.
TEST(Run, UniformSamplesFollowTheSeed) {
  Scenario s = Short(200);
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 4000;
  s.obstacles[0].aggressiveness = 0;
  const Model m = Compile(s, Algorithm::kExisting);
  const RunSummary a = engine::Run(m, 5);
  const RunSummary b = engine::Run(m, 5);
  const RunSummary c = engine::Run(m, 6);
  EXPECT_EQ(a.final_objective, b.final_objective);
  EXPECT_NE(a.final_objective, c.final_objective);
  EXPECT_TRUE(a.coverage_complete);
}

// Listing the robots in another order permutes every per-robot result and changes no total:
// each stage treats the robots symmetrically and decides from the previous state. Exact ties
// are the one exception (a sample equidistant from two robots goes to the lower index, so the
// order decides its owner); the reference starts have one at k = 0, between robots 1 and 3, so
// these starts are moved off it.
TEST(Run, RobotOrderOnlyPermutesResults) {
  Scenario s;
  s.robots.starts = {{0.21, 0.43}, {0.42, 0.51}, {0.83, 0.34}, {0.25, 0.66}, {0.77, 0.68}};
  const Model forward = Compile(s, Algorithm::kModified);
  std::reverse(s.robots.starts.begin(), s.robots.starts.end());
  const Model backward = Compile(s, Algorithm::kModified);
  const RunSummary a = engine::Run(forward, 3);
  const RunSummary b = engine::Run(backward, 3);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.collisions[i], b.collisions[4 - i]) << "robot " << i + 1;
    EXPECT_EQ(a.robot_contacts[i], b.robot_contacts[4 - i]) << "robot " << i + 1;
    EXPECT_EQ(a.path_length[i], b.path_length[4 - i]) << "robot " << i + 1;
    EXPECT_EQ(a.min_separation[i], b.min_separation[4 - i]) << "robot " << i + 1;
  }
  EXPECT_EQ(a.total_collisions, b.total_collisions);
}

TEST(Run, DriftingDensityMovesTheGoals) {
  Scenario s = Short(200);
  s.obstacles.clear();
  s.density[0].mean_velocity = {0.01, 0.0};
  const Model m = Compile(s, Algorithm::kExisting);
  Trace t;
  engine::Run(m, 0, &t);
  // The mean of the goals follows the density's mean to the right.
  double first = 0, last = 0;
  for (size_t i = 0; i < 5; ++i) {
    first += t.goal_x[5 * 30 + i] / 5;
    last += t.goal_x[5 * 200 + i] / 5;
  }
  EXPECT_GT(last - first, 0.5);
}

// A state that becomes non-finite ends the run with a RunError rather than a summary: NaN
// positions once counted as "coverage complete from iteration 1". The model's dt is set past
// what Validate allows, as arithmetic that overflows would.
TEST(Run, NonFiniteStateIsAnError) {
  Model model = Compile(Scenario{}, Algorithm::kModified);
  model.dt = 1e-310;
  try {
    engine::Run(model, 1);
    FAIL() << "a run of NaN positions returned a summary";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 1: the run's position error is not finite at "
                                         "iteration 1 (nan)"),
              std::string::npos)
        << e.what();
  }
}

// Uniform samples are drawn per run: a density with no mass on them is refused when drawn.
TEST(Run, UniformSamplesWithoutMassAreAnError) {
  Scenario s;
  s.samples.kind = SampleKind::kUniform;
  s.density[0].mean = {1e4, 1e4};
  const Model model = Compile(s, Algorithm::kModified);
  try {
    engine::Run(model, 1);
    FAIL() << "a run over a density of no mass returned a summary";
  } catch (const RunError& e) {
    EXPECT_EQ(e.field(), "density");
    EXPECT_EQ(std::string(e.what()).rfind("density: expected a density with mass in the bound", 0),
              0u)
        << e.what();
  }
}

// A drifting density is checked at every iteration: once its means have carried it out of the
// bound (about 30 sigma, where exp(-d^2 / 2 sigma^2) falls below 1e-200 of its weight), the run
// ends with an error naming the iteration instead of reporting coverage of nothing as complete.
TEST(Run, DensityDriftingOutOfTheBoundIsAnError) {
  Scenario s = Short(200);
  s.obstacles.clear();
  s.density[0].mean_velocity = {1.0, 0.0};  // sigma 2 from x = 5: mass gone by about t = 66
  const Model m = Compile(s, Algorithm::kExisting);
  try {
    engine::Run(m, 0);
    FAIL() << "a run whose density left the bound returned a summary";
  } catch (const RunError& e) {
    EXPECT_EQ(e.field(), "density");
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("density: expected a density with mass in the bound", 0), 0u) << what;
    EXPECT_NE(what.find("at iteration "), std::string::npos) << what;
    EXPECT_NE(what.find("density[].mean_velocity"), std::string::npos) << what;
  }
  // The same drift for fewer iterations keeps mass in the bound (at t = 40, 1e-67): no error.
  s.iterations = 40;
  EXPECT_NO_THROW(engine::Run(Compile(s, Algorithm::kExisting), 0));
}

// A grid density with no mass is refused when compiled (Validate checks the smaller grids).
TEST(Run, GridSamplesWithoutMassAreRefusedByCompile) {
  Scenario s;
  s.samples.grid_cells = {1100, 1000};  // above the cells Validate sums over
  s.density[0].mean = {1e4, 1e4};
  ASSERT_FALSE(Validate(s).has_value());
  EXPECT_THROW(Compile(s, Algorithm::kExisting), RunError);
}

}  // namespace
}  // namespace mrcov::engine
