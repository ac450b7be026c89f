#include "engine/hypothesis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

#include "engine/statistics.h"

namespace mrcov::engine {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// p-values

PValue Certain() { return {0.0, false}; }  // p = 1: no evidence at all

PValue FromNaturalLog(double log_p) {
  return ExactPValueLog10(std::min(log_p, 0.0) / std::numbers::ln10);
}

// Two significant digits of 10^log10 as mantissa in [1, 10) and decimal exponent, rounded in
// log space so that it also works far below a double's range.
void SplitDecimal(double log10, double& mantissa, int64_t& exponent) {
  exponent = static_cast<int64_t>(std::floor(log10));
  mantissa = std::round(std::pow(10.0, log10 - static_cast<double>(exponent)) * 10.0) / 10.0;
  if (mantissa >= 10.0) {
    mantissa = 1.0;
    ++exponent;
  }
}

std::string FormatScientificFromLog10(double log10) {
  double mantissa;
  int64_t exponent;
  SplitDecimal(log10, mantissa, exponent);
  char digits[32];
  // printf's %g drops a zero decimal: "1e-612", not "1.0e-612".
  if (mantissa == std::floor(mantissa)) {
    std::snprintf(digits, sizeof digits, "%.0f", mantissa);
  } else {
    std::snprintf(digits, sizeof digits, "%.1f", mantissa);
  }
  char text[64];
  std::snprintf(text, sizeof text, "%se%c%02lld", digits, exponent < 0 ? '-' : '+',
                static_cast<long long>(std::llabs(exponent)));
  return text;
}

// ---------------------------------------------------------------------------------------------
// The normal distribution

// P(Z > z), from erfc so that a far tail keeps its relative accuracy (1 - Phi(z) would not).
double NormalUpperTail(double z) { return 0.5 * std::erfc(z / std::numbers::sqrt2); }

double NormalCdf(double z) { return NormalUpperTail(-z); }

// ---------------------------------------------------------------------------------------------
// Discrete distributions in log space, accurate for counts up to ~1e15: the binomial pmf by
// Loader's saddle-point form (a difference of lgamma values of 1e7 would cancel away eight
// digits), the hypergeometric pmf from three binomial ones.

// log(n!) - log(sqrt(2 pi n) (n / e)^n), the error of Stirling's formula.
double StirlingError(double n) {
  if (n <= 15.0) {
    return std::lgamma(n + 1.0) - (n + 0.5) * std::log(n) + n -
           0.5 * std::log(2.0 * std::numbers::pi);
  }
  // The asymptotic series; at n = 16 the first omitted term is below 1e-16.
  const double r = 1.0 / n;
  const double r2 = r * r;
  return r * (1.0 / 12 - r2 * (1.0 / 360 - r2 * (1.0 / 1260 - r2 * (1.0 / 1680 - r2 / 1188))));
}

// x log(x / m) + m - x, without the cancellation of its two halves when x is close to m.
double DevianceTerm(double x, double m) {
  if (std::abs(x - m) < 0.1 * (x + m)) {
    const double v = (x - m) / (x + m);
    double sum = (x - m) * v;
    double power = 2.0 * x * v;
    for (int j = 1; j < 1000; ++j) {
      power *= v * v;
      const double next = sum + power / (2 * j + 1);
      if (next == sum) break;
      sum = next;
    }
    return sum;
  }
  return x * std::log(x / m) + m - x;
}

// log P(X = k) for X ~ Binomial(n, p), q = 1 - p given separately so that neither loses digits.
double LogBinomialPmf(int64_t k, int64_t n, double p, double q) {
  if (k < 0 || k > n) return -kInfinity;
  if (n == 0) return 0.0;
  const auto nd = static_cast<double>(n);
  const auto kd = static_cast<double>(k);
  if (k == 0) return q == 0.0 ? -kInfinity : nd * (p < 0.5 ? std::log1p(-p) : std::log(q));
  if (k == n) return p == 0.0 ? -kInfinity : nd * (q < 0.5 ? std::log1p(-q) : std::log(p));
  if (p == 0.0 || q == 0.0) return -kInfinity;
  const double rest = nd - kd;
  return StirlingError(nd) - StirlingError(kd) - StirlingError(rest) - DevianceTerm(kd, nd * p) -
         DevianceTerm(rest, nd * q) -
         0.5 * (std::log(2.0 * std::numbers::pi) + std::log(kd) + std::log(rest) - std::log(nd));
}

// A unimodal discrete distribution on [low, high], given by its log pmf and the ratio of
// neighbouring probabilities: ratio_up(x) = P(x + 1) / P(x), ratio_down(x) = P(x - 1) / P(x).
template <class LogPmf, class RatioUp, class RatioDown>
struct Discrete {
  int64_t low;
  int64_t high;
  LogPmf log_pmf;
  RatioUp ratio_up;
  RatioDown ratio_down;
};

// sum_{j} P(j) / P(start) from `start` away from the mode (step +1 or -1) up to `end`,
// stopping once a term can no longer change the sum: the terms decrease, eventually faster
// than geometrically.
template <class Ratio>
double RelativeTailSum(int64_t start, int64_t end, int step, Ratio ratio) {
  double sum = 1.0;
  double term = 1.0;
  for (int64_t j = start; j != end; j += step) {
    term *= ratio(j);
    sum += term;
    if (term <= 1e-20 * sum) break;
  }
  return sum;
}

// log P(X >= k). The tail not containing the mode is summed term by term from its end nearest
// the mode; a tail that contains the mode is 1 minus the other tail.
template <class D>
double LogUpperTail(const D& d, int64_t k) {
  if (k <= d.low) return 0.0;
  if (k > d.high) return -kInfinity;
  if (k == d.high || d.ratio_up(k) <= 1.0) {
    return d.log_pmf(k) + std::log(RelativeTailSum(k, d.high, +1, d.ratio_up));
  }
  const double below = std::exp(d.log_pmf(k - 1)) * RelativeTailSum(k - 1, d.low, -1, d.ratio_down);
  return std::log1p(-std::min(below, 1.0));
}

template <class LogPmf, class RatioUp, class RatioDown>
Discrete<LogPmf, RatioUp, RatioDown> MakeDiscrete(int64_t low, int64_t high, LogPmf log_pmf,
                                                  RatioUp up, RatioDown down) {
  return {low, high, log_pmf, up, down};
}

// log P(X >= k) for X ~ Binomial(n, p), q = 1 - p.
double LogBinomialUpperTail(int64_t k, int64_t n, double p, double q) {
  const double odds = p / q;
  const auto nd = static_cast<double>(n);
  const auto binomial = MakeDiscrete(
      0, n, [=](int64_t x) { return LogBinomialPmf(x, n, p, q); },
      [=](int64_t x) { return (nd - static_cast<double>(x)) / static_cast<double>(x + 1) * odds; },
      [=](int64_t x) {
        return static_cast<double>(x) / (nd - static_cast<double>(x) + 1.0) / odds;
      });
  return LogUpperTail(binomial, k);
}

// log P(X >= k) for the number X of successes in `draws` draws without replacement from a
// population of `population` holding `successes`.
double LogHypergeometricUpperTail(int64_t k, int64_t population, int64_t successes, int64_t draws) {
  const int64_t failures = population - successes;
  const double p = static_cast<double>(draws) / static_cast<double>(population);
  const double q = static_cast<double>(population - draws) / static_cast<double>(population);
  const double log_all = LogBinomialPmf(draws, population, p, q);
  const auto s = static_cast<double>(successes);
  const auto f = static_cast<double>(failures);
  const auto n = static_cast<double>(draws);
  const auto hypergeometric = MakeDiscrete(
      std::max<int64_t>(0, draws - failures), std::min(draws, successes),
      [=](int64_t x) {
        return LogBinomialPmf(x, successes, p, q) + LogBinomialPmf(draws - x, failures, p, q) -
               log_all;
      },
      [=](int64_t x) {
        const auto xd = static_cast<double>(x);
        return (s - xd) * (n - xd) / ((xd + 1.0) * (f - n + xd + 1.0));
      },
      [=](int64_t x) {
        const auto xd = static_cast<double>(x);
        return xd * (f - n + xd) / ((s - xd + 1.0) * (n - xd + 1.0));
      });
  return LogUpperTail(hypergeometric, k);
}

// ---------------------------------------------------------------------------------------------
// Histograms of signed differences, walked in order of |d|

// Calls visit(magnitude, positive_count, negative_count) for every distinct |d| > 0 in
// ascending order, merging the negative half (walked backwards) with the positive half;
// returns the number of zeros.
template <class Visit>
int64_t ForEachMagnitude(const Histogram& h, Visit visit) {
  const auto first_nonnegative =
      std::lower_bound(h.begin(), h.end(), int64_t{0},
                       [](const auto& entry, int64_t value) { return entry.first < value; });
  int64_t zeros = 0;
  auto positive = first_nonnegative;
  if (positive != h.end() && positive->first == 0) {
    zeros = positive->second;
    ++positive;
  }
  auto negative = first_nonnegative;  // one past the next negative entry to visit
  while (positive != h.end() || negative != h.begin()) {
    const bool has_negative = negative != h.begin();
    const int64_t negative_magnitude = has_negative ? -std::prev(negative)->first : 0;
    if (positive != h.end() && (!has_negative || positive->first <= negative_magnitude)) {
      const bool tied = has_negative && positive->first == negative_magnitude;
      visit(positive->first, positive->second, tied ? std::prev(negative)->second : 0);
      if (tied) --negative;
      ++positive;
    } else {
      visit(negative_magnitude, int64_t{0}, std::prev(negative)->second);
      --negative;
    }
  }
  return zeros;
}

// ---------------------------------------------------------------------------------------------
// Exact conditional null distributions of the rank statistics, given the ties
//
// Both count outcomes (sign assignments, subsets) with a statistic at most a cutoff and above
// it, the mass above being kept in its own absorbing state so that either tail comes out as a
// sum of positive counts, without a cancelling 1 - P. The counts are doubles: integers below
// 2^53 exactly, beyond that to ~1e-16 relative per addition, and all of them together (2^n,
// C(N, m)) stay below a double's range (2^1024) for the sample sizes the exact branches take.

struct TailCounts {
  double at_most = 0.0;  // outcomes with statistic <= cutoff
  double above = 0.0;    // outcomes with statistic > cutoff
};

// C(t, k) for k = 0..t (to ~1e-16 t relative beyond 2^53).
std::vector<double> BinomialRow(int64_t t) {
  std::vector<double> row(static_cast<size_t>(t) + 1);
  row[0] = 1.0;
  for (int64_t k = 0; k < t; ++k) {
    row[k + 1] = row[k] * static_cast<double>(t - k) / static_cast<double>(k + 1);
  }
  return row;
}

// A tie group of the signed-rank statistic: `count` differences sharing the rank `rank` (the
// doubled mid-rank divided by the common divisor of all ranks).
struct RankGroup {
  int64_t rank;
  int64_t count;
};

// Over the 2^n sign assignments of the groups' differences (each positive or negative
// independently), the number whose sum of ranks of positive differences is <= cutoff, and > it.
// Groups in ascending order of rank. While few sums are reachable (a few large tie groups: the
// common case of small integer differences) the groups are convolved with their binomial rows
// state by state; once that would cost more than a dense shift-and-add per difference over the
// reachable range, the rest is dense. States above the cutoff never come back (ranks are positive).
TailCounts CountSignedRankSums(const std::vector<RankGroup>& groups, int64_t cutoff) {
  TailCounts result;
  const auto size = static_cast<size_t>(cutoff) + 1;
  // Buffers kept between calls: a fresh allocation of this size costs more in page faults than
  // the DP in additions.
  thread_local std::vector<double> counts_buffer, next_buffer;
  thread_local std::vector<int64_t> support, next_support;
  std::vector<double>& counts = counts_buffer;
  std::vector<double>& next = next_buffer;
  counts.assign(size, 0.0);
  bool next_clear = false;
  support.assign(1, 0);
  counts[0] = 1.0;
  int64_t reach = 0;  // no state above it is non-zero
  bool dense = false;
  double above = 0.0;
  for (const RankGroup& g : groups) {
    // The sparse step costs ~4 |support| (t + 1) (a scatter), the dense one t times the
    // reachable range; once dense, the support is no longer tracked.
    const int64_t dense_range = std::min(reach + g.count * g.rank / 2, cutoff) + 1;
    if (4 * static_cast<int64_t>(support.size()) * (g.count + 1) > g.count * dense_range) {
      dense = true;
    }
    if (dense) {
      for (int64_t i = 0; i < g.count; ++i) {
        double moved = 0.0;  // states pushed above the cutoff by this difference
        for (int64_t s = std::max<int64_t>(cutoff - g.rank + 1, 0); s <= reach; ++s) {
          moved += counts[s];
        }
        above = 2.0 * above + moved;
        const int64_t new_reach = std::min(reach + g.rank, cutoff);
        double* to = counts.data() + g.rank;
        const double* from = counts.data();
        for (int64_t s = new_reach - g.rank; s >= 0; --s) to[s] += from[s];
        reach = new_reach;
      }
      continue;
    }
    const std::vector<double> row = BinomialRow(g.count);
    std::vector<double> row_tail(row.size() + 1, 0.0);  // sum of row[k..]
    for (size_t k = row.size(); k-- > 0;) row_tail[k] = row_tail[k + 1] + row[k];
    if (!next_clear) next.assign(size, 0.0);
    next_clear = true;  // the sparse step leaves the buffer it read all zero
    above = std::ldexp(above, static_cast<int>(g.count));
    next_support.clear();
    for (const int64_t s : support) {
      const double c = counts[s];
      counts[s] = 0.0;
      for (int64_t k = 0; k <= g.count; ++k) {
        const int64_t to = s + k * g.rank;
        if (to > cutoff) {
          above += c * row_tail[k];
          break;
        }
        if (next[to] == 0.0) next_support.push_back(to);
        next[to] += row[k] * c;
      }
    }
    counts.swap(next);
    support.swap(next_support);
    reach = *std::max_element(support.begin(), support.end());
  }
  for (int64_t s = 0; s <= reach; ++s) result.at_most += counts[s];
  result.above = above;
  return result;
}

// kMaxExactWilcoxon: the dense part of the DP costs ~n^3 / 6 additions at worst (p near 1/2,
// every |d| distinct or in pairs), ~1 ms at n = 300; tied small integers, the common case, cost
// far less (~0.15 ms for 300 non-zero differences of collision counts).

// p = P(W2 >= observed) from the counts of one tail and the total.
PValue RatioPValue(double tail, double total) {
  if (!(tail < total)) return Certain();
  const double ratio = tail / total;
  if (ratio >= std::numeric_limits<double>::min()) return ExactPValue(ratio);
  return ExactPValueLog10(std::log10(tail) - std::log10(total));
}

// `groups` with doubled mid-ranks, `twice_w_plus` the doubled positive rank sum, n differences.
PValue WilcoxonExact(std::vector<RankGroup> groups, int64_t n, int64_t twice_w_plus) {
  int64_t divisor = 0;
  for (const RankGroup& g : groups) divisor = std::gcd(divisor, g.rank);
  for (RankGroup& g : groups) g.rank /= divisor;
  const int64_t w = twice_w_plus / divisor;
  const int64_t total = n * (n + 1) / divisor;  // every rank positive
  if (w == 0) return Certain();
  // P(W >= w) directly (the mass above w - 1) or, by the symmetry of sign flips, as
  // P(W <= total - w): whichever needs fewer states.
  if (w - 1 <= total - w) {
    const TailCounts c = CountSignedRankSums(groups, w - 1);
    return RatioPValue(c.above, c.at_most + c.above);
  }
  const TailCounts c = CountSignedRankSums(groups, total - w);
  return RatioPValue(c.at_most, c.at_most + c.above);
}

// A tie group of the pooled samples of the rank-sum test: `count` equal values, `below` pooled
// values below them.
struct PooledGroup {
  int64_t count;
  int64_t below;
};

// Over the C(N, m) ways to choose which m of the N pooled values form the tracked sample, the
// number whose statistic U2 / divisor is <= cutoff, and > it; U2 is twice the tracked sample's
// U: each tracked value counts 2 per untracked value below it and 1 per untracked value tied
// with it. Row j of the table holds the counts with j values tracked so far, by statistic;
// rows are updated in place from the top down, each one spread to the rows above it
// before rows below add to it.
TailCounts CountTrackedSubsets(const std::vector<PooledGroup>& groups, int64_t pooled, int64_t m,
                               int64_t cutoff, int64_t divisor) {
  TailCounts result;
  const auto width = static_cast<size_t>(cutoff) + 1;
  thread_local std::vector<double> table;  // kept between calls, as in CountSignedRankSums
  table.assign(static_cast<size_t>(m + 1) * width, 0.0);
  std::vector<double> above(static_cast<size_t>(m) + 1, 0.0);
  std::vector<int64_t> reach(static_cast<size_t>(m) + 1, -1);  // -1: an empty row
  table[0] = 1.0;
  reach[0] = 0;
  for (const PooledGroup& g : groups) {
    const std::vector<double> row_weights = BinomialRow(g.count);
    const int64_t left_after = pooled - g.below - g.count;
    // Rows that could not reach m even with every remaining value are dropped.
    const int64_t lowest = std::max<int64_t>(0, m - (pooled - g.below));
    for (int64_t j = std::min(g.below, m); j >= lowest; --j) {
      if (reach[j] < 0 && above[j] == 0.0) continue;  // nothing to spread
      const double* from = table.data() + static_cast<size_t>(j) * width;
      for (int64_t k = std::min(g.count, m - j); k >= 1 && j + k + left_after >= m; --k) {
        const int64_t shift = k * (2 * (g.below - j) + g.count - k) / divisor;
        const double weight = row_weights[k];
        const int64_t kept = std::min(reach[j], cutoff - shift);
        if (kept >= 0) {
          double* to = table.data() + static_cast<size_t>(j + k) * width + shift;
          for (int64_t u = 0; u <= kept; ++u) to[u] += weight * from[u];
        }
        double moved = 0.0;
        for (int64_t u = std::max<int64_t>(kept + 1, 0); u <= reach[j]; ++u) moved += from[u];
        above[j + k] += weight * (above[j] + moved);
        if (kept >= 0) reach[j + k] = std::max(reach[j + k], kept + shift);
      }
    }
  }
  const double* last = table.data() + static_cast<size_t>(m) * width;
  for (int64_t u = 0; u <= reach[m]; ++u) result.at_most += last[u];
  result.above = above[m];
  return result;
}

// kMaxExactMannWhitney: the table has (m + 1) (cutoff + 1) cells, each spread ~once per tie
// group and value chosen from it: ~2 ms at worst at N = 100.

// P(U2_a >= twice_u) over the C(n_a + n_b, n_a) equally likely splits of the pooled values.
PValue MannWhitneyExact(const std::vector<PooledGroup>& groups, int64_t na, int64_t nb,
                        int64_t twice_u) {
  if (twice_u == 0) return Certain();
  // With every group of odd size U2 is even (k (t - k) is): count U instead of 2U.
  int64_t divisor = 2;
  for (const PooledGroup& g : groups) {
    if (g.count % 2 == 0) divisor = 1;
  }
  const int64_t u = twice_u / divisor;
  const int64_t total = 2 * na * nb / divisor;  // U_a + U_b
  // Track a: the mass above u - 1; or track b: P(U_b <= total - u). The smaller table.
  const int64_t pooled = na + nb;
  if ((na + 1) * u <= (nb + 1) * (total - u + 1)) {
    const TailCounts c = CountTrackedSubsets(groups, pooled, na, u - 1, divisor);
    return RatioPValue(c.above, c.at_most + c.above);
  }
  const TailCounts c = CountTrackedSubsets(groups, pooled, nb, total - u, divisor);
  return RatioPValue(c.at_most, c.at_most + c.above);
}

// ---------------------------------------------------------------------------------------------
// Student t

PValue StudentTGreater(double t, double dof) {
  return ApproximatePValue(StudentTUpperTail(t, dof));
}

// One sample's variance of the mean, s^2 / n.
double VarianceOfMean(const SampleSummary& s) { return s.sd * s.sd / static_cast<double>(s.n); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// p-values

double PValue::value() const { return std::pow(10.0, log10); }

bool PValue::Below(double level) const {
  if (!(level > 0.0)) return false;
  // A bound is below the level only if the whole range it leaves open is.
  return bound ? log10 <= std::log10(level) : log10 < std::log10(level);
}

PValue ExactPValue(double p) {
  if (!(p < 1.0)) return Certain();  // also NaN: no evidence
  if (p <= 0.0) return {-kInfinity, false};
  return {std::log10(p), false};
}

PValue ExactPValueLog10(double log10_p) {
  if (!(log10_p < 0.0)) return Certain();
  return {log10_p, false};
}

PValue ApproximatePValue(double p) {
  if (p < kApproximationResolution) return {std::log10(kApproximationResolution), true};
  return ExactPValue(p);
}

std::string FormatPValue(const PValue& p) {
  if (p.bound) {
    char text[32];
    std::snprintf(text, sizeof text, "< %.2g", p.value());
    return text;
  }
  if (p.log10 == -kInfinity) return "0";
  // Within a double's normal range printf rounds the value itself; below, the logarithm.
  if (p.log10 >= -300.0) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2g", p.value());
    return text;
  }
  return FormatScientificFromLog10(p.log10);
}

// ---------------------------------------------------------------------------------------------
// Continuous metrics

double StudentTUpperTail(double t, double dof) {
  if (std::isnan(t) || !(dof > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // P(|T| > |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
  const double half = 0.5 * RegularizedIncompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
  return t >= 0 ? half : 1.0 - half;
}

PValue WelchGreater(const SampleSummary& a, const SampleSummary& b) {
  if (a.n < 2 || b.n < 2) return Certain();  // no variance to estimate
  const double va = VarianceOfMean(a);
  const double vb = VarianceOfMean(b);
  const double difference = a.mean - b.mean;
  if (va + vb == 0.0) return difference > 0 ? ExactPValue(0.0) : Certain();
  // Welch-Satterthwaite degrees of freedom.
  const double dof =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.n - 1) + vb * vb / static_cast<double>(b.n - 1));
  return StudentTGreater(difference / std::sqrt(va + vb), dof);
}

PValue PairedTGreater(const SampleSummary& differences) {
  if (differences.n < 2) return Certain();
  if (differences.sd == 0.0) return differences.mean > 0 ? ExactPValue(0.0) : Certain();
  const double se = differences.sd / std::sqrt(static_cast<double>(differences.n));
  return StudentTGreater(differences.mean / se, static_cast<double>(differences.n - 1));
}

// ---------------------------------------------------------------------------------------------
// Paired designs

PValue SignTestGreater(int64_t positive, int64_t negative) {
  if (positive < 0 || negative < 0) return Certain();
  return FromNaturalLog(LogBinomialUpperTail(positive, positive + negative, 0.5, 0.5));
}

PValue McNemarExactGreater(int64_t a_only, int64_t b_only) {
  return SignTestGreater(a_only, b_only);
}

PValue WilcoxonSignedRankGreater(const Histogram& differences) {
  // One pass: the doubled positive rank sum with mid-ranks, the count, the tie groups and the
  // ties' correction sum t^3 - t, each from the cumulative counts.
  int64_t nonzero = 0;
  double positive_rank_sum = 0.0;
  double tie_cubes = 0.0;  // sum over tied groups of t^3 - t
  int64_t twice_w_plus = 0;
  std::vector<RankGroup> groups;
  ForEachMagnitude(differences, [&](int64_t, int64_t pos, int64_t neg) {
    const int64_t tied = pos + neg;
    const double mid_rank = static_cast<double>(nonzero) + 0.5 * static_cast<double>(tied + 1);
    positive_rank_sum += static_cast<double>(pos) * mid_rank;
    const auto t = static_cast<double>(tied);
    tie_cubes += (t - 1.0) * t * (t + 1.0);
    if (nonzero + tied <= kMaxExactWilcoxon) {
      const int64_t twice_rank = 2 * nonzero + tied + 1;
      twice_w_plus += pos * twice_rank;
      groups.push_back({twice_rank, tied});
    }
    nonzero += tied;
  });
  if (nonzero == 0) return Certain();
  if (nonzero <= kMaxExactWilcoxon) return WilcoxonExact(std::move(groups), nonzero, twice_w_plus);
  const auto n = static_cast<double>(nonzero);
  const double mean = n * (n + 1.0) / 4.0;
  const double variance = (n * (n + 1.0) * (2.0 * n + 1.0) - 0.5 * tie_cubes) / 24.0;
  return ApproximatePValue(NormalUpperTail((positive_rank_sum - mean) / std::sqrt(variance)));
}

// ---------------------------------------------------------------------------------------------
// Unpaired designs

PValue MannWhitneyGreater(const Histogram& a, const Histogram& b) {
  // U counts the pairs (x from a, y from b) with x > y, ties as 1/2: summed value by value, it
  // needs no ranks and does not cancel. The tie-corrected variance is written as
  // sum t (n - t)(n + t) / (n (n - 1)) instead of (n + 1) - sum (t^3 - t) / (n (n - 1)), which
  // would cancel when nearly every value ties.
  int64_t na = 0, nb = 0;
  for (const auto& [value, count] : a) na += count;
  for (const auto& [value, count] : b) nb += count;
  if (na == 0 || nb == 0) return Certain();
  const auto n = static_cast<double>(na + nb);
  double u = 0.0;
  double spread = 0.0;  // sum t (n - t)(n + t)
  double b_below = 0.0;
  const bool exact = na + nb <= kMaxExactMannWhitney;
  std::vector<PooledGroup> groups;
  int64_t twice_u = 0;
  int64_t pooled_below = 0;
  int64_t b_below_count = 0;
  auto ia = a.begin();
  auto ib = b.begin();
  while (ia != a.end() || ib != b.end()) {
    const int64_t value = std::min(ia != a.end() ? ia->first : std::numeric_limits<int64_t>::max(),
                                   ib != b.end() ? ib->first : std::numeric_limits<int64_t>::max());
    const double ca =
        ia != a.end() && ia->first == value ? static_cast<double>((ia++)->second) : 0.0;
    const double cb =
        ib != b.end() && ib->first == value ? static_cast<double>((ib++)->second) : 0.0;
    u += ca * (b_below + 0.5 * cb);
    b_below += cb;
    const double t = ca + cb;
    spread += t * (n - t) * (n + t);
    if (exact) {
      const auto ta = static_cast<int64_t>(ca);
      const auto tb = static_cast<int64_t>(cb);
      twice_u += ta * (2 * b_below_count + tb);
      groups.push_back({ta + tb, pooled_below});
      pooled_below += ta + tb;
      b_below_count += tb;
    }
  }
  if (spread == 0.0) return Certain();  // every value tied
  if (exact) return MannWhitneyExact(groups, na, nb, twice_u);
  const auto product = static_cast<double>(na) * static_cast<double>(nb);
  const double sd = std::sqrt(product / 12.0 * spread / (n * (n - 1.0)));
  // The continuity correction takes half a unit off U: the upper tail then includes the whole
  // probability mass at the observed U (scipy subtracts it whatever the sign of U - mean).
  return ApproximatePValue(NormalUpperTail((u - product / 2.0 - 0.5) / sd));
}

PValue FisherExactGreater(int64_t a_yes, int64_t a_n, int64_t b_yes, int64_t b_n) {
  if (a_n <= 0 || b_n <= 0 || a_yes < 0 || b_yes < 0 || a_yes > a_n || b_yes > b_n) {
    return Certain();
  }
  return FromNaturalLog(LogHypergeometricUpperTail(a_yes, a_n + b_n, a_yes + b_yes, a_n));
}

PValue BinomialBelow(int64_t successes, int64_t trials, double bound) {
  if (trials <= 0 || successes >= trials || !(bound > 0.0)) return Certain();
  if (successes < 0 || bound >= 1.0) return ExactPValue(0.0);
  // P(X <= k | p) = P(n - X >= n - k), n - X ~ Binomial(n, 1 - p).
  return FromNaturalLog(LogBinomialUpperTail(trials - successes, trials, 1.0 - bound, bound));
}

// ---------------------------------------------------------------------------------------------
// Families and power

double BonferroniZ(double family_alpha, int64_t tests) {
  return NormalQuantile(1.0 - family_alpha / (2.0 * static_cast<double>(tests > 0 ? tests : 1)));
}

double NormalPower(double effect, double sd, int64_t n, double level) {
  const double shift = effect * std::sqrt(static_cast<double>(n)) / sd;
  return NormalCdf(shift - NormalQuantile(1.0 - level));
}

int64_t RunsForPower(double effect, double sd, double level, double power) {
  if (!(effect > 0.0) || !std::isfinite(sd) || sd < 0.0) return 0;
  if (!(level > 0.0 && level < 1.0) || !(power > 0.0 && power < 1.0)) return 0;
  if (sd == 0.0) return 1;
  // The closed form, then a step or two so that the computed power itself decides.
  const double root = (NormalQuantile(1.0 - level) + NormalQuantile(power)) * sd / effect;
  const double estimate = std::ceil(std::max(root, 0.0) * std::max(root, 0.0));
  if (!(estimate < 1e18)) return 0;
  auto n = std::max<int64_t>(1, static_cast<int64_t>(estimate));
  while (n > 1 && NormalPower(effect, sd, n - 1, level) >= power) --n;
  while (NormalPower(effect, sd, n, level) < power) ++n;
  return n;
}

}  // namespace mrcov::engine
