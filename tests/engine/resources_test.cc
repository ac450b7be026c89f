// The memory estimate of a scenario against what compiling and running it allocates, and the
// limits over which a scenario is refused. A program of its own: it replaces the global
// allocation functions (tests/support/allocation_counter.h) to measure the peak heap.

#include "engine/resources.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/run.h"
#include "engine/validate.h"
#include "tests/support/allocation_counter.h"

namespace mrcov::engine {
namespace {

// The estimate is an upper bound on the heap a run takes (model, state, scratch, trace and its
// CSV text), and not above this many times it.
constexpr double kFactor = 3.0;

struct Measured {
  long peak = 0;
  uint64_t estimate = 0;
};

Measured Measure(const Scenario& s, bool trace) {
  Measured m;
  m.estimate = EstimateBytes(s, trace);
  test_support::StartMeasuringPeakBytes();
  {
    const Model model = Compile(s, Algorithm::kModified);
    Trace t;
    engine::Run(model, 7, trace ? &t : nullptr);
    if (trace) {
      const std::string csv = io::TraceToCsv(t);
      EXPECT_FALSE(csv.empty());
    }
  }
  m.peak = test_support::PeakBytes();
  return m;
}

void ExpectWithinFactor(const Scenario& s, bool trace, const char* what) {
  const Measured m = Measure(s, trace);
  EXPECT_GE(static_cast<double>(m.estimate), static_cast<double>(m.peak))
      << what << ": estimate " << FormatBytes(m.estimate) << " below the peak "
      << FormatBytes(static_cast<uint64_t>(m.peak));
  EXPECT_LE(static_cast<double>(m.estimate), kFactor * static_cast<double>(m.peak))
      << what << ": estimate " << FormatBytes(m.estimate) << " above " << kFactor << " x the peak "
      << FormatBytes(static_cast<uint64_t>(m.peak));
}

Scenario Short() {
  Scenario s;
  s.iterations = 20;
  return s;
}

TEST(EstimateBytes, LargeGridWithinTheFactor) {
  Scenario s = Short();
  s.samples.grid_cells = {700, 700};
  ExpectWithinFactor(s, false, "grid 700 x 700");
}

TEST(EstimateBytes, LargeGridOnTheIndexedRouteWithinTheFactor) {
  Scenario s = Short();
  s.samples.grid_cells = {700, 700};
  s.samples.partition = PartitionRoute::kRobotIndex;
  ExpectWithinFactor(s, false, "grid 700 x 700, robot_index");
}

TEST(EstimateBytes, UniformSamplesWithinTheFactor) {
  Scenario s = Short();
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 400000;
  ExpectWithinFactor(s, false, "uniform 4e5");
}

TEST(EstimateBytes, LargeCandidateSetWithinTheFactor) {
  Scenario s = Short();
  s.iterations = 3;
  s.samples.grid_cells = {20, 20};
  s.avoidance.speeds = 200;
  s.avoidance.headings = 1000;
  ExpectWithinFactor(s, false, "2e5 candidates");
}

TEST(EstimateBytes, LongTraceWithinTheFactor) {
  Scenario s;
  s.iterations = 20000;
  s.samples.grid_cells = {10, 10};
  ExpectWithinFactor(s, true, "trace of 20001 rows");
}

// A sweep's model on grid samples keeps its nominal path, computed by its first run with a
// second run's state: 5 robots over 200 000 iterations, 32 MB.
TEST(EstimateBytes, NominalPathWithinTheFactor) {
  Scenario s;
  s.iterations = 200000;
  s.samples.grid_cells = {10, 10};
  const uint64_t path = NominalPathBytes(s);
  ASSERT_GT(path, uint64_t{30} << 20);
  const MemoryEstimate e = EstimateMemory(s, false);
  const uint64_t estimate = e.shared + 2 * e.per_run + path;
  test_support::StartMeasuringPeakBytes();
  {
    Model model = Compile(s, Algorithm::kModified);
    model.nominal_path = std::make_shared<NominalPathCache>();
    engine::Run(model, 7);
  }
  const auto peak = static_cast<double>(test_support::PeakBytes());
  EXPECT_GE(static_cast<double>(estimate), peak);
  EXPECT_LE(static_cast<double>(estimate), kFactor * peak);
  // None is kept beyond its cap, on uniform samples or for navigation.
  s.iterations = 300000;
  EXPECT_EQ(NominalPathBytes(s), 0u);
  s.iterations = 20;
  EXPECT_GT(NominalPathBytes(s), 0u);
  s.samples.kind = SampleKind::kUniform;
  EXPECT_EQ(NominalPathBytes(s), 0u);
}

// Per-robot observations give every robot its own window of every obstacle's positions.
TEST(EstimateBytes, PerRobotObservationWindowsWithinTheFactor) {
  Scenario s = Short();
  s.iterations = 3;
  s.samples.grid_cells = {10, 10};
  s.robots.starts.clear();
  for (int i = 0; i < 400; ++i)
    s.robots.starts.push_back({0.25 + 0.5 * (i % 20), 0.25 + 0.5 * (i / 20)});
  s.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  s.sensing.window = 1000;
  s.sensing.obstacle_observation = ObstacleObservation::kPerRobot;
  ASSERT_FALSE(Validate(s).has_value());
  ExpectWithinFactor(s, false, "400 robots x 1000 observations");
  EXPECT_EQ(EstimateMemory(s, false).dominant, "sensing.window");
}

// A bound or a static polygon of many vertices.
TEST(EstimateBytes, ManyVerticesWithinTheFactor) {
  constexpr int kVertices = 100000;
  std::vector<Vec2> circle;
  for (int v = 0; v < kVertices; ++v) {
    const double a = 2.0 * 3.141592653589793 * v / kVertices;
    circle.push_back({5.0 + 5.0 * std::cos(a), 5.0 + 5.0 * std::sin(a)});
  }
  Scenario bound = Short();
  bound.iterations = 3;
  bound.samples.grid_cells = {10, 10};
  bound.bound = circle;
  bound.obstacles.clear();
  bound.robots.starts = {{4.0, 5.0}, {5.0, 4.0}, {6.0, 5.0}, {5.0, 6.0}, {5.0, 5.0}};
  ASSERT_FALSE(Validate(bound).has_value());
  ExpectWithinFactor(bound, false, "a bound of 1e5 vertices");
  Scenario shape = Short();
  shape.iterations = 3;
  shape.samples.grid_cells = {10, 10};
  StaticObstacleDef polygon;
  polygon.shape = StaticShape::kPolygon;
  for (const Vec2& v : circle)
    polygon.vertices.push_back({5.0 + (v[0] - 5.0) / 10, 5.0 + (v[1] - 5.0) / 10});
  shape.static_obstacles = {polygon};
  ASSERT_FALSE(Validate(shape).has_value());
  ExpectWithinFactor(shape, false, "a static polygon of 1e5 vertices");
}

// Which field the estimate names as the largest part.
TEST(EstimateMemory, NamesTheDominantField) {
  Scenario s;
  s.samples.grid_cells = {20000, 20000};
  EXPECT_EQ(EstimateMemory(s, false).dominant, "samples.grid_cells");
  s = Scenario{};
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 2000000000;
  EXPECT_EQ(EstimateMemory(s, false).dominant, "samples.uniform_count");
  s = Scenario{};
  s.avoidance.speeds = 100000;
  s.avoidance.headings = 100000;
  EXPECT_EQ(EstimateMemory(s, false).dominant, "avoidance.speeds");
  s = Scenario{};
  s.iterations = 2147483647;
  EXPECT_EQ(EstimateMemory(s, true).dominant, "iterations");
}

// The bombs of the reliability battery, refused before anything is allocated, by their field.
TEST(CheckResources, RefusesTheBombsByTheirField) {
  const ResourceLimits limits;
  struct Bomb {
    const char* name;
    void (*change)(Scenario&);
    bool trace;
    const char* path;
  };
  const Bomb bombs[] = {
      {"grid 2e4 x 2e4",
       [](Scenario& s) {
         s.samples.grid_cells = {20000, 20000};
       },
       false, "samples.grid_cells"},
      {"uniform 2e9",
       [](Scenario& s) {
         s.samples.kind = SampleKind::kUniform;
         s.samples.uniform_count = 2000000000;
       },
       false, "samples.uniform_count"},
      {"candidates 1e10",
       [](Scenario& s) {
         s.avoidance.speeds = 100000;
         s.avoidance.headings = 100000;
       },
       false, "avoidance.speeds"},
      {"window 2e9",
       [](Scenario& s) {
         s.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
         s.sensing.window = 2000000000;
       },
       false, "sensing.window"},
      {"iterations 2^31 - 1", [](Scenario& s) { s.iterations = 2147483647; }, true, "iterations"},
  };
  for (const Bomb& b : bombs) {
    Scenario s;
    b.change(s);
    test_support::StartMeasuringPeakBytes();
    const std::optional<Problem> p = CheckResources(s, b.trace, 1, limits);
    EXPECT_LT(test_support::PeakBytes(), 1 << 20) << b.name << ": the check itself allocated";
    ASSERT_TRUE(p.has_value()) << b.name;
    EXPECT_EQ(p->path, b.path) << b.name << ": " << p->expected << ", found " << p->found;
  }
  EXPECT_FALSE(CheckResources(Scenario{}, true, 1, limits).has_value());
}

TEST(CheckResources, MemoryLimitIsTheCallers) {
  Scenario s;
  s.samples.grid_cells = {2000, 2000};  // about 0.4 GiB
  EXPECT_FALSE(CheckResources(s, false, 1, ResourceLimits{}).has_value());
  ResourceLimits tight;
  tight.memory_bytes = uint64_t{100} << 20;
  const std::optional<Problem> p = CheckResources(s, false, 1, tight);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->path, "samples.grid_cells");
  EXPECT_EQ(p->expected,
            "a scenario whose runs fit in the memory limit of 100 MiB (--memory-limit "
            "BYTES|unlimited)");
  s.samples.grid_cells = {20000, 20000};
  ResourceLimits none;
  none.memory_bytes = kUnlimitedMemory;
  EXPECT_FALSE(CheckResources(s, false, 1, none).has_value());
}

// Runs in flight each hold their scratch: uniform samples are per run, so threads count.
TEST(CheckResources, ConcurrentRunsMultiplyTheirScratch) {
  Scenario s;
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 10000000;  // about 1 GiB per run
  EXPECT_FALSE(CheckResources(s, false, 1, ResourceLimits{}).has_value());
  const std::optional<Problem> p = CheckResources(s, false, 8, ResourceLimits{});
  ASSERT_TRUE(p.has_value());
  EXPECT_NE(p->found.find("x 8 runs at once"), std::string::npos) << p->found;
}

// A study's points share their samples: 200 points of one grid are not 200 grids.
TEST(CheckStudyResources, PointsOfTheSameSamplesShareThem) {
  Study study;
  study.algorithms = {Algorithm::kExisting, Algorithm::kModified};
  study.seed_count = 10;
  for (int p = 0; p < 200; ++p) {
    StudyPoint point;
    point.scenario.samples.grid_cells = {2000, 2000};
    point.scenario.avoidance.safety_margin = 1 + p;
    study.points.push_back(point);
  }
  EXPECT_FALSE(CheckStudyResources(study, 2, ResourceLimits{}).has_value());
  // Different grids do not share: the point that tips the sum over is named.
  for (int p = 0; p < 200; ++p) study.points[p].scenario.samples.grid_cells = {2000, 2000 + p};
  const auto found = CheckStudyResources(study, 2, ResourceLimits{});
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(found->point, 0u);
  EXPECT_EQ(found->problem.path, "samples.grid_cells");
}

}  // namespace
}  // namespace mrcov::engine
