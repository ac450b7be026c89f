// `mrcov sweep --resume`: a sweep killed at any moment goes on from its journal and ends with
// the outputs of a sweep never interrupted. The kills are exact, not timed: the journal's test
// hook (MRCOV_KILL_AFTER_RUNS, engine/io/run_journal.h) ends the process with SIGKILL right
// after, or half-way through, a given record.

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

// 2 algorithms x 150 seeds of the reference scenario shortened to 40 iterations: 300 runs.
constexpr const char* kStudy = R"({"name": "res", "algorithms": ["existing", "modified"],
  "seeds": {"count": 150, "base": 11}, "overrides": {"iterations": 40}})";
constexpr size_t kRuns = 300;

nlohmann::json SummaryWithoutRunInfo(const fs::path& folder) {
  nlohmann::json j = nlohmann::json::parse(ReadText(folder / "summary.json"));
  j.erase("run_info");
  return j;
}

class ResumeTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDirectory();
    WriteText(dir_ / "res.json", kStudy);
  }
  // `mrcov sweep res.json --out <out> extra...`, the environment's `hook` first.
  Process Sweep(const fs::path& out, const std::vector<std::string>& extra,
                const std::string& hook = "") {
    std::vector<std::string> args = {
        "sweep", (dir_ / "res.json").string(), "--threads", "2", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunMrcov(args, dir_, hook.empty() ? "" : "MRCOV_KILL_AFTER_RUNS=" + hook + " exec");
  }
  fs::path dir_;
};

TEST_F(ResumeTest, KilledAtTwentyPointsAndResumedEqualsASweepNeverInterrupted) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(Sweep(whole, {}).exit_code, 0);

  const fs::path out = dir_ / "out";
  // 20 kills at points from a fixed linear congruential sequence: after 1 to 12 records of
  // each process, every third one half-way through the next record (a torn record).
  uint64_t state = 12345;
  size_t journaled = 0;  // the whole records so far: what the next resume must take
  for (int kill = 0; kill < 20; ++kill) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const size_t records = 1 + (state >> 33) % 12;
    const bool torn = kill % 3 == 2;
    const std::string hook = std::to_string(records) + (torn ? ".5" : "");
    const Process p = Sweep(
        out, kill == 0 ? std::vector<std::string>{} : std::vector<std::string>{"--resume"}, hook);
    ASSERT_EQ(p.exit_code, -1) << "kill " << kill << " at " << hook << ": " << p.err;
    if (journaled > 0) {
      EXPECT_NE(p.err.find("res: " + std::to_string(journaled) + " runs taken from"),
                std::string::npos)
          << "kill " << kill << ": " << p.err;
    }
    journaled += records;
  }
  ASSERT_LT(journaled, kRuns);

  const Process last = Sweep(out, {"--resume"});
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_NE(last.err.find("res: " + std::to_string(journaled) + " runs taken from"),
            std::string::npos)
      << last.err;
  // Byte for byte the same runs, each once, and the same statistics.
  EXPECT_EQ(ReadText(out / "res" / "runs.csv"), ReadText(whole / "res" / "runs.csv"));
  EXPECT_EQ(SummaryWithoutRunInfo(out / "res"), SummaryWithoutRunInfo(whole / "res"));
  EXPECT_EQ(ReadText(out / "res" / "summary.csv"), ReadText(whole / "res" / "summary.csv"));
}

TEST_F(ResumeTest, AResumeOfACompleteSweepRunsNothingAndChangesNothing) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Sweep(out, {}).exit_code, 0);
  const std::string runs = ReadText(out / "res" / "runs.csv");
  const std::string summary = ReadText(out / "res" / "summary.json");
  const Process p = Sweep(out, {"--resume"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("nothing to resume"), std::string::npos) << p.err;
  EXPECT_EQ(ReadText(out / "res" / "runs.csv"), runs);
  EXPECT_EQ(ReadText(out / "res" / "summary.json"), summary);
}

TEST_F(ResumeTest, AJournalOfAnotherSeedCountOrScenarioIsRefused) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Sweep(out, {}, "7").exit_code, -1);
  const std::string journal = ReadText(out / ".res.journal");
  for (const std::vector<std::string>& other :
       {std::vector<std::string>{"--seeds", "149", "--resume"},
        std::vector<std::string>{"iterations=41", "--resume"}}) {
    const Process p = Sweep(out, other);
    EXPECT_EQ(p.exit_code, 2) << p.err;
    EXPECT_NE(p.err.find(".res.journal: --resume: expected the journal of this study"),
              std::string::npos)
        << p.err;
    EXPECT_EQ(ReadText(out / ".res.journal"), journal) << "a refused resume changed the journal";
    EXPECT_FALSE(fs::exists(out / "res")) << "a refused resume wrote results";
  }
  // As given, it goes on.
  const Process p = Sweep(out, {"--resume"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("res: 7 runs taken from"), std::string::npos) << p.err;
}

TEST_F(ResumeTest, AFileThatIsNotAJournalIsRefusedNotOverwritten) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  WriteText(out / ".res.journal", "my notes\n");
  const Process p = Sweep(out, {"--resume"});
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_NE(p.err.find("found a file that is not a journal"), std::string::npos) << p.err;
  EXPECT_EQ(ReadText(out / ".res.journal"), "my notes\n");
}

}  // namespace
}  // namespace mrcov::test
