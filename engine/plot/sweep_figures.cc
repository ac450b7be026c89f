#include "engine/plot/sweep_figures.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>

#include "engine/collision_rows.h"
#include "engine/plot/chart.h"
#include "engine/plot/palette.h"
#include "engine/plot/scale.h"
#include "engine/plot/svg.h"

namespace mrcov::plot {
namespace {

constexpr const char* kAxisColour = "#333333";
constexpr const char* kGridColour = "#e3e3e3";
constexpr Symbol kAlgorithmSymbols[] = {Symbol::kDisc, Symbol::kSquare, Symbol::kDiamond,
                                        Symbol::kRing};

Element Line(double x1, double y1, double x2, double y2, const std::string& colour, double width) {
  return Element("line")
      .Attr("x1", x1)
      .Attr("y1", y1)
      .Attr("x2", x2)
      .Attr("y2", y2)
      .Attr("stroke", colour)
      .Attr("stroke-width", width);
}

// A tick on the x axis: a data position and its label (one or two lines).
struct XTick {
  double at = 0.0;
  std::string label;
  std::string second_line;
};

// Axes with the x ticks given (labels as given, so categories read as their values) and nice
// y ticks over the frame's domain, with grid lines across the plot area.
Element SweepAxes(const Frame& frame, const std::vector<XTick>& x_ticks, const std::string& x_label,
                  const std::string& y_label) {
  const Box& a = frame.area;
  Element axes("g");
  axes.Attr("class", "axes").Attr("font-size", 11.0).Attr("fill", kAxisColour);
  const std::vector<double> y_ticks = NiceTicks(frame.y.domain, 5);
  const int y_decimals =
      y_ticks.size() < 2 ? 2 : DecimalsForStep(NiceStep(y_ticks[1] - y_ticks[0], 1));
  Element grid("g");
  grid.Attr("class", "grid");
  for (const double t : y_ticks) {
    grid.Add(Line(a.left, frame.Y(t), a.right(), frame.Y(t), kGridColour, 1));
  }
  axes.Add(std::move(grid));
  Element x_axis("g");
  x_axis.Attr("class", "x-axis");
  x_axis.Add(Line(a.left, a.bottom(), a.right(), a.bottom(), kAxisColour, 1));
  for (const XTick& t : x_ticks) {
    const double px = frame.X(t.at);
    x_axis.Add(Line(px, a.bottom(), px, a.bottom() + 5, kAxisColour, 1));
    x_axis.Add(Label(t.label, px, a.bottom() + 18, "middle", 11).Attr("class", "tick-label"));
    if (!t.second_line.empty()) {
      x_axis.Add(
          Label(t.second_line, px, a.bottom() + 31, "middle", 11).Attr("class", "tick-label"));
    }
  }
  x_axis.Add(Label(x_label, a.left + 0.5 * a.width, a.bottom() + 50, "middle", 12.5)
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
  y_axis.Add(Label(y_label, label_x, label_y, "middle", 12.5)
                 .Attr("class", "axis-label")
                 .Attr("transform",
                       "rotate(-90 " + FormatNumber(label_x) + " " + FormatNumber(label_y) + ")"));
  axes.Add(std::move(y_axis));
  return axes;
}

// The last component of a path: "obstacles[0].aggressiveness" -> "aggressiveness".
std::string ShortName(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// `text` as a number when all of it is one finite number.
bool ParseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

// The y domain of values in [low, high], zero included, widened to nice steps.
Interval ValueDomain(double low, double high) {
  low = std::min(low, 0.0);
  high = std::max(high, 0.0);
  if (!(high > low)) high = low + 1.0;
  return NiceInterval({low, high}, 5);
}

struct Estimate {
  bool valid = false;
  double mean = 0.0, low = 0.0, high = 0.0;
};

Estimate EstimateOf(const SweepCell& cell, const SweepMetric& metric) {
  const CellMetric* m = cell.Find(metric.metric);
  Estimate e;
  if (!m || m->n == 0) return e;
  const double mean = metric.fraction ? m->any_fraction : m->mean;
  if (!std::isfinite(mean)) return e;
  const double low = metric.fraction ? m->any_low : m->ci_low;
  const double high = metric.fraction ? m->any_high : m->ci_high;
  // A single run has no interval: the bar shrinks to the mean.
  e.valid = true;
  e.mean = mean;
  e.low = std::isfinite(low) ? low : mean;
  // Counts, lengths, errors and iterations are never negative: neither is their interval.
  if (metric.metric != "min_separation") e.low = std::max(0.0, e.low);
  e.high = std::isfinite(high) ? high : mean;
  return e;
}

std::string Subtitle(const SweepData& data) {
  return data.study + ": " + std::to_string(data.seed_count) +
         " seeds per point; means with 95% confidence intervals";
}

}  // namespace

const CellMetric* SweepCell::Find(const std::string& name, int robot) const {
  for (const CellMetric& m : metrics) {
    if (m.name == name && m.robot == robot) return &m;
  }
  return nullptr;
}

const std::vector<SweepMetric>& KeyMetrics() {
  static const std::vector<SweepMetric> metrics = {
      {"total_collisions", "total_collisions", false,
       "total collisions (robot-iterations in contact)", "Collisions (all robots)"},
      {"any_collision", "total_collisions", true, "runs with any collision (fraction)",
       "Runs with at least one collision"},
      {"min_separation", "min_separation", false, "min separation to an obstacle (length units)",
       "Closest approach to an obstacle (surface gap)"},
      {"path_length", "path_length", false, "path length, all robots (length units)",
       "Path length (whole run)"},
      {"final_position_error", "final_position_error", false, "final position error (length units)",
       "Final position error"},
      {"completion_iteration", "completion_iteration", false, "completion iteration (iterations)",
       "Iteration coverage completed (complete runs)"},
  };
  return metrics;
}

std::string MetricAgainstAxisSvg(const SweepData& data, const SweepMetric& metric, int axis) {
  const size_t n_points = data.n_points();
  const size_t n_algorithms = data.algorithms.size();
  // Positions of the points along x: numbers to scale, or category indices.
  std::vector<double> x(n_points, 0.0);
  std::vector<XTick> ticks;
  bool numeric = axis >= 0;
  if (axis >= 0) {
    for (size_t p = 0; p < n_points && numeric; ++p)
      numeric = ParseNumber(data.axis_values[p][axis], x[p]);
  }
  if (numeric) {
    std::map<double, std::string> seen;
    for (size_t p = 0; p < n_points; ++p) seen.emplace(x[p], data.axis_values[p][axis]);
    for (const auto& [at, label] : seen) ticks.push_back({at, label, ""});
  } else {
    std::vector<std::string> categories;
    for (size_t p = 0; p < n_points; ++p) {
      const std::string value = axis >= 0 ? data.axis_values[p][axis] : data.point_labels[p];
      auto it = std::find(categories.begin(), categories.end(), value);
      if (it == categories.end()) {
        categories.push_back(value);
        it = categories.end() - 1;
      }
      x[p] = static_cast<double>(it - categories.begin());
    }
    for (size_t c = 0; c < categories.size(); ++c) {
      ticks.push_back({static_cast<double>(c), categories[c], ""});
    }
  }
  // Points that differ on the other axes belong to different series.
  std::vector<std::string> groups;
  std::vector<size_t> group_of(n_points, 0);
  for (size_t p = 0; p < n_points; ++p) {
    std::string key;
    for (size_t b = 0; b < data.axes.size(); ++b) {
      if (static_cast<int>(b) == axis) continue;
      key += (key.empty() ? "" : " ") + ShortName(data.axes[b]) + "=" + data.axis_values[p][b];
    }
    auto it = std::find(groups.begin(), groups.end(), key);
    if (it == groups.end()) {
      groups.push_back(key);
      it = groups.end() - 1;
    }
    group_of[p] = static_cast<size_t>(it - groups.begin());
  }

  double x_min = ticks.front().at, x_max = ticks.back().at;
  double y_min = 0.0, y_max = metric.fraction ? 1.0 : 0.0;
  for (const SweepCell& cell : data.cells) {
    const Estimate e = EstimateOf(cell, metric);
    if (!e.valid) continue;
    y_min = std::min(y_min, e.low);
    y_max = std::max(y_max, e.high);
  }
  const double pad = numeric ? std::max(0.06 * (x_max - x_min), x_max > x_min ? 0.0 : 1.0) : 0.5;
  const double width = 760.0, height = 440.0;
  const Box area{90.0, 64.0, 470.0, 300.0};
  const Frame frame = MakeFrame(area, {x_min - pad, x_max + pad},
                                metric.fraction ? Interval{0.0, 1.0} : ValueDomain(y_min, y_max));

  Element svg = SvgRoot(width, height);
  svg.Attr("class", "sweep-figure metric-vs-axis");
  svg.Add(Title(metric.title, 0.5 * width, 24, Subtitle(data)));
  const std::string x_label = axis >= 0 ? data.axes[axis] : "grid point";
  svg.Add(SweepAxes(frame, ticks, x_label, metric.label));

  std::vector<LegendEntry> legend;
  Element marks("g");
  marks.Attr("class", "series-marks");
  // Algorithms side by side at each x, a few pixels apart, so their bars do not overlap.
  const double dodge = 10.0 / std::abs(frame.x.Slope());
  size_t series = 0;
  for (size_t g = 0; g < groups.size(); ++g) {
    for (size_t a = 0; a < n_algorithms; ++a, ++series) {
      const std::string colour = SeriesColour(series);
      const Symbol symbol = kAlgorithmSymbols[a % std::size(kAlgorithmSymbols)];
      const double offset = (static_cast<double>(a) - 0.5 * (n_algorithms - 1.0)) * dodge;
      std::vector<std::pair<double, Estimate>> along;
      for (size_t p = 0; p < n_points; ++p) {
        if (group_of[p] != g) continue;
        const Estimate e = EstimateOf(data.Cell(p, a), metric);
        if (e.valid) along.emplace_back(x[p] + offset, e);
      }
      std::stable_sort(along.begin(), along.end(),
                       [](const auto& l, const auto& r) { return l.first < r.first; });
      Element s("g");
      s.Attr("class", "series").Attr("data-algorithm", data.algorithms[a]);
      std::vector<double> xs, ys;
      for (const auto& [at, e] : along) {
        xs.push_back(at);
        ys.push_back(e.mean);
      }
      Stroke stroke;
      stroke.colour = colour;
      if (xs.size() > 1) s.Add(Polyline(frame, xs, ys, stroke, 0.0));
      for (const auto& [at, e] : along) {
        s.Add(ErrorBar(frame, at, e.low, e.high, 8.0, colour));
        s.Add(Marker(symbol, frame.X(at), frame.Y(e.mean), 8.0, colour).Attr("class", "marker"));
      }
      marks.Add(std::move(s));
      legend.push_back(
          {data.algorithms[a] + (groups[g].empty() ? "" : ", " + groups[g]), colour, symbol});
    }
  }
  svg.Add(std::move(marks));
  svg.Add(Legend(legend, area.right() + 20, area.top + 8));
  return svg.ToString();
}

std::string CollisionHistogramsSvg(const SweepData& data) {
  const size_t n_points = data.n_points();
  const size_t n_algorithms = data.algorithms.size();
  int max_value = 0;
  for (const SweepCell& cell : data.cells) {
    if (!cell.collision_histogram.empty())
      max_value = std::max(max_value, cell.collision_histogram.back().first);
  }
  // Bins of one value each, or of a nice integer width when there are many values.
  int bin = 1;
  if (max_value + 1 > 30) bin = static_cast<int>(std::ceil(NiceStep(max_value + 1.0, 25)));
  const int n_bins = max_value / bin + 1;

  const double panel_width = 380.0, panel_height = 230.0;
  const double width = 20.0 + panel_width * static_cast<double>(n_algorithms);
  const double height = 70.0 + panel_height * static_cast<double>(n_points);
  Element svg = SvgRoot(width, height);
  svg.Attr("class", "sweep-figure histograms");
  svg.Add(Title("Distribution of total collisions per run", 0.5 * width, 24,
                data.study + ": fraction of the " + std::to_string(data.seed_count) +
                    " runs of each point and algorithm"));
  ElementWriter out(std::move(svg));  // panel by panel
  for (size_t p = 0; p < n_points; ++p) {
    for (size_t a = 0; a < n_algorithms; ++a) {
      const SweepCell& cell = data.Cell(p, a);
      std::vector<double> fraction(n_bins, 0.0);
      const double runs = std::max<double>(1.0, static_cast<double>(cell.runs));
      for (const auto& [value, count] : cell.collision_histogram) {
        fraction[std::clamp(value / bin, 0, n_bins - 1)] += static_cast<double>(count) / runs;
      }
      const double fmax = *std::max_element(fraction.begin(), fraction.end());
      const Box area{20.0 + panel_width * static_cast<double>(a) + 64.0,
                     70.0 + panel_height * static_cast<double>(p) + 28.0, panel_width - 90.0,
                     panel_height - 96.0};
      const Frame frame = MakeFrame(area, {-0.5 * bin, (n_bins - 0.5) * bin},
                                    NiceInterval({0.0, std::max(fmax, 0.1)}, 4));
      Element panel("g");
      panel.Attr("class", "histogram")
          .Attr("data-point", std::to_string(p))
          .Attr("data-algorithm", data.algorithms[a]);
      panel.Add(Label(data.point_labels[p] + ", " + data.algorithms[a],
                      area.left + 0.5 * area.width, area.top - 10, "middle", 12.5)
                    .Attr("class", "panel-title"));
      std::vector<XTick> ticks;
      const int tick_every =
          std::max(1, static_cast<int>(std::ceil(NiceStep(n_bins * bin, 6) / bin)));
      for (int b = 0; b < n_bins; b += tick_every) {
        ticks.push_back({static_cast<double>(b * bin), std::to_string(b * bin), ""});
      }
      panel.Add(SweepAxes(frame, ticks,
                          bin == 1 ? "total collisions (robot-iterations)"
                                   : "total collisions (bins of " + std::to_string(bin) + ")",
                          "fraction of runs"));
      const std::string colour = SeriesColour(a);
      const double bar_width = std::max(1.0, frame.x.Slope() * bin * 0.85);
      for (int b = 0; b < n_bins; ++b) {
        if (fraction[b] <= 0.0) continue;
        const double cx = frame.X(static_cast<double>(b * bin));
        const double top = frame.Y(fraction[b]);
        panel.Add(Element("rect")
                      .Attr("class", "histogram-bar")
                      .Attr("x", cx - 0.5 * bar_width)
                      .Attr("y", top)
                      .Attr("width", bar_width)
                      .Attr("height", frame.Y(0.0) - top)
                      .Attr("fill", colour));
      }
      out.Add(panel);
    }
  }
  return out.Finish();
}

std::string CollisionsPerRobotSvg(const SweepData& data) {
  int n_robots = 0;
  for (const SweepCell& cell : data.cells) n_robots = std::max(n_robots, cell.n_robots);
  const bool per_robot = data.robot_metrics == engine::RobotMetrics::kPerRobot;
  const std::vector<engine::CollisionRow> rows =
      engine::CollisionRows(n_robots, data.robot_metrics);
  const auto n_bars = static_cast<int>(rows.size());
  const size_t n_columns = data.cells.size();
  const double bar = 14.0;
  // Wide enough for the bars and for the column's label (about 6.6 pixels a character).
  size_t longest = 0;
  for (const std::string& label : data.point_labels) longest = std::max(longest, label.size());
  for (const std::string& label : data.algorithms) longest = std::max(longest, label.size());
  const double group =
      std::max(bar * std::max(1, n_bars) + 28.0, 6.6 * static_cast<double>(longest) + 16.0);
  const Box area{90.0, 64.0, std::max(360.0, group * static_cast<double>(n_columns)), 300.0};
  const double width = area.right() + (per_robot ? 130.0 : 200.0);
  const double height = 440.0;
  // A cell's bars: its robots', or every statistic's.
  auto bars_of = [&](const SweepCell& cell) { return per_robot ? cell.n_robots : n_bars; };
  double y_max = 0.0;
  for (const SweepCell& cell : data.cells) {
    for (int i = 0; i < bars_of(cell); ++i) {
      const CellMetric* m = cell.Find(rows[i].metric, rows[i].robot);
      if (!m || m->n == 0) continue;
      y_max = std::max(y_max, std::isfinite(m->ci_high) ? m->ci_high : m->mean);
    }
  }
  const double column_width = area.width / static_cast<double>(std::max<size_t>(1, n_columns));
  const Frame frame = MakeFrame(area, {0.0, area.width}, ValueDomain(0.0, y_max));
  Element svg = SvgRoot(width, height);
  svg.Attr("class", "sweep-figure per-robot");
  svg.Add(Title(per_robot ? "Collisions per robot" : "Collisions over the robots of a run",
                0.5 * width, 24, Subtitle(data)));
  std::vector<XTick> ticks;
  for (size_t c = 0; c < n_columns; ++c) {
    const SweepCell& cell = data.cells[c];
    ticks.push_back(
        {(c + 0.5) * column_width,
         data.axes.empty() ? data.algorithms[cell.algorithm] : data.point_labels[cell.point],
         data.axes.empty() ? "" : data.algorithms[cell.algorithm]});
  }
  svg.Add(SweepAxes(frame, ticks, "grid point and algorithm",
                    "mean collisions (iterations in contact)"));
  ElementWriter out(std::move(svg));
  ElementWriter bars(Element("g").Attr("class", "bars"));  // bar by bar
  for (size_t c = 0; c < n_columns; ++c) {
    const SweepCell& cell = data.cells[c];
    const double left = (c + 0.5) * column_width - 0.5 * bar * bars_of(cell);
    for (int i = 0; i < bars_of(cell); ++i) {
      const CellMetric* m = cell.Find(rows[i].metric, rows[i].robot);
      if (!m || m->n == 0 || !std::isfinite(m->mean)) continue;
      const double x0 = left + bar * i;
      const double top = frame.Y(m->mean);
      Element g("g");
      g.Attr("class", "robot-bar");
      if (per_robot) {
        g.Attr("data-robot", std::to_string(i + 1));
      } else {
        g.Attr("data-metric", rows[i].metric);
      }
      g.Attr("data-point", std::to_string(cell.point))
          .Attr("data-algorithm", data.algorithms[cell.algorithm]);
      g.Add(Element("rect")
                .Attr("x", frame.X(x0) + 1.0)
                .Attr("y", top)
                .Attr("width", bar - 2.0)
                .Attr("height", frame.Y(0.0) - top)
                .Attr("fill", SeriesColour(static_cast<size_t>(i))));
      if (std::isfinite(m->ci_low) && std::isfinite(m->ci_high)) {
        g.Add(ErrorBar(frame, x0 + 0.5 * bar, std::max(0.0, m->ci_low), m->ci_high, 6.0,
                       kAxisColour));
      }
      bars.Add(g);
    }
  }
  out.AddWritten(bars.Finish());
  std::vector<LegendEntry> legend;
  for (int i = 0; i < n_bars; ++i) {
    legend.push_back({rows[i].legend, SeriesColour(static_cast<size_t>(i)), Symbol::kSwatch});
  }
  out.Add(Legend(legend, area.right() + 16, area.top + 8));
  return out.Finish();
}

void DrawSweepFigures(const SweepData& data, const std::function<void(NamedFigure)>& figure) {
  std::vector<std::string> axis_names;
  for (size_t a = 0; a < data.axes.size(); ++a) {
    std::string name = ShortName(data.axes[a]);
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    if (std::find(axis_names.begin(), axis_names.end(), name) != axis_names.end()) {
      name += "_" + std::to_string(a + 1);
    }
    axis_names.push_back(name);
  }
  for (const SweepMetric& metric : KeyMetrics()) {
    if (data.axes.empty()) {
      figure({metric.name, metric.title + ", per algorithm (95% confidence intervals).",
              MetricAgainstAxisSvg(data, metric, -1)});
    }
    for (size_t a = 0; a < data.axes.size(); ++a) {
      figure({metric.name + "_vs_" + axis_names[a],
              metric.title + " against " + data.axes[a] +
                  ", one series per algorithm (95% confidence intervals).",
              MetricAgainstAxisSvg(data, metric, static_cast<int>(a))});
    }
  }
  figure({"collision_histograms",
          "Distribution of total collisions per run, one panel per grid point and algorithm.",
          CollisionHistogramsSvg(data)});
  if (data.robot_metrics == engine::RobotMetrics::kPerRobot) {
    figure({"collisions_per_robot",
            "Mean collisions per robot with 95% confidence whiskers, grouped by grid point and "
            "algorithm (the report's per-robot tables).",
            CollisionsPerRobotSvg(data)});
  } else {
    figure({"collisions_over_robots",
            "The mean, median, 90th percentile and largest of a run's collisions over its "
            "robots, averaged over the runs, with 95% confidence whiskers, grouped by grid "
            "point and algorithm.",
            CollisionsPerRobotSvg(data)});
  }
}

std::vector<NamedFigure> SweepFigures(const SweepData& data) {
  std::vector<NamedFigure> figures;
  DrawSweepFigures(data, [&](NamedFigure figure) { figures.push_back(std::move(figure)); });
  return figures;
}

}  // namespace mrcov::plot
