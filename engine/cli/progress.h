#pragma once
// Progress of a sweep on stderr: a bar on a terminal, a line per 10% otherwise.

#include <chrono>
#include <string>

namespace mrcov::cli {

class Progress {
 public:
  explicit Progress(std::string name);
  void Update(size_t done, size_t total);
  double Elapsed() const;

 private:
  std::string name_;
  bool terminal_;
  size_t last_decile_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace mrcov::cli
