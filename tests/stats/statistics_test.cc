// The streaming statistics of engine/statistics against a two-pass computation over the same
// values, and the quantiles and intervals against references computed to 40 digits with mpmath
// (python3, mpmath 1.3.0; the script is in each comment) and against the binomial identities
// that define them.

#include "engine/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/rng.h"
#include "tests/stats/two_pass.h"

namespace mrcov::engine {
namespace {

using test::TwoPass;
using test::TwoPassReference;

RunningStats Stream(const std::vector<double>& values) {
  RunningStats s;
  for (double v : values) s.Add(v);
  return s;
}

// Agreement to 1e-12: the mean relative to the data's magnitude, the standard deviation
// relative to itself, the rest exactly.
void ExpectMatches(const RunningStats& s, const TwoPass& r) {
  constexpr double kRelative = 1e-12;
  EXPECT_EQ(s.count(), r.count);
  EXPECT_NEAR(s.mean(), r.mean, kRelative * r.scale);
  EXPECT_NEAR(s.standard_deviation(), r.sd, kRelative * r.sd);
  EXPECT_NEAR(s.variance(), r.sd * r.sd, 2 * kRelative * r.sd * r.sd);
  EXPECT_NEAR(s.standard_error(), r.sd / std::sqrt(static_cast<double>(r.count)), kRelative * r.sd);
  EXPECT_EQ(s.min(), r.min);
  EXPECT_EQ(s.max(), r.max);
  EXPECT_EQ(s.nonzero(), r.nonzero);
}

std::vector<double> NormalValues(uint64_t seed, size_t n, double offset, double sd) {
  Rng rng(seed, Stream::kSamples);
  std::vector<double> values(n);
  for (double& v : values) v = offset + sd * rng.Normal();
  return values;
}

TEST(RunningStatsTest, EmptyAndSingleValue) {
  RunningStats empty;
  EXPECT_EQ(empty.count(), 0);
  EXPECT_EQ(empty.variance(), 0.0);
  EXPECT_EQ(empty.standard_deviation(), 0.0);
  EXPECT_EQ(empty.standard_error(), 0.0);
  EXPECT_EQ(empty.nonzero(), 0);

  RunningStats one;
  one.Add(-2.5);
  EXPECT_EQ(one.count(), 1);
  EXPECT_EQ(one.mean(), -2.5);
  EXPECT_EQ(one.variance(), 0.0);
  EXPECT_EQ(one.min(), -2.5);
  EXPECT_EQ(one.max(), -2.5);
  EXPECT_EQ(one.nonzero(), 1);
}

TEST(RunningStatsTest, ConstantValuesHaveZeroSpread) {
  const RunningStats s = Stream(std::vector<double>(100, 0.1));
  EXPECT_EQ(s.mean(), 0.1);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.min(), 0.1);
  EXPECT_EQ(s.max(), 0.1);
}

TEST(RunningStatsTest, MatchesTwoPassOnNoise) {
  const std::vector<double> values = NormalValues(1, 1000, 3.0, 2.0);
  ExpectMatches(Stream(values), TwoPassReference(values));
}

TEST(RunningStatsTest, MatchesTwoPassOnCountsWithZeros) {
  // Collision counts: small integers, most of them zero.
  Rng rng(2, Stream::kSamples);
  std::vector<double> values(5000);
  for (double& v : values) {
    const double u = rng.Uniform();
    v = u < 0.7 ? 0.0 : std::floor(40.0 * (u - 0.7));
  }
  const TwoPass r = TwoPassReference(values);
  ASSERT_GT(r.nonzero, 0);
  ASSERT_LT(r.nonzero, r.count);
  ExpectMatches(Stream(values), r);
}

TEST(RunningStatsTest, MatchesTwoPassWithLargeOffset) {
  // 1e9 + N(0, 1): the textbook case where the one-pass sum of squares cancels catastrophically.
  const std::vector<double> values = NormalValues(3, 1000, 1e9, 1.0);
  const TwoPass r = TwoPassReference(values);

  // The data really is hard: sum x^2 - n mean^2 in double loses everything.
  double sum = 0.0, sum_squares = 0.0;
  for (double v : values) {
    sum += v;
    sum_squares += v * v;
  }
  const double n = static_cast<double>(values.size());
  const double naive_variance = (sum_squares - sum * sum / n) / (n - 1.0);
  EXPECT_GT(std::abs(naive_variance - r.sd * r.sd), 1e-3 * r.sd * r.sd);

  ExpectMatches(Stream(values), r);
}

TEST(RunningStatsTest, MatchesTwoPassWithLargeNegativeOffsetAndTinyNoise) {
  const std::vector<double> values = NormalValues(4, 2000, -1e6, 1e-3);
  ExpectMatches(Stream(values), TwoPassReference(values));
}

// Two-sided 95% quantiles: mpmath, bisection of 1 - I_{v/(v+t^2)}(v/2, 1/2)/2 = 0.975.
TEST(StudentTQuantileTest, MatchesTextbookValues) {
  const struct {
    int64_t dof;
    double t;
  } cases[] = {{1, 12.706204736174705},   {2, 4.3026527297494639},    {3, 3.1824463052837096},
               {5, 2.5705818356363155},   {10, 2.2281388519862747},   {30, 2.0422724563012383},
               {100, 1.9839715185235523}, {1000, 1.9623390808264085}, {100000, 1.9599877075346096}};
  for (const auto& c : cases) {
    EXPECT_NEAR(StudentTQuantile(0.95, c.dof), c.t, 1e-6) << "dof " << c.dof;
    // Far tighter than asked; at dof 1e5 the lgamma differences in the incomplete beta's
    // prefactor cancel from ~5e5 and leave about 2e-11.
    EXPECT_NEAR(StudentTQuantile(0.95, c.dof), c.t, 1e-10 * c.t) << "dof " << c.dof;
  }
  EXPECT_NEAR(StudentTQuantile(0.99, 10), 3.1692726726169512, 1e-9);
}

TEST(StudentTQuantileTest, ApproachesTheNormalQuantile) {
  EXPECT_GT(StudentTQuantile(0.95, 1000000), NormalQuantile(0.975));
  EXPECT_NEAR(StudentTQuantile(0.95, 1000000), NormalQuantile(0.975), 1e-5);
}

// mpmath: sqrt(2) erfinv(2 p - 1).
TEST(NormalQuantileTest, MatchesReferenceValues) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963985, 1e-9);
  const struct {
    double p;
    double z;
  } cases[] = {{0.5, 0.0},
               {0.975, 1.9599639845400542355},
               {0.9, 1.281551565544600467},
               {0.99, 2.3263478740408411009},
               {0.999, 3.0902323061678135415},
               {0.3, -0.52440051270804078404},
               {0.01, -2.3263478740408411009},
               {1e-10, -6.3613409024040562047}};
  for (const auto& c : cases) {
    EXPECT_NEAR(NormalQuantile(c.p), c.z, 1e-12 * std::max(1.0, std::abs(c.z))) << "p " << c.p;
  }
  EXPECT_EQ(NormalQuantile(0.0), -INFINITY);
  EXPECT_EQ(NormalQuantile(1.0), INFINITY);
}

