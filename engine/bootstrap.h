#pragma once
// Confidence intervals for the mean of non-negative, zero-inflated counts (collisions): a
// Student t interval there dips below zero and covers far less often than it says. The
// bias-corrected and accelerated (BCa) bootstrap, resampled from the sample's histogram with
// mrcov's own generator and a fixed seed, respects the support and corrects the skew.

#include <cstdint>

#include "engine/histogram.h"
#include "engine/statistics.h"

namespace mrcov::engine {

inline constexpr int kBootstrapResamples = 2000;
inline constexpr uint64_t kBootstrapSeed = 0x626f6f74;  // "boot"

// BCa interval of the mean of `sample` at `confidence` from `resamples` resamples drawn with
// Rng(seed). A pure function of its arguments. Degenerate samples: empty -> {NaN, NaN};
// n = 1 or every value equal -> the point interval {x, x}.
Interval BootstrapMeanInterval(const Histogram& sample, double confidence,
                               int resamples = kBootstrapResamples,
                               uint64_t seed = kBootstrapSeed);

}  // namespace mrcov::engine
