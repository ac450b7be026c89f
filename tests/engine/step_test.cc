// The stages of one iteration (MODEL.md §4), each on a state set up by hand.

#include "engine/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kernels/partition.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

// A model, its state at k = 0 (partitioned) and scratch.
struct Rig : test::EngineRig {
  explicit Rig(const Scenario& s, Algorithm a = Algorithm::kModified, uint64_t seed = 0)
      : EngineRig(s, a, seed) {
    PartitionAndGoals(model, state, scratch);
  }
};

Scenario Quiet() {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;  // the obstacle follows its nominal path exactly
  return s;
}

// Finite differences of exact positions recover the nominal velocity from the second
// observation on; the first has nothing to difference and gives 0. dt = 0.5 checks the
// division by dt.
TEST(Sense, FiniteDifferenceRecoversNominalVelocity) {
  Scenario s = Quiet();
  s.dt = 0.5;
  s.obstacles[0].velocity = {0.05, -0.02};
  Rig t(s);
  Step(t.model, t.state, t.scratch);
  EXPECT_EQ(t.state.estimated_velocity_x[0], 0.0);
  EXPECT_EQ(t.state.estimated_velocity_y[0], 0.0);
  for (int k = 1; k < 20; ++k) {
    Step(t.model, t.state, t.scratch);
    EXPECT_NEAR(t.state.estimated_velocity_x[0], 0.05, 1e-12) << "k = " << k;
    EXPECT_NEAR(t.state.estimated_velocity_y[0], -0.02, 1e-12) << "k = " << k;
  }
}

TEST(Sense, ExactObservationIsTheTruePosition) {
  Rig t(Scenario{});
  t.state.obstacle_x[0] = 3.25;
  t.state.obstacle_y[0] = -1.5;
  Sense(t.model, t.state);
  EXPECT_EQ(t.state.observed_x[0], 3.25);
  EXPECT_EQ(t.state.observed_y[0], -1.5);
}

TEST(Sense, NoisyObservationScattersAroundTheTruth) {
  Scenario s;
  s.sensing.position_noise = 0.1;
  Rig t(s);
  double sum = 0, sum2 = 0;
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) {
    t.state.obstacle_x[0] = 3.0;
    Sense(t.model, t.state);
    sum += t.state.observed_x[0] - 3.0;
    sum2 += std::pow(t.state.observed_x[0] - 3.0, 2);
  }
  // Mean within 4 SE (0.1 / sqrt(n)) of 0; standard deviation within 10% of 0.1 (its SE is
  // 0.1 / sqrt(2 n) = 1.6%).
  EXPECT_NEAR(sum / kN, 0.0, 4 * 0.1 / std::sqrt(kN));
  EXPECT_NEAR(std::sqrt(sum2 / kN), 0.1, 0.01);
}

// Least squares over the last `window` observations: positions 0, 1, 4 at t = 0, 1, 2 fit a
// slope of 2 (finite differences would say 3); then the window slides.
TEST(Sense, LeastSquaresFitsTheWindow) {
  Scenario s;
  s.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  s.sensing.window = 3;
  Rig t(s);
  const double xs[] = {0, 1, 4, 9};
  const double expected[] = {0, 1, 2, 4};  // slopes of {0}, {0,1}, {0,1,4}, {1,4,9}
  for (int k = 0; k < 4; ++k) {
    t.state.obstacle_x[0] = xs[k];
    t.state.obstacle_y[0] = 4.0;
    Sense(t.model, t.state);
    EXPECT_NEAR(t.state.estimated_velocity_x[0], expected[k], 1e-12) << "observation " << k;
    EXPECT_NEAR(t.state.estimated_velocity_y[0], 0.0, 1e-12);
  }
}

