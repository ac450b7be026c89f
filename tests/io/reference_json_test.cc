// Reference statistics read back: a summary.json whose integer fields were changed to values
// that are not integers or do not fit is refused with an InputError naming the file, never
// converted (an out-of-range float-to-int conversion is undefined behaviour).

#include "engine/io/reference_json.h"

#include <gtest/gtest.h>

#include "engine/io/input_error.h"
#include "engine/io/study_json.h"
#include "engine/io/sweep_output.h"
#include "engine/sweep.h"

namespace mrcov::io {
namespace {

nlohmann::json SmallSummary() {
  engine::Study study;
  study.name = "small";
  study.algorithms = {engine::Algorithm::kModified};
  study.seed_count = 2;
  study.points.push_back({{}, engine::Scenario{}});
  study.points[0].scenario.iterations = 10;
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  std::vector<engine::Aggregate> cells = engine::EmptyCells(study);
  engine::SweepOptions options;
  options.on_result = [&](const engine::JobResult& r) { cells[0].Add(r.summary); };
  engine::RunSweep(study, models, options);
  return SummaryJson({study, cells, {}});
}

TEST(ReferenceJson, IntegersThatDoNotFitAreRefused) {
  const nlohmann::json good = SmallSummary();
  EXPECT_EQ(ParseReference(good, "s.json").seed_count, 2);
  const auto refused = [](nlohmann::json bad, const char* what) {
    try {
      ParseReference(bad, "s.json");
      ADD_FAILURE() << "accepted " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
    }
  };
  nlohmann::json bad = good;
  bad["seeds"]["count"] = 1e30;
  refused(bad, "a count of 1e30");
  bad = good;
  bad["seeds"]["count"] = 4294967296LL;
  refused(bad, "a count beyond int");
  bad = good;
  bad["seeds"]["base"] = -1;
  refused(bad, "a negative base");
  bad = good;
  bad["results"][0]["metrics"][0]["robot"] = 2.5;
  refused(bad, "a fractional robot");
  bad = good;
  bad["results"][0]["point"] = -3;
  refused(bad, "a negative point");
}

// Values a sweep never writes, each refused naming its field: a check would otherwise judge
// against them (a negative count made the reference's mean read as 0).
TEST(ReferenceJson, ImpossibleStatisticsAreRefusedNamingTheField) {
  const nlohmann::json good = SmallSummary();
  const nlohmann::json& metrics = good["results"][0]["metrics"];
  size_t per_robot = 0;
  while (per_robot < metrics.size() && metrics[per_robot]["robot"].is_null()) ++per_robot;
  ASSERT_LT(per_robot, metrics.size());
  const auto refused = [&](size_t metric, const char* field, const nlohmann::json& value,
                           const std::string& expected) {
    nlohmann::json bad = good;
    bad["results"][0]["metrics"][metric][field] = value;
    try {
      ParseReference(bad, "s.json");
      ADD_FAILURE() << "accepted " << field << " = " << value.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "s.json: results[point 0, modified].metrics[" +
                                           std::to_string(metric) + "]." + field + ": expected " +
                                           expected + ", found " + value.dump());
    }
  };
  refused(0, "n", -5, "a count of runs >= 0");
  refused(0, "sd", -1, "a finite standard deviation >= 0");
  refused(per_robot, "robot", 0, "null or a robot from 1");
  refused(per_robot, "robot", -1, "null or a robot from 1");
}

// A metric's field of the wrong type, or missing, is refused naming the field; a metric that is not
// in the metric table (check would never look it up, leaving it untested without a word) is refused
// naming its name.
TEST(ReferenceJson, MetricsOfTheWrongTypeOrUnknownAreRefusedNamingThem) {
  const nlohmann::json good = SmallSummary();
  const auto message = [](const nlohmann::json& bad) {
    try {
      ParseReference(bad, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const nlohmann::json& metrics = good["results"][0]["metrics"];
  size_t whole = 0;  // the first whole-run metric
  while (whole < metrics.size() && !metrics[whole]["robot"].is_null()) ++whole;
  ASSERT_LT(whole, metrics.size());
  const std::string at =
      "s.json: results[point 0, modified].metrics[" + std::to_string(whole) + "]";
  nlohmann::json bad = good;
  bad["results"][0]["metrics"][whole]["mean"] = "x";
  EXPECT_EQ(message(bad), at + ".mean: expected a number, found the string \"x\"");
  bad = good;
  bad["results"][0]["metrics"][whole].erase("n");
  EXPECT_EQ(message(bad), at + ".n: expected an integer, found none");
  bad = good;
  bad["results"][0]["metrics"][whole]["n"] = 1.5;
  EXPECT_EQ(message(bad), at + ".n: expected an integer that fits its field, found 1.5");
  bad = good;
  bad["results"][0]["metrics"][whole]["name"] = "colisions";
  EXPECT_EQ(message(bad), at + ".name: expected a whole-run metric of mrcov's metric table, "
                               "found \"colisions\"");
  // A whole-run metric's name given a robot.
  bad = good;
  const std::string name = metrics[whole]["name"];
  bad["results"][0]["metrics"][whole]["robot"] = 1;
  EXPECT_EQ(
      message(bad),
      at + ".name: expected a per-robot metric of mrcov's metric table, found \"" + name + "\"");
}

}  // namespace
}  // namespace mrcov::io
