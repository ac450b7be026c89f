#include "engine/comparison.h"

#include <cmath>
#include <limits>
#include <map>

#include "engine/metrics.h"

namespace mrcov::engine {
namespace {

bool SameCell(const ComparisonSide& a, const ComparisonSide& b) {
  return a.point == b.point && a.algorithm == b.algorithm;
}

}  // namespace

ComparisonAccumulator::ComparisonAccumulator(const Study& study) : study_(study) {
  const auto seeds = static_cast<size_t>(study.seed_count);
  for (const Comparison& c : study.comparisons) {
    const MetricDefinition* metric = FindMetric(c.metric, c.a.robot >= 0);
    a_.push_back({metric, std::vector<double>(seeds, std::numeric_limits<double>::quiet_NaN())});
    b_.push_back({FindMetric(c.metric, c.b.robot >= 0), a_.back().values});
  }
}

void ComparisonAccumulator::Add(const JobResult& result) {
  const JobIndex& at = result.index;
  const auto seed = static_cast<size_t>(at.seed_index);
  for (size_t c = 0; c < study_.comparisons.size(); ++c) {
    const Comparison& comparison = study_.comparisons[c];
    for (auto [side, values] :
         {std::pair{&comparison.a, &a_[c]}, std::pair{&comparison.b, &b_[c]}}) {
      if (side->point == at.point && side->algorithm == at.algorithm) {
        values->values[seed] = values->metric->value(result.summary, side->robot);
      }
    }
  }
}

std::vector<ComparisonResult> ComparisonAccumulator::Results() const {
  std::vector<ComparisonResult> results;
  for (size_t c = 0; c < study_.comparisons.size(); ++c) {
    const Comparison& comparison = study_.comparisons[c];
    ComparisonResult r;
    r.paired = study_.streams == Streams::kCommon || SameCell(comparison.a, comparison.b);
    const bool counts = a_[c].metric->counts && b_[c].metric->counts;
    std::map<int64_t, int64_t> differences;
    for (size_t s = 0; s < a_[c].values.size(); ++s) {
      const double a = a_[c].values[s];
      const double b = b_[c].values[s];
      if (std::isnan(a) || std::isnan(b)) continue;
      ++r.pairs;
      r.difference.Add(a - b);
      r.positive += a > b ? 1 : 0;
      r.negative += a < b ? 1 : 0;
      if (!counts) continue;
      ++differences[std::llround(a - b)];
      r.a_only += a > 0 && b <= 0 ? 1 : 0;
      r.b_only += a <= 0 && b > 0 ? 1 : 0;
      r.both += a > 0 && b > 0 ? 1 : 0;
      r.neither += a <= 0 && b <= 0 ? 1 : 0;
    }
    r.differences.assign(differences.begin(), differences.end());
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace mrcov::engine
