// ORCA kernel: the linear programs on hand-solved line sets and against brute force, the agent
// lines in each of RVO2's cases, reciprocity of a pair, and a small two-agent simulation.

#include "kernels/orca.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/rng.h"
#include "kernels/velocity_obstacle.h"

namespace mrcov::kernels {
namespace {

const double kRoot99 = std::sqrt(99.0);

void ExpectVec(Vec2d v, double x, double y, double tolerance = 1e-12) {
  EXPECT_NEAR(v.x, x, tolerance);
  EXPECT_NEAR(v.y, y, tolerance);
}

double Violation(const OrcaLine& line, Vec2d v) {
  return line.direction.x * (line.point.y - v.y) - line.direction.y * (line.point.x - v.x);
}

// Lines permitting x >= c, x <= c, y >= c and y <= c (permitted side on the left).
OrcaLine XAtLeast(double c) { return {{c, 0}, {0, -1}}; }
OrcaLine XAtMost(double c) { return {{c, 0}, {0, 1}}; }
OrcaLine YAtLeast(double c) { return {{0, c}, {1, 0}}; }
OrcaLine YAtMost(double c) { return {{0, c}, {-1, 0}}; }

Vec2d Solve(const std::vector<OrcaLine>& lines, int fixed_lines, double max_speed,
            Vec2d preferred) {
  std::vector<OrcaLine> scratch;
  scratch.reserve(lines.size());
  return SolveOrca(lines, fixed_lines, max_speed, preferred, scratch);
}

TEST(LinearProgram2, NoLinesClipsPreferredToTheDisc) {
  // (3, 4) has length 5: clipped to 2 it is (1.2, 1.6); (0.3, 0.4) is inside and kept.
  const Program2Result outside = LinearProgram2({}, 2, {3, 4}, false);
  ExpectVec(outside.velocity, 1.2, 1.6);
  EXPECT_EQ(outside.satisfied, 0);
  ExpectVec(Solve({}, 0, 2, {0.3, 0.4}), 0.3, 0.4);
}

TEST(LinearProgram2, OneLineProjectsPreferredOntoIt) {
  // y >= 1 cuts (0.5, 0): the nearest permitted velocity is its projection (0.5, 1), inside the
  // disc of radius 2 (the line meets it for x in [-sqrt(3), sqrt(3)]).
  const std::vector<OrcaLine> lines = {YAtLeast(1)};
  const Program2Result r = LinearProgram2(lines, 2, {0.5, 0}, false);
  ExpectVec(r.velocity, 0.5, 1);
  EXPECT_EQ(r.satisfied, 1);
  // Projected beyond the disc, the nearest permitted velocity is where the line leaves it.
  ExpectVec(Solve(lines, 0, 2, {5, 0}), std::sqrt(3.0), 1);
}

TEST(LinearProgram2, TwoLinesMeetAtTheOptimum) {
  // y >= 1 then x >= 1 from (0, 0): the first moves it to (0, 1), the second to the corner
  // (1, 1), the permitted velocity nearest the origin.
  const std::vector<OrcaLine> lines = {YAtLeast(1), XAtLeast(1)};
  const Program2Result r = LinearProgram2(lines, 2, {0, 0}, false);
  ExpectVec(r.velocity, 1, 1);
  EXPECT_EQ(r.satisfied, 2);
}

TEST(LinearProgram2, StopsAtTheFirstInfeasibleLine) {
  // x <= 0.5 is met; y >= 2 misses the unit disc: one line satisfied, and the velocity is the
  // one that satisfied it. x >= 0 after it is never looked at.
  const std::vector<OrcaLine> lines = {XAtMost(0.5), YAtLeast(2), XAtLeast(0)};
  const Program2Result r = LinearProgram2(lines, 1, {0.8, 0}, false);
  EXPECT_EQ(r.satisfied, 1);
  ExpectVec(r.velocity, 0.5, 0);
}

TEST(SolveOrca, LineBeyondTheDiscIsViolatedLeast) {
  // y >= 2 with speeds up to 1: the least violation is at (0, 1), by 1.
  const std::vector<OrcaLine> lines = {YAtLeast(2)};
  const Vec2d v = Solve(lines, 0, 1, {0.5, 0});
  ExpectVec(v, 0, 1);
  EXPECT_NEAR(Violation(lines[0], v), 1, 1e-12);
}

TEST(SolveOrca, TwoLinesBeyondTheDiscAreViolatedEqually) {
  // y >= 1.5 and x >= 1.5 with speeds up to 1: the larger violation, 1.5 - min(x, y), is
  // smallest where x = y on the rim, (sqrt(2)/2, sqrt(2)/2), each violated by
  // 1.5 - sqrt(2)/2. LinearProgram3 first meets y >= 1.5 (to (0, 1)), then x >= 1.5 violated
  // by 1.5 > 0.5, and goes as far right as the bisector y >= x allows.
  const std::vector<OrcaLine> lines = {YAtLeast(1.5), XAtLeast(1.5)};
  EXPECT_EQ(LinearProgram2(lines, 1, {0, 0}, false).satisfied, 0);
  const Vec2d v = Solve(lines, 0, 1, {0, 0});
  const double h = std::sqrt(0.5);
  ExpectVec(v, h, h);
  EXPECT_NEAR(Violation(lines[0], v), 1.5 - h, 1e-12);
  EXPECT_NEAR(Violation(lines[1], v), 1.5 - h, 1e-12);
}

TEST(SolveOrca, OpposedParallelLinesMeetInTheMiddle) {
  // y >= 1 and y <= -1 both cross the disc of radius 5 but contradict each other: the 2-D
  // program satisfies the first only ((2, 1) from (2, 0)). The fallback's subproblem is the
  // midline y >= 0 (violations 1 - y <= 1 + y), along which line 1's normal (0, -1) gains
  // nothing: RVO2 breaks that tie to the left end of the midline in the disc, (-5, 0).
  const std::vector<OrcaLine> lines = {YAtLeast(1), YAtMost(-1)};
  const Program2Result r = LinearProgram2(lines, 5, {2, 0}, false);
  EXPECT_EQ(r.satisfied, 1);
  ExpectVec(r.velocity, 2, 1);
  const Vec2d v = Solve(lines, 0, 5, {2, 0});
  ExpectVec(v, -5, 0);
  EXPECT_NEAR(Violation(lines[0], v), 1, 1e-12);
  EXPECT_NEAR(Violation(lines[1], v), 1, 1e-12);
}

TEST(SolveOrca, FixedLinesAreNotRelaxed) {
  // x >= 0 (an obstacle line) and x <= -0.5 (an agent line), speeds up to 1, from (0.5, 0.5).
  // Fixed, x >= 0 holds exactly: the subproblem pushes along (-1, 0) into x >= 0, whose ends in
  // the disc are (0, -1) and (0, 1); the normal gains nothing along it and the tie goes to the
  // left end, (0, 1), which violates x <= -0.5 by 0.5.
  const std::vector<OrcaLine> lines = {XAtLeast(0), XAtMost(-0.5)};
  const Vec2d fixed = Solve(lines, 1, 1, {0.5, 0.5});
  ExpectVec(fixed, 0, 1);
  EXPECT_LE(Violation(lines[0], fixed), 0.0);
  // Not fixed, both give way by 0.25: the midline x = -0.25, at its left end
  // (-0.25, sqrt(1 - 0.25^2)).
  const Vec2d relaxed = Solve(lines, 0, 1, {0.5, 0.5});
  ExpectVec(relaxed, -0.25, std::sqrt(15.0) / 4);
  EXPECT_NEAR(Violation(lines[0], relaxed), 0.25, 1e-12);
  EXPECT_NEAR(Violation(lines[1], relaxed), 0.25, 1e-12);
}

TEST(SolveOrca, FallbackWritesOnlyIntoTheCallersScratch) {
  // Three infeasible lines and two fixed ones: the fallback fills the scratch with up to
  // lines.size() projected lines, in place.
  const std::vector<OrcaLine> lines = {XAtLeast(-0.9), YAtLeast(-0.9), YAtLeast(1.5), XAtLeast(1.5),
                                       YAtMost(-1.2)};
  std::vector<OrcaLine> scratch;
  scratch.reserve(lines.size());
  const OrcaLine* data = scratch.data();
  const size_t capacity = scratch.capacity();
  const Vec2d v = SolveOrca(lines, 2, 1, {0, 0}, scratch);
  EXPECT_FALSE(scratch.empty());
  EXPECT_EQ(scratch.data(), data);
  EXPECT_EQ(scratch.capacity(), capacity);
  EXPECT_LE(std::hypot(v.x, v.y), 1 + 1e-12);
  EXPECT_LE(Violation(lines[0], v), 1e-12);
  EXPECT_LE(Violation(lines[1], v), 1e-12);
}

// A random line whose permitted side holds `inside`, up to 1 from it.
OrcaLine RandomLineKeeping(engine::Rng& rng, Vec2d inside) {
  const double angle = 2 * 3.141592653589793 * rng.Uniform();
  const Vec2d d = {std::cos(angle), std::sin(angle)};
  const double along = -2 + 4 * rng.Uniform();
  const double margin = rng.Uniform();
  // inside + margin (d turned clockwise) + along d: inside is margin to the left of it.
  return {{inside.x + margin * d.y + along * d.x, inside.y - margin * d.x + along * d.y}, d};
}

// A grid over the disc of radius r, for brute-force references.
std::vector<Vec2d> DiscGrid(double r, int per_side) {
  std::vector<Vec2d> grid;
  for (int i = 0; i <= per_side; ++i) {
    for (int j = 0; j <= per_side; ++j) {
      const Vec2d v = {r * (-1 + 2.0 * i / per_side), r * (-1 + 2.0 * j / per_side)};
      if (v.x * v.x + v.y * v.y <= r * r) grid.push_back(v);
    }
  }
  return grid;
}

// Feasible random sets (1 to 6 lines keeping a common velocity in the disc): the result is in
// the disc, meets every line, and no permitted grid velocity is nearer the preferred one.
TEST(SolveOrca, FeasibleRandomSetsGiveTheNearestPermittedVelocity) {
  constexpr double kMaxSpeed = 1.5;
  const std::vector<Vec2d> grid = DiscGrid(kMaxSpeed, 150);
  engine::Rng rng(11, engine::Stream::kSamples);
  for (int trial = 0; trial < 300; ++trial) {
    const double radius = 0.9 * kMaxSpeed * std::sqrt(rng.Uniform());
    const double angle = 2 * 3.141592653589793 * rng.Uniform();
    const Vec2d inside = {radius * std::cos(angle), radius * std::sin(angle)};
    std::vector<OrcaLine> lines(1 + static_cast<int>(6 * rng.Uniform()));
    for (OrcaLine& line : lines) line = RandomLineKeeping(rng, inside);
    const Vec2d preferred = {-2 + 4 * rng.Uniform(), -2 + 4 * rng.Uniform()};
    ASSERT_EQ(LinearProgram2(lines, kMaxSpeed, preferred, false).satisfied,
              static_cast<int>(lines.size()))
        << "trial " << trial;
    const Vec2d v = Solve(lines, 0, kMaxSpeed, preferred);
    ASSERT_LE(std::hypot(v.x, v.y), kMaxSpeed + 1e-12) << "trial " << trial;
    for (const OrcaLine& line : lines) ASSERT_LE(Violation(line, v), 1e-12) << "trial " << trial;
    const double best = std::hypot(v.x - preferred.x, v.y - preferred.y);
    for (const Vec2d& g : grid) {
      const bool permitted = std::all_of(lines.begin(), lines.end(), [&](const OrcaLine& line) {
        return Violation(line, g) <= 0.0;
      });
      if (permitted) {
        ASSERT_GE(std::hypot(g.x - preferred.x, g.y - preferred.y), best - 1e-12)
            << "trial " << trial;
      }
    }
  }
}

// Infeasible random sets (2 to 6 lines anywhere within 3, speeds up to 1): the largest
// violation of the result is no larger than that of any grid velocity, and close to the best
// of them.
TEST(SolveOrca, InfeasibleRandomSetsMinimiseTheLargestViolation) {
  const std::vector<Vec2d> grid = DiscGrid(1, 200);
  engine::Rng rng(12, engine::Stream::kSamples);
  int infeasible = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<OrcaLine> lines(2 + static_cast<int>(5 * rng.Uniform()));
    for (OrcaLine& line : lines) {
      line = RandomLineKeeping(rng, {-3 + 6 * rng.Uniform(), -3 + 6 * rng.Uniform()});
    }
    const Vec2d preferred = {-1 + 2 * rng.Uniform(), -1 + 2 * rng.Uniform()};
    if (LinearProgram2(lines, 1, preferred, false).satisfied == static_cast<int>(lines.size())) {
      continue;
    }
    ++infeasible;
    auto worst = [&](Vec2d v) {
      double w = -std::numeric_limits<double>::infinity();
      for (const OrcaLine& line : lines) w = std::max(w, Violation(line, v));
      return w;
    };
    const Vec2d v = Solve(lines, 0, 1, preferred);
    // Lines crossing at just above RVO2's parallel threshold (|sin| 1e-5) magnify rounding
    // by up to 1e5, hence 1e-9 on the rim.
    ASSERT_LE(std::hypot(v.x, v.y), 1 + 1e-9) << "trial " << trial;
    double grid_best = std::numeric_limits<double>::infinity();
    for (const Vec2d& g : grid) grid_best = std::min(grid_best, worst(g));
    EXPECT_GT(worst(v), 0.0) << "trial " << trial;
    EXPECT_LE(worst(v), grid_best + 1e-12) << "trial " << trial;
    EXPECT_GE(worst(v), grid_best - 0.02) << "trial " << trial;  // the grid's spacing is 0.01
  }
  EXPECT_GT(infeasible, 200);
}

// A at the origin moving +x at 1, B at (10, 0) moving -x at 1, radii summing to 1, horizon 5.
AgentPair HeadOnA() { return {{10, 0}, {1, 0}, {-1, 0}, 1.0, 0.5}; }
AgentPair HeadOnB() { return {{-10, 0}, {-1, 0}, {1, 0}, 1.0, 0.5}; }

TEST(AgentLine, HeadOnLinesAreHalfATurnApart) {
  // w_rel = (2, 0) is exactly the cut-off centre (10, 0) / 5, so w = 0: not behind the centre,
  // RVO2 takes a leg, and with det(rel, w) = 0 the right one, -(10 sqrt(99), -10) / 100. u
  // drops w_rel onto it: (w_rel.d) d - w_rel = (-0.02, -sqrt(99) / 50), and the line passes
  // through v_A + u / 2 = (0.99, -sqrt(99) / 100). A keeps to its right (-y); B, seeing
  // everything turned through half a turn, to its own right (+y).
  const OrcaLine a = AgentLine(HeadOnA(), 5, 0.1);
  ExpectVec(a.direction, -kRoot99 / 10, 0.1);
  ExpectVec(a.point, 0.99, -kRoot99 / 100);
  const OrcaLine b = AgentLine(HeadOnB(), 5, 0.1);
  ExpectVec(b.direction, -a.direction.x, -a.direction.y);
  ExpectVec(b.point, -a.point.x, -a.point.y);
}

TEST(AgentLine, BoundaryIsTheSharedPartOfTheWayOut) {
  // The right leg is at sin = radius / |rel| = 0.1 from the x axis, so w_rel = (2, 0) is
  // 2 * 0.1 = 0.2 inside it: A's line is 0.5 * 0.2 from v_A, and passes through v_A's foot on it.
  const OrcaLine half = AgentLine(HeadOnA(), 5, 0.1);
  EXPECT_NEAR(Violation(half, {1, 0}), 0.1, 1e-12);
  EXPECT_NEAR((half.point.x - 1) * half.direction.x + half.point.y * half.direction.y, 0, 1e-12);
  // Against a neighbour that does not avoid, A takes all of it.
  AgentPair all = HeadOnA();
  all.share = 1.0;
  EXPECT_NEAR(Violation(AgentLine(all, 5, 0.1), {1, 0}), 0.2, 1e-12);
}

TEST(AgentLine, OverlappingPairSeparatesWithinOneStep) {
  // Centres 0.5 apart, radii summing to 1, both still, time step 0.1: the cut-off disc of one
  // step has centre rel / 0.1 = (5, 0) and radius 1 / 0.1 = 10, w = (-5, 0), and the way out
  // is u = (10 - 5)(-1, 0). A takes half: x <= -2.5. At -2.5 and +2.5 for one step the
  // centres end 0.5 + 0.5 = 1 apart, just touching. The horizon plays no part.
  const AgentPair pair = {{0.5, 0}, {0, 0}, {0, 0}, 1.0, 0.5};
  const OrcaLine line = AgentLine(pair, 5, 0.1);
  ExpectVec(line.direction, 0, 1);
  ExpectVec(line.point, -2.5, 0);
  const OrcaLine longer = AgentLine(pair, 50, 0.1);
  ExpectVec(longer.direction, 0, 1);
  ExpectVec(longer.point, -2.5, 0);
}

TEST(AgentLine, SlowApproachProjectsOnTheCutoffCircle) {
  // A at 0.5 towards a still B 10 ahead: w_rel = (0.5, 0) falls short of the cut-off centre
  // (2, 0), w = (-1.5, 0) points straight back at A (cos 1 > 0.1 = radius / |rel|), so the
  // nearest boundary is the cut-off circle of radius 0.2: u = (0.2 - 1.5)(-1, 0) = (1.3, 0).
  // A may speed up by half of it: x <= 0.5 + 0.65.
  const OrcaLine line = AgentLine({{10, 0}, {0.5, 0}, {0, 0}, 1.0, 0.5}, 5, 0.1);
  ExpectVec(line.direction, 0, 1);
  ExpectVec(line.point, 1.15, 0);
  EXPECT_LT(Violation(line, {0.5, 0}), 0.0);
}

TEST(AgentLine, FastPassProjectsOnTheLeg) {
  // A at (3, 0.5) past a still B 10 ahead: w = (1, 0.5) is beyond the cut-off centre, on the
  // left of rel, so the left leg d = (sqrt(99), 1) / 10. w_rel.d = 0.3 sqrt(99) + 0.05, and
  // u = (w_rel.d) d - w_rel = (0.005 sqrt(99) - 0.03, 0.03 sqrt(99) - 0.495): the line passes
  // through v_A + u / 2 = (2.985 + 0.0025 sqrt(99), 0.2525 + 0.015 sqrt(99)). w_rel is outside
  // the cone by det(d, w_rel) = sqrt(99) / 20 - 0.3, so v_A is permitted by half of that.
  const OrcaLine left = AgentLine({{10, 0}, {3, 0.5}, {0, 0}, 1.0, 0.5}, 5, 0.1);
  ExpectVec(left.direction, kRoot99 / 10, 0.1);
  ExpectVec(left.point, 2.985 + 0.0025 * kRoot99, 0.2525 + 0.015 * kRoot99);
  EXPECT_NEAR(Violation(left, {3, 0.5}), -0.5 * (kRoot99 / 20 - 0.3), 1e-12);
  // Mirrored in the x axis: the right leg, reversed so the permitted side stays on the left.
  const OrcaLine right = AgentLine({{10, 0}, {3, -0.5}, {0, 0}, 1.0, 0.5}, 5, 0.1);
  ExpectVec(right.direction, -kRoot99 / 10, 0.1);
  ExpectVec(right.point, left.point.x, -left.point.y);
}

TEST(SolveOrca, HeadOnPairGivesWayEquallyAndTouchesAtTheHorizon) {
  // Each keeps its velocity as preferred and projects it onto its line: A to
  // (0.99, -sqrt(99) / 100), B to the opposite. Their relative velocity (1.98, -sqrt(99) / 50),
  // of length sqrt(3.96), is where the right leg touches the cut-off circle, so the centres
  // come closest at t = 5, exactly 1 apart.
  std::vector<OrcaLine> scratch;
  scratch.reserve(1);
  const std::vector<OrcaLine> line_a = {AgentLine(HeadOnA(), 5, 0.1)};
  const std::vector<OrcaLine> line_b = {AgentLine(HeadOnB(), 5, 0.1)};
  const Vec2d a = SolveOrca(line_a, 0, 2, {1, 0}, scratch);
  const Vec2d b = SolveOrca(line_b, 0, 2, {-1, 0}, scratch);
  ExpectVec(a, 0.99, -kRoot99 / 100);
  ExpectVec(b, -a.x, -a.y);
  const ClosestApproach closest = ClosestApproachOf(10, 0, b.x - a.x, b.y - a.y, 1e9);
  EXPECT_NEAR(closest.time, 5, 1e-12);
  EXPECT_NEAR(closest.distance, 1, 1e-12);
}

// Random pairs on a collision course within a horizon of 0.5 to 5 (A's current velocity in its
// velocity obstacle), each projecting its current velocity onto its line: the changes are opposite,
// and the new relative velocity is on the boundary of the truncated obstacle, so the closest
// approach within the horizon is exactly the combined radius. Both parts of the boundary
// (legs, where the closest approach comes before the horizon, and the cut-off circle, where it
// comes at it) are reached.
TEST(SolveOrca, RandomPairsEndOnTheTruncatedObstacleBoundary) {
  engine::Rng rng(13, engine::Stream::kSamples);
  std::vector<OrcaLine> scratch;
  scratch.reserve(1);
  int on_leg = 0, on_cutoff = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    const Vec2d rel = {-6 + 12 * rng.Uniform(), -6 + 12 * rng.Uniform()};
    const Vec2d va = {-1.5 + 3 * rng.Uniform(), -1.5 + 3 * rng.Uniform()};
    const Vec2d vb = {-1.5 + 3 * rng.Uniform(), -1.5 + 3 * rng.Uniform()};
    const double radius = 0.5 + rng.Uniform();
    const double horizon = 0.5 + 4.5 * rng.Uniform();
    if (std::hypot(rel.x, rel.y) <= radius) continue;
    const ClosestApproach before =
        ClosestApproachOf(rel.x, rel.y, vb.x - va.x, vb.y - va.y, horizon);
    if (before.distance >= radius) continue;
    const std::vector<OrcaLine> line_a = {AgentLine({rel, va, vb, radius, 0.5}, horizon, 0.1)};
    const std::vector<OrcaLine> line_b = {
        AgentLine({{-rel.x, -rel.y}, vb, va, radius, 0.5}, horizon, 0.1)};
    const Vec2d a = SolveOrca(line_a, 0, 10, va, scratch);
    const Vec2d b = SolveOrca(line_b, 0, 10, vb, scratch);
    EXPECT_NEAR(a.x - va.x, vb.x - b.x, 1e-12) << "trial " << trial;
    EXPECT_NEAR(a.y - va.y, vb.y - b.y, 1e-12) << "trial " << trial;
    const ClosestApproach after = ClosestApproachOf(rel.x, rel.y, b.x - a.x, b.y - a.y, horizon);
    EXPECT_NEAR(after.distance, radius, 1e-12) << "trial " << trial;
    ++(after.time < horizon - 1e-9 ? on_leg : on_cutoff);
  }
  EXPECT_GT(on_leg, 100);
  EXPECT_GT(on_cutoff, 100);
}

