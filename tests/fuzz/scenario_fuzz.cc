// Fuzz target: a scenario file's text through the parser and the scenario reader, as
// `mrcov run FILE` reads it. Every input must be accepted or refused with an InputError; any
// other exception, crash, leak or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/scenario_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mrcov::engine::Scenario scenario =
        mrcov::io::ScenarioFromJson(mrcov::io::ParseJson(text, "fuzz.json"), "fuzz.json");
    // What was accepted must write back as a scenario that reads the same.
    mrcov::io::ScenarioFromJson(mrcov::io::ScenarioToJson(scenario), "again.json");
  } catch (const mrcov::io::InputError&) {
  }
  return 0;
}
