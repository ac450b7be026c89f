#pragma once
// Confidence intervals for the mean of non-negative, zero-inflated counts (collisions): a
// Student t interval there dips below zero and covers far less often than it says. The
// bias-corrected and accelerated (BCa) bootstrap, resampled from the sample's histogram with
// mrcov's own generator and a fixed seed, respects the support and corrects the skew.

#include <cstdint>
#include <span>

#include "engine/histogram.h"
#include "engine/rng.h"
#include "engine/statistics.h"

namespace mrcov::engine {

inline constexpr int kBootstrapResamples = 2000;
inline constexpr uint64_t kBootstrapSeed = 0x626f6f74;  // "boot"

// BCa interval of the mean of `sample` at `confidence` from `resamples` resamples drawn with
// Rng(seed, Stream::kBootstrap). A pure function of its arguments. Degenerate samples: empty ->
// {NaN, NaN}; n = 1 or every value equal -> the point interval {x, x}. Fewer than one resample or a
// confidence outside (0, 1): {NaN, NaN}.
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
