#pragma once
// The hypothesis tests behind the findings of REPORT.md, `mrcov check` and the statistical
// regression tests. Each works on what a sweep keeps (counts, histograms, moments), and each
// is one-sided with H1 "a is greater than b" unless its name says otherwise.
//
// p-values: exact tests give log10 p even where p is below what a double holds; approximate
// tests (normal, Student t) resolve p only down to kApproximationResolution and report a bound
// below it, so no report prints a tail an approximation cannot know.

#include <cstdint>
#include <string>

#include "engine/histogram.h"

namespace mrcov::engine {

// Summary of one sample: size, mean and sample standard deviation.
struct SampleSummary {
  int64_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
};

// Below this an approximate test's p-value is reported only as "< 1e-16": the approximation's
// own error is larger than the tail.
inline constexpr double kApproximationResolution = 1e-16;

struct PValue {
  double log10 = 0.0;  // log10 of p, or of the bound when `bound`
  bool bound = false;  // p < 10^log10, the resolution of an approximate test

  double value() const;            // p as a double (0 when it underflows)
  bool Below(double level) const;  // p < level; for a bound, only when 10^log10 <= level
};

// From an exact p (or its logarithm, for tails below a double's range).
PValue ExactPValue(double p);
PValue ExactPValueLog10(double log10_p);
// From an approximate p: a bound at kApproximationResolution below it.
PValue ApproximatePValue(double p);

// "0.032", "4.1e-07", "1.3e-612" (exact), "< 1e-16" (bound): two significant digits, as
// printf's %.2g ("1" for p = 1, "0" for an exact 0).
std::string FormatPValue(const PValue& p);

// --- Continuous metrics (approximate) ---

// Welch's t-test of H1: mean(a) > mean(b) (Student t with Welch-Satterthwaite degrees of
// freedom). Two constant samples give p = 0 (exact) when a > b, else 1; a sample of fewer than
// two values (no variance to estimate) gives 1.
PValue WelchGreater(const SampleSummary& a, const SampleSummary& b);
// Paired t-test of H1: mean difference > 0, from the summary of the per-pair differences
// a - b (Student t, n - 1 degrees of freedom). Constant differences: 0 if positive, else 1;
// fewer than two: 1.
PValue PairedTGreater(const SampleSummary& differences);

// The largest samples the rank tests treat exactly (their DPs then take ~1 ms at worst, far
// less for tied small integers): non-zero differences of the signed-rank test, pooled values
// of the rank-sum test.
inline constexpr int64_t kMaxExactWilcoxon = 300;
inline constexpr int64_t kMaxExactMannWhitney = 100;

// --- Paired designs ---

// Sign test of H1: P(a > b) > P(a < b), from the pairs with a > b (`positive`) and a < b
// (`negative`); ties dropped. Exact binomial: P(X >= positive | positive + negative, 1/2);
// no pair left: 1.
PValue SignTestGreater(int64_t positive, int64_t negative);
// McNemar's exact test of H1: "a only" is more likely than "b only", on the discordant pairs
// of a binary outcome (e.g. "the run had a collision"): the sign test on them.
PValue McNemarExactGreater(int64_t a_only, int64_t b_only);
// Wilcoxon signed-rank test of H1: the differences a - b are shifted above 0, from the
// histogram of the integer differences. Zeros dropped (Wilcoxon's convention), tied |d| get
// mid-ranks; the statistic is W+, the sum of the ranks of the positive differences.
// - At most kMaxExactWilcoxon (300) non-zero differences (zeros do not count): exact, from the
//   null distribution of W+ conditional on the observed |d| (each non-zero difference positive
//   or negative with probability 1/2, independently, the tie groups kept): p = P(W+ >= observed),
//   an exact p-value at least 2^-300, ties and zeros or not.
// - More: the normal approximation of W+ over the non-zero differences, with the tie correction
//   of the variance (sum t^3 - t over tied groups, / 48) and no continuity correction, bounded
//   at kApproximationResolution.
// Without zeros and ties this is scipy.stats.wilcoxon(d, zero_method="wilcox",
// correction=False, alternative="greater") of scipy 1.10.1 with method="exact" up to 300 and
// method="approx" beyond. scipy's default method="auto" differs: it is exact only for
// len(d) <= 50 (zeros counted) without zeros, and then applies the untied distribution even to
// tied |d| (W+ truncated to an integer); with zeros or more than 50 it uses the normal
// approximation, which for small tied samples gives p-values below the smallest attainable
// one (five pairs all +16: 0.013 against the exact 2^-5 = 0.031).
// No non-zero difference (scipy: NaN or an error): p = 1.
PValue WilcoxonSignedRankGreater(const Histogram& differences);

// --- Unpaired designs ---

// Mann-Whitney U test of H1: a is stochastically greater than b, from the two samples'
// histograms, mid-ranks for ties; the statistic is U of a (ties counted 1/2).
// - At most kMaxExactMannWhitney (100) values in the two samples together: exact, from the
//   null distribution of U conditional on the pooled values (every choice of which n_a of the
//   N pooled values form a equally likely, the tie groups kept): p = P(U >= observed), a
//   multiple of 1 / C(N, n_a).
// - More: the normal approximation with the tie-corrected variance and a continuity correction
//   (scipy.stats.mannwhitneyu(a, b, alternative="greater", method="asymptotic"):
//   U - n_a n_b / 2 - 1/2 over the standard deviation, the half always subtracted), bounded at
//   kApproximationResolution.
// Without ties the exact branch is scipy 1.10.1's method="exact". scipy's default
// method="auto" is exact only without ties and with one sample of at most 8 values, and
// otherwise asymptotic: with ties in small samples it gives p-values below the smallest
// attainable one (16 five times against 0 five times: 0.002 against the exact 1/252 = 0.004;
// three against three: 0.023 against 1/20 = 0.05).
// Every value tied or an empty sample: p = 1.
PValue MannWhitneyGreater(const Histogram& a, const Histogram& b);
// Fisher's exact test of H1: the fraction a_yes / a_n exceeds b_yes / b_n (hypergeometric
// upper tail of the 2 x 2 table; scipy.stats.fisher_exact(..., alternative="greater")). An
// empty group or counts outside [0, n]: p = 1.
PValue FisherExactGreater(int64_t a_yes, int64_t a_n, int64_t b_yes, int64_t b_n);
// Exact binomial test of H1: p < bound, given `successes` of `trials`:
// P(X <= successes | p = bound) (scipy.stats.binomtest(..., alternative="less")). No trial or
// successes >= trials: 1.
PValue BinomialBelow(int64_t successes, int64_t trials, double bound);

// --- Distributions, families, power ---

// P(T > t) for Student's t with `dof` degrees of freedom.
double StudentTUpperTail(double t, double dof);
// The z with P(|Z| > z) = alpha / tests: a Bonferroni bound for a family of `tests`.
double BonferroniZ(double family_alpha, int64_t tests);
// Power of a one-sided level-`level` z-test to detect a mean effect `effect` (> 0) with
// per-run standard deviation `sd` from n runs: Phi(effect sqrt(n) / sd - z_{1 - level}).
double NormalPower(double effect, double sd, int64_t n, double level);
// The smallest n >= 1 whose NormalPower reaches `power`; 0 when effect <= 0, sd is not finite,
// level or power is outside (0, 1), or n would exceed 1e18.
int64_t RunsForPower(double effect, double sd, double level, double power);

}  // namespace mrcov::engine
