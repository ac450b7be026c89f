#include "engine/cli/study_page.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/reference_json.h"
#include "engine/io/scenario_json.h"
#include "engine/io/trace_csv.h"
#include "engine/plot/replay.h"
#include "engine/plot/svg.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A replay of a long run shows at most this many frames (the page holds one per column).
constexpr int kReplayFrames = 501;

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
  auto robot_table = [&](const std::string& title, auto cell) {
    out += "<h3>" + Escape(title) + "</h3>\n" + header("Robot");
    const int n_robots = d.cells.empty() ? 0 : d.cells[0].n_robots;
    for (int i = 0; i <= n_robots; ++i) {
      const int robot = i < n_robots ? i : -1;  // robots first, the total last
      out += "<tr><th>" +
             (robot < 0 ? std::string("Total") : "Robot " + std::to_string(robot + 1)) + "</th>";
      for (const plot::SweepCell& c : d.cells) {
        out += "<td>" +
               Escape(cell(robot < 0 ? c.Find("total_collisions") : c.Find("collisions", robot))) +
               "</td>";
      }
      out += "</tr>\n";
    }
    out += "</table>\n";
  };
  robot_table("Collisions per robot (iterations in contact with an obstacle)",
              [](const plot::CellMetric* m) { return MeanCell(m, 2); });
  robot_table("Runs with at least one collision (fraction)", FractionCell);
  out += "<h3>Run metrics</h3>\n" + header("Metric");
  const struct {
    const char* label;
    const char* name;
    int decimals;
  } rows[] = {{"collision events (total)", "total_events", 2},
              {"robots in collision", "robots_in_collision", 2},
              {"min separation to an obstacle (surface gap)", "min_separation", 3},
              {"path length (all robots)", "path_length", 1},
              {"final position error", "final_position_error", 4},
              {"final objective H", "final_objective", 4},
              {"coverage complete (fraction)", "coverage_complete", 3},
              {"completion iteration (complete runs)", "completion_iteration", 1}};
  for (const auto& row : rows) {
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

}  // namespace

std::string ReplayFileName(size_t point, const std::string& algorithm) {
  return "replays/point" + std::to_string(point) + "_" + algorithm + ".csv";
}

plot::SweepData SweepDataFromSummary(const json& summary, const std::string& file) {
  // Checks completeness and the shape of every result, and reads the histograms.
  const io::Reference reference = io::ParseReference(summary, file);
  plot::SweepData d;
  try {
    d.study = summary.at("study").at("name").get<std::string>();
    d.axes = summary.at("study").at("axes").get<std::vector<std::string>>();
    d.seed_count = reference.seed_count;
    d.algorithms = reference.algorithms;
    d.point_labels = reference.point_labels;
    const json& points = summary.at("points");
    for (size_t p = 0; p < points.size(); ++p) {
      std::vector<std::string> values;
      for (const std::string& axis : d.axes)
        values.push_back(points[p].at("values").at(axis).dump());
      d.axis_values.push_back(std::move(values));
    }
    const json& results = summary.at("results");
    if (results.size() != d.n_points() * d.algorithms.size()) {
      throw io::InputError(
          file, "results",
          std::to_string(d.n_points() * d.algorithms.size()) + " results (points x algorithms)",
          std::to_string(results.size()));
    }
    for (size_t r = 0; r < results.size(); ++r) {
      const json& result = results[r];
      plot::SweepCell cell;
      cell.point = r / d.algorithms.size();
      cell.algorithm = r % d.algorithms.size();
      if (result.at("point").get<size_t>() != cell.point ||
          result.at("algorithm").get<std::string>() != d.algorithms[cell.algorithm]) {
        throw io::InputError(file, "results[" + std::to_string(r) + "]",
                             "point " + std::to_string(cell.point) + " " +
                                 d.algorithms[cell.algorithm] + " (point-major order)",
                             "another cell");
      }
      cell.runs = result.at("runs").get<int64_t>();
      for (const json& m : result.at("metrics")) {
        plot::CellMetric metric;
        metric.name = m.at("name").get<std::string>();
        metric.robot = m.at("robot").is_null() ? -1 : m.at("robot").get<int>() - 1;
        metric.n = m.at("n").get<int64_t>();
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
        if (metric.name == "collisions" && metric.robot >= 0) ++cell.n_robots;
        cell.metrics.push_back(std::move(metric));
      }
      if (!result.contains("total_collisions_histogram")) {
        throw io::InputError(file, "results[" + std::to_string(r) + "].total_collisions_histogram",
                             "the histogram of total collisions (written since mrcov draws "
                             "study pages; run the sweep again)",
                             "nothing");
      }
      cell.collision_histogram = reference.cells[r].total_collisions_histogram;
      d.cells.push_back(std::move(cell));
    }
  } catch (const json::exception& e) {
    throw io::InputError(file + ": expected a complete summary.json written by mrcov sweep (" +
                         e.what() + ")");
  }
  return d;
}

