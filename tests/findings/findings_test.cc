// The report's findings (MODEL.md §5) as statistical regression tests: the five report studies
// are run here at a modest seed count and every finding is evaluated with the same hypothesis
// tests as results/REPORT.md (engine/io/findings.cc). A change to the engine that shifts one of
// these statistics past its level fails the suite.
//
// Seeds: 200 per point (600 for the safety-margin study, whose path-length effect is small), in
// the studies' paired design (common streams). Tests and levels as in findings.cc: Wilcoxon
// signed-rank on per-seed differences for collision comparisons, exact binomial for fractions,
// paired t for path length; p < 1e-6 for "existing collides more than modified" and "margin 1
// collides more than 5", p < 1e-3 for the others.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "engine/comparison.h"
#include "engine/io/findings.h"
#include "engine/io/study_json.h"
#include "engine/io/sweep_output.h"
#include "engine/sweep.h"

namespace mrcov {
namespace {

io::Reference RunStudy(const std::string& name, int seeds) {
  const std::string file = std::string(MRCOV_SOURCE_DIR) + "/studies/" + name + ".json";
  io::StudyChanges changes;
  changes.seed_count = seeds;
  const engine::Study study = io::LoadStudy(file, changes);
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
  engine::ComparisonAccumulator comparisons(study);
  engine::SweepOptions options;
  options.on_result = [&](const engine::JobResult& r) {
    cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
    comparisons.Add(r);
  };
  const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
  EXPECT_TRUE(outcome.missing.empty());
  const io::SweepReport report{study, cells, {}, comparisons.Results()};
  return io::ParseReference(io::SummaryJson(report), name);
}

std::string Explain(const io::Finding& f) {
  return f.claim + ": p = " + engine::FormatPValue(f.p) + " (level " + std::to_string(f.level) +
         "), " + f.evidence + "; " + f.power;
}

// One test for all findings: the studies are run once (CTest starts a process per test).
TEST(ReportFindings, HoldAsCalibrated) {
  io::ReportStudies studies;
  for (const char* name :
       {"existing_vs_modified", "aggressiveness", "start_position", "iterations"}) {
    studies[name] = RunStudy(name, 200);
  }
  studies["safety_margin"] = RunStudy("safety_margin", 600);
  std::map<std::string, io::Finding> findings;
  for (const io::Finding& f : io::EvaluateFindings(studies)) findings[f.id] = f;
  ASSERT_EQ(findings.size(), 8u);

  // The findings the calibration must reproduce, each at its level.
  EXPECT_LE(findings["vo_beats_baseline"].level, 1e-6);
  EXPECT_LE(findings["margin_1_collides_more"].level, 1e-6);
  for (const char* id :
       {"vo_beats_baseline", "vo_rare_at_1_and_5", "aggressiveness_9_collides_more",
        "margin_1_collides_more", "start_23_none", "iterations_50_incomplete"}) {
    EXPECT_TRUE(findings[id].holds) << Explain(findings[id]);
  }
  // Comparisons inside a study are paired: the tests say so.
  EXPECT_NE(findings["vo_beats_baseline"].test.find("Wilcoxon signed-rank"), std::string::npos);
  EXPECT_NE(findings["margin_20_no_worse_longer"].test.find("paired t-test"), std::string::npos);

  // What the model shows where the report's claims need not reproduce: with the obstacle
  // starting at [0, 8] collisions stay rare (exact binomial test at level 1e-3 of H1: fewer
  // than 15% of runs collide), and a margin of 20 collides no more than 5 (one-sided paired
  // t-test at level 1e-3 of H1: the mean difference per run is below 0.2).
  const io::Reference& start = studies.at("start_position");
  const io::ReferenceMetric* total =
      start.Find(io::PointAt(start, {{"obstacles[0].start", {0, 8}}}), "modified")
          ->Find("total_collisions");
  ASSERT_NE(total, nullptr);
  EXPECT_TRUE(
      engine::BinomialBelow(total->nonzero, total->sample.n, io::kRareCollisionBound).Below(1e-3));
  const io::Reference& margin = studies.at("safety_margin");
  const size_t m20 = io::PointAt(margin, {{"avoidance.safety_margin", 20}});
  const size_t m5 = io::PointAt(margin, {{"avoidance.safety_margin", 5}});
  const io::ReferenceComparison* twenty_vs_five = nullptr;
  for (const io::ReferenceComparison& c : margin.comparisons) {
    if (c.metric == "total_collisions" && c.a.point == m20 && c.b.point == m5) twenty_vs_five = &c;
  }
  ASSERT_NE(twenty_vs_five, nullptr);
  EXPECT_TRUE(twenty_vs_five->paired);
  const engine::SampleSummary& d = twenty_vs_five->difference;
  EXPECT_TRUE(engine::PairedTGreater({d.n, 0.2 - d.mean, d.sd}).Below(1e-3))
      << "collisions at 20 - at 5: " << d.mean << " +- " << d.sd;

  // The findings the model need not reproduce (Table 4.9's robot 5, Table 4.13's longer paths)
  // are evaluated and reported with their power, whichever way they come out.
  for (const char* id : {"start_08_robot5_most", "margin_20_no_worse_longer"}) {
    const io::Finding& f = findings[id];
    EXPECT_EQ(f.runs, std::string(id) == "start_08_robot5_most" ? 200 : 600) << Explain(f);
    EXPECT_FALSE(f.power.empty()) << Explain(f);
    EXPECT_LE(f.p.log10, 0.0) << Explain(f);
  }
}

}  // namespace
}  // namespace mrcov
