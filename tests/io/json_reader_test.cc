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

// The message of the InputError that ParseJson(text) throws, or what went wrong instead.
std::string ParseError(const std::string& text) {
  try {
    ParseJson(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "accepted";
}

std::string Nested(size_t depth, const std::string& inner = "") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

// A value nested 150 000 deep once overflowed the stack copying the tree; it is refused while
// parsing, before the tree holds it, at the path of the first array too deep.
TEST(ParseJson, RefusesNestingDeeperThanTheLimit) {
  EXPECT_NO_THROW(ParseJson(Nested(kMaxJsonDepth), "f.json"));
  EXPECT_NO_THROW(ParseJson("{\"a\": " + Nested(kMaxJsonDepth - 1) + "}", "f.json"));
  std::string path = "overrides.iterations";
  for (size_t d = 2; d < kMaxJsonDepth; ++d) path += "[0]";
  const std::string expected = "f.json: " + path +
                               ": expected JSON nested at most 64 objects and arrays deep, found "
                               "an array nested deeper";
  EXPECT_EQ(
      ParseError("{\"name\": \"x\", \"overrides\": {\"iterations\": " + Nested(150000) + "}}"),
      expected);
  EXPECT_EQ(ParseError("{\"name\": \"x\", \"overrides\": {\"iterations\": " +
                       Nested(kMaxJsonDepth - 1) + "}}"),
            expected);
  // Objects count as arrays do; the path names the element.
  std::string objects;
  for (int d = 0; d < 100000; ++d) objects += "{\"k\": [";
  EXPECT_EQ(ParseError(objects).rfind("f.json: k[0].k[0].k[0]", 0), 0u);
  EXPECT_NE(ParseError(objects).find("found an object nested deeper"), std::string::npos);
}

TEST(ParseJsonFileStreamed, RefusesDeepNestingAndDirectories) {
  const test::fs::path dir = test::TestDirectory();
  test::WriteText(dir / "deep.json", "{\"points\": [1, " + Nested(200000) + "]}");
  const StreamedElement ignore = [](const std::string&, size_t, const nlohmann::json&) {};
  try {
    ParseJsonFileStreamed((dir / "deep.json").string(), {"points"}, ignore);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "deep.json").string());
    EXPECT_EQ(e.path().rfind("points[1][0][0]", 0), 0u) << e.what();
  }
  try {
    ParseJsonFileStreamed(dir.string(), {"points"}, ignore);
    FAIL() << "accepted a directory";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() + ": (top level): expected a file, found a directory");
  }
}

// JSON leaves a repeated key undefined; nlohmann keeps the last. Refused, with its path.
TEST(ParseJson, RefusesARepeatedKey) {
  EXPECT_EQ(ParseError(R"({"iterations": 10, "dt": 1, "iterations": 20})"),
            "f.json: iterations: expected each key at most once in an object, found the key "
            "\"iterations\" a second time");
  EXPECT_EQ(ParseError(R"({"obstacles": [{"radius": 1}, {"radius": 1, "radius": 2}]})"),
            "f.json: obstacles[1].radius: expected each key at most once in an object, found "
            "the key \"radius\" a second time");
  // The same key in different objects is no repeat.
  EXPECT_NO_THROW(ParseJson(R"({"a": {"a": 1}, "b": [{"a": 1}, {"a": 2}]})", "f.json"));
}

