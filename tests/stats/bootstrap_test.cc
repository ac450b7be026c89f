// The bootstrap-t interval of engine/bootstrap: its degenerate cases, its determinism and
// support, its agreement with the normal interval where the normal interval is right, the
// exactness of its binomial sampler, and (the point of it) how often it covers the mean of the
// zero-inflated collision counts the studies measure, against the Student t interval.

#include "engine/bootstrap.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/histogram.h"
#include "engine/rng.h"
#include "engine/statistics.h"

namespace mrcov::engine {
namespace {

constexpr double kConfidence = 0.95;

int64_t TotalCount(const Histogram& histogram) {
  int64_t total = 0;
  for (const auto& [value, count] : histogram) total += count;
  return total;
}

double Mean(const Histogram& histogram) {
  double sum = 0.0;
  for (const auto& [value, count] : histogram) sum += static_cast<double>(value * count);
  return sum / static_cast<double>(TotalCount(histogram));
}

// Sample standard deviation (n - 1).
double StandardDeviation(const Histogram& histogram) {
  const double mean = Mean(histogram);
  double sum_squares = 0.0;
  for (const auto& [value, count] : histogram) {
    const double deviation = static_cast<double>(value) - mean;
    sum_squares += static_cast<double>(count) * deviation * deviation;
  }
  return std::sqrt(sum_squares / static_cast<double>(TotalCount(histogram) - 1));
}

// --- Degenerate samples ---

TEST(BootstrapMeanInterval, EmptySampleHasNoInterval) {
  const Interval interval = BootstrapMeanInterval({}, kConfidence);
  EXPECT_TRUE(std::isnan(interval.low));
  EXPECT_TRUE(std::isnan(interval.high));
}

TEST(BootstrapMeanInterval, OneRunIsAPoint) {
  const Interval interval = BootstrapMeanInterval({{3, 1}}, kConfidence);
  EXPECT_EQ(interval.low, 3.0);
  EXPECT_EQ(interval.high, 3.0);
}

TEST(BootstrapMeanInterval, EqualValuesAreAPoint) {
  for (const Histogram& sample : {Histogram{{5, 2}}, Histogram{{0, 10000}}, Histogram{{7, 50}}}) {
    const Interval interval = BootstrapMeanInterval(sample, kConfidence);
    EXPECT_EQ(interval.low, static_cast<double>(sample.front().first));
    EXPECT_EQ(interval.high, static_cast<double>(sample.front().first));
  }
}

// Two runs, 0 and 1: the resamples are {0, 0}, {0, 1} and {1, 1} with probabilities 1/4, 1/2,
// 1/4, so t* is -inf, 0 or +inf; its 2.5 % and 97.5 % quantiles are infinite and the interval
// is the sample's range.
TEST(BootstrapMeanInterval, TwoRunsSpanBothValues) {
  const Interval interval = BootstrapMeanInterval({{0, 1}, {1, 1}}, kConfidence);
  EXPECT_EQ(interval.low, 0.0);
  EXPECT_EQ(interval.high, 1.0);
}

// No resample, or a confidence outside (0, 1): no interval rather than a made-up one.
TEST(BootstrapMeanInterval, NoResampleOrBadConfidenceHasNoInterval) {
  const Histogram sample = {{0, 5}, {2, 5}};
  EXPECT_TRUE(std::isnan(BootstrapMeanInterval(sample, kConfidence, 0).low));
  EXPECT_TRUE(std::isnan(BootstrapMeanInterval(sample, 0.0).low));
  EXPECT_TRUE(std::isnan(BootstrapMeanInterval(sample, 1.0).high));
}

// Few resamples of the runs 0, 1, 2: all of them of one value (t* infinite) or all equal to the
// sample for some seeds. Over 100 seeds the interval stays finite and within [0, 2].
TEST(BootstrapMeanInterval, FewResamplesStayFinite) {
  const Histogram sample = {{0, 1}, {1, 1}, {2, 1}};
  for (const int resamples : {1, 2, 3}) {
    for (uint64_t seed = 0; seed < 100; ++seed) {
      const Interval interval = BootstrapMeanInterval(sample, kConfidence, resamples, seed);
      EXPECT_LE(0.0, interval.low) << resamples << " resamples, seed " << seed;
      EXPECT_LE(interval.low, interval.high) << resamples << " resamples, seed " << seed;
      EXPECT_LE(interval.high, 2.0) << resamples << " resamples, seed " << seed;
    }
  }
}

// --- Determinism and support ---

// The reference runs of the aggressiveness study at a = 1: total collisions per run of the
// modified algorithm over 10 000 seeds, copied from results[0].total_collisions_histogram of
// results/reference/aggressiveness.json (mrcov commit d412116e868d, seeds 0 to 9999). Embedded
// because that file will be regenerated; this is the population of the coverage simulation.
const Histogram kAggressivenessOne = {{0, 9720}, {1, 103}, {2, 101}, {3, 20}, {4, 24}, {5, 10},
                                      {6, 10},   {7, 5},   {8, 2},   {9, 3},  {10, 1}, {16, 1}};

TEST(BootstrapMeanInterval, SameSeedSameInterval) {
  const Interval first = BootstrapMeanInterval(kAggressivenessOne, kConfidence);
  const Interval second = BootstrapMeanInterval(kAggressivenessOne, kConfidence);
  EXPECT_EQ(first.low, second.low);
  EXPECT_EQ(first.high, second.high);
  const Interval other_seed =
      BootstrapMeanInterval(kAggressivenessOne, kConfidence, kBootstrapResamples, 1);
  EXPECT_TRUE(other_seed.low != first.low || other_seed.high != first.high);
}

// Skewed non-negative samples, down to a lone non-zero run among 200 (most resamples all zero,
// t* = -inf): the interval stays in [min, max] of the sample, and so never below 0.
TEST(BootstrapMeanInterval, StaysWithinTheSampleRange) {
  const std::vector<Histogram> samples = {
      kAggressivenessOne,      {{0, 199}, {1, 1}},          {{0, 190}, {1, 6}, {40, 4}},
      {{0, 3}, {1, 1}},        {{2, 10}, {3, 1}, {100, 1}}, {{-5, 1}, {0, 30}, {1, 2}},
      {{0, 9990}, {1000, 10}},
  };
  for (const Histogram& sample : samples) {
    const Interval interval = BootstrapMeanInterval(sample, kConfidence);
    const double min = static_cast<double>(sample.front().first);
    const double max = static_cast<double>(sample.back().first);
    EXPECT_LE(min, interval.low);
    EXPECT_LE(interval.low, interval.high);
    EXPECT_LE(interval.high, max);
    if (min >= 0) {
      EXPECT_GE(interval.low, 0.0);
    }
  }
}

// A large symmetric sample: counts 10 * C(10, k) of the values k = 0..10 (n = 10 240, mean 5,
// no skew, so t* is nearly standard normal). There the bootstrap-t interval is the normal
// interval mean +- 1.96 sd / sqrt(n) up to the Monte Carlo error of a 2.5 % quantile of 2000
// resamples, about 0.06 standard errors; each end must agree within 0.2 standard errors.
TEST(BootstrapMeanInterval, AgreesWithTheNormalIntervalOnASymmetricSample) {
  Histogram sample;
  int64_t binomial = 1;
  for (int64_t k = 0; k <= 10; ++k) {
    sample.push_back({k, 10 * binomial});
    binomial = binomial * (10 - k) / (k + 1);
  }
  const double mean = Mean(sample);
  const double standard_error =
      StandardDeviation(sample) / std::sqrt(static_cast<double>(TotalCount(sample)));
  const double z = NormalQuantile(0.975);
  const Interval interval = BootstrapMeanInterval(sample, kConfidence);
  EXPECT_NEAR(interval.low, mean - z * standard_error, 0.2 * standard_error);
  EXPECT_NEAR(interval.high, mean + z * standard_error, 0.2 * standard_error);
}

// --- The samplers ---

struct Moments {
  double mean = 0.0;
  double variance = 0.0;  // sample variance (n - 1)
};

Moments BinomialMoments(Rng& rng, int64_t trials, double p, int draws) {
  RunningStats stats;
  for (int i = 0; i < draws; ++i) stats.Add(static_cast<double>(DrawBinomial(rng, trials, p)));
  return {stats.mean(), stats.variance()};
}

// z-tests of 100 000 draws (Rng seed 1, stream kSamples) against the binomial's mean n p and
// variance n p q, at the two-sided level 0.1 % each (|z| < 3.29). The standard error of the
// sample variance is sqrt((mu4 - sigma^4) / draws) with the binomial's central fourth moment
// mu4 = n p q (1 + 3 (n - 2) p q). The cases cover rare successes (the collision shares),
// p = 1/2 and p > 1/2 (the sampler then counts failures).
TEST(DrawBinomial, MeanAndVarianceAreTheBinomials) {
  constexpr int kDraws = 100000;
  constexpr double kCriticalZ = 3.29;
  struct Case {
    int64_t trials;
    double p;
  };
  Rng rng(1, Stream::kSamples);
  for (const Case& c : {Case{10000, 0.028}, Case{10000, 0.0005}, Case{1000, 0.1}, Case{50, 0.5},
                        Case{200, 0.9}, Case{7, 0.3}}) {
    SCOPED_TRACE("trials " + std::to_string(c.trials) + ", p " + std::to_string(c.p));
    const double n = static_cast<double>(c.trials);
    const double pq = c.p * (1.0 - c.p);
    const double variance = n * pq;
    const double fourth_moment = n * pq * (1.0 + 3.0 * (n - 2.0) * pq);
    const Moments drawn = BinomialMoments(rng, c.trials, c.p, kDraws);
    EXPECT_LT(std::abs(drawn.mean - n * c.p) / std::sqrt(variance / kDraws), kCriticalZ);
    const double variance_se = std::sqrt((fourth_moment - variance * variance) / kDraws);
    EXPECT_LT(std::abs(drawn.variance - variance) / variance_se, kCriticalZ);
  }
}

TEST(DrawBinomial, EdgeProbabilities) {
  Rng rng(2, Stream::kSamples);
  EXPECT_EQ(DrawBinomial(rng, 100, 0.0), 0);
  EXPECT_EQ(DrawBinomial(rng, 100, 1.0), 100);
  EXPECT_EQ(DrawBinomial(rng, 0, 0.5), 0);
  EXPECT_EQ(DrawBinomial(rng, 1000000, 1e-300), 0);
}

// The whole distribution of Binomial(8, 0.3), not just two moments: Pearson's chi-square of
// 100 000 draws (Rng seed 3) over the 9 outcomes against the exact probabilities, below the
// 0.1 % critical value of chi-square with 8 degrees of freedom, 26.12.
TEST(DrawBinomial, DistributionIsExact) {
  constexpr int kDraws = 100000;
  constexpr int kTrials = 8;
  constexpr double kP = 0.3;
  Rng rng(3, Stream::kSamples);
  std::vector<int> observed(kTrials + 1, 0);
  for (int i = 0; i < kDraws; ++i) ++observed[DrawBinomial(rng, kTrials, kP)];
  double chi_square = 0.0;
  double choose = 1.0;
  for (int k = 0; k <= kTrials; ++k) {
    const double expected = kDraws * choose * std::pow(kP, k) * std::pow(1 - kP, kTrials - k);
    chi_square += (observed[k] - expected) * (observed[k] - expected) / expected;
    choose = choose * (kTrials - k) / (k + 1);
  }
  EXPECT_LT(chi_square, 26.12);
}

// Every draw lands in one category, and each category's share is its count's share: z-tests
// of the marginal means over 20 000 resamples of n = 10 000 (level 0.1 % each).
TEST(DrawMultinomial, MarginalsAreBinomial) {
  constexpr int kResamples = 20000;
  constexpr int64_t kTrials = 10000;
  Rng rng(4, Stream::kSamples);
  std::vector<int64_t> drawn(kAggressivenessOne.size());
  std::vector<RunningStats> marginals(kAggressivenessOne.size());
  for (int r = 0; r < kResamples; ++r) {
    DrawMultinomial(rng, kTrials, kAggressivenessOne, drawn);
    int64_t total = 0;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      marginals[k].Add(static_cast<double>(drawn[k]));
      total += drawn[k];
    }
    ASSERT_EQ(total, kTrials);
  }
  const double population = static_cast<double>(TotalCount(kAggressivenessOne));
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const double p = static_cast<double>(kAggressivenessOne[k].second) / population;
    const double se = std::sqrt(kTrials * p * (1 - p) / kResamples);
    EXPECT_LT(std::abs(marginals[k].mean() - kTrials * p) / se, 3.29) << "category " << k;
  }
}

