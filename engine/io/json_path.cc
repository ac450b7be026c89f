#include "engine/io/json_path.h"

#include <cctype>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace mrcov::io {

nlohmann::json* FindAtPath(nlohmann::json& root, const std::string& path) {
  nlohmann::json* node = &root;
  size_t at = 0;
  if (path.empty()) return nullptr;
  while (at < path.size()) {
    if (path[at] == '[') {
      const size_t close = path.find(']', at);
      if (close == std::string::npos || close == at + 1) return nullptr;
      size_t index = 0;
      for (size_t c = at + 1; c < close; ++c) {
        if (!std::isdigit(static_cast<unsigned char>(path[c])) || c - at > 9) return nullptr;
        index = index * 10 + static_cast<size_t>(path[c] - '0');
      }
      if (!node->is_array() || index >= node->size()) return nullptr;
      node = &(*node)[index];
      at = close + 1;
      if (at < path.size() && path[at] != '.' && path[at] != '[') return nullptr;
      if (at < path.size() && path[at] == '.' && (++at == path.size() || path[at] == '['))
        return nullptr;
      continue;
    }
    size_t end = at;
    while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
    const std::string key = path.substr(at, end - at);
    if (key.empty() || !node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
    at = end;
    if (at < path.size() && path[at] == '.') {
      ++at;
      if (at == path.size() || path[at] == '[') return nullptr;
    }
  }
  return node;
}

nlohmann::json ParseValueText(const std::string& text, const std::string& where) {
  if (!nlohmann::json::accept(text)) return nlohmann::json(text);
  try {
    return ParseJson(text, "command line");
  } catch (const InputError& e) {
    if (e.expected().empty()) return nlohmann::json(text);  // not JSON after all
    throw InputError("command line",
                     e.path().empty() ? where : where + " (in its value, at " + e.path() + ")",
                     e.expected(), e.found());
  }
}

std::vector<std::string> SplitTopLevel(const std::string& text) {
  std::vector<std::string> parts;
  int depth = 0;
  bool quoted = false;
  std::string current;
  for (char c : text) {
    if (c == '"') quoted = !quoted;
    if (!quoted && (c == '[' || c == '{')) ++depth;
    if (!quoted && (c == ']' || c == '}')) --depth;
    if (!quoted && depth == 0 && c == ',') {
      parts.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  parts.push_back(current);
  return parts;
}

}  // namespace mrcov::io
