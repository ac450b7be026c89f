#include "engine/plot/figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/plot/chart.h"
#include "kernels/density.h"
#include "kernels/polygon.h"

namespace mrcov::plot {
namespace {

constexpr double kWidth = 800.0;
constexpr const char* kObstacleColour = "#444444";
constexpr const char* kExitColour = "#d55e00";
constexpr const char* kLineColour = "#0072b2";
constexpr int kMaxLegendRobots = 10;

Stroke LineStroke(const std::string& colour, double width, const std::string& dash = "",
                  double opacity = 1.0) {
  Stroke stroke;
  stroke.colour = colour;
  stroke.width = width;
  stroke.dash = dash;
  stroke.opacity = opacity;
  return stroke;
}

AxisDef MakeAxis(const std::string& label, bool grid, std::vector<double> ticks = {}) {
  AxisDef axis;
  axis.label = label;
  axis.grid = grid;
  axis.ticks = std::move(ticks);
  return axis;
}

size_t Rows(const engine::Trace& trace) { return trace.iteration.size(); }

double TimeOf(const engine::Model& model, const engine::Trace& trace, size_t row) {
  return trace.iteration[row] * model.dt;
}

// Robot i's x (or y) over all rows.
std::vector<double> Column(const std::vector<double>& flat, size_t rows, size_t width,
                           size_t index) {
  std::vector<double> out(rows);
  for (size_t r = 0; r < rows; ++r) out[r] = flat[r * width + index];
  return out;
}

Interval Span(const std::vector<double>& values, Interval start) {
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    start.min = std::min(start.min, v);
    start.max = std::max(start.max, v);
  }
  return start;
}

std::string Subtitle(const FigureOptions& options, const std::string& extra) {
  if (options.subtitle.empty()) return extra;
  if (extra.empty()) return options.subtitle;
  return options.subtitle + " \u00b7 " + extra;
}

// A trajectory-like line that stays readable on white for the light report colours: a dark
// casing under the coloured line.
void CasedLine(Element& parent, const Frame& frame, const std::vector<double>& x,
               const std::vector<double>& y, const std::string& colour, const std::string& cls,
               size_t robot) {
  parent.Add(
      Polyline(frame, x, y, LineStroke("#000000", 3.2, "", 0.45)).Attr("class", cls + "-casing"));
  parent.Add(Polyline(frame, x, y, LineStroke(colour, 1.7))
                 .Attr("class", cls)
                 .Attr("data-robot", static_cast<double>(robot + 1)));
}

Element BoundPolygon(const Frame& frame, const kernels::ConvexPolygon& bound) {
  Polygon polygon;
  polygon.x.assign(bound.x.data(), bound.x.data() + bound.x.size());
  polygon.y.assign(bound.y.data(), bound.y.data() + bound.y.size());
  return DataPolygon(frame, polygon);
}

// Contour lines of the grid at the given levels, one <path> per level.
Element Contours(const Frame& frame, const Grid& grid, const std::vector<double>& levels,
                 const std::string& colour, double width) {
  Element group("g");
  group.Attr("class", "contours").Attr("fill", "none").Attr("stroke", colour);
  group.Attr("stroke-width", width);
  for (const double level : levels) {
    PathData d;
    for (const Segment& s : ContourSegments(grid, level)) {
      d.MoveTo(frame.X(s.x0), frame.Y(s.y0)).LineTo(frame.X(s.x1), frame.Y(s.y1));
    }
    if (d.empty()) continue;
    group.Add(
        Element("path").Attr("class", "contour").Attr("data-level", level, 6).Attr("d", d.str()));
  }
  return group;
}

// The largest value of the grid at cell centres inside the bound (all cells if none is).
double GridMax(const engine::Model& model, const Grid& grid) {
  double inside = 0.0;
  double all = 0.0;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const double v = grid.At(i, j);
      all = std::max(all, v);
      if (kernels::Contains(model.bound, grid.CentreX(i), grid.CentreY(j))) {
        inside = std::max(inside, v);
      }
    }
  }
  return inside > 0.0 ? inside : all;
}

// A clip path of the bound, and the group that is clipped by it.
Element ClipToBound(Element& defs, const Frame& frame, const kernels::ConvexPolygon& bound,
                    const std::string& id) {
  Element clip("clipPath");
  clip.Attr("id", id);
  clip.Add(BoundPolygon(frame, bound));
  defs.Add(std::move(clip));
  Element group("g");
  group.Attr("clip-path", "url(#" + id + ")");
  return group;
}

