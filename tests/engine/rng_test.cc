// The random-number generator: reference values, stream derivation and the uniform and
// normal transforms.

#include "engine/rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace mrcov::engine {
namespace {

std::vector<uint64_t> Sequence(Rng rng, int n) {
  std::vector<uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.Next());
  return out;
}

// Reference outputs of SplitMix64 from state 0 (Vigna's splitmix64.c).
TEST(SplitMix64, MatchesReferenceValues) {
  uint64_t state = 0;
  EXPECT_EQ(SplitMix64(state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64(state), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(SplitMix64(state), 0x06C45D188009454FULL);
}

// xoshiro256** written from Blackman and Vigna's reference code.
struct ReferenceXoshiro {
  std::array<uint64_t, 4> s;
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t Next() {
    const uint64_t result = Rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = Rotl(s[3], 45);
    return result;
  }
};

TEST(Rng, ReferenceXoshiroKnownAnswer) {
  // The reference implementation from state {1, 2, 3, 4}: checks the checker.
  ReferenceXoshiro r{{1, 2, 3, 4}};
  EXPECT_EQ(r.Next(), 11520ULL);
  EXPECT_EQ(r.Next(), 0ULL);
  EXPECT_EQ(r.Next(), 1509978240ULL);
  EXPECT_EQ(r.Next(), 1215971899390074240ULL);
}

// The documented scheme: state filled by SplitMix64 from HashWords({run seed, stream}), then
// xoshiro256**. A later sweep relies on exactly this to rerun a job alone.
TEST(Rng, IsXoshiroSeededByTheDocumentedScheme) {
  for (uint64_t seed : {0ULL, 1ULL, 12345ULL, ~0ULL}) {
    for (Stream stream : {Stream::kObstacleMotion, Stream::kSensing, Stream::kSamples}) {
      uint64_t state = HashWords({seed, static_cast<uint64_t>(stream)});
      ReferenceXoshiro reference{};
      for (uint64_t& word : reference.s) word = SplitMix64(state);
      Rng rng(seed, stream);
      for (int i = 0; i < 100; ++i) ASSERT_EQ(rng.Next(), reference.Next()) << "draw " << i;
    }
  }
}

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
  EXPECT_EQ(Sequence(Rng(7, Stream::kSensing), 1000), Sequence(Rng(7, Stream::kSensing), 1000));
  // A copy continues exactly like the original.
  Rng a(3, Stream::kObstacleMotion);
  a.Next();
  Rng b = a;
  EXPECT_EQ(Sequence(a, 100), Sequence(b, 100));
}

// Different streams of one seed, and one stream of different seeds, share no value at the same
// position in 1000 draws (a coincidence has probability 1000 / 2^64).
TEST(Rng, DifferentStreamsAndSeedsDiffer) {
  const std::vector<std::vector<uint64_t>> sequences = {
      Sequence(Rng(7, Stream::kObstacleMotion), 1000), Sequence(Rng(7, Stream::kSensing), 1000),
      Sequence(Rng(7, Stream::kSamples), 1000), Sequence(Rng(8, Stream::kObstacleMotion), 1000),
      Sequence(Rng(0, Stream::kObstacleMotion), 1000)};
  for (size_t a = 0; a < sequences.size(); ++a) {
    for (size_t b = a + 1; b < sequences.size(); ++b) {
      int equal = 0;
      for (size_t i = 0; i < 1000; ++i) equal += sequences[a][i] == sequences[b][i];
      EXPECT_EQ(equal, 0) << "sequences " << a << " and " << b;
    }
  }
}

TEST(DeriveRunSeed, IsDeterministicAndSeparatesItsInputs) {
  EXPECT_EQ(DeriveRunSeed(1, 2, 3, 4), DeriveRunSeed(1, 2, 3, 4));
  std::set<uint64_t> seeds;
  for (uint64_t study = 0; study < 3; ++study) {
    for (uint64_t point = 0; point < 5; ++point) {
      for (uint64_t algorithm = 0; algorithm < 2; ++algorithm) {
        for (uint64_t index = 0; index < 20; ++index) {
          seeds.insert(DeriveRunSeed(study, point, algorithm, index));
        }
      }
    }
  }
  EXPECT_EQ(seeds.size(), 3u * 5 * 2 * 20);
  // Swapping two inputs gives another seed: the hash is not symmetric.
  EXPECT_NE(DeriveRunSeed(0, 1, 0, 2), DeriveRunSeed(0, 2, 0, 1));
}

// 10^6 uniforms: all in [0, 1); mean within 4 standard errors of 1/2 (SE = sqrt(1/12 / n)) and
// variance within 4 standard errors of 1/12 (SE = sqrt(1/180 / n), from the fourth central
// moment 1/80); a correct generator fails either with probability about 1e-4.
TEST(Rng, UniformIsInUnitIntervalWithUniformMoments) {
  constexpr int kN = 1000000;
  Rng rng(11, Stream::kSamples);
  double sum = 0, sum2 = 0;
  double lo = 1, hi = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
    sum2 += (u - 0.5) * (u - 0.5);
  }
  EXPECT_NEAR(sum / kN, 0.5, 4 * std::sqrt(1.0 / 12 / kN));
  EXPECT_NEAR(sum2 / kN, 1.0 / 12, 4 * std::sqrt(1.0 / 180 / kN));
  // Both ends are reached: P(min > 1e-5) = (1 - 1e-5)^n = e^-10, likewise for the maximum.
  EXPECT_LT(lo, 1e-5);
  EXPECT_GT(hi, 1 - 1e-5);
}

// The top 53 bits, scaled by 2^-53: the largest output is the largest double below 1.
TEST(Rng, UniformIsTheTop53Bits) {
  Rng a(5, Stream::kSensing);
  Rng b(5, Stream::kSensing);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.Uniform(), static_cast<double>(b.Next() >> 11) / 9007199254740992.0);
  }
}

// 10^6 normals: mean within 4 SE of 0 (SE = 1/sqrt(n)), variance within 4 SE of 1
// (SE = sqrt(2/n)), and the fraction beyond 2 within 4 binomial SE of 2 (1 - Phi(2)) =
// 0.0455: about 2e-4 chance of a false failure in all.
TEST(Rng, NormalHasStandardMomentsAndTails) {
  constexpr int kN = 1000000;
  Rng rng(13, Stream::kObstacleMotion);
  double sum = 0, sum2 = 0;
  int beyond_two = 0;
  for (int i = 0; i < kN; ++i) {
    const double z = rng.Normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    beyond_two += std::abs(z) > 2;
  }
  const double mean = sum / kN;
  EXPECT_NEAR(mean, 0.0, 4 / std::sqrt(kN));
  EXPECT_NEAR(sum2 / kN - mean * mean, 1.0, 4 * std::sqrt(2.0 / kN));
  const double p = std::erfc(2 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(beyond_two) / kN, p, 4 * std::sqrt(p * (1 - p) / kN));
}

// Box-Muller pairs: consecutive normals are independent, so their products average to zero
// (within 4 SE = 4 / sqrt(n)).
TEST(Rng, ConsecutiveNormalsAreUncorrelated) {
  constexpr int kN = 500000;
  Rng rng(17, Stream::kSensing);
  double previous = rng.Normal();
  double sum = 0;
  for (int i = 0; i < kN; ++i) {
    const double z = rng.Normal();
    sum += previous * z;
    previous = z;
  }
  EXPECT_NEAR(sum / kN, 0.0, 4 / std::sqrt(kN));
}

}  // namespace
}  // namespace mrcov::engine