// mpmath: betainc(a, b, 0, x, regularized=True), x the double nearest the decimal shown.
TEST(RegularizedIncompleteBetaTest, MatchesReferenceValues) {
  const struct {
    double a, b, x, value;
  } cases[] = {{2, 3, 0.4, 0.52480000000000004},
               {0.5, 0.5, 0.3, 0.36901011956554538},
               {10, 20, 0.2, 0.049263517304212517},
               {100, 50, 0.7, 0.80544816622775349},
               {1, 1, 0.25, 0.25},
               {5, 0.5, 0.99, 0.7571581091015624}};
  for (const auto& c : cases) {
    EXPECT_NEAR(RegularizedIncompleteBeta(c.a, c.b, c.x), c.value, 1e-12)
        << "a " << c.a << " b " << c.b << " x " << c.x;
    // Symmetry: I_x(a, b) = 1 - I_{1-x}(b, a).
    EXPECT_NEAR(RegularizedIncompleteBeta(c.b, c.a, 1.0 - c.x), 1.0 - c.value, 1e-12);
  }
  EXPECT_EQ(RegularizedIncompleteBeta(2, 3, 0.0), 0.0);
  EXPECT_EQ(RegularizedIncompleteBeta(2, 3, 1.0), 1.0);
}

TEST(MeanIntervalTest, IsMeanPlusMinusTTimesStandardError) {
  const RunningStats s = Stream({1, 2, 3, 4, 5});
  // t_{0.975, 4} = 2.77644510519779436 (mpmath); s = sqrt(2.5), se = sqrt(0.5).
  const double half = 2.77644510519779435780 * std::sqrt(0.5);
  const Interval ci = MeanInterval(s, 0.95);
  EXPECT_NEAR(ci.low, 3.0 - half, 1e-12);
  EXPECT_NEAR(ci.high, 3.0 + half, 1e-12);

  const Interval point = MeanInterval(Stream({7.5}), 0.95);
  EXPECT_EQ(point.low, 7.5);
  EXPECT_EQ(point.high, 7.5);
}

