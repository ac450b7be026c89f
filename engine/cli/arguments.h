#pragma once
// A small command-line parser: positional arguments and --flag VALUE options, checked against
// the options a command declares. Errors are InputError (exit code 2).

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mrcov::cli {

class Arguments {
 public:
  // `valued` options take a value (--seed 3 or --seed=3); `switches` take none.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
            const std::set<std::string>& switches);

  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(const std::string& option) const;
  std::optional<std::string> Value(const std::string& option) const;
  std::optional<uint64_t> Unsigned(const std::string& option) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_seen_;
};

// Parses a non-negative integer, naming `what` in the error.
uint64_t ParseUnsigned(const std::string& text, const std::string& what);

}  // namespace mrcov::cli
