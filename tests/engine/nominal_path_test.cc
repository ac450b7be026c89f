// The nominal path and the repeated partition: a run that takes partitions from them gives the
// run that computes every partition, bit for bit.

#include "engine/nominal_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/model.h"
#include "engine/run.h"
#include "engine/state.h"
#include "engine/step.h"

namespace mrcov::engine {
namespace {

void ExpectSameRun(const RunSummary& a, const RunSummary& b, const Trace& ta, const Trace& tb) {
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.robot_contacts, b.robot_contacts);
  EXPECT_EQ(a.min_separation, b.min_separation);
  EXPECT_EQ(a.path_length, b.path_length);
  EXPECT_EQ(a.final_position_error, b.final_position_error);
  EXPECT_EQ(a.final_objective, b.final_objective);
  EXPECT_EQ(a.completion_iteration, b.completion_iteration);
  EXPECT_EQ(ta.robot_x, tb.robot_x);
  EXPECT_EQ(ta.robot_y, tb.robot_y);
  EXPECT_EQ(ta.goal_x, tb.goal_x);
  EXPECT_EQ(ta.goal_y, tb.goal_y);
  EXPECT_EQ(ta.objective, tb.objective);
  EXPECT_EQ(ta.position_error, tb.position_error);
}

TEST(NominalPath, RunsTakingItsPartitionsEqualRunsComputingThem) {
  Scenario s;
  s.obstacles[0].aggressiveness = 5;
  for (Algorithm algorithm : {Algorithm::kExisting, Algorithm::kModified}) {
    const Model alone = Compile(s, algorithm);
    Model shared = alone;
    ASSERT_TRUE(NominalPathApplies(shared));
    shared.nominal_path = std::make_shared<NominalPathCache>();
    for (uint64_t seed : {0u, 1u, 17u}) {
      Trace ta, tb;
      const RunSummary a = engine::Run(alone, seed, &ta);
      const RunSummary b = engine::Run(shared, seed, &tb);
      ExpectSameRun(a, b, ta, tb);
      // Without a trace H is computed at k = K alone: the same final value.
      EXPECT_EQ(engine::Run(shared, seed).final_objective, a.final_objective);
    }
  }
}

TEST(NominalPath, IsTheRunWithoutAvoidance) {
  const Model modified = Compile(Scenario{}, Algorithm::kModified);
  const NominalPath path = ComputeNominalPath(modified);
  ASSERT_EQ(path.x.cols(), modified.iterations + 1);
  // The existing algorithm has no patrol either, so its nominal path is its run.
  const Model existing = Compile(Scenario{}, Algorithm::kExisting);
  const NominalPath lloyd = ComputeNominalPath(existing);
  Trace t;
  engine::Run(existing, 3, &t);
  for (Eigen::Index k = 0; k <= existing.iterations; ++k) {
    for (Eigen::Index i = 0; i < existing.n_robots; ++i) {
      ASSERT_EQ(lloyd.x(i, k), t.robot_x[static_cast<size_t>(k * existing.n_robots + i)]);
      ASSERT_EQ(lloyd.goal_y(i, k), t.goal_y[static_cast<size_t>(k * existing.n_robots + i)]);
    }
  }
  // Patrol makes the modified algorithm's path another one.
  EXPECT_FALSE((path.x == lloyd.x).all());
}

TEST(NominalPath, AppliesToGridSamplesOnly) {
  Scenario s;
  EXPECT_TRUE(NominalPathApplies(Compile(s, Algorithm::kModified)));
  s.samples.kind = SampleKind::kUniform;
  EXPECT_FALSE(NominalPathApplies(Compile(s, Algorithm::kModified)));
}

// Noisy coverage starts give each seed a path of its own: no shared path.
TEST(NominalPath, NotWithNoisyStarts) {
  Scenario s;
  s.task.start_noise = 0.1;
  EXPECT_FALSE(NominalPathApplies(Compile(s, Algorithm::kExisting)));
}

TEST(NominalPathCache, ComputesOnceAndAgainAfterRelease) {
  const Model m = Compile(Scenario{}, Algorithm::kExisting);
  NominalPathCache cache;
  const std::shared_ptr<const NominalPath> a = cache.Get(m);
  EXPECT_EQ(cache.Get(m), a);
  cache.Release();
  const std::shared_ptr<const NominalPath> b = cache.Get(m);
  EXPECT_NE(b, nullptr);
  EXPECT_TRUE((b->x == a->x).all());  // the released one lives on with its holders
}

// A step at the last partition's positions repeats it; a step anywhere else, even one rounding
// away, partitions anew: both as a fresh state computes them.
TEST(RepeatedPartition, OnlyAtTheSamePositionsBitForBit) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  State state = MakeState(m, 0);
  Scratch scratch = MakeScratch(m);
  auto fresh = [&](const State& at) {
    State other = MakeState(m, 0);
    other.x = at.x;
    other.y = at.y;
    other.k = at.k;
    Scratch s2 = MakeScratch(m);
    PartitionAndGoals(m, other, s2);
    return other;
  };
  PartitionAndGoals(m, state, scratch);
  state.goal_x.setConstant(-1);  // whatever the goals were, the partition sets them
  PartitionAndGoals(m, state, scratch);
  State reference = fresh(state);
  EXPECT_TRUE((state.goal_x == reference.goal_x).all());
  EXPECT_EQ(state.objective, reference.objective);
  state.x[2] = std::nextafter(state.x[2], 100.0);
  PartitionAndGoals(m, state, scratch);
  reference = fresh(state);
  EXPECT_TRUE((state.goal_x == reference.goal_x).all());
  EXPECT_TRUE((state.goal_y == reference.goal_y).all());
  EXPECT_EQ(state.position_error, reference.position_error);
  EXPECT_EQ(state.objective, reference.objective);
}

}  // namespace
}  // namespace mrcov::engine
