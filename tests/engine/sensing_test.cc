// Sensing beyond the shared observation (docs/model.md, section 10): range and field of view,
// per-robot observation, the velocity noise and the Kalman filter.

#include "engine/sensing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/avoidance.h"
#include "engine/run.h"
#include "engine/step.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

// A short run of the report's scenario with a noisy obstacle, with its trace.
struct Traced {
  RunSummary summary;
  Trace trace;
};
Traced RunTraced(const Scenario& s, uint64_t seed = 3) {
  Traced t;
  t.summary = Run(Compile(s, Algorithm::kModified), seed, &t.trace);
  return t;
}

Scenario Short(AvoidanceMethod method) {
  Scenario s;
  s.iterations = 120;
  s.avoidance.method = method;
  s.obstacles[0].aggressiveness = 5;
  return s;
}

void ExpectSameRun(const Traced& a, const Traced& b, const char* what) {
  EXPECT_EQ(a.trace.robot_x, b.trace.robot_x) << what;
  EXPECT_EQ(a.trace.robot_y, b.trace.robot_y) << what;
  EXPECT_EQ(a.trace.observed_x, b.trace.observed_x) << what;
  EXPECT_EQ(a.summary.collisions, b.summary.collisions) << what;
  EXPECT_EQ(a.summary.min_separation, b.summary.min_separation) << what;
}

// A range nobody reaches and a full field of view take the limited-sight path (its tests are
// made) and change nothing; neither does observing per robot without noise. For every method.
TEST(Sensing, UnreachableRangeAndExactPerRobotObservationChangeNothing) {
  for (AvoidanceMethod method : kEveryAvoidanceMethod) {
    for (VelocityEstimator estimator :
         {VelocityEstimator::kFiniteDifference, VelocityEstimator::kLeastSquares,
          VelocityEstimator::kKalman}) {
      Scenario s = Short(method);
      s.sensing.velocity_estimator = estimator;
      const Traced reference = RunTraced(s);
      Scenario far = s;
      far.sensing.range = 1e300;
      ExpectSameRun(reference, RunTraced(far), "range 1e300");
      Scenario own = s;
      own.sensing.obstacle_observation = ObstacleObservation::kPerRobot;
      ExpectSameRun(reference, RunTraced(own), "per_robot");
    }
  }
}

// An obstacle always farther than the range is never reacted to: with the robots not threats,
// every method's run is the `none` run, bit for bit.
TEST(Sensing, ObstacleBeyondRangeIsIgnoredByEveryMethod) {
  Scenario none = Short(AvoidanceMethod::kNone);
  none.avoidance.robots_are_threats = false;
  // One robot, which covers the whole density from about its centre (5, 5); the obstacle
  // passes along the top, within the safety margin of it but never within its range.
  none.robots.starts = {{5, 5}};
  none.obstacles[0].start = {1, 9};
  none.sensing.range = 2.5;
  const Traced reference = RunTraced(none);
  // The premise: the obstacle stays beyond the range the whole run.
  double nearest = std::numeric_limits<double>::infinity();
  const size_t n = none.robots.starts.size();
  for (size_t row = 0; row < reference.trace.iteration.size(); ++row) {
    for (size_t i = 0; i < n; ++i) {
      nearest = std::min(
          nearest,
          std::hypot(reference.trace.robot_x[row * n + i] - reference.trace.obstacle_x[row],
                     reference.trace.robot_y[row * n + i] - reference.trace.obstacle_y[row]));
    }
  }
  ASSERT_GT(nearest, none.sensing.range);
  for (AvoidanceMethod method : kEveryAvoidanceMethod) {
    Scenario s = none;
    s.avoidance.method = method;
    ExpectSameRun(reference, RunTraced(s), "method");
    // Without the range the methods do react (the obstacle crosses the robots' area).
    s.sensing.range = std::numeric_limits<double>::infinity();
    if (method != AvoidanceMethod::kNone) {
      EXPECT_NE(RunTraced(s).trace.robot_x, reference.trace.robot_x);
    }
  }
}

