#include "engine/cli/study_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>

#include "engine/collision_rows.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"
#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/plot/replay.h"
#include "engine/plot/svg.h"
#include "engine/run.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A replay of a long run shows at most this many frames (the page holds one per column), and at
// most kReplayPositions robot and obstacle positions in all: a 1000-robot replay at 501 frames
// would put 14 MB of positions in the page per column.
constexpr int kReplayFrames = 501;
constexpr int kReplayPositions = 100000;

int ReplayFrames(const engine::Model& model) {
  const auto bodies =
      static_cast<int>(std::max<Eigen::Index>(1, model.n_robots + model.n_obstacles));
  return std::clamp(kReplayPositions / bodies, 2, kReplayFrames);
}

std::string Escape(const std::string& text) { return plot::EscapeXml(text); }

double NumberOr(const json& node, double otherwise = NAN) {
  return node.is_number() ? node.get<double>() : otherwise;
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// Text of a JSON value for the page: strings unquoted, numbers and others as JSON.
std::string Text(const json& node) {
  return node.is_string() ? node.get<std::string>() : node.dump();
}

std::string MeanCell(const plot::CellMetric* m, int decimals) {
  if (!m || m->n == 0 || !std::isfinite(m->mean)) return "-";
  return Fixed(m->mean, decimals) + " ± " + Fixed(0.5 * (m->ci_high - m->ci_low), decimals);
}

std::string FractionCell(const plot::CellMetric* m) {
  if (!m || m->n == 0 || !std::isfinite(m->any_fraction)) return "-";
  return Fixed(m->any_fraction, 3) + " [" + Fixed(m->any_low, 3) + ", " + Fixed(m->any_high, 3) +
         "]";
}

// The tables of summary.md, as HTML.
std::string SummaryTables(const plot::SweepData& d) {
  const size_t n_points = d.n_points();
  const size_t n_algorithms = d.algorithms.size();
  auto header = [&](const std::string& first) {
    std::string h = "<table class=\"mrcov summary\">\n<tr><th>" + Escape(first) + "</th>";
    for (size_t p = 0; p < n_points; ++p) {
      for (size_t a = 0; a < n_algorithms; ++a) {
        const std::string label =
            d.axes.empty() ? d.algorithms[a] : d.point_labels[p] + " " + d.algorithms[a];
        h += "<th>" + Escape(label) + "</th>";
      }
    }
    return h + "</tr>\n";
  };
  std::string out = "<p>" + std::to_string(d.seed_count) +
                    " seeds per column. Means ± 95% confidence half-widths (Student t); "
                    "fractions with 95% exact (Clopper-Pearson) intervals.</p>\n";
  std::vector<engine::CollisionRow> rows =
      engine::CollisionRows(d.cells.empty() ? 0 : d.cells[0].n_robots, d.robot_metrics);
  rows.push_back({"Total", "total", "total_collisions", -1});  // the robots first, the total last
  auto robot_table = [&](const std::string& title, const std::vector<engine::CollisionRow>& shown,
                         auto cell) {
    out += "<h3>" + Escape(title) + "</h3>\n" + header("Robot");
    for (const engine::CollisionRow& row : shown) {
      out += "<tr><th>" + Escape(row.label) + "</th>";
      for (const plot::SweepCell& c : d.cells) {
        out += "<td>" + Escape(cell(c.Find(row.metric, row.robot))) + "</td>";
      }
      out += "</tr>\n";
    }
    out += "</table>\n";
  };
  robot_table(d.robot_metrics == engine::RobotMetrics::kPerRobot
                  ? "Collisions per robot (iterations in contact with an obstacle)"
                  : "Collisions over the robots of a run (iterations in contact with an obstacle)",
              rows, [](const plot::CellMetric* m) { return MeanCell(m, 2); });
  // Over robots a fraction of runs for the total alone: the runs where any robot collided.
  robot_table("Runs with at least one collision (fraction)",
              d.robot_metrics == engine::RobotMetrics::kPerRobot
                  ? rows
                  : std::vector<engine::CollisionRow>{rows.back()},
              FractionCell);
  out += "<h3>Run metrics</h3>\n" + header("Metric");
  const struct {
    const char* label;
    const char* name;
    int decimals;
  } run_rows[] = {{"collision events (total)", "total_events", 2},
                  {"robots in collision", "robots_in_collision", 2},
                  {"min separation to an obstacle (surface gap)", "min_separation", 3},
                  {"path length (all robots)", "path_length", 1},
                  {"final position error", "final_position_error", 4},
                  {"final objective H", "final_objective", 4},
                  {"coverage complete (fraction)", "coverage_complete", 3},
                  {"completion iteration (complete runs)", "completion_iteration", 1}};
  for (const auto& row : run_rows) {
    out += std::string("<tr><th>") + row.label + "</th>";
    for (const plot::SweepCell& c : d.cells) {
      out += "<td>" + Escape(MeanCell(c.Find(row.name), row.decimals)) + "</td>";
    }
    out += "</tr>\n";
  }
  out += "</table>\n";
  return out;
}

std::string Provenance(const json& s, const plot::SweepData& d) {
  const json& mrcov = s.at("mrcov");
  const json& study = s.at("study");
  const json info = s.value("run_info", json::object());
  const size_t runs = d.n_points() * d.algorithms.size() * static_cast<size_t>(d.seed_count);
  const std::pair<std::string, std::string> rows[] = {
      {"mrcov", Text(mrcov.at("version")) + " (commit " + Text(mrcov.at("commit")) + ")"},
      {"study file", Text(study.at("file"))},
      {"study sha256", Text(study.at("sha256"))},
      {"seeds",
       std::to_string(d.seed_count) + " per column, base seed " + Text(s.at("seeds").at("base"))},
      {"runs", std::to_string(d.n_points()) + " points × " + std::to_string(d.algorithms.size()) +
                   " algorithms × " + std::to_string(d.seed_count) +
                   " seeds = " + std::to_string(runs)},
      {"threads", info.contains("threads") ? Text(info["threads"]) : "-"},
      {"wall time", Fixed(NumberOr(info.value("wall_seconds", json())), 2) + " s"},
      {"host", info.contains("host") ? Text(info["host"]) : "-"},
      {"cpu", info.contains("cpu") ? Text(info["cpu"]) : "-"}};
  std::string out = "<table class=\"mrcov provenance\">\n";
  for (const auto& [key, value] : rows) {
    out += "<tr><th>" + Escape(key) + "</th><td>" + Escape(value) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

constexpr const char* kStudyStyle = R"CSS(<style>
table.provenance td, table.provenance th { text-align: left; }
table.summary th:first-child { text-align: left; }
.mrcov-study-replays { display: flex; flex-wrap: wrap; gap: 16px; }
.mrcov-study-replays section { flex: 0 1 780px; }
.mrcov-study-replays h3 { font-size: 15px; margin: 8px 0 4px; }
</style>
)CSS";

using TraceOf = std::function<engine::Trace(size_t cell, const engine::Model& model)>;

// Runs `read`, turning a JSON error into an InputError naming `file`.
template <typename Read>
auto Guarded(const std::string& file, Read read) {
  try {
    return read();
  } catch (const json::exception& e) {
    throw io::InputError(file + ": expected a complete summary.json written by mrcov sweep (" +
                         e.what() + ")");
  }
}

// One element of summary.json's "results" as plot data, but for its point and algorithm
// (checked once the algorithms are known).
plot::SweepCell CellFromResult(const json& result, size_t r, const std::string& file) {
  plot::SweepCell cell = Guarded(file, [&] {
    plot::SweepCell c;
    c.runs = io::Integer<int64_t>(result.at("runs"));
    for (const json& m : result.at("metrics")) {
      plot::CellMetric metric;
      metric.name = m.at("name").get<std::string>();
      metric.robot = m.at("robot").is_null() ? -1 : io::Integer<int>(m.at("robot")) - 1;
      metric.n = io::Integer<int64_t>(m.at("n"));
      metric.mean = NumberOr(m.at("mean"));
      if (m.at("ci95").is_array()) {
        metric.ci_low = NumberOr(m.at("ci95").at(0));
        metric.ci_high = NumberOr(m.at("ci95").at(1));
      }
      if (m.contains("any_fraction")) {
        metric.any_fraction = NumberOr(m.at("any_fraction"));
        metric.any_low = NumberOr(m.at("any_ci95").at(0));
        metric.any_high = NumberOr(m.at("any_ci95").at(1));
      }
      if (metric.name == "collisions" && metric.robot >= 0) ++c.n_robots;
      c.metrics.push_back(std::move(metric));
    }
    return c;
  });
  if (!result.contains("total_collisions_histogram")) {
    throw io::InputError(file, "results[" + std::to_string(r) + "].total_collisions_histogram",
                         "the histogram of total collisions (written since mrcov draws "
                         "study pages; run the sweep again)",
                         "nothing");
  }
  cell.collision_histogram = io::ParseReferenceCell(result, file).total_collisions_histogram;
  return cell;
}

// summary.json's algorithms as the engine's; InputError on another name.
std::vector<engine::Algorithm> AlgorithmsOf(const plot::SweepData& d, const std::string& file) {
  std::vector<engine::Algorithm> algorithms;
  for (const std::string& name : d.algorithms) {
    engine::Algorithm algorithm{};
    if (!engine::ParseAlgorithm(name, algorithm)) {
      throw io::InputError(file, "algorithms", "\"existing\" or \"modified\"", json(name).dump());
    }
    algorithms.push_back(algorithm);
  }
  return algorithms;
}

// Every point's scenario; InputError on a missing or bad one.
std::vector<engine::Scenario> ScenariosOf(const StudySummary& summary, const std::string& file) {
  std::vector<engine::Scenario> scenarios;
  for (size_t p = 0; p < summary.scenarios.size(); ++p) {
    const std::string path = "points[" + std::to_string(p) + "].scenario";
    if (summary.scenarios[p].empty()) {
      throw io::InputError(file, path, "the point's scenario", "nothing");
    }
    scenarios.push_back(io::ScenarioFromJson(json::parse(summary.scenarios[p]), file, path));
  }
  return scenarios;
}

// figures/<name>.svg and index.html under `folder`, into `files`, drawn from the summary and,
// one (point, algorithm) at a time, the model of the point's scenario and the trace `trace_of`
// gives for it. Deterministic.
void AddStudyPage(const std::string& folder, const StudySummary& summary, const TraceOf& trace_of,
                  io::FileBatch& files) {
  const std::string file = (fs::path(folder) / "summary.json").string();
  const plot::SweepData& d = summary.data;
  const std::vector<engine::Algorithm> algorithms = AlgorithmsOf(d, file);
  const std::vector<engine::Scenario> scenarios = ScenariosOf(summary, file);
  std::ostream& html = files.Open((fs::path(folder) / "index.html").string());
  const std::string description = summary.head.at("study").value("description", std::string());
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
       << Escape("mrcov study: " + d.study) << "</title>\n"
       << plot::PageStyle() << kStudyStyle << "</head>\n<body>\n<h1>"
       << Escape("mrcov study: " + d.study) << "</h1>\n";
  if (!description.empty()) html << "<p class=\"description\">" << Escape(description) << "</p>\n";
  html << "<h2>Provenance</h2>\n" << Provenance(summary.head, d);
  html << "<h2>Summary</h2>\n" << SummaryTables(d);
  html << "<h2>Figures</h2>\n<div class=\"mrcov-figures\">\n";
  plot::DrawSweepFigures(d, [&](const plot::NamedFigure& figure) {
    files.Write((fs::path(folder) / "figures" / (figure.name + ".svg")).string(), figure.svg);
    html << "<figure class=\"mrcov-figure\" data-figure=\"" << figure.name << "\">\n"
         << figure.svg << "<figcaption>" << Escape(figure.caption) << "</figcaption>\n</figure>\n";
  });
  html << "</div>\n<h2>Representative runs</h2>\n<p>Seed index 0 of every grid point and "
          "algorithm, replayed: play/pause and the time slider under each.</p>\n"
          "<div class=\"mrcov-study-replays\">\n";
  // Each model is compiled like the one before, whose samples it shares when it can.
  std::optional<engine::Model> previous;
  for (size_t c = 0; c < d.cells.size(); ++c) {
    const plot::SweepCell& cell = d.cells[c];
    const std::string& algorithm = d.algorithms[cell.algorithm];
    engine::Model model = engine::Compile(scenarios[cell.point], algorithms[cell.algorithm],
                                          previous ? &*previous : nullptr);
    const engine::Trace trace = trace_of(c, model);
    html << "<section class=\"mrcov-study-replay\">\n<h3>"
         << Escape(d.point_labels[cell.point] + ", " + algorithm + ", seed index 0") << "</h3>\n"
         << plot::ReplayFragment(model, trace,
                                 "point" + std::to_string(cell.point) + "-" + algorithm,
                                 ReplayFrames(model))
         << "</section>\n";
    previous = std::move(model);
  }
  html << "</div>\n" << plot::ReplayAssets() << "</body>\n</html>\n";
}

}  // namespace

std::string ReplayFileName(size_t point, const std::string& algorithm) {
  return "replays/point" + std::to_string(point) + "_" + algorithm + ".csv";
}

StudySummary ReadStudySummary(const std::string& file) {
  // The results and scenarios, the bulk of the file, are turned into plot data and text as they
  // are parsed; the rest stays JSON.
  StudySummary summary;
  std::vector<std::string> labels;
  json points = json::array();
  std::vector<plot::SweepCell> cells;
  std::vector<std::pair<size_t, std::string>> declared;  // (point, algorithm) of each result
  summary.head = io::ParseJsonFileStreamed(
      file, {"points", "results"}, [&](const std::string& key, size_t index, const json& element) {
        if (key == "points") {
          labels.push_back(io::ParseReferenceLabel(element, file));
          json point = json::object();
          for (const auto& [name, value] : element.items()) {
            if (name == "scenario") continue;
            point[name] = value;
          }
          points.push_back(std::move(point));
          summary.scenarios.push_back(element.contains("scenario") ? element["scenario"].dump()
                                                                   : std::string());
          return;
        }
        cells.push_back(CellFromResult(element, index, file));
        declared.emplace_back(Guarded(file, [&] {
          return std::make_pair(io::Integer<size_t>(element.at("point")),
                                element.at("algorithm").get<std::string>());
        }));
      });
  const io::Reference reference = io::ParseReferenceHead(summary.head, file);
  summary.head["points"] = std::move(points);
  plot::SweepData& d = summary.data;
  Guarded(file, [&] {
    d.study = summary.head.at("study").at("name").get<std::string>();
    d.axes = summary.head.at("study").at("axes").get<std::vector<std::string>>();
    const std::string robot_metrics =
        summary.head.at("study").value("robot_metrics", std::string("per_robot"));
    if (robot_metrics != "per_robot" && robot_metrics != "over_robots") {
      throw io::InputError(file, "study.robot_metrics", "\"per_robot\" or \"over_robots\"",
                           "\"" + robot_metrics + "\"");
    }
    if (robot_metrics == "over_robots") d.robot_metrics = engine::RobotMetrics::kOverRobots;
    d.seed_count = reference.seed_count;
    d.algorithms = reference.algorithms;
    d.point_labels = std::move(labels);
    const json& points_read = summary.head.at("points");
    for (size_t p = 0; p < points_read.size(); ++p) {
      std::vector<std::string> values;
      for (const std::string& axis : d.axes)
        values.push_back(points_read[p].at("values").at(axis).dump());
      d.axis_values.push_back(std::move(values));
    }
  });
  if (cells.size() != d.n_points() * d.algorithms.size()) {
    throw io::InputError(
        file, "results",
        std::to_string(d.n_points() * d.algorithms.size()) + " results (points x algorithms)",
        std::to_string(cells.size()));
  }
  for (size_t r = 0; r < cells.size(); ++r) {
    plot::SweepCell& cell = cells[r];
    cell.point = r / d.algorithms.size();
    cell.algorithm = r % d.algorithms.size();
    if (declared[r].first != cell.point || declared[r].second != d.algorithms[cell.algorithm]) {
      throw io::InputError(file, "results[" + std::to_string(r) + "]",
                           "point " + std::to_string(cell.point) + " " +
                               d.algorithms[cell.algorithm] + " (point-major order)",
                           "another cell");
    }
  }
  d.cells = std::move(cells);
  return summary;
}

std::string WriteStudyPage(const std::string& folder, const engine::Study& study,
                           const std::vector<engine::Model>& models) {
  // The page is drawn from summary.json as written, exactly as `mrcov plot <folder>` draws it.
  const StudySummary summary = ReadStudySummary((fs::path(folder) / "summary.json").string());
  const size_t n_algorithms = study.algorithms.size();
  io::FileBatch files;
  AddStudyPage(
      folder, summary,
      [&](size_t c, const engine::Model&) {
        const size_t p = c / n_algorithms;
        const size_t a = c % n_algorithms;
        engine::Trace trace;
        engine::Run(models[c], engine::RunSeedOf(study, {p, a, 0}), &trace);
        // The run's nominal path is of no further use; kept, every model would hold one.
        if (models[c].nominal_path) models[c].nominal_path->Release();
        const std::string name = ReplayFileName(p, engine::AlgorithmName(study.algorithms[a]));
        const std::string csv = io::TraceToCsv(trace);
        files.Write((fs::path(folder) / name).string(), csv);
        // Read back, so the page holds what replays/ holds, to the last bit.
        return io::TraceFromCsv(csv, name);
      },
      files);
  files.Commit();
  return (fs::path(folder) / "index.html").string();
}

std::vector<std::string> RedrawStudyPage(const std::string& folder) {
  const std::string summary_file = (fs::path(folder) / "summary.json").string();
  std::error_code error;
  if (!fs::exists(summary_file, error)) {
    throw io::InputError(summary_file +
                         ": not found: expected a trace CSV file (from mrcov run --trace) or a "
                         "sweep's folder with the summary.json of a complete sweep, found the "
                         "directory \"" +
                         folder + "\" without one");
  }
  const StudySummary summary = ReadStudySummary(summary_file);
  const std::vector<std::string>& algorithms = summary.data.algorithms;
  io::FileBatch files;
  AddStudyPage(
      folder, summary,
      [&](size_t c, const engine::Model& model) {
        const size_t p = c / algorithms.size();
        const std::string path =
            (fs::path(folder) / ReplayFileName(p, algorithms[c % algorithms.size()])).string();
        if (!fs::exists(path, error)) {
          throw io::InputError(path + ": not found: expected the representative run of point " +
                               std::to_string(p) + " " + algorithms[c % algorithms.size()] +
                               " (written by mrcov sweep)");
        }
        engine::Trace trace = io::TraceFromCsv(io::ReadFile(path, io::kMaxLargeInputBytes), path);
        if (trace.n_robots != model.n_robots || trace.n_obstacles != model.n_obstacles) {
          throw io::InputError(path + ": expected " + std::to_string(model.n_robots) +
                               " robots and " + std::to_string(model.n_obstacles) +
                               " obstacles, as in " + summary_file + ", found " +
                               std::to_string(trace.n_robots) + " robots and " +
                               std::to_string(trace.n_obstacles) + " obstacles");
        }
        return trace;
      },
      files);
  files.Commit();
  return files.paths();
}

}  // namespace mrcov::cli
