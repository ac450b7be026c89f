#include "engine/cli/report_world.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "engine/cli/report_tests.h"
#include "engine/cli/text_format.h"
#include "engine/greater_test.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"
#include "engine/io/sweep_output.h"

namespace mrcov::cli {
namespace {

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
      " obstacles): the report's coverage scenario, its robots' starts moved by Gaussian "
      "noise of 0.01 per axis and run (task.start_noise) so that every seed is a run of its "
      "own, among the obstacles under vo and orca, each study declaring the one comparison the "
      "literature review's order "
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

// A signed-rank test can hold where the mean difference is negative (differences in favour of a
// that outrank, but sum to less than, those in favour of b). A reader who sees "holds" beside a
// negative mean should be told which question was answered.
std::string NegativeMeansThatHold(const std::vector<Tested>& tests) {
  std::vector<std::string> studies;
  for (const Tested& t : tests) {
    const io::ReferenceComparison& c = *t.comparison;
    if (t.holds && c.pairs > 0 && c.difference.mean < 0.0) studies.push_back(t.study);
  }
  if (studies.empty()) return "";
  return "\nH1 holds with a negative mean difference a - b in " + Listed(studies) +
         ": Wilcoxon's signed-rank test asks whether the differences lie above zero by their "
         "ranks (whether the positive ones outrank the negative ones), not whether their mean "
         "does. There the differences in favour of a outweigh those in favour of b by rank, "
         "while those in favour of b are the larger in sum: their rows say that a tends to be "
         "the larger, not that it is the larger on average.\n";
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
  md += NegativeMeansThatHold(tests);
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
