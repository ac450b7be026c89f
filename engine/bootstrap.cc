#include "engine/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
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

std::vector<int64_t> Counts(const Histogram& histogram) {
  std::vector<int64_t> counts;
  counts.reserve(histogram.size());
  for (const auto& [value, count] : histogram) counts.push_back(count);
  return counts;
}

// sum(count_k * value_k) / n. Accumulated in doubles in category order: every partial sum of
// integer products below 2^53 is exact, so a resample with the sample's own counts gives the
// sample's mean bit for bit, and ties with it are recognised.
double HistogramMean(const Histogram& categories, std::span<const int64_t> counts, int64_t n) {
  double sum = 0.0;
  for (std::size_t k = 0; k < categories.size(); ++k) {
    sum += static_cast<double>(counts[k]) * static_cast<double>(categories[k].first);
  }
  return sum / static_cast<double>(n);
}

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Efron's acceleration from the jackknife of the mean, in closed form: leaving out x_i moves
// the mean by (xbar - x_i) / (n - 1), so a = sum (x_i - xbar)^3 / (6 (sum (x_i - xbar)^2)^1.5),
// the sums taken over the histogram. The sample has at least two distinct values.
double JackknifeAcceleration(const Histogram& sample, double mean) {
  double sum_squares = 0.0;
  double sum_cubes = 0.0;
  for (const auto& [value, count] : sample) {
    const double deviation = static_cast<double>(value) - mean;
    sum_squares += static_cast<double>(count) * deviation * deviation;
    sum_cubes += static_cast<double>(count) * deviation * deviation * deviation;
  }
  return sum_cubes / (6.0 * std::pow(sum_squares, 1.5));
}

// z0 = Phi^-1 of the fraction of resample means below the sample mean, ties counted as half.
// When every resample falls on one side the fraction is taken as 1/(2B) from the edge (as if
// half a resample fell on the other side), so z0 stays finite and the interval is the extreme
// resamples rather than NaN.
double BiasCorrection(std::span<const double> sorted_means, double mean) {
  const auto below = std::lower_bound(sorted_means.begin(), sorted_means.end(), mean);
  const auto above = std::upper_bound(below, sorted_means.end(), mean);
  const double resamples = static_cast<double>(sorted_means.size());
  const double fraction = (static_cast<double>(below - sorted_means.begin()) +
                           0.5 * static_cast<double>(above - below)) /
                          resamples;
  const double edge = 0.5 / resamples;
  return NormalQuantile(std::clamp(fraction, edge, 1.0 - edge));
}

// The BCa level of the normal quantile z: Phi(z0 + w / (1 - a w)), w = z0 + z. The map grows
// with w up to the pole w = 1 / a, where it reaches 1 (a > 0) or 0 (a < 0); beyond the pole the
// formula would fold back, so a level past it is the limit. Since |a| < 1/6 for the mean, the
// pole needs |z0 + z| > 6: a high confidence and nearly every resample on one side.
double AdjustedLevel(double z0, double acceleration, double z) {
  const double w = z0 + z;
  const double denominator = 1.0 - acceleration * w;
  if (denominator <= 0.0) return w > 0.0 ? 1.0 : 0.0;
  return NormalCdf(z0 + w / denominator);
}

// Quantile of sorted values by linear interpolation between order statistics at position
// level * (B - 1) (Hyndman and Fan's type 7, the default of R and numpy).
double SortedQuantile(std::span<const double> sorted, double level) {
  const double position = std::clamp(level, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const std::size_t lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  return sorted[lower] + fraction * (sorted[upper] - sorted[lower]);
}

// `means` filled with the means of resamples of n runs drawn from `sample`. One count buffer
// for all of them: nothing is allocated per resample.
void ResampleMeans(const Histogram& sample, int64_t n, Rng& rng, std::span<double> means) {
  std::vector<int64_t> counts(sample.size());
  for (double& mean : means) {
    DrawMultinomial(rng, n, sample, counts);
    mean = HistogramMean(sample, counts, n);
  }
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
  const double mean = HistogramMean(sample, Counts(sample), n);

  Rng rng(seed, Stream::kBootstrap);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  ResampleMeans(sample, n, rng, means);
  std::sort(means.begin(), means.end());
  if (means.front() == means.back()) return {means.front(), means.back()};

  const double z0 = BiasCorrection(means, mean);
  const double acceleration = JackknifeAcceleration(sample, mean);
  const double z_high = NormalQuantile(0.5 + 0.5 * confidence);
  return {SortedQuantile(means, AdjustedLevel(z0, acceleration, -z_high)),
          SortedQuantile(means, AdjustedLevel(z0, acceleration, z_high))};
}

}  // namespace mrcov::engine
