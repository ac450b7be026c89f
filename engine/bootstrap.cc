#include "engine/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace mrcov::engine {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Successes among `trials` Bernoulli(p) trials, 0 < p < 1, by jumping from one success to the
// next: the failures before a success are Geometric(p), floor(log U / log(1 - p)) for U uniform
// on (0, 1], since P(floor(log U / log(1 - p)) >= k) = P(U <= (1 - p)^k) = (1 - p)^k. One
// uniform per success, plus one for the jump past the end.
int64_t CountSuccessesBySkips(Rng& rng, int64_t trials, double p) {
  const double log_failure = std::log1p(-p);  // < 0, accurate for small p
  int64_t remaining = trials;
  int64_t successes = 0;
  for (;;) {
    const double u = 1.0 - rng.Uniform();  // (0, 1]: the logarithm stays finite
    // Compared as a double: a rare success can skip past any int64 (or to infinity).
    const double failures = std::floor(std::log(u) / log_failure);
    if (failures >= static_cast<double>(remaining)) return successes;
    remaining -= static_cast<int64_t>(failures) + 1;
    ++successes;
  }
}

// The category with the largest count (the first of equals): it takes the remainder of a
// multinomial draw, so the binomials are drawn only for the rarer categories.
std::size_t MostFrequentCategory(const Histogram& population) {
  std::size_t mode = 0;
  for (std::size_t k = 1; k < population.size(); ++k) {
    if (population[k].second > population[mode].second) mode = k;
  }
  return mode;
}

int64_t TotalCount(const Histogram& histogram) {
  int64_t total = 0;
  for (const auto& [value, count] : histogram) total += count;
  return total;
}

// The studentized statistic of one resample, t* = (mean* - mean) / (sd* / sqrt(n)), from its
// counts. The sums run over the deviations d_k = value_k - mean of the categories from the
// sample's mean, so sum c_k d_k is n (mean* - mean) without the cancellation of subtracting
// two means, and sd*^2 = (sum c_k d_k^2 - (sum c_k d_k)^2 / n) / (n - 1). A resample of one
// value only (sd* = 0) is the limit of a resample with a vanishing spread: t* is +inf above the
// mean, -inf below it, 0 on it.
double StudentizedResample(std::span<const double> deviations, std::span<const int64_t> counts,
                           int64_t n) {
  double sum = 0.0;
  double sum_squares = 0.0;
  std::size_t values_drawn = 0;
  std::size_t last_drawn = 0;
  for (std::size_t k = 0; k < deviations.size(); ++k) {
    if (counts[k] == 0) continue;
    const double count = static_cast<double>(counts[k]);
    sum += count * deviations[k];
    sum_squares += count * deviations[k] * deviations[k];
    ++values_drawn;
    last_drawn = k;
  }
  if (values_drawn == 1) {
    const double deviation = deviations[last_drawn];
    if (deviation == 0.0) return 0.0;
    return deviation > 0.0 ? std::numeric_limits<double>::infinity()
                           : -std::numeric_limits<double>::infinity();
  }
  const double size = static_cast<double>(n);
  const double variance = std::max(0.0, (sum_squares - sum * sum / size) / (size - 1.0));
  return (sum / size) / std::sqrt(variance / size);
}