// One robot and its threats at k = 0, set by hand.
using Rig = test::EngineRig;

Scenario TwoRobotsAndAnObstacle(double field_of_view) {
  Scenario s;
  s.robots.starts = {{5, 5}, {3, 5}};  // robot 2 is 2 behind robot 1 along -x
  s.obstacles[0].start = {3.5, 6};     // behind robot 1 too, up to the left
  s.sensing.field_of_view = field_of_view;
  return s;
}

// Robot 1 heads along +x (heading 0): with a field of view of 180 degrees the obstacle and the
// robot behind it are no threats; turned around, or with 360 degrees, both are.
TEST(Sensing, ThreatsBehindTheRobotAreOutsideItsFieldOfView) {
  Rig narrow(TwoRobotsAndAnObstacle(180));
  ThreatCounts ahead = GatherThreats(narrow.model, narrow.state, narrow.scratch, 0, 10.0);
  EXPECT_EQ(ahead.obstacles, 0);
  EXPECT_EQ(ahead.robots, 0);
  narrow.state.heading[0] = std::numbers::pi;
  ThreatCounts behind = GatherThreats(narrow.model, narrow.state, narrow.scratch, 0, 10.0);
  EXPECT_EQ(behind.obstacles, 1);
  EXPECT_EQ(behind.robots, 1);
  // Robot 2 faces +x too, and sees robot 1 ahead of it, the obstacle 63 degrees off.
  ThreatCounts second = GatherThreats(narrow.model, narrow.state, narrow.scratch, 1, 10.0);
  EXPECT_EQ(second.obstacles, 1);
  EXPECT_EQ(second.robots, 1);
  Rig full(TwoRobotsAndAnObstacle(360));
  ThreatCounts all = GatherThreats(full.model, full.state, full.scratch, 0, 10.0);
  EXPECT_EQ(all.obstacles, 1);
  EXPECT_EQ(all.robots, 1);
}

// 90.5 degrees in all (45.25 each side) sees the obstacle 45 degrees off the heading; 80
// degrees does not, until the heading turns towards it.
TEST(Sensing, FieldOfViewIsCentredOnTheHeading) {
  Scenario s = TwoRobotsAndAnObstacle(90.5);
  s.robots.starts = {{5, 5}};
  s.obstacles[0].start = {7, 7};
  Rig wide(s);
  EXPECT_EQ(GatherThreats(wide.model, wide.state, wide.scratch, 0, 10.0).obstacles, 1);
  s.sensing.field_of_view = 80;
  Rig narrow(s);
  EXPECT_EQ(GatherThreats(narrow.model, narrow.state, narrow.scratch, 0, 10.0).obstacles, 0);
  narrow.state.heading[0] = std::numbers::pi / 4;
  EXPECT_EQ(GatherThreats(narrow.model, narrow.state, narrow.scratch, 0, 10.0).obstacles, 1);
}

// The heading follows the applied velocity, and stays when the robot (nearly) stops.
TEST(Sensing, HeadingIsTheLastVelocitysDirection) {
  Scenario s;
  s.robots.starts = {{5, 5}};
  Rig t(s);
  EXPECT_EQ(t.state.heading[0], 0.0);
  t.scratch.next_velocity_x[0] = 0.0;
  t.scratch.next_velocity_y[0] = 0.5;
  Move(t.model, t.state, t.scratch);
  EXPECT_DOUBLE_EQ(t.state.heading[0], std::numbers::pi / 2);
  t.scratch.next_velocity_x[0] = -1e-10;
  t.scratch.next_velocity_y[0] = 0.0;
  Move(t.model, t.state, t.scratch);
  EXPECT_DOUBLE_EQ(t.state.heading[0], std::numbers::pi / 2);
  t.scratch.next_velocity_x[0] = -0.3;
  Move(t.model, t.state, t.scratch);
  EXPECT_DOUBLE_EQ(t.state.heading[0], std::numbers::pi);
}

