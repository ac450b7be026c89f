// `mrcov plot <out>/<study>/` draws the study's page again into the sweep's folder, so it is a
// writer like sweep and merge: it is refused at once, writing nothing, while another mrcov holds
// the lock of <out>, and holds that lock itself while it draws, so that a sweep or merge started
// meanwhile is refused.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "engine/io/output_folder.h"
#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

// 2 algorithms x 4 seeds of the reference scenario shortened to 60 iterations.
constexpr const char* kSmallStudy = R"({"name": "det", "algorithms": ["existing", "modified"],
  "seeds": {"count": 4, "base": 3}, "overrides": {"iterations": 60}})";

class PlotLockTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDirectory();
    WriteText(dir_ / "det.json", kSmallStudy);
    out_ = dir_ / "out";
    study_ = out_ / "det";
  }
  std::vector<std::string> SweepArgs() const {
    return {"sweep", (dir_ / "det.json").string(), "--threads", "2", "--out", out_.string()};
  }
  std::vector<std::string> MergeArgs() const {
    return {"merge", (dir_ / "det.json").string(), "--out", out_.string()};
  }
  fs::path dir_;
  fs::path out_;
  fs::path study_;
};

TEST_F(PlotLockTest, APlotOfALockedFolderIsRefusedAtOnceWritingNothing) {
  ASSERT_EQ(RunMrcov(SweepArgs(), dir_).exit_code, 0);
  struct Holder {
    io::FolderLock::Mode mode;
    std::string named;  // how the refusal names it
  };
  for (const Holder& h :
       {Holder{io::FolderLock::Mode::kExclusive, "(pid " + std::to_string(getpid()) + " on host "},
        Holder{io::FolderLock::Mode::kShared, "(a shard sweep, or one just starting; lock "}}) {
    const io::FolderLock held(io::LockFile(out_.string()), out_.string(), h.mode,
                              "mrcov sweep first.json");
    const std::map<std::string, std::string> before = Snapshot(out_);
    const std::vector<std::string> listing = Listing(study_);
    // The study's folder however it is named: the lock is that of the folder it is in.
    struct Named {
      std::string cd;  // the folder plot runs in, or "" for this one
      std::string folder;
    };
    for (const Named& n : {Named{"", study_.string()}, Named{"", study_.string() + "/"},
                           Named{out_.string(), "det"}, Named{study_.string(), "."}}) {
      SCOPED_TRACE(n.cd + " " + n.folder);
      const Process p =
          RunMrcov({"plot", n.folder}, dir_, n.cd.empty() ? "" : "cd " + ShellQuote(n.cd) + " &&");
      EXPECT_EQ(p.exit_code, 2) << p.err;
      EXPECT_NE(
          p.err.find(out_.string() + ": another mrcov is writing into this folder " + h.named),
          std::string::npos)
          << p.err;
      if (h.mode == io::FolderLock::Mode::kExclusive) {
        EXPECT_NE(p.err.find("mrcov sweep first.json"), std::string::npos) << p.err;
      }
      EXPECT_EQ(p.out, "");
      EXPECT_EQ(Changes(before, Snapshot(out_)), std::vector<std::string>{});
      EXPECT_EQ(Listing(study_), listing) << "something was written";
    }
  }
  // Released, the plot draws the page again.
  EXPECT_EQ(RunMrcov({"plot", study_.string()}, dir_).exit_code, 0);
}

// The plot is held while it holds the lock: one of the replays it reads is a named pipe, which
// it opens (blocking until the test opens the other end) only once it has the lock, and reads
// until the test has written the replay and closed it.
TEST_F(PlotLockTest, ASweepOrMergeWhilePlotDrawsIsRefused) {
  ASSERT_EQ(RunMrcov(SweepArgs(), dir_).exit_code, 0);
  const std::map<std::string, std::string> page = Snapshot(study_);
  const std::vector<std::string> replays = Listing(study_ / "replays");
  ASSERT_FALSE(replays.empty());
  const fs::path pipe = study_ / "replays" / replays[0];
  const std::string replay = ReadText(pipe);
  fs::remove(pipe);
  ASSERT_EQ(mkfifo(pipe.c_str(), 0644), 0);

  Spawned plot({"plot", study_.string()}, dir_);
  // Opening the pipe's write end without blocking succeeds once plot has the read end open.
  int fd = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while ((fd = open(pipe.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC)) < 0 && errno == ENXIO &&
         plot.Running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(fd, 0) << "plot did not open " << pipe << ": " << plot.Err();

  for (const std::vector<std::string>& args : {SweepArgs(), MergeArgs()}) {
    const Process p = RunMrcov(args, dir_);
    EXPECT_EQ(p.exit_code, 2) << args[0] << ": " << p.err;
    EXPECT_NE(p.err.find(out_.string() + ": another mrcov is writing into this folder (pid " +
                         std::to_string(plot.pid()) + " on host "),
              std::string::npos)
        << p.err;
    EXPECT_NE(p.err.find("mrcov plot " + study_.string()), std::string::npos) << p.err;
  }

  // The replay, then the end of the pipe: the plot completes, to the same bytes.
  ASSERT_EQ(fcntl(fd, F_SETFL, 0), 0);
  const sighandler_t previous = signal(SIGPIPE, SIG_IGN);  // a plot that ended: an error
  size_t written = 0;
  while (written < replay.size()) {
    const ssize_t n = write(fd, replay.data() + written, replay.size() - written);
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  close(fd);
  signal(SIGPIPE, previous);
  EXPECT_EQ(written, replay.size());
  EXPECT_EQ(plot.Wait(120.0), 0) << plot.Err();
  std::map<std::string, std::string> redrawn = Snapshot(study_);
  redrawn["replays/" + replays[0]] = replay;  // the pipe, which Snapshot leaves out
  EXPECT_EQ(Changes(page, redrawn), std::vector<std::string>{});

  // The lock went with the plot.
  fs::remove(pipe);
  const Process after = RunMrcov(SweepArgs(), dir_);
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

}  // namespace
}  // namespace mrcov::test
