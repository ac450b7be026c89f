#include "engine/io/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <vector>

#include "engine/io/files.h"
#include "engine/io/input_error.h"

namespace mrcov::io {

std::string Describe(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: {
      // Quoted, with quotes and backslashes escaped as JSON writes them, made Visible (a
      // string from the command line need not be UTF-8) and cut to 40 characters, never inside
      // one.
      const std::string& raw = value.get_ref<const std::string&>();
      std::vector<std::string> pieces;
      size_t length = 2;
      for (size_t i = 0; i < raw.size();) {
        const size_t n = std::max<size_t>(Utf8SequenceLength(std::string_view(raw).substr(i)), 1);
        pieces.push_back(raw[i] == '"' || raw[i] == '\\' ? std::string("\\") + raw[i]
                                                         : Visible(raw.substr(i, n)));
        length += pieces.back().size();
        i += n;
      }
      std::string text = "\"";
      for (const std::string& piece : pieces) {
        if (length > 40 && text.size() + piece.size() > 37) return "the string " + text + "...\"";
        text += piece;
      }
      return "the string " + text + "\"";
    }
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(value.size()) + " elements";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::number_float: {
      const double v = value.get<double>();
      if (!std::isfinite(v)) return "a non-finite number";
      return value.dump();
    }
    default:
      return value.dump();
  }
}

namespace {

// Tracks where the parser is, so that an error inside a value (a number too large for a
// double) can name its JSON path.
class PathTracker {
 public:
  explicit PathTracker(const std::string& file) : file_(file) {}

  // Also refuses, before the tree holds them, an object or array nested deeper than
  // kMaxJsonDepth and a key that its object already has.
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        // Checked first, so that the path names this value as an element of its array.
        if (frames_.size() >= kMaxJsonDepth) {
          throw InputError(
              file_, Path(),
              "JSON nested at most " + std::to_string(kMaxJsonDepth) + " objects and arrays deep",
              "an " + std::string(event == Event::array_start ? "array" : "object") +
                  " nested deeper");
        }
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        frames_.push_back({event == Event::array_start, "", -1, {}});
        break;
      case Event::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) {
          throw InputError(file_, Path(), "each key at most once in an object",
                           "the key \"" + frame.key + "\" a second time");
        }
        break;
      }
      case Event::value:
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        break;
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        break;
    }
    return true;
  }

  // Whether the event just tracked was one of an element of a top-level array whose key is
  // among `keys`; if so, that key and the element's index.
  bool InTopLevelArray(const std::vector<std::string>& keys, std::string& key,
                       size_t& index) const {
    if (frames_.size() != 2 || frames_[0].array || !frames_[1].array) return false;
    for (const std::string& k : keys) {
      if (k == frames_[0].key) {
        key = k;
        index = static_cast<size_t>(frames_[1].index);
        return true;
      }
    }
    return false;
  }

  // The path of the value being parsed now.
  std::string Path() const {
    std::string path;
    for (size_t f = 0; f < frames_.size(); ++f) {
      const Frame& frame = frames_[f];
      if (frame.array) {
        const int index = f + 1 == frames_.size() ? frame.index + 1 : frame.index;
        path += "[" + std::to_string(index) + "]";
      } else if (!frame.key.empty()) {
        path += (path.empty() ? "" : ".") + frame.key;
      }
    }
    return path;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    int index;
    std::set<std::string> keys;  // of an object, those seen so far
  };
  std::string file_;
  std::vector<Frame> frames_;
};

// nlohmann::json::parse(input, callback) with ParseJson's errors.
template <typename Input, typename Callback>
nlohmann::json Parse(Input& input, const std::string& file, const PathTracker& tracker,
                     Callback callback) {
  try {
    return nlohmann::json::parse(input, callback);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 10:
    // syntax error while parsing object key - unexpected '}'; expected string literal".
    const std::string what = e.what();
    const size_t detail = what.find("syntax error ");
    throw InputError(file + ": not valid JSON (at byte " + std::to_string(e.byte) + ")" +
                     (detail == std::string::npos ? "" : ": " + what.substr(detail)));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double (1e999): the one non-finite number JSON can hold.
    throw InputError(file, tracker.Path(), "a finite number", "a number out of range");
  }
}

