// What a sweep does to its output folder, as a user runs it: one writer per folder (a second
// sweep or merge refused while the first holds the lock), the results replaced as one set
// (a rerun that fails or is interrupted leaves the previous complete set byte for byte), the
// finished runs of an interruption kept, whatever the signal, and failed writes named with
// their file and reason.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/io/output_folder.h"
#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

// 2 algorithms x 8 seeds of the reference scenario shortened to 60 iterations: 16 runs.
constexpr const char* kSmallStudy = R"({"name": "det", "algorithms": ["existing", "modified"],
  "seeds": {"count": 8, "base": 3}, "overrides": {"iterations": 60}})";

// The reference scenario shortened to 100 iterations: 120 runs, interrupted after the 40th by the
// test hook (the point is exact, so the sweep need not be long in time, only in runs).
constexpr const char* kLongStudy = R"({"name": "long", "algorithms": ["modified"],
  "seeds": {"count": 120}, "overrides": {"iterations": 100}})";
constexpr size_t kSignalAfter = 40;

size_t Rows(const std::string& csv) {
  const size_t lines = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

std::vector<std::string> Sorted(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  return names;
}

class OutputTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDirectory();
    WriteText(dir_ / "det.json", kSmallStudy);
    WriteText(dir_ / "long.json", kLongStudy);
    out_ = dir_ / "out";
  }
  Process Sweep(const std::vector<std::string>& extra, const std::string& shell = "") {
    std::vector<std::string> args = {
        "sweep", (dir_ / "det.json").string(), "--threads", "2", "--out", out_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunMrcov(args, dir_, shell);
  }
  fs::path dir_;
  fs::path out_;
};

// -- One writer per folder --------------------------------------------------------------------

TEST_F(OutputTest, ASecondSweepOrMergeIntoALockedFolderIsRefusedAtOnce) {
  fs::create_directories(out_);
  const io::FolderLock held(io::LockFile(out_.string()), out_.string(),
                            io::FolderLock::Mode::kExclusive, "mrcov sweep first.json");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sweep", (dir_ / "det.json").string(), "--out", out_.string()},
        std::vector<std::string>{"sweep", (dir_ / "det.json").string(), "--shard", "1/2", "--out",
                                 out_.string()},
        std::vector<std::string>{"merge", (dir_ / "det.json").string(), "--out", out_.string()}}) {
    const Process p = RunMrcov(args, dir_);
    EXPECT_EQ(p.exit_code, 2) << args[0] << ": " << p.err;
    EXPECT_NE(p.err.find(out_.string() + ": another mrcov is writing into this folder (pid " +
                         std::to_string(getpid()) + " on host "),
              std::string::npos)
        << p.err;
    EXPECT_NE(p.err.find("mrcov sweep first.json"), std::string::npos) << p.err;
    EXPECT_EQ(Listing(out_), std::vector<std::string>{".mrcov.lock"}) << "something was written";
  }
}

TEST_F(OutputTest, ShardsRunSideBySideButNotBesideASweepOrTheSameShard) {
  fs::create_directories(out_);
  {
    // A shard sweep holds the folder's lock shared: another shard may run, a sweep may not.
    const io::FolderLock shard(io::LockFile(out_.string()), out_.string(),
                               io::FolderLock::Mode::kShared, "mrcov sweep --shard 2/2");
    EXPECT_EQ(Sweep({}).exit_code, 2);
    const Process other = Sweep({"--shard", "1/2"});
    EXPECT_EQ(other.exit_code, 0) << other.err;
    EXPECT_TRUE(fs::exists(out_ / "det" / "shard-1-of-2" / "shard.json"));
  }
  {
    // The same shard twice is refused, naming the shard's folder.
    const io::FolderLock same(io::ShardLockFile(out_.string(), "det", {1, 2}),
                              (out_ / "det" / "shard-1-of-2").string(),
                              io::FolderLock::Mode::kExclusive, "mrcov sweep --shard 1/2");
    const Process p = Sweep({"--shard", "1/2"});
    EXPECT_EQ(p.exit_code, 2) << p.err;
    EXPECT_NE(p.err.find((out_ / "det" / "shard-1-of-2").string() + ": another mrcov is writing"),
              std::string::npos)
        << p.err;
    EXPECT_EQ(Sweep({"--shard", "2/2"}).exit_code, 0);
  }
}

