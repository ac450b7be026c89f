// The hypothesis tests of engine/hypothesis against independent values: scipy 1.10.1 for the
// approximate tests, 40-digit mpmath sums (checked against scipy where a double holds them) for
// the exact ones, read from tests/stats/hypothesis_reference.txt (written by
// hypothesis_reference.py next to it). Then mrcov's own definitions where scipy has none (NaN,
// an error), the rank tests' exact conditional distributions against an enumeration of every
// sign assignment or split of small tied samples, the limits of their exact branches, and the
// p-value type, formatting and power functions by their defining identities.

#include "engine/hypothesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/statistics.h"

namespace mrcov::engine {
namespace {

// --- The reference file ---------------------------------------------------------------------

struct Case {
  std::string test;
  std::string label;
  std::vector<std::string> arguments;
  double log10_p = 0.0;
};

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::stringstream stream(text);
  std::string field;
  while (std::getline(stream, field, separator)) fields.push_back(field);
  return fields;
}

double ToDouble(const std::string& text) {
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  return std::stod(text);
}

std::map<std::string, std::vector<Case>> LoadReference() {
  std::map<std::string, std::vector<Case>> cases;
  std::ifstream file(std::string(MRCOV_SOURCE_DIR) + "/tests/stats/hypothesis_reference.txt");
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = Split(line, '\t');
    Case c;
    c.test = fields.at(0);
    c.label = fields.at(1);
    c.arguments.assign(fields.begin() + 2, fields.end() - 1);
    c.log10_p = ToDouble(fields.back());
    cases[c.test].push_back(c);
  }
  return cases;
}

const std::vector<Case>& Cases(const std::string& test) {
  static const std::map<std::string, std::vector<Case>> reference = LoadReference();
  static const std::vector<Case> none;
  const auto it = reference.find(test);
  return it == reference.end() ? none : it->second;
}

int64_t Int(const std::string& text) { return std::stoll(text); }

Histogram ParseHistogram(const std::string& text) {
  Histogram h;
  if (text == "-") return h;
  for (const std::string& entry : Split(text, ',')) {
    const std::vector<std::string> pair = Split(entry, ':');
    h.emplace_back(Int(pair.at(0)), Int(pair.at(1)));
  }
  return h;
}

SampleSummary Summary(const std::vector<std::string>& a, size_t first) {
  return {Int(a.at(first)), ToDouble(a.at(first + 1)), ToDouble(a.at(first + 2))};
}

// --- Tolerances -----------------------------------------------------------------------------
//
// Compared as log10 p. An absolute error e in log10 p is a relative error of ln(10) e in p, so
// 4e-10 is a relative 1e-9 in p. The exact tests sum their tails to double precision (about
// 1e-14); the approximate ones evaluate the same formula as scipy (t: Lentz's continued
// fraction against cephes, normal: erfc against scipy's ndtr), which agree to ~1e-12: 1e-9 is
// a margin of 1000 over the agreement measured, and still far below any meaningful change of a
// p-value. Tails far below a double's range are sums of ~1e6 in log space, whose last digits
// are rounding: 1e-14 |log10 p| is added for them.
constexpr double kLog10Tolerance = 4e-10;

double Tolerance(double log10_p) { return kLog10Tolerance + 1e-14 * std::abs(log10_p); }

void ExpectExact(const PValue& p, const Case& c) {
  SCOPED_TRACE(c.test + " " + c.label);
  EXPECT_FALSE(p.bound);
  if (c.log10_p == -std::numeric_limits<double>::infinity()) {
    EXPECT_EQ(p.log10, c.log10_p);
    return;
  }
  EXPECT_NEAR(p.log10, c.log10_p, Tolerance(c.log10_p));
}

// An approximate test matches scipy's value, or reports the bound where scipy's is below the
// approximation's resolution.
void ExpectApproximate(const PValue& p, const Case& c) {
  SCOPED_TRACE(c.test + " " + c.label);
  if (c.log10_p < std::log10(kApproximationResolution)) {
    EXPECT_TRUE(p.bound);
    EXPECT_EQ(p.log10, std::log10(kApproximationResolution));
    return;
  }
  EXPECT_FALSE(p.bound);
  EXPECT_NEAR(p.log10, c.log10_p, kLog10Tolerance);
}

