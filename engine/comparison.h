#pragma once
// The comparisons a study declares, accumulated from its runs: for each, the value of the metric
// on side a and on side b at every seed index, and once the runs are in, the statistics of the
// per-seed differences a - b that the paired tests need (docs/statistics.md).

#include <cstdint>
#include <vector>

#include "engine/histogram.h"
#include "engine/statistics.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::engine {

struct ComparisonResult {
  // Both sides' runs share their random streams (common streams, or both sides in one cell):
  // seed index s of a and of b are one experiment seen twice, so the pairs are paired.
  bool paired = false;
  int64_t pairs = 0;        // seed indices where both sides have a value
  RunningStats difference;  // of a - b
  int64_t positive = 0;     // pairs with a > b
  int64_t negative = 0;     // pairs with a < b
  Histogram differences;    // counts only: the histogram of the integer differences
  // Counts only: the 2 x 2 table of "value > 0" on a and on b.
  int64_t a_only = 0, b_only = 0, both = 0, neither = 0;
};

class ComparisonAccumulator {
 public:
  explicit ComparisonAccumulator(const Study& study);

  // Any order; a job index seen twice keeps its last value.
  void Add(const JobResult& result);
  // One result per study.comparisons entry, from the seed indices both sides have.
  std::vector<ComparisonResult> Results() const;

 private:
  struct Side {
    const MetricDefinition* metric = nullptr;
    std::vector<double> values;  // per seed index; NaN until the run arrives or without a value
  };
  const Study& study_;
  std::vector<Side> a_, b_;  // per comparison
};

// Comparisons x seeds is bounded: the accumulator keeps two doubles per pair.
inline constexpr int64_t kMaxComparisonPairs = 25'000'000;

}  // namespace mrcov::engine