TEST(PreferredVelocity, GainTimesOffsetClippedToTopSpeed) {
  Rig t(Scenario{});
  t.state.x.setZero();
  t.state.y.setZero();
  t.state.goal_x << 1, 10, 0, 3, 0;
  t.state.goal_y << 0, 0, -2, 4, 0;
  PreferredVelocity(t.model, t.state, t.scratch);
  EXPECT_DOUBLE_EQ(t.scratch.preferred_x[0], 0.4);  // 0.4 * 1
  EXPECT_DOUBLE_EQ(t.scratch.preferred_y[0], 0.0);
  EXPECT_DOUBLE_EQ(t.scratch.preferred_x[1], 1.5);  // 0.4 * 10 = 4, clipped to v_max
  EXPECT_DOUBLE_EQ(t.scratch.preferred_y[2], -0.8);
  // 0.4 * (3, 4) = (1.2, 1.6), length 2, clipped to 1.5 along (0.6, 0.8).
  EXPECT_DOUBLE_EQ(t.scratch.preferred_x[3], 0.9);
  EXPECT_DOUBLE_EQ(t.scratch.preferred_y[3], 1.2);
  EXPECT_EQ(t.scratch.preferred_x[4], 0.0);
}

// Robots 0 and 1 are within r_patrol = 0.5 of their goals, robot 2 is not.
void PlaceForPatrol(Rig& t) {
  t.state.goal_x << 5, 2, 8, 1, 1;
  t.state.goal_y << 5, 2, 8, 1, 1;
  t.state.x = t.state.goal_x;
  t.state.y = t.state.goal_y;
  t.state.x[0] += 0.5;   // on the circle
  t.state.y[1] += 0.25;  // inside it
  t.state.x[2] += 0.6;   // outside it
  t.state.x[3] += 5.0;
  t.state.x[4] += 5.0;
  t.scratch.preferred_x.setConstant(7.0);  // sentinels: untouched unless patrolling
  t.scratch.preferred_y.setConstant(7.0);
}

TEST(Patrol, CirclesTheGoalWhileAnObstacleIsActive) {
  Rig t(Scenario{});
  PlaceForPatrol(t);
  Patrol(t.model, t.state, t.scratch);
  // On the circle: pure counter-clockwise tangent at v_patrol.
  EXPECT_NEAR(t.scratch.preferred_x[0], 0.0, 1e-15);
  EXPECT_NEAR(t.scratch.preferred_y[0], 0.5, 1e-15);
  // Inside at radius 0.25 above the goal: tangent (-0.5, 0) plus the outward correction
  // gain (r_patrol - 0.25) / dt = 0.1.
  EXPECT_NEAR(t.scratch.preferred_x[1], -0.5, 1e-15);
  EXPECT_NEAR(t.scratch.preferred_y[1], 0.1, 1e-15);
  EXPECT_EQ(t.scratch.preferred_x[2], 7.0);
  EXPECT_EQ(t.scratch.preferred_y[2], 7.0);
}

TEST(Patrol, NotInTheExistingAlgorithm) {
  Rig t(Scenario{}, Algorithm::kExisting);
  PlaceForPatrol(t);
  Patrol(t.model, t.state, t.scratch);
  EXPECT_TRUE((t.scratch.preferred_x == 7.0).all());
}

TEST(Patrol, NotOnceTheObstacleHasLeft) {
  Rig t(Scenario{});
  PlaceForPatrol(t);
  t.state.obstacle_active[0] = false;
  Patrol(t.model, t.state, t.scratch);
  EXPECT_TRUE((t.scratch.preferred_x == 7.0).all());
}

TEST(Patrol, NotInTheLastSettlingIterations) {
  Rig t(Scenario{});
  PlaceForPatrol(t);
  t.state.k = 449;  // K - K_settle = 450: the last patrolling iteration
  Patrol(t.model, t.state, t.scratch);
  EXPECT_NEAR(t.scratch.preferred_y[0], 0.5, 1e-15);
  PlaceForPatrol(t);
  t.state.k = 450;
  Patrol(t.model, t.state, t.scratch);
  EXPECT_TRUE((t.scratch.preferred_x == 7.0).all());
}

