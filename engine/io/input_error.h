#pragma once
// Bad input: one error type, thrown at the boundary, turned into exit code 2 by main.

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mrcov::io {

// The length of the UTF-8 sequence that starts `text` (1 to 4), or 0 when it does not start
// with a well-formed one (a stray continuation byte, an overlong form, a surrogate, a code
// point beyond U+10FFFF or a truncated sequence).
inline size_t Utf8SequenceLength(std::string_view text) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return 1;
  size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (text.size() < length) return 0;
  if (byte(1) < low || byte(1) > high) return 0;
  for (size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  }
  return length;
}

// `text` as a terminal shows it unambiguously, on one line: carriage returns, newlines and
// tabs as \r, \n and \t, other control characters and bytes that are not UTF-8 as \xNN;
// well-formed UTF-8 is kept. Backslashes are kept as they are, so applying it twice changes
// nothing more.
inline std::string Visible(std::string_view text) {
  std::string shown;
  shown.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8SequenceLength(text.substr(i));
    if (c == '\r') {
      shown += "\\r";
    } else if (c == '\n') {
      shown += "\\n";
    } else if (c == '\t') {
      shown += "\\t";
    } else if (length == 0 || c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      shown += hex;
    } else {
      shown.append(text.substr(i, length));
      i += length;
      continue;
    }
    ++i;
  }
  return shown;
}

class InputError : public std::runtime_error {
 public:
  // "<file>: <path>: expected <expected>, found <found>", made Visible.
  InputError(const std::string& file, const std::string& path, const std::string& expected,
             const std::string& found)
      : std::runtime_error(Visible(file + ": " +
                                   (path.empty() ? std::string("(top level)") : path) +
                                   ": expected " + expected + ", found " + found)),
        file_(file),
        path_(path),
        expected_(expected),
        found_(found) {}
  // A problem that is not about one field, e.g. a file that cannot be read; made Visible.
  explicit InputError(const std::string& message) : std::runtime_error(Visible(message)) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, path_, expected_, found_;
};

}  // namespace mrcov::io
