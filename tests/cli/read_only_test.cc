// What mrcov does with folders it may not write, as a user meets them: a sweep, merge, run or
// plot whose output folder is read-only ends with a non-zero exit code and a message naming the
// file or folder and the reason, and leaves the previous complete set byte for byte, with no
// temporary or new folder beside it.
//
// Permission bits do not bind root, and the suite runs as root in CI: there mrcov runs as the
// unprivileged user nobody (setpriv, util-linux), who owns the test's folder, so that for it,
// as for anyone else running the suite, a folder without write permission is read-only.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tests/cli/process.h"

namespace mrcov::test {
namespace {

// 2 algorithms x 8 seeds of the reference scenario shortened to 60 iterations: 16 runs.
constexpr const char* kSmallStudy = R"({"name": "det", "algorithms": ["existing", "modified"],
  "seeds": {"count": 8, "base": 3}, "overrides": {"iterations": 60}})";

// nobody:nogroup on Debian.
constexpr uid_t kUnprivileged = 65534;

bool IsRoot() { return ::geteuid() == 0; }

// What RunMrcov puts before mrcov: as nobody when the test runs as root.
std::string AsUser() {
  return IsRoot() ? "exec setpriv --reuid=65534 --regid=65534 --clear-groups" : "exec";
}

// `folder` and everything in it, the folder first.
std::vector<fs::path> Tree(const fs::path& folder) {
  std::vector<fs::path> paths = {folder};
  if (!fs::is_directory(folder)) return paths;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
    paths.push_back(e.path());
  }
  return paths;
}

void MakeReadOnly(const fs::path& path, bool with_contents) {
  const fs::perms write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  for (const fs::path& p : with_contents ? Tree(path) : std::vector<fs::path>{path}) {
    if (!fs::is_symlink(p)) fs::permissions(p, write, fs::perm_options::remove);
  }
}

void MakeWritable(const fs::path& path) {
  for (const fs::path& p : Tree(path)) {
    if (!fs::is_symlink(p)) fs::permissions(p, fs::perms::owner_write, fs::perm_options::add);
  }
}

// Whether the user mrcov runs as can create a file in `folder` (the test's premise is that it
// cannot).
bool UserCanCreateIn(const fs::path& folder) {
  const fs::path probe = folder / ".probe";
  const std::string command =
      AsUser() + " sh -c " + ShellQuote(": > " + ShellQuote(probe.string())) + " 2>/dev/null";
  const bool created = std::system(command.c_str()) == 0;
  std::error_code error;
  fs::remove(probe, error);
  return created;
}

// What a half-done write would leave: temporaries, and new, old or partial folders.
std::vector<std::string> Leftovers(const fs::path& folder) {
  std::vector<std::string> found;
  for (const fs::path& p : Tree(folder)) {
    const std::string name = p.filename().string();
    for (const char* mark : {".tmp.", ".new-", ".old-", ".partial"}) {
      if (name.find(mark) != std::string::npos) found.push_back(p.string());
    }
  }
  return found;
}

// A snapshot without the lock file, which records each writer that took the lock.
std::map<std::string, std::string> WithoutLock(std::map<std::string, std::string> files) {
  files.erase(".mrcov.lock");
  return files;
}

size_t Rows(const std::string& csv) {
  const size_t lines = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

class ReadOnlyTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDirectory();
    WriteText(dir_ / "det.json", kSmallStudy);
    out_ = dir_ / "out";
    if (!IsRoot()) return;
    ASSERT_EQ(std::system("command -v setpriv >/dev/null"), 0)
        << "setpriv (util-linux) runs mrcov unprivileged when the tests run as root";
    // nobody reaches the test's folder and the binary, and owns the folder.
    for (fs::path p = dir_.parent_path(); !p.empty(); p = p.parent_path()) {
      struct stat s {};
      ASSERT_EQ(::stat(p.c_str(), &s), 0) << p;
      ASSERT_TRUE(s.st_mode & S_IXOTH) << p << ": others cannot enter it";
      if (p == p.root_path()) break;
    }
    struct stat binary {};
    ASSERT_EQ(::stat(MRCOV_BINARY, &binary), 0);
    ASSERT_TRUE((binary.st_mode & S_IXOTH) && (binary.st_mode & S_IROTH)) << MRCOV_BINARY;
    for (const fs::path& p : Tree(dir_)) {
      ASSERT_EQ(::lchown(p.c_str(), kUnprivileged, kUnprivileged), 0) << p;
    }
  }
  void TearDown() override { MakeWritable(dir_); }

  Process Mrcov(const std::vector<std::string>& args) { return RunMrcov(args, dir_, AsUser()); }
  Process Sweep(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {
        "sweep", (dir_ / "det.json").string(), "--threads", "2", "--out", out_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return Mrcov(args);
  }
  Process Merge() { return Mrcov({"merge", (dir_ / "det.json").string(), "--out", out_.string()}); }

  fs::path dir_;
  fs::path out_;
};

