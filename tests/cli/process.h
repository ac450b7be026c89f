#pragma once
// Test support: runs the real mrcov binary through /bin/sh, capturing its exit code, standard
// output and standard error, and gives each test a scratch directory of its own (ctest runs
// tests in parallel, each in its own process).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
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
// a test can check that nothing else appeared there). `shell` comes first in the shell's
// command line (e.g. "ulimit -f 8; exec").
inline Process RunMrcov(const std::vector<std::string>& args, const fs::path& dir,
                        const std::string& shell = "") {
  const fs::path out = dir.string() + ".stdout";
  const fs::path err = dir.string() + ".stderr";
  std::string command = shell + " " + ShellQuote(MRCOV_BINARY);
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

// `mrcov args...` started in the background, without a shell; its streams go to files beside
// `dir` like RunMrcov's.
class Spawned {
 public:
  Spawned(const std::vector<std::string>& args, const fs::path& dir)
      : err_(dir.string() + ".stderr") {
    std::vector<std::string> text = {MRCOV_BINARY};
    text.insert(text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : text) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out = dir.string() + ".stdout";
    const std::string err = err_.string();
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in_fd = open("/dev/null", O_RDONLY);
      if (out_fd < 0 || err_fd < 0 || in_fd < 0) _exit(127);
      dup2(in_fd, 0);
      dup2(out_fd, 1);
      dup2(err_fd, 2);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Spawned() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Spawned(const Spawned&) = delete;
  Spawned& operator=(const Spawned&) = delete;

  pid_t pid() const { return pid_; }
  std::string Err() const { return ReadText(err_); }
  bool Running() {
    if (reaped_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    reaped_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  // Waits (polling, up to `seconds`) until standard error holds `text`; false when the process
  // ended or the time ran out first.
  bool WaitForErr(const std::string& text, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (Err().find(text) != std::string::npos) return true;
      if (!Running()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  // The exit code once it ends (128 + the signal that ended it), -1 after `seconds` (killed).
  int Wait(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (Running()) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        reaped_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code_;
  }

 private:
  fs::path err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int code_ = -1;
};

// Every file under `folder` (relative path -> content).
inline std::map<std::string, std::string> Snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = ReadText(e.path());
  }
  return files;
}

// The files added, removed or changed from `before` to `after` (so that a failure lists names,
// not contents).
inline std::vector<std::string> Changes(const std::map<std::string, std::string>& before,
                                        const std::map<std::string, std::string>& after) {
  std::vector<std::string> changed;
  for (const auto& [name, content] : before) {
    const auto now = after.find(name);
    if (now == after.end()) {
      changed.push_back("removed " + name);
    } else if (now->second != content) {
      changed.push_back("changed " + name);
    }
  }
  for (const auto& [name, content] : after) {
    if (!before.count(name)) changed.push_back("added " + name);
  }
  return changed;
}

}  // namespace mrcov::test
