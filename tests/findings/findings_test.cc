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
  std::vector<engine::Aggregate> cells;
  for (const engine::StudyPoint& point : study.points) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      cells.emplace_back(static_cast<int>(point.scenario.robots.starts.size()));
    }
  }
  engine::SweepOptions options;
  options.on_result = [&](const engine::JobResult& r) {
    cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
  };
  const engine::SweepOutcome outcome = engine::RunSweep(study, models, options);
  EXPECT_TRUE(outcome.missing.empty());
  const io::SweepReport report{study, cells, {}};
  return io::ParseReference(io::SummaryJson(report), name);
}

class ReportFindings : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    studies_ = new io::ReportStudies;
    for (const char* name :
         {"existing_vs_modified", "aggressiveness", "start_position", "iterations"}) {
      (*studies_)[name] = RunStudy(name, 200);
    }
    (*studies_)["safety_margin"] = RunStudy("safety_margin", 600);
    findings_ = new std::map<std::string, io::Finding>;
    for (const io::Finding& f : io::EvaluateFindings(*studies_)) (*findings_)[f.id] = f;
  }
  static void TearDownTestSuite() {
    delete studies_;
    delete findings_;
  }

  static const io::Finding& Get(const std::string& id) {
    const auto it = findings_->find(id);
    EXPECT_NE(it, findings_->end()) << id;
    return it->second;
  }

  static io::ReportStudies* studies_;
  static std::map<std::string, io::Finding>* findings_;
};

io::ReportStudies* ReportFindings::studies_ = nullptr;
std::map<std::string, io::Finding>* ReportFindings::findings_ = nullptr;

std::string Explain(const io::Finding& f) {
  return f.claim + ": p = " + std::to_string(f.p_value) + " (level " + std::to_string(f.level) +
         "), " + f.evidence;
}

// Findings the calibration must reproduce.
TEST_F(ReportFindings, ExistingCollidesMoreThanModified) {
  const io::Finding& f = Get("vo_beats_baseline");
  EXPECT_LE(f.level, 1e-6);
  EXPECT_TRUE(f.holds) << Explain(f);
}

TEST_F(ReportFindings, CollisionsRareAtAggressiveness1And5) {
  const io::Finding& f = Get("vo_rare_at_1_and_5");
  EXPECT_TRUE(f.holds) << Explain(f);
}

TEST_F(ReportFindings, Aggressiveness9CollidesMoreThan5) {
  const io::Finding& f = Get("aggressiveness_9_collides_more");
  EXPECT_TRUE(f.holds) << Explain(f);
}

TEST_F(ReportFindings, SafetyMargin1CollidesMoreThan5) {
  const io::Finding& f = Get("margin_1_collides_more");
  EXPECT_LE(f.level, 1e-6);
  EXPECT_TRUE(f.holds) << Explain(f);
}

TEST_F(ReportFindings, StartAt23GivesAboutNoCollisions) {
  const io::Finding& f = Get("start_23_none");
  EXPECT_TRUE(f.holds) << Explain(f);
}

TEST_F(ReportFindings, FiftyIterationsIncompleteFiveHundredAndThousandComplete) {
  const io::Finding& f = Get("iterations_50_incomplete");
  EXPECT_TRUE(f.holds) << Explain(f);
}

// What the model shows where the report's claim does not reproduce (REPORT.md says why): with
// the obstacle starting at [0, 8] robot 5, which starts 7.4 units away, does not collide more
// than the others; the fraction of runs with any collision stays below the rare bound.
TEST_F(ReportFindings, StartAt08Robot5DoesNotCollideMost) {
  const io::Finding& f = Get("start_08_robot5_most");
  EXPECT_FALSE(f.holds) << Explain(f);
  const io::ReferenceMetric* total =
      studies_->at("start_position").Find(2, "modified")->Find("total_collisions");
  ASSERT_NE(total, nullptr);
  // Exact binomial test at level 1e-3 of H1: fewer than 15% of runs collide.
  EXPECT_LT(engine::BinomialBelowPValue(total->nonzero, total->sample.n, io::kRareCollisionBound),
            1e-3);
}

TEST_F(ReportFindings, SafetyMargin20NoWorseThan5) {
  const io::Reference& margin = studies_->at("safety_margin");
  const io::ReferenceMetric* c20 = margin.Find(2, "modified")->Find("total_collisions");
  const io::ReferenceMetric* c5 = margin.Find(1, "modified")->Find("total_collisions");
  ASSERT_TRUE(c20 && c5);
  // One-sided Welch test at level 1e-3: margin 20 colliding more than 5 must not be shown.
  EXPECT_GE(engine::WelchGreaterPValue(c20->sample, c5->sample), 1e-3);
}

}  // namespace
}  // namespace mrcov
