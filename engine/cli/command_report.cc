// `mrcov report`: results/REPORT.md, the report's tables next to mrcov's statistics and a
// verdict per finding, generated from the summaries of the five report studies.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "engine/bootstrap.h"
#include "engine/cli/arguments.h"
#include "engine/cli/commands.h"
#include "engine/cli/report_avoidance.h"
#include "engine/cli/report_scale.h"
#include "engine/cli/report_world.h"
#include "engine/cli/text_format.h"
#include "engine/io/files.h"
#include "engine/io/findings.h"
#include "engine/io/input_error.h"
#include "engine/io/reference_json.h"

namespace mrcov::cli {
namespace {

// The report's published means of five runs, collisions per robot (MODEL.md §5); the cell by
// axis value (JSON), never by grid index.
struct ReportTable {
  const char* title;
  const char* study;
  const char* at;
  const char* algorithm;
  double robots[5];
};

// One row per table, kept one line each.
// clang-format off
constexpr ReportTable kTables[] = {
    {"Table 4.3: existing algorithm", "existing_vs_modified", "{}", "existing", {0, 39, 6.4, 7.2, 0}},
    {"Table 4.4: modified algorithm", "existing_vs_modified", "{}", "modified", {0, 0, 0, 0, 0}},
    {"Table 4.5: aggressiveness 5", "aggressiveness", R"({"obstacles[0].aggressiveness": 5})", "modified", {0, 0, 0, 0, 0}},
    {"Table 4.6: aggressiveness 9", "aggressiveness", R"({"obstacles[0].aggressiveness": 9})", "modified", {0.6, 1.6, 0, 0, 1.4}},
    {"Table 4.8: obstacle start [2, 3]", "start_position", R"({"obstacles[0].start": [2, 3]})", "modified", {0, 0, 0, 0, 0}},
    {"Table 4.9: obstacle start [0, 8]", "start_position", R"({"obstacles[0].start": [0, 8]})", "modified", {0, 0, 0, 0, 2.8}},
    {"Table 4.12: safety margin 1", "safety_margin", R"({"avoidance.safety_margin": 1})", "modified", {0, 0, 0, 1.8, 25}},
    {"Table 4.13: safety margin 20", "safety_margin", R"({"avoidance.safety_margin": 20})", "modified", {0, 0, 0, 0, 0}},
};
// clang-format on

constexpr const char* kStudies[] = {"existing_vs_modified", "aggressiveness", "start_position",
                                    "iterations", "safety_margin"};

// Why mrcov's model may show something else than the report, for findings that do not hold.
const char* WhyNot(const std::string& id) {
  if (id == "start_08_robot5_most") {
    return "In mrcov's model robot 5 starts at (0.7, 0.65), 7.4 units from the obstacle's start "
           "[0, 8], so the report's explanation (robot 5 \"too close\" to the obstacle at the "
           "start) does not fit the Table 4.1 start positions. `studies/start_08_robot5.json` "
           "tests the claim again on that point alone with more seeds (Follow-ups, below).";
  }
  if (id == "margin_20_no_worse_longer") {
    return "With a margin of 20 every robot is always in VO mode, but VO keeps u* whenever it "
           "is free, so paths change only when a threat actually blocks u*; the report's jerky, "
           "longer paths suggest its VO did not prefer u*.";
  }
  return "The test did not reach its level: either the seed count is too small for the effect, "
         "or the model (docs/model.md, calibrated in CALIBRATION.md) does not show it; see the "
         "evidence column.";
}

std::string Level(double level) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2g", level);
  return buffer;
}

std::string IntervalText(double mean, const engine::Interval& interval) {
  return Fixed(mean, 3) + " [" + Fixed(interval.low, 3) + ", " + Fixed(interval.high, 3) + "]";
}

// A continuous metric over thousands of runs: the normal 95% interval from the mean and sd.
std::string MeanCell(const io::ReferenceMetric& m) {
  const double half = 1.959963985 * m.sample.sd / std::sqrt(static_cast<double>(m.sample.n));
  return IntervalText(m.sample.mean, {m.sample.mean - half, m.sample.mean + half});
}

// A count: the bootstrap-t 95% interval of the mean from the runs' histogram.
std::string CountMeanCell(const io::ReferenceMetric& m, const std::string& file) {
  if (m.histogram.empty()) throw io::InputError(file, "results", "count histograms", "none");
  return IntervalText(m.sample.mean, engine::BootstrapMeanInterval(m.histogram, 0.95));
}

std::string FractionCell(const io::ReferenceMetric& m) {
  const engine::Interval f = engine::ClopperPearson(m.nonzero, m.sample.n, 0.95);
  return Fixed(static_cast<double>(m.nonzero) / static_cast<double>(m.sample.n), 4) + " [" +
         Fixed(f.low, 4) + ", " + Fixed(f.high, 4) + "]";
}

// How the report studies' runs were seeded, from their references.
std::string StreamsText(const io::ReportStudies& studies) {
  std::string independent;
  for (const char* name : kStudies) {
    if (studies.at(name).streams != "common")
      independent += (independent.empty() ? "" : ", ") + std::string(name);
  }
  if (independent.empty()) {
    return "In every study, each algorithm and grid point draws from the same random streams at a "
           "seed (common random numbers), so comparisons inside a study are paired; each "
           "finding's test says which design it used.";
  }
  return "These studies ran with independent streams per cell, and their comparisons are "
         "unpaired: " +
         independent + "; the others drew from common streams (paired).";
}

// Cells of different studies that are the same runs: same scenario, algorithm, seeds and
// common streams. Shown once each, they would look like independent confirmations.
std::string SharedRunsSection(const io::ReportStudies& studies) {
  std::map<std::string, std::vector<std::string>> groups;
  for (const auto& [name, ref] : studies) {
    if (ref.streams != "common") continue;
    for (const io::ReferenceCell& cell : ref.cells) {
      const std::string key = ref.point_scenarios[cell.point] + "|" + cell.algorithm + "|" +
                              std::to_string(ref.base_seed) + "|" + std::to_string(ref.seed_count);
      groups[key].push_back(name + " (" + ref.point_labels[cell.point] + ", " + cell.algorithm +
                            ")");
    }
  }
  std::string md;
  for (const auto& [key, cells] : groups) {
    if (cells.size() < 2) continue;
    md += "- ";
    for (size_t c = 0; c < cells.size(); ++c) md += (c ? "; " : "") + cells[c];
    md += "\n";
  }
  if (md.empty()) return "";
  return "\n## Shared runs\n\nA run is a function of its scenario and seed, and these cells have "
         "the same scenario, algorithm and seeds: each line is one sample of runs shown in "
         "several tables, not independent evidence.\n\n" +
         md;
}

// The findings tested again by the follow-up studies whose references are present.
std::string FollowUpSection(const io::ReportStudies& studies) {
  const std::vector<io::FollowUpFinding> follow_ups = io::EvaluateFollowUps(studies);
  if (follow_ups.empty()) return "";
  std::string md =
      "\n## Follow-ups\n\nFindings tested again on a study of their own, with more seeds than "
      "the report studies and none of theirs.\n\n"
      "| finding | study | verdict | test | p | evidence | power "
      "|\n|---|---|---|---|---:|---|---|\n";
  for (const auto& [study, finding] : follow_ups) {
    const io::Reference& reference = studies.at(study);
    md += "| " + finding.claim + " | `studies/" + study +
          ".json`: " + std::to_string(reference.seed_count) + " seeds, commit " + reference.commit +
          " | " + (finding.holds ? "**holds**" : "**does not reproduce**") + " (level " +
          Level(finding.level) + ") | " + finding.test + " | " + engine::FormatPValue(finding.p) +
          " | " + finding.evidence + " | " + finding.power + " |\n";
  }
  return md;
}

}  // namespace

