#pragma once
// What a study's summaries are made from, fed every run's result in any order: each cell's
// aggregate (point x algorithm, point-major) and the comparisons' pairs. A sweep, a merge of
// shards, a resumed journal and the Python sweep all add their results through here.

#include <vector>

#include "engine/aggregate.h"
#include "engine/comparison.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::engine {

struct StudyTotals {
  explicit StudyTotals(const Study& study)
      : study(&study), cells(EmptyCells(study)), comparisons(study) {}

  void Add(const JobResult& r) {
    cells[r.index.point * study->algorithms.size() + r.index.algorithm].Add(r.summary);
    comparisons.Add(r);
  }

  const Study* study;
  std::vector<Aggregate> cells;
  ComparisonAccumulator comparisons;
};

}  // namespace mrcov::engine