std::vector<double> ContourLevels(double max, int count) {
  std::vector<double> levels;
  for (int c = 1; c <= count; ++c) levels.push_back(max * c / (count + 1));
  return levels;
}

// A vertical marker line across the frame at data x, labelled at the top.
Element VerticalMarker(const Frame& frame, double x, const std::string& text,
                       const std::string& colour, const std::string& cls, double label_row) {
  Element group("g");
  group.Attr("class", cls);
  const double px = frame.X(x);
  group.Add(Element("line")
                .Attr("x1", px)
                .Attr("y1", frame.area.top)
                .Attr("x2", px)
                .Attr("y2", frame.area.bottom())
                .Attr("stroke", colour)
                .Attr("stroke-width", 1.5)
                .Attr("stroke-dasharray", "6 4"));
  const bool right_half = px > frame.area.left + 0.6 * frame.area.width;
  group.Add(Label(text, right_half ? px - 5 : px + 5, frame.area.top + 14 + 15 * label_row,
                  right_half ? "end" : "start", 11)
                .Attr("fill", colour));
  return group;
}

Element Background(double width, double height) {
  return Element("rect").Attr("width", width).Attr("height", height).Attr("fill", "#ffffff");
}

// The time axis and one line per series, for figures against time.
struct TimeFigure {
  Element svg;
  Frame frame;
};

TimeFigure StartTimeFigure(const engine::Model& model, const engine::Trace& trace,
                           Interval y_domain, const std::string& title, const std::string& subtitle,
                           const std::string& y_label, std::vector<double> y_ticks = {}) {
  const double height = 420.0;
  TimeFigure f{SvgRoot(kWidth, height), {}};
  f.svg.Add(Background(kWidth, height));
  const size_t rows = Rows(trace);
  const Interval x_domain{TimeOf(model, trace, 0), std::max(TimeOf(model, trace, rows - 1),
                                                            TimeOf(model, trace, 0) + model.dt)};
  f.frame = MakeFrame({.left = 80, .top = 70, .width = 500, .height = 280}, x_domain, y_domain);
  f.svg.Add(Title(title, 0.5 * kWidth, 26, subtitle));
  f.svg.Add(Axes(f.frame, MakeAxis("time t = k\u00b7dt (time units)", true),
                 MakeAxis(y_label, true, std::move(y_ticks))));
  return f;
}

void AddExitMarker(const engine::Model& model, const engine::Trace& trace, const Frame& frame,
                   Element& svg) {
  const int row = ObstacleExitRow(trace);
  if (row < 0) return;
  const std::string text = std::string(trace.n_obstacles > 1 ? "obstacles" : "obstacle") +
                           " left the bound (k = " + std::to_string(trace.iteration[row]) + ")";
  svg.Add(VerticalMarker(frame, TimeOf(model, trace, static_cast<size_t>(row)), text, kExitColour,
                         "obstacle-exit", 0));
}

