#pragma once
// Test support: runs the real mrcov binary through /bin/sh, capturing its exit code, standard
// output and standard error, and gives each test a scratch directory of its own (ctest runs
// tests in parallel, each in its own process).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mrcov::test {

namespace fs = std::filesystem;

inline std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

inline void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// MRCOV_TEST_TMP/<suite>.<test>, emptied: what a test finds there, it put there.
inline fs::path TestDirectory() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::path(MRCOV_TEST_TMP) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The names of the entries of a directory, sorted.
inline std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string ShellQuote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

struct Process {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

// Runs `mrcov args...`; the captured streams go to files beside `dir` (not inside it, so that
// a test can check that nothing else appeared there).
inline Process RunMrcov(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path out = dir.string() + ".stdout";
  const fs::path err = dir.string() + ".stderr";
  std::string command = ShellQuote(MRCOV_BINARY);
  for (const std::string& a : args) command += " " + ShellQuote(a);
  command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  Process p;
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  p.out = ReadText(out);
  p.err = ReadText(err);
  fs::remove(out);
  fs::remove(err);
  return p;
}

}  // namespace mrcov::test
