// The avoidance family (avoidance.method) and navigation (task.kind) on whole runs: the shipped
// navigation scenarios of studies/scenarios/ and the report's coverage scenario.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/io/scenario_json.h"
#include "engine/rng.h"
#include "engine/run.h"
#include "kernels/polygon.h"

namespace mrcov::engine {
namespace {

Scenario Shipped(const std::string& name, AvoidanceMethod method) {
  Scenario s =
      io::LoadScenario(std::string(MRCOV_SOURCE_DIR) + "/studies/scenarios/" + name + ".json");
  s.avoidance.method = method;
  return s;
}

// The smallest centre distance between two robots over every row of a trace.
double MinCentreDistance(const Trace& trace) {
  const Eigen::Index n = trace.n_robots;
  double nearest = INFINITY;
  for (size_t row = 0; row < trace.iteration.size(); ++row) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i + 1; j < n; ++j) {
        const size_t a = row * static_cast<size_t>(n) + static_cast<size_t>(i);
        const size_t b = row * static_cast<size_t>(n) + static_cast<size_t>(j);
        nearest = std::min(nearest, std::hypot(trace.robot_x[a] - trace.robot_x[b],
                                               trace.robot_y[a] - trace.robot_y[b]));
      }
    }
  }
  return nearest;
}

class HeadOn : public testing::TestWithParam<AvoidanceMethod> {};

// Two agents swap places head-on, a hair off the centre line (RVO2's default agents): they pass
// without touching, both arrive, and the run keeps the scenario's symmetry under a half turn
// (agent 2 is agent 1 rotated by 180 degrees at every row, to rounding).
TEST_P(HeadOn, AgentsPassWithoutContactAndStaySymmetric) {
  const Scenario s = Shipped("head_on", GetParam());
  Trace trace;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 0, &trace);
  EXPECT_GE(MinCentreDistance(trace), 2 * s.robots.radius - 1e-3);
  // The summary's smallest gap is the trace's, measured at the same instants.
  EXPECT_NEAR(run.robot_min_gap[0] + 2 * s.robots.radius, MinCentreDistance(trace), 1e-12);
  EXPECT_EQ(run.robot_min_gap[0], run.robot_min_gap[1]);
  EXPECT_GE(run.all_arrived_iteration, 0);
  EXPECT_EQ(run.robot_contacts, (std::vector<int>{0, 0}));
  double asymmetry = 0.0;
  for (size_t row = 0; row < trace.iteration.size(); ++row) {
    asymmetry = std::max({asymmetry, std::abs(trace.robot_x[2 * row] + trace.robot_x[2 * row + 1]),
                          std::abs(trace.robot_y[2 * row] + trace.robot_y[2 * row + 1])});
  }
  EXPECT_LT(asymmetry, 1e-9);
}

// Without avoidance the two pass through each other: the test above can fail.
TEST(HeadOnWithoutAvoidance, AgentsOverlap) {
  Trace trace;
  engine::Run(Compile(Shipped("head_on", AvoidanceMethod::kNone), Algorithm::kModified), 0, &trace);
  EXPECT_LT(MinCentreDistance(trace), 0.2);
}

INSTANTIATE_TEST_SUITE_P(Reciprocal, HeadOn,
                         testing::Values(AvoidanceMethod::kOptimalReciprocal,
                                         AvoidanceMethod::kHybridReciprocal,
                                         AvoidanceMethod::kReciprocal,
                                         AvoidanceMethod::kVelocityObstacle));

// Twenty agents swap across a circle under ORCA: every one reaches its goal, at five seeds
// (each moves the starts and goals by 0.05). The overlap is measured, not asserted: in the
// jam at the centre the linear program is infeasible and ORCA trades a little of it.
TEST(Circle20, EveryOrcaAgentArrives) {
  const Model model =
      Compile(Shipped("circle_20", AvoidanceMethod::kOptimalReciprocal), Algorithm::kModified);
  double nearest = INFINITY;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    Trace trace;
    const RunSummary run = engine::Run(model, seed, &trace);
    EXPECT_GE(run.all_arrived_iteration, 0) << "seed " << seed;
    for (int k : run.arrival_iteration) EXPECT_GE(k, 0) << "seed " << seed;
    nearest = std::min(nearest, MinCentreDistance(trace));
  }
  RecordProperty("min_centre_distance", std::to_string(nearest));
}

// A robot of responsibility 0 takes no part in reciprocal avoidance: under ORCA it keeps u*.
TEST(Responsibility, ZeroKeepsThePreferredVelocity) {
  Scenario s = Shipped("head_on", AvoidanceMethod::kOptimalReciprocal);
  s.robots.responsibility = 0.0;
  Trace trace;
  engine::Run(Compile(s, Algorithm::kModified), 0, &trace);
  EXPECT_LT(MinCentreDistance(trace), 0.2);
}

