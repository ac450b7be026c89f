// `mrcov report`: results/REPORT.md is what the command writes from the committed references
// (so the two cannot drift apart), the Follow-ups section appears exactly when a follow-up
// study's reference is present, and a missing report study is refused. The world section's
// counts are its tables' rows, with or without the many_obstacles suite's references.

#include <gtest/gtest.h>

#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cli/report_scale.h"
#include "engine/cli/report_world.h"
#include "tests/cli/process.h"

namespace mrcov {
namespace {

namespace fs = std::filesystem;

const fs::path kReferences = fs::path(MRCOV_SOURCE_DIR) / "results" / "reference";

// The report written from `references`, with that folder named as the committed one is.
std::string Report(const fs::path& references, const fs::path& dir, test::Process* process) {
  const fs::path out = dir / "REPORT.md";
  *process =
      test::RunMrcov({"report", "--reference", references.string(), "--out", out.string()}, dir);
  std::string text = test::ReadText(out);
  for (size_t at = text.find(references.string()); at != std::string::npos;
       at = text.find(references.string())) {
    text.replace(at, references.string().size(), "results/reference");
  }
  return text;
}

TEST(ReportCommand, CommittedReportIsWhatTheReferencesGive) {
  const fs::path dir = test::TestDirectory();
  test::Process p;
  const std::string report = Report(kReferences, dir, &p);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(report, test::ReadText(fs::path(MRCOV_SOURCE_DIR) / "results" / "REPORT.md"))
      << "results/REPORT.md is stale: rerun `mrcov report`";
  EXPECT_NE(report.find("## Follow-ups"), std::string::npos);
  EXPECT_NE(report.find("`studies/start_08_robot5.json`: 50000 seeds"), std::string::npos);
}

TEST(ReportCommand, FollowUpsOnlyWithTheirReferenceAndEveryReportStudyRequired) {
  const fs::path dir = test::TestDirectory();
  const fs::path references = dir / "reference";
  fs::create_directories(references);
  for (const char* study :
       {"existing_vs_modified", "aggressiveness", "start_position", "iterations"}) {
    fs::copy_file(kReferences / (std::string(study) + ".json"),
                  references / (std::string(study) + ".json"));
  }
  test::Process p;
  Report(references, dir, &p);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("safety_margin.json"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "REPORT.md"));

