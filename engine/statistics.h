#pragma once
// Streaming statistics over runs: one pass, constant memory, updated in job order so that the
// result does not depend on how the runs were scheduled.

#include <cstdint>

namespace mrcov::engine {

// Welford's running mean and variance, with min, max and the count of non-zero values.
class RunningStats {
 public:
  void Add(double value);

  int64_t count() const { return count_; }
  double mean() const { return shift_ + mean_; }
  double variance() const;  // sample variance (n - 1); 0 for fewer than two values
  double standard_deviation() const;
  double standard_error() const;
  double min() const { return min_; }
  double max() const { return max_; }
  int64_t nonzero() const { return nonzero_; }

 private:
  int64_t count_ = 0;
  // Values are accumulated relative to the first one, so that a large common offset does not
  // cost precision in the variance.
  double shift_ = 0.0;
  double mean_ = 0.0;  // of value - shift_
  double m2_ = 0.0;
  double min_ = 0.0;
  double max_ = 0.0;
  int64_t nonzero_ = 0;
};

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// Two-sided Student t quantile t_{1 - alpha/2, dof}.
double StudentTQuantile(double confidence, int64_t dof);

// Standard normal quantile (Acklam's rational approximation refined by one Newton step).
double NormalQuantile(double p);

// The mean's confidence interval, mean +- t * s / sqrt(n); a point interval for n < 2.
Interval MeanInterval(const RunningStats& stats, double confidence);

// Clopper-Pearson exact interval for a binomial proportion: `successes` out of `trials`.
Interval ClopperPearson(int64_t successes, int64_t trials, double confidence);

// Regularised incomplete beta I_x(a, b), by Lentz's continued fraction.
double RegularizedIncompleteBeta(double a, double b, double x);

}  // namespace mrcov::engine
