// engine::Step allocates nothing (STYLE.md: no allocation after set-up). A counter
// (tests/support/allocation_counter.h) armed around the steps of whole runs, on the reference
// model and on variants that exercise every optional path, must stay at zero.

#include <gtest/gtest.h>

#include <string>

#include "engine/model.h"
#include "engine/scenario.h"
#include "engine/state.h"
#include "engine/step.h"
#include "tests/support/allocation_counter.h"

namespace mrcov::engine {
namespace {

// Allocations made by the K steps of one run (set-up excluded).
long StepAllocations(const Scenario& scenario, Algorithm algorithm, bool with_profile) {
  const Model model = Compile(scenario, algorithm);
  State state = MakeState(model, 12345);
  Scratch scratch = MakeScratch(model);
  PartitionAndGoals(model, state, scratch);
  StageProfile profile;
  test_support::StartCountingAllocations();
  for (int k = 0; k < model.iterations; ++k) {
    Step(model, state, scratch, with_profile ? &profile : nullptr);
  }
  return test_support::StopCountingAllocations();
}

TEST(StepAllocation, CountingAllocatorSeesAllocations) {
  test_support::StartCountingAllocations();
  Eigen::ArrayXd* array = new Eigen::ArrayXd(100);  // operator new, then Eigen's malloc
  EXPECT_EQ(test_support::StopCountingAllocations(), 2);
  delete array;
}

struct Variant {
  std::string name;
  Scenario scenario;
};

std::vector<Variant> Variants() {
  std::vector<Variant> variants;
  variants.push_back({"reference", Scenario{}});
  Scenario uniform;
  uniform.samples.kind = SampleKind::kUniform;
  uniform.samples.uniform_count = 3000;
  variants.push_back({"uniform samples", uniform});
  Scenario drifting;
  drifting.density[0].mean_velocity = {0.01, -0.005};
  variants.push_back({"drifting density", drifting});
  Scenario noisy;
  noisy.sensing.position_noise = 0.05;
  noisy.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  noisy.obstacles[0].aggressiveness = 9.0;
  variants.push_back({"noisy sensing, least squares", noisy});
  Scenario crowded;
  ObstacleDef second;
  second.start = {9.0, 6.0};
  second.velocity = {-0.04, 0.01};
  crowded.obstacles.push_back(second);
  crowded.robots.starts.clear();
  for (int i = 0; i < 50; ++i) {
    crowded.robots.starts.push_back({0.1 + 0.19 * (i % 10), 0.1 + 0.19 * (i / 10)});
  }
  crowded.iterations = 100;
  variants.push_back({"two obstacles, 50 robots", crowded});
  // Obstacles that avoid the robots themselves (their ORCA lines and nearest robots).
  Scenario reactive = crowded;
  reactive.obstacles[0].responsibility = 1.0;
  reactive.obstacles[1].responsibility = 0.5;
  reactive.obstacles[1].motion = ObstacleMotion::kRandomWalk;
  variants.push_back({"two reactive obstacles, 50 robots", reactive});
  Scenario many;
  many.robots.radius = 0.3;
  many.robots.starts.clear();
  for (int i = 0; i < 120; ++i) {
    many.robots.starts.push_back({0.1 + 0.8 * (i % 12), 0.1 + 0.9 * (i / 12)});
  }
  many.iterations = 30;
  variants.push_back({"120 robots: the robots' bucket grid", many});
  for (const AvoidanceMethod method :
       {AvoidanceMethod::kVelocityObstacle, AvoidanceMethod::kArtificialPotentialField}) {
    Scenario capped = many;
    capped.avoidance.method = method;
    capped.avoidance.max_neighbors = 4;
    variants.push_back({"120 robots, the 4 nearest", capped});
  }
  // The reference takes the indexed partition; the other two routes.
  Scenario brute;
  brute.samples.partition = PartitionRoute::kBruteForce;
  variants.push_back({"brute-force partition", brute});
  Scenario walk;
  walk.samples.grid_cells = {400, 400};
  walk.samples.partition = PartitionRoute::kGridRows;
  walk.iterations = 60;
  variants.push_back({"grid-row partition", walk});
  for (const AvoidanceMethod method :
       {AvoidanceMethod::kVelocityObstacle, AvoidanceMethod::kOptimalReciprocal,
        AvoidanceMethod::kArtificialPotentialField}) {
    Scenario world;
    world.avoidance.method = method;
    world.samples.kind = SampleKind::kUniform;
    world.samples.uniform_count = 3000;
    world.density[0].mean_velocity = {0.01, 0.0};
    world.robots.keep_body_inside = true;
    world.robots.starts = {{1.2, 1.4}, {1.4, 2.5}, {2.8, 1.3}, {1.2, 3.6}, {3.7, 2.65}};
    StaticObstacleDef polygon;
    polygon.shape = StaticShape::kPolygon;
    polygon.vertices = {{4, 4}, {6, 4}, {6, 6}, {4, 6}};
    StaticObstacleDef disc;
    disc.centre = {3, 7};
    disc.radius = 0.8;
    world.static_obstacles = {disc, polygon};
    variants.push_back({"static obstacles, bodies kept inside", world});
    if (method == AvoidanceMethod::kOptimalReciprocal) {
      // One line per polygon edge rather than one per polygon.
      world.avoidance.orca.polygon_lines = OrcaPolygonLines::kRvo2;
      variants.push_back({"static obstacles, orca's rvo2 polygon lines", world});
    }
  }
  return variants;
}

TEST(StepAllocation, StepAllocatesNothing) {
  for (const Variant& variant : Variants()) {
    for (Algorithm algorithm : {Algorithm::kExisting, Algorithm::kModified}) {
      for (bool with_profile : {false, true}) {
        EXPECT_EQ(StepAllocations(variant.scenario, algorithm, with_profile), 0)
            << variant.name << ", " << AlgorithmName(algorithm)
            << (with_profile ? ", with profile" : "");
      }
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
