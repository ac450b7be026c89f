// The reference scenario's headline results (MODEL.md §5 study 4.2): the baseline
// collides and covers, the VO does not collide. 20 seeds per algorithm, about 40 ms a run.

#include <gtest/gtest.h>

#include "engine/model.h"
#include "engine/run.h"

namespace mrcov::engine {
namespace {

constexpr uint64_t kSeeds = 20;

TEST(ReferenceScenario, ExistingCollidesAndCompletesCoverageOnEverySeed) {
  const Model m = Compile(Scenario{}, Algorithm::kExisting);
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    const RunSummary s = engine::Run(m, seed);
    EXPECT_GE(s.robots_in_collision, 2) << "seed " << seed;
    EXPECT_TRUE(s.coverage_complete) << "seed " << seed;
    EXPECT_LT(s.final_position_error, m.epsilon) << "seed " << seed;
  }
}

// Aggressiveness 0 takes the obstacle's noise away, the only random input of the reference
// scenario, so the 20 seeds run the same trajectory; they are kept because the issue states
// the check over seeds 0..19, and they would differ as soon as any noise is switched on.
TEST(ReferenceScenario, ModifiedWithoutNoiseNeverCollides) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  const Model m = Compile(s, Algorithm::kModified);
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    const RunSummary r = engine::Run(m, seed);
    EXPECT_EQ(r.total_collisions, 0) << "seed " << seed;
  }
}

// Avoidance must not cost the coverage: the VO runs settle on their goals too, once the
// obstacle has left and patrol has ended.
TEST(ReferenceScenario, ModifiedWithoutNoiseCompletesCoverage) {
  Scenario s;
  s.obstacles[0].aggressiveness = 0;
  const RunSummary r = engine::Run(Compile(s, Algorithm::kModified), 0);
  EXPECT_TRUE(r.coverage_complete);
  EXPECT_LT(r.final_position_error, s.coverage.epsilon);
}

}  // namespace
}  // namespace mrcov::engine
