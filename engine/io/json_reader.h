#pragma once
// Reads typed fields out of a JSON object while tracking its path, so that every error names
// the file, the JSON path, what was expected and what was found. Absent keys keep the
// caller's default; keys nobody asked for are errors (Finish).

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace mrcov::io {

class JsonReader {
 public:
  // `node` must outlive the reader. Throws InputError when node is not an object.
  JsonReader(const nlohmann::json& node, std::string file, std::string path);

  bool Has(const char* key) const;
  void Read(const char* key, double& out);
  void Read(const char* key, int& out);
  void Read(const char* key, bool& out);
  void Read(const char* key, std::string& out);
  void Read(const char* key, std::array<double, 2>& out);
  void Read(const char* key, std::array<int, 2>& out);
  void Read(const char* key, std::vector<std::array<double, 2>>& out);
  void Read(const char* key, std::vector<double>& out);
  // A string that must be one of `choices`; returns its index, or -1 when absent.
  int ReadChoice(const char* key, const std::vector<std::string>& choices);

  JsonReader Object(const char* key);
  // The elements of an array of objects; an absent key gives no elements.
  std::vector<JsonReader> Objects(const char* key);
  // The raw node of a present key, marked as read.
  const nlohmann::json& Raw(const char* key);

  // Throws InputError naming the first key that was never read.
  void Finish() const;

  const std::string& file() const { return file_; }
  std::string PathOf(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& expected,
                         const nlohmann::json& found) const;

 private:
  const nlohmann::json* Find(const char* key);

  const nlohmann::json& node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

// "a string \"x\"", "an array of 3 elements", "true", "-1.5" ... for error messages.
std::string Describe(const nlohmann::json& value);

// The deepest nesting of objects and arrays mrcov reads: nothing it reads nests more than
// about 6 deep, and a tree this shallow is copied and compared without deep recursion.
constexpr size_t kMaxJsonDepth = 64;

// Parses JSON text. InputError naming the file: a syntax error (with the byte offset); and,
// with the JSON path, objects and arrays nested deeper than kMaxJsonDepth, a key repeated in
// one object and a number beyond the range of a double. The parse stops at the first.
nlohmann::json ParseJson(const std::string& text, const std::string& file);

// Called with each element of a streamed array: the array's key, the element's index, the
// element.
using StreamedElement =
    std::function<void(const std::string& key, size_t index, const nlohmann::json& value)>;

// ParseJson of the file `file`, read as it is parsed, for files too large to hold as a tree:
// each element of a top-level array whose key is in `streamed` goes to `element` once parsed
// and is left out of the tree returned (the array stays, empty). What `element` throws is
// thrown as it is. InputError also when the file cannot be read.
nlohmann::json ParseJsonFileStreamed(const std::string& file,
                                     const std::vector<std::string>& streamed,
                                     const StreamedElement& element);

}  // namespace mrcov::io