int ReportCommand(const std::vector<std::string>& args) {
  const Arguments a(args, {"--reference", "--out"}, {});
  const std::string folder = a.Value("--reference").value_or("results/reference");
  const std::string out = a.Value("--out").value_or("results/REPORT.md");
  io::ReportStudies studies;
  for (const char* name : kStudies) {
    studies[name] = io::LoadReference(folder + "/" + name + ".json");
  }
  const std::vector<io::Finding> findings = io::EvaluateFindings(studies);
  for (const char* study : io::kFollowUpStudies) {
    const std::string file = folder + "/" + study + ".json";
    if (std::filesystem::exists(file)) studies[study] = io::LoadReference(file);
  }

  std::string md = "# mrcov against the report\n\n";
  md += "Generated by `mrcov report --reference " + folder +
        "` from the reference statistics in `" + folder + "/` (";
  bool first = true;
  for (const char* name : kStudies) {
    const io::Reference& r = studies.at(name);
    md += std::string(first ? "" : "; ") + name + ": " + std::to_string(r.seed_count) +
          " seeds per point, commit " + r.commit;
    first = false;
  }
  md += "). Do not edit: rerun the command.\n\n";
  md +=
      "The report's numbers are means of five MATLAB runs. mrcov's are means over all seeds: "
      "collision counts with the 95% bootstrap-t interval (2000 resamples of the runs, fixed "
      "seed; counts are mostly 0 with a long tail, where a Student t interval dips below 0 and "
      "misses mostly from below; a cell with only a handful of runs with collisions gets the "
      "sample's maximum as its upper end), other metrics with the normal 95% interval, and the "
      "fraction of runs "
      "with at least one collision with its exact 95% (Clopper-Pearson) interval. Collisions "
      "are iterations in contact with the obstacle, as in the report. " +
      StreamsText(studies) +
      " p-values of exact tests are exact however small; approximate tests resolve p only "
      "down to 1e-16. docs/statistics.md describes every test and interval.\n\n";

  md +=
      "## Findings\n\n| finding | verdict | test | p | evidence | power |\n"
      "|---|---|---|---:|---|---|\n";
  for (const io::Finding& f : findings) {
    md += "| " + f.claim + " | " + (f.holds ? "**holds**" : "**does not reproduce**") + " (level " +
          Level(f.level) + ") | " + f.test + " | " + engine::FormatPValue(f.p) + " | " +
          f.evidence + " | " + f.power + " |\n";
  }
  md += "\nWhy each test fits:\n\n";
  for (const io::Finding& f : findings) md += "- *" + f.claim + "*: " + f.why + ".\n";
  md += "\n";
  for (const io::Finding& f : findings) {
    if (!f.holds) {
      md += "- *" + f.claim + "* does not reproduce. " + (f.remark.empty() ? "" : f.remark + " ") +
            WhyNot(f.id) + "\n";
    }
  }
  md += FollowUpSection(studies);
  md += SharedRunsSection(studies);
  md += AvoidanceSection(folder);
  md += WorldSection(folder);
  md += ScaleSection(folder);

  for (const ReportTable& t : kTables) {
    const io::Reference& ref = studies.at(t.study);
    const size_t point = io::PointAt(ref, nlohmann::json::parse(t.at));
    const io::ReferenceCell* cell = ref.Find(point, t.algorithm);
    if (!cell) throw io::InputError(ref.file, "results", std::string(t.title) + " data", "none");
    md += std::string("\n## ") + t.title + " (" + ref.point_labels[point] + ", " + t.algorithm +
          ", " + std::to_string(ref.seed_count) + " seeds)\n\n";
    md +=
        "| robot | report (mean of 5) | mrcov mean [95% bootstrap-t CI] | runs with a collision "
        "(fraction [95% CI]) |\n";
    md += "|---|---:|---:|---:|\n";
    double report_total = 0.0;
    for (int robot = 0; robot <= 5; ++robot) {
      const bool total = robot == 5;
      const io::ReferenceMetric* m =
          total ? cell->Find("total_collisions") : cell->Find("collisions", robot);
      if (!m) throw io::InputError(ref.file, "results", "collision statistics", "none");
      const double reported = total ? report_total : t.robots[robot];
      report_total += total ? 0.0 : t.robots[robot];
      md += "| " + (total ? std::string("total") : "robot " + std::to_string(robot + 1)) + " | " +
            Fixed(reported, 1) + " | " + CountMeanCell(*m, ref.file) + " | " + FractionCell(*m) +
            " |\n";
    }
  }

  const io::Reference& iterations = studies.at("iterations");
  md += "\n## §4.4.1: iterations (" + std::to_string(iterations.seed_count) + " seeds)\n\n";
  md += "| iterations | report | coverage complete (fraction) | completion iteration [95% CI] |\n";
  md += "|---|---|---:|---:|\n";
  constexpr std::pair<int, const char*> kIterations[] = {
      {50, "incomplete"}, {500, "complete (reference)"}, {1000, "complete by about 180"}};
  for (const auto& [k, reported] : kIterations) {
    const size_t p = io::PointAt(iterations, {{"iterations", k}});
    const io::ReferenceCell* cell = iterations.Find(p, "modified");
    const io::ReferenceMetric* complete = cell ? cell->Find("coverage_complete") : nullptr;
    const io::ReferenceMetric* when = cell ? cell->Find("completion_iteration") : nullptr;
    if (!complete || !when) throw io::InputError(iterations.file, "results", "coverage", "none");
    md += "| " + iterations.point_labels[p] + " | " + reported + " | " +
          Fixed(complete->sample.mean, 4) + " | " +
          (when->sample.n > 0 ? MeanCell(*when) : std::string("-")) + " |\n";
  }

  io::WriteFileAtomically(out, md);
  std::printf("%s written (%zu findings, %zu hold)\n", out.c_str(), findings.size(),
              static_cast<size_t>(std::count_if(findings.begin(), findings.end(),
                                                [](const io::Finding& f) { return f.holds; })));
  return 0;
}

}  // namespace mrcov::cli
