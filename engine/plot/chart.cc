#include "engine/plot/chart.h"

#include <algorithm>
#include <cmath>

namespace mrcov::plot {
namespace {

constexpr const char* kAxisColour = "#333333";
constexpr const char* kGridColour = "#e3e3e3";

std::vector<double> TicksOf(const AxisDef& axis, const LinearScale& scale) {
  if (!axis.ticks.empty()) return axis.ticks;
  const Interval domain{std::min(scale.domain.min, scale.domain.max),
                        std::max(scale.domain.min, scale.domain.max)};
  return NiceTicks(domain, axis.tick_count);
}

int DecimalsOf(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 2;
  double step = std::abs(ticks[1] - ticks[0]);
  for (size_t t = 2; t < ticks.size(); ++t)
    step = std::min(step, std::abs(ticks[t] - ticks[t - 1]));
  return DecimalsForStep(NiceStep(step, 1));
}

Element Line(double x1, double y1, double x2, double y2, const std::string& colour, double width) {
  Element line("line");
  line.Attr("x1", x1).Attr("y1", y1).Attr("x2", x2).Attr("y2", y2);
  line.Attr("stroke", colour).Attr("stroke-width", width);
  return line;
}

}  // namespace

Frame MakeFrame(const Box& area, Interval x_domain, Interval y_domain) {
  Frame frame;
  frame.area = area;
  frame.x = {x_domain, {area.left, area.right()}};
  frame.y = {y_domain, {area.bottom(), area.top}};
  return frame;
}

Frame MakeEqualAspectFrame(const Box& area, Interval x_domain, Interval y_domain) {
  const double wx = std::max(x_domain.max - x_domain.min, 1e-12);
  const double wy = std::max(y_domain.max - y_domain.min, 1e-12);
  const double scale = std::min(area.width / wx, area.height / wy);
  const Box fitted{area.left + 0.5 * (area.width - scale * wx),
                   area.top + 0.5 * (area.height - scale * wy), scale * wx, scale * wy};
  return MakeFrame(fitted, x_domain, y_domain);
}

Element Axes(const Frame& frame, const AxisDef& x, const AxisDef& y) {
  const Box& a = frame.area;
  Element axes("g");
  axes.Attr("class", "axes").Attr("font-size", 11.0).Attr("fill", kAxisColour);
  const std::vector<double> x_ticks = TicksOf(x, frame.x);
  const std::vector<double> y_ticks = TicksOf(y, frame.y);
  const int x_decimals = DecimalsOf(x_ticks);
  const int y_decimals = DecimalsOf(y_ticks);

  Element grid("g");
  grid.Attr("class", "grid");
  if (x.grid) {
    for (const double t : x_ticks)
      grid.Add(Line(frame.X(t), a.top, frame.X(t), a.bottom(), kGridColour, 1));
  }
  if (y.grid) {
    for (const double t : y_ticks)
      grid.Add(Line(a.left, frame.Y(t), a.right(), frame.Y(t), kGridColour, 1));
  }
  if (!grid.children().empty()) axes.Add(std::move(grid));

  Element x_axis("g");
  x_axis.Attr("class", "x-axis");
  x_axis.Add(Line(a.left, a.bottom(), a.right(), a.bottom(), kAxisColour, 1));
  for (const double t : x_ticks) {
    const double px = frame.X(t);
    x_axis.Add(Line(px, a.bottom(), px, a.bottom() + 5, kAxisColour, 1));
    x_axis.Add(Label(FormatNumber(t, x_decimals), px, a.bottom() + 18, "middle", 11)
                   .Attr("class", "tick-label"));
  }
  x_axis.Add(Label(x.label, a.left + 0.5 * a.width, a.bottom() + 36, "middle", 12.5)
                 .Attr("class", "axis-label"));
  axes.Add(std::move(x_axis));

  Element y_axis("g");
  y_axis.Attr("class", "y-axis");
  y_axis.Add(Line(a.left, a.top, a.left, a.bottom(), kAxisColour, 1));
  size_t widest = 0;
  for (const double t : y_ticks) {
    const double py = frame.Y(t);
    const std::string text = FormatNumber(t, y_decimals);
    widest = std::max(widest, text.size());
    y_axis.Add(Line(a.left - 5, py, a.left, py, kAxisColour, 1));
    y_axis.Add(Label(text, a.left - 8, py + 4, "end", 11).Attr("class", "tick-label"));
  }
  const double label_x = a.left - 16 - 6.5 * static_cast<double>(widest);
  const double label_y = a.top + 0.5 * a.height;
  y_axis.Add(Label(y.label, label_x, label_y, "middle", 12.5)
                 .Attr("class", "axis-label")
                 .Attr("transform",
                       "rotate(-90 " + FormatNumber(label_x) + " " + FormatNumber(label_y) + ")"));
  axes.Add(std::move(y_axis));
  return axes;
}

Element Label(const std::string& text, double px, double py, const std::string& anchor,
              double size) {
  Element label("text");
  label.Attr("x", px).Attr("y", py);
  if (anchor != "start") label.Attr("text-anchor", anchor);
  if (size != 12.0) label.Attr("font-size", size);
  label.Text(text);
  return label;
}

Element Title(const std::string& text, double x, double y, const std::string& subtitle) {
  Element group("g");
  group.Attr("class", "titles");
  group.Add(Label(text, x, y, "middle", 15)
                .Attr("class", "title")
                .Attr("font-weight", "bold")
                .Attr("fill", "#111111"));
  if (!subtitle.empty()) {
    group.Add(Label(subtitle, x, y + 17, "middle", 11.5)
                  .Attr("class", "subtitle")
                  .Attr("fill", "#555555"));
  }
  return group;
}

Element Marker(Symbol symbol, double px, double py, double size, const std::string& colour) {
  const double h = 0.5 * size;
  switch (symbol) {
    case Symbol::kLine:
    case Symbol::kDashedLine: {
      Element line = Line(px - h, py, px + h, py, colour, 2.5);
      if (symbol == Symbol::kDashedLine) line.Attr("stroke-dasharray", "5 3");
      return line;
    }
    case Symbol::kDisc:
      return Element("circle").Attr("cx", px).Attr("cy", py).Attr("r", h).Attr("fill", colour);
    case Symbol::kRing:
      return Element("circle")
          .Attr("cx", px)
          .Attr("cy", py)
          .Attr("r", h)
          .Attr("fill", "none")
          .Attr("stroke", colour)
          .Attr("stroke-width", 1.5);
    case Symbol::kCross: {
      PathData d;
      d.MoveTo(px - h, py - h).LineTo(px + h, py + h).MoveTo(px - h, py + h).LineTo(px + h, py - h);
      return Element("path")
          .Attr("d", d.str())
          .Attr("stroke", colour)
          .Attr("stroke-width", 2)
          .Attr("fill", "none");
    }
    case Symbol::kSquare:
      return Element("rect")
          .Attr("x", px - h)
          .Attr("y", py - h)
          .Attr("width", size)
          .Attr("height", size)
          .Attr("fill", "#ffffff")
          .Attr("stroke", colour)
          .Attr("stroke-width", 1.5);
    case Symbol::kDiamond: {
      PathData d;
      d.MoveTo(px, py - h).LineTo(px + h, py).LineTo(px, py + h).LineTo(px - h, py).Close();
      return Element("path")
          .Attr("d", d.str())
          .Attr("fill", colour)
          .Attr("stroke", "#000000")
          .Attr("stroke-width", 0.8);
    }
    case Symbol::kSwatch:
      return Element("rect")
          .Attr("x", px - h)
          .Attr("y", py - 0.6 * h)
          .Attr("width", size)
          .Attr("height", 1.2 * h)
          .Attr("fill", colour)
          .Attr("stroke", "#777777")
          .Attr("stroke-width", 0.5);
  }
  return Element("g");
}

Element Legend(const std::vector<LegendEntry>& entries, double left, double top) {
  Element legend("g");
  legend.Attr("class", "legend");
  double y = top;
  for (const LegendEntry& entry : entries) {
    Element item("g");
    item.Attr("class", "legend-entry");
    item.Add(
        Marker(entry.symbol, left + 10, y,
               entry.symbol == Symbol::kLine || entry.symbol == Symbol::kDashedLine ? 20.0 : 10.0,
               entry.colour));
    item.Add(Label(entry.label, left + 26, y + 4, "start", 11.5));
    legend.Add(std::move(item));
    y += 18;
  }
  return legend;
}

std::vector<size_t> Simplify(const std::vector<double>& x, const std::vector<double>& y,
                             double tolerance) {
  const size_t n = std::min(x.size(), y.size());
  if (n <= 2) {
    std::vector<size_t> all(n);
    for (size_t p = 0; p < n; ++p) all[p] = p;
    return all;
  }
  // Ramer-Douglas-Peucker with an explicit stack: keep the farthest point of a span from its
  // chord while it is farther than the tolerance.
  std::vector<bool> keep(n, false);
  keep[0] = keep[n - 1] = true;
  std::vector<std::pair<size_t, size_t>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    if (b <= a + 1) continue;
    const double cx = x[b] - x[a];
    const double cy = y[b] - y[a];
    const double length = std::hypot(cx, cy);
    double farthest = -1.0;
    size_t index = a;
    for (size_t p = a + 1; p < b; ++p) {
      const double d = length > 0.0 ? std::abs(cx * (y[p] - y[a]) - cy * (x[p] - x[a])) / length
                                    : std::hypot(x[p] - x[a], y[p] - y[a]);
      if (d > farthest) {
        farthest = d;
        index = p;
      }
    }
    if (farthest > tolerance) {
      keep[index] = true;
      spans.push_back({a, index});
      spans.push_back({index, b});
    }
  }
  std::vector<size_t> kept;
  for (size_t p = 0; p < n; ++p) {
    if (keep[p]) kept.push_back(p);
  }
  return kept;
}

