#pragma once
// Hypothesis tests on summary statistics, used by the findings of REPORT.md, by `mrcov check`
// and by the statistical regression tests.

#include <cstdint>

namespace mrcov::engine {

// Summary of one sample: size, mean and sample standard deviation.
struct SampleSummary {
  int64_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
};

// One-sided Welch t-test of H1: mean(a) > mean(b). Returns the p-value (Student t with the
// Welch-Satterthwaite degrees of freedom). Two constant samples give 0 when a > b, else 1.
double WelchGreaterPValue(const SampleSummary& a, const SampleSummary& b);

// P(T > t) for Student's t with `dof` degrees of freedom.
double StudentTUpperTail(double t, double dof);

// One-sided exact binomial p-value of H1: p < bound, given `successes` of `trials`:
// P(X <= successes | p = bound).
double BinomialBelowPValue(int64_t successes, int64_t trials, double bound);

// The z with P(|Z| > z) = alpha / tests: a Bonferroni bound for a family of `tests`.
double BonferroniZ(double family_alpha, int64_t tests);

}  // namespace mrcov::engine
