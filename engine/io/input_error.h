#pragma once
// Bad input: one error type, thrown at the boundary, turned into exit code 2 by main.

#include <stdexcept>
#include <string>

namespace mrcov::io {

class InputError : public std::runtime_error {
 public:
  // "<file>: <path>: expected <expected>, found <found>"
  InputError(const std::string& file, const std::string& path, const std::string& expected,
             const std::string& found)
      : std::runtime_error(file + ": " + (path.empty() ? std::string("(top level)") : path) +
                           ": expected " + expected + ", found " + found),
        file_(file),
        path_(path),
        expected_(expected),
        found_(found) {}
  // A problem that is not about one field, e.g. a file that cannot be read.
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, path_, expected_, found_;
};

}  // namespace mrcov::io