// --- Coverage on the studies' zero-inflated counts ---

// A sample of n runs from the population: a multinomial draw of its histogram, the categories
// drawn no time left out.
Histogram DrawSample(Rng& rng, int64_t n, const Histogram& population,
                     std::vector<int64_t>& drawn) {
  DrawMultinomial(rng, n, population, drawn);
  Histogram sample;
  for (std::size_t k = 0; k < population.size(); ++k) {
    if (drawn[k] > 0) sample.push_back({population[k].first, drawn[k]});
  }
  return sample;
}

Interval StudentTInterval(const Histogram& sample) {
  RunningStats stats;
  for (const auto& [value, count] : sample) {
    for (int64_t i = 0; i < count; ++i) stats.Add(static_cast<double>(value));
  }
  return MeanInterval(stats, kConfidence);
}

// How often intervals cover a value, and on which side they miss it.
struct Coverage {
  int covered = 0;
  int below = 0;  // the interval lies below the value
  int above = 0;

  void Add(const Interval& interval, double value) {
    if (interval.high < value) {
      ++below;
    } else if (interval.low > value) {
      ++above;
    } else {
      ++covered;
    }
  }
  double Fraction(int count) const {
    return static_cast<double>(count) / static_cast<double>(covered + below + above);
  }
};

struct Coverages {
  Coverage bootstrap_t;
  Coverage student_t;
};