// Integers are checked in the type they were written in: 18446744073709551615 was read as a
// double and cast to int, which is undefined (it came out as -2147483648).
TEST(JsonReader, IntegersOutOfRangeAreReportedAsWritten) {
  auto read = [](const std::string& value) -> std::string {
    const nlohmann::json j =
        ParseJson("{\"n\": " + value + ", \"p\": [1, " + value + "]}", "f.json");
    JsonReader r(j, "f.json", "");
    int n = 0;
    std::array<int, 2> p{};
    std::string result;
    try {
      r.Read("n", n);
      result = std::to_string(n);
    } catch (const InputError& e) {
      result = e.what();
    }
    try {
      r.Read("p", p);
      result += " " + std::to_string(p[1]);
    } catch (const InputError& e) {
      result += std::string(" | ") + e.what();
    }
    return result;
  };
  const std::string range = "expected an integer from -2147483648 to 2147483647, found ";
  EXPECT_EQ(read("18446744073709551615"), "f.json: n: " + range +
                                              "18446744073709551615 | f.json: p[1]: " + range +
                                              "18446744073709551615");
  EXPECT_EQ(read("9223372036854775808"), "f.json: n: " + range +
                                             "9223372036854775808 | f.json: p[1]: " + range +
                                             "9223372036854775808");
  EXPECT_EQ(read("-9223372036854775808"), "f.json: n: " + range +
                                              "-9223372036854775808 | f.json: p[1]: " + range +
                                              "-9223372036854775808");
  EXPECT_EQ(read("2147483648"),
            "f.json: n: " + range + "2147483648 | f.json: p[1]: " + range + "2147483648");
  EXPECT_EQ(read("-1e30"), "f.json: n: " + range + "-1e+30 | f.json: p[1]: " + range + "-1e+30");
  EXPECT_EQ(read("2147483648.0"),
            "f.json: n: " + range + "2147483648.0 | f.json: p[1]: " + range + "2147483648.0");
  EXPECT_EQ(
      read("0.5"),
      "f.json: n: expected an integer, found 0.5 | f.json: p[1]: expected an integer, found 0.5");
  EXPECT_EQ(read("2147483647"), "2147483647 2147483647");
  EXPECT_EQ(read("-2147483648"), "-2147483648 -2147483648");
  EXPECT_EQ(read("2147483647.0"), "2147483647 2147483647");
  EXPECT_EQ(read("-2147483648.0"), "-2147483648 -2147483648");
  EXPECT_EQ(read("-0.0"), "0 0");
}

// What mrcov echoes of the input is shown on one line, whatever bytes it holds.
TEST(Visible, ShowsControlCharactersAndBytesThatAreNotUtf8) {
  EXPECT_EQ(Visible("plain ascii, \\ and \"quotes\""), "plain ascii, \\ and \"quotes\"");
  EXPECT_EQ(Visible("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"),
            "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
  EXPECT_EQ(Visible("a\r\n\tb\x01\x7F"), "a\\r\\n\\tb\\x01\\x7F");
  EXPECT_EQ(Visible("\xFF\xFE x \xC3"), "\\xFF\\xFE x \\xC3");  // a truncated sequence too
  EXPECT_EQ(Visible("\xC0\xAF \xED\xA0\x80 \xF4\x90\x80\x80"),  // overlong, surrogate, > U+10FFFF
            "\\xC0\\xAF \\xED\\xA0\\x80 \\xF4\\x90\\x80\\x80");
  EXPECT_EQ(Visible(Visible("\xFF\r")), Visible("\xFF\r"));
  // Every message goes through it.
  EXPECT_EQ(std::string(InputError("f\xFF.json", "a\nb", "x", "y\r").what()),
            "f\\xFF.json: a\\nb: expected x, found y\\r");
}

TEST(Describe, StringsThatAreNotUtf8AreEscapedAndCutBetweenCharacters) {
  // A command-line value that is not JSON becomes a string as it was typed, any bytes at all.
  EXPECT_EQ(Describe(nlohmann::json(std::string("a\xFF\"b"))), "the string \"a\\xFF\\\"b\"");
  const std::string long_text = std::string(34, 'x') + "\xC3\xA9\xC3\xA9\xC3\xA9";
  EXPECT_EQ(Describe(nlohmann::json(long_text)),
            "the string \"" + std::string(34, 'x') + "\xC3\xA9...\"");
  EXPECT_EQ(Describe(nlohmann::json(std::string(38, 'x'))),
            "the string \"" + std::string(38, 'x') + "\"");
  EXPECT_EQ(Describe(nlohmann::json(std::string(39, 'x'))),
            "the string \"" + std::string(36, 'x') + "...\"");
}

}  // namespace
}  // namespace mrcov::io