// mpmath: the beta quantiles, low = B^-1(alpha/2; k, n-k+1), high = B^-1(1-alpha/2; k+1, n-k).
TEST(ClopperPearsonTest, MatchesKnownIntervals) {
  const struct {
    int64_t k, n;
    double low, high;
  } cases[] = {{0, 10, 0.0, 0.30849710781876082},
               {10, 10, 0.69150289218123918, 1.0},
               {5, 10, 0.18708602844739853, 0.81291397155260147},
               {1, 1000, 2.5317487491294043e-5, 0.0055589242798266729},
               {0, 1, 0.0, 0.975},
               {1, 1, 0.025, 1.0},
               {3, 7, 0.098988278442507865, 0.81594843235991699},
               {500, 1000, 0.46854917297179194, 0.53145082702820806},
               {999, 1000, 0.99444107572017333, 0.99997468251250871},
               {50, 2000, 0.01861110567633712, 0.032827771149005056},
               {17, 20, 0.62107317345468606, 0.96792906281453629}};
  for (const auto& c : cases) {
    const Interval ci = ClopperPearson(c.k, c.n, 0.95);
    // 1e-6 absolute, and relative for the small bounds of rare events.
    EXPECT_NEAR(ci.low, c.low, 1e-6 * std::min(1.0, std::max(c.low, 1e-3))) << c.k << " of " << c.n;
    EXPECT_NEAR(ci.high, c.high, 1e-6 * std::min(1.0, std::max(c.high, 1e-3)))
        << c.k << " of " << c.n;
  }
  const Interval ci99 = ClopperPearson(5, 10, 0.99);
  EXPECT_NEAR(ci99.low, 0.12831055393508325, 1e-6);
  EXPECT_NEAR(ci99.high, 0.87168944606491675, 1e-6);

  const Interval nothing = ClopperPearson(0, 0, 0.95);
  EXPECT_EQ(nothing.low, 0.0);
  EXPECT_EQ(nothing.high, 1.0);
}

// P(X = k) for X ~ Binomial(n, p), in long double.
long double BinomialPmf(int64_t k, int64_t n, long double p) {
  if (p <= 0.0L) return k == 0 ? 1.0L : 0.0L;
  if (p >= 1.0L) return k == n ? 1.0L : 0.0L;
  const auto kk = static_cast<long double>(k);
  const auto nn = static_cast<long double>(n);
  return std::exp(std::lgamma(nn + 1) - std::lgamma(kk + 1) - std::lgamma(nn - kk + 1) +
                  kk * std::log(p) + (nn - kk) * std::log1p(-p));
}

// P(X <= k).
long double BinomialCdf(int64_t k, int64_t n, long double p) {
  long double sum = 0.0L;
  for (int64_t j = 0; j <= k; ++j) sum += BinomialPmf(j, n, p);
  return sum;
}