Element Polyline(const Frame& frame, const std::vector<double>& x, const std::vector<double>& y,
                 const Stroke& stroke, double tolerance) {
  std::vector<double> px;
  std::vector<double> py;
  const size_t n = std::min(x.size(), y.size());
  for (size_t p = 0; p < n; ++p) {
    if (!std::isfinite(x[p]) || !std::isfinite(y[p])) continue;
    px.push_back(frame.X(x[p]));
    py.push_back(frame.Y(y[p]));
  }
  std::vector<double> sx;
  std::vector<double> sy;
  for (const size_t p : Simplify(px, py, tolerance)) {
    sx.push_back(px[p]);
    sy.push_back(py[p]);
  }
  Element line("polyline");
  line.Attr("points", PointList(sx, sy)).Attr("fill", "none").Attr("stroke", stroke.colour);
  line.Attr("stroke-width", stroke.width).Attr("stroke-linejoin", "round");
  if (!stroke.dash.empty()) line.Attr("stroke-dasharray", stroke.dash);
  if (stroke.opacity != 1.0) line.Attr("stroke-opacity", stroke.opacity);
  return line;
}

Element DataCircle(const Frame& frame, double cx, double cy, double radius) {
  return Element("circle")
      .Attr("cx", frame.X(cx))
      .Attr("cy", frame.Y(cy))
      .Attr("r", std::abs(radius * frame.x.Slope()));
}

