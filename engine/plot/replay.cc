#include "engine/plot/replay.h"

#include <algorithm>
#include <cmath>

#include "engine/plot/chart.h"
#include "engine/plot/figures.h"
#include "engine/plot/svg.h"

namespace mrcov::plot {
namespace {

constexpr double kViewSize = 540.0;

// The runtime shared by every replay on a page. Plain ES2015, no dependencies.
constexpr const char* kScript = R"JS(
(function () {
  'use strict';
  if (window.mrcovReplay) return;
  var NS = 'http://www.w3.org/2000/svg';
  function el(tag, attrs, parent) {
    var e = document.createElementNS(NS, tag);
    for (var a in attrs) e.setAttribute(a, attrs[a]);
    if (parent) parent.appendChild(e);
    return e;
  }
  // The part of the flat polygon [x0, y0, x1, y1, ...] where nx x + ny y <= c.
  function clip(poly, nx, ny, c) {
    var out = [], n = poly.length / 2;
    for (var v = 0; v < n; v++) {
      var w = (v + 1) % n, ax = poly[2 * v], ay = poly[2 * v + 1], bx = poly[2 * w],
          by = poly[2 * w + 1];
      var fa = nx * ax + ny * ay - c, fb = nx * bx + ny * by - c;
      if (fa <= 0) out.push(ax, ay);
      if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
        var t = fa / (fa - fb);
        out.push(ax + t * (bx - ax), ay + t * (by - ay));
      }
    }
    return out.length >= 6 ? out : [];
  }
  // Voronoi cell of site i in the bound: clipped by the bisector with every other site; of
  // coincident sites the lowest index keeps the cell.
  function cell(bound, xs, ys, i) {
    var poly = bound;
    for (var j = 0; j < xs.length && poly.length; j++) {
      if (j === i) continue;
      var nx = xs[j] - xs[i], ny = ys[j] - ys[i];
      if (nx === 0 && ny === 0) {
        if (j < i) return [];
        continue;
      }
      poly = clip(poly, nx, ny, nx * 0.5 * (xs[i] + xs[j]) + ny * 0.5 * (ys[i] + ys[j]));
    }
    return poly;
  }
  function init(spec) {
    var root = document.getElementById(spec.id);
    if (!root || root.mrcovReplay) return;
    var d = spec.data, live = root.querySelector('.mrcov-replay-live');
    var button = root.querySelector('.mrcov-replay-play');
    var slider = root.querySelector('.mrcov-replay-slider');
    var speed = root.querySelector('.mrcov-replay-speed');
    var label = root.querySelector('.mrcov-replay-time');
    var last = d.frames - 1, m = d.map;
    function X(x) { return m[0] + m[1] * x; }
    function Y(y) { return m[2] + m[3] * y; }
    function pts(flat) {
      var s = [];
      for (var p = 0; p + 1 < flat.length; p += 2) s.push(X(flat[p]).toFixed(1) + ',' + Y(flat[p + 1]).toFixed(1));
      return s.join(' ');
    }
    var gCells = el('g', {'class': 'cells'}, live), gTrails = el('g', {'class': 'trails'}, live);
    var gBots = el('g', {'class': 'robots'}, live), gObst = el('g', {'class': 'obstacles'}, live);
    var robots = [], obstacles = [], trail = [];
    for (var i = 0; i < d.n; i++) {
      trail.push([]);
      for (var k = 0; k < d.frames; k++) trail[i].push(X(d.x[i][k]).toFixed(1) + ',' + Y(d.y[i][k]).toFixed(1));
      robots.push({
        cell: el('polygon', {'class': 'cell', fill: d.colour[i]}, gCells),
        trail: el('polyline', {'class': 'trail', stroke: d.colour[i]}, gTrails),
        goal: el('path', {'class': 'goal', stroke: d.colour[i]}, gBots),
        disc: el('circle', {'class': 'robot', fill: d.colour[i], r: (d.r[i] * m[1]).toFixed(2)}, gBots)
      });
    }
    for (var j = 0; j < d.m; j++) {
      obstacles.push({
        path: el('polyline', {'class': 'obstacle-path'}, gObst),
        disc: el('circle', {'class': 'obstacle', r: (d.ro[j] * m[1]).toFixed(2)}, gObst),
        pts: []
      });
      for (var k2 = 0; k2 < d.frames; k2++) obstacles[j].pts.push(X(d.ox[j][k2]).toFixed(1) + ',' + Y(d.oy[j][k2]).toFixed(1));
    }
    var frame = 0, timer = null;
    function show(f) {
      frame = Math.max(0, Math.min(last, f | 0));
      var xs = [], ys = [], hits = [];
      for (var i = 0; i < d.n; i++) { xs.push(d.x[i][frame]); ys.push(d.y[i][frame]); }
      for (var i2 = 0; i2 < d.n; i2++) {
        var r = robots[i2], px = X(xs[i2]), py = Y(ys[i2]);
        r.disc.setAttribute('cx', px.toFixed(1));
        r.disc.setAttribute('cy', py.toFixed(1));
        var hit = d.hit[i2].charAt(frame) === '1';
        r.disc.setAttribute('class', hit ? 'robot hit' : 'robot');
        if (hit) hits.push(i2 + 1);
        r.trail.setAttribute('points', trail[i2].slice(0, frame + 1).join(' '));
        var gx = X(d.gx[i2][frame]), gy = Y(d.gy[i2][frame]);
        r.goal.setAttribute('d', 'M' + (gx - 5).toFixed(1) + ' ' + (gy - 5).toFixed(1) + 'l10 10m0 -10l-10 10');
        r.cell.setAttribute('points', pts(cell(d.bound, xs, ys, i2)));
      }
      for (var j = 0; j < d.m; j++) {
        var o = obstacles[j];
        o.disc.setAttribute('cx', X(d.ox[j][frame]).toFixed(1));
        o.disc.setAttribute('cy', Y(d.oy[j][frame]).toFixed(1));
        o.disc.setAttribute('class', d.on[j].charAt(frame) === '1' ? 'obstacle' : 'obstacle gone');
        o.path.setAttribute('points', o.pts.slice(0, frame + 1).join(' '));
      }
      root.setAttribute('data-frame', String(frame));
      slider.value = String(frame);
      var k = d.k[frame];
      label.textContent = 'k = ' + k + ' / ' + d.k[last] + ' \u00b7 t = ' + +(k * d.dt).toFixed(3) +
          ' time units \u00b7 position error ' + d.err[frame].toFixed(3) +
          (hits.length ? ' \u00b7 in contact: robot ' + hits.join(', ') : '');
    }
    function pause() {
      if (timer !== null) clearInterval(timer);
      timer = null;
      button.textContent = 'Play';
      root.setAttribute('data-playing', 'false');
    }
    function tick() {
      var next = Math.min(last, frame + (+speed.value || 1));
      show(next);
      if (next >= last) pause();
    }
    function play() {
      if (frame >= last) show(0);
      if (timer === null) timer = setInterval(tick, 40);
      button.textContent = 'Pause';
      root.setAttribute('data-playing', 'true');
    }
    button.addEventListener('click', function () { if (timer === null) play(); else pause(); });
    slider.addEventListener('input', function () { pause(); show(+slider.value); });
    root.mrcovReplay = {play: play, pause: pause, show: show};
    show(0);
    if (/autoplay/.test(window.location.hash)) play();
  }
  function whenReady(f) {
    if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', f);
    else f();
  }
  var queue = window.mrcovReplays || [];
  window.mrcovReplay = init;
  window.mrcovReplays = {push: function (spec) { whenReady(function () { init(spec); }); }};
  for (var q = 0; q < queue.length; q++) window.mrcovReplays.push(queue[q]);
})();
)JS";