// Every kind must have its cases: an empty or misread file must not pass.
void ExpectCases(const std::string& test, size_t at_least) {
  EXPECT_GE(Cases(test).size(), at_least) << test;
}

// --- Against the reference ------------------------------------------------------------------

TEST(HypothesisReference, SignTest) {
  ExpectCases("sign", 16);
  for (const Case& c : Cases("sign")) {
    ExpectExact(SignTestGreater(Int(c.arguments[0]), Int(c.arguments[1])), c);
  }
}

TEST(HypothesisReference, McNemar) {
  ExpectCases("mcnemar", 6);
  for (const Case& c : Cases("mcnemar")) {
    ExpectExact(McNemarExactGreater(Int(c.arguments[0]), Int(c.arguments[1])), c);
  }
}

TEST(HypothesisReference, BinomialBelow) {
  ExpectCases("binomial_below", 16);
  for (const Case& c : Cases("binomial_below")) {
    ExpectExact(BinomialBelow(Int(c.arguments[0]), Int(c.arguments[1]), ToDouble(c.arguments[2])),
                c);
  }
}

TEST(HypothesisReference, Fisher) {
  ExpectCases("fisher", 16);
  for (const Case& c : Cases("fisher")) {
    ExpectExact(FisherExactGreater(Int(c.arguments[0]), Int(c.arguments[1]), Int(c.arguments[2]),
                                   Int(c.arguments[3])),
                c);
  }
}

TEST(HypothesisReference, Welch) {
  ExpectCases("welch", 11);
  for (const Case& c : Cases("welch")) {
    ExpectApproximate(WelchGreater(Summary(c.arguments, 0), Summary(c.arguments, 3)), c);
  }
}

TEST(HypothesisReference, PairedT) {
  ExpectCases("paired_t", 6);
  for (const Case& c : Cases("paired_t")) {
    ExpectApproximate(PairedTGreater(Summary(c.arguments, 0)), c);
  }
}

TEST(HypothesisReference, StudentTUpperTail) {
  ExpectCases("student_t", 9);
  for (const Case& c : Cases("student_t")) {
    SCOPED_TRACE(c.label);
    const double p = StudentTUpperTail(ToDouble(c.arguments[0]), ToDouble(c.arguments[1]));
    EXPECT_NEAR(std::log10(p), c.log10_p, kLog10Tolerance);
  }
}

TEST(HypothesisReference, Wilcoxon) {
  ExpectCases("wilcoxon", 22);
  int exact = 0;
  for (const Case& c : Cases("wilcoxon")) {
    const PValue p = WilcoxonSignedRankGreater(ParseHistogram(c.arguments[1]));
    if (c.arguments[0] == "exact") {
      ++exact;
      ExpectExact(p, c);
    } else {
      ExpectApproximate(p, c);
    }
  }
  EXPECT_GE(exact, 17);
}

TEST(HypothesisReference, MannWhitney) {
  ExpectCases("mann_whitney", 17);
  int exact = 0;
  for (const Case& c : Cases("mann_whitney")) {
    const PValue p =
        MannWhitneyGreater(ParseHistogram(c.arguments[1]), ParseHistogram(c.arguments[2]));
    if (c.arguments[0] == "exact") {
      ++exact;
      ExpectExact(p, c);
    } else {
      ExpectApproximate(p, c);
    }
  }
  EXPECT_GE(exact, 12);
}

// --- mrcov's definitions where scipy gives NaN or refuses -----------------------------------

bool IsOne(const PValue& p) { return p.log10 == 0.0 && !p.bound; }
bool IsZero(const PValue& p) { return p.log10 == -std::numeric_limits<double>::infinity(); }

