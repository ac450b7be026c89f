// The robots' bucket grid in the threat search and the contact check changes the speed only:
// a many-robot run gives the same results, bit for bit, with the grid and with the all-pairs
// loops.

#include <gtest/gtest.h>

#include "engine/rng.h"
#include "engine/run.h"

namespace mrcov::engine {
namespace {

// 120 robots of radius 0.3 scattered over the 10 x 10 bound: they touch each other and are each
// other's threats from the first steps.
Scenario Crowd() {
  Scenario s;
  s.iterations = 60;
  s.robots.radius = 0.3;
  s.avoidance.safety_margin = 2.0;
  s.robots.starts.clear();
  Rng rng(99, Stream::kSamples);
  for (int i = 0; i < 120; ++i) {
    s.robots.starts.push_back({0.5 + 9.0 * rng.Uniform(), 0.5 + 9.0 * rng.Uniform()});
  }
  return s;
}

TEST(NeighbourIndex, OnFromAHundredRobots) {
  EXPECT_TRUE(Compile(Crowd(), Algorithm::kModified).index_neighbours);
  EXPECT_FALSE(Compile(Scenario{}, Algorithm::kModified).index_neighbours);
}

TEST(NeighbourIndex, SameRunWithAndWithoutTheGrid) {
  Model indexed = Compile(Crowd(), Algorithm::kModified);
  Model looped = indexed;
  looped.index_neighbours = false;
  for (uint64_t seed : {1u, 2u}) {
    const RunSummary a = engine::Run(indexed, seed);
    const RunSummary b = engine::Run(looped, seed);
    int contacts = 0;
    for (int c : a.robot_contacts) contacts += c;
    EXPECT_GT(contacts, 0) << "the crowd must touch for the contact check to be exercised";
    EXPECT_EQ(a.robot_contacts, b.robot_contacts) << "seed " << seed;
    EXPECT_EQ(a.collisions, b.collisions) << "seed " << seed;
    EXPECT_EQ(a.path_length, b.path_length) << "seed " << seed;
    EXPECT_EQ(a.min_separation, b.min_separation) << "seed " << seed;
    EXPECT_EQ(a.final_objective, b.final_objective) << "seed " << seed;
  }
}

}  // namespace
}  // namespace mrcov::engine
