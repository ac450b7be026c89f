// The report's findings (MODEL.md §5) as statistical regression tests: the five report studies
// are run here at a modest seed count and every finding is evaluated with the same hypothesis
// tests as results/REPORT.md (engine/io/findings.cc). A change to the engine that shifts one of
// these statistics past its level fails the suite.
//
// Seeds: 200 per point (600 for the safety-margin study, whose path-length effect is small).
// Levels: p < 1e-6 for "existing collides more than modified" and "margin 1 collides more than
// 5"; p < 1e-3 for the others, each stated in findings.cc beside its test.

#include <gtest/gtest.h>

#include <map>
#include <string>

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
  engine::SweepOptions options;
  options.on_result = [&](const engine::JobResult& r) {
    cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
  };
  const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
  EXPECT_TRUE(outcome.missing.empty());
  const io::SweepReport report{study, cells, {}};
  return io::ParseReference(io::SummaryJson(report), name);
}

std::string Explain(const io::Finding& f) {
  return f.claim + ": p = " + std::to_string(f.p_value) + " (level " + std::to_string(f.level) +
         "), " + f.evidence;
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

  // The findings the calibration must reproduce.
  EXPECT_LE(findings["vo_beats_baseline"].level, 1e-6);
  EXPECT_LE(findings["margin_1_collides_more"].level, 1e-6);
  for (const char* id :
       {"vo_beats_baseline", "vo_rare_at_1_and_5", "aggressiveness_9_collides_more",
        "margin_1_collides_more", "start_23_none", "iterations_50_incomplete"}) {
    EXPECT_TRUE(findings[id].holds) << Explain(findings[id]);
  }

  // What the model shows where the report's claim does not reproduce at this seed count
  // (REPORT.md and its follow-up study say more): with the obstacle starting at [0, 8], robot 5,
  // which starts 7.4 units away, is not significantly the robot colliding most, and collisions
  // stay rare (exact binomial test at level 1e-3 of H1: fewer than 15% of runs collide).
  const io::Finding& start_08 = findings["start_08_robot5_most"];
  EXPECT_FALSE(start_08.holds) << Explain(start_08);
  const io::ReferenceMetric* total =
      studies.at("start_position").Find(2, "modified")->Find("total_collisions");
  ASSERT_NE(total, nullptr);
  EXPECT_LT(engine::BinomialBelow(total->nonzero, total->sample.n, io::kRareCollisionBound).value(),
            1e-3);

  // Safety margin 20 against 5: a one-sided Welch test at level 1e-3 must not show more
  // collisions at 20.
  const io::Reference& margin = studies.at("safety_margin");
  const io::ReferenceMetric* c20 = margin.Find(2, "modified")->Find("total_collisions");
  const io::ReferenceMetric* c5 = margin.Find(1, "modified")->Find("total_collisions");
  ASSERT_TRUE(c20 && c5);
  EXPECT_GE(engine::WelchGreater(c20->sample, c5->sample).value(), 1e-3);
}

}  // namespace
}  // namespace mrcov