TEST(HypothesisDefinitions, NoDataMeansNoEvidence) {
  EXPECT_TRUE(IsOne(SignTestGreater(0, 0)));
  EXPECT_TRUE(IsOne(McNemarExactGreater(0, 0)));
  EXPECT_TRUE(IsOne(WilcoxonSignedRankGreater({})));
  EXPECT_TRUE(IsOne(WilcoxonSignedRankGreater({{0, 7}})));  // all zero: scipy raises
  EXPECT_TRUE(IsOne(WilcoxonSignedRankGreater({{0, 10000000}})));
  EXPECT_TRUE(IsOne(MannWhitneyGreater({}, {{1, 3}})));
  EXPECT_TRUE(IsOne(MannWhitneyGreater({{1, 3}}, {})));
  EXPECT_TRUE(IsOne(FisherExactGreater(0, 0, 0, 0)));
  EXPECT_TRUE(IsOne(FisherExactGreater(0, 0, 3, 5)));
  EXPECT_TRUE(IsOne(BinomialBelow(0, 0, 0.05)));
}

TEST(HypothesisDefinitions, WelchWithoutVariance) {
  // A single value has no variance estimate (scipy: NaN).
  EXPECT_TRUE(IsOne(WelchGreater({1, 5.0, 0.0}, {10, 0.0, 1.0})));
  EXPECT_TRUE(IsOne(WelchGreater({10, 5.0, 1.0}, {0, 0.0, 0.0})));
  // Two constant samples (scipy: NaN): certain when a is greater, no evidence otherwise.
  EXPECT_TRUE(IsZero(WelchGreater({5, 2.0, 0.0}, {8, 1.0, 0.0})));
  EXPECT_FALSE(WelchGreater({5, 2.0, 0.0}, {8, 1.0, 0.0}).bound);
  EXPECT_TRUE(IsOne(WelchGreater({5, 1.0, 0.0}, {8, 1.0, 0.0})));
  EXPECT_TRUE(IsOne(WelchGreater({5, 0.0, 0.0}, {8, 1.0, 0.0})));
}

TEST(HypothesisDefinitions, PairedTWithoutVariance) {
  EXPECT_TRUE(IsOne(PairedTGreater({1, 3.0, 0.0})));
  EXPECT_TRUE(IsOne(PairedTGreater({0, 0.0, 0.0})));
  EXPECT_TRUE(IsZero(PairedTGreater({4, 0.5, 0.0})));
  EXPECT_TRUE(IsOne(PairedTGreater({4, 0.0, 0.0})));
  EXPECT_TRUE(IsOne(PairedTGreater({4, -0.5, 0.0})));
}

TEST(HypothesisDefinitions, BinomialBelowAtTheEdges) {
  EXPECT_TRUE(IsOne(BinomialBelow(10, 10, 0.05)));  // every trial a success
  EXPECT_TRUE(IsOne(BinomialBelow(3, 10, 0.0)));    // nothing can be below 0
  EXPECT_TRUE(IsZero(BinomialBelow(3, 10, 1.0)));   // P(X <= 3 | p = 1) = 0
  EXPECT_NEAR(BinomialBelow(0, 3, 0.5).value(), 0.125, 1e-16);
}

TEST(HypothesisDefinitions, MannWhitneyAllTiedIsOne) {
  // scipy agrees here (z = -inf): the tied-value case is also in the reference file.
  EXPECT_TRUE(IsOne(MannWhitneyGreater({{4, 10000000}}, {{4, 3}})));
}

// --- Wilcoxon: the choice between exact and approximate --------------------------------------

Histogram Distinct(int n) {
  Histogram h;
  for (int v = 1; v <= n; ++v) h.emplace_back(v, 1);
  return h;
}

TEST(WilcoxonBranch, ExactUpToThreeHundredNonZero) {
  ASSERT_EQ(kMaxExactWilcoxon, 300);
  // All 300 positive: W+ is the maximum, p = 2^-300 exactly (the normal tail is ~4e-52).
  const PValue p = WilcoxonSignedRankGreater(Distinct(300));
  EXPECT_FALSE(p.bound);
  EXPECT_NEAR(p.log10, -300 * std::log10(2.0), 1e-12);
  // Zeros do not count towards the limit: they are dropped.
  Histogram with_zeros = Distinct(300);
  with_zeros.insert(with_zeros.begin(), {0, 10000});
  EXPECT_EQ(WilcoxonSignedRankGreater(with_zeros).log10, p.log10);
  // 301: the normal approximation, bounded at its resolution.
  const PValue q = WilcoxonSignedRankGreater(Distinct(301));
  EXPECT_TRUE(q.bound);
  EXPECT_EQ(q.log10, std::log10(kApproximationResolution));
  // 301 tied: approximate, 300 tied: exact.
  EXPECT_FALSE(WilcoxonSignedRankGreater({{-1, 100}, {1, 200}}).bound);
  EXPECT_NEAR(
      WilcoxonSignedRankGreater({{-1, 100}, {1, 201}}).value(),
      0.5 * std::erfc((201 * 151.0 - 301 * 302 / 4.0) /
                      std::sqrt((301.0 * 302 * 603 - 0.5 * 300 * 301 * 302) / 24) / std::sqrt(2.0)),
      1e-15);
}