std::string SeriesFigure(const engine::Model& model, const engine::Trace& trace,
                         const FigureOptions& options, const std::vector<double>& values,
                         const std::string& title, const std::string& y_label,
                         const std::string& series_label, bool with_epsilon) {
  CheckTrace(model, trace);
  const size_t rows = Rows(trace);
  Interval span = Span(values, {0.0, 0.0});
  if (with_epsilon) span.max = std::max(span.max, 2 * model.epsilon);
  if (!(span.max > 0.0)) span.max = 1.0;
  const Interval y_domain = NiceInterval({0.0, span.max}, 6);
  TimeFigure f = StartTimeFigure(model, trace, y_domain, title, Subtitle(options, ""), y_label);
  std::vector<double> t(rows);
  for (size_t r = 0; r < rows; ++r) t[r] = TimeOf(model, trace, r);
  std::vector<LegendEntry> legend = {{series_label, kLineColour, Symbol::kLine}};
  if (with_epsilon) {
    const double py = f.frame.Y(model.epsilon);
    f.svg.Add(Element("line")
                  .Attr("class", "epsilon")
                  .Attr("x1", f.frame.area.left)
                  .Attr("y1", py)
                  .Attr("x2", f.frame.area.right())
                  .Attr("y2", py)
                  .Attr("stroke", "#009e73")
                  .Attr("stroke-width", 1.2)
                  .Attr("stroke-dasharray", "2 3"));
    legend.push_back({"\u03b5 = " + FormatNumber(model.epsilon, 6) + " (threshold)", "#009e73",
                      Symbol::kDashedLine});
    // Coverage completes at the first row after which the error stays below epsilon.
    int last_above = -1;
    for (size_t r = 0; r < rows; ++r) {
      if (!(values[r] < model.epsilon)) last_above = static_cast<int>(r);
    }
    if (last_above + 1 < static_cast<int>(rows)) {
      const auto row = static_cast<size_t>(last_above + 1);
      f.svg.Add(VerticalMarker(
          f.frame, t[row], "coverage complete (k = " + std::to_string(trace.iteration[row]) + ")",
          "#009e73", "coverage-complete", 1));
    }
  }
  AddExitMarker(model, trace, f.frame, f.svg);
  if (ObstacleExitRow(trace) >= 0) {
    legend.push_back({"obstacle left the bound", kExitColour, Symbol::kDashedLine});
  }
  f.svg.Add(Polyline(f.frame, t, values, LineStroke(kLineColour, 2.0))
                .Attr("class", "series")
                .Attr("data-series", series_label));
  f.svg.Add(Legend(legend, f.frame.area.right() + 16, f.frame.area.top + 8));
  return f.svg.ToString() + "\n";
}

}  // namespace

Element StaticObstacleShapes(const Frame& frame, const engine::Model& model) {
  Element shapes("g");
  shapes.Attr("class", "static-obstacles")
      .Attr("fill", "#9a9a9a")
      .Attr("stroke", "#333333")
      .Attr("stroke-width", 1.2);
  const engine::StaticObstacles& o = model.static_obstacles;
  for (Eigen::Index d = 0; d < o.disc_x.size(); ++d) {
    shapes.Add(DataCircle(frame, o.disc_x[d], o.disc_y[d], o.disc_radius[d]));
  }
  for (const kernels::ConvexPolygon& polygon : o.polygons) {
    Polygon shape;
    shape.x.assign(polygon.x.data(), polygon.x.data() + polygon.x.size());
    shape.y.assign(polygon.y.data(), polygon.y.data() + polygon.y.size());
    shapes.Add(DataPolygon(frame, shape));
  }
  return shapes;
}

std::string SanitiseId(const std::string& id) {
  if (id.empty()) return "run";
  std::string out = id;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) c = '-';
  }
  return out;
}

void CheckTrace(const engine::Model& model, const engine::Trace& trace) {
  const size_t rows = Rows(trace);
  const auto n = static_cast<size_t>(trace.n_robots);
  const auto m = static_cast<size_t>(trace.n_obstacles);
  if (rows == 0) throw std::invalid_argument("trace: no rows");
  if (trace.n_robots != model.n_robots || trace.n_obstacles != model.n_obstacles) {
    throw std::invalid_argument("trace: " + std::to_string(n) + " robots and " + std::to_string(m) +
                                " obstacles, the model has " + std::to_string(model.n_robots) +
                                " and " + std::to_string(model.n_obstacles));
  }
  const bool robots_ok = trace.robot_x.size() == rows * n && trace.robot_y.size() == rows * n &&
                         trace.goal_x.size() == rows * n && trace.goal_y.size() == rows * n &&
                         trace.in_collision.size() == rows * n;
  const bool obstacles_ok = trace.obstacle_x.size() == rows * m &&
                            trace.obstacle_y.size() == rows * m &&
                            trace.obstacle_active.size() == rows * m;
  const bool rows_ok = trace.position_error.size() == rows && trace.objective.size() == rows;
  if (!robots_ok || !obstacles_ok || !rows_ok) {
    throw std::invalid_argument(
        "trace: array sizes do not match its row, robot and obstacle counts");
  }
}

int ObstacleExitRow(const engine::Trace& trace) {
  const auto m = static_cast<size_t>(trace.n_obstacles);
  if (m == 0) return -1;
  for (size_t r = 0; r < trace.iteration.size(); ++r) {
    bool all_inactive = true;
    for (size_t j = 0; j < m; ++j) all_inactive = all_inactive && !trace.obstacle_active[r * m + j];
    if (all_inactive) return static_cast<int>(r);
  }
  return -1;
}

