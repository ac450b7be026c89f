#pragma once
// The report's findings (docs/statistics.md), each a hypothesis test on the statistics of the
// five report studies. REPORT.md prints them; the statistical regression tests evaluate them.
// Cells are named by axis value, never by grid index, and a comparison between cells uses the
// per-seed differences the study keeps (its "comparisons"): a paired test when the runs share
// their random streams, a two-sample test otherwise.

#include <map>
#include <string>
#include <vector>

#include "engine/hypothesis.h"
#include "engine/io/reference_json.h"

namespace mrcov::io {

// The summaries of the report studies, by study name.
using ReportStudies = std::map<std::string, Reference>;

struct Finding {
  std::string id;        // e.g. "vo_beats_baseline"
  std::string claim;     // the report's claim, in words
  bool holds = false;    // whether mrcov's statistics support it at the stated level
  engine::PValue p;      // of the test behind the verdict (see `test`)
  double level = 0.0;    // the significance level the verdict uses
  int64_t runs = 0;      // runs per cell the test used
  std::string test;      // which test, in words
  std::string why;       // why that test fits the data
  std::string evidence;  // the numbers
  std::string power;     // what the test can detect at this seed count
  std::string remark;    // for a finding that does not hold: what the numbers show instead
};

// The follow-up studies: a finding tested again on a study of its own, with more seeds that the
// report studies' runs did not use (studies/<name>.json; its reference beside theirs, when it
// has been run). Today one: Table 4.9's obstacle start [0, 8] alone.
inline constexpr const char* kFollowUpStudies[] = {"start_08_robot5"};

struct FollowUpFinding {
  std::string study;
  Finding finding;
};

// Bound on the fraction of runs with any collision for "VO avoids" findings.
inline constexpr double kRareCollisionBound = 0.15;

// Evaluates every finding; a study, a point or a comparison missing from `studies` is an
// InputError naming what is missing.
std::vector<Finding> EvaluateFindings(const ReportStudies& studies);

// The findings of the follow-up studies present in `studies`, in kFollowUpStudies order.
std::vector<FollowUpFinding> EvaluateFollowUps(const ReportStudies& studies);

// The index of the one point of `reference` whose axis values include every entry of `at`
// (an object, axis path -> value); InputError when not exactly one does.
size_t PointAt(const Reference& reference, const nlohmann::json& at);

}  // namespace mrcov::io