constexpr const char* kReplayStyle = R"CSS(
.mrcov-replay { max-width: 560px; font: 13px/1.4 "DejaVu Sans", Helvetica, Arial, sans-serif; }
.mrcov-replay svg { width: 100%; height: auto; display: block; background: #fff; border: 1px solid #ccc; }
.mrcov-replay .cell { fill-opacity: 0.14; stroke: #222; stroke-width: 1.2; stroke-dasharray: 6 3; }
.mrcov-replay .trail { fill: none; stroke-width: 2; stroke-linejoin: round; }
.mrcov-replay .robot { fill-opacity: 0.55; stroke: #000; stroke-width: 1.2; }
.mrcov-replay .robot.hit { stroke: #000; stroke-width: 3.5; stroke-dasharray: 4 2; fill-opacity: 0.9; }
.mrcov-replay .goal { fill: none; stroke-width: 2.5; }
.mrcov-replay .obstacle { fill: #444; fill-opacity: 0.7; stroke: #111; stroke-width: 1.2; }
.mrcov-replay .obstacle.gone { fill-opacity: 0.2; stroke-dasharray: 3 3; }
.mrcov-replay .obstacle-path { fill: none; stroke: #444; stroke-width: 1.5; stroke-dasharray: 5 3; }
.mrcov-replay-controls { display: flex; gap: 8px; align-items: center; margin: 6px 0; }
.mrcov-replay-controls button { min-width: 5em; }
.mrcov-replay-slider { flex: 1; }
.mrcov-replay-time { color: #333; min-height: 1.4em; }
)CSS";

constexpr const char* kPageStyle = R"CSS(
body { font: 15px/1.5 "DejaVu Sans", Helvetica, Arial, sans-serif; color: #111; margin: 24px auto; max-width: 1640px; padding: 0 16px; }
h1 { font-size: 24px; margin: 0 0 4px; }
h2 { font-size: 19px; margin: 28px 0 8px; border-bottom: 1px solid #ddd; padding-bottom: 4px; }
p.description { color: #444; max-width: 60em; }
.mrcov-figures { display: flex; flex-wrap: wrap; gap: 16px; }
.mrcov-figures figure { margin: 0; flex: 0 1 780px; }
.mrcov-figures figure svg { width: 100%; height: auto; border: 1px solid #e3e3e3; }
.mrcov-figures figcaption { font-size: 13px; color: #444; padding: 4px 2px; }
table.mrcov { border-collapse: collapse; font-size: 13px; }
table.mrcov th, table.mrcov td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
table.mrcov th { background: #f3f3f3; }
)CSS";

// "[a,b,c]" with fixed decimals.
std::string NumberArray(const std::vector<double>& values, int decimals) {
  std::string out = "[";
  for (size_t v = 0; v < values.size(); ++v) {
    if (v > 0) out += ',';
    out += std::isfinite(values[v]) ? FormatNumber(values[v], decimals) : "null";
  }
  out += ']';
  return out;
}

// Per-entity arrays of a row-major (rows x width) field at the selected rows: "[[...],[...]]".
std::string NestedArray(const std::vector<double>& flat, const std::vector<size_t>& rows,
                        size_t width, int decimals) {
  std::string out = "[";
  for (size_t e = 0; e < width; ++e) {
    if (e > 0) out += ',';
    std::vector<double> column(rows.size());
    for (size_t f = 0; f < rows.size(); ++f) column[f] = flat[rows[f] * width + e];
    out += NumberArray(column, decimals);
  }
  out += ']';
  return out;
}

// Per-entity strings of 0/1 flags at the selected rows: "["0010...", ...]". With
// `any_since_previous`, a frame's flag is set when it is set in any row since the previous
// frame, so that subsampling hides no contact.
std::string FlagStrings(const std::vector<unsigned char>& flat, const std::vector<size_t>& rows,
                        size_t width, bool any_since_previous) {
  std::string out = "[";
  for (size_t e = 0; e < width; ++e) {
    if (e > 0) out += ',';
    out += '"';
    for (size_t f = 0; f < rows.size(); ++f) {
      const size_t first = any_since_previous && f > 0 ? rows[f - 1] + 1 : rows[f];
      bool set = false;
      for (size_t r = first; r <= rows[f]; ++r) set = set || flat[r * width + e];
      out += set ? '1' : '0';
    }
    out += '"';
  }
  out += ']';
  return out;
}

std::string IntegerArray(const std::vector<int>& values, const std::vector<size_t>& rows) {
  std::string out = "[";
  for (size_t f = 0; f < rows.size(); ++f) {
    if (f > 0) out += ',';
    out += std::to_string(values[rows[f]]);
  }
  out += ']';
  return out;
}

std::string Escape(const std::string& text) { return EscapeXml(text); }

}  // namespace

std::string ReplayAssets() {
  // Appended in place: GCC 12 misreads the temporaries of a chain of + on long literals as
  // out-of-bounds copies (-Warray-bounds, -Wstringop-overflow; GCC bug 105329).
  std::string assets = "<style>";
  assets += kReplayStyle;
  assets += "</style>\n<script>";
  assets += kScript;
  assets += "</script>\n";
  return assets;
}

std::string ReplayFragment(const engine::Model& model, const engine::Trace& trace,
                           const std::string& id_in, int max_frames) {
  CheckTrace(model, trace);
  const std::string id = SanitiseId(id_in);
  // The rows shown: all of them, or every step-th and the last one.
  std::vector<size_t> selected;
  {
    const size_t all = trace.iteration.size();
    const auto limit = static_cast<size_t>(std::max(max_frames, 2));
    const size_t step = all <= limit ? 1 : (all - 1 + limit - 2) / (limit - 1);
    for (size_t r = 0; r < all; r += step) selected.push_back(r);
    if (selected.back() != all - 1) selected.push_back(all - 1);
  }
  const size_t rows = selected.size();
  const auto n = static_cast<size_t>(trace.n_robots);
  const auto m = static_cast<size_t>(trace.n_obstacles);

  // The view: the bound and every position, at equal aspect.
  Interval xs{model.bound.x.minCoeff(), model.bound.x.maxCoeff()};
  Interval ys{model.bound.y.minCoeff(), model.bound.y.maxCoeff()};
  const auto widen = [](Interval& s, const std::vector<double>& v) {
    for (const double value : v) {
      if (std::isfinite(value)) s = {std::min(s.min, value), std::max(s.max, value)};
    }
  };
  widen(xs, trace.robot_x);
  widen(xs, trace.obstacle_x);
  widen(ys, trace.robot_y);
  widen(ys, trace.obstacle_y);
  double reach = 0.0;
  if (model.robot_radius.size() > 0) reach = model.robot_radius.maxCoeff();
  if (model.obstacle_radius.size() > 0) reach = std::max(reach, model.obstacle_radius.maxCoeff());
  xs = {xs.min - reach, xs.max + reach};
  ys = {ys.min - reach, ys.max + reach};
  const Frame frame = MakeEqualAspectFrame(
      {.left = 8, .top = 8, .width = kViewSize - 16, .height = kViewSize - 16}, xs, ys);

  // The static background: density, contours and bound, drawn once in C++.
  Element svg = SvgRoot(kViewSize, kViewSize);
  svg.Attr("class", "mrcov-replay-view");
  svg.Attr("role", "img").Attr("aria-label", "replay of the run");
  Element defs("defs");
  Element clip("clipPath");
  clip.Attr("id", id + "-replay-bound");
  Polygon bound;
  bound.x.assign(model.bound.x.data(), model.bound.x.data() + model.bound.x.size());
  bound.y.assign(model.bound.y.data(), model.bound.y.data() + model.bound.y.size());
  clip.Add(DataPolygon(frame, bound));
  defs.Add(std::move(clip));
  svg.Add(std::move(defs));
  const Grid grid = DensityGrid(model, 40, 40, 0.0);
  double max = 0.0;
  for (const double v : grid.value) max = std::max(max, v);
  Element background("g");
  background.Attr("class", "background").Attr("clip-path", "url(#" + id + "-replay-bound)");
  background.Add(HeatMap(frame, grid, PaleRamp(), {0.0, max}, 8));
  if (!model.static_obstacles.empty()) background.Add(StaticObstacleShapes(frame, model));
  svg.Add(std::move(background));
  svg.Add(DataPolygon(frame, bound)
              .Attr("class", "bound")
              .Attr("fill", "none")
              .Attr("stroke", "#000000")
              .Attr("stroke-width", 2));
  svg.Add(Element("g").Attr("class", "mrcov-replay-live"));

  // The data, in data units with enough decimals for a fraction of a pixel.
  const double extent = std::max(xs.max - xs.min, ys.max - ys.min);
  const int decimals =
      std::clamp(static_cast<int>(std::ceil(std::log10(2000.0 / std::max(extent, 1e-9)))), 0, 8);
  std::string colours = "[";
  std::vector<double> robot_radius(n);
  for (size_t i = 0; i < n; ++i) {
    colours += std::string(i > 0 ? "," : "") + '"' + RobotColour(i) + '"';
    robot_radius[i] = model.robot_radius[static_cast<Eigen::Index>(i)];
  }
  colours += ']';
  std::vector<double> obstacle_radius(m);
  for (size_t j = 0; j < m; ++j)
    obstacle_radius[j] = model.obstacle_radius[static_cast<Eigen::Index>(j)];
  std::vector<double> bound_flat;
  for (size_t v = 0; v < bound.x.size(); ++v) {
    bound_flat.push_back(bound.x[v]);
    bound_flat.push_back(bound.y[v]);
  }
  const std::vector<double> map = {frame.X(0.0), frame.x.Slope(), frame.Y(0.0), frame.y.Slope()};
  std::vector<double> error(rows);
  for (size_t f = 0; f < rows; ++f) error[f] = trace.position_error[selected[f]];
  std::string data =
      "{frames:" + std::to_string(rows) + ",k:" + IntegerArray(trace.iteration, selected) +
      ",dt:" + FormatNumber(model.dt, 9) + ",n:" + std::to_string(n) + ",m:" + std::to_string(m) +
      ",map:" + NumberArray(map, 6) + ",bound:" + NumberArray(bound_flat, 9) +
      ",colour:" + colours + ",r:" + NumberArray(robot_radius, 6) +
      ",ro:" + NumberArray(obstacle_radius, 6) +
      ",\nx:" + NestedArray(trace.robot_x, selected, n, decimals) +
      ",\ny:" + NestedArray(trace.robot_y, selected, n, decimals) +
      ",\ngx:" + NestedArray(trace.goal_x, selected, n, decimals) +
      ",\ngy:" + NestedArray(trace.goal_y, selected, n, decimals) +
      ",\nhit:" + FlagStrings(trace.in_collision, selected, n, true) +
      ",\nox:" + NestedArray(trace.obstacle_x, selected, m, decimals) +
      ",\noy:" + NestedArray(trace.obstacle_y, selected, m, decimals) +
      ",\non:" + FlagStrings(trace.obstacle_active, selected, m, false) +
      ",\nerr:" + NumberArray(error, 4) + "}";

  std::string html = "<div class=\"mrcov-replay\" id=\"" + id +
                     "\" data-frame=\"0\" data-frames=\"" + std::to_string(rows) +
                     "\" data-playing=\"false\">\n";
  html += svg.ToString() + "\n";
  html +=
      "<div class=\"mrcov-replay-controls\">"
      "<button type=\"button\" class=\"mrcov-replay-play\">Play</button>"
      "<input type=\"range\" class=\"mrcov-replay-slider\" min=\"0\" max=\"" +
      std::to_string(rows - 1) +
      "\" value=\"0\" step=\"1\" aria-label=\"iteration\">"
      "<label>speed <select class=\"mrcov-replay-speed\">"
      "<option value=\"1\">1\u00d7</option><option value=\"2\" selected>2\u00d7</option>"
      "<option value=\"5\">5\u00d7</option><option value=\"10\">10\u00d7</option>"
      "</select></label></div>\n";
  html += "<div class=\"mrcov-replay-time\"></div>\n";
  html += "<script>(window.mrcovReplays = window.mrcovReplays || []).push({id: \"" + id +
          "\", data: " + data + "});</script>\n</div>\n";
  return html;
}

std::string RunFiguresHtml(const engine::Model& model, const engine::Trace& trace,
                           const FigureOptions& options) {
  std::string html = "<div class=\"mrcov-figures\">\n";
  for (const NamedFigure& figure : RunFigures(model, trace, options)) {
    html += "<figure class=\"mrcov-figure\" data-figure=\"" + figure.name + "\">\n" + figure.svg +
            "<figcaption>" + Escape(figure.caption) + "</figcaption>\n</figure>\n";
  }
  html += "</div>\n";
  return html;
}

std::string PageStyle() { return std::string("<style>") + kPageStyle + "</style>\n"; }

std::string RunPage(const engine::Model& model, const engine::Trace& trace,
                    const RunPageOptions& options) {
  const std::string id = SanitiseId(options.id);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      Escape(options.title) + "</title>\n" + PageStyle() + ReplayAssets() + "</head>\n<body>\n";
  html += "<h1>" + Escape(options.title) + "</h1>\n";
  if (!options.description.empty()) {
    html += "<p class=\"description\">" + Escape(options.description) + "</p>\n";
  }
  html += "<h2>Replay</h2>\n" + ReplayFragment(model, trace, id + "-replay");
  html +=
      "<h2>Figures</h2>\n" + RunFiguresHtml(model, trace, {.id = id, .subtitle = options.title});
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace mrcov::plot