Grid DensityGrid(const engine::Model& model, int nx, int ny, double time) {
  Grid grid;
  grid.nx = std::max(nx, 1);
  grid.ny = std::max(ny, 1);
  grid.x0 = model.bound.x.minCoeff();
  grid.y0 = model.bound.y.minCoeff();
  grid.dx = (model.bound.x.maxCoeff() - grid.x0) / grid.nx;
  grid.dy = (model.bound.y.maxCoeff() - grid.y0) / grid.ny;
  const Eigen::Index count = static_cast<Eigen::Index>(grid.nx) * grid.ny;
  Eigen::ArrayXd x(count);
  Eigen::ArrayXd y(count);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      x[static_cast<Eigen::Index>(j) * grid.nx + i] = grid.CentreX(i);
      y[static_cast<Eigen::Index>(j) * grid.nx + i] = grid.CentreY(j);
    }
  }
  kernels::GaussianMixture mixture = model.density;
  mixture.mean_x += model.density_drift_x * time;
  mixture.mean_y += model.density_drift_y * time;
  Eigen::ArrayXd density(count);
  kernels::EvaluateDensity(mixture, x, y, density);
  grid.value.assign(density.data(), density.data() + count);
  return grid;
}

std::vector<Polygon> FinalVoronoiCells(const engine::Model& model, const engine::Trace& trace) {
  CheckTrace(model, trace);
  const auto n = static_cast<size_t>(trace.n_robots);
  const size_t last = Rows(trace) - 1;
  std::vector<double> x(trace.robot_x.begin() + static_cast<std::ptrdiff_t>(last * n),
                        trace.robot_x.begin() + static_cast<std::ptrdiff_t>((last + 1) * n));
  std::vector<double> y(trace.robot_y.begin() + static_cast<std::ptrdiff_t>(last * n),
                        trace.robot_y.begin() + static_cast<std::ptrdiff_t>((last + 1) * n));
  return VoronoiCells(model.bound, x, y);
}

