// Determinism: the same scenario and seed give a byte-identical trace, in process and from the
// mrcov binary.

#include <gtest/gtest.h>

#include "engine/io/trace_csv.h"
#include "engine/model.h"
#include "engine/run.h"
#include "tests/cli/process.h"

namespace mrcov::engine {
namespace {

std::string TraceCsv(const Model& m, uint64_t seed) {
  Trace t;
  engine::Run(m, seed, &t);
  return io::TraceToCsv(t);
}

// Every source of randomness switched on: noisy obstacle, noisy sensing, uniform samples.
Scenario AllNoise() {
  Scenario s;
  s.obstacles[0].aggressiveness = 5;
  s.sensing.position_noise = 0.05;
  s.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  s.samples.kind = SampleKind::kUniform;
  s.samples.uniform_count = 3000;
  s.iterations = 250;
  return s;
}

TEST(Determinism, SameSeedGivesByteIdenticalTrace) {
  for (Algorithm a : {Algorithm::kExisting, Algorithm::kModified}) {
    const Model m = Compile(Scenario{}, a);
    const std::string first = TraceCsv(m, 7);
    EXPECT_EQ(first, TraceCsv(m, 7)) << AlgorithmName(a);
    // The seed matters (aggressiveness 1), so the equality above is not trivial.
    EXPECT_NE(first, TraceCsv(m, 8)) << AlgorithmName(a);
  }
}

TEST(Determinism, SameSeedGivesByteIdenticalTraceWithEveryNoiseSource) {
  const Model m = Compile(AllNoise(), Algorithm::kModified);
  const std::string first = TraceCsv(m, 3);
  EXPECT_EQ(first, TraceCsv(m, 3));
  EXPECT_NE(first, TraceCsv(m, 4));
}

// A model compiled twice from the same scenario runs identically: nothing in Compile depends on
// anything but the scenario.
TEST(Determinism, RecompiledModelGivesTheSameTrace) {
  const std::string a = TraceCsv(Compile(AllNoise(), Algorithm::kModified), 11);
  const std::string b = TraceCsv(Compile(AllNoise(), Algorithm::kModified), 11);
  EXPECT_EQ(a, b);
}

// A run does not depend on what ran before it in the process (no hidden state).
TEST(Determinism, RunIsIndependentOfEarlierRuns) {
  const Model m = Compile(Scenario{}, Algorithm::kModified);
  const std::string alone = TraceCsv(m, 5);
  for (uint64_t seed = 0; seed < 3; ++seed) engine::Run(m, seed);
  engine::Run(Compile(AllNoise(), Algorithm::kExisting), 1);
  EXPECT_EQ(TraceCsv(m, 5), alone);
}

TEST(Determinism, BinaryWritesByteIdenticalTraces) {
  const test::fs::path dir = test::TestDirectory();
  const std::string a = (dir / "a.csv").string();
  const std::string b = (dir / "b.csv").string();
  const std::string c = (dir / "c.csv").string();
  ASSERT_EQ(test::RunMrcov({"run", "--seed", "9", "--trace", a}, dir).exit_code, 0);
  ASSERT_EQ(test::RunMrcov({"run", "--seed", "9", "--trace", b}, dir).exit_code, 0);
  ASSERT_EQ(test::RunMrcov({"run", "--seed", "10", "--trace", c}, dir).exit_code, 0);
  const std::string first = test::ReadText(a);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first, test::ReadText(b));
  EXPECT_NE(first, test::ReadText(c));
}

}  // namespace
}  // namespace mrcov::engine