// Coverage of the population mean by the 95 % intervals of `replications` samples of n runs.
// Samples from Rng(seed, kSamples); each bootstrap-t interval with its default resamples and
// seed, as the report computes it.
Coverages SimulateCoverage(int64_t n, int replications, uint64_t seed) {
  const double population_mean = Mean(kAggressivenessOne);
  Rng rng(seed, Stream::kSamples);
  std::vector<int64_t> drawn(kAggressivenessOne.size());
  Coverages coverages;
  for (int r = 0; r < replications; ++r) {
    const Histogram sample = DrawSample(rng, n, kAggressivenessOne, drawn);
    coverages.bootstrap_t.Add(BootstrapMeanInterval(sample, kConfidence), population_mean);
    coverages.student_t.Add(StudentTInterval(sample), population_mean);
  }
  return coverages;
}

void Record(const std::string& name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("%s = %.4f\n", name.c_str(), value);
}

void Record(const std::string& name, const Coverage& coverage) {
  Record(name + "_coverage", coverage.Fraction(coverage.covered));
  Record(name + "_misses_below", coverage.Fraction(coverage.below));
  Record(name + "_misses_above", coverage.Fraction(coverage.above));
}

// Coverage of the 95 % bootstrap-t interval of samples of n = 10 000 runs (the reference's seed
// count) from the a = 1 population (Rng seed 20240601, stream kSamples). The test: the fraction
// of R = 5000 intervals covering the mean is at least 94 %, a one-sided test at 94 %. Its
// standard error at a true 95 % is sqrt(0.95 * 0.05 / 5000) = 0.31 %, so an interval truly at
// 95 % fails it with probability Phi(-3.24) = 6e-4; at the measured 94.5 % (below), with 0.06.
// Measured at R = 2000 per seed: 94.45 % at seed 20240601, and 94.65, 93.95, 93.65, 94.25,
// 95.20, 94.85, 94.65 % at seeds 1 to 7; over seeds 1 to 12 (R = 24 000, standard error
// 0.15 %) 94.50 %, missing 2.8 % below and 2.7 % above; the BCa interval 94.35 % (2.6 / 3.0 %)
// and Student t 94.50 % (3.9 / 1.6 %) on the same samples. This seed at R = 5000: 94.4 %.
// The coverage at n = 200 and 1000 (R = 2000), for the bootstrap-t and the Student t interval,
// is recorded, not asserted: the t interval's shortfall on these counts (83.5 % and 92.2 %) is
// what the bootstrap is for; the bootstrap-t's 97.8 % at n = 200 comes of an upper end at the
// sample's maximum for the one sample in six with at most 3 of its 200 runs colliding.
TEST(BootstrapCoverage, ZeroInflatedCollisionCounts) {
  constexpr int kReplications = 2000;
  constexpr int kAssertedReplications = 5000;
  constexpr int64_t kAssertedRuns = 10000;
  constexpr uint64_t kSeed = 20240601;
  for (const int64_t n : {int64_t{200}, int64_t{1000}, kAssertedRuns}) {
    const int replications = n == kAssertedRuns ? kAssertedReplications : kReplications;
    const auto start = std::chrono::steady_clock::now();
    const Coverages coverages = SimulateCoverage(n, replications, kSeed);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string suffix = "_n" + std::to_string(n);
    Record("bootstrap_t" + suffix, coverages.bootstrap_t);
    Record("t" + suffix, coverages.student_t);
    Record("seconds" + suffix, seconds);
    if (n == kAssertedRuns) {
      EXPECT_GE(coverages.bootstrap_t.Fraction(coverages.bootstrap_t.covered), 0.94);
    }
  }
}

// How long the report's intervals take: one bootstrap-t interval of the a = 1 histogram (n = 10
// 000, 2000 resamples), timed over 20 calls and recorded.
TEST(BootstrapCoverage, TimeOfOneInterval) {
  constexpr int kCalls = 20;
  const auto start = std::chrono::steady_clock::now();
  double sink = 0.0;
  for (int i = 0; i < kCalls; ++i)
    sink += BootstrapMeanInterval(kAggressivenessOne, kConfidence).high;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Record("milliseconds_per_interval", 1000.0 * seconds / kCalls);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace mrcov::engine
