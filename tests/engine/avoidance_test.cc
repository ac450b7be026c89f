// Stage 5, Velocity Obstacle avoidance (MODEL.md §4 step 5), on states set up by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/rng.h"
#include "engine/step.h"
#include "kernels/polygon.h"
#include "kernels/velocity_obstacle.h"
#include "tests/support/engine_rig.h"

namespace mrcov::engine {
namespace {

struct Rig : test::EngineRig {
  Rig(const Scenario& s, Algorithm a) : EngineRig(s, a) {}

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

// Appendix D by the letter: every candidate scored against every threat within the margin
// (obstacles with the obstacle horizon, robots with the robot horizon), the bound tested for
// each free one, then ChooseCandidate. Avoid's shortcuts must give its choice bit for bit.
// Returns whether some candidate was free.
bool ReferenceChoice(const Model& m, const State& st, const Scratch& sc, Eigen::Index i, double& vx,
                     double& vy) {
  const Eigen::Index n = m.candidate_x.size();
  Eigen::ArrayXd cx = m.candidate_x, cy = m.candidate_y;
  cx[0] = sc.preferred_x[i];
  cy[0] = sc.preferred_y[i];
  Eigen::Array<bool, Eigen::Dynamic, 1> free =
      Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, true);
  Eigen::ArrayXd gap = Eigen::ArrayXd::Constant(n, INFINITY);
  Eigen::ArrayXd first = Eigen::ArrayXd::Constant(n, INFINITY);
  bool any_threat = false;
  auto score = [&](double px, double py, double tvx, double tvy, double radius, double horizon) {
    if (px * px + py * py >= m.safety_margin * m.safety_margin) return;
    any_threat = true;
    Eigen::ArrayXd rx(1), ry(1), wx(1), wy(1), r(1);
    rx << px;
    ry << py;
    wx << tvx;
    wy << tvy;
    r << radius;
    Eigen::Array<bool, Eigen::Dynamic, 1> f(n);
    Eigen::ArrayXd g(n), fc(n);
    kernels::ScoreCandidates(cx, cy, {rx, ry, wx, wy, r}, horizon, {f, g, fc});
    free = free && f;
    gap = gap.min(g);
    first = first.min(fc);
  };
  for (Eigen::Index o = 0; o < m.n_obstacles; ++o) {
    if (!st.obstacle_active[o]) continue;
    score(st.observed_x[o] - st.x[i], st.observed_y[o] - st.y[i], st.estimated_velocity_x[o],
          st.estimated_velocity_y[o], m.robot_radius[i] + m.obstacle_radius[o] + m.clearance,
          m.horizon);
  }
  for (Eigen::Index j = 0; j < m.n_robots && m.robots_are_threats; ++j) {
    if (j == i) continue;
    score(st.x[j] - st.x[i], st.y[j] - st.y[i], st.velocity_x[j], st.velocity_y[j],
          m.robot_radius[i] + m.robot_radius[j] + m.clearance, m.robot_horizon);
  }
  vx = sc.preferred_x[i];
  vy = sc.preferred_y[i];
  if (!any_threat) return true;
  for (Eigen::Index c = 0; c < n; ++c) {
    free[c] = free[c] && kernels::Contains(m.bound, st.x[i] + cx[c] * m.dt, st.y[i] + cy[c] * m.dt);
  }
  const Eigen::Index chosen =
      kernels::ChooseCandidate(cx, cy, sc.preferred_x[i], sc.preferred_y[i], {free, gap, first});
  vx = cx[chosen];
  vy = cy[chosen];
  return free.any();
}

// Random crowded states: robots and an obstacle anywhere in the bound, moving at random, with
// preferred velocities at random; margins from 1 (few threats) to 20 (threats no candidate can
// reach within the horizon, which Avoid leaves out until no candidate is free).
TEST(Avoid, ChoosesWhatScoringEveryCandidateAgainstEveryThreatChooses) {
  Rng rng(11, Stream::kSamples);
  int blocked = 0, none_free = 0, decisions = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Scenario s;
    const int n = 2 + trial % 7;
    s.robots.starts.clear();
    for (int r = 0; r < n; ++r) s.robots.starts.push_back({10 * rng.Uniform(), 10 * rng.Uniform()});
    const double margins[] = {1, 5, 20, 40};
    s.avoidance.safety_margin = margins[trial % 4];
    s.avoidance.horizon = trial % 3 == 0 ? 2.0 : 10.0;
    Rig t(s, Algorithm::kModified);
    t.Obstacle(10 * rng.Uniform(), 10 * rng.Uniform());
    t.state.estimated_velocity_x[0] = 0.2 * (2 * rng.Uniform() - 1);
    t.state.estimated_velocity_y[0] = 0.2 * (2 * rng.Uniform() - 1);
    for (int r = 0; r < n; ++r) {
      t.state.velocity_x[r] = trial % 5 == 0 ? 0.0 : 1.5 * (2 * rng.Uniform() - 1);
      t.state.velocity_y[r] = trial % 5 == 0 ? 0.0 : 1.5 * (2 * rng.Uniform() - 1);
      const double speed = 1.5 * rng.Uniform(), angle = 6.283185307179586 * rng.Uniform();
      t.Preferred(r, speed * std::cos(angle), speed * std::sin(angle));
    }
    Avoid(t.model, t.state, t.scratch);
    for (int r = 0; r < n; ++r) {
      double vx, vy;
      const bool some_free = ReferenceChoice(t.model, t.state, t.scratch, r, vx, vy);
      ASSERT_EQ(t.NextX(r), vx) << "trial " << trial << ", robot " << r;
      ASSERT_EQ(t.NextY(r), vy) << "trial " << trial << ", robot " << r;
      ++decisions;
      blocked += (vx != t.scratch.preferred_x[r] || vy != t.scratch.preferred_y[r]) ? 1 : 0;
      none_free += some_free ? 0 : 1;
    }
  }
  // The cases the shortcuts must get right all occur.
  EXPECT_GT(blocked, decisions / 20);
  EXPECT_GT(none_free, 0);
}

}  // namespace
}  // namespace mrcov::engine
