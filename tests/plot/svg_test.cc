// The SVG document builder: numbers, escaping, elements.

#include "engine/plot/svg.h"

#include <gtest/gtest.h>

#include "tests/plot/xml.h"

namespace mrcov::plot {
namespace {

TEST(FormatNumber, FixedDecimalsWithoutTrailingZeros) {
  EXPECT_EQ(FormatNumber(1.5), "1.5");
  EXPECT_EQ(FormatNumber(2.0), "2");
  EXPECT_EQ(FormatNumber(0.125, 2), "0.12");  // round half to even on the exact binary value
  EXPECT_EQ(FormatNumber(0.126, 2), "0.13");
  EXPECT_EQ(FormatNumber(123456.789, 1), "123456.8");
  EXPECT_EQ(FormatNumber(1e-9, 3), "0");
  EXPECT_EQ(FormatNumber(10.0, 0), "10");
  EXPECT_EQ(FormatNumber(1234.5678, 6), "1234.5678");
}

TEST(FormatNumber, NegativeZeroIsZero) {
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(-0.001, 2), "0");
  EXPECT_EQ(FormatNumber(-0.5, 2), "-0.5");
}

TEST(FormatNumber, NonFinite) {
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(EscapeXml, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(EscapeXml("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
  EXPECT_EQ(EscapeXml("plain \u03c6"), "plain \u03c6");
}

TEST(Element, WritesAttributesInOrderAndEscapes) {
  Element e("text");
  e.Attr("x", 1.0).Attr("y", 2.25).Attr("class", "a&b").Text("1 < 2");
  EXPECT_EQ(e.ToString(), "<text x=\"1\" y=\"2.25\" class=\"a&amp;b\">1 &lt; 2</text>");
}

TEST(Element, ReplacesAnAttributeInPlace) {
  Element e("rect");
  e.Attr("width", 3.0).Attr("height", 4.0).Attr("width", 5.0);
  EXPECT_EQ(e.ToString(), "<rect width=\"5\" height=\"4\"/>");
  EXPECT_EQ(e.Get("width"), "5");
  EXPECT_EQ(e.Get("missing"), "");
}

TEST(Element, NestsChildrenOnePerLine) {
  Element g("g");
  g.Add(Element("circle").Attr("r", 1.0));
  g.Append(Element("g")).Add(Element("line"));
  EXPECT_EQ(g.ToString(), "<g>\n<circle r=\"1\"/>\n<g>\n<line/>\n</g>\n</g>");
  EXPECT_EQ(g.children().size(), 2u);
}

// Written child by child, an element reads as the tree would: its text, the children it had,
// those added, a nested writer's; without children added, as the element alone.
TEST(ElementWriter, WritesWhatTheTreeWould) {
  Element tree("svg");
  tree.Attr("width", 3.0).Text("a < b");
  tree.Add(Element("title").Text("T"));
  ElementWriter written(tree);
  Element inner("g");
  inner.Attr("class", "bars");
  ElementWriter inner_written(inner);
  for (double x : {1.0, 2.5}) {
    const Element bar = Element("rect").Attr("x", x);
    tree.Add(bar);
    written.Add(bar);
    inner.Add(bar);
    inner_written.Add(bar);
  }
  tree.Add(inner);
  written.AddWritten(inner_written.Finish());
  EXPECT_EQ(written.Finish(), tree.ToString());
  const Element lone = Element("g").Add(Element("line"));
  EXPECT_EQ(ElementWriter(lone).Finish(), lone.ToString());
  EXPECT_EQ(ElementWriter(Element("line")).Finish(), "<line/>");
}

TEST(Element, DecimalsPerAttribute) {
  Element e("circle");
  e.Attr("cx", 1.23456).Attr("cy", 1.23456, 4).Attr("r", 1.23456, 0);
  EXPECT_EQ(e.ToString(), "<circle cx=\"1.23\" cy=\"1.2346\" r=\"1\"/>");
}

TEST(SvgRoot, IsAWellFormedSvgDocument) {
  Element svg = SvgRoot(300, 200);
  svg.Add(Element("title").Text("A & B"));
  const auto root = test::XmlParser::Parse(svg.ToString());
  EXPECT_EQ(root->tag, "svg");
  EXPECT_EQ(root->Attr("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root->Attr("viewBox"), "0 0 300 200");
  EXPECT_EQ(root->children[0]->text, "A & B");
}

TEST(PathData, CommandsWithFixedDecimals) {
  PathData d(1);
  d.MoveTo(0, 0.04).LineTo(1.26, 2).Horizontal(3).Vertical(-0.55).Close();
  EXPECT_EQ(d.str(), "M0 0L1.3 2h3v-0.6z");
  EXPECT_FALSE(d.empty());
  EXPECT_TRUE(PathData().empty());
}

TEST(PointList, PairsSeparatedBySpaces) {
  EXPECT_EQ(PointList({1, 2.5}, {3, 4.125}, 2), "1,3 2.5,4.12");
  EXPECT_EQ(PointList({}, {}), "");
}

TEST(XmlParser, RejectsMalformedDocuments) {
  for (const char* bad : {"<a>", "<a></b>", "<a x=1/>", "<a x=\"<\"/>", "<a x=\"1\" x=\"2\"/>",
                          "<a>&nbsp;</a>", "<a/><b/>", "<a>x < y</a>"}) {
    EXPECT_THROW(test::XmlParser::Parse(bad), std::runtime_error) << bad;
  }
  EXPECT_NO_THROW(test::XmlParser::Parse("<a x='1'><!-- c --><b>&amp;&#955;</b></a>"));
}

}  // namespace
}  // namespace mrcov::plot