// Patrol with requires_sight: a robot on its goal patrols only while it senses the obstacle.
TEST(Sensing, PatrolCanRequireSight) {
  Scenario s;
  s.robots.starts = {{5, 5}};
  s.obstacles[0].start = {1, 1};
  s.sensing.range = 3;
  s.patrol.requires_sight = true;
  Rig t(s);
  t.state.goal_x[0] = 5;
  t.state.goal_y[0] = 5;
  PreferredVelocity(t.model, t.state, t.scratch);
  Patrol(t.model, t.state, t.scratch);
  EXPECT_EQ(t.scratch.preferred_x[0], 0.0);  // on its goal, the obstacle out of range
  EXPECT_EQ(t.scratch.preferred_y[0], 0.0);
  t.state.obstacle_x[0] = 6;
  t.state.obstacle_y[0] = 6;
  Patrol(t.model, t.state, t.scratch);
  EXPECT_GT(std::hypot(t.scratch.preferred_x[0], t.scratch.preferred_y[0]), 0.1);
}

Scenario NoisyPerRobot() {
  Scenario s;
  s.iterations = 150;
  s.obstacles[0].aggressiveness = 3;
  s.sensing.position_noise = 0.2;
  s.sensing.velocity_noise = 0.05;
  s.sensing.obstacle_observation = ObstacleObservation::kPerRobot;
  s.avoidance.robots_are_threats = false;  // each robot's decision is its own alone
  s.samples.partition = PartitionRoute::kBruteForce;
  return s;
}

// Listing the robots in another order lists the same runs in that order: each robot meets the
// same noise wherever it is listed.
TEST(Sensing, PerRobotNoiseDoesNotDependOnTheRobotsOrder) {
  for (VelocityEstimator estimator :
       {VelocityEstimator::kFiniteDifference, VelocityEstimator::kKalman}) {
    Scenario s = NoisyPerRobot();
    s.sensing.velocity_estimator = estimator;
    const std::vector<size_t> order = {3, 0, 4, 2, 1};
    Scenario permuted = s;
    for (size_t p = 0; p < order.size(); ++p) permuted.robots.starts[p] = s.robots.starts[order[p]];
    const Traced a = RunTraced(s);
    const Traced b = RunTraced(permuted);
    const size_t n = order.size();
    ASSERT_EQ(a.trace.robot_x.size(), b.trace.robot_x.size());
    for (size_t row = 0; row < a.trace.iteration.size(); ++row) {
      for (size_t p = 0; p < n; ++p) {
        ASSERT_EQ(b.trace.robot_x[row * n + p], a.trace.robot_x[row * n + order[p]])
            << "row " << row << " robot " << p;
        ASSERT_EQ(b.trace.robot_y[row * n + p], a.trace.robot_y[row * n + order[p]]);
      }
    }
    for (size_t p = 0; p < n; ++p) {
      EXPECT_EQ(b.summary.min_separation[p], a.summary.min_separation[order[p]]);
    }
  }
}

// The run with per-robot noise is not the run with exact observations (the noise is there).
TEST(Sensing, PerRobotNoiseChangesTheRun) {
  Scenario exact = NoisyPerRobot();
  exact.sensing.position_noise = 0;
  exact.sensing.velocity_noise = 0;
  EXPECT_NE(RunTraced(NoisyPerRobot()).trace.robot_x, RunTraced(exact).trace.robot_x);
}