TEST_F(OutputTest, TheLockDiesWithItsProcessEvenKilled) {
  fs::create_directories(out_);
  // A child takes the lock and stops itself; the test then kills it.
  const pid_t holder = fork();
  if (holder == 0) {
    const io::FolderLock lock(io::LockFile(out_.string()), out_.string(),
                              io::FolderLock::Mode::kExclusive, "mrcov sweep held.json");
    raise(SIGSTOP);
    _exit(0);
  }
  ASSERT_GT(holder, 0);
  int status = 0;
  ASSERT_EQ(waitpid(holder, &status, WUNTRACED), holder);
  ASSERT_TRUE(WIFSTOPPED(status));
  const Process refused = Sweep({});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("pid " + std::to_string(holder)), std::string::npos) << refused.err;
  ASSERT_EQ(kill(holder, SIGKILL), 0);
  ASSERT_EQ(waitpid(holder, &status, 0), holder);
  const Process after = Sweep({});
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

// -- One set at a time ------------------------------------------------------------------------

// A rerun that runs out of room (a file size limit: "File too large") at `blocks` of 512 bytes.
void ExpectFailedRerunLeavesThePreviousSet(const fs::path& out,
                                           const std::function<Process(const std::string&)>& rerun,
                                           int blocks, const std::string& failing_file) {
  const std::map<std::string, std::string> before = Snapshot(out / "det");
  ASSERT_TRUE(before.count("summary.json") && before.count("index.html"));
  const Process p = rerun("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec");
  EXPECT_EQ(p.exit_code, 1) << p.err;
  EXPECT_NE(p.err.find("/" + failing_file), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("write failed: File too large"), std::string::npos) << p.err;
  EXPECT_EQ(Snapshot(out / "det"), before) << "the previous complete set changed";
  EXPECT_EQ(Listing(out), (std::vector<std::string>{".det.journal", ".mrcov.lock", "det"}));
}

TEST_F(OutputTest, ARerunThatFailsWritingRunsLeavesThePreviousSet) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  // 16 runs and their journal fit in 16 kB, 1600 do not.
  ExpectFailedRerunLeavesThePreviousSet(
      out_,
      [&](const std::string& shell) {
        return Sweep({"--seeds", "800"}, shell);
      },
      32, ".det.journal");
}

TEST_F(OutputTest, ARerunThatFailsWritingThePageLeavesThePreviousSet) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  // The runs and summaries of 20 runs fit; the page, with its replays, does not: the limit lies
  // halfway between the largest other file and the page.
  size_t largest_other = 0;
  for (const char* file : {"summary.json", "summary.csv", "summary.md", "runs.csv", "timing.csv"}) {
    largest_other =
        std::max(largest_other, static_cast<size_t>(fs::file_size(out_ / "det" / file)));
  }
  const size_t page = fs::file_size(out_ / "det" / "index.html");
  ASSERT_LT(largest_other * 11 / 10, page) << "the page is not the largest file by a margin";
  ExpectFailedRerunLeavesThePreviousSet(
      out_,
      [&](const std::string& shell) {
        return Sweep({"--seeds", "10"}, shell);
      },
      static_cast<int>((largest_other + page) / 2 / 512), "index.html");
}