TEST(ClopperPearsonTest, BoundsSolveTheBinomialTailEquations) {
  // The definition, with finite binomial sums instead of the incomplete beta:
  // P(X >= k | low) = alpha/2 and P(X <= k | high) = alpha/2.
  for (int64_t n : {1, 2, 7, 30, 200}) {
    for (int64_t k = 0; k <= n; ++k) {
      const Interval ci = ClopperPearson(k, n, 0.95);
      ASSERT_LE(0.0, ci.low);
      ASSERT_LT(ci.low, ci.high);
      ASSERT_LE(ci.high, 1.0);
      if (k > 0) {
        EXPECT_NEAR(static_cast<double>(1.0L - BinomialCdf(k - 1, n, ci.low)), 0.025, 1e-9)
            << k << " of " << n;
      } else {
        EXPECT_EQ(ci.low, 0.0);
      }
      if (k < n) {
        EXPECT_NEAR(static_cast<double>(BinomialCdf(k, n, ci.high)), 0.025, 1e-9)
            << k << " of " << n;
      } else {
        EXPECT_EQ(ci.high, 1.0);
      }
    }
  }
}

TEST(ClopperPearsonTest, ExactCoverageIsAtLeastTheConfidence) {
  // Coverage at p: the probability of the outcomes whose interval holds p. Exact intervals are
  // conservative: at least 95% for every p and n.
  for (int64_t n : {1, 2, 5, 10, 40, 150}) {
    std::vector<Interval> intervals;
    for (int64_t k = 0; k <= n; ++k) intervals.push_back(ClopperPearson(k, n, 0.95));
    for (int step = 1; step < 200; ++step) {
      const double p = step / 200.0;
      long double coverage = 0.0L;
      for (int64_t k = 0; k <= n; ++k) {
        if (intervals[k].low <= p && p <= intervals[k].high) coverage += BinomialPmf(k, n, p);
      }
      EXPECT_GE(static_cast<double>(coverage), 0.95 - 1e-12) << "n " << n << " p " << p;
    }
  }
}

TEST(ClopperPearsonTest, SimulatedCoverageIsAtLeastTheConfidence) {
  // 18 settings of (n, p), 2000 simulated binomial samples each, drawn as Bernoulli trials with
  // the engine's generator. The count of samples whose 95% interval holds p is Binomial(2000,
  // c) with c >= 0.95; a one-sided test at level 1e-3 overall (Bonferroni: 1e-3 / 18 each)
  // refuses c >= 0.95 when the count falls below the critical value of Binomial(2000, 0.95).
  constexpr int64_t kTrials = 2000;
  const std::vector<int64_t> sizes = {10, 40, 150};
  const std::vector<double> probabilities = {0.02, 0.1, 0.3, 0.5, 0.8, 0.97};
  const long double level = 1e-3L / static_cast<long double>(sizes.size() * probabilities.size());
  // Critical value: the largest x with P(Binomial(kTrials, 0.95) < x) <= level.
  int64_t critical = 0;
  for (long double below = BinomialPmf(0, kTrials, 0.95L); below <= level;) {
    below += BinomialPmf(++critical, kTrials, 0.95L);
  }
  ASSERT_GT(critical, 1800);
  ASSERT_LT(critical, 1900);

  uint64_t seed = 100;
  for (int64_t n : sizes) {
    std::vector<Interval> intervals;
    for (int64_t k = 0; k <= n; ++k) intervals.push_back(ClopperPearson(k, n, 0.95));
    for (double p : probabilities) {
      Rng rng(seed++, Stream::kSamples);
      int64_t covered = 0;
      for (int64_t t = 0; t < kTrials; ++t) {
        int64_t k = 0;
        for (int64_t i = 0; i < n; ++i) k += rng.Uniform() < p ? 1 : 0;
        covered += intervals[k].low <= p && p <= intervals[k].high ? 1 : 0;
      }
      EXPECT_GE(covered, critical) << "n " << n << " p " << p;
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
