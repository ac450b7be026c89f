// `mrcov report`: results/REPORT.md is what the command writes from the committed references
// (so the two cannot drift apart), the Follow-ups section appears exactly when a follow-up
// study's reference is present, and a missing report study is refused.

#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace mrcov
