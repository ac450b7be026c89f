// Static obstacles (scenario.static_obstacles) and robots.keep_body_inside: the samples inside
// carry no density, centres (and with the option bodies) never enter them, every avoidance
// method steers around them, and the metrics count the bodies' contacts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/avoidance.h"
#include "engine/model.h"
#include "engine/run.h"
#include "engine/state.h"
#include "engine/static_obstacles.h"
#include "engine/step.h"
#include "tests/support/static_shapes.h"

namespace mrcov::engine {
namespace {

using test::Disc;
using test::Polygon;

// The study's world: two discs and a quadrilateral (clockwise, normalised when compiled) in the
// report's square, one of the discs crossing the wall.
std::vector<StaticObstacleDef> World() {
  return {Disc({3, 7}, 0.8), Disc({9.5, 3}, 1.2),
          Polygon({{4.6, 4.4}, {4.4, 5.7}, {5.8, 6.1}, {6.2, 4.8}})};
}

// Written out here, independently of engine/static_obstacles.cc: strictly inside a disc, or on
// the inner side of every edge of a convex polygon given in either orientation.
bool InsideByHand(const std::vector<StaticObstacleDef>& world, double x, double y) {
  for (const StaticObstacleDef& o : world) {
    if (o.shape == StaticShape::kDisc) {
      if (std::hypot(x - o.centre[0], y - o.centre[1]) < o.radius) return true;
      continue;
    }
    int positive = 0;
    int negative = 0;
    for (size_t v = 0; v < o.vertices.size(); ++v) {
      const Vec2& a = o.vertices[v];
      const Vec2& b = o.vertices[(v + 1) % o.vertices.size()];
      const double cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
      positive += cross > 0 ? 1 : 0;
      negative += cross < 0 ? 1 : 0;
    }
    const int n = static_cast<int>(o.vertices.size());
    if (positive == n || negative == n) return true;
  }
  return false;
}

TEST(StaticObstacles, GridSamplesInsideCarryNoWeight) {
  Scenario plain;
  Scenario s;
  s.static_obstacles = World();
  const Model open = Compile(plain, Algorithm::kModified);
  const Model m = Compile(s, Algorithm::kModified);
  const WeightedSamples& samples = *m.grid_samples;
  ASSERT_EQ(samples.x.size(), open.grid_samples->x.size());
  double expected = 0.0;
  Eigen::Index inside = 0;
  for (Eigen::Index q = 0; q < samples.x.size(); ++q) {
    if (InsideByHand(s.static_obstacles, samples.x[q], samples.y[q])) {
      EXPECT_EQ(samples.weight[q], 0.0) << q;
      ++inside;
    } else {
      EXPECT_EQ(samples.weight[q], open.grid_samples->weight[q]) << q;
      expected += open.grid_samples->weight[q];
    }
  }
  EXPECT_GT(inside, 300);  // the shapes cover about 4 of the 100 square units
  EXPECT_NEAR(samples.weight.sum(), expected, 1e-12 * expected);
}

// Every route partitions the same zero-weight samples: the grid rows' prefix sums and the
// indexed route's tiles are built from them, so the goals agree with the brute force to rounding.
TEST(StaticObstacles, EveryPartitionRouteSeesTheZeroWeights) {
  Scenario s;
  s.static_obstacles = World();
  Eigen::ArrayXd goals[3][2];
  const PartitionRoute routes[] = {PartitionRoute::kBruteForce, PartitionRoute::kGridRows,
                                   PartitionRoute::kRobotIndex};
  for (int r = 0; r < 3; ++r) {
    s.samples.partition = routes[r];
    const Model m = Compile(s, Algorithm::kModified);
    State state = MakeState(m, 1);
    Scratch scratch = MakeScratch(m);
    state.x << 5.0, 3.0, 7.0, 2.0, 8.0;
    state.y << 5.2, 2.0, 7.5, 8.0, 1.0;
    PartitionAndGoals(m, state, scratch);
    goals[r][0] = state.goal_x;
    goals[r][1] = state.goal_y;
  }
  s.static_obstacles.clear();
  s.samples.partition = PartitionRoute::kBruteForce;
  const Model open = Compile(s, Algorithm::kModified);
  State state = MakeState(open, 1);
  Scratch scratch = MakeScratch(open);
  state.x << 5.0, 3.0, 7.0, 2.0, 8.0;
  state.y << 5.2, 2.0, 7.5, 8.0, 1.0;
  PartitionAndGoals(open, state, scratch);
  for (int r = 1; r < 3; ++r) {
    EXPECT_LT((goals[r][0] - goals[0][0]).abs().maxCoeff(), 1e-9) << r;
    EXPECT_LT((goals[r][1] - goals[0][1]).abs().maxCoeff(), 1e-9) << r;
  }
  // The robot beside the polygon has its goal moved by the missing mass.
  EXPECT_GT(std::hypot(goals[0][0][0] - state.goal_x[0], goals[0][1][0] - state.goal_y[0]), 1e-3);
}

TEST(StaticObstacles, UniformAndDriftingSamplesInsideCarryNoWeight) {
  Scenario s;
  s.static_obstacles = World();
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 5000;
  s.density[0].mean_velocity = {0.01, 0.0};
  for (const PartitionRoute route : {PartitionRoute::kBruteForce, PartitionRoute::kRobotIndex}) {
    s.samples.partition = route;
    const Model m = Compile(s, Algorithm::kModified);
    State state = MakeState(m, 7);
    Scratch scratch = MakeScratch(m);
    for (int k = 0; k < 3; ++k) Step(m, state, scratch);
    Eigen::Index inside = 0;
    for (Eigen::Index q = 0; q < m.n_samples; ++q) {
      const bool in = InsideByHand(s.static_obstacles, state.sample_x[q], state.sample_y[q]);
      inside += in ? 1 : 0;
      if (in) {
        EXPECT_EQ(state.sample_weight[q], 0.0) << q;
      } else {
        EXPECT_GT(state.sample_weight[q], 0.0) << q;
      }
    }
    EXPECT_GT(inside, 100);
  }
}

// A density all inside a static obstacle has no mass left: refused when compiled.
TEST(StaticObstacles, DensityWithNoMassLeftIsRefused) {
  Scenario s;
  s.density[0].sigma = {0.1, 0.1};
  s.static_obstacles = {Disc({5, 5}, 4)};
  EXPECT_THROW(Compile(s, Algorithm::kModified), RunError);
  s.static_obstacles = {Disc({5, 5}, 0.2)};
  EXPECT_NO_THROW(Compile(s, Algorithm::kModified));
}

// The smallest over a trace's rows and robots of the centre's gap to the static obstacles minus
// `body`, and of its depth inside the bound minus `body`.
void WorstOfTrace(const Model& m, const Trace& trace, double body, double& static_gap,
                  double& wall_gap) {
  static_gap = INFINITY;
  wall_gap = INFINITY;
  for (size_t e = 0; e < trace.robot_x.size(); ++e) {
    static_gap = std::min(static_gap,
                          SurfaceGap(m.static_obstacles, trace.robot_x[e], trace.robot_y[e], body));
    wall_gap = std::min(wall_gap, DepthInside(m.bound, trace.robot_x[e], trace.robot_y[e]) - body);
  }
}

class EveryMethod : public testing::TestWithParam<AvoidanceMethod> {};

// Long runs of the coverage scenario with the moving obstacle: no robot centre is ever inside
// a static obstacle, whichever method steers.
TEST_P(EveryMethod, CentresNeverEnterStaticObstacles) {
  Scenario s;
  s.static_obstacles = World();
  s.avoidance.method = GetParam();
  s.iterations = 1500;
  const Model m = Compile(s, Algorithm::kModified);
  for (uint64_t seed = 0; seed < 3; ++seed) {
    Trace trace;
    const RunSummary run = engine::Run(m, seed, &trace);
    double static_gap = 0.0;
    double wall_gap = 0.0;
    WorstOfTrace(m, trace, 0.0, static_gap, wall_gap);
    EXPECT_GE(static_gap, -1e-9) << "seed " << seed;
    EXPECT_GE(wall_gap, -1e-9) << "seed " << seed;
    ASSERT_EQ(run.min_static_gap.size(), 5u);
    ASSERT_EQ(run.wall_contacts.size(), 5u);
  }
}

// With robots.keep_body_inside no body overlaps the wall or a static obstacle, and the metrics
// count no contact.
TEST_P(EveryMethod, BodiesStayInsideAndClear) {
  Scenario s;
  s.static_obstacles = World();
  s.avoidance.method = GetParam();
  s.robots.keep_body_inside = true;
  s.robots.starts = {{1.2, 1.4}, {1.4, 2.5}, {2.8, 1.3}, {1.2, 3.6}, {3.7, 2.65}};
  s.iterations = 1000;
  const Model m = Compile(s, Algorithm::kModified);
  for (uint64_t seed = 0; seed < 3; ++seed) {
    Trace trace;
    const RunSummary run = engine::Run(m, seed, &trace);
    double static_gap = 0.0;
    double wall_gap = 0.0;
    WorstOfTrace(m, trace, s.robots.radius, static_gap, wall_gap);
    EXPECT_GE(static_gap, -1e-9) << "seed " << seed;
    EXPECT_GE(wall_gap, -1e-9) << "seed " << seed;
    EXPECT_EQ(run.wall_contacts, std::vector<int>(5, 0)) << "seed " << seed;
    EXPECT_EQ(run.static_overlaps, std::vector<int>(5, 0)) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(StaticObstacles, EveryMethod, testing::ValuesIn(kEveryAvoidanceMethod));

// The metrics count what the trace shows: the report's robots (radius 1, starting 0.2 from the
// walls) have bodies across the wall without the option.
TEST(StaticObstacles, WallContactsCountBodiesAcrossTheEdge) {
  Scenario s;
  s.static_obstacles = World();
  const Model m = Compile(s, Algorithm::kModified);
  Trace trace;
  const RunSummary run = engine::Run(m, 0, &trace);
  std::vector<int> walls(5, 0);
  std::vector<int> overlaps(5, 0);
  for (size_t row = 1; row < trace.iteration.size(); ++row) {
    for (size_t i = 0; i < 5; ++i) {
      const double x = trace.robot_x[row * 5 + i];
      const double y = trace.robot_y[row * 5 + i];
      walls[i] += DepthInside(m.bound, x, y) < 1.0 - 1e-9 ? 1 : 0;
      overlaps[i] += SurfaceGap(m.static_obstacles, x, y, 1.0) < -1e-9 ? 1 : 0;
    }
  }
  EXPECT_EQ(run.wall_contacts, walls);
  EXPECT_EQ(run.static_overlaps, overlaps);
  int total = 0;
  for (int w : walls) total += w;
  EXPECT_GT(total, 0);
}

// A robot heading straight for a wall-like polygon across its way: orca's supporting line keeps
// its body clear (the move's projection acts on centres only), and it goes around or stops.
TEST(StaticObstacles, OrcaRespectsAPolygonHeadOn) {
  Scenario s;
  s.obstacles.clear();
  s.task.kind = TaskKind::kNavigation;
  s.robots.radius = 0.5;
  s.robots.starts = {{2, 5.01}};
  s.task.goals = {{8, 5}};
  s.static_obstacles = {Polygon({{4.5, 2}, {5.5, 2}, {5.5, 8}, {4.5, 8}})};
  s.avoidance.method = AvoidanceMethod::kOptimalReciprocal;
  s.avoidance.clearance = 0.0;
  s.iterations = 200;
  const Model m = Compile(s, Algorithm::kModified);
  Trace trace;
  const RunSummary run = engine::Run(m, 0, &trace);
  double static_gap = 0.0;
  double wall_gap = 0.0;
  WorstOfTrace(m, trace, s.robots.radius, static_gap, wall_gap);
  EXPECT_GE(static_gap, -1e-9);
  EXPECT_EQ(run.static_overlaps, std::vector<int>{0});
  // Without avoidance it runs into the wall and stays there, its centre on the surface: a step
  // as long as the wall is thick (and a thinner wall) does not tunnel through.
  s.avoidance.method = AvoidanceMethod::kNone;
  for (const double thickness : {1.0, 0.3}) {
    s.static_obstacles = {
        Polygon({{4.5, 2}, {4.5 + thickness, 2}, {4.5 + thickness, 8}, {4.5, 8}})};
    const Model straight = Compile(s, Algorithm::kModified);
    Trace blocked_trace;
    const RunSummary blocked = engine::Run(straight, 0, &blocked_trace);
    EXPECT_GT(blocked.static_overlaps[0], 100);
    EXPECT_NEAR(blocked.min_static_gap[0], -0.5, 1e-9);
    for (const double x : blocked_trace.robot_x) EXPECT_LE(x, 4.5 + 1e-9);
  }
}

// apf pushes a robot heading for a static disc, or a polygon, away from its nearest point.
TEST(StaticObstacles, PotentialFieldRepels) {
  for (const StaticObstacleDef& shape :
       {Disc({4.5, 5.5}, 0.5), Polygon({{4, 5.2}, {5, 5.2}, {5, 6}, {4, 6}})}) {
    Scenario s;
    s.obstacles.clear();
    s.task.kind = TaskKind::kNavigation;
    s.robots.radius = 0.5;
    s.robots.starts = {{3, 5}};
    s.task.goals = {{8, 5}};
    s.static_obstacles = {shape};
    s.avoidance.method = AvoidanceMethod::kArtificialPotentialField;
    const Model m = Compile(s, Algorithm::kModified);
    State state = MakeState(m, 0);
    Scratch scratch = MakeScratch(m);
    PartitionAndGoals(m, state, scratch);
    PreferredVelocity(m, state, scratch);
    Avoid(m, state, scratch);
    // The obstacle is up and to the right: the push is down (and back).
    EXPECT_LT(scratch.next_velocity_y[0], scratch.preferred_y[0] - 1e-3);
    EXPECT_LT(scratch.next_velocity_x[0], scratch.preferred_x[0]);
  }
}

// With none of them, the world limits measure nothing and add no fields.
TEST(StaticObstacles, DefaultsMeasureNothingNew) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  EXPECT_FALSE(m.world_limits);
  const RunSummary run = engine::Run(m, 0);
  EXPECT_TRUE(run.wall_contacts.empty());
  EXPECT_TRUE(run.static_overlaps.empty());
  EXPECT_TRUE(run.min_static_gap.empty());
}

TEST(StaticObstacles, NearestSurfacePoints) {
  const StaticObstacles o =
      CompileStaticObstacles({Polygon({{0, 0}, {0, 2}, {2, 2}, {2, 0}})});  // clockwise
  ASSERT_EQ(o.polygons.size(), 1u);
  SurfacePoint p = NearestOnPolygon(o.polygons[0], 3, 3);  // beyond a corner
  EXPECT_DOUBLE_EQ(p.x, 2);
  EXPECT_DOUBLE_EQ(p.y, 2);
  EXPECT_DOUBLE_EQ(p.distance, std::sqrt(2.0));
  p = NearestOnPolygon(o.polygons[0], 1.5, 1);  // inside, nearest the right edge
  EXPECT_DOUBLE_EQ(p.x, 2);
  EXPECT_DOUBLE_EQ(p.y, 1);
  EXPECT_DOUBLE_EQ(p.distance, -0.5);
  EXPECT_DOUBLE_EQ(p.normal_x, 1);
  double x = 1.5;
  double y = 1.0;
  PushOut(o, 0.25, x, y);
  EXPECT_DOUBLE_EQ(x, 2.25);
  EXPECT_DOUBLE_EQ(y, 1.0);
  EXPECT_TRUE(InsideAny(o, 1, 1));
  EXPECT_FALSE(InsideAny(o, 2, 1));  // the surface is not inside
}

}  // namespace
}  // namespace mrcov::engine