StudyRuns ModelsFromSummary(const json& summary, const std::string& file) {
  StudyRuns runs;
  const json& points = summary.at("points");
  const json& algorithms = summary.at("algorithms");
  for (size_t p = 0; p < points.size(); ++p) {
    const std::string path = "points[" + std::to_string(p) + "].scenario";
    if (!points[p].contains("scenario")) {
      throw io::InputError(file, path, "the point's scenario", "nothing");
    }
    const engine::Scenario scenario = io::ScenarioFromJson(points[p]["scenario"], file, path);
    for (const json& name : algorithms) {
      engine::Algorithm algorithm{};
      if (!name.is_string() || !engine::ParseAlgorithm(name.get<std::string>(), algorithm)) {
        throw io::InputError(file, "algorithms", "\"existing\" or \"modified\"", name.dump());
      }
      runs.models.push_back(engine::Compile(scenario, algorithm));
    }
  }
  return runs;
}

FileList StudyPageFiles(const std::string& folder, const json& summary, const StudyRuns& runs) {
  const std::string file = (fs::path(folder) / "summary.json").string();
  const plot::SweepData d = SweepDataFromSummary(summary, file);
  const std::vector<plot::NamedFigure> figures = plot::SweepFigures(d);
  FileList files;
  for (const plot::NamedFigure& figure : figures) {
    files.emplace_back((fs::path(folder) / "figures" / (figure.name + ".svg")).string(),
                       figure.svg);
  }
  const std::string description = summary.at("study").value("description", std::string());
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      Escape("mrcov study: " + d.study) + "</title>\n" + plot::PageStyle() + kStudyStyle +
      "</head>\n<body>\n<h1>" + Escape("mrcov study: " + d.study) + "</h1>\n";
  if (!description.empty()) html += "<p class=\"description\">" + Escape(description) + "</p>\n";
  html += "<h2>Provenance</h2>\n" + Provenance(summary, d);
  html += "<h2>Summary</h2>\n" + SummaryTables(d);
  html += "<h2>Figures</h2>\n<div class=\"mrcov-figures\">\n";
  for (const plot::NamedFigure& figure : figures) {
    html += "<figure class=\"mrcov-figure\" data-figure=\"" + figure.name + "\">\n" + figure.svg +
            "<figcaption>" + Escape(figure.caption) + "</figcaption>\n</figure>\n";
  }
  html +=
      "</div>\n<h2>Representative runs</h2>\n<p>Seed index 0 of every grid point and "
      "algorithm, replayed: play/pause and the time slider under each.</p>\n"
      "<div class=\"mrcov-study-replays\">\n";
  for (size_t c = 0; c < d.cells.size(); ++c) {
    const plot::SweepCell& cell = d.cells[c];
    const std::string& algorithm = d.algorithms[cell.algorithm];
    html += "<section class=\"mrcov-study-replay\">\n<h3>" +
            Escape(d.point_labels[cell.point] + ", " + algorithm + ", seed index 0") + "</h3>\n" +
            plot::ReplayFragment(runs.models[c], runs.traces[c],
                                 "point" + std::to_string(cell.point) + "-" + algorithm,
                                 kReplayFrames) +
            "</section>\n";
  }
  html += "</div>\n" + plot::ReplayAssets() + "</body>\n</html>\n";
  files.emplace_back((fs::path(folder) / "index.html").string(), std::move(html));
  return files;
}