// Two robots' observations of one obstacle have independent noise: their errors' sample
// correlation over N = 4000 iterations is within 5 / sqrt(N) of 0 (a 5-sigma bound under
// independence, where it is about N(0, 1/N)), while each error has the variance sigma^2
// (within 10%).
TEST(Sensing, PerRobotNoiseIsIndependentPerObserver) {
  Scenario s = NoisyPerRobot();
  s.robots.starts = {{2, 2}, {8, 8}};
  s.obstacles[0].aggressiveness = 0;
  Rig t(s);
  const int count = 4000;
  std::vector<double> e0, e1;
  for (int k = 0; k < count; ++k) {
    ++t.state.k;
    Sense(t.model, t.state);
    e0.push_back(t.state.observed_x[0] - t.state.obstacle_x[0]);
    e1.push_back(t.state.observed_x[1] - t.state.obstacle_x[0]);
  }
  const double m0 = std::accumulate(e0.begin(), e0.end(), 0.0) / count;
  const double m1 = std::accumulate(e1.begin(), e1.end(), 0.0) / count;
  double c01 = 0, c00 = 0, c11 = 0;
  for (int k = 0; k < count; ++k) {
    c01 += (e0[k] - m0) * (e1[k] - m1);
    c00 += (e0[k] - m0) * (e0[k] - m0);
    c11 += (e1[k] - m1) * (e1[k] - m1);
  }
  EXPECT_LT(std::abs(c01 / std::sqrt(c00 * c11)), 5.0 / std::sqrt(count));
  EXPECT_NEAR(c00 / count, 0.04, 0.004);
  EXPECT_NEAR(c11 / count, 0.04, 0.004);
}

// The shared observation's velocity noise is drawn once per obstacle: every robot's threat
// has the same velocity, and it is the estimate plus noise of standard deviation sigma_w.
TEST(Sensing, VelocityNoiseIsAddedToTheEstimate) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  s.sensing.velocity_noise = 0.1;
  Rig t(s);
  // The obstacle moves without the robots (its decision and move alone), far from its exit.
  double sum2 = 0;
  const int count = 150;
  for (int k = 0; k < count; ++k) {
    DecideObstacles(t.model, t.state, t.scratch);
    MoveObstacles(t.model, t.state);
    ++t.state.k;
    Sense(t.model, t.state);
    sum2 += std::pow(t.state.estimated_velocity_x[0] - 0.05, 2);
  }
  // The sample variance of N(0, 0.01) over 150 draws: within 35% (about 4 standard errors).
  EXPECT_NEAR(sum2 / count, 0.01, 0.0035);
}

// A noiseless obstacle at constant velocity: the Kalman filter has its velocity exactly from
// the second observation on (the innovations are 0).
TEST(Sensing, KalmanFilterTracksAConstantVelocity) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  s.obstacles[0].velocity = {0.03, -0.02};
  s.dt = 0.5;
  s.sensing.velocity_estimator = VelocityEstimator::kKalman;
  Rig t(s);
  Sense(t.model, t.state);
  EXPECT_EQ(t.state.estimated_velocity_x[0], 0.0);
  for (int k = 0; k < 100; ++k) {
    Step(t.model, t.state, t.scratch);
    EXPECT_NEAR(t.state.estimated_velocity_x[0], 0.03, 1e-12) << "k = " << k;
    EXPECT_NEAR(t.state.estimated_velocity_y[0], -0.02, 1e-12) << "k = " << k;
  }
}

// The filter's velocity converges to the truth from a wrong start.
TEST(Sensing, KalmanFilterConverges) {
  KalmanTracks tracks;
  tracks.Resize(1);
  KalmanStart(tracks, 0, 0.0, 0.0, 1.0, 0.0, 0.01, 1.0);  // a velocity of 1 against 0.2
  for (int k = 2; k < 200; ++k) KalmanUpdate(tracks, 0, 0.2 * k, 0.0, 0.01, 0.01, 1.0);
  EXPECT_NEAR(tracks.velocity_x[0], 0.2, 1e-3);
  EXPECT_NEAR(tracks.velocity_y[0], 0.0, 1e-12);
}

}  // namespace
}  // namespace mrcov::engine