std::string ArenaSvg(const engine::Model& model, const engine::Trace& trace,
                     const FigureOptions& options) {
  CheckTrace(model, trace);
  const std::string id = SanitiseId(options.id);
  const size_t rows = Rows(trace);
  const auto n = static_cast<size_t>(trace.n_robots);
  const auto m = static_cast<size_t>(trace.n_obstacles);
  const size_t last = rows - 1;

  // The data extent: the bound, every position, and the final discs.
  Interval xs{model.bound.x.minCoeff(), model.bound.x.maxCoeff()};
  Interval ys{model.bound.y.minCoeff(), model.bound.y.maxCoeff()};
  xs = Span(trace.robot_x, Span(trace.obstacle_x, xs));
  ys = Span(trace.robot_y, Span(trace.obstacle_y, ys));
  for (size_t i = 0; i < n; ++i) {
    const double r = model.robot_radius[static_cast<Eigen::Index>(i)];
    xs = Span({trace.robot_x[last * n + i] - r, trace.robot_x[last * n + i] + r}, xs);
    ys = Span({trace.robot_y[last * n + i] - r, trace.robot_y[last * n + i] + r}, ys);
  }
  for (size_t j = 0; j < m; ++j) {
    const double r = model.obstacle_radius[static_cast<Eigen::Index>(j)];
    xs = Span({trace.obstacle_x[last * m + j] - r, trace.obstacle_x[last * m + j] + r}, xs);
    ys = Span({trace.obstacle_y[last * m + j] - r, trace.obstacle_y[last * m + j] + r}, ys);
  }
  const double pad = 0.02 * std::max(xs.max - xs.min, ys.max - ys.min);
  xs = {xs.min - pad, xs.max + pad};
  ys = {ys.min - pad, ys.max + pad};

  const double height = 660.0;
  Element svg = SvgRoot(kWidth, height);
  svg.Add(Background(kWidth, height));
  const Frame frame =
      MakeEqualAspectFrame({.left = 70, .top = 70, .width = 500, .height = 520}, xs, ys);
  const double final_time = TimeOf(model, trace, last);
  svg.Add(Title("Arena: trajectories, final Voronoi cells and density", 0.5 * kWidth, 26,
                Subtitle(options, "t = " + FormatNumber(TimeOf(model, trace, 0), 3) + " to " +
                                      FormatNumber(final_time, 3) + " time units")));

  Element defs("defs");
  Element density = ClipToBound(defs, frame, model.bound, id + "-arena-bound");
  density.Attr("class", "density");
  const Grid grid = DensityGrid(model, 60, 60, model.density_varies ? final_time : 0.0);
  const double max = GridMax(model, grid);
  density.Add(HeatMap(frame, grid, PaleRamp(), {0.0, max}, 10));
  density.Add(Contours(frame, grid, ContourLevels(max, 4), "#8a9bb5", 0.8));
  if (!model.static_obstacles.empty()) density.Add(StaticObstacleShapes(frame, model));
  svg.Add(std::move(defs));
  svg.Add(std::move(density));
  svg.Add(Axes(frame, MakeAxis("x (distance)", false), MakeAxis("y (distance)", false)));
  svg.Add(BoundPolygon(frame, model.bound)
              .Attr("class", "bound")
              .Attr("fill", "none")
              .Attr("stroke", "#000000")
              .Attr("stroke-width", 2));

  Element cells("g");
  cells.Attr("class", "voronoi").Attr("stroke", "#222222").Attr("stroke-width", 1.2);
  cells.Attr("stroke-dasharray", "6 3");
  const std::vector<Polygon> voronoi = FinalVoronoiCells(model, trace);
  for (size_t i = 0; i < n; ++i) {
    if (voronoi[i].x.empty()) continue;
    cells.Add(DataPolygon(frame, voronoi[i])
                  .Attr("class", "voronoi-cell")
                  .Attr("data-robot", static_cast<double>(i + 1))
                  .Attr("fill", RobotColour(i))
                  .Attr("fill-opacity", 0.12));
  }
  svg.Add(std::move(cells));

  Element obstacles("g");
  obstacles.Attr("class", "obstacles");
  for (size_t j = 0; j < m; ++j) {
    obstacles.Add(Polyline(frame, Column(trace.obstacle_x, rows, m, j),
                           Column(trace.obstacle_y, rows, m, j),
                           LineStroke(kObstacleColour, 1.5, "5 3"))
                      .Attr("class", "obstacle-path"));
    obstacles.Add(DataCircle(frame, trace.obstacle_x[last * m + j], trace.obstacle_y[last * m + j],
                             model.obstacle_radius[static_cast<Eigen::Index>(j)])
                      .Attr("class", "obstacle-final")
                      .Attr("fill", kObstacleColour)
                      .Attr("fill-opacity", 0.55)
                      .Attr("stroke", "#111111")
                      .Attr("stroke-width", 1.2));
  }
  svg.Add(std::move(obstacles));

  Element robots("g");
  robots.Attr("class", "robots");
  std::vector<int> collisions(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const std::string colour = RobotColour(i);
    CasedLine(robots, frame, Column(trace.robot_x, rows, n, i), Column(trace.robot_y, rows, n, i),
              colour, "trajectory", i);
  }
  for (size_t i = 0; i < n; ++i) {
    const std::string colour = RobotColour(i);
    const double label = static_cast<double>(i + 1);
    robots.Add(
        Marker(Symbol::kSquare, frame.X(trace.robot_x[i]), frame.Y(trace.robot_y[i]), 8, "#000000")
            .Attr("class", "start")
            .Attr("data-robot", label)
            .Attr("fill", colour));
    robots.Add(DataCircle(frame, trace.robot_x[last * n + i], trace.robot_y[last * n + i],
                          model.robot_radius[static_cast<Eigen::Index>(i)])
                   .Attr("class", "robot-final")
                   .Attr("data-robot", label)
                   .Attr("fill", colour)
                   .Attr("fill-opacity", 0.3)
                   .Attr("stroke", "#000000")
                   .Attr("stroke-width", 1.2));
    const double gx = frame.X(trace.goal_x[last * n + i]);
    const double gy = frame.Y(trace.goal_y[last * n + i]);
    robots.Add(Marker(Symbol::kCross, gx, gy, 11, "#000000").Attr("stroke-width", 4));
    robots.Add(
        Marker(Symbol::kCross, gx, gy, 11, colour).Attr("class", "goal").Attr("data-robot", label));
  }
  Element hits("g");
  hits.Attr("class", "collisions");
  for (size_t r = 1; r < rows; ++r) {
    for (size_t i = 0; i < n; ++i) {
      if (!trace.in_collision[r * n + i]) continue;
      ++collisions[i];
      hits.Add(Marker(Symbol::kDiamond, frame.X(trace.robot_x[r * n + i]),
                      frame.Y(trace.robot_y[r * n + i]), 7, RobotColour(i))
                   .Attr("class", "collision")
                   .Attr("data-robot", static_cast<double>(i + 1)));
    }
  }
  robots.Add(std::move(hits));
  svg.Add(std::move(robots));

  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < n && i < static_cast<size_t>(kMaxLegendRobots); ++i) {
    legend.push_back(
        {"robot " + std::to_string(i + 1) + " (" + std::to_string(collisions[i]) + " in contact)",
         RobotColour(i), Symbol::kLine});
  }
  if (n > static_cast<size_t>(kMaxLegendRobots)) {
    legend.push_back({"\u2026 and " + std::to_string(n - kMaxLegendRobots) + " more robots",
                      "#ffffff", Symbol::kSwatch});
  }
  legend.push_back({"start", "#000000", Symbol::kSquare});
  legend.push_back({"final position (true radius)", "#000000", Symbol::kRing});
  legend.push_back({"final goal (centroid)", "#000000", Symbol::kCross});
  legend.push_back({"final Voronoi cell", "#222222", Symbol::kDashedLine});
  if (m > 0) {
    legend.push_back({"obstacle path", kObstacleColour, Symbol::kDashedLine});
    legend.push_back({"obstacle at the end", kObstacleColour, Symbol::kDisc});
    legend.push_back({"collision (in contact)", "#bbbbbb", Symbol::kDiamond});
  }
  legend.push_back({"density \u03c6 (contours)", HexColour(PaleRamp().At(0.9)), Symbol::kSwatch});
  svg.Add(Legend(legend, frame.area.right() + 20, 90));
  return svg.ToString() + "\n";
}