// Thrown through the parser when a streamed element's handler failed, with its exception.
struct ElementFailed {
  std::exception_ptr error;
};

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& file) {
  PathTracker tracker(file);
  return Parse(text, file, tracker, std::ref(tracker));
}

nlohmann::json ParseJsonFileStreamed(const std::string& file,
                                     const std::vector<std::string>& streamed,
                                     const StreamedElement& element) {
  RequireNotDirectory(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read (no such file, or no permission)");
  PathTracker tracker(file);
  auto callback = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    tracker(depth, event, parsed);
    using Event = nlohmann::json::parse_event_t;
    std::string key;
    size_t index = 0;
    // An element ends as a value, or with the end of its object or array.
    if ((event != Event::value && event != Event::object_end && event != Event::array_end) ||
        !tracker.InTopLevelArray(streamed, key, index)) {
      return true;
    }
    try {
      element(key, index, parsed);
    } catch (...) {
      throw ElementFailed{std::current_exception()};
    }
    return false;  // not kept in the tree
  };
  try {
    return Parse(in, file, tracker, callback);
  } catch (const ElementFailed& failed) {
    std::rethrow_exception(failed.error);
  }
}

JsonReader::JsonReader(const nlohmann::json& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.is_object()) throw InputError(file_, path_, "an object", Describe(node_));
}

std::string JsonReader::PathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::Fail(const std::string& key, const std::string& expected,
                      const nlohmann::json& found) const {
  throw InputError(file_, PathOf(key), expected, Describe(found));
}

bool JsonReader::Has(const char* key) const { return node_.contains(key); }

const nlohmann::json* JsonReader::Find(const char* key) {
  const auto it = node_.find(key);
  if (it == node_.end()) return nullptr;
  read_.insert(key);
  return &*it;
}

const nlohmann::json& JsonReader::Raw(const char* key) {
  const nlohmann::json* value = Find(key);
  if (!value) throw InputError(file_, PathOf(key), "a value", "nothing (the key is missing)");
  return *value;
}

namespace {

bool IsFiniteNumber(const nlohmann::json& v) {
  return v.is_number() && std::isfinite(v.get<double>());
}

// Whether `v` is an integer, whatever its range: 100.0 is one, 100.5 and 1e999 are not.
bool IsInteger(const nlohmann::json& v) {
  if (v.is_number_integer()) return true;  // signed or unsigned
  if (!v.is_number_float()) return false;
  const double d = v.get<double>();
  return std::isfinite(d) && d == std::floor(d);
}

// The int `v` holds into `out`, converted without an undefined cast; false when `v` is not an
// integer or is one beyond the range of int (18446744073709551615, -1e30).
bool ToInt(const nlohmann::json& v, int& out) {
  constexpr int kMin = std::numeric_limits<int>::min();
  constexpr int kMax = std::numeric_limits<int>::max();
  if (v.is_number_unsigned()) {
    const uint64_t u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(kMax)) return false;
    out = static_cast<int>(u);
    return true;
  }
  if (v.is_number_integer()) {
    const int64_t i = v.get<int64_t>();
    if (i < kMin || i > kMax) return false;
    out = static_cast<int>(i);
    return true;
  }
  if (!IsInteger(v)) return false;
  const double d = v.get<double>();
  if (!(d >= static_cast<double>(kMin) && d <= static_cast<double>(kMax))) return false;
  out = static_cast<int>(d);
  return true;
}

// Reads the int at `key` (with `at` its place for errors) or fails saying what it is not.
void ReadInt(const JsonReader& r, const std::string& at, const nlohmann::json& v, int& out) {
  if (ToInt(v, out)) return;
  r.Fail(at,
         IsInteger(v) ? "an integer from " + std::to_string(std::numeric_limits<int>::min()) +
                            " to " + std::to_string(std::numeric_limits<int>::max())
                      : std::string("an integer"),
         v);
}

}  // namespace

void JsonReader::Read(const char* key, double& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!IsFiniteNumber(*v)) Fail(key, "a finite number", *v);
  out = v->get<double>();
}

