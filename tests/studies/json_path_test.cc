// Scenario field paths ("obstacles[0].start"), command-line values and their splitting.

#include "engine/io/json_path.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mrcov::io {
namespace {

using nlohmann::json;

json Document() {
  return json::parse(R"({
    "iterations": 500,
    "avoidance": {"safety_margin": 5.0, "speeds": 8},
    "obstacles": [{"start": [1, 4]}, {"start": [2, 3], "radius": 0.5}],
    "bound": [[0, 0], [0, 10], [10, 10]]
  })");
}

TEST(FindAtPathTest, FindsFieldsElementsAndNestedArrays) {
  json doc = Document();
  ASSERT_NE(FindAtPath(doc, "iterations"), nullptr);
  EXPECT_EQ(*FindAtPath(doc, "iterations"), 500);
  EXPECT_EQ(*FindAtPath(doc, "avoidance.safety_margin"), 5.0);
  EXPECT_EQ(*FindAtPath(doc, "obstacles[1].radius"), 0.5);
  EXPECT_EQ(*FindAtPath(doc, "obstacles[0].start"), json::parse("[1, 4]"));
  EXPECT_EQ(*FindAtPath(doc, "obstacles[0].start[1]"), 4);
  EXPECT_EQ(*FindAtPath(doc, "bound[2][0]"), 10);
  EXPECT_TRUE(FindAtPath(doc, "obstacles[1]")->is_object());
  EXPECT_TRUE(FindAtPath(doc, "avoidance")->is_object());
}

TEST(FindAtPathTest, PointsIntoTheDocument) {
  json doc = Document();
  *FindAtPath(doc, "obstacles[1].start") = json::parse("[7, 7]");
  *FindAtPath(doc, "avoidance.speeds") = 3;
  EXPECT_EQ(doc["obstacles"][1]["start"], json::parse("[7, 7]"));
  EXPECT_EQ(doc["avoidance"]["speeds"], 3);
  EXPECT_EQ(doc["obstacles"][0]["start"], json::parse("[1, 4]"));
}

TEST(FindAtPathTest, MissingFieldsAndIndicesOutOfRangeAreNull) {
  json doc = Document();
  for (const char* path :
       {"iteration", "avoidance.margin", "avoidance.safety_margin.x", "obstacles[2].start",
        "obstacles[3].start", "obstacles[0].velocity", "bound[3]", "bound[0][2]", "iterations[0]",
        "avoidance[0]", "obstacles.start", "nothing.at.all"}) {
    EXPECT_EQ(FindAtPath(doc, path), nullptr) << path;
  }
}

TEST(FindAtPathTest, MalformedPathsAreNull) {
  json doc = Document();
  for (const char* path : {"",
                           ".",
                           "a..b",
                           "avoidance..safety_margin",
                           ".iterations",
                           "iterations.",
                           "avoidance.",
                           "obstacles[",
                           "obstacles[0",
                           "obstacles[]",
                           "obstacles[x]",
                           "obstacles[-1]",
                           "obstacles[ 0]",
                           "obstacles[0]]",
                           "obstacles]0[",
                           "[0]",
                           "obstacles[0]start",
                           "obstacles[0].",
                           "obstacles[0]..start",
                           "obstacles.[0]",
                           "obstacles[18446744073709551616]",
                           "obstacles[0].start[18446744073709551617]"}) {
    EXPECT_EQ(FindAtPath(doc, path), nullptr) << path;
  }
}

TEST(ParseValueTextTest, JsonWhenValidOtherwiseAString) {
  EXPECT_EQ(ParseValueText("3"), json(3));
  EXPECT_TRUE(ParseValueText("3").is_number_integer());
  EXPECT_EQ(ParseValueText("2.5"), json(2.5));
  EXPECT_EQ(ParseValueText("1e3"), json(1000.0));
  EXPECT_EQ(ParseValueText("-7"), json(-7));
  EXPECT_EQ(ParseValueText("true"), json(true));
  EXPECT_EQ(ParseValueText("[1,4]"), json::parse("[1, 4]"));
  EXPECT_EQ(ParseValueText("[[0,0],[0,5],[5,5]]"), json::parse("[[0,0],[0,5],[5,5]]"));
  EXPECT_EQ(ParseValueText("{\"a\":1}"), json::parse("{\"a\": 1}"));
  EXPECT_EQ(ParseValueText("\"quoted\""), json("quoted"));
  EXPECT_EQ(ParseValueText("uniform"), json("uniform"));
  EXPECT_EQ(ParseValueText("least_squares"), json("least_squares"));
  EXPECT_EQ(ParseValueText("[1,4"), json("[1,4"));
  EXPECT_EQ(ParseValueText(""), json(""));
}

TEST(SplitTopLevelTest, SplitsAtCommasOutsideBracketsAndQuotes) {
  using V = std::vector<std::string>;
  EXPECT_EQ(SplitTopLevel("3"), V({"3"}));
  EXPECT_EQ(SplitTopLevel("1,5,20"), V({"1", "5", "20"}));
  EXPECT_EQ(SplitTopLevel("[1,4],[2,3]"), V({"[1,4]", "[2,3]"}));
  EXPECT_EQ(SplitTopLevel("[1,4],[2,3],[0,8]"), V({"[1,4]", "[2,3]", "[0,8]"}));
  EXPECT_EQ(SplitTopLevel("[[0,0],[0,5]],[[1,1]]"), V({"[[0,0],[0,5]]", "[[1,1]]"}));
  EXPECT_EQ(SplitTopLevel("{\"a\":1,\"b\":2},3"), V({"{\"a\":1,\"b\":2}", "3"}));
  EXPECT_EQ(SplitTopLevel("\"a,b\",c"), V({"\"a,b\"", "c"}));
  EXPECT_EQ(SplitTopLevel("grid,uniform"), V({"grid", "uniform"}));
  EXPECT_EQ(SplitTopLevel(""), V({""}));
  EXPECT_EQ(SplitTopLevel("1,"), V({"1", ""}));
}

}  // namespace
}  // namespace mrcov::io
