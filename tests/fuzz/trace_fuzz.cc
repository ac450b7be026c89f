// Fuzz target: a trace file as `mrcov plot TRACE.csv` reads it. Every input must be accepted or
// refused with an InputError.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/trace_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mrcov::io::TraceFromCsv(text, "fuzz.csv");
  } catch (const mrcov::io::InputError&) {
  }
  return 0;
}