// Head-on under ORCA with responsibilities 0 and 1: agent 1 keeps its straight line (it takes no
// part), agent 2 takes the whole avoidance, and they still pass without contact.
TEST(Responsibility, OneRobotTakesItAll) {
  Scenario s = Shipped("head_on", AvoidanceMethod::kOptimalReciprocal);
  s.robots.responsibilities = {0.0, 1.0};
  Trace trace;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 0, &trace);
  EXPECT_GE(MinCentreDistance(trace), 2 * s.robots.radius - 1e-3);
  EXPECT_GE(run.all_arrived_iteration, 0);
  for (size_t row = 0; row < trace.iteration.size(); ++row) {
    ASSERT_EQ(trace.robot_y[2 * row], 0.05) << "row " << row;  // straight along y = 0.05
  }
  EXPECT_GT(run.path_length[1], run.path_length[0]);
}

// Against the report's obstacle (responsibility 0) a robot takes the whole avoidance, so with
// other robots not threats rvo is the report's VO, run for run.
TEST(Responsibility, RvoAgainstTheReportsObstacleIsVo) {
  Scenario s;
  s.avoidance.robots_are_threats = false;
  Scenario rvo = s;
  rvo.avoidance.method = AvoidanceMethod::kReciprocal;
  Trace a, b;
  engine::Run(Compile(s, Algorithm::kModified), 7, &a);
  engine::Run(Compile(rvo, Algorithm::kModified), 7, &b);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_EQ(a.robot_y, b.robot_y);
}

// orca sees a moving obstacle as an agent with a velocity: its line has the agents' horizon,
// time_horizon, and time_horizon_obst (the static shapes') leaves a world without shapes alone.
// The report's scenario with the robots not threats, so that its obstacle makes every line.
TEST(OrcaHorizons, AMovingObstacleTakesTheAgentsHorizon) {
  Scenario s;
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.avoidance.robots_are_threats = false;
  Scenario other_obst = s;
  other_obst.avoidance.orca.time_horizon_obst = 1.0;
  Scenario other_agents = s;
  other_agents.avoidance.orca.time_horizon = 1.0;
  Trace base, obst, agents;
  engine::Run(Compile(s, Algorithm::kModified), 3, &base);
  engine::Run(Compile(other_obst, Algorithm::kModified), 3, &obst);
  engine::Run(Compile(other_agents, Algorithm::kModified), 3, &agents);
  EXPECT_EQ(base.robot_x, obst.robot_x);
  EXPECT_EQ(base.robot_y, obst.robot_y);
  EXPECT_NE(base.robot_x, agents.robot_x);
}

class CoverageMethod : public testing::TestWithParam<AvoidanceMethod> {};

// Every method on the report's scenario at aggressiveness 1, 100 seeds: finite runs (Run throws
// otherwise), robots inside the bound at every row of a traced run, and coverage complete in at
// least 95 of 100 runs. apf is excluded: its robot-robot repulsion holds robots apart from their
// centroids for good (a local minimum), and docs/avoidance.md says so.
TEST_P(CoverageMethod, CompletesAndStaysInside) {
  Scenario s;
  s.avoidance.method = GetParam();
  const Model model = Compile(s, Algorithm::kModified);
  int complete = 0;
  for (uint64_t seed = 0; seed < 100; ++seed)
    complete += engine::Run(model, seed).coverage_complete;
  EXPECT_GE(complete, 95);
  Trace trace;
  engine::Run(model, 3, &trace);
  for (size_t e = 0; e < trace.robot_x.size(); ++e) {
    ASSERT_TRUE(kernels::Contains(model.bound, trace.robot_x[e], trace.robot_y[e]));
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, CoverageMethod,
                         testing::Values(AvoidanceMethod::kVelocityObstacle,
                                         AvoidanceMethod::kReciprocal,
                                         AvoidanceMethod::kHybridReciprocal,
                                         AvoidanceMethod::kOptimalReciprocal));

// apf on the coverage scenario: finite and inside the bound, and measured to stall short of
// coverage (the local minimum the docs describe) - the day it completes, the docs are wrong.
TEST(CoveragePotentialField, StallsShortOfCoverage) {
  Scenario s;
  s.avoidance.method = AvoidanceMethod::kArtificialPotentialField;
  const Model model = Compile(s, Algorithm::kModified);
  int complete = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) complete += engine::Run(model, seed).coverage_complete;
  EXPECT_EQ(complete, 0);
}