TEST(Move, StepsAndProjectsIntoTheBound) {
  Rig t(Scenario{});
  t.state.x << 9.5, 5, 5, 0.2, 1;
  t.state.y << 5, 5, 0.5, 0.2, 1;
  t.scratch.next_velocity_x << 1.5, 0.3, 0, -1, 0;
  t.scratch.next_velocity_y << 0, 0.4, -1.5, -1, 0;
  Move(t.model, t.state, t.scratch);
  EXPECT_EQ(t.state.x[0], 10.0);  // stopped by the wall after 0.5
  EXPECT_DOUBLE_EQ(t.state.path_length[0], 0.5);
  EXPECT_DOUBLE_EQ(t.state.velocity_x[0], 0.5);  // the velocity actually applied
  EXPECT_DOUBLE_EQ(t.state.x[1], 5.3);
  EXPECT_DOUBLE_EQ(t.state.y[1], 5.4);
  EXPECT_NEAR(t.state.path_length[1], 0.5, 1e-12);
  EXPECT_EQ(t.state.y[2], 0.0);
  EXPECT_EQ(t.state.x[3], 0.0);  // into the corner
  EXPECT_EQ(t.state.y[3], 0.0);
  EXPECT_EQ(t.state.previous_x[0], 9.5);
  EXPECT_EQ(t.state.path_length[4], 0.0);
}

// Without noise the obstacle is exactly on p0 + v_o t; with v_o = 0.125 from x = 1 the nominal
// path is at x = 10 (on the boundary, still inside) at t = 72 and leaves at t = 73, where the
// obstacle stops and stops being active.
TEST(MoveObstacles, NominalPathUntilItLeavesTheBound) {
  Scenario s = Quiet();
  s.obstacles[0].velocity = {0.125, 0.0};
  Rig t(s);
  for (int k = 0; k < 80; ++k) {
    t.state.k = k;
    DecideObstacles(t.model, t.state, t.scratch);
    MoveObstacles(t.model, t.state);
    if (k + 1 <= 72) {
      ASSERT_TRUE(t.state.obstacle_active[0]) << "k + 1 = " << k + 1;
      ASSERT_EQ(t.state.obstacle_x[0], 1.0 + 0.125 * (k + 1));
      ASSERT_EQ(t.state.obstacle_y[0], 4.0);
    } else {
      ASSERT_FALSE(t.state.obstacle_active[0]) << "k + 1 = " << k + 1;
      ASSERT_EQ(t.state.obstacle_x[0], 10.0);
    }
  }
  EXPECT_EQ(t.state.obstacle_exit_iteration[0], 73);
}

// The noise n(k) ~ N(0, (a sigma_a)^2 I) is fresh each iteration, not a random walk: the
// deviations from the nominal path have standard deviation a sigma_a, within 10% (6 standard
// errors of the estimate from 2 x 800 draws, 1.8%).
TEST(MoveObstacles, NoiseIsFreshEachIteration) {
  Scenario s;
  s.obstacles[0].aggressiveness = 5;
  s.obstacles[0].velocity = {0.01, 0.0};  // slow, so that it stays in the bound
  Rig t(s, Algorithm::kModified, 3);
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 800; ++k) {
    t.state.k = k;
    DecideObstacles(t.model, t.state, t.scratch);
    MoveObstacles(t.model, t.state);
    ASSERT_TRUE(t.state.obstacle_active[0]);
    sum2 += std::pow(t.state.obstacle_x[0] - (1.0 + 0.01 * (k + 1)), 2);
    sum2 += std::pow(t.state.obstacle_y[0] - 4.0, 2);
    n += 2;
  }
  const double sigma = 5 * s.obstacles[0].noise_per_aggressiveness;
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.1 * sigma);
}

