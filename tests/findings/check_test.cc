// `mrcov check` against the committed reference statistics: every shipped study passes, and a
// small change of a model parameter is reported. The rerun uses fresh seeds (after the
// reference's) and a Bonferroni bound for a family-wise false-alarm rate of 1e-3, so a
// correct engine fails the first test with probability about 1e-3 per study. The studies of the
// world beyond the report are checked against results/reference/world/, the suite
// studies/many_obstacles.json study by study against its references in
// results/reference/world/many_obstacles/, with a family-wise rate of 1e-3 over the whole suite,
// and so are the scale suite's smaller studies against results/reference/scale/.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "engine/cli/report_world.h"

namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

Result RunMrcov(const std::string& arguments) {
  const std::string command = std::string(MRCOV_BINARY) + " " + arguments + " 2>/dev/null";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string Study(const std::string& name) {
  return std::string(MRCOV_SOURCE_DIR) + "/studies/" + name + ".json";
}

std::string Reference(const std::string& name) {
  return std::string(MRCOV_SOURCE_DIR) + "/results/reference/" + name + ".json";
}

class CheckAgainstReference : public ::testing::TestWithParam<const char*> {};

TEST_P(CheckAgainstReference, Passes) {
  const std::string name = GetParam();
  ASSERT_TRUE(std::filesystem::exists(Reference(name))) << "missing " << Reference(name);
  // 200 fresh seeds per point.
  const Result r =
      RunMrcov("check " + Study(name) + " --reference " + Reference(name) + " --seeds 200");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no metric moved"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(ShippedStudies, CheckAgainstReference,
                         ::testing::Values("existing_vs_modified", "aggressiveness",
                                           "start_position", "iterations", "safety_margin"));

// The studies of the world beyond the report, each against results/reference/world/<study>.json
// at 100 fresh seeds per point, with a family-wise rate of 1e-3 over the three (Bonferroni).
class CheckAgainstWorldReference : public ::testing::TestWithParam<const char*> {};

TEST_P(CheckAgainstWorldReference, Passes) {
  const std::string study = GetParam();
  const std::string reference = Reference("world/" + study);
  ASSERT_TRUE(std::filesystem::exists(reference)) << "missing " << reference;
  char alpha[32];
  std::snprintf(alpha, sizeof alpha, "%.6g",
                1e-3 / static_cast<double>(std::size(mrcov::cli::kWorldStudies)));
  const Result r = RunMrcov("check " + Study(study) + " --reference " + reference +
                            " --seeds 100 --alpha " + alpha);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no metric moved"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(World, CheckAgainstWorldReference,
                         ::testing::ValuesIn(mrcov::cli::kWorldStudies));

// The suite's studies, "<model>_<count>", as the report reads their references.
std::vector<std::string> ManyObstaclesStudies() {
  std::vector<std::string> studies;
  for (const char* model : mrcov::cli::kManyObstaclesModels) {
    for (int count : mrcov::cli::kManyObstaclesCounts) {
      studies.push_back(std::string(model) + "_" + std::to_string(count));
    }
  }
  return studies;
}

class CheckAgainstManyObstaclesReference : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckAgainstManyObstaclesReference, Passes) {
  const std::string suite = mrcov::cli::kManyObstaclesSuite;
  const std::string study = suite + "/" + GetParam();
  const std::string reference = Reference("world/" + study);
  ASSERT_TRUE(std::filesystem::exists(reference)) << "missing " << reference;
  // 100 fresh seeds per point; each study's alpha is the suite's 1e-3 split over its studies
  // (Bonferroni), so a correct engine fails some study of the suite with probability <= 1e-3.
  char alpha[32];
  std::snprintf(alpha, sizeof alpha, "%.6g",
                1e-3 / static_cast<double>(ManyObstaclesStudies().size()));
  const Result r = RunMrcov("check " + Study(study) + " --reference " + reference +
                            " --seeds 100 --alpha " + alpha);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no metric moved"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(ManyObstacles, CheckAgainstManyObstaclesReference,
                         ::testing::ValuesIn(ManyObstaclesStudies()));

// The scale suite's studies up to 100 robots (the larger take seconds a run), each against its
// reference in results/reference/scale/ at 100 fresh seeds, with a family-wise rate of 1e-3 over
// the five (Bonferroni); their per-robot metrics are statistics over robots.
constexpr int kCheckedScale[] = {5, 10, 20, 50, 100};

class CheckAgainstScaleReference : public ::testing::TestWithParam<int> {};

TEST_P(CheckAgainstScaleReference, Passes) {
  const std::string study = "scale/robots_" + std::to_string(GetParam());
  ASSERT_TRUE(std::filesystem::exists(Reference(study))) << "missing " << Reference(study);
  char alpha[32];
  std::snprintf(alpha, sizeof alpha, "%.6g", 1e-3 / static_cast<double>(std::size(kCheckedScale)));
  const Result r = RunMrcov("check " + Study(study) + " --reference " + Reference(study) +
                            " --seeds 100 --alpha " + alpha);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no metric moved"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Scale, CheckAgainstScaleReference, ::testing::ValuesIn(kCheckedScale));

// The clearance moved by 0.05 (0.25 -> 0.3): robots keep further from the obstacle, which
// must show as moved statistics and exit code 1.
TEST(CheckDetectsChange, ClearancePerturbation) {
  const Result r =
      RunMrcov("check " + Study("existing_vs_modified") + " --reference " +
               Reference("existing_vs_modified") + " --seeds 200 avoidance.clearance=0.3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("MOVED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("min_separation"), std::string::npos) << r.output;
}

}  // namespace
