// Reading JSON: a file parsed with its large arrays streamed element by element.

#include "engine/io/json_reader.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/io/input_error.h"
#include "tests/cli/process.h"

namespace mrcov::io {
namespace {

constexpr const char* kFile = R"({
  "a": [1, {"x": [2, 3]}, [4]],
  "b": {"a": [5, 6]},
  "c": [{"d": 7}],
  "e": [8]
})";

TEST(ParseJsonFileStreamed, HandsOverTheStreamedElementsAndKeepsTheRest) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "f.json", kFile);
  std::vector<std::string> seen;
  const nlohmann::json rest = ParseJsonFileStreamed(
      (dir / "f.json").string(), {"a", "c"},
      [&](const std::string& key, size_t index, const nlohmann::json& value) {
        seen.push_back(key + "[" + std::to_string(index) + "] " + value.dump());
      });
  EXPECT_EQ(seen, (std::vector<std::string>{"a[0] 1", "a[1] {\"x\":[2,3]}", "a[2] [4]",
                                            "c[0] {\"d\":7}"}));
  nlohmann::json expected = ParseJson(kFile, "f.json");
  expected["a"] = nlohmann::json::array();
  expected["c"] = nlohmann::json::array();
  EXPECT_EQ(rest, expected);  // nested arrays of other keys are kept
}

TEST(ParseJsonFileStreamed, ThrowsWhatTheHandlerThrowsAndNamesBadFiles) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "f.json", kFile);
  const std::string file = (dir / "f.json").string();
  // A JSON error of the handler's own is not taken for a number out of range.
  EXPECT_THROW(ParseJsonFileStreamed(file, {"c"},
                                     [](const std::string&, size_t, const nlohmann::json& value) {
                                       value.at("missing");
                                     }),
               nlohmann::json::out_of_range);
  const StreamedElement ignore = [](const std::string&, size_t, const nlohmann::json&) {};
  test::WriteText(dir / "bad.json", R"({"a": [1, }")");
  try {
    ParseJsonFileStreamed((dir / "bad.json").string(), {"a"}, ignore);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON (at byte "), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseJsonFileStreamed((dir / "none.json").string(), {"a"}, ignore), InputError);
}

}  // namespace
}  // namespace mrcov::io