Element DataPolygon(const Frame& frame, const Polygon& polygon) {
  std::vector<double> px(polygon.x.size());
  std::vector<double> py(polygon.y.size());
  for (size_t v = 0; v < px.size(); ++v) {
    px[v] = frame.X(polygon.x[v]);
    py[v] = frame.Y(polygon.y[v]);
  }
  return Element("polygon").Attr("points", PointList(px, py));
}

Element ErrorBar(const Frame& frame, double x, double low, double high, double cap,
                 const std::string& colour) {
  const double px = frame.X(x);
  const double top = frame.Y(high);
  const double bottom = frame.Y(low);
  PathData d;
  d.MoveTo(px, bottom).LineTo(px, top);
  d.MoveTo(px - 0.5 * cap, top).Horizontal(cap);
  d.MoveTo(px - 0.5 * cap, bottom).Horizontal(cap);
  return Element("path")
      .Attr("class", "error-bar")
      .Attr("d", d.str())
      .Attr("stroke", colour)
      .Attr("stroke-width", 1.2)
      .Attr("fill", "none");
}

Element HeatMap(const Frame& frame, const Grid& grid, const ColourRamp& ramp, Interval range,
                int levels) {
  levels = std::max(1, levels);
  const double width = range.max - range.min;
  const auto band_of = [&](double v) {
    if (!(width > 0.0)) return 0;
    const int band = static_cast<int>(std::floor((v - range.min) / width * levels));
    return std::clamp(band, 0, levels - 1);
  };
  std::vector<PathData> bands(static_cast<size_t>(levels));
  // Pixel edges of the cells, so that neighbouring runs share their edges exactly.
  std::vector<double> edge_x(static_cast<size_t>(grid.nx) + 1);
  std::vector<double> edge_y(static_cast<size_t>(grid.ny) + 1);
  for (int i = 0; i <= grid.nx; ++i)
    edge_x[static_cast<size_t>(i)] = frame.X(grid.x0 + i * grid.dx);
  for (int j = 0; j <= grid.ny; ++j)
    edge_y[static_cast<size_t>(j)] = frame.Y(grid.y0 + j * grid.dy);
  for (int j = 0; j < grid.ny; ++j) {
    int i = 0;
    while (i < grid.nx) {
      const double v = grid.At(i, j);
      if (std::isnan(v)) {
        ++i;
        continue;
      }
      const int band = band_of(v);
      int end = i + 1;
      while (end < grid.nx && !std::isnan(grid.At(end, j)) && band_of(grid.At(end, j)) == band) {
        ++end;
      }
      const double x0 = edge_x[static_cast<size_t>(i)];
      const double x1 = edge_x[static_cast<size_t>(end)];
      const double y_low = edge_y[static_cast<size_t>(j)];
      const double y_high = edge_y[static_cast<size_t>(j) + 1];
      bands[static_cast<size_t>(band)]
          .MoveTo(x0, std::min(y_low, y_high))
          .Horizontal(x1 - x0)
          .Vertical(std::abs(y_high - y_low))
          .Horizontal(x0 - x1)
          .Close();
      i = end;
    }
  }
  Element heat("g");
  heat.Attr("class", "heat-map").Attr("shape-rendering", "crispEdges");
  for (int band = 0; band < levels; ++band) {
    if (bands[static_cast<size_t>(band)].empty()) continue;
    heat.Add(Element("path")
                 .Attr("d", bands[static_cast<size_t>(band)].str())
                 .Attr("fill", HexColour(ramp.At((band + 0.5) / levels))));
  }
  return heat;
}