// -- sweep ------------------------------------------------------------------------------------

// A write that fails ends a sweep with exit code 1, as a full disk does: here the first, the
// lock file's.
TEST_F(ReadOnlyTest, ARerunIntoAReadOnlyOutputFolderIsRefusedAndLeavesThePreviousSet) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  MakeReadOnly(out_, true);
  ASSERT_FALSE(UserCanCreateIn(out_));
  ASSERT_FALSE(UserCanCreateIn(out_ / "det"));
  const std::map<std::string, std::string> before = Snapshot(out_);
  const std::vector<std::string> listing = Listing(out_);
  const Process p = Sweep({"--seeds", "3"});
  EXPECT_EQ(p.exit_code, 1) << p.err;
  EXPECT_NE(p.err.find((out_ / ".mrcov.lock").string() + ": cannot be opened to lock " +
                       out_.string() + ": Permission denied"),
            std::string::npos)
      << p.err;
  EXPECT_EQ(Changes(before, Snapshot(out_)), std::vector<std::string>{})
      << "the previous complete set changed";
  EXPECT_EQ(Listing(out_), listing);
  EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
}

// The output folder alone read-only, its files not: the lock is taken, the study's new folder
// cannot be made beside the old one, and nothing else (not the journal) was touched first.
TEST_F(ReadOnlyTest, ARerunThatCannotMakeItsNewFolderLeavesThePreviousSetAndJournal) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  MakeReadOnly(out_, false);
  ASSERT_FALSE(UserCanCreateIn(out_));
  const std::map<std::string, std::string> before = Snapshot(out_);
  const std::vector<std::string> listing = Listing(out_);
  const Process p = Sweep({"--seeds", "3"});
  EXPECT_EQ(p.exit_code, 1) << p.err;
  EXPECT_NE(p.err.find((out_ / "det.new-").string()), std::string::npos) << p.err;
  EXPECT_NE(p.err.find(": cannot be created: Permission denied"), std::string::npos) << p.err;
  EXPECT_EQ(Changes(WithoutLock(before), WithoutLock(Snapshot(out_))), std::vector<std::string>{})
      << "the previous set changed";
  EXPECT_EQ(Listing(out_), listing);
  EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
}

// --resume of a sweep its journal says finished changes nothing, so it needs no write access:
// with the study's folder read-only it says so and exits 0.
TEST_F(ReadOnlyTest, AResumeOfACompleteSweepNeedsNoWriteAccess) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  const fs::path study = out_ / "det";
  MakeReadOnly(study, true);
  ASSERT_FALSE(UserCanCreateIn(study));
  const std::map<std::string, std::string> before = Snapshot(out_);
  const Process p = Sweep({"--resume"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("complete in " + study.string() +
                       "/ (its journal says so): nothing to "
                       "resume"),
            std::string::npos)
      << p.err;
  EXPECT_EQ(Changes(WithoutLock(before), WithoutLock(Snapshot(out_))), std::vector<std::string>{});
  EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
}

