// The Kalman velocity estimator against the finite difference under observation noise.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/step.h"

namespace mrcov::engine {
namespace {

// The mean squared velocity error of one run's estimates over iterations 20..150 of an
// obstacle at constant velocity observed with noise 0.1 (the obstacle moves alone).
double VelocityError(VelocityEstimator estimator, uint64_t seed) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  s.sensing.position_noise = 0.1;
  s.sensing.velocity_estimator = estimator;
  const Model model = Compile(s, Algorithm::kModified);
  State state = MakeState(model, seed);
  Scratch scratch = MakeScratch(model);
  Sense(model, state);
  double sum2 = 0.0;
  int count = 0;
  for (int k = 1; k <= 150; ++k) {
    DecideObstacles(model, state, scratch);
    MoveObstacles(model, state);
    ++state.k;
    Sense(model, state);
    if (k < 20) continue;
    sum2 += std::pow(state.estimated_velocity_x[0] - 0.05, 2) +
            std::pow(state.estimated_velocity_y[0], 2);
    ++count;
  }
  return sum2 / count;
}

// Test: one-sided sign test over 20 seeds of H0 "the Kalman filter's mean squared error is
// below the finite difference's with probability at most 1/2" at level 1e-6. The observations
// are the same for both (the sensing stream does not depend on the estimator), so each seed
// is a paired comparison; all 20 in favour of the filter has probability 2^-20 (9.5e-7) under
// H0, so the test requires all 20.
TEST(KalmanEstimator, BeatsTheFiniteDifferenceUnderNoise) {
  int wins = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const double kalman = VelocityError(VelocityEstimator::kKalman, seed);
    const double difference = VelocityError(VelocityEstimator::kFiniteDifference, seed);
    wins += kalman < difference ? 1 : 0;
  }
  EXPECT_EQ(wins, 20);
}

}  // namespace
}  // namespace mrcov::engine
