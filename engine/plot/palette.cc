#include "engine/plot/palette.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrcov::plot {

std::string RobotColour(size_t index) { return kRobotColours[index % kRobotColours.size()]; }

std::string SeriesColour(size_t index) {
  static constexpr std::array<size_t, 7> kOrder = {0, 1, 2, 4, 5, 6, 7};
  return kOkabeIto[kOrder[index % kOrder.size()]];
}

std::string HexColour(Rgb colour) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", colour.r, colour.g, colour.b);
  return buffer;
}

Rgb ColourRamp::At(double t) const {
  if (stops.empty()) return {};
  if (stops.size() == 1 || !(t > 0.0)) return stops.front();
  if (t >= 1.0) return stops.back();
  const double position = t * static_cast<double>(stops.size() - 1);
  const auto low = static_cast<size_t>(std::floor(position));
  const double f = position - static_cast<double>(low);
  const Rgb a = stops[low];
  const Rgb b = stops[std::min(low + 1, stops.size() - 1)];
  const auto mix = [f](uint8_t u, uint8_t v) {
    return static_cast<uint8_t>(std::lround(u + f * (static_cast<double>(v) - u)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

ColourRamp ViridisRamp() {
  return {{{68, 1, 84},
           {71, 44, 122},
           {59, 81, 139},
           {44, 113, 142},
           {33, 144, 141},
           {39, 173, 129},
           {92, 200, 99},
           {170, 220, 50},
           {253, 231, 37}}};
}

ColourRamp PaleRamp() { return {{{255, 255, 255}, {214, 222, 236}, {150, 168, 200}}}; }

}  // namespace mrcov::plot
