// Fuzz target: a sweep's journal as `mrcov sweep --resume` reopens it (engine/io/run_journal.h),
// each record read back as a runs.csv and a timing.csv row of a small study of two algorithms
// and a grid of two points. The input is the journal after its header line (the header of this
// identity is written first, so that the records themselves are fuzzed). Every input must be
// taken, cut off as torn, or refused with an InputError; the journal is reopened in a scratch
// file of this process.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/run_journal.h"
#include "engine/io/runs_csv.h"
#include "tests/fuzz/small_study.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const mrcov::io::RunsCsv csv(mrcov::fuzz::SmallStudy());
  static const std::string identity =
      mrcov::io::JournalIdentity(mrcov::fuzz::SmallStudy(), {0, 12}, csv.Header());
  static const std::string file = "journal-fuzz-" + std::to_string(::getpid());
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << "mrcov-journal-1 " << identity << "\n";
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  size_t job = 0;
  bool complete = false;
  try {
    mrcov::io::RunJournal::Resume(
        file, identity,
        [&](const mrcov::io::RunJournal::Record& record) {
          if (job < 12) csv.Parse(job++, record.runs_row, file, record.timing_row, file);
        },
        complete);
  } catch (const mrcov::io::InputError&) {
  }
  return 0;
}
