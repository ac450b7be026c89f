// Fuzz target: a runs.csv row and its timing.csv row as `mrcov merge` reads a shard back, for a
// small study of two algorithms and a grid of two points. The input's first line is the runs
// row, the second the timing row. Every input must be accepted or refused with an InputError.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/runs_csv.h"
#include "tests/fuzz/small_study.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t newline = text.find('\n');
  const std::string runs_line = text.substr(0, newline);
  const std::string timing_line = newline == std::string::npos ? "" : text.substr(newline + 1);
  static const mrcov::io::RunsCsv csv(mrcov::fuzz::SmallStudy());
  // The job number from the row's first byte, so every job's checks are reached.
  const size_t job = size > 0 ? data[0] % 12 : 0;
  try {
    csv.Parse(job, runs_line, "runs.csv:2", timing_line, "timing.csv:2");
  } catch (const mrcov::io::InputError&) {
  }
  return 0;
}
