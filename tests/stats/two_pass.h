#pragma once
// Test support: the plainest computation of a sample's statistics, the reference the streaming
// statistics (engine/statistics, engine/aggregate) are checked against. The mean, then the
// squared deviations from it, both accumulated in long double; the mean gets one correction
// pass so that its rounding cannot leak into the variance (sum (x - m)^2 grows by
// n (mean - m)^2 when m is off).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mrcov::test {

struct TwoPass {
  int64_t count = 0;
  double mean = 0.0;
  double sd = 0.0;
  double min = 0.0;
  double max = 0.0;
  int64_t nonzero = 0;
  double scale = 0.0;  // max |x|: the natural scale of the mean's rounding error
};

inline TwoPass TwoPassReference(const std::vector<double>& values) {
  TwoPass r;
  r.count = static_cast<int64_t>(values.size());
  if (values.empty()) return r;
  const auto n = static_cast<long double>(values.size());
  long double sum = 0.0L;
  for (double v : values) sum += v;
  long double mean = sum / n;
  long double correction = 0.0L;
  for (double v : values) correction += static_cast<long double>(v) - mean;
  mean += correction / n;
  long double squares = 0.0L;
  for (double v : values) {
    const long double d = static_cast<long double>(v) - mean;
    squares += d * d;
  }
  r.mean = static_cast<double>(mean);
  r.sd = values.size() < 2 ? 0.0 : static_cast<double>(std::sqrt(squares / (n - 1.0L)));
  r.min = *std::min_element(values.begin(), values.end());
  r.max = *std::max_element(values.begin(), values.end());
  for (double v : values) {
    r.nonzero += v != 0.0 ? 1 : 0;
    r.scale = std::max(r.scale, std::abs(v));
  }
  return r;
}

}  // namespace mrcov::test
