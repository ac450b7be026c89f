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
// mid-ranks. The exact null distribution of W+ when there are at most 50 differences, none of
// them zero and no two |d| tied; otherwise the normal approximation of W+ over the non-zero
// differences, with the tie correction of the variance (sum t^3 - t over tied groups, / 48) and
// no continuity correction. This is scipy.stats.wilcoxon(d, zero_method="wilcox",
// correction=False, alternative="greater", method="auto") of scipy 1.10.1 - which goes exact
// when len(d) <= 50 (zeros counted) and no d is 0, approximate otherwise - except with ties and
// no zero among at most 50: scipy 1.10.1 then applies the untied exact distribution to W+
// truncated to an integer (it does not look for ties), where this uses its method="approx".
// No non-zero difference (scipy: NaN or an error): p = 1.
PValue WilcoxonSignedRankGreater(const Histogram& differences);

// --- Unpaired designs ---

// Mann-Whitney U test of H1: a is stochastically greater than b, from the two samples'
// histograms. Mid-ranks for ties; normal approximation with the tie-corrected variance and a
// continuity correction (scipy.stats.mannwhitneyu(a, b, alternative="greater",
// method="asymptotic"): U - n_a n_b / 2 - 1/2 over the standard deviation, the half always
// subtracted). Every value tied (variance 0) or an empty sample: p = 1.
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
