// Fuzz target: a study file as `mrcov validate` reads it, with its overrides, grid and
// comparisons. An input whose first line starts with '#' gives that line (without the '#') as a
// command-line change, "PATH=VALUE" or "PATH=V1,V2", and the rest as the file. Every input must
// be accepted or refused with an InputError.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/study_json.h"

namespace {

// One file per fuzzing process, rewritten for every input.
const std::string& StudyFile() {
  static const std::string file = (std::filesystem::temp_directory_path() /
                                   ("mrcov_fuzz_study_" + std::to_string(getpid()) + ".json"))
                                      .string();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  mrcov::io::StudyChanges changes;
  if (!text.empty() && text[0] == '#') {
    const size_t end = text.find('\n');
    changes.assignments.push_back(text.substr(1, end == std::string::npos ? end : end - 1));
    text = end == std::string::npos ? "" : text.substr(end + 1);
  }
  {
    std::ofstream out(StudyFile(), std::ios::trunc | std::ios::binary);
    out << text;
  }
  try {
    mrcov::io::LoadStudy(StudyFile(), changes);
  } catch (const mrcov::io::InputError&) {
  }
  return 0;
}
