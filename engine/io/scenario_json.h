#pragma once
// The JSON form of a scenario: the only place that knows its keys.

#include <nlohmann/json.hpp>
#include <string>

#include "engine/scenario.h"

namespace mrcov::io {

// Reads a scenario; absent keys keep the reference defaults, unknown keys, wrong types and
// out-of-range values throw InputError naming `file` and the JSON path (prefixed by
// `path`, for scenarios nested in a study).
engine::Scenario ScenarioFromJson(const nlohmann::json& node, const std::string& file,
                                  const std::string& path = "");

// Every field, so that the output is a complete, valid scenario file.
nlohmann::json ScenarioToJson(const engine::Scenario& scenario);

// Reads and validates a scenario file.
engine::Scenario LoadScenario(const std::string& file);

}  // namespace mrcov::io