TEST_F(OutputTest, WhatAKilledSwapLeftIsTidiedAndNothingButResultsIsLost) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  // Killed after swapping its folder in, before carrying the old one's shard folder over: the
  // old results and the shard are in its .new- folder.
  const fs::path left = out_ / "det.new-999999999";
  fs::create_directories(left / "shard-1-of-2");
  WriteText(left / "shard-1-of-2" / "runs.csv", "kept\n");
  WriteText(left / "runs.csv", "old results\n");
  const Process p = Sweep({"--seeds", "3"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(Listing(out_), (std::vector<std::string>{".det.journal", ".mrcov.lock", "det"}));
  EXPECT_EQ(ReadText(out_ / "det" / "shard-1-of-2" / "runs.csv"), "kept\n");
  EXPECT_EQ(Rows(ReadText(out_ / "det" / "runs.csv")), 6u);
}

// Interrupts a long rerun over a complete result with `signals` (as "INT,INT") when its
// kSignalAfter-th run finishes, through the sweep's test hook (MRCOV_SIGNAL_AFTER_RUNS,
// engine/cli/interrupt.h): an exact point, no timing. Returns its exit code and checks what it
// left.
int InterruptRerun(const fs::path& dir, const fs::path& out, const std::string& name, size_t runs,
                   const std::string& signals) {
  const std::string study = (dir / (name + ".json")).string();
  const std::string total = std::to_string(runs);
  const Process complete =
      RunMrcov({"sweep", study, "--seeds", "2", "--threads", "2", "--out", out.string()}, dir);
  EXPECT_EQ(complete.exit_code, 0) << complete.err;
  const std::map<std::string, std::string> before = Snapshot(out / name);

  const Process sweep =
      RunMrcov({"sweep", study, "--threads", "2", "--out", out.string()}, dir,
               "MRCOV_SIGNAL_AFTER_RUNS=" + std::to_string(kSignalAfter) + ":" + signals + " exec");
  const std::string& err = sweep.err;
  EXPECT_NE(err.find("stopping: waiting for the runs in progress"), std::string::npos) << err;
  if (signals.find(',') != std::string::npos) {
    EXPECT_NE(err.find(name + ": interrupted again: ending without the runs in progress"),
              std::string::npos)
        << err;
  }
  // The previous complete set is as it was; the finished runs are in <name>.partial, unsummarised.
  EXPECT_EQ(Snapshot(out / name), before) << err;
  const fs::path partial = out / (name + ".partial");
  EXPECT_EQ(Listing(partial), (std::vector<std::string>{"runs.csv", "timing.csv"})) << err;
  const size_t rows = Rows(ReadText(partial / "runs.csv"));
  // The runs are kept up to the first not finished (a prefix, as the journal must be): a first
  // signal waits for the runs in progress, so all kSignalAfter are kept; a second abandons the
  // one in progress on the other thread, which may come before some of them.
  const bool twice = signals.find(',') != std::string::npos;
  EXPECT_GE(rows, kSignalAfter - (twice ? 1 : 0)) << "finished runs were lost: " << err;
  // Besides those, at most the runs in progress on the two threads: none started after.
  EXPECT_LE(rows, kSignalAfter + 2) << err;
  EXPECT_EQ(Rows(ReadText(partial / "timing.csv")), rows);
  EXPECT_NE(err.find(std::to_string(rows) + " of " + total + " runs finished and are in " +
                     partial.string() + "/runs.csv"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("keeps the previous complete results unchanged"), std::string::npos) << err;
  EXPECT_EQ(Listing(out),
            Sorted({"." + name + ".journal", ".mrcov.lock", name, name + ".partial"}));

  // --resume goes on from the journal and ends as a sweep never interrupted.
  const Process resumed =
      RunMrcov({"sweep", study, "--threads", "2", "--out", out.string(), "--resume"}, dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(name + ": " + std::to_string(rows) + " runs taken from"),
            std::string::npos)
      << resumed.err;
  const fs::path whole = dir / "whole";
  EXPECT_EQ(RunMrcov({"sweep", study, "--threads", "2", "--out", whole.string()}, dir).exit_code,
            0);
  EXPECT_EQ(ReadText(out / name / "runs.csv"), ReadText(whole / name / "runs.csv"));

  // A complete sweep then supersedes the partial one.
  const Process again =
      RunMrcov({"sweep", study, "--seeds", "3", "--threads", "2", "--out", out.string()}, dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(Listing(out), Sorted({"." + name + ".journal", ".mrcov.lock", name}));
  return sweep.exit_code;
}

TEST_F(OutputTest, AnInterruptedRerunLeavesThePreviousSetAndKeepsItsFinishedRuns) {
  EXPECT_EQ(InterruptRerun(dir_, out_, "long", 120, "INT"), 130);
}

TEST_F(OutputTest, SigtermKeepsTheFinishedRunsLikeSigint) {
  EXPECT_EQ(InterruptRerun(dir_, out_, "long", 120, "TERM"), 143);
}

TEST_F(OutputTest, ASecondInterruptEndsAtOnceAndKeepsTheFinishedRuns) {
  EXPECT_EQ(InterruptRerun(dir_, out_, "long", 120, "INT,INT"), 130);
}

}  // namespace
}  // namespace mrcov::test
