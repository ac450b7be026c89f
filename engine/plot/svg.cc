#include "engine/plot/svg.h"

#include <charconv>
#include <cmath>

namespace mrcov::plot {

std::string FormatNumber(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string text = result.ec == std::errc() ? std::string(buffer, result.ptr) : "0";
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

Element::Element(std::string tag) : tag_(std::move(tag)) {}

Element& Element::Attr(std::string_view name, std::string_view value) {
  for (auto& [key, existing] : attributes_) {
    if (key == name) {
      existing = std::string(value);
      return *this;
    }
  }
  attributes_.emplace_back(std::string(name), std::string(value));
  return *this;
}

Element& Element::Attr(std::string_view name, double value, int decimals) {
  return Attr(name, std::string_view(FormatNumber(value, decimals)));
}

Element& Element::Text(std::string_view text) {
  text_ += text;
  return *this;
}

Element& Element::Add(Element child) {
  children_.push_back(std::move(child));
  return *this;
}

Element& Element::Append(Element child) {
  children_.push_back(std::move(child));
  return children_.back();
}

std::string Element::Get(std::string_view name) const {
  for (const auto& [key, value] : attributes_) {
    if (key == name) return value;
  }
  return {};
}

std::string Element::ToString() const {
  std::string out;
  WriteTo(out);
  return out;
}

void Element::WriteStartTag(std::string& out) const {
  out += '<';
  out += tag_;
  for (const auto& [key, value] : attributes_) {
    out += ' ';
    out += key;
    out += "=\"";
    out += EscapeXml(value);
    out += '"';
  }
}

void Element::WriteTo(std::string& out) const {
  WriteStartTag(out);
  if (text_.empty() && children_.empty()) {
    out += "/>";
    return;
  }
  out += '>';
  out += EscapeXml(text_);
  if (!children_.empty()) {
    out += '\n';
    for (const Element& child : children_) {
      child.WriteTo(out);
      out += '\n';
    }
  }
  out += "</";
  out += tag_;
  out += '>';
}

void ElementWriter::Start() {
  if (!out_.empty()) return;
  // WriteTo's layout for an element with children.
  element_.WriteStartTag(out_);
  out_ += '>';
  out_ += EscapeXml(element_.text_);
  out_ += '\n';
  for (const Element& child : element_.children_) {
    child.WriteTo(out_);
    out_ += '\n';
  }
  element_.children_.clear();
}

ElementWriter& ElementWriter::Add(const Element& child) {
  Start();
  child.WriteTo(out_);
  out_ += '\n';
  return *this;
}

ElementWriter& ElementWriter::AddWritten(std::string_view child) {
  Start();
  out_ += child;
  out_ += '\n';
  return *this;
}

std::string ElementWriter::Finish() {
  if (out_.empty()) return element_.ToString();
  out_ += "</";
  out_ += element_.tag_;
  out_ += '>';
  return std::move(out_);
}

Element SvgRoot(double width, double height) {
  Element svg("svg");
  svg.Attr("xmlns", "http://www.w3.org/2000/svg")
      .Attr("width", width)
      .Attr("height", height)
      .Attr("viewBox", "0 0 " + FormatNumber(width) + " " + FormatNumber(height))
      .Attr("font-family", "DejaVu Sans, Helvetica, Arial, sans-serif")
      .Attr("font-size", 12.0);
  return svg;
}

void PathData::Pair(double x, double y) {
  text_ += FormatNumber(x, decimals_);
  text_ += ' ';
  text_ += FormatNumber(y, decimals_);
}

PathData& PathData::MoveTo(double x, double y) {
  text_ += 'M';
  Pair(x, y);
  return *this;
}

PathData& PathData::LineTo(double x, double y) {
  text_ += 'L';
  Pair(x, y);
  return *this;
}

PathData& PathData::Horizontal(double dx) {
  text_ += 'h';
  text_ += FormatNumber(dx, decimals_);
  return *this;
}

PathData& PathData::Vertical(double dy) {
  text_ += 'v';
  text_ += FormatNumber(dy, decimals_);
  return *this;
}

PathData& PathData::Close() {
  text_ += 'z';
  return *this;
}

std::string PointList(const std::vector<double>& x, const std::vector<double>& y, int decimals) {
  std::string out;
  const size_t n = std::min(x.size(), y.size());
  for (size_t p = 0; p < n; ++p) {
    if (p > 0) out += ' ';
    out += FormatNumber(x[p], decimals);
    out += ',';
    out += FormatNumber(y[p], decimals);
  }
  return out;
}

}  // namespace mrcov::plot
