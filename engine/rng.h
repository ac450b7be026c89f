#pragma once
// The one random-number generator of mrcov and how its streams are derived.
//
// A run's randomness is a pure function of a 64-bit run seed. Each purpose inside a run has its
// own stream (obstacle motion, sensing, samples), so switching one source of noise on does not
// shift the others, and no stream depends on the algorithm or on what the robots do. A sweep
// derives the run seed from (study seed, seed index) with DeriveCommonRunSeed (common random
// numbers: every algorithm and grid point of a study meets the same noise at one seed index),
// or, for a study that asks for independent streams, from (study seed, point, algorithm, seed
// index) with DeriveRunSeed. Either way any job can be rerun alone with `mrcov run --seed`. The
// bootstrap of the statistics (engine/bootstrap.h) draws from a stream of its own, kBootstrap.
//
// Generator: xoshiro256** (Blackman and Vigna), state filled by SplitMix64 from
// (run seed, stream). Transforms are our own, not the standard library's, whose distributions
// differ between implementations.

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>

namespace mrcov::engine {

enum class Stream : uint64_t {
  kObstacleMotion = 1,
  kSensing = 2,
  kSamples = 3,
  kBootstrap = 4,
  kTask = 5,              // navigation: the noise on starts and goals
  kPreferredJitter = 6,   // navigation: the jitter of the preferred velocities
  kRobotObservation = 7,  // one robot's observation of another (CounterNormal)
  // An observation of an obstacle: per robot, or the shared one's velocity noise (CounterNormal).
  kObstacleObservation = 8,
};

// SplitMix64 (Steele, Lea and Flood): a bijective mixer, good for seeding.
inline uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Hash of a sequence of words: each word is folded in through SplitMix64, so different
// sequences give unrelated seeds.
inline uint64_t HashWords(std::initializer_list<uint64_t> words) {
  uint64_t state = 0x6D72636F76ULL;  // "mrcov"
  uint64_t h = 0;
  for (uint64_t w : words) {
    state ^= w + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h = SplitMix64(state);
  }
  return h;
}

inline uint64_t DeriveCommonRunSeed(uint64_t study_seed, uint64_t seed_index) {
  return HashWords({study_seed, seed_index});
}

inline uint64_t DeriveRunSeed(uint64_t study_seed, uint64_t point, uint64_t algorithm,
                              uint64_t seed_index) {
  return HashWords({study_seed, point, algorithm, seed_index});
}

// A standard normal that is a pure function of its words (a counter-based stream): for noise
// indexed by (seed, stream, iteration, observer, observed, component), the same whatever
// order the draws are made in. Box-Muller on two uniforms hashed from the words.
inline double CounterNormal(uint64_t seed, Stream stream, uint64_t a, uint64_t b, uint64_t c,
                            uint64_t component) {
  uint64_t state = HashWords({seed, static_cast<uint64_t>(stream), a, b, c, component});
  const double u1 = static_cast<double>((SplitMix64(state) >> 11) + 1) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(SplitMix64(state) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

class Rng {
 public:
  Rng() : Rng(0, Stream::kObstacleMotion) {}
  Rng(uint64_t run_seed, Stream stream) {
    uint64_t state = HashWords({run_seed, static_cast<uint64_t>(stream)});
    for (uint64_t& word : s_) word = SplitMix64(state);
  }

  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  // Standard normal by Box-Muller; both values of a pair are used.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]: the logarithm stays finite
    const double u2 = Uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Obstacle o's own motion stream. Obstacle 0 draws from the run's obstacle stream, as the one
// obstacle of the report always has; every other obstacle from a stream keyed by its index, so
// adding an obstacle, or one leaving the bound, leaves the others' noise as it was.
inline Rng ObstacleRng(uint64_t run_seed, uint64_t obstacle) {
  if (obstacle == 0) return Rng(run_seed, Stream::kObstacleMotion);
  const uint64_t key =
      HashWords({run_seed, static_cast<uint64_t>(Stream::kObstacleMotion), obstacle});
  return Rng(key, Stream::kObstacleMotion);
}

}  // namespace mrcov::engine
