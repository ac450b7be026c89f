// Compiling a scenario into the model: derived constants, samples, candidates, algorithms.

#include "engine/model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/run.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

TEST(Compile, ReferenceScenario) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  EXPECT_EQ(m.n_robots, 5);
  EXPECT_EQ(m.n_obstacles, 1);
  EXPECT_EQ(m.iterations, 500);
  EXPECT_EQ(m.dt, 1.0);
  EXPECT_EQ(m.bound_area, 100.0);  // the clockwise square comes out counter-clockwise
  EXPECT_EQ(m.sample_kind, SampleKind::kGrid);
  EXPECT_EQ(m.n_samples, 10000);
  EXPECT_EQ(m.grid_samples->x.size(), 10000);
  EXPECT_EQ(m.start_x[1], 0.4);
  EXPECT_EQ(m.start_y[4], 0.65);
  EXPECT_TRUE((m.robot_radius == 1.0).all());
  EXPECT_EQ(m.speed_max, 1.5);
  EXPECT_EQ(m.gain, 0.4);
  EXPECT_EQ(m.obstacle_radius[0], 0.5);
  EXPECT_EQ(m.obstacle_velocity_x[0], 0.05);
  // a sigma_a, sigma_a being the calibrated default.
  EXPECT_EQ(m.obstacle_noise[0], 1.0 * ObstacleDef{}.noise_per_aggressiveness);
  EXPECT_EQ(m.patrol_until, 450);  // K - K_settle, K_settle = 0.1 K
  EXPECT_EQ(m.epsilon, 0.05);
  EXPECT_FALSE(m.density_varies);
}

// Each grid sample weighs phi(q) A / S, so the weights sum to the density's mass in the square:
// for N((5, 5), 2^2 I) on [0, 10]^2 that is erf(5 / (2 sqrt 2))^2 = 0.97533. The midpoint rule
// with h = 0.1 is off by about h^2 / 24 [phi'] = 1e-5 per axis, hence 1e-4.
TEST(Compile, GridWeightsIntegrateTheDensity) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  const double mass_1d = std::erf(5.0 / (2.0 * std::sqrt(2.0)));
  EXPECT_NEAR(m.grid_samples->weight.sum(), mass_1d * mass_1d, 1e-4);
  EXPECT_TRUE((m.grid_samples->weight > 0).all());
}

TEST(Compile, AlgorithmsSwitchPatrolAndAvoidance) {
  const Model existing = Compile(Scenario{}, Algorithm::kExisting);
  EXPECT_FALSE(existing.patrol_enabled);
  EXPECT_EQ(existing.avoidance, AvoidanceMethod::kNone);
  const Model modified = Compile(Scenario{}, Algorithm::kModified);
  EXPECT_TRUE(modified.patrol_enabled);
  EXPECT_EQ(modified.avoidance, AvoidanceMethod::kVelocityObstacle);
  EXPECT_EQ(existing.algorithm, Algorithm::kExisting);
  EXPECT_EQ(modified.algorithm, Algorithm::kModified);
}

// `modified` runs the scenario as written: its method and patrol flag; `existing` overrides both.
TEST(Compile, ModifiedRunsTheScenariosMethodAndPatrol) {
  Scenario s;
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.patrol.enabled = false;
  const Model modified = Compile(s, Algorithm::kModified);
  EXPECT_EQ(modified.avoidance, AvoidanceMethod::kOptimalReciprocal);
  EXPECT_FALSE(modified.patrol_enabled);
  const Model existing = Compile(s, Algorithm::kExisting);
  EXPECT_EQ(existing.avoidance, AvoidanceMethod::kNone);
  EXPECT_FALSE(existing.patrol_enabled);
}

// Candidates: [u* (filled per decision), 0, 8 speeds x 32 headings] inside the v_max disc.
TEST(Compile, CandidateSet) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  ASSERT_EQ(m.candidate_x.size(), 2 + 8 * 32);
  EXPECT_EQ(m.candidate_x[1], 0.0);
  EXPECT_EQ(m.candidate_y[1], 0.0);
  const Eigen::ArrayXd speed = (m.candidate_x.square() + m.candidate_y.square()).sqrt();
  EXPECT_LE(speed.maxCoeff(), 1.5 * (1 + 1e-15));
  EXPECT_NEAR(speed.maxCoeff(), 1.5, 1e-15);
  // The slowest ring moves at v_max / 8; the polar set never repeats a velocity.
  EXPECT_NEAR(speed.tail(8 * 32).minCoeff(), 1.5 / 8, 1e-15);
  for (Eigen::Index a = 2; a < m.candidate_x.size(); ++a) {
    for (Eigen::Index b = a + 1; b < m.candidate_x.size(); ++b) {
      ASSERT_GT(
          std::hypot(m.candidate_x[a] - m.candidate_x[b], m.candidate_y[a] - m.candidate_y[b]),
          1e-6);
    }
  }
}

TEST(Compile, CandidateSetFollowsTheScenario) {
  Scenario s;
  s.avoidance.speeds = 3;
  s.avoidance.headings = 5;
  s.robots.speed_max = 2.0;
  const Model m = Compile(s, Algorithm::kModified);
  ASSERT_EQ(m.candidate_x.size(), 2 + 3 * 5);
  EXPECT_NEAR(std::hypot(m.candidate_x.tail(1)[0], m.candidate_y.tail(1)[0]), 2.0, 1e-15);
}

