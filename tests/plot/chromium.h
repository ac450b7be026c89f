#pragma once
// Test support: loads a page in headless Chromium (Debian's chromium) with the flags of the
// replay tests, capturing the dumped DOM and the console log.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/process.h"

namespace mrcov::test {

inline std::string Chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(candidate)) return candidate;
  }
  return {};
}

struct Browser {
  int exit_code = -1;
  std::string dom;
  std::string log;
};

// Loads `page` (with `hash`) for `budget_ms` of virtual time; `extra` adds flags (e.g. a
// screenshot). Console messages go to the log.
inline Browser OpenInChromium(const fs::path& page, const std::string& hash, int budget_ms,
                              const std::string& extra, const fs::path& scratch) {
  const fs::path profile = scratch / "profile";
  fs::create_directories(profile);
  const fs::path out = scratch / "dom.html";
  const fs::path log = scratch / "chromium.log";
  const std::string command =
      "timeout 60 " + ShellQuote(Chromium()) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --hide-scrollbars --enable-logging=stderr --v=0 --user-data-dir=" +
      ShellQuote(profile.string()) + " --virtual-time-budget=" + std::to_string(budget_ms) + " " +
      extra + " " + ShellQuote("file://" + fs::absolute(page).string() + hash) + " >" +
      ShellQuote(out.string()) + " 2>" + ShellQuote(log.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  Browser b;
  b.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  b.dom = ReadText(out);
  b.log = ReadText(log);
  return b;
}

// Console messages (errors, uncaught exceptions, logs) from the page: our pages log nothing.
inline std::vector<std::string> ConsoleLines(const std::string& log) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.find(":CONSOLE") != std::string::npos) lines.push_back(line);
  }
  return lines;
}

// data-frame of every replay container in the dumped DOM, in order.
inline std::vector<int> ReplayFrames(const std::string& dom) {
  std::vector<int> frames;
  const std::regex container("class=\"mrcov-replay\"[^>]*data-frame=\"([0-9]+)\"");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), container);
       it != std::sregex_iterator(); ++it) {
    frames.push_back(std::stoi((*it)[1]));
  }
  return frames;
}

}  // namespace mrcov::test

// Skips a browser test on a machine without Debian's chromium package.
#define SKIP_WITHOUT_CHROMIUM()                                                           \
  if (::mrcov::test::Chromium().empty()) {                                                \
    GTEST_SKIP() << "chromium not found (Debian package chromium): browser test skipped"; \
  }