TEST(WilcoxonBranch, ZerosDroppedAndTiesKeptInTheExactDistribution) {
  Histogram with_zero = Distinct(10);
  with_zero.insert(with_zero.begin(), {0, 1});
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankGreater(Distinct(10)).value(), 1.0 / 1024.0);
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankGreater(with_zero).value(), 1.0 / 1024.0);
  // Every difference tied: the only outcome as large is every sign positive.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankGreater({{16, 5}}).value(), 1.0 / 32.0);
  EXPECT_FALSE(WilcoxonSignedRankGreater({{16, 5}}).bound);
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankGreater({{0, 9995}, {16, 5}}).value(), 1.0 / 32.0);
}

TEST(WilcoxonBranch, TiedTailFarBelowTheApproximation) {
  // |d| = 1 once, 3 299 times: W+ at least 299 times the mid-rank 151 only with all 299
  // positive, whatever the sign of the 1: p = 2 / 2^300 (the normal tail is ~1e-51).
  const PValue p = WilcoxonSignedRankGreater({{-1, 1}, {3, 299}});
  EXPECT_FALSE(p.bound);
  EXPECT_NEAR(p.log10, -299 * std::log10(2.0), 1e-12);
}

// --- The exact conditional distributions against brute force ---------------------------------
//
// Every sign assignment (Wilcoxon) or split of the pooled values (Mann-Whitney) of samples of
// up to 16 values enumerated, the statistic computed from the values themselves with mid-ranks
// counted afresh here.

// Twice the mid-rank of every value: 2 (number below) + (number equal) + 1.
std::vector<int64_t> TwiceMidRanks(const std::vector<int64_t>& values) {
  std::vector<int64_t> ranks;
  for (const int64_t v : values) {
    int64_t below = 0;
    int64_t equal = 0;
    for (const int64_t x : values) {
      below += x < v ? 1 : 0;
      equal += x == v ? 1 : 0;
    }
    ranks.push_back(2 * below + equal + 1);
  }
  return ranks;
}

Histogram HistogramOfValues(const std::vector<int64_t>& values) {
  std::map<int64_t, int64_t> counts;
  for (const int64_t v : values) ++counts[v];
  return {counts.begin(), counts.end()};
}

// P(W+ >= observed) over the 2^n sign assignments of the non-zero differences.
double EnumeratedWilcoxon(const std::vector<int64_t>& differences) {
  std::vector<int64_t> nonzero;
  std::vector<int64_t> magnitudes;
  for (const int64_t d : differences) {
    if (d == 0) continue;
    nonzero.push_back(d);
    magnitudes.push_back(d < 0 ? -d : d);
  }
  const std::vector<int64_t> ranks = TwiceMidRanks(magnitudes);
  const auto n = static_cast<int>(nonzero.size());
  int64_t observed = 0;
  for (int i = 0; i < n; ++i) observed += nonzero[i] > 0 ? ranks[i] : 0;
  int64_t at_least = 0;
  for (uint32_t signs = 0; signs < (1u << n); ++signs) {
    int64_t sum = 0;
    for (int i = 0; i < n; ++i) sum += (signs >> i) & 1u ? ranks[i] : 0;
    at_least += sum >= observed ? 1 : 0;
  }
  return static_cast<double>(at_least) / static_cast<double>(1u << n);
}

