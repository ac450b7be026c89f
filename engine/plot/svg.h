#pragma once
// The SVG document builder every figure is made with: an element tree with attributes in
// insertion order, XML escaping, and fixed-decimal numbers, so that the same input always
// gives byte-identical text.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrcov::plot {

// `value` with at most `decimals` decimals (fixed point, locale-independent), trailing zeros
// and a trailing point removed and "-0" written as "0". Non-finite values give "nan", "inf"
// or "-inf"; figures skip such points rather than write them.
std::string FormatNumber(double value, int decimals = 2);

// Text safe inside XML character data and attribute values: & < > " ' become entities.
std::string EscapeXml(std::string_view text);

// One XML element: a tag, attributes in the order they were first set, escaped text, then
// children.
class Element {
 public:
  explicit Element(std::string tag);

  // Sets an attribute (replacing an earlier value of the same name); the value is escaped
  // when written.
  Element& Attr(std::string_view name, std::string_view value);
  Element& Attr(std::string_view name, const char* value) {
    return Attr(name, std::string_view(value));
  }
  Element& Attr(std::string_view name, const std::string& value) {
    return Attr(name, std::string_view(value));
  }
  // A number, through FormatNumber(value, decimals).
  Element& Attr(std::string_view name, double value, int decimals = 2);

  // Appends character data (escaped when written).
  Element& Text(std::string_view text);

  // Appends a child and returns this element, for chaining.
  Element& Add(Element child);
  // Appends a child and returns a reference to it (valid until the next Add/Append).
  Element& Append(Element child);

  const std::string& tag() const { return tag_; }
  const std::vector<Element>& children() const { return children_; }
  // The value of an attribute, or an empty string.
  std::string Get(std::string_view name) const;

  // The element and its subtree, one element per line, no XML declaration.
  std::string ToString() const;

 private:
  friend class ElementWriter;
  void WriteStartTag(std::string& out) const;  // "<tag" and the attributes
  void WriteTo(std::string& out) const;

  std::string tag_;
  std::vector<std::pair<std::string, std::string>> attributes_;
  std::string text_;
  std::vector<Element> children_;
};

// An element written out as children are added, for figures of thousands of marks, which as
// one tree take tens of MB: Finish() gives what ToString() of `element` with those children
// appended would.
class ElementWriter {
 public:
  explicit ElementWriter(Element element) : element_(std::move(element)) {}

  // Appends a child.
  ElementWriter& Add(const Element& child);
  // Appends a child already written: its ToString() or ElementWriter::Finish().
  ElementWriter& AddWritten(std::string_view child);
  std::string Finish();

 private:
  void Start();

  Element element_;  // the tag, attributes, text and first children
  std::string out_;  // once started: everything up to the end tag
};

// The root <svg> of a figure of `width` x `height` pixels, with the SVG namespace, a viewBox
// and the house font.
Element SvgRoot(double width, double height);

// Path data ("d" attribute) built command by command with fixed decimals.
class PathData {
 public:
  explicit PathData(int decimals = 2) : decimals_(decimals) {}
  PathData& MoveTo(double x, double y);
  PathData& LineTo(double x, double y);
  PathData& Horizontal(double dx);  // relative
  PathData& Vertical(double dy);    // relative
  PathData& Close();
  bool empty() const { return text_.empty(); }
  const std::string& str() const { return text_; }

 private:
  void Pair(double x, double y);
  int decimals_;
  std::string text_;
};

// "x1,y1 x2,y2 ..." for the points attribute of <polyline> and <polygon>.
std::string PointList(const std::vector<double>& x, const std::vector<double>& y, int decimals = 2);

}  // namespace mrcov::plot