void JsonReader::Read(const char* key, int& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  ReadInt(*this, key, *v, out);
}

void JsonReader::Read(const char* key, bool& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_boolean()) Fail(key, "true or false", *v);
  out = v->get<bool>();
}

void JsonReader::Read(const char* key, std::string& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_string()) Fail(key, "a string", *v);
  out = v->get<std::string>();
}

void JsonReader::Read(const char* key, std::array<double, 2>& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_array() || v->size() != 2) Fail(key, "a point [x, y]", *v);
  for (size_t i = 0; i < 2; ++i) {
    if (!IsFiniteNumber((*v)[i])) {
      Fail(std::string(key) + "[" + std::to_string(i) + "]", "a finite number", (*v)[i]);
    }
    out[i] = (*v)[i].get<double>();
  }
}

void JsonReader::Read(const char* key, std::array<int, 2>& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_array() || v->size() != 2) Fail(key, "a pair of integers [a, b]", *v);
  for (size_t i = 0; i < 2; ++i) {
    ReadInt(*this, std::string(key) + "[" + std::to_string(i) + "]", (*v)[i], out[i]);
  }
}

void JsonReader::Read(const char* key, std::vector<std::array<double, 2>>& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_array()) Fail(key, "an array of points [[x, y], ...]", *v);
  std::vector<std::array<double, 2>> points;
  for (size_t p = 0; p < v->size(); ++p) {
    const nlohmann::json& point = (*v)[p];
    const std::string at = std::string(key) + "[" + std::to_string(p) + "]";
    if (!point.is_array() || point.size() != 2) Fail(at, "a point [x, y]", point);
    for (size_t i = 0; i < 2; ++i) {
      if (!IsFiniteNumber(point[i]))
        Fail(at + "[" + std::to_string(i) + "]", "a finite number", point[i]);
    }
    points.push_back({point[0].get<double>(), point[1].get<double>()});
  }
  out = std::move(points);
}

void JsonReader::Read(const char* key, std::vector<double>& out) {
  const nlohmann::json* v = Find(key);
  if (!v) return;
  if (!v->is_array()) Fail(key, "an array of numbers", *v);
  std::vector<double> numbers;
  for (size_t n = 0; n < v->size(); ++n) {
    const nlohmann::json& number = (*v)[n];
    if (!IsFiniteNumber(number)) {
      Fail(std::string(key) + "[" + std::to_string(n) + "]", "a finite number", number);
    }
    numbers.push_back(number.get<double>());
  }
  out = std::move(numbers);
}

int JsonReader::ReadChoice(const char* key, const std::vector<std::string>& choices) {
  const nlohmann::json* v = Find(key);
  if (!v) return -1;
  std::string expected = "one of";
  for (size_t c = 0; c < choices.size(); ++c) {
    expected += (c ? ", \"" : " \"") + choices[c] + "\"";
    if (v->is_string() && v->get<std::string>() == choices[c]) return static_cast<int>(c);
  }
  Fail(key, expected, *v);
}

JsonReader JsonReader::Object(const char* key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const nlohmann::json* v = Find(key);
  if (!v) return JsonReader(kEmpty, file_, PathOf(key));
  if (!v->is_object()) Fail(key, "an object", *v);
  return JsonReader(*v, file_, PathOf(key));
}

std::vector<JsonReader> JsonReader::Objects(const char* key) {
  std::vector<JsonReader> elements;
  const nlohmann::json* v = Find(key);
  if (!v) return elements;
  if (!v->is_array()) Fail(key, "an array of objects", *v);
  for (size_t i = 0; i < v->size(); ++i) {
    const std::string at = PathOf(key) + "[" + std::to_string(i) + "]";
    if (!(*v)[i].is_object()) throw InputError(file_, at, "an object", Describe((*v)[i]));
    elements.emplace_back((*v)[i], file_, at);
  }
  return elements;
}

void JsonReader::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!read_.count(it.key())) {
      throw InputError(file_, PathOf(it.key()), "a known key", "an unknown key");
    }
  }
}

}  // namespace mrcov::io