// P(rank sum of a >= observed) over the C(N, n_a) splits of the pooled values.
double EnumeratedMannWhitney(const std::vector<int64_t>& a, const std::vector<int64_t>& b) {
  std::vector<int64_t> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<int64_t> ranks = TwiceMidRanks(pooled);
  const auto n = static_cast<int>(pooled.size());
  const auto na = static_cast<int>(a.size());
  int64_t observed = 0;
  for (int i = 0; i < na; ++i) observed += ranks[i];
  int64_t at_least = 0;
  int64_t splits = 0;
  for (uint32_t chosen = 0; chosen < (1u << n); ++chosen) {
    if (std::popcount(chosen) != na) continue;
    int64_t sum = 0;
    for (int i = 0; i < n; ++i) sum += (chosen >> i) & 1u ? ranks[i] : 0;
    at_least += sum >= observed ? 1 : 0;
    ++splits;
  }
  return static_cast<double>(at_least) / static_cast<double>(splits);
}

void ExpectEqualP(const PValue& p, double expected) {
  EXPECT_FALSE(p.bound);
  EXPECT_NEAR(p.value(), expected, 1e-12 * expected);
}

// Samples of `n` values uniform in [low, high] (a fixed generator, its raw output reduced, so
// that the cases are the same everywhere).
std::vector<int64_t> Draw(std::mt19937_64& rng, int n, int64_t low, int64_t high) {
  std::vector<int64_t> values;
  for (int i = 0; i < n; ++i) {
    values.push_back(low + static_cast<int64_t>(rng() % static_cast<uint64_t>(high - low + 1)));
  }
  return values;
}

TEST(ExactConditional, WilcoxonAgainstEverySignAssignment) {
  std::mt19937_64 rng(20261217);
  int cases = 0;
  for (int n = 1; n <= 16; ++n) {
    // From everything tied (+-1) to hardly a tie (+-40); zeros included in [-k, k].
    for (const int64_t k : {1, 2, 3, 6, 40}) {
      for (const int64_t low : {-k, int64_t{1} - k / 2}) {
        const std::vector<int64_t> d = Draw(rng, n, low, k);
        if (std::all_of(d.begin(), d.end(), [](int64_t x) { return x == 0; })) continue;
        SCOPED_TRACE(::testing::PrintToString(d));
        ExpectEqualP(WilcoxonSignedRankGreater(HistogramOfValues(d)), EnumeratedWilcoxon(d));
        ++cases;
      }
    }
  }
  EXPECT_GE(cases, 150);
}

TEST(ExactConditional, MannWhitneyAgainstEverySplit) {
  std::mt19937_64 rng(20261218);
  int cases = 0;
  for (int n = 2; n <= 16; ++n) {
    for (const int na : {1, n / 3, n / 2, n - 1}) {
      if (na < 1 || na >= n) continue;
      for (const int64_t k : {1, 2, 4, 100}) {
        const std::vector<int64_t> a = Draw(rng, na, k / 4, k);  // shifted up a little
        const std::vector<int64_t> b = Draw(rng, n - na, 0, k);
        SCOPED_TRACE(::testing::PrintToString(a) + " " + ::testing::PrintToString(b));
        const double expected = EnumeratedMannWhitney(a, b);
        const PValue p = MannWhitneyGreater(HistogramOfValues(a), HistogramOfValues(b));
        if (std::equal(a.begin() + 1, a.end(), a.begin()) &&
            std::equal(b.begin(), b.end(), a.begin(),
                       [&](int64_t x, int64_t) { return x == a[0]; })) {
          EXPECT_TRUE(IsOne(p));  // every value tied
        } else {
          ExpectEqualP(p, expected);
        }
        ++cases;
      }
    }
  }
  EXPECT_GE(cases, 150);
}

// The cases where the normal approximation went below the smallest attainable p.
TEST(ExactConditional, SmallTiedSamples) {
  // Five pairs, every difference +16: 2^-5 (the normal approximation gave 0.013).
  ExpectEqualP(WilcoxonSignedRankGreater({{16, 5}}), 0.03125);
  // 16 five times against 0 five times: 1 / C(10, 5) = 1/252 (approximation: 0.002).
  ExpectEqualP(MannWhitneyGreater({{16, 5}}, {{0, 5}}), 1.0 / 252.0);
  // Three against three: 1/20 = 0.05, not below the level (approximation: 0.023).
  const PValue p = MannWhitneyGreater({{16, 3}}, {{0, 3}});
  ExpectEqualP(p, 0.05);
  EXPECT_FALSE(p.Below(0.05));
}

