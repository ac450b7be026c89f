// orca's polygon lines (avoidance.orca.polygon_lines): with "rvo2" a robot navigating past a
// square or a triangle never has its centre inside and overlaps it no more than with the
// supporting line, the edges' lines let it pass nearer the corners, worlds without polygons run
// the same either way, and the coverage world's centres stay out of every shape.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/model.h"
#include "engine/run.h"
#include "engine/static_obstacles.h"
#include "tests/support/static_shapes.h"

namespace mrcov::engine {
namespace {

using test::Disc;
using test::Polygon;

// The least surface gap of a disc of radius `body` about any traced centre.
double WorstGap(const Model& m, const Trace& trace, double body) {
  double gap = INFINITY;
  for (size_t e = 0; e < trace.robot_x.size(); ++e) {
    gap = std::min(gap, SurfaceGap(m.static_obstacles, trace.robot_x[e], trace.robot_y[e], body));
  }
  return gap;
}

int Total(const std::vector<int>& counts) {
  return std::accumulate(counts.begin(), counts.end(), 0);
}

// One robot from `start` to `goal` past an obstacle whose corner is near its straight path.
struct Passage {
  StaticObstacleDef obstacle;
  Vec2 start;
  Vec2 goal;
};

Scenario Past(const Passage& passage, OrcaPolygonLines lines) {
  Scenario s;
  s.obstacles.clear();
  s.task.kind = TaskKind::kNavigation;
  s.robots.radius = 0.5;
  s.robots.starts = {passage.start};
  s.task.goals = {passage.goal};
  s.static_obstacles = {passage.obstacle};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.avoidance.clearance = 0.1;
  s.avoidance.orca.polygon_lines = lines;
  s.iterations = 300;
  return s;
}

TEST(OrcaPolygonLines, Rvo2PassesPolygonsNoWorseThanTheSupportingLine) {
  const StaticObstacleDef square = Polygon({{4, 4}, {6, 4}, {6, 6}, {4, 6}});
  const StaticObstacleDef triangle = Polygon({{3.5, 3.5}, {6.5, 3.5}, {5, 6.1}});
  // Clear of the corners by more than r + c, clear of the apex, and 0.4 from a corner.
  const std::vector<Passage> passages = {{square, {1.5, 6.8}, {8.5, 6.8}},
                                         {triangle, {1.5, 6.8}, {8.5, 6.8}},
                                         {square, {1.5, 7.5}, {8.5, 5.8}}};
  for (size_t k = 0; k < passages.size(); ++k) {
    double gap[2] = {0.0, 0.0};
    double body_gap[2] = {0.0, 0.0};
    int overlaps[2] = {0, 0};
    int arrival[2] = {0, 0};
    for (const OrcaPolygonLines lines : {OrcaPolygonLines::kSupporting, OrcaPolygonLines::kRvo2}) {
      const int v = lines == OrcaPolygonLines::kRvo2 ? 1 : 0;
      const Scenario s = Past(passages[k], lines);
      const Model m = Compile(s, Algorithm::kModified);
      Trace trace;
      const RunSummary run = engine::Run(m, 0, &trace);
      gap[v] = WorstGap(m, trace, 0.0);
      body_gap[v] = WorstGap(m, trace, s.robots.radius);
      overlaps[v] = Total(run.static_overlaps);
      arrival[v] = run.arrival_iteration[0];
    }
    // The centre never inside, the body no deeper in than with the supporting line.
    EXPECT_GE(gap[1], 0.0) << "shape " << k;
    EXPECT_GE(body_gap[1], std::min(body_gap[0], 0.0) - 1e-9) << "shape " << k;
    EXPECT_GE(body_gap[1], 0.0) << "shape " << k;  // here no overlap at all
    EXPECT_LE(overlaps[1], overlaps[0]) << "shape " << k;
    // Both arrive; the edges' lines forbid less near the corners, so the robot passes nearer
    // the polygon and arrives no later.
    EXPECT_GE(arrival[0], 0) << "shape " << k;
    EXPECT_GE(arrival[1], 0) << "shape " << k;
    EXPECT_LE(arrival[1], arrival[0]) << "shape " << k;
    EXPECT_LT(body_gap[1], body_gap[0]) << "shape " << k;
  }
}

// Discs are agents whichever the polygon lines: a world without polygons runs the same.
TEST(OrcaPolygonLines, WorldsWithoutPolygonsRunTheSame) {
  Scenario s;
  s.static_obstacles = {Disc({3, 7}, 0.8), Disc({6, 4}, 1.0)};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.iterations = 400;
  const RunSummary supporting = engine::Run(Compile(s, Algorithm::kModified), 1);
  s.avoidance.orca.polygon_lines = OrcaPolygonLines::kRvo2;
  const RunSummary rvo2 = engine::Run(Compile(s, Algorithm::kModified), 1);
  EXPECT_EQ(supporting.final_objective, rvo2.final_objective);
  EXPECT_EQ(supporting.total_collisions, rvo2.total_collisions);
  EXPECT_EQ(supporting.min_static_gap, rvo2.min_static_gap);
}

// The coverage world of the static-obstacle study with the moving obstacle: no robot centre
// ever inside a shape, and the polygon's lines do change the run.
TEST(OrcaPolygonLines, CoverageCentresStayOut) {
  Scenario s;
  s.static_obstacles = {Disc({3, 7}, 0.8), Disc({9.5, 3}, 1.2),
                        Polygon({{4.6, 4.4}, {4.4, 5.7}, {5.8, 6.1}, {6.2, 4.8}})};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.iterations = 1500;
  const Model supporting = Compile(s, Algorithm::kModified);
  s.avoidance.orca.polygon_lines = OrcaPolygonLines::kRvo2;
  const Model m = Compile(s, Algorithm::kModified);
  bool differs = false;
  for (uint64_t seed = 0; seed < 3; ++seed) {
    Trace trace;
    const RunSummary run = engine::Run(m, seed, &trace);
    EXPECT_GE(WorstGap(m, trace, 0.0), -1e-9) << "seed " << seed;
    differs = differs || run.min_static_gap != engine::Run(supporting, seed).min_static_gap;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace mrcov::engine
