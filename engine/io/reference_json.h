#pragma once
// Reference statistics: a sweep's summary.json read back, for `mrcov check` and REPORT.md.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/aggregate.h"
#include "engine/histogram.h"
#include "engine/hypothesis.h"

namespace mrcov::io {

struct ReferenceMetric {
  std::string name;
  int robot = -1;  // 0-based; -1 for a whole-run metric
  engine::SampleSummary sample;
  int64_t nonzero = -1;         // runs with a non-zero value, for counts; -1 otherwise
  engine::Histogram histogram;  // counts only: the runs by value (empty in older summaries)
};

struct ReferenceCell {
  size_t point = 0;
  std::string algorithm;
  std::vector<ReferenceMetric> metrics;
  // (value, runs) pairs of total_collisions, ascending values; empty in older summaries.
  std::vector<std::pair<int, int64_t>> total_collisions_histogram;

  const ReferenceMetric* Find(const std::string& name, int robot = -1) const;
};

struct ReferenceSide {
  size_t point = 0;
  std::string algorithm;
  int robot = -1;  // 0-based; -1 for a whole-run metric
};

// A comparison of summary.json: the per-seed differences a - b of one metric.
struct ReferenceComparison {
  std::string metric;
  ReferenceSide a, b;
  bool paired = false;
  int64_t pairs = 0;
  engine::SampleSummary difference;
  int64_t positive = 0, negative = 0, zero = 0;
  bool counts = false;  // the fields below are present
  engine::Histogram differences;
  int64_t a_only = 0, b_only = 0, both = 0, neither = 0;
};

struct Reference {
  std::string file;
  std::string study;
  std::string commit;
  int seed_count = 0;
  uint64_t base_seed = 0;
  std::string streams = "independent";  // older summaries had independent streams only
  std::vector<std::string> point_labels;
  // ParseReference only (not the streamed pieces): each point's axis values (an object, axis
  // path -> value) and its whole scenario as JSON text.
  std::vector<nlohmann::json> point_values;
  std::vector<std::string> point_scenarios;
  std::vector<ReferenceComparison> comparisons;
  std::vector<std::string> algorithms;
  std::vector<ReferenceCell> cells;  // point-major, as in summary.json

  const ReferenceCell* Find(size_t point, const std::string& algorithm) const;
};

// An integer of type T, refused with a JSON type error (turned into an InputError naming the
// file by the readers) when `value` is not an integer or does not fit: mrcov writes these
// fields, and a changed file must not reach an undefined conversion.
template <typename T>
T Integer(const nlohmann::json& value) {
  const bool fits = value.is_number_unsigned()  ? std::in_range<T>(value.get<uint64_t>())
                    : value.is_number_integer() ? std::in_range<T>(value.get<int64_t>())
                                                : false;
  if (!fits) {
    throw nlohmann::json::type_error::create(
        302, "expected an integer that fits its field, found " + value.dump(), &value);
  }
  return value.get<T>();
}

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
