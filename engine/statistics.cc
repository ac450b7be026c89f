#include "engine/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mrcov::engine {

void RunningStats::Add(double value) {
  if (count_ == 0) shift_ = value;
  ++count_;
  const double shifted = value - shift_;
  const double delta = shifted - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (shifted - mean_);
  min_ = count_ == 1 ? value : std::min(min_, value);
  max_ = count_ == 1 ? value : std::max(max_, value);
  nonzero_ += value != 0.0 ? 1 : 0;
}

double RunningStats::variance() const {
  return count_ < 2 ? 0.0 : m2_ / static_cast<double>(count_ - 1);
}

double RunningStats::standard_deviation() const { return std::sqrt(variance()); }

double RunningStats::standard_error() const {
  return count_ < 1 ? 0.0 : standard_deviation() / std::sqrt(static_cast<double>(count_));
}

double NormalQuantile(double p) {
  // Acklam's coefficients; relative error below 1.2e-9 before refinement.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (p <= 0.0) return -std::numeric_limits<double>::infinity();
  if (p >= 1.0) return std::numeric_limits<double>::infinity();
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  // One Newton step on the error function makes it accurate to double precision.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use symmetry above.
  if (x > (a + 1) / (a + b + 2)) return 1.0 - RegularizedIncompleteBeta(b, a, 1.0 - x);
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  constexpr double kTiny = 1e-300;
  double f = 1.0, c = 1.0, d = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const int m = i / 2;
    double numerator;
    if (i == 0) {
      numerator = 1.0;
    } else if (i % 2 == 0) {
      numerator = (m * (b - m) * x) / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    } else {
      numerator = -((a + m) * (a + b + m) * x) / ((a + 2.0 * m) * (a + 2.0 * m + 1));
    }
    d = 1.0 + numerator * d;
    if (std::abs(d) < kTiny) d = kTiny;
    d = 1.0 / d;
    c = 1.0 + numerator / c;
    if (std::abs(c) < kTiny) c = kTiny;
    const double cd = c * d;
    f *= cd;
    if (std::abs(1.0 - cd) < 1e-15) break;
  }
  return std::exp(log_front) * (f - 1.0) / a;
}

double StudentTQuantile(double confidence, int64_t dof) {
  const double p = 1.0 - (1.0 - confidence) / 2.0;
  if (dof <= 0) return std::numeric_limits<double>::infinity();
  // Solve P(T <= t) = p by bisection on the t CDF, written with the incomplete beta:
  // P(T <= t) = 1 - I_{v/(v+t^2)}(v/2, 1/2) / 2 for t >= 0.
  const auto v = static_cast<double>(dof);
  auto cdf = [v](double t) {
    return 1.0 - 0.5 * RegularizedIncompleteBeta(v / 2, 0.5, v / (v + t * t));
  };
  double low = 0.0;
  double high = 1.0;
  while (cdf(high) < p) high *= 2.0;
  for (int i = 0; i < 200 && high - low > 1e-14 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (cdf(mid) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

Interval MeanInterval(const RunningStats& stats, double confidence) {
  if (stats.count() < 2) return {stats.mean(), stats.mean()};
  const double half = StudentTQuantile(confidence, stats.count() - 1) * stats.standard_error();
  return {stats.mean() - half, stats.mean() + half};
}

Interval ClopperPearson(int64_t successes, int64_t trials, double confidence) {
  if (trials <= 0) return {0.0, 1.0};
  const double alpha = 1.0 - confidence;
  const auto k = static_cast<double>(successes);
  const auto n = static_cast<double>(trials);
  // P(X >= k | p) = I_p(k, n - k + 1) grows with p; P(X <= k | p) = 1 - I_p(k + 1, n - k).
  auto solve = [](auto above, double target) {
    double low = 0.0, high = 1.0;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (low + high);
      (above(mid) < target ? low : high) = mid;
    }
    return 0.5 * (low + high);
  };
  Interval interval;
  interval.low =
      successes == 0
          ? 0.0
          : solve([&](double p) { return RegularizedIncompleteBeta(k, n - k + 1, p); }, alpha / 2);
  interval.high = successes == trials
                      ? 1.0
                      : solve([&](double p) { return RegularizedIncompleteBeta(k + 1, n - k, p); },
                              1.0 - alpha / 2);
  return interval;
}

}  // namespace mrcov::engine
