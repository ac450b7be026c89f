#include "engine/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace mrcov::cli {

Progress::Progress(std::string name) : name_(std::move(name)), terminal_(::isatty(2) != 0) {}

void Progress::Update(size_t done, size_t total) {
  const double elapsed = Elapsed();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total - done) / rate : 0.0;
  if (terminal_) {
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu runs, %.0f runs/s, ETA %.0f s ", name_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                 total, rate, eta);
    if (done == total) std::fputc('\n', stderr);
    return;
  }
  const size_t decile = total ? 10 * done / total : 10;
  if (decile > last_decile_) {
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %zu/%zu runs (%zu%%), %.0f runs/s, ETA %.0f s\n", name_.c_str(), done,
                 total, decile * 10, rate, eta);
  }
}

double Progress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace mrcov::cli