Element ColourBar(const Box& box, const ColourRamp& ramp, Interval range, int levels,
                  const std::string& label) {
  levels = std::max(1, levels);
  Element bar("g");
  bar.Attr("class", "colour-bar");
  const double step = box.height / levels;
  Element swatches("g");
  swatches.Attr("shape-rendering", "crispEdges");
  for (int band = 0; band < levels; ++band) {
    swatches.Add(Element("rect")
                     .Attr("x", box.left)
                     .Attr("y", box.bottom() - (band + 1) * step)
                     .Attr("width", box.width)
                     .Attr("height", step)
                     .Attr("fill", HexColour(ramp.At((band + 0.5) / levels))));
  }
  bar.Add(std::move(swatches));
  bar.Add(Element("rect")
              .Attr("x", box.left)
              .Attr("y", box.top)
              .Attr("width", box.width)
              .Attr("height", box.height)
              .Attr("fill", "none")
              .Attr("stroke", kAxisColour)
              .Attr("stroke-width", 0.8));
  const LinearScale scale{range, {box.bottom(), box.top}};
  const std::vector<double> ticks = NiceTicks(range, 5);
  const int decimals = DecimalsOf(ticks);
  for (const double t : ticks) {
    const double py = scale(t);
    bar.Add(Line(box.right(), py, box.right() + 4, py, kAxisColour, 1));
    bar.Add(Label(FormatNumber(t, decimals), box.right() + 7, py + 4, "start", 10.5)
                .Attr("class", "tick-label"));
  }
  const double lx = box.right() + 52;
  const double ly = box.top + 0.5 * box.height;
  bar.Add(Label(label, lx, ly, "middle", 12)
              .Attr("class", "axis-label")
              .Attr("transform", "rotate(-90 " + FormatNumber(lx) + " " + FormatNumber(ly) + ")"));
  return bar;
}

}  // namespace mrcov::plot