  fs::copy_file(kReferences / "safety_margin.json", references / "safety_margin.json");
  const std::string without = Report(references, dir, &p);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(without.find("## Follow-ups"), std::string::npos);
  EXPECT_NE(without.find("## Findings"), std::string::npos);
}

// The section "The world beyond the report" of `report`.
std::string WorldSection(const std::string& report) {
  const size_t from = report.find("## The world beyond the report");
  if (from == std::string::npos) return "";
  return report.substr(from, report.find("\n## ", from + 1) - from);
}

// The section's rows: one per tested comparison, each ending in its verdict.
struct Rows {
  int tests = 0, holding = 0;
};

Rows CountRows(const std::string& section) {
  Rows rows;
  std::istringstream lines(section);
  for (std::string line; std::getline(lines, line);) {
    if (line.ends_with("| **holds** |")) ++rows.tests, ++rows.holding;
    if (line.ends_with("| not shown |")) ++rows.tests;
  }
  return rows;
}

// The prose's counts: "The N tests are one family ...; H1 holds in K of them."
Rows CountsSaid(const std::string& section) {
  std::smatch m;
  const std::regex said("The ([0-9]+) tests are one family[^;]*; H1 holds in ([0-9]+) of them\\.");
  if (!std::regex_search(section, m, said)) return {-1, -1};
  return {std::stoi(m[1]), std::stoi(m[2])};
}

TEST(ReportCommand, WorldSectionCountsItsRowsWithAndWithoutTheSuite) {
  const fs::path dir = test::TestDirectory();
  test::Process p;
  const std::string with = WorldSection(Report(kReferences, dir, &p));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const Rows rows = CountRows(with);
  EXPECT_EQ(CountsSaid(with).tests, rows.tests) << with;
  EXPECT_EQ(CountsSaid(with).holding, rows.holding) << with;
  ASSERT_NE(with.find("### many_obstacles"), std::string::npos) << with;
  for (const char* model : cli::kManyObstaclesModels) {
    for (int count : cli::kManyObstaclesCounts) {
      const std::string study = std::string(model) + "_" + std::to_string(count);
      EXPECT_NE(with.find("\n| " + study +
                          " | total_collisions | method=\"vo\" modified | "
                          "method=\"orca\" modified | "),
                std::string::npos)
          << study << " has no row";
    }
  }

  const fs::path references = dir / "reference";
  fs::copy(kReferences, references, fs::copy_options::recursive);
  fs::remove_all(references / "world" / cli::kManyObstaclesSuite);
  const std::string without = WorldSection(Report(references, dir, &p));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(without.find("### many_obstacles"), std::string::npos) << without;
  const Rows fewer = CountRows(without);
  EXPECT_EQ(CountsSaid(without).tests, fewer.tests) << without;
  EXPECT_EQ(CountsSaid(without).holding, fewer.holding) << without;
  const int suite_studies =
      static_cast<int>(std::size(cli::kManyObstaclesModels) * std::size(cli::kManyObstaclesCounts));
  EXPECT_EQ(rows.tests - fewer.tests, suite_studies);
}

// The cells of a table row "| a | b | ... |", trimmed.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream fields(line.substr(1));
  for (std::string cell; std::getline(fields, cell, '|');) {
    const size_t b = cell.find_first_not_of(' ');
    const size_t e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

// The studies of the world section whose comparison holds with a negative mean difference are
// the ones its prose names as such, in row order (none named when there are none).
TEST(ReportCommand, WorldSectionNamesTheHoldingRowsWithANegativeMean) {
  const fs::path dir = test::TestDirectory();
  test::Process p;
  const std::string section = WorldSection(Report(kReferences, dir, &p));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  std::vector<std::string> negative;
  std::string study;
  std::istringstream lines(section);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("### ")) study = line.substr(4);
    if (!line.ends_with("| **holds** |")) continue;
    const std::vector<std::string> cells = Cells(line);
    ASSERT_GE(cells.size(), 8u) << line;
    // Rows of the suite's table name their study first; the others are under their heading.
    const std::string name = cells.size() == 9 ? cells[0] : study;
    if (std::stod(cells[cells.size() - 4]) < 0.0) negative.push_back(name);
  }
  const std::string said = "\nH1 holds with a negative mean difference a - b in ";
  if (negative.empty()) {
    EXPECT_EQ(section.find(said), std::string::npos) << section;
    return;
  }
  const size_t at = section.find(said);
  ASSERT_NE(at, std::string::npos) << section;
  const size_t from = at + said.size();
  // "a", "a and b", "a, b and c": the names between the separators, in order.
  std::string listed = section.substr(from, section.find(": ", from) - from);
  std::vector<std::string> names;
  for (size_t cut;
       (cut = std::min(listed.find(", "), listed.find(" and "))) != std::string::npos;) {
    names.push_back(listed.substr(0, cut));
    listed = listed.substr(cut + (listed.compare(cut, 2, ", ") == 0 ? 2 : 5));
  }
  names.push_back(listed);
  EXPECT_EQ(names, negative) << section;
}

// The section on the scale suite: every size's two comparisons a row, its counts said as its rows
// give them, and no section without the suite's references.
TEST(ReportCommand, ScaleSectionCountsItsRowsAndGoesWithItsReferences) {
  const fs::path dir = test::TestDirectory();
  test::Process p;
  const std::string report = Report(kReferences, dir, &p);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const size_t from = report.find("## The report's scenario at scale");
  ASSERT_NE(from, std::string::npos) << report;
  const std::string section = report.substr(from, report.find("\n## ", from + 1) - from);
  const Rows rows = CountRows(section);
  EXPECT_EQ(CountsSaid(section).tests, rows.tests) << section;
  EXPECT_EQ(CountsSaid(section).holding, rows.holding) << section;
  EXPECT_EQ(rows.tests, 2 * static_cast<int>(std::size(cli::kScaleRobots))) << section;
  for (int robots : cli::kScaleRobots) {
    const std::string study = "robots_" + std::to_string(robots);
    for (const char* method : {"vo", "orca"}) {
      EXPECT_NE(section.find("\n| " + study + " | total_collisions | method=\"none\" " +
                             "enabled=false modified | method=\"" + method +
                             "\" enabled=true modified | "),
                std::string::npos)
          << study << " has no row against " << method;
    }
    // Three points per size in the table of what the number of robots changes.
    size_t points = 0;
    for (size_t at = section.find("\n| " + std::to_string(robots) + " | "); at != std::string::npos;
         at = section.find("\n| " + std::to_string(robots) + " | ", at + 1))
      ++points;
    EXPECT_EQ(points, 3u) << robots << " robots";
  }

  const fs::path references = dir / "reference";
  fs::copy(kReferences, references, fs::copy_options::recursive);
  fs::remove_all(references / "scale");
  const std::string without = Report(references, dir, &p);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(without.find("## The report's scenario at scale"), std::string::npos);
  EXPECT_EQ(without.substr(0, from), report.substr(0, from));  // the rest as it was
}

}  // namespace
}  // namespace mrcov
