#include "engine/cli/report_tests.h"

#include <algorithm>

#include "engine/cli/text_format.h"
#include "engine/greater_test.h"
#include "engine/io/input_error.h"
#include "engine/io/sweep_output.h"

namespace mrcov::cli {
namespace {

std::string SideLabel(const io::Reference& r, const io::ReferenceSide& side) {
  const std::string label =
      side.point < r.point_labels.size() ? r.point_labels[side.point] : std::string("?");
  return io::ComparisonSideLabel(label, side.algorithm, side.robot);
}

const io::ReferenceMetric& SideMetric(const io::Reference& r, const io::ReferenceComparison& c,
                                      const io::ReferenceSide& side) {
  const io::ReferenceCell* cell = r.Find(side.point, side.algorithm);
  const io::ReferenceMetric* metric = cell ? cell->Find(c.metric, side.robot) : nullptr;
  if (!metric)
    throw io::InputError(r.file, "results", c.metric + " of every compared cell", "none");
  return *metric;
}

}  // namespace

// The one-sided test of H1 "a > b" that fits the comparison, as the study's summary.md picks it.
// The sides' samples are looked up (and required) only for the unpaired tests, which read them.
void Test(const io::Reference& r, Tested& t) {
  const io::ReferenceComparison& c = *t.comparison;
  static const io::ReferenceMetric kUnread;
  const io::ReferenceMetric& a = c.paired ? kUnread : SideMetric(r, c, c.a);
  const io::ReferenceMetric& b = c.paired ? kUnread : SideMetric(r, c, c.b);
  const engine::GreaterTestResult result = engine::TestGreater({.paired = c.paired,
                                                                .counts = c.counts,
                                                                .differences = c.differences,
                                                                .difference = c.difference,
                                                                .a_histogram = a.histogram,
                                                                .a_summary = a.sample,
                                                                .b_histogram = b.histogram,
                                                                .b_summary = b.sample});
  t.test = engine::GreaterTestName(result.kind);
  t.p = result.p;
}

// Holm: the k p-values ascending, the i-th (from 0) holds at level / (k - i) while every
// smaller one did.
void Decide(std::vector<Tested>& tests) {
  std::vector<size_t> order(tests.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return tests[a].p.log10 < tests[b].p.log10; });
  for (size_t i = 0; i < order.size(); ++i) {
    Tested& t = tests[order[i]];
    t.holds = t.p.Below(kFamilyLevel / static_cast<double>(order.size() - i));
    if (!t.holds) break;
  }
}

// A comparison's columns from its metric to its verdict, as both tables of the section print them.
std::string Columns(const io::Reference& r, const Tested& t) {
  const io::ReferenceComparison& c = *t.comparison;
  return c.metric + " | " + SideLabel(r, c.a) + " | " + SideLabel(r, c.b) + " | " +
         std::to_string(c.pairs) + " | " +
         (c.pairs > 0 ? Fixed(c.difference.mean, 4) : std::string("-")) + " | " + t.test + " | " +
         engine::FormatPValue(t.p) + " | " + (t.holds ? "**holds**" : "not shown") + " |\n";
}

// The distinct values of `values`, in their first order, joined by ", ".
std::string Distinct(const std::vector<std::string>& values) {
  std::vector<std::string> seen;
  std::string text;
  for (const std::string& v : values) {
    if (std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
    text += (seen.empty() ? "" : ", ") + v;
    seen.push_back(v);
  }
  return text;
}

// `items` as prose: "a", "a and b", "a, b and c".
std::string Listed(const std::vector<std::string>& items) {
  std::string text;
  for (size_t i = 0; i < items.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  }
  return text;
}

size_t Holding(const std::vector<Tested>& tests) {
  return static_cast<size_t>(
      std::count_if(tests.begin(), tests.end(), [](const Tested& t) { return t.holds; }));
}

}  // namespace mrcov::cli