std::string WriteStudyPage(const std::string& folder, const engine::Study& study,
                           const std::vector<engine::Model>& models) {
  const std::string summary_file = (fs::path(folder) / "summary.json").string();
  // The page is drawn from summary.json as written, exactly as `mrcov plot <folder>` draws it.
  const json summary = io::ParseJson(io::ReadFile(summary_file), summary_file);
  StudyRuns runs = ModelsFromSummary(summary, summary_file);
  FileList files;
  for (size_t p = 0; p < study.points.size(); ++p) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      const size_t c = p * study.algorithms.size() + a;
      engine::Trace trace;
      engine::Run(models[c], engine::RunSeedOf(study, {p, a, 0}), &trace);
      const std::string name = ReplayFileName(p, engine::AlgorithmName(study.algorithms[a]));
      std::string csv = io::TraceToCsv(trace);
      // Read back, so the page holds what replays/ holds, to the last bit.
      runs.traces.push_back(io::TraceFromCsv(csv, name));
      files.emplace_back((fs::path(folder) / name).string(), std::move(csv));
    }
  }
  for (auto& file : StudyPageFiles(folder, summary, runs)) files.push_back(std::move(file));
  io::WriteFilesAtomically(files);
  return (fs::path(folder) / "index.html").string();
}

FileList RedrawStudyPage(const std::string& folder) {
  const std::string summary_file = (fs::path(folder) / "summary.json").string();
  std::error_code error;
  if (!fs::exists(summary_file, error)) {
    throw io::InputError(summary_file +
                         ": not found: expected a trace CSV file (from mrcov run --trace) or a "
                         "sweep's folder with the summary.json of a complete sweep, found the "
                         "directory \"" +
                         folder + "\" without one");
  }
  const json summary = io::ParseJson(io::ReadFile(summary_file), summary_file);
  SweepDataFromSummary(summary, summary_file);  // refuses an incomplete summary first
  StudyRuns runs = ModelsFromSummary(summary, summary_file);
  const std::vector<std::string> algorithms = summary.at("algorithms");
  for (size_t c = 0; c < runs.models.size(); ++c) {
    const size_t p = c / algorithms.size();
    const std::string path =
        (fs::path(folder) / ReplayFileName(p, algorithms[c % algorithms.size()])).string();
    if (!fs::exists(path, error)) {
      throw io::InputError(path + ": not found: expected the representative run of point " +
                           std::to_string(p) + " " + algorithms[c % algorithms.size()] +
                           " (written by mrcov sweep)");
    }
    engine::Trace trace = io::TraceFromCsv(io::ReadFile(path), path);
    if (trace.n_robots != runs.models[c].n_robots ||
        trace.n_obstacles != runs.models[c].n_obstacles) {
      throw io::InputError(path + ": expected " + std::to_string(runs.models[c].n_robots) +
                           " robots and " + std::to_string(runs.models[c].n_obstacles) +
                           " obstacles, as in " + summary_file + ", found " +
                           std::to_string(trace.n_robots) + " robots and " +
                           std::to_string(trace.n_obstacles) + " obstacles");
    }
    runs.traces.push_back(std::move(trace));
  }
  FileList files = StudyPageFiles(folder, summary, runs);
  io::WriteFilesAtomically(files);
  return files;
}

}  // namespace mrcov::cli