TEST(MannWhitneyBranch, ExactUpToAHundredPooledValues) {
  ASSERT_EQ(kMaxExactMannWhitney, 100);
  // 50 values all above 50 others: 1 / C(100, 50) exactly.
  Histogram low, high;
  for (int v = 0; v < 50; ++v) low.emplace_back(v, 1);
  for (int v = 50; v < 101; ++v) high.emplace_back(v, 1);
  Histogram high50(high.begin(), high.end() - 1);
  const PValue p = MannWhitneyGreater(high50, low);
  EXPECT_FALSE(p.bound);
  const double log10_choose = (std::lgamma(101.0) - 2 * std::lgamma(51.0)) / std::log(10.0);
  EXPECT_NEAR(p.log10, -log10_choose, 1e-11);
  // 101 pooled: the normal approximation, bounded at its resolution.
  const PValue q = MannWhitneyGreater(high, low);
  EXPECT_TRUE(q.bound);
  // Tied small integers: exact at 100, approximate at 101 (the asymptotic formula).
  const Histogram a{{1, 20}, {2, 20}, {3, 10}};
  const Histogram b{{0, 10}, {1, 20}, {2, 20}};
  const Histogram b51{{0, 10}, {1, 20}, {2, 21}};
  EXPECT_FALSE(MannWhitneyGreater(a, b).bound);
  // U = 20 (10 + 20 / 2) + 20 (30 + 21 / 2) + 10 * 51 with the variance corrected for the
  // groups of 10, 40, 41 and 10 tied values, and the continuity correction 1/2.
  const double u = 20 * 20.0 + 20 * 40.5 + 10 * 51.0;
  const double n = 101;
  auto cube = [](double t) { return t * t * t - t; };
  const double ties = cube(10) + cube(40) + cube(41) + cube(10);
  const double sd = std::sqrt(50.0 * 51 / 12 * (n + 1 - ties / (n * (n - 1))));
  EXPECT_NEAR(MannWhitneyGreater(a, b51).value(),
              0.5 * std::erfc((u - 50.0 * 51 / 2 - 0.5) / sd / std::sqrt(2.0)), 1e-14);
}

TEST(WilcoxonBranch, HugeCountsInBoundedTime) {
  // 1e9 differences in four histogram entries: no per-sample work.
  const PValue p =
      WilcoxonSignedRankGreater({{-2, 250000000}, {-1, 250000000}, {1, 250010000}, {2, 250000000}});
  EXPECT_FALSE(p.bound);
  EXPECT_GT(p.value(), 0.0);
  EXPECT_LT(p.value(), 1.0);
}

// --- Exact tails below a double's range ------------------------------------------------------

TEST(ExactTails, McNemarTenThousandToNone) {
  const PValue p = McNemarExactGreater(10000, 0);
  EXPECT_NEAR(p.log10, -10000 * std::log10(2.0), 1e-9);
  EXPECT_EQ(p.value(), 0.0);  // underflows as a double; the logarithm does not
  EXPECT_TRUE(p.Below(1e-300));
  EXPECT_EQ(FormatPValue(p), "5e-3011");
}

TEST(ExactTails, FisherAllAgainstNone) {
  // P = 1 / C(2n, n) for n yes of n against none of n.
  const PValue p = FisherExactGreater(1000, 1000, 0, 1000);
  const double log10_choose =
      (std::lgamma(2001.0) - 2 * std::lgamma(1001.0)) / std::log(10.0);  // ~1e-12 accurate
  EXPECT_NEAR(p.log10, -log10_choose, 1e-9);
}

// --- The p-value type -----------------------------------------------------------------------

