#pragma once
// Scenario field paths such as "obstacles[0].start" or "avoidance.safety_margin", resolved in
// the JSON form of a scenario.

#include <nlohmann/json.hpp>
#include <string>

namespace mrcov::io {

// The node at `path` in `root`, or nullptr when the path is malformed or leads nowhere.
nlohmann::json* FindAtPath(nlohmann::json& root, const std::string& path);

// Parses a command-line value: JSON when it is valid JSON ("3", "[1,4]", "true"), otherwise a
// JSON string ("uniform"). JSON that ParseJson refuses for other reasons than its syntax (nested
// too deep, a repeated key, a number out of range) is an InputError of the "command line" at
// `where` (the assignment's path).
nlohmann::json ParseValueText(const std::string& text, const std::string& where = "");

// Splits "V1,V2,[1,2]" at the commas outside brackets and quotes.
std::vector<std::string> SplitTopLevel(const std::string& text);

}  // namespace mrcov::io
