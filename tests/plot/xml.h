#pragma once
// Test support: a small, strict XML parser for the SVG the plot layer writes. It checks
// well-formedness (one root, matching tags, quoted attributes without '<', no duplicate
// attributes, only known entity references) and returns the element tree to query.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mrcov::test {

struct XmlNode {
  std::string tag;
  std::map<std::string, std::string> attributes;  // values with entities decoded
  std::string text;                               // character data directly inside
  std::vector<std::unique_ptr<XmlNode>> children;

  std::string Attr(const std::string& name) const {
    const auto it = attributes.find(name);
    return it == attributes.end() ? std::string() : it->second;
  }
  bool HasClass(const std::string& name) const {
    const std::string classes = " " + Attr("class") + " ";
    return classes.find(" " + name + " ") != std::string::npos;
  }
  // Every element of the subtree (this one included) for which `match` holds, in document
  // order.
  template <typename Match>
  void Collect(const Match& match, std::vector<const XmlNode*>& out) const {
    if (match(*this)) out.push_back(this);
    for (const auto& child : children) child->Collect(match, out);
  }
  std::vector<const XmlNode*> ByClass(const std::string& name) const {
    std::vector<const XmlNode*> out;
    Collect([&](const XmlNode& n) { return n.HasClass(name); }, out);
    return out;
  }
  std::vector<const XmlNode*> ByTag(const std::string& name) const {
    std::vector<const XmlNode*> out;
    Collect([&](const XmlNode& n) { return n.tag == name; }, out);
    return out;
  }
  // All character data of the subtree, concatenated.
  std::string AllText() const {
    std::string out = text;
    for (const auto& child : children) out += child->AllText();
    return out;
  }
};

class XmlParser {
 public:
  // Throws std::runtime_error with the byte offset of the first problem.
  static std::unique_ptr<XmlNode> Parse(std::string_view text) {
    XmlParser parser(text);
    parser.SkipProlog();
    auto root = parser.Element();
    parser.SkipMisc();
    if (parser.at_ < text.size()) parser.Fail("content after the root element");
    return root;
  }

 private:
  explicit XmlParser(std::string_view text) : text_(text) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("XML: " + what + " at byte " + std::to_string(at_));
  }
  bool StartsWith(std::string_view s) const { return text_.substr(at_, s.size()) == s; }
  void Expect(std::string_view s) {
    if (!StartsWith(s)) Fail("expected \"" + std::string(s) + "\"");
    at_ += s.size();
  }
  void SkipSpace() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\t' || text_[at_] == '\r')) {
      ++at_;
    }
  }
  void SkipComment() {
    Expect("<!--");
    const size_t end = text_.find("-->", at_);
    if (end == std::string_view::npos) Fail("unterminated comment");
    at_ = end + 3;
  }
  void SkipProlog() {
    SkipSpace();
    if (StartsWith("<?xml")) {
      const size_t end = text_.find("?>", at_);
      if (end == std::string_view::npos) Fail("unterminated declaration");
      at_ = end + 2;
    }
    SkipMisc();
  }
  void SkipMisc() {
    while (true) {
      SkipSpace();
      if (StartsWith("<!--")) {
        SkipComment();
      } else {
        return;
      }
    }
  }
  static bool NameChar(char c, bool first) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    return first ? letter : letter || (c >= '0' && c <= '9') || c == '-' || c == '.';
  }
  std::string Name() {
    const size_t start = at_;
    if (at_ >= text_.size() || !NameChar(text_[at_], true)) Fail("expected a name");
    while (at_ < text_.size() && NameChar(text_[at_], false)) ++at_;
    return std::string(text_.substr(start, at_ - start));
  }
  // Decodes character data or an attribute value up to (not including) `stop`.
  std::string Characters(char stop) {
    std::string out;
    while (at_ < text_.size() && text_[at_] != stop) {
      const char c = text_[at_];
      if (c == '<') Fail("'<' in character data or an attribute value");
      if (c == '&') {
        const size_t end = text_.find(';', at_);
        if (end == std::string_view::npos || end - at_ > 10) Fail("unterminated entity");
        const std::string_view entity = text_.substr(at_ + 1, end - at_ - 1);
        if (entity == "amp") {
          out += '&';
        } else if (entity == "lt") {
          out += '<';
        } else if (entity == "gt") {
          out += '>';
        } else if (entity == "quot") {
          out += '"';
        } else if (entity == "apos") {
          out += '\'';
        } else if (!entity.empty() && entity[0] == '#') {
          out += '?';  // numeric references are well-formed; their code point is not needed
        } else {
          Fail("unknown entity &" + std::string(entity) + ";");
        }
        at_ = end + 1;
        continue;
      }
      out += c;
      ++at_;
    }
    return out;
  }
  std::unique_ptr<XmlNode> Element() {
    Expect("<");
    auto node = std::make_unique<XmlNode>();
    node->tag = Name();
    while (true) {
      const size_t before = at_;
      SkipSpace();
      if (StartsWith("/>")) {
        at_ += 2;
        return node;
      }
      if (StartsWith(">")) {
        ++at_;
        break;
      }
      if (at_ == before) Fail("expected white space before an attribute");
      const std::string name = Name();
      SkipSpace();
      Expect("=");
      SkipSpace();
      if (at_ >= text_.size() || (text_[at_] != '"' && text_[at_] != '\'')) {
        Fail("unquoted attribute value");
      }
      const char quote = text_[at_++];
      std::string value = Characters(quote);
      Expect(std::string_view(&quote, 1));
      if (!node->attributes.emplace(name, std::move(value)).second) {
        Fail("duplicate attribute " + name);
      }
    }
    while (true) {
      // White space between elements is layout, not content.
      const std::string chunk = Characters('<');
      if (chunk.find_first_not_of(" \n\t\r") != std::string::npos) node->text += chunk;
      if (at_ >= text_.size()) Fail("unclosed element <" + node->tag + ">");
      if (StartsWith("</")) {
        at_ += 2;
        const std::string closing = Name();
        if (closing != node->tag) Fail("</" + closing + "> closes <" + node->tag + ">");
        SkipSpace();
        Expect(">");
        return node;
      }
      if (StartsWith("<!--")) {
        SkipComment();
        continue;
      }
      node->children.push_back(Element());
    }
  }

  std::string_view text_;
  size_t at_ = 0;
};

}  // namespace mrcov::test