TEST(PValueType, ExactAndApproximate) {
  EXPECT_TRUE(IsOne(ExactPValue(1.0)));
  EXPECT_TRUE(IsOne(ExactPValue(1.5)));
  EXPECT_TRUE(IsZero(ExactPValue(0.0)));
  EXPECT_EQ(ExactPValue(0.0).value(), 0.0);
  EXPECT_DOUBLE_EQ(ExactPValue(0.25).value(), 0.25);
  EXPECT_EQ(ExactPValueLog10(-3000.5).log10, -3000.5);
  EXPECT_TRUE(IsOne(ExactPValueLog10(0.5)));
  // An exact p keeps its tail below the resolution; an approximate one becomes the bound.
  EXPECT_FALSE(ExactPValue(1e-20).bound);
  const PValue bound = ApproximatePValue(1e-20);
  EXPECT_TRUE(bound.bound);
  EXPECT_EQ(bound.log10, -16.0);
  EXPECT_DOUBLE_EQ(bound.value(), 1e-16);
  EXPECT_TRUE(ApproximatePValue(0.0).bound);
  EXPECT_FALSE(ApproximatePValue(kApproximationResolution).bound);
  EXPECT_TRUE(ApproximatePValue(0.99 * kApproximationResolution).bound);
  EXPECT_DOUBLE_EQ(ApproximatePValue(3e-10).value(), 3e-10);
}

TEST(PValueType, BelowALevel) {
  EXPECT_TRUE(ExactPValue(0.01).Below(0.05));
  EXPECT_FALSE(ExactPValue(0.05).Below(0.05));  // p < level, strictly
  EXPECT_FALSE(ExactPValue(0.06).Below(0.05));
  EXPECT_FALSE(ExactPValue(1.0).Below(1.0));
  EXPECT_FALSE(ExactPValue(0.0).Below(0.0));
  EXPECT_TRUE(ExactPValue(0.0).Below(1e-300));
  EXPECT_TRUE(ExactPValueLog10(-3000).Below(1e-300));
  // A bound p < 1e-16 is below every level >= 1e-16, and below no smaller level: there it
  // cannot tell.
  const PValue bound = ApproximatePValue(1e-30);
  EXPECT_TRUE(bound.Below(0.05));
  EXPECT_TRUE(bound.Below(kApproximationResolution));
  EXPECT_FALSE(bound.Below(1e-17));
  // Near the resolution: the approximate value itself decides while it is resolved.
  EXPECT_FALSE(ApproximatePValue(2e-16).Below(2e-16));
  EXPECT_TRUE(ApproximatePValue(2e-16).Below(3e-16));
  EXPECT_FALSE(ApproximatePValue(2e-16).Below(1e-16));
  // The same tail exact is below a level the bound cannot claim.
  EXPECT_TRUE(ExactPValue(1e-20).Below(1e-17));
}

TEST(PValueType, Format) {
  EXPECT_EQ(FormatPValue(ExactPValue(0.032)), "0.032");
  EXPECT_EQ(FormatPValue(ExactPValue(0.0321)), "0.032");
  EXPECT_EQ(FormatPValue(ExactPValue(4.1e-7)), "4.1e-07");
  EXPECT_EQ(FormatPValue(ExactPValue(4.14e-7)), "4.1e-07");
  EXPECT_EQ(FormatPValue(ExactPValue(0.5)), "0.5");
  EXPECT_EQ(FormatPValue(ExactPValue(1.0)), "1");
  EXPECT_EQ(FormatPValue(ExactPValue(0.0)), "0");
  EXPECT_EQ(FormatPValue(ExactPValueLog10(std::log10(1.3) - 612)), "1.3e-612");
  EXPECT_EQ(FormatPValue(ExactPValueLog10(std::log10(1.34) - 612)), "1.3e-612");
  EXPECT_EQ(FormatPValue(ExactPValueLog10(std::log10(1.36) - 612)), "1.4e-612");
  EXPECT_EQ(FormatPValue(ExactPValueLog10(std::log10(9.97) - 400)), "1e-399");  // rounds up
  EXPECT_EQ(FormatPValue(ExactPValueLog10(-400)), "1e-400");
  EXPECT_EQ(FormatPValue(ApproximatePValue(1e-20)), "< 1e-16");
  EXPECT_EQ(FormatPValue(ApproximatePValue(0.032)), "0.032");
}

// --- Families and power ---------------------------------------------------------------------

