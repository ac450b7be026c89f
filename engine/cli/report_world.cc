#include "engine/cli/report_world.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "engine/cli/text_format.h"
#include "engine/greater_test.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"
#include "engine/io/sweep_output.h"

namespace mrcov::cli {
namespace {

// Every comparison of the section is one test of one family, decided by Holm's step-down
// procedure at this level: the chance of any false "holds" in the section is at most 1%.
constexpr double kFamilyLevel = 0.01;

struct Tested {
  std::string study;
  const io::ReferenceComparison* comparison;
  std::string test;
  engine::PValue p;
  bool holds = false;
};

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

// The subsection of the suite studies/many_obstacles.json: one row per comparison of its
// studies, whose references are `suite`.
std::string ManyObstaclesSubsection(const std::vector<io::Reference>& suite,
                                    const std::vector<Tested>& tests) {
  std::vector<std::string> models, counts, seeds, commits;
  for (const char* model : kManyObstaclesModels) models.push_back(std::string("\"") + model + "\"");
  for (int count : kManyObstaclesCounts) counts.push_back(std::to_string(count));
  for (const io::Reference& r : suite) {
    seeds.push_back(std::to_string(r.seed_count));
    commits.push_back(r.commit);
  }
  std::vector<Tested> own;
  for (const Tested& t : tests) {
    for (const io::Reference& r : suite) {
      if (t.study == r.study) own.push_back(t);
    }
  }
  std::string md =
      std::string("\n### ") + kManyObstaclesSuite + "\n\n`studies/" + kManyObstaclesSuite +
      ".json`, a suite of one study per obstacle motion model (" + Listed(models) +
      "; docs/model.md) and count (" + Listed(counts) +
      " obstacles): the report's coverage scenario among the obstacles under vo and "
      "orca, each study declaring the one comparison the literature review's order "
      "of the methods gives, H1 total_collisions of vo > total_collisions of orca. " +
      std::to_string(suite.size()) + " studies, " + Distinct(seeds) + " seeds per point, commit " +
      Distinct(commits) + ". H1 holds in " + std::to_string(Holding(own)) + " of their " +
      std::to_string(own.size()) + " comparisons.\n\n";
  md += "| study | metric | a | b | pairs | mean a - b | test | p | H1 (Holm, level " +
        Fixed(kFamilyLevel, 2) + ") |\n|---|---|---|---|---:|---:|---|---:|---|\n";
  for (const io::Reference& r : suite) {
    for (const Tested& t : own) {
      if (t.study == r.study) md += "| " + r.study + " | " + Columns(r, t);
    }
  }
  // Where every seed gives the same difference, the pairs are one outcome repeated: the test
  // counts them as independent evidence, which the reader should know.
  std::vector<std::string> constant, constant_holding;
  for (const Tested& t : own) {
    if (t.comparison->pairs < 2 || t.comparison->difference.sd != 0) continue;
    constant.push_back(t.study);
    if (t.holds) constant_holding.push_back(t.study);
  }
  if (!constant.empty()) {
    md += "\nIn " + std::to_string(constant.size()) + " of these comparisons (" + Listed(constant) +
          ") every seed gave the same difference a - b (standard deviation 0): their pairs repeat "
          "one value of a - b, so their p-values" +
          (constant_holding.empty() ? std::string()
                                    : " and the \"holds\" of " + Listed(constant_holding)) +
          " speak for that one value, not for a variation between runs.\n";
  }
  return md;
}

}  // namespace

std::string WorldSection(const std::string& folder) {
  std::vector<io::Reference> references;
  std::vector<std::string> descriptions;
  for (const char* study : kWorldStudies) {
    const std::string file = folder + "/world/" + study + ".json";
    if (!std::filesystem::exists(file)) continue;
    references.push_back(io::LoadReference(file));
    const nlohmann::json summary = io::ParseJson(io::ReadFile(file), file);
    descriptions.push_back(summary.at("study").value("description", std::string()));
  }
  std::vector<io::Reference> suite;
  for (const char* model : kManyObstaclesModels) {
    for (int count : kManyObstaclesCounts) {
      const std::string file = folder + "/world/" + kManyObstaclesSuite + "/" + model + "_" +
                               std::to_string(count) + ".json";
      if (std::filesystem::exists(file)) suite.push_back(io::LoadReference(file));
    }
  }
  if (references.empty() && suite.empty()) return "";
  std::vector<Tested> tests;
  for (const std::vector<io::Reference>* group : {&references, &suite}) {
    for (const io::Reference& r : *group) {
      for (const io::ReferenceComparison& c : r.comparisons) {
        tests.push_back({r.study, &c, "", {}, false});
        Test(r, tests.back());
      }
    }
  }
  Decide(tests);

  std::string md =
      "## The world beyond the report\n\n"
      "Static obstacles, unicycle kinematics, limited, noisy sensing and many moving obstacles "
      "(docs/model.md), each a study (or a suite of studies) of `studies/` whose declared "
      "comparisons are tested here, each one-sided with H1 "
      "\"a > b\" by the test its row names (on the per-seed differences a - b where both sides "
      "share their seeds: Wilcoxon's signed-rank test for counts, the paired t-test otherwise; "
      "docs/statistics.md). The " +
      std::to_string(tests.size()) +
      " tests are one family, decided by Holm's step-down procedure at level " +
      Fixed(kFamilyLevel, 2) + "; H1 holds in " + std::to_string(Holding(tests)) + " of them.\n";
  for (size_t s = 0; s < references.size(); ++s) {
    const io::Reference& r = references[s];
    md += "\n### " + r.study + "\n\n" + descriptions[s] + " " + std::to_string(r.seed_count) +
          " seeds per point, commit " + r.commit + ".\n\n";
    md += "| metric | a | b | pairs | mean a - b | test | p | H1 (Holm, level " +
          Fixed(kFamilyLevel, 2) + ") |\n|---|---|---|---:|---:|---|---:|---|\n";
    for (const Tested& t : tests) {
      if (t.study == r.study) md += "| " + Columns(r, t);
    }
  }
  if (!suite.empty()) md += ManyObstaclesSubsection(suite, tests);
  return md;
}

}  // namespace mrcov::cli