// Quantile of sorted values by linear interpolation between order statistics at position
// level * (B - 1) (Hyndman and Fan's type 7, the default of R and numpy). An infinite order
// statistic is the limit of the interpolation: -inf below or +inf above the position wins
// (otherwise inf - inf would make it NaN).
double SortedQuantile(std::span<const double> sorted, double level) {
  const double position = std::clamp(level, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const std::size_t lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  if (fraction == 0.0 || sorted[lower] == sorted[upper]) return sorted[lower];
  if (std::isinf(sorted[lower]) && sorted[lower] < 0.0) return sorted[lower];
  if (std::isinf(sorted[upper]) && sorted[upper] > 0.0) return sorted[upper];
  return sorted[lower] + fraction * (sorted[upper] - sorted[lower]);
}

// `statistics` filled with the studentized statistics of resamples of n runs drawn from
// `sample`, whose mean is `mean`. One count buffer for all of them: nothing is allocated per
// resample.
void ResampleStudentized(const Histogram& sample, double mean, int64_t n, Rng& rng,
                         std::span<double> statistics) {
  std::vector<double> deviations;
  deviations.reserve(sample.size());
  for (const auto& [value, count] : sample) deviations.push_back(static_cast<double>(value) - mean);
  std::vector<int64_t> counts(sample.size());
  for (double& statistic : statistics) {
    DrawMultinomial(rng, n, sample, counts);
    statistic = StudentizedResample(deviations, counts, n);
  }
}

// Mean and standard error sd / sqrt(n) (sd with n - 1) of a sample of n >= 2 runs. The sum of
// the integer products is exact in doubles below 2^53; the spread is summed around the mean.
struct MeanAndError {
  double mean;
  double standard_error;
};

MeanAndError SampleMeanAndError(const Histogram& sample, int64_t n) {
  const double size = static_cast<double>(n);
  double sum = 0.0;
  for (const auto& [value, count] : sample) {
    sum += static_cast<double>(count) * static_cast<double>(value);
  }
  const double mean = sum / size;
  double sum_squares = 0.0;
  for (const auto& [value, count] : sample) {
    const double deviation = static_cast<double>(value) - mean;
    sum_squares += static_cast<double>(count) * deviation * deviation;
  }
  return {mean, std::sqrt(sum_squares / (size - 1.0) / size)};
}

}  // namespace

int64_t DrawBinomial(Rng& rng, int64_t trials, double p) {
  if (trials <= 0 || !(p > 0.0)) return 0;
  if (p >= 1.0) return trials;
  // Count the rarer outcome: the cost is then at most about trials / 2.
  if (p > 0.5) return trials - CountSuccessesBySkips(rng, trials, 1.0 - p);
  return CountSuccessesBySkips(rng, trials, p);
}

void DrawMultinomial(Rng& rng, int64_t trials, const Histogram& population,
                     std::span<int64_t> drawn) {
  std::fill(drawn.begin(), drawn.end(), int64_t{0});
  if (population.empty()) return;
  const std::size_t mode = MostFrequentCategory(population);
  // Category k's share of the draws not yet assigned is binomial with k's share of the count
  // not yet visited (the mode's count always among it, so the share is at most 1/2).
  int64_t unassigned = trials;
  int64_t unvisited_count = TotalCount(population);
  for (std::size_t k = 0; k < population.size() && unassigned > 0; ++k) {
    if (k == mode) continue;
    const int64_t count = population[k].second;
    const double share = static_cast<double>(count) / static_cast<double>(unvisited_count);
    drawn[k] = DrawBinomial(rng, unassigned, share);
    unassigned -= drawn[k];
    unvisited_count -= count;
  }
  drawn[mode] = unassigned;
}

Interval BootstrapMeanInterval(const Histogram& sample, double confidence, int resamples,
                               uint64_t seed) {
  const int64_t n = TotalCount(sample);
  if (n == 0 || resamples < 1 || !(confidence > 0.0 && confidence < 1.0)) return {kNaN, kNaN};
  if (sample.size() == 1) {
    const double value = static_cast<double>(sample.front().first);
    return {value, value};
  }
  const auto [mean, standard_error] = SampleMeanAndError(sample, n);

  Rng rng(seed, Stream::kBootstrap);
  std::vector<double> statistics(static_cast<std::size_t>(resamples));
  ResampleStudentized(sample, mean, n, rng, statistics);
  std::sort(statistics.begin(), statistics.end());

  // P(t* <= t_lo) = alpha / 2 and P(t* <= t_hi) = 1 - alpha / 2 stand for the same quantiles of
  // (mean - mu) / se, so mu lies in [mean - t_hi se, mean - t_lo se]. An infinite quantile (more
  // than alpha / 2 of the resamples of one value) leaves that end at the sample's range.
  const double tail = 0.5 * (1.0 - confidence);
  const double min = static_cast<double>(sample.front().first);
  const double max = static_cast<double>(sample.back().first);
  const double low = mean - SortedQuantile(statistics, 1.0 - tail) * standard_error;
  const double high = mean - SortedQuantile(statistics, tail) * standard_error;
  return {std::clamp(low, min, max), std::clamp(high, min, max)};
}

}  // namespace mrcov::engine
