// Stage 5, Velocity Obstacle avoidance (MODEL.md §4 step 5), on states set up by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/step.h"
#include "kernels/polygon.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::engine {
namespace {

struct Rig {
  Model model;
  State state;
  Scratch scratch;
  Rig(const Scenario& s, Algorithm a)
      : model(Compile(s, a)), state(MakeState(model, 0)), scratch(MakeScratch(model)) {}

  // Puts the obstacle at a position, seen exactly there, standing still.
  void Obstacle(double x, double y) {
    state.obstacle_x[0] = state.observed_x[0] = x;
    state.obstacle_y[0] = state.observed_y[0] = y;
    state.estimated_velocity_x[0] = state.estimated_velocity_y[0] = 0.0;
  }
  void Preferred(Eigen::Index i, double ux, double uy) {
    scratch.preferred_x[i] = ux;
    scratch.preferred_y[i] = uy;
  }
  double NextX(Eigen::Index i) const { return scratch.next_velocity_x[i]; }
  double NextY(Eigen::Index i) const { return scratch.next_velocity_y[i]; }
};

Scenario OneRobot(double x, double y) {
  Scenario s;
  s.robots.starts = {{x, y}};
  return s;
}

// Whether robot 0 moving at u keeps clear of a standing obstacle at (ox, oy) over the horizon
// (combined radius r + r_o + c) and stays in the bound: the two freedom conditions of MODEL.md.
bool FreeOfStandingObstacle(const Rig& t, double ux, double uy, double ox, double oy) {
  const double reach = 1.0 + 0.5 + 0.25;
  const double px = ox - t.state.x[0];
  const double py = oy - t.state.y[0];
  const bool clear =
      kernels::ClosestApproachOf(px, py, -ux, -uy, t.model.horizon).distance >= reach;
  return clear && kernels::Contains(t.model.bound, t.state.x[0] + ux * t.model.dt,
                                    t.state.y[0] + uy * t.model.dt);
}

// The chosen velocity is free, and no free candidate of the model's set is nearer to u*.
void ExpectNearestFree(const Rig& t, double ux, double uy, double ox, double oy) {
  const double vx = t.NextX(0);
  const double vy = t.NextY(0);
  EXPECT_TRUE(FreeOfStandingObstacle(t, vx, vy, ox, oy)) << "chose (" << vx << ", " << vy << ")";
  const double chosen = std::hypot(vx - ux, vy - uy);
  for (Eigen::Index c = 1; c < t.model.candidate_x.size(); ++c) {
    const double cx = t.model.candidate_x[c];
    const double cy = t.model.candidate_y[c];
    if (FreeOfStandingObstacle(t, cx, cy, ox, oy)) {
      EXPECT_LE(chosen, std::hypot(cx - ux, cy - uy)) << "candidate " << c << " is nearer";
    }
  }
}

TEST(Avoid, ExistingAlgorithmAppliesThePreferredVelocity) {
  Rig t(OneRobot(2, 5), Algorithm::kExisting);
  t.Obstacle(3, 5);
  t.Preferred(0, 1.5, 0);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_EQ(t.NextX(0), 1.5);
  EXPECT_EQ(t.NextY(0), 0.0);
}

TEST(Avoid, NoThreatWithinTheSafetyMarginKeepsThePreferredVelocity) {
  Rig t(OneRobot(7, 5), Algorithm::kModified);
  t.Obstacle(2.01, 5);  // 4.99 away: a threat
  t.Preferred(0, -1.5, 0);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_NE(t.NextX(0), -1.5);
  t.Obstacle(2.0, 5);  // 5 away: not nearer than d_safe
  Avoid(t.model, t.state, t.scratch);
  EXPECT_EQ(t.NextX(0), -1.5);
  EXPECT_EQ(t.NextY(0), 0.0);
}

TEST(Avoid, FreePreferredVelocityIsKept) {
  Rig t(OneRobot(5, 5), Algorithm::kModified);
  t.Obstacle(5, 8);  // a threat, 3 away, but u* passes it at 3 > 1.75
  t.Preferred(0, 1, 0);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_EQ(t.NextX(0), 1.0);
  EXPECT_EQ(t.NextY(0), 0.0);
}

TEST(Avoid, BlockedPreferredVelocityGivesTheNearestFreeCandidate) {
  Rig t(OneRobot(2, 5), Algorithm::kModified);
  t.Obstacle(4.5, 5);
  t.Preferred(0, 1.5, 0);  // straight at it
  Avoid(t.model, t.state, t.scratch);
  EXPECT_FALSE(FreeOfStandingObstacle(t, 1.5, 0, 4.5, 5));
  EXPECT_FALSE(t.NextX(0) == 1.5 && t.NextY(0) == 0.0);
  ExpectNearestFree(t, 1.5, 0, 4.5, 5);
}

// Pinned against the wall: backing away from the obstacle at full speed would leave the bound
// within the step, so that candidate is not free.
TEST(Avoid, CandidateLeavingTheBoundIsNotFree) {
  Rig t(OneRobot(0.5, 5), Algorithm::kModified);
  t.Obstacle(2.5, 5);
  t.Preferred(0, -1.5, 0);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_FALSE(FreeOfStandingObstacle(t, -1.5, 0, 2.5, 5));
  EXPECT_TRUE(kernels::Contains(t.model.bound, 0.5 + t.NextX(0), 5 + t.NextY(0)));
  ExpectNearestFree(t, -1.5, 0, 2.5, 5);
}

// Robots act on what they observe: an obstacle seen in the way is avoided wherever it truly is.
TEST(Avoid, UsesTheObservedPositionNotTheTrueOne) {
  Rig t(OneRobot(2, 5), Algorithm::kModified);
  t.Obstacle(4.5, 5);
  t.state.obstacle_x[0] = 9.5;  // truly far away
  t.Preferred(0, 1.5, 0);
  Avoid(t.model, t.state, t.scratch);
  ExpectNearestFree(t, 1.5, 0, 4.5, 5);
}

TEST(Avoid, ObstacleThatHasLeftIsNoThreat) {
  Rig t(OneRobot(2, 5), Algorithm::kModified);
  t.Obstacle(4.5, 5);
  t.state.obstacle_active[0] = false;
  t.Preferred(0, 1.5, 0);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_EQ(t.NextX(0), 1.5);
}

// Two robots closing head-on at their last velocities, the obstacle out of range.
Scenario HeadOn(bool robots_are_threats) {
  Scenario s;
  s.robots.starts = {{3, 5}, {6, 5}};
  s.obstacles[0].start = {9.5, 0.5};
  s.avoidance.robots_are_threats = robots_are_threats;
  return s;
}

void CloseIn(Rig& t) {
  t.state.velocity_x << 1, -1;
  t.state.velocity_y << 0, 0;
  t.Preferred(0, 1.5, 0);
  t.Preferred(1, -1.5, 0);
}

TEST(Avoid, OtherRobotsAreThreats) {
  Rig t(HeadOn(true), Algorithm::kModified);
  CloseIn(t);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_FALSE(t.NextX(0) == 1.5 && t.NextY(0) == 0.0);
  EXPECT_FALSE(t.NextX(1) == -1.5 && t.NextY(1) == 0.0);
}

TEST(Avoid, OtherRobotsAreIgnoredWhenSwitchedOff) {
  Rig t(HeadOn(false), Algorithm::kModified);
  CloseIn(t);
  Avoid(t.model, t.state, t.scratch);
  EXPECT_EQ(t.NextX(0), 1.5);
  EXPECT_EQ(t.NextX(1), -1.5);
}

// Compute all, then commit: every robot decides from the same old state, so listing the robots
// in another order permutes the decisions and changes nothing else.
TEST(Avoid, RobotOrderDoesNotChangeDecisions) {
  Scenario s;
  s.robots.starts = {{3, 5}, {6, 5}, {4.5, 7}};
  Rig a(s, Algorithm::kModified);
  s.robots.starts = {{4.5, 7}, {3, 5}, {6, 5}};
  Rig b(s, Algorithm::kModified);
  a.Obstacle(4.5, 3.5);
  b.Obstacle(4.5, 3.5);
  a.state.velocity_x << 1, -1, 0;
  a.state.velocity_y << 0, 0, -1;
  b.state.velocity_x << 0, 1, -1;
  b.state.velocity_y << -1, 0, 0;
  a.scratch.preferred_x << 1.5, -1.5, 0;
  a.scratch.preferred_y << 0, 0, -1.5;
  b.scratch.preferred_x << 0, 1.5, -1.5;
  b.scratch.preferred_y << -1.5, 0, 0;
  Avoid(a.model, a.state, a.scratch);
  Avoid(b.model, b.state, b.scratch);
  const int to_b[] = {1, 2, 0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.NextX(i), b.NextX(to_b[i])) << "robot " << i;
    EXPECT_EQ(a.NextY(i), b.NextY(to_b[i])) << "robot " << i;
  }
}

}  // namespace
}  // namespace mrcov::engine
