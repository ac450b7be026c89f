// A sweep's summaries: summary.json written element by element is the JSON tree's own text.

#include "engine/io/sweep_output.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/sweep.h"

namespace mrcov::io {
namespace {

// Two points of a shortened reference scenario, both algorithms, two seeds, swept.
struct SmallSweep {
  engine::Study study;
  std::vector<engine::Aggregate> cells;

  SmallSweep() {
    study.name = "small";
    study.description = "two \"points\"";
    study.algorithms = {engine::Algorithm::kExisting, engine::Algorithm::kModified};
    study.seed_count = 2;
    study.axes = {"obstacles[0].aggressiveness"};
    for (const char* a : {"1", "9.5"}) {
      engine::StudyPoint p;
      p.axis_values = {a};
      p.scenario.iterations = 20;
      p.scenario.obstacles[0].aggressiveness = std::stod(a);
      study.points.push_back(p);
    }
    cells = engine::EmptyCells(study);
    engine::SweepOptions options;
    options.on_result = [&](const engine::JobResult& r) {
      cells[r.index.point * study.algorithms.size() + r.index.algorithm].Add(r.summary);
    };
    engine::RunSweep(study, engine::CompileStudy(study), options);
  }
};

TEST(WriteSummaryJson, WritesTheTreesDump) {
  const SmallSweep s;
  const SweepReport report{s.study, s.cells, {.threads = 2, .wall_seconds = 1.5, .runs = 8}};
  std::ostringstream out;
  WriteSummaryJson(out, report);
  EXPECT_EQ(out.str(), SummaryJson(report).dump(2) + "\n");
}

TEST(WriteSummaryJson, OnePointWithoutAxes) {
  SmallSweep s;
  s.study.axes.clear();
  s.study.points.resize(1);
  s.study.points[0].axis_values.clear();
  s.cells.erase(s.cells.begin() + 2, s.cells.end());
  const SweepReport report{s.study, s.cells, {}};
  std::ostringstream out;
  WriteSummaryJson(out, report);
  EXPECT_EQ(out.str(), SummaryJson(report).dump(2) + "\n");
}

}  // namespace
}  // namespace mrcov::io
