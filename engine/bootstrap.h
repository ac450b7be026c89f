#pragma once
// Confidence intervals for the mean of non-negative, zero-inflated counts (collisions): a
// Student t interval there dips below zero and misses the mean mostly from below, because the
// sample's mean and its standard deviation rise and fall together. The studentized bootstrap
// (bootstrap-t) takes the quantiles of t = (mean - mu) / se from the resamples instead of from
// Student's distribution, so the interval follows that skew; resampled from the sample's
// histogram with mrcov's own generator and a fixed seed.

#include <cstdint>
#include <span>

#include "engine/histogram.h"
#include "engine/rng.h"
#include "engine/statistics.h"

namespace mrcov::engine {

inline constexpr int kBootstrapResamples = 2000;
inline constexpr uint64_t kBootstrapSeed = 0x626f6f74;  // "boot"

// Bootstrap-t interval of the mean of `sample` at `confidence` from `resamples` resamples drawn
// with Rng(seed, Stream::kBootstrap): each resample's t* = (mean* - mean) / (sd* / sqrt(n)) (sd
// with n - 1, its mean and sd from its multinomial counts), and with t_lo, t_hi the
// (1 - confidence) / 2 and (1 + confidence) / 2 quantiles of t* (type 7),
// [mean - t_hi se, mean - t_lo se], se = sd / sqrt(n) of the sample. A resample of one value
// only has sd* = 0 and t* = +inf or -inf as that value lies above or below the mean (0 on it):
// kept, not skipped, since skipping them would drop the resamples that show the tail's
// sparseness. Both ends are then clamped to [min, max] of the sample, the support of the
// resample means; an end beyond it (an infinite t quantile, when more than (1 - confidence) / 2
// of the resamples are of one value, e.g. n = 200 runs with at most 3 non-zero) is that bound.
//
// Measured coverage of the 95 % interval on the zero-inflated collision counts of
// tests/stats/bootstrap_test.cc (mean 0.0675, 97.2 % zeros), missing below / above:
//   n = 10 000 runs (24 000 samples): 94.5 % (2.8 / 2.7 %); BCa 94.35 % (2.6 / 3.0 %), Student t
//     94.5 % (3.9 / 1.6 %); as wide as the t interval (0.99 times);
//   n = 1000 (8000 samples): 94.5 % (3.0 / 2.5 %); BCa 93.3 % (3.7 / 3.0 %), t 92.1 %
//     (7.1 / 0.8 %); 1.12 times as wide as t (BCa 1.05);
//   n = 200 (8000 samples): 97.8 % (0.7 / 1.6 %); BCa 90.8 % (7.0 / 2.3 %), t 83.6 %
//     (16.2 / 0.2 %); for the one sample in six with at most 3 non-zero runs the upper end is
//     the sample's maximum, which makes the mean width 6.5 times t's (BCa 1.2).
//
// A pure function of its arguments. Degenerate samples: empty -> {NaN, NaN}; n = 1 or every
// value equal -> the point interval {x, x}. Fewer than one resample or a confidence outside
// (0, 1): {NaN, NaN}.
Interval BootstrapMeanInterval(const Histogram& sample, double confidence,
                               int resamples = kBootstrapResamples, uint64_t seed = kBootstrapSeed);

// --- The samplers behind the resamples: exact up to the rounding of the uniform and the
// logarithm, not approximations (no normal or Poisson stand-in for a binomial) ---

// Binomial(trials, p), at a cost proportional to the rarer outcome's count: geometric skips
// from one success to the next (or from failure to failure when p > 1/2).
int64_t DrawBinomial(Rng& rng, int64_t trials, double p);

// Multinomial: `trials` draws with replacement from the histogram `population`, category k
// drawn with probability count_k / (sum of counts). Writes how often each category was drawn
// to `drawn` (one entry per category). Conditional binomials, the most frequent category
// taking the remainder, so the cost grows with the draws outside it.
void DrawMultinomial(Rng& rng, int64_t trials, const Histogram& population,
                     std::span<int64_t> drawn);

}  // namespace mrcov::engine
