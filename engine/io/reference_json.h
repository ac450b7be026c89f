#pragma once
// Reference statistics: a sweep's summary.json read back, for `mrcov check` and REPORT.md.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/aggregate.h"
#include "engine/hypothesis.h"

namespace mrcov::io {

struct ReferenceMetric {
  std::string name;
  int robot = -1;  // 0-based; -1 for a whole-run metric
  engine::SampleSummary sample;
  int64_t nonzero = -1;  // runs with a non-zero value, for counts; -1 otherwise
};

struct ReferenceCell {
  size_t point = 0;
  std::string algorithm;
  std::vector<ReferenceMetric> metrics;
  // (value, runs) pairs of total_collisions, ascending values; empty in older summaries.
  std::vector<std::pair<int, int64_t>> total_collisions_histogram;

  const ReferenceMetric* Find(const std::string& name, int robot = -1) const;
};

struct Reference {
  std::string file;
  std::string study;
  std::string commit;
  int seed_count = 0;
  uint64_t base_seed = 0;
  std::vector<std::string> point_labels;
  std::vector<std::string> algorithms;
  std::vector<ReferenceCell> cells;  // point-major, as in summary.json

  const ReferenceCell* Find(size_t point, const std::string& algorithm) const;
};

// Reads a summary.json written by `mrcov sweep`; InputError on anything else.
Reference LoadReference(const std::string& file);
// The same from the parsed JSON (`file` names it in errors).
Reference ParseReference(const nlohmann::json& root, const std::string& file);

// ParseReference in parts, for a summary.json read element by element: everything but the
// point labels and cells (from `root`, whose "points" and "results" may be left empty), the
// label of an element of "points", and an element of "results".
Reference ParseReferenceHead(const nlohmann::json& root, const std::string& file);
std::string ParseReferenceLabel(const nlohmann::json& point, const std::string& file);
ReferenceCell ParseReferenceCell(const nlohmann::json& result, const std::string& file);

// The same shape from an in-memory aggregate.
engine::SampleSummary SummaryOf(const engine::RunningStats& stats);

}  // namespace mrcov::io
