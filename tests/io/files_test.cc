// File helpers: atomic writes and round-trip number formatting.

#include "engine/io/files.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <limits>

#include "engine/io/input_error.h"
#include "tests/cli/process.h"

namespace mrcov::io {
namespace {

TEST(WriteFileAtomically, WritesReplacesAndLeavesNoTemporary) {
  const test::fs::path dir = test::TestDirectory();
  const std::string file = (dir / "out.txt").string();
  WriteFileAtomically(file, "first\n");
  EXPECT_EQ(test::ReadText(file), "first\n");
  WriteFileAtomically(file, "second");
  EXPECT_EQ(test::ReadText(file), "second");
  EXPECT_EQ(test::Listing(dir), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, CreatesMissingDirectories) {
  const test::fs::path dir = test::TestDirectory();
  const std::string file = (dir / "a" / "b" / "out.csv").string();
  WriteFileAtomically(file, "x");
  EXPECT_EQ(test::ReadText(file), "x");
}

TEST(FileBatch, PutsEveryFileInPlaceOnCommit) {
  const test::fs::path dir = test::TestDirectory();
  FileBatch batch;
  std::ostream& page = batch.Open((dir / "page.html").string());
  page << "<p>";
  batch.Write((dir / "figures" / "a.svg").string(), "<svg/>");
  page << "</p>\n";
  batch.Write((dir / "b.txt").string(), "b");
  EXPECT_EQ(test::Listing(dir / "figures").size(), 1u);  // a temporary only
  EXPECT_FALSE(test::fs::exists(dir / "page.html"));
  batch.Commit();
  EXPECT_EQ(test::ReadText(dir / "page.html"), "<p></p>\n");
  EXPECT_EQ(test::ReadText(dir / "figures" / "a.svg"), "<svg/>");
  EXPECT_EQ(test::Listing(dir), (std::vector<std::string>{"b.txt", "figures", "page.html"}));
  EXPECT_EQ(test::Listing(dir / "figures"), std::vector<std::string>{"a.svg"});
  // In the order they were finished: the streamed file when it was closed.
  EXPECT_EQ(batch.paths(),
            (std::vector<std::string>{(dir / "figures" / "a.svg").string(),
                                      (dir / "b.txt").string(), (dir / "page.html").string()}));
}

TEST(FileBatch, LeavesNothingWhenNotCommitted) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "old.txt", "old");
  {
    FileBatch batch;
    batch.Write((dir / "old.txt").string(), "new");
    batch.Open((dir / "streamed.txt").string()) << "part";
  }
  EXPECT_EQ(test::Listing(dir), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(test::ReadText(dir / "old.txt"), "old");
}

TEST(FileBatch, AFailedRenameLeavesNoTemporaryAndNamesTheFile) {
  const test::fs::path dir = test::TestDirectory();
  test::fs::create_directories(dir / "taken" / "inside");  // a folder where a file should go
  FileBatch batch;
  batch.Write((dir / "a.txt").string(), "a");
  batch.Write((dir / "taken").string(), "b");
  batch.Write((dir / "c.txt").string(), "c");
  try {
    batch.Commit();
    ADD_FAILURE() << "the rename over a folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "taken").string() + ": cannot be put in place: "),
              std::string::npos)
        << e.what();
  }
  for (const std::string& name : test::Listing(dir)) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name << " left behind";
  }
}

TEST(FileBatch, AFailedWriteNamesTheFileAndTheReason) {
  const test::fs::path dir = test::TestDirectory();
  if (!test::fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // The temporary of "<dir>/full" is a link to /dev/full: every write fails with ENOSPC.
  const std::string target = (dir / "full").string();
  test::fs::create_symlink("/dev/full", target + ".tmp." + std::to_string(::getpid()));
  try {
    WriteFileAtomically(target, std::string(1 << 16, 'x'));
    ADD_FAILURE() << "a write to /dev/full succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), target + ": write failed: No space left on device");
  }
}

TEST(ReadFile, ReadsBytesAndNamesAMissingFile) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "in.txt", std::string("a\0b\n", 4));
  EXPECT_EQ(ReadFile((dir / "in.txt").string()), std::string("a\0b\n", 4));
  EXPECT_THROW(ReadFile((dir / "none.txt").string()), InputError);
}

// A file is read in pieces up to the limit, whatever its size claims: /dev/zero once read
// until memory ran out.
TEST(ReadFile, StopsAtTheLimitAndNamesTheFileAndTheLimit) {
  const test::fs::path dir = test::TestDirectory();
  const std::string file = (dir / "in.txt").string();
  test::WriteText(file, std::string(3000, 'x'));
  EXPECT_EQ(ReadFile(file, 3000).size(), 3000u);
  try {
    ReadFile(file, 2999);
    FAIL() << "accepted a file over the limit";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file +
                                         ": (top level): expected a file of at most 2999 bytes "
                                         "(the most mrcov reads), found more");
  }
  try {
    ReadFile("/dev/zero", size_t{3} << 20);
    FAIL() << "read /dev/zero to its end";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: (top level): expected a file of at most 3 MiB (the most mrcov reads), "
              "found more");
  }
  EXPECT_EQ(BytesText(kMaxInputBytes), "64 MiB");
  EXPECT_EQ(BytesText(kMaxLargeInputBytes), "1 GiB");
}

TEST(ReadFile, NamesADirectoryAsOne) {
  const test::fs::path dir = test::TestDirectory();
  try {
    ReadFile(dir.string());
    FAIL() << "read a directory";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() + ": (top level): expected a file, found a directory");
  }
}

// Shortest text that reads back as the same double.
TEST(FormatDouble, RoundTripsShortest) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-2.0), "-2");
  EXPECT_EQ(FormatDouble(1e-300), "1e-300");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatDouble(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatDouble(std::nan("")), "nan");
  for (double v : {1.0 / 3.0, 2.0 / 3.0 * 1e17, 5e-324, 0.30000000000000004, -7.25e123}) {
    const std::string text = FormatDouble(v);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, v) << text;
  }
}

}  // namespace
}  // namespace mrcov::io
