#include "engine/cli/arguments.h"

#include "engine/io/files.h"
#include "engine/io/input_error.h"

namespace mrcov::cli {

uint64_t ParseUnsigned(const std::string& text, const std::string& what) {
  uint64_t value = 0;
  if (!io::ParseWhole(text, value)) {
    throw io::InputError("command line: " + what + ": expected a non-negative integer, found \"" +
                         text + "\"");
  }
  return value;
}

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& switches) {
  for (size_t a = 0; a < args.size(); ++a) {
    const std::string& arg = args[a];
    if (arg.size() < 2 || arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg;
    std::optional<std::string> inline_value;
    if (const size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      inline_value = arg.substr(eq + 1);
    }
    if (switches_seen_.count(name) || values_.count(name)) {
      throw io::InputError("command line: " + name + ": expected once, found twice");
    }
    if (switches.count(name) && !inline_value) {
      switches_seen_.insert(name);
    } else if (valued.count(name)) {
      if (!inline_value && a + 1 >= args.size()) {
        throw io::InputError("command line: " + name + ": expected a value, found nothing");
      }
      values_[name] = inline_value ? *inline_value : args[++a];
    } else {
      throw io::InputError("command line: " + name + ": expected one of the command's options " +
                           "(see --help), found an unknown option");
    }
  }
}

bool Arguments::Has(const std::string& option) const {
  return switches_seen_.count(option) > 0 || values_.count(option) > 0;
}

std::optional<std::string> Arguments::Value(const std::string& option) const {
  const auto it = values_.find(option);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<uint64_t> Arguments::Unsigned(const std::string& option) const {
  const std::optional<std::string> text = Value(option);
  if (!text) return std::nullopt;
  return ParseUnsigned(*text, option);
}

}  // namespace mrcov::cli
