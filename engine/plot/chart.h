#pragma once
// Chart pieces built on the SVG layer: a frame (a plot area and its two scales), axes with
// ticks and labels, titles, legends, and marks in data coordinates (polylines, circles,
// polygons, markers, error bars, heat maps). Every mark carries a class so that tests and
// stylesheets can find it.

#include <string>
#include <vector>

#include "engine/plot/geometry.h"
#include "engine/plot/palette.h"
#include "engine/plot/scale.h"
#include "engine/plot/svg.h"

namespace mrcov::plot {

// A rectangle in pixels, top-left origin.
struct Box {
  double left = 0.0;
  double top = 0.0;
  double width = 0.0;
  double height = 0.0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// A plot area and the scales from data to its pixels (y grows upwards in data).
struct Frame {
  Box area;
  LinearScale x;
  LinearScale y;
  double X(double value) const { return x(value); }
  double Y(double value) const { return y(value); }
};

Frame MakeFrame(const Box& area, Interval x_domain, Interval y_domain);

// A frame with equal pixels per unit on both axes, the data centred in `area`: for maps.
Frame MakeEqualAspectFrame(const Box& area, Interval x_domain, Interval y_domain);

struct AxisDef {
  std::string label;          // with its unit, e.g. "time (time units)"
  std::vector<double> ticks;  // data values; empty: NiceTicks of the domain
  int tick_count = 6;         // target number of intervals when ticks is empty
  bool grid = true;           // light grid lines across the plot area at each tick
};

// Both axes along the frame's bottom and left edges: lines, ticks, tick labels
// (class "tick-label"), axis labels (class "axis-label") and optional grid lines.
Element Axes(const Frame& frame, const AxisDef& x, const AxisDef& y);

// A title (class "title") centred at (x, y); a second, smaller line (class "subtitle")
// below it when `subtitle` is not empty.
Element Title(const std::string& text, double x, double y, const std::string& subtitle = "");

enum class Symbol { kLine, kDashedLine, kDisc, kRing, kCross, kSquare, kDiamond, kSwatch };

struct LegendEntry {
  std::string label;
  std::string colour = "#000000";
  Symbol symbol = Symbol::kLine;
};

// A column of entries (class "legend-entry") from (left, top), 18 pixels apart.
Element Legend(const std::vector<LegendEntry>& entries, double left, double top);

struct Stroke {
  std::string colour = "#000000";
  double width = 1.5;
  std::string dash;      // stroke-dasharray, empty for solid
  double opacity = 1.0;  // stroke-opacity
};

// The indices of the points a polyline keeps (Ramer-Douglas-Peucker): no dropped point is
// farther than `tolerance` from the simplified line; the first and last points stay.
std::vector<size_t> Simplify(const std::vector<double>& x, const std::vector<double>& y,
                             double tolerance);

// The points in data coordinates as one <polyline>, non-finite points skipped, simplified to
// within `tolerance` pixels.
Element Polyline(const Frame& frame, const std::vector<double>& x, const std::vector<double>& y,
                 const Stroke& stroke, double tolerance = 0.15);

// A circle of data radius `radius` at a data point (the frame should have equal aspect).
Element DataCircle(const Frame& frame, double cx, double cy, double radius);

// A closed polygon in data coordinates.
Element DataPolygon(const Frame& frame, const Polygon& polygon);

// A marker of `size` pixels at a pixel position, drawn in `colour`.
Element Marker(Symbol symbol, double px, double py, double size, const std::string& colour);

// A vertical error bar at data x from data y `low` to `high`, with caps `cap` pixels wide
// (class "error-bar").
Element ErrorBar(const Frame& frame, double x, double low, double high, double cap,
                 const std::string& colour);

// A heat map of the grid (class "heat-map"): values in `range` quantised to `levels` bands,
// each band one <path> of axis-aligned cell runs coloured by the ramp at the band's middle.
// NaN cells are left out.
Element HeatMap(const Frame& frame, const Grid& grid, const ColourRamp& ramp, Interval range,
                int levels);

// A vertical colour bar for a HeatMap of the same ramp, range and levels, with ticks and a
// label (class "colour-bar").
Element ColourBar(const Box& box, const ColourRamp& ramp, Interval range, int levels,
                  const std::string& label);

// Text at a pixel position; `anchor` is "start", "middle" or "end".
Element Label(const std::string& text, double px, double py, const std::string& anchor = "start",
              double size = 12.0);

}  // namespace mrcov::plot
