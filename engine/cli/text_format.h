#pragma once
// Numbers as the generated reports print them.

#include <cstdio>
#include <string>

namespace mrcov::cli {

// `v` with `decimals` digits after the point, as printf's "%.*f".
inline std::string Fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace mrcov::cli