std::string DensitySvg(const engine::Model& model, const FigureOptions& options) {
  const std::string id = SanitiseId(options.id);
  const double height = 620.0;
  Element svg = SvgRoot(kWidth, height);
  svg.Add(Background(kWidth, height));
  const Interval xs{model.bound.x.minCoeff(), model.bound.x.maxCoeff()};
  const Interval ys{model.bound.y.minCoeff(), model.bound.y.maxCoeff()};
  const Frame frame =
      MakeEqualAspectFrame({.left = 80, .top = 70, .width = 500, .height = 480}, xs, ys);
  std::string extra = std::to_string(model.density.weight.size()) + " Gaussian component" +
                      (model.density.weight.size() == 1 ? "" : "s");
  if (model.density_varies) extra += ", at t = 0";
  svg.Add(
      Title("Coverage density \u03c6(q) (eq. 3.9)", 0.5 * kWidth, 26, Subtitle(options, extra)));
  const Grid grid = DensityGrid(model, 100, 100, 0.0);
  const double max = GridMax(model, grid);
  constexpr int kLevels = 24;
  Element defs("defs");
  Element clipped = ClipToBound(defs, frame, model.bound, id + "-density-bound");
  clipped.Attr("class", "density");
  clipped.Add(HeatMap(frame, grid, ViridisRamp(), {0.0, max}, kLevels));
  clipped.Add(Contours(frame, grid, ContourLevels(max, 4), "#ffffff", 0.9));
  svg.Add(std::move(defs));
  svg.Add(std::move(clipped));
  svg.Add(Axes(frame, MakeAxis("x (distance)", false), MakeAxis("y (distance)", false)));
  svg.Add(BoundPolygon(frame, model.bound)
              .Attr("class", "bound")
              .Attr("fill", "none")
              .Attr("stroke", "#000000")
              .Attr("stroke-width", 1.5));
  for (Eigen::Index c = 0; c < model.density.mean_x.size(); ++c) {
    svg.Add(Marker(Symbol::kCross, frame.X(model.density.mean_x[c]),
                   frame.Y(model.density.mean_y[c]), 9, "#ffffff")
                .Attr("class", "density-mean"));
  }
  svg.Add(ColourBar({.left = frame.area.right() + 30,
                     .top = frame.area.top,
                     .width = 18,
                     .height = frame.area.height},
                    ViridisRamp(), {0.0, max}, kLevels, "density \u03c6 (per unit area)"));
  svg.Add(Label("contours at 20, 40, 60, 80 % of the peak; \u00d7 marks each mean", frame.area.left,
                frame.area.bottom() + 56, "start", 11)
              .Attr("fill", "#555555"));
  return svg.ToString() + "\n";
}