// Navigation runs report arrivals, and no coverage.
TEST(Navigation, ArrivalsAndNoCoverage) {
  const RunSummary run = engine::Run(
      Compile(Shipped("ring_to_ring_3", AvoidanceMethod::kOptimalReciprocal), Algorithm::kModified),
      0);
  EXPECT_TRUE(run.navigation);
  ASSERT_EQ(run.arrival_iteration.size(), 3u);
  for (int k : run.arrival_iteration) {
    EXPECT_GT(k, 0);
    EXPECT_LE(k, run.all_arrived_iteration);
  }
  EXPECT_FALSE(run.coverage_complete);
}

// The task's noise comes from a stream of its own: seeds differ, a seed repeats.
TEST(Navigation, StartNoiseIsPerSeed) {
  const Model model =
      Compile(Shipped("ring_to_ring_2", AvoidanceMethod::kNone), Algorithm::kModified);
  Trace a, b, c;
  engine::Run(model, 1, &a);
  engine::Run(model, 1, &b);
  engine::Run(model, 2, &c);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_NE(a.robot_x[0], c.robot_x[0]);
  EXPECT_NEAR(a.robot_x[0], 10.0, 0.6);  // 0.1 per axis: 6 sigma
}

}  // namespace
}  // namespace mrcov::engine

namespace mrcov::engine {
namespace {

// Two robots swap places in one step: at the sampled instants they are 2 apart (radii 0.5), so
// the report's count sees nothing, while their discs cross in the middle of the step.
TEST(SweptContacts, SeeRobotsPassingThroughEachOtherWithinAStep) {
  Scenario s;
  s.bound = {{-5, -5}, {-5, 5}, {5, 5}, {5, -5}};
  s.iterations = 1;
  s.obstacles.clear();
  s.robots.radius = 0.5;
  s.robots.speed_max = 3;
  s.robots.starts = {{-1, 0}, {1, 0}};
  s.task = {.kind = TaskKind::kNavigation, .goals = {{1, 0}, {-1, 0}}, .preferred_speed = 3};
  s.avoidance.method = AvoidanceMethod::kNone;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 0);
  EXPECT_EQ(run.robot_contacts, (std::vector<int>{0, 0}));
  EXPECT_EQ(run.swept_robot_contacts, (std::vector<int>{1, 1}));
  EXPECT_EQ(run.robot_min_gap[0], 1.0);  // the capped gap: no sampled instant came nearer
}

// A straight run at constant speed turns by nothing; its squared acceleration is the start's.
TEST(Smoothness, StraightLineHasNoHeadingChange) {
  Scenario s;
  s.bound = {{-50, -50}, {-50, 50}, {50, 50}, {50, -50}};
  s.iterations = 10;
  s.obstacles.clear();
  s.robots.starts = {{0, 0}};
  s.task = {.kind = TaskKind::kNavigation, .goals = {{40, 0}}, .preferred_speed = 1};
  s.avoidance.method = AvoidanceMethod::kNone;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 0);
  EXPECT_EQ(run.heading_change[0], 0.0);
  // From rest to 1 in the first step, then constant: (1 / dt)^2 over 10 steps.
  EXPECT_DOUBLE_EQ(run.mean_squared_acceleration[0], 0.1);
  EXPECT_DOUBLE_EQ(run.path_ratio[0], 10.0 / 40.0);
}

}  // namespace
}  // namespace mrcov::engine

namespace mrcov::engine {
namespace {

// Noise on one robot's view of another is a function of (seed, iteration, observer, observed):
// a run repeats, and the noise changes what the robots do.
TEST(RobotObservationNoise, RepeatsAndChangesTheRun) {
  Scenario s = Shipped("ring_to_ring_3", AvoidanceMethod::kOptimalReciprocal);
  const Model exact = Compile(s, Algorithm::kModified);
  s.sensing.robot_position_noise = 0.2;
  s.sensing.robot_velocity_noise = 0.2;
  const Model noisy = Compile(s, Algorithm::kModified);
  Trace a, b, c;
  engine::Run(noisy, 4, &a);
  engine::Run(noisy, 4, &b);
  engine::Run(exact, 4, &c);
  EXPECT_EQ(a.robot_x, b.robot_x);
  EXPECT_NE(a.robot_x, c.robot_x);
}

// CounterNormal is a standard normal: over 200 000 draws of distinct counters the mean is
// within 5 standard errors (5 / sqrt(n) = 0.011) of 0 and the variance within 5 of its
// standard errors (5 sqrt(2 / n) = 0.016) of 1.
TEST(RobotObservationNoise, CounterNormalIsStandardNormal) {
  constexpr int kDraws = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int d = 0; d < kDraws; ++d) {
    const double z = CounterNormal(99, Stream::kRobotObservation, static_cast<uint64_t>(d / 100),
                                   static_cast<uint64_t>(d % 100), 3, 1);
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(kDraws));
  EXPECT_NEAR(sum2 / kDraws - mean * mean, 1.0, 5.0 * std::sqrt(2.0 / kDraws));
}

}  // namespace
}  // namespace mrcov::engine