TEST(Compile, UniformSamplesAreLeftToTheRun) {
  Scenario s;
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 1234;
  const Model m = Compile(s, Algorithm::kModified);
  EXPECT_EQ(m.n_samples, 1234);
  EXPECT_EQ(m.grid_samples, nullptr);
}

TEST(Compile, DriftingDensityIsFlagged) {
  Scenario s;
  s.density[0].mean_velocity = {0.01, 0.0};
  EXPECT_TRUE(Compile(s, Algorithm::kModified).density_varies);
}

TEST(Compile, LeastSquaresKeepsItsWindow) {
  Scenario s;
  EXPECT_EQ(Compile(s, Algorithm::kModified).history_length, 2);
  s.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  s.sensing.window = 7;
  EXPECT_EQ(Compile(s, Algorithm::kModified).history_length, 7);
}

TEST(Compile, ObstacleNoiseIsAggressivenessTimesSigma) {
  Scenario s;
  s.obstacles[0].aggressiveness = 9;
  s.obstacles[0].noise_per_aggressiveness = 0.05;
  EXPECT_DOUBLE_EQ(Compile(s, Algorithm::kModified).obstacle_noise[0], 0.45);
}

TEST(Compile, CounterClockwiseBoundIsKept) {
  Scenario s;
  s.bound = {{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}};
  const Model m = Compile(s, Algorithm::kModified);
  EXPECT_EQ(m.bound_area, 100.0);
  EXPECT_TRUE(kernels::Contains(m.bound, 5, 5));
}

// A model compiled like another of the same samples holds the other's samples, rows and tiles,
// not copies, and runs to the same results as one compiled alone.
TEST(Compile, LikeSharesTheSamplesOfTheSameSampleFields) {
  Scenario s;
  s.iterations = 30;
  for (PartitionRoute route : {PartitionRoute::kGridRows, PartitionRoute::kRobotIndex}) {
    s.samples.partition = route;
    const Model first = Compile(s, Algorithm::kExisting);
    Scenario other = s;
    other.avoidance.safety_margin = 2.0;  // not a sample field
    other.robots.starts.pop_back();       // nor is the robot count (the tile size stays 1024)
    ASSERT_TRUE(SameSamples(s, other));
    const Model alone = Compile(other, Algorithm::kModified);
    const Model shared = Compile(other, Algorithm::kModified, &first);
    EXPECT_EQ(shared.grid_samples, first.grid_samples);
    EXPECT_NE(alone.grid_samples, first.grid_samples);
    EXPECT_EQ(shared.grid_rows, first.grid_rows);
    EXPECT_EQ(shared.sample_tiles, first.sample_tiles);
    EXPECT_NE(shared.grid_rows != nullptr, shared.sample_tiles != nullptr);  // one of them
    EXPECT_EQ(shared.partition_route, alone.partition_route);
    EXPECT_EQ(shared.grid_samples->weight.matrix(), alone.grid_samples->weight.matrix());
    const RunSummary a = engine::Run(alone, 11);
    const RunSummary b = engine::Run(shared, 11);
    EXPECT_EQ(a.path_length, b.path_length);
    EXPECT_EQ(a.final_objective, b.final_objective);
    EXPECT_EQ(a.final_position_error, b.final_position_error);
  }
}

TEST(Compile, LikeOfOtherSamplesOrTilesIsNotShared) {
  Scenario s;
  s.samples.partition = PartitionRoute::kRobotIndex;
  const Model first = Compile(s, Algorithm::kModified);
  Scenario denser = s;
  denser.density[0].sigma = {1.0, 1.0};
  EXPECT_FALSE(SameSamples(s, denser));
  const Model other = Compile(denser, Algorithm::kModified, &first);
  EXPECT_NE(other.grid_samples, first.grid_samples);
  EXPECT_NE(other.grid_samples->weight.matrix(), first.grid_samples->weight.matrix());
  // 40 robots: 250 samples per tile instead of 1024; the samples are still the same.
  Scenario crowded = s;
  crowded.robots.radius = 0.1;
  crowded.robots.starts.clear();
  for (int i = 0; i < 40; ++i) crowded.robots.starts.push_back({0.5 + i % 8, 1.0 + i / 8});
  const Model many = Compile(crowded, Algorithm::kModified, &first);
  EXPECT_EQ(many.grid_samples, first.grid_samples);
  EXPECT_NE(many.tile_size, first.tile_size);
  EXPECT_NE(many.sample_tiles, first.sample_tiles);
  EXPECT_EQ(many.sample_tiles->n_samples, first.n_samples);
}

TEST(Compile, RefusesAnInvalidScenario) {
  Scenario s;
  s.robots.radius = -1;
  try {
    Compile(s, Algorithm::kModified);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "robots.radius: expected a number > 0, found -1");
  }
}

TEST(Algorithm, NamesRoundTrip) {
  for (Algorithm a : {Algorithm::kExisting, Algorithm::kModified}) {
    Algorithm parsed = a == Algorithm::kExisting ? Algorithm::kModified : Algorithm::kExisting;
    ASSERT_TRUE(ParseAlgorithm(AlgorithmName(a), parsed));
    EXPECT_EQ(parsed, a);
  }
  EXPECT_STREQ(AlgorithmName(Algorithm::kExisting), "existing");
  EXPECT_STREQ(AlgorithmName(Algorithm::kModified), "modified");
  Algorithm untouched = Algorithm::kExisting;
  EXPECT_FALSE(ParseAlgorithm("Modified", untouched));
  EXPECT_FALSE(ParseAlgorithm("", untouched));
  EXPECT_EQ(untouched, Algorithm::kExisting);
}

}  // namespace
}  // namespace mrcov::engine