std::string PositionErrorSvg(const engine::Model& model, const engine::Trace& trace,
                             const FigureOptions& options) {
  return SeriesFigure(model, trace, options, trace.position_error,
                      "Position error: mean distance of robots to their goals (Fig. 4.3)",
                      "position error (distance)", "position error", true);
}

std::string ObjectiveSvg(const engine::Model& model, const engine::Trace& trace,
                         const FigureOptions& options) {
  return SeriesFigure(model, trace, options, trace.objective,
                      "Coverage objective H (eq. 3.10, Fig. 4.4)",
                      "objective H (density-weighted distance\u00b2)", "objective H", false);
}

std::string CollisionsSvg(const engine::Model& model, const engine::Trace& trace,
                          const FigureOptions& options) {
  CheckTrace(model, trace);
  const size_t rows = Rows(trace);
  const auto n = static_cast<size_t>(trace.n_robots);
  // Cumulative iterations in contact; metrics count iterations 1..K, as the run summary does.
  std::vector<std::vector<double>> cumulative(n, std::vector<double>(rows, 0.0));
  double max = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double total = 0.0;
    for (size_t r = 0; r < rows; ++r) {
      if (r > 0 && trace.in_collision[r * n + i]) total += 1.0;
      cumulative[i][r] = total;
    }
    max = std::max(max, total);
  }
  Interval y_domain = NiceInterval({0.0, std::max(max, 1.0)}, 6);
  std::vector<double> ticks = NiceTicks(y_domain, 6);
  if (ticks.size() > 1 && ticks[1] - ticks[0] < 1.0) {
    // Counts are whole numbers: whole ticks only.
    y_domain = {0.0, std::ceil(y_domain.max)};
    ticks.clear();
    for (double t = 0.0; t <= y_domain.max; t += 1.0) ticks.push_back(t);
  }
  TimeFigure f = StartTimeFigure(
      model, trace, y_domain, "Collisions per robot: cumulative iterations in contact (Fig. 4.5)",
      Subtitle(options, ""), "collisions (iterations in contact)", ticks);
  std::vector<double> t(rows);
  for (size_t r = 0; r < rows; ++r) t[r] = TimeOf(model, trace, r);
  AddExitMarker(model, trace, f.frame, f.svg);
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < n; ++i) {
    CasedLine(f.svg, f.frame, t, cumulative[i], RobotColour(i), "collision-series", i);
    if (i < static_cast<size_t>(kMaxLegendRobots)) {
      legend.push_back(
          {"robot " + std::to_string(i + 1) + " (" + FormatNumber(cumulative[i].back(), 0) + ")",
           RobotColour(i), Symbol::kLine});
    }
  }
  if (n > static_cast<size_t>(kMaxLegendRobots)) {
    legend.push_back({"\u2026 and " + std::to_string(n - kMaxLegendRobots) + " more", "#ffffff",
                      Symbol::kSwatch});
  }
  if (ObstacleExitRow(trace) >= 0) {
    legend.push_back({"obstacle left the bound", kExitColour, Symbol::kDashedLine});
  }
  if (max == 0.0) {
    f.svg.Add(Label("no collisions", f.frame.area.left + 0.5 * f.frame.area.width,
                    f.frame.area.top + 0.5 * f.frame.area.height, "middle", 14)
                  .Attr("class", "note")
                  .Attr("fill", "#555555"));
  }
  f.svg.Add(Legend(legend, f.frame.area.right() + 16, f.frame.area.top + 8));
  return f.svg.ToString() + "\n";
}

std::vector<NamedFigure> RunFigures(const engine::Model& model, const engine::Trace& trace,
                                    const FigureOptions& options) {
  return {
      {"arena",
       "The arena: each robot's trajectory from its start (square) to its final position (disc "
       "of the true radius), final goals (crosses), final Voronoi cells, the obstacle's path and "
       "the collisions, over the density.",
       ArenaSvg(model, trace, options)},
      {"density", "The coverage density \u03c6 the robots spread over.",
       DensitySvg(model, options)},
      {"error", "Position error against time, with the obstacle's exit marked.",
       PositionErrorSvg(model, trace, options)},
      {"objective", "The coverage objective H against time.", ObjectiveSvg(model, trace, options)},
      {"collisions", "Cumulative iterations in contact with the obstacle, per robot.",
       CollisionsSvg(model, trace, options)},
  };
}

}  // namespace mrcov::plot
