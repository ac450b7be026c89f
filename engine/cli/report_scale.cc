#include "engine/cli/report_scale.h"

#include <filesystem>
#include <vector>

#include "engine/cli/report_tests.h"
#include "engine/cli/text_format.h"
#include "engine/io/files.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"

namespace mrcov::cli {
namespace {

struct Size {
  int robots = 0;
  io::Reference reference;
  double seconds_per_run = 0.0;  // of the machine that made the reference, over its cells
};

// A cell's mean of `metric`, "-" when no run has it.
std::string Mean(const io::ReferenceCell& cell, const char* metric, int decimals) {
  const io::ReferenceMetric* m = cell.Find(metric);
  if (!m || m->sample.n == 0) return "-";
  return Fixed(m->sample.mean, decimals);
}

}  // namespace

std::string ScaleSection(const std::string& folder) {
  std::vector<Size> sizes;
  for (int robots : kScaleRobots) {
    const std::string file = folder + "/scale/robots_" + std::to_string(robots) + ".json";
    if (!std::filesystem::exists(file)) continue;
    Size size{robots, io::LoadReference(file), 0.0};
    const nlohmann::json summary = io::ParseJson(io::ReadFile(file), file);
    const nlohmann::json& info = summary.at("run_info");
    size.seconds_per_run = info.at("compute_seconds_total").get<double>() /
                           std::max(1.0, info.at("runs").get<double>());
    sizes.push_back(std::move(size));
  }
  if (sizes.empty()) return "";
  std::vector<Tested> tests;
  for (const Size& s : sizes) {
    for (const io::ReferenceComparison& c : s.reference.comparisons) {
      tests.push_back({s.reference.study, &c, "", {}, false});
      Test(s.reference, tests.back());
    }
  }
  Decide(tests);
  std::vector<std::string> seeds, commits, counts;
  for (const Size& s : sizes) {
    seeds.push_back(std::to_string(s.reference.seed_count));
    commits.push_back(s.reference.commit);
    counts.push_back(std::to_string(s.robots));
  }

  std::string md =
      "\n## The report's scenario at scale\n\n"
      "`studies/scale.json`, a suite of the report's coverage scenario grown to " +
      Listed(counts) +
      " robots at the report's density of robots, with one obstacle per five robots and the "
      "samples 0.1 apart (scripts/make_scale_study): no avoidance and no patrol against vo and "
      "orca, each study declaring, before any run, H1 total_collisions of no avoidance > "
      "total_collisions of vo, and > those of orca. The suite keeps the robots' statistics "
      "over robots, not each robot's values. Seeds per point: " +
      Distinct(seeds) + "; commit " + Distinct(commits) + ". The " + std::to_string(tests.size()) +
      " tests are one family of their own, each one-sided by the test its row names, decided by "
      "Holm's step-down procedure at level " +
      Fixed(kFamilyLevel, 2) + "; H1 holds in " + std::to_string(Holding(tests)) + " of them.\n\n";
  md += "| study | metric | a | b | pairs | mean a - b | test | p | H1 (Holm, level " +
        Fixed(kFamilyLevel, 2) + ") |\n|---|---|---|---|---:|---:|---|---:|---|\n";
  for (const Tested& t : tests) {
    for (const Size& s : sizes) {
      if (t.study == s.reference.study) md += "| " + t.study + " | " + Columns(s.reference, t);
    }
  }

  md +=
      "\nWhat the number of robots changes, per point (means over the runs): collisions of a "
      "robot, as the mean over the run's robots and for its most colliding robot "
      "(iterations in contact with an obstacle), the fraction of runs whose coverage completed "
      "and when, and the smallest gap between two robots. The seconds per run are the "
      "reference machine's, over the study's three points.\n\n"
      "| robots | point | collisions per robot | most colliding robot | coverage complete | "
      "completion iteration | smallest robot gap | seconds per run |\n"
      "|---:|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Size& s : sizes) {
    const io::Reference& r = s.reference;
    for (const io::ReferenceCell& cell : r.cells) {
      const std::string label =
          cell.point < r.point_labels.size() ? r.point_labels[cell.point] : std::string("?");
      md += "| " + std::to_string(s.robots) + " | " + label + " | " +
            Mean(cell, "collisions_robots_mean", 3) + " | " +
            Mean(cell, "collisions_robots_max", 1) + " | " + Mean(cell, "coverage_complete", 3) +
            " | " + Mean(cell, "completion_iteration", 1) + " | " + Mean(cell, "robot_min_gap", 3) +
            " | " + Fixed(s.seconds_per_run, 3) + " |\n";
    }
  }
  return md;
}

}  // namespace mrcov::cli