// The output folder writable, the study's folder (or a folder in it) not: swapping the new
// folder in would succeed, but the old results could then not be removed, so the rerun is
// refused before it runs anything. Made writable again, the rerun replaces the set.
TEST_F(ReadOnlyTest, AReadOnlyStudyFolderIsNotReplaced) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  const fs::path study = out_ / "det";
  for (const fs::path& locked : {study, study / "figures", study / "replays"}) {
    SCOPED_TRACE(locked.string());
    const std::map<std::string, std::string> before = Snapshot(out_);
    MakeReadOnly(locked, false);
    ASSERT_FALSE(UserCanCreateIn(locked));
    const Process p = Sweep({"--seeds", "3"});
    EXPECT_EQ(p.exit_code, 1) << p.err;
    EXPECT_NE(p.err.find(locked.string() + ": cannot be changed, so the results in " +
                         study.string() + " cannot be replaced"),
              std::string::npos)
        << p.err;
    EXPECT_NE(p.err.find(": Permission denied"), std::string::npos) << p.err;
    EXPECT_EQ(p.err.find("runs in"), std::string::npos) << "it ran: " << p.err;
    EXPECT_EQ(Changes(WithoutLock(before), WithoutLock(Snapshot(out_))), std::vector<std::string>{})
        << "the previous set changed";
    EXPECT_EQ(Listing(out_), (std::vector<std::string>{".det.journal", ".mrcov.lock", "det"}));
    EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
    MakeWritable(locked);
  }
  const Process again = Sweep({"--seeds", "3"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(Rows(ReadText(study / "runs.csv")), 6u);
  EXPECT_EQ(Listing(out_), (std::vector<std::string>{".det.journal", ".mrcov.lock", "det"}));
}

// -- merge ------------------------------------------------------------------------------------

// The shards stay where they are, every one, whether the study's folder or the whole output
// folder is read-only; made writable again, the merge goes through.
TEST_F(ReadOnlyTest, AMergeIntoAReadOnlyFolderLeavesTheShards) {
  ASSERT_EQ(Sweep({"--shard", "1/2"}).exit_code, 0);
  ASSERT_EQ(Sweep({"--shard", "2/2"}).exit_code, 0);
  const fs::path study = out_ / "det";
  const std::vector<std::string> listing = Listing(out_);
  ASSERT_EQ(Listing(study), (std::vector<std::string>{"shard-1-of-2", "shard-2-of-2"}));
  {
    SCOPED_TRACE("the study's folder read-only");
    const std::map<std::string, std::string> before = Snapshot(out_);
    MakeReadOnly(study, false);
    ASSERT_FALSE(UserCanCreateIn(study));
    const Process p = Merge();
    EXPECT_EQ(p.exit_code, 1) << p.err;
    EXPECT_NE(p.err.find(study.string() + ": cannot be changed, so the results in " +
                         study.string() + " cannot be replaced"),
              std::string::npos)
        << p.err;
    EXPECT_NE(p.err.find(": Permission denied"), std::string::npos) << p.err;
    EXPECT_EQ(Changes(WithoutLock(before), WithoutLock(Snapshot(out_))), std::vector<std::string>{})
        << "the shards changed";
    EXPECT_EQ(Listing(out_), listing);
    EXPECT_EQ(Listing(study), (std::vector<std::string>{"shard-1-of-2", "shard-2-of-2"}));
    EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
    MakeWritable(study);
  }
  {
    SCOPED_TRACE("the whole output folder read-only");
    MakeReadOnly(out_, true);
    ASSERT_FALSE(UserCanCreateIn(out_));
    const std::map<std::string, std::string> before = Snapshot(out_);
    const Process p = Merge();
    EXPECT_EQ(p.exit_code, 1) << p.err;
    EXPECT_NE(p.err.find((out_ / ".mrcov.lock").string() + ": cannot be opened to lock " +
                         out_.string() + ": Permission denied"),
              std::string::npos)
        << p.err;
    EXPECT_EQ(Changes(before, Snapshot(out_)), std::vector<std::string>{}) << "the shards changed";
    EXPECT_EQ(Listing(out_), listing);
    EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
    MakeWritable(out_);
  }
  const Process merged = Merge();
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(Rows(ReadText(study / "runs.csv")), 16u);
  EXPECT_TRUE(fs::is_directory(study / "shard-1-of-2") && fs::is_directory(study / "shard-2-of-2"));
}

// -- run --------------------------------------------------------------------------------------

// Every output of a run is checked before it runs: one in a read-only folder refuses the run
// with exit code 2, as any output the command line names that cannot be written is, and the
// others, in a writable folder, are not written either.
TEST_F(ReadOnlyTest, ARunWithAnOutputInAReadOnlyFolderWritesNothing) {
  const fs::path locked = dir_ / "locked";
  const fs::path open = dir_ / "open";
  fs::create_directories(locked);
  fs::create_directories(open);
  if (IsRoot()) {
    ASSERT_EQ(::chown(locked.c_str(), kUnprivileged, kUnprivileged), 0);
    ASSERT_EQ(::chown(open.c_str(), kUnprivileged, kUnprivileged), 0);
  }
  MakeReadOnly(locked, false);
  ASSERT_FALSE(UserCanCreateIn(locked));
  ASSERT_TRUE(UserCanCreateIn(open));
  const std::string json = (locked / "summary.json").string();
  const std::string trace = (locked / "trace.csv").string();
  struct Case {
    std::vector<std::string> args;
    std::string option;  // the refused one
    std::string file;    // its file
  };
  for (const Case& c : std::vector<Case>{
           {{"--json", json}, "--json", json},
           {{"--trace", trace}, "--trace", trace},
           {{"--trace", (open / "trace.csv").string(), "--json", json}, "--json", json},
           {{"--json", (open / "summary.json").string(), "--trace", trace}, "--trace", trace},
           {{"--json", (locked / "new" / "summary.json").string()},
            "--json",
            (locked / "new" / "summary.json").string()},
           {{"--trace", (open / "trace.csv").string(), "--plot", (locked / "figures").string()},
            "--plot",
            (locked / "figures" / "run.html").string()}}) {
    std::vector<std::string> args = {"run", "--seed", "1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Process p = Mrcov(args);
    SCOPED_TRACE(c.option + " " + c.file);
    EXPECT_EQ(p.exit_code, 2) << p.err;
    EXPECT_EQ(p.err, "mrcov: command line: " + c.option + ": \"" + c.file +
                         "\" cannot be written: \"" + locked.string() + "\": Permission denied\n");
    EXPECT_EQ(p.out, "") << "it ran";
    EXPECT_EQ(Listing(locked), std::vector<std::string>{});
    EXPECT_EQ(Listing(open), std::vector<std::string>{}) << "not all or none";
  }
}

// -- plot -------------------------------------------------------------------------------------

// The page is drawn into the sweep's folder: a plot of a read-only one ends with exit code 1
// naming the first file it could not write (or the lock file, when the whole output folder is
// read-only), and leaves the page and figures as they were, without temporaries. Made writable
// again, it draws the same bytes.
TEST_F(ReadOnlyTest, APlotOfAReadOnlySweepFolderLeavesThePage) {
  ASSERT_EQ(Sweep({}).exit_code, 0);
  const fs::path study = out_ / "det";
  const std::map<std::string, std::string> page = Snapshot(study);
  struct Case {
    fs::path locked;
    bool with_contents;
    std::string message;
  };
  for (const Case& c :
       std::vector<Case>{{study, true, (study / "index.html").string() + ": cannot be written: "},
                         {study / "figures", false, (study / "figures").string() + "/"},
                         {out_, true,
                          (out_ / ".mrcov.lock").string() + ": cannot be opened to lock " +
                              out_.string() + ": "}}) {
    SCOPED_TRACE(c.locked.string());
    MakeReadOnly(c.locked, c.with_contents);
    ASSERT_FALSE(UserCanCreateIn(c.locked));
    const std::map<std::string, std::string> before = Snapshot(out_);
    const Process p = Mrcov({"plot", study.string()});
    EXPECT_EQ(p.exit_code, 1) << p.err;
    EXPECT_NE(p.err.find(c.message), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("Permission denied"), std::string::npos) << p.err;
    EXPECT_EQ(p.out, "");
    if (c.locked == out_) {
      EXPECT_EQ(Changes(before, Snapshot(out_)), std::vector<std::string>{}) << "something changed";
    } else {
      EXPECT_EQ(Changes(WithoutLock(before), WithoutLock(Snapshot(out_))),
                std::vector<std::string>{})
          << "something changed";
    }
    EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
    MakeWritable(c.locked);
  }
  const Process p = Mrcov({"plot", study.string()});
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(Changes(page, Snapshot(study)), std::vector<std::string>{});
}

}  // namespace
}  // namespace mrcov::test