// RVO2's loop for two agents: every new velocity from the previous state, then all committed.
// Head-on along y = +-0.05, radius 0.5 each, time step 0.1, speeds up to 1.5, preferred
// velocity towards the goal of length at most 1, horizon 5: over 200 steps they never come
// closer than the combined radius (to 1e-3), and both arrive.
TEST(SolveOrca, TwoAgentSimulationPassesWithoutContactAndArrives) {
  constexpr double kStep = 0.1;
  Vec2d position[2] = {{-5, 0.05}, {5, -0.05}};
  const Vec2d goal[2] = {{5, 0.05}, {-5, -0.05}};
  Vec2d velocity[2] = {{0, 0}, {0, 0}};
  std::vector<OrcaLine> lines(1);
  std::vector<OrcaLine> scratch;
  scratch.reserve(1);
  double closest = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 200; ++step) {
    Vec2d next[2];
    for (int i = 0; i < 2; ++i) {
      const int j = 1 - i;
      const Vec2d rel = {position[j].x - position[i].x, position[j].y - position[i].y};
      lines[0] = AgentLine({rel, velocity[i], velocity[j], 1.0, 0.5}, 5, kStep);
      Vec2d preferred = {goal[i].x - position[i].x, goal[i].y - position[i].y};
      const double length = std::hypot(preferred.x, preferred.y);
      if (length > 1) preferred = {preferred.x / length, preferred.y / length};
      next[i] = SolveOrca(lines, 0, 1.5, preferred, scratch);
    }
    for (int i = 0; i < 2; ++i) {
      velocity[i] = next[i];
      position[i] = {position[i].x + kStep * velocity[i].x, position[i].y + kStep * velocity[i].y};
    }
    closest =
        std::min(closest, std::hypot(position[1].x - position[0].x, position[1].y - position[0].y));
  }
  EXPECT_GE(closest, 1 - 1e-3);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::hypot(position[i].x - goal[i].x, position[i].y - goal[i].y), 1e-3)
        << "agent " << i;
  }
}

}  // namespace
}  // namespace mrcov::kernels