double NormalTwoSidedTail(double z) { return std::erfc(z / std::sqrt(2.0)); }

TEST(Power, BonferroniZ) {
  EXPECT_NEAR(BonferroniZ(0.05, 1), 1.959963984540054, 1e-12);
  for (const int64_t tests : {1, 2, 10, 1000}) {
    const double z = BonferroniZ(0.05, tests);
    EXPECT_NEAR(NormalTwoSidedTail(z), 0.05 / static_cast<double>(tests),
                1e-12 * 0.05 / static_cast<double>(tests));
  }
  EXPECT_EQ(BonferroniZ(0.05, 0), BonferroniZ(0.05, 1));  // an empty family counts as one
}

TEST(Power, NormalPowerIdentities) {
  // No runs: the test rejects at its level. At effect sqrt(n) / sd = z_{1-level}: one half.
  EXPECT_NEAR(NormalPower(1.0, 2.0, 0, 0.05), 0.05, 1e-12);
  const double z = NormalQuantile(0.95);
  const double n = std::pow(z * 2.0 / 0.5, 2);
  EXPECT_NEAR(NormalPower(0.5, 2.0, static_cast<int64_t>(std::round(n)), 0.05), 0.5, 0.01);
  EXPECT_NEAR(NormalPower(1.0, 1.0, 100, 0.05), 0.5 * std::erfc(-(10.0 - z) / std::sqrt(2.0)),
              1e-15);
  EXPECT_LT(NormalPower(0.1, 1.0, 100, 0.05), NormalPower(0.1, 1.0, 101, 0.05));
}

TEST(Power, RunsForPowerIsTheSmallestN) {
  for (const double effect : {0.01, 0.1, 0.5, 2.0, 10.0}) {
    for (const double power : {0.5, 0.8, 0.9, 0.99}) {
      for (const double level : {0.05, 0.001}) {
        SCOPED_TRACE(std::to_string(effect) + " " + std::to_string(power) + " " +
                     std::to_string(level));
        const int64_t n = RunsForPower(effect, 1.5, level, power);
        ASSERT_GE(n, 1);
        EXPECT_GE(NormalPower(effect, 1.5, n, level), power);
        if (n > 1) {
          EXPECT_LT(NormalPower(effect, 1.5, n - 1, level), power);
        }
        // The closed form rounded up, give or take the floating point at the step.
        const double closed =
            std::pow((NormalQuantile(1 - level) + NormalQuantile(power)) * 1.5 / effect, 2);
        EXPECT_NEAR(static_cast<double>(n), std::max(1.0, std::ceil(closed)), 1.0);
      }
    }
  }
}

TEST(Power, RunsForPowerWithoutAnAnswer) {
  EXPECT_EQ(RunsForPower(0.0, 1.0, 0.05, 0.8), 0);
  EXPECT_EQ(RunsForPower(-1.0, 1.0, 0.05, 0.8), 0);
  EXPECT_EQ(RunsForPower(1.0, std::numeric_limits<double>::infinity(), 0.05, 0.8), 0);
  EXPECT_EQ(RunsForPower(1.0, std::numeric_limits<double>::quiet_NaN(), 0.05, 0.8), 0);
  EXPECT_EQ(RunsForPower(1.0, 0.0, 0.05, 0.8), 1);  // no noise: one run suffices
}

// At 2e7 degrees of freedom (Welch on two samples of 1e7) RegularizedIncompleteBeta's
// lgamma(a + b) - lgamma(a) loses about dof * 1e-15 relative: 5e-8 measured against mpmath at
// 40 digits (-0.8801628707779249, which scipy matches to 1e-16).
TEST(StudentT, HugeDegreesOfFreedom) {
  EXPECT_NEAR(std::log10(StudentTUpperTail(1.1180339887497717, 19999998.0)), -0.8801628707779249,
              1e-7);
}

TEST(StudentT, Symmetry) {
  for (const double dof : {1.0, 2.5, 30.0, 1e5}) {
    for (const double t : {0.0, 0.3, 2.0, 8.0}) {
      EXPECT_NEAR(StudentTUpperTail(t, dof) + StudentTUpperTail(-t, dof), 1.0, 1e-15);
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