TEST(Measure, CollisionIsStrictOverlapWithAnActiveObstacle) {
  Scenario s;
  s.robots.starts = {{5.0, 5.0}};
  Rig t(s);
  t.state.obstacle_x[0] = 5.0;
  const double ys[] = {6.49, 6.5, 6.0, 3.6, 8.0};  // touching at distance 1.5 is not contact
  const bool in[] = {true, false, true, true, false};
  for (int k = 0; k < 5; ++k) {
    t.state.obstacle_y[0] = ys[k];
    Measure(t.model, t.state, t.scratch);
    EXPECT_EQ(t.state.in_collision[0], in[k]) << "obstacle at y = " << ys[k];
  }
  EXPECT_EQ(t.state.collisions[0], 3);
  EXPECT_EQ(t.state.events[0], 2);  // entered at 6.49, left, entered again at 6.0
  EXPECT_NEAR(t.state.min_separation[0], 1.0 - 1.5, 1e-12);  // at y = 6.0
  // An obstacle that has left no longer counts (collides_after_exit is false by default).
  t.state.obstacle_active[0] = false;
  t.state.obstacle_y[0] = 5.0;
  Measure(t.model, t.state, t.scratch);
  EXPECT_FALSE(t.state.in_collision[0]);
  EXPECT_EQ(t.state.collisions[0], 3);
}

TEST(Measure, ObstacleThatCollidesAfterExitStillCounts) {
  Scenario s;
  s.robots.starts = {{5.0, 5.0}};
  s.obstacles[0].collides_after_exit = true;
  Rig t(s);
  t.state.obstacle_active[0] = false;
  t.state.obstacle_x[0] = 5.0;
  t.state.obstacle_y[0] = 5.5;
  Measure(t.model, t.state, t.scratch);
  EXPECT_TRUE(t.state.in_collision[0]);
  EXPECT_EQ(t.state.collisions[0], 1);
}

TEST(Measure, RobotContactsAreStrictOverlaps) {
  Scenario s;
  s.robots.starts = {{2.0, 2.0}, {3.99, 2.0}, {6.0, 2.0}, {8.0, 8.0}};
  Rig t(s);
  t.state.obstacle_x[0] = 0.0;  // out of the way
  t.state.obstacle_y[0] = 10.0;
  Measure(t.model, t.state, t.scratch);
  // 0 and 1 overlap (1.99 < 2); 1 and 2 are exactly 2.01 apart; 3 is alone.
  EXPECT_EQ(t.state.robot_contacts[0], 1);
  EXPECT_EQ(t.state.robot_contacts[1], 1);
  EXPECT_EQ(t.state.robot_contacts[2], 0);
  EXPECT_EQ(t.state.robot_contacts[3], 0);
}

TEST(PartitionAndGoals, GoalsErrorAndObjectiveOfThePartition) {
  Rig t(Scenario{});
  // Four robots mirror-symmetric about the centre, one at it. The offset 2.97 keeps every
  // Voronoi bisector off the grid's points, so no tie (broken towards the lower index) spoils
  // the symmetry of the centre robot's cell; on the symmetric reference density its goal is
  // then the centre.
  const double d = 2.97;
  t.state.x << 5 - d, 5 + d, 5, 5 - d, 5 + d;
  t.state.y << 5 - d, 5 - d, 5, 5 + d, 5 + d;
  t.state.k = 17;
  PartitionAndGoals(t.model, t.state, t.scratch);
  EXPECT_NEAR(t.state.goal_x[2], 5.0, 1e-12);
  EXPECT_NEAR(t.state.goal_y[2], 5.0, 1e-12);
  const double error = kernels::PositionError(t.state.x, t.state.y, t.state.goal_x, t.state.goal_y);
  EXPECT_EQ(t.state.position_error, error);
  // The fused objective against the separate kernel (a different summation order).
  const WeightedSamples& samples = *t.model.grid_samples;
  const double objective =
      kernels::Objective(samples.x, samples.y, samples.weight, t.state.x, t.state.y);
  EXPECT_NEAR(t.state.objective, objective, 1e-12 * objective);
  ASSERT_GE(error, t.model.epsilon);
  EXPECT_EQ(t.state.last_iteration_above_epsilon, 17);
}

}  // namespace
}  // namespace mrcov::engine
