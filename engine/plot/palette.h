#pragma once
// Colours: the report's robot colours, a colour-blind-safe palette for series, and the
// sequential ramps of heat maps.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrcov::plot {

// The report's Table 4.2, robots 1..5: cyan, red, green, yellow, magenta (MATLAB's c r g y m).
inline constexpr std::array<const char*, 5> kRobotColours = {"#00ffff", "#ff0000", "#00ff00",
                                                             "#ffff00", "#ff00ff"};

// Okabe and Ito's colour-blind-safe palette (orange, sky blue, bluish green, yellow, blue,
// vermillion, reddish purple, black), for sweep series.
inline constexpr std::array<const char*, 8> kOkabeIto = {
    "#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00", "#cc79a7", "#000000"};

// Robot `index` (0-based) cycles through kRobotColours.
std::string RobotColour(size_t index);
// Series `index` (0-based) cycles through kOkabeIto, skipping its yellow, which is unreadable
// as a line on white.
std::string SeriesColour(size_t index);

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

std::string HexColour(Rgb colour);  // "#rrggbb"

// A piecewise-linear colour ramp through evenly spaced stops.
struct ColourRamp {
  std::vector<Rgb> stops;
  // The colour at t in [0, 1] (clamped).
  Rgb At(double t) const;
};

// Perceptually uniform, colour-blind-safe (viridis, sampled at 9 stops): the density figure.
ColourRamp ViridisRamp();
// White to a light blue-grey: a background density that robot colours stay readable on.
ColourRamp PaleRamp();

}  // namespace mrcov::plot
