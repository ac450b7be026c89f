// The robots' kinematics (robots.kinematics): the unicycle's bounds on every step, its
// reachable candidates, and the holonomic runs it reproduces when its bounds are out of reach.

#include "engine/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/metrics.h"
#include "engine/run.h"
#include "engine/step.h"

namespace mrcov::engine {
namespace {

Scenario Unicycle(Scenario s, double turn_rate, double acceleration) {
  s.robots.kinematics.model = KinematicsModel::kUnicycle;
  s.robots.kinematics.turn_rate_max = turn_rate;
  s.robots.kinematics.acceleration_max = acceleration;
  return s;
}

Scenario HeadOn() {
  return io::LoadScenario(std::string(MRCOV_SOURCE_DIR) + "/studies/scenarios/head_on.json");
}

double AngleBetween(double from, double to) {
  return std::remainder(to - from, 2.0 * std::numbers::pi);
}

// A run stage by stage (Step's stages in Step's order), calling `after_avoid` between the
// avoidance and the motion and `after_step` with the state before and after each step.
template <typename AfterAvoid, typename AfterStep>
void RunByStages(const Model& model, AfterAvoid after_avoid, AfterStep after_step) {
  State state = MakeState(model, 3);
  Scratch scratch = MakeScratch(model);
  Sense(model, state);
  PartitionAndGoals(model, state, scratch);
  for (int k = 0; k < model.iterations; ++k) {
    const State before = state;
    PreferredVelocity(model, state, scratch);
    Patrol(model, state, scratch);
    Avoid(model, state, scratch);
    after_avoid(state, scratch);
    DecideObstacles(model, state, scratch);
    Move(model, state, scratch);
    MoveObstacles(model, state);
    ++state.k;
    Sense(model, state);
    Measure(model, state, scratch);
    PartitionAndGoals(model, state, scratch);
    after_step(before, state);
  }
}

class UnicycleBounds : public testing::TestWithParam<AvoidanceMethod> {};

// Every step of a unicycle turns by at most r_max dt, keeps its speed in [0, v_max] and changes
// it by at most a_max dt, and moves along its heading at that speed (or less, at the bound).
TEST_P(UnicycleBounds, TurnSpeedAndAccelerationStayWithinTheirBounds) {
  Scenario s = Unicycle(Scenario{}, 0.3, 0.2);
  s.avoidance.method = GetParam();
  const Model model = Compile(s, Algorithm::kModified);
  const double tolerance = 1e-9;
  int turns_at_the_bound = 0;
  RunByStages(
      model, [](const State&, const Scratch&) {},
      [&](const State& before, const State& after) {
        for (Eigen::Index i = 0; i < model.n_robots; ++i) {
          const double turn = std::abs(AngleBetween(before.heading[i], after.heading[i]));
          EXPECT_LE(turn, model.turn_step * (1 + tolerance)) << "robot " << i << " k " << after.k;
          turns_at_the_bound += turn > 0.99 * model.turn_step ? 1 : 0;
          EXPECT_GE(after.speed[i], 0.0);
          EXPECT_LE(after.speed[i], s.robots.speed_max * (1 + tolerance));
          EXPECT_LE(std::abs(after.speed[i] - before.speed[i]),
                    model.speed_step + tolerance * s.robots.speed_max);
          const double moved = std::hypot(after.velocity_x[i], after.velocity_y[i]);
          EXPECT_LE(moved, after.speed[i] * (1 + tolerance) + 1e-12);
          EXPECT_LE(moved, s.robots.speed_max * (1 + tolerance));
        }
      });
  EXPECT_GT(turns_at_the_bound, 0);  // the bound is reached, so the check above can fail
}

INSTANTIATE_TEST_SUITE_P(Kinematics, UnicycleBounds, testing::ValuesIn(kEveryAvoidanceMethod));

// The sampled methods choose, for a unicycle, a velocity it reaches in one step whenever one of
// its candidates does (then the controller applies it exactly).
TEST(Kinematics, SampledMethodsChooseReachableCandidates) {
  for (const AvoidanceMethod method :
       {AvoidanceMethod::kVelocityObstacle, AvoidanceMethod::kReciprocal,
        AvoidanceMethod::kHybridReciprocal}) {
    Scenario s = Unicycle(Scenario{}, 0.2, 0.1);
    s.avoidance.method = method;
    const Model model = Compile(s, Algorithm::kModified);
    int decisions = 0;
    RunByStages(
        model,
        [&](const State& state, Scratch& scratch) {
          for (Eigen::Index i = 0; i < model.n_robots; ++i) {
            scratch.candidate_x[0] = scratch.preferred_x[i];
            scratch.candidate_y[0] = scratch.preferred_y[i];
            MarkReachableCandidates(model, state, scratch, i);
            if (!scratch.candidate_reachable.any()) continue;
            ++decisions;
            EXPECT_TRUE(UnicycleReaches(model, state.heading[i], state.speed[i],
                                        scratch.next_velocity_x[i], scratch.next_velocity_y[i]))
                << "robot " << i << " k " << state.k;
          }
        },
        [](const State&, const State&) {});
    EXPECT_GT(decisions, 0);
  }
}

TEST(Kinematics, ReachableSetIsTheTurnAndSpeedWindow) {
  const Model model = Compile(Unicycle(Scenario{}, 0.5, 0.25), Algorithm::kModified);
  // Heading 0, speed 1: speeds [0.75, 1.25], directions within 0.5 rad.
  EXPECT_TRUE(UnicycleReaches(model, 0.0, 1.0, 1.0, 0.0));
  EXPECT_TRUE(UnicycleReaches(model, 0.0, 1.0, 0.8 * std::cos(0.49), 0.8 * std::sin(0.49)));
  EXPECT_FALSE(UnicycleReaches(model, 0.0, 1.0, 0.8 * std::cos(0.51), 0.8 * std::sin(0.51)));
  EXPECT_FALSE(UnicycleReaches(model, 0.0, 1.0, 0.7, 0.0));
  EXPECT_FALSE(UnicycleReaches(model, 0.0, 1.0, 1.3, 0.0));
  EXPECT_FALSE(UnicycleReaches(model, 0.0, 1.0, 0.0, 0.0));  // cannot stop from 1 in one step
  EXPECT_TRUE(UnicycleReaches(model, 0.0, 0.2, 0.0, 0.0));
  // Across the branch cut at pi.
  EXPECT_TRUE(UnicycleReaches(model, 3.0, 1.0, std::cos(-3.0), std::sin(-3.0)));
  // Never above v_max.
  EXPECT_FALSE(UnicycleReaches(model, 0.0, 1.5, 1.6, 0.0));
}

using Equivalence = std::tuple<AvoidanceMethod, bool>;
class HugeBounds : public testing::TestWithParam<Equivalence> {};

// With a turn rate and an acceleration no step can use, a unicycle moves as a holonomic robot:
// every position within 1e-9, on the report's coverage scenario and head-on navigation.
TEST_P(HugeBounds, UnicycleRunIsTheHolonomicRun) {
  const auto [method, navigation] = GetParam();
  Scenario holonomic = navigation ? HeadOn() : Scenario{};
  holonomic.avoidance.method = method;
  const Scenario unicycle = Unicycle(holonomic, 1e6, 1e6);
  Trace a;
  Trace b;
  engine::Run(Compile(holonomic, Algorithm::kModified), 5, &a);
  const RunSummary run = engine::Run(Compile(unicycle, Algorithm::kModified), 5, &b);
  ASSERT_EQ(a.robot_x.size(), b.robot_x.size());
  double largest = 0.0;
  for (size_t e = 0; e < a.robot_x.size(); ++e) {
    largest = std::max(
        {largest, std::abs(a.robot_x[e] - b.robot_x[e]), std::abs(a.robot_y[e] - b.robot_y[e])});
  }
  EXPECT_LE(largest, 1e-9);
  for (double e : run.tracking_error) EXPECT_LE(e, 1e-9);
  EXPECT_TRUE(a.heading.empty());
  EXPECT_EQ(b.heading.size(), b.robot_x.size());
}

INSTANTIATE_TEST_SUITE_P(Kinematics, HugeBounds,
                         testing::Combine(testing::ValuesIn(kEveryAvoidanceMethod),
                                          testing::Bool()));

// A holonomic robot's heading is the direction of its last applied velocity, kept while it
// stands still; the initial headings are the scenario's.
TEST(Kinematics, HolonomicHeadingFollowsTheAppliedVelocity) {
  Scenario s;
  s.robots.kinematics.headings = {0.1, 0.2, 0.3, 0.4, 0.5};
  const Model model = Compile(s, Algorithm::kModified);
  EXPECT_DOUBLE_EQ(MakeState(model, 0).heading[2], 0.3);
  int moving = 0;
  int still = 0;
  RunByStages(
      model, [](const State&, const Scratch&) {},
      [&](const State& before, const State& after) {
        for (Eigen::Index i = 0; i < model.n_robots; ++i) {
          const double vx = after.velocity_x[i];
          const double vy = after.velocity_y[i];
          if (std::hypot(vx, vy) > 1e-9 * s.robots.speed_max) {
            ++moving;
            EXPECT_EQ(after.heading[i], std::atan2(vy, vx));
          } else {
            ++still;
            EXPECT_EQ(after.heading[i], before.heading[i]);
          }
        }
      });
  EXPECT_GT(moving, 0);
  EXPECT_GT(still, 0);
}

TEST(Kinematics, TrackingErrorAppliesToUnicyclesOnly) {
  const MetricDefinition* per_robot = FindMetric("tracking_error", true);
  const MetricDefinition* whole = FindMetric("tracking_error", false);
  ASSERT_NE(per_robot, nullptr);
  ASSERT_NE(whole, nullptr);
  EXPECT_FALSE(MetricApplies(*per_robot, Scenario{}));
  EXPECT_FALSE(MetricApplies(*whole, Scenario{}));
  EXPECT_TRUE(MetricApplies(*per_robot, Unicycle(Scenario{}, 1, 1)));
  EXPECT_TRUE(MetricApplies(*whole, Unicycle(Scenario{}, 1, 1)));
  // ORCA's velocity is tracked, not chosen within reach: a slow turn leaves an error.
  Scenario s = Unicycle(Scenario{}, 0.1, 0.05);
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  const RunSummary run = engine::Run(Compile(s, Algorithm::kModified), 0);
  ASSERT_EQ(run.tracking_error.size(), 5u);
  EXPECT_GT(run.tracking_error[0], 0.0);
  EXPECT_TRUE(engine::Run(Compile(Scenario{}, Algorithm::kModified), 0).tracking_error.empty());
}

TEST(Kinematics, TraceCarriesHeadingsOfUnicyclesOnly) {
  Scenario s = Unicycle(Scenario{}, 0.3, 0.2);
  s.iterations = 20;
  Trace trace;
  engine::Run(Compile(s, Algorithm::kModified), 0, &trace);
  const std::string csv = io::TraceToCsv(trace);
  EXPECT_NE(csv.find(",objective,heading_1,"), std::string::npos);
  const Trace read = io::TraceFromCsv(csv, "trace.csv");
  ASSERT_EQ(read.heading.size(), trace.heading.size());
  for (size_t e = 0; e < read.heading.size(); ++e) EXPECT_EQ(read.heading[e], trace.heading[e]);
  Scenario h;
  h.iterations = 20;
  Trace holonomic;
  engine::Run(Compile(h, Algorithm::kModified), 0, &holonomic);
  EXPECT_EQ(io::TraceToCsv(holonomic).find("heading"), std::string::npos);
}

TEST(Kinematics, ScenarioJsonRoundTrips) {
  Scenario s = Unicycle(Scenario{}, 0.7, 0.4);
  s.robots.kinematics.headings = {0.0, 1.0, -1.0, 2.0, 3.0};
  EXPECT_EQ(io::ScenarioFromJson(io::ScenarioToJson(s), "s.json", ""), s);
}

}  // namespace
}  // namespace mrcov::engine
