#include "engine/io/sweep_output.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/collision_rows.h"
#include "engine/greater_test.h"
#include "engine/hypothesis.h"
#include "engine/io/files.h"
#include "engine/io/provenance.h"
#include "engine/io/reference_json.h"
#include "engine/io/runs_csv.h"
#include "engine/io/scenario_json.h"

namespace mrcov::io {
namespace {

constexpr double kConfidence = 0.95;

// The last component of a path: "obstacles[0].aggressiveness" -> "aggressiveness".
std::string ShortName(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

nlohmann::json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

std::string ColumnLabel(const SweepReport& r, size_t point, size_t algorithm) {
  const std::string name = engine::AlgorithmName(r.study.algorithms[algorithm]);
  return r.study.axes.empty() ? name : PointLabel(r.study, point) + " " + name;
}

const engine::Aggregate& Cell(const SweepReport& r, size_t point, size_t algorithm) {
  return r.cells[point * r.study.algorithms.size() + algorithm];
}

}  // namespace

std::string PointLabel(const engine::Study& study, size_t point) {
  if (study.axes.empty()) return "reference";
  std::string label;
  for (size_t a = 0; a < study.axes.size(); ++a) {
    label += (a ? " " : "") + ShortName(study.axes[a]) + "=" + study.points[point].axis_values[a];
  }
  return label;
}

std::string ComparisonSideLabel(const std::string& point_label, const std::string& algorithm,
                                int robot) {
  return point_label + " " + algorithm +
         (robot >= 0 ? " robot " + std::to_string(robot + 1) : std::string());
}

RunsWriter::RunsWriter(const std::string& folder, const engine::Study& study)
    : folder_(folder), csv_(study) {
  std::filesystem::create_directories(folder);
  runs_.open(folder + "/runs.csv.partial", std::ios::trunc);
  if (!runs_) Fail(folder + "/runs.csv.partial: cannot be written");
  timing_.open(folder + "/timing.csv.partial", std::ios::trunc);
  if (!timing_) Fail(folder + "/timing.csv.partial: cannot be written");
  Put(runs_, runs_hash_, csv_.Header());
  Put(timing_, timing_hash_, RunsCsv::TimingHeader());
}

void RunsWriter::Write(const engine::JobResult& r) {
  const std::string runs_row = csv_.Row(r);
  const std::string timing_row = csv_.TimingRow(r);
  Put(runs_, runs_hash_, runs_row);
  Put(timing_, timing_hash_, timing_row);
  if (journal_) journal_->Append(runs_row, timing_row);
}

void RunsWriter::Fail(const std::string& what) {
  const int error = errno;
  Discard();
  throw std::runtime_error(what + (error ? std::string(": ") + std::strerror(error) : ""));
}

void RunsWriter::Put(std::ofstream& out, Sha256& hash, const std::string& text) {
  errno = 0;
  out << text;
  hash.Add(text);
  if (!out)
    Fail(folder_ + (&out == &runs_ ? "/runs.csv" : "/timing.csv") + ".partial: write failed");
}

void RunsWriter::Finish() {
  for (std::ofstream* out : {&runs_, &timing_}) {
    errno = 0;
    out->close();
    if (!*out)
      Fail(folder_ + (out == &runs_ ? "/runs.csv" : "/timing.csv") + ".partial: write failed");
  }
  std::filesystem::rename(folder_ + "/runs.csv.partial", folder_ + "/runs.csv");
  std::filesystem::rename(folder_ + "/timing.csv.partial", folder_ + "/timing.csv");
}

void RunsWriter::Discard() {
  runs_.close();
  timing_.close();
  std::error_code error;
  std::filesystem::remove(folder_ + "/runs.csv.partial", error);
  std::filesystem::remove(folder_ + "/timing.csv.partial", error);
}

namespace {

nlohmann::json HistogramJson(const engine::Histogram& histogram) {
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& [value, count] : histogram) bins.push_back({value, count});
  return bins;
}

// summary.json's "points"[p].
nlohmann::json PointJson(const engine::Study& study, size_t p) {
  nlohmann::json values = nlohmann::json::object();
  for (size_t a = 0; a < study.axes.size(); ++a) {
    values[study.axes[a]] = nlohmann::json::parse(study.points[p].axis_values[a]);
  }
  return {{"index", p},
          {"label", PointLabel(study, p)},
          {"values", values},
          {"scenario", ScenarioToJson(study.points[p].scenario)}};
}

// summary.json's "results" entry of (point, algorithm).
nlohmann::json ResultJson(const SweepReport& r, size_t p, size_t a) {
  const engine::Aggregate& cell = Cell(r, p, a);
  nlohmann::json metrics = nlohmann::json::array();
  for (const engine::MetricStats& m : cell.metrics()) {
    const engine::RunningStats& s = m.stats;
    const bool any = s.count() > 0;
    const engine::Interval ci = engine::MeanInterval(s, kConfidence);
    nlohmann::json entry = {
        {"name", m.name},
        {"robot", m.robot >= 0 ? nlohmann::json(m.robot + 1) : nlohmann::json()},
        {"n", s.count()},
        {"mean", any ? NumberOrNull(s.mean()) : nlohmann::json()},
        {"sd", any ? NumberOrNull(s.standard_deviation()) : nlohmann::json()},
        {"ci95", any ? nlohmann::json::array({NumberOrNull(ci.low), NumberOrNull(ci.high)})
                     : nlohmann::json()},
        {"min", any ? NumberOrNull(s.min()) : nlohmann::json()},
        {"max", any ? NumberOrNull(s.max()) : nlohmann::json()}};
    if (m.counts) {
      const engine::Interval f = engine::ClopperPearson(s.nonzero(), s.count(), kConfidence);
      entry["any_fraction"] = any ? s.nonzero() / static_cast<double>(s.count()) : 0.0;
      entry["any_ci95"] = {f.low, f.high};
      entry["histogram"] = HistogramJson(engine::HistogramOf(m.histogram));
    }
    metrics.push_back(entry);
  }
  return {{"point", p},
          {"algorithm", engine::AlgorithmName(r.study.algorithms[a])},
          {"runs", cell.runs()},
          {"metrics", metrics},
          {"total_collisions_histogram",
           HistogramJson(engine::HistogramOf(cell.total_collisions_histogram()))}};
}

nlohmann::json SideJson(const engine::Study& study, const engine::ComparisonSide& side) {
  return {{"point", side.point},
          {"label", PointLabel(study, side.point)},
          {"algorithm", engine::AlgorithmName(study.algorithms[side.algorithm])},
          {"robot", side.robot >= 0 ? nlohmann::json(side.robot + 1) : nlohmann::json()}};
}

// summary.json's "comparisons": each declared comparison with its per-seed differences.
nlohmann::json ComparisonsJson(const SweepReport& r) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t c = 0; c < r.comparisons.size() && c < r.study.comparisons.size(); ++c) {
    const engine::Comparison& declared = r.study.comparisons[c];
    const engine::ComparisonResult& result = r.comparisons[c];
    const engine::RunningStats& d = result.difference;
    nlohmann::json entry = {
        {"metric", declared.metric},
        {"a", SideJson(r.study, declared.a)},
        {"b", SideJson(r.study, declared.b)},
        {"paired", result.paired},
        {"pairs", result.pairs},
        {"difference",
         {{"mean", d.count() ? NumberOrNull(d.mean()) : nlohmann::json()},
          {"sd", d.count() ? NumberOrNull(d.standard_deviation()) : nlohmann::json()},
          {"positive", result.positive},
          {"negative", result.negative},
          {"zero", result.pairs - result.positive - result.negative}}}};
    if (engine::FindMetric(declared.metric, declared.a.robot >= 0)->counts) {
      entry["difference_histogram"] = HistogramJson(result.differences);
      entry["any"] = {{"a_only", result.a_only},
                      {"b_only", result.b_only},
                      {"both", result.both},
                      {"neither", result.neither}};
    }
    list.push_back(entry);
  }
  return list;
}

// summary.json with "points" and "results" left empty.
nlohmann::json SummaryHead(const SweepReport& r) {
  const engine::Study& study = r.study;
  nlohmann::json j;
  j["complete"] = true;
  j["mrcov"] = {{"version", MrcovVersion()}, {"commit", GitCommit()}};
  j["study"] = {{"name", study.name},
                {"description", study.description},
                {"file", study.file},
                {"sha256", study.file_sha256},
                {"axes", study.axes}};
  // Absent when each robot's values are kept, as before the choice existed.
  if (study.robot_metrics == engine::RobotMetrics::kOverRobots) {
    j["study"]["robot_metrics"] = "over_robots";
  }
  j["seeds"] = {{"count", study.seed_count},
                {"base", study.base_seed},
                {"streams", engine::StreamsName(study.streams)}};
  j["comparisons"] = ComparisonsJson(r);
  j["confidence"] = kConfidence;
  j["algorithms"] = nlohmann::json::array();
  for (engine::Algorithm a : study.algorithms) j["algorithms"].push_back(engine::AlgorithmName(a));
  j["points"] = nlohmann::json::array();
  j["results"] = nlohmann::json::array();
  // Everything below depends on the machine and the schedule, not on the results.
  double compute_total = 0.0;
  for (const engine::Aggregate& cell : r.cells) {
    compute_total += cell.compute_seconds().mean() * static_cast<double>(cell.runs());
  }
  // Decision time per cell: the avoidance stage's wall time per robot-step, mean over runs.
  nlohmann::json decision = nlohmann::json::array();
  for (size_t p = 0; p < study.points.size(); ++p) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      const engine::RunningStats& s = Cell(r, p, a).decision_seconds();
      const engine::Interval ci = engine::MeanInterval(s, kConfidence);
      decision.push_back({{"point", p},
                          {"algorithm", engine::AlgorithmName(study.algorithms[a])},
                          {"mean", s.count() > 0 ? nlohmann::json(s.mean()) : nlohmann::json()},
                          {"ci_half_width", s.count() > 1 ? nlohmann::json(0.5 * (ci.high - ci.low))
                                                          : nlohmann::json()}});
    }
  }
  j["run_info"] = {
      {"threads", r.info.threads},
      {"wall_seconds", r.info.wall_seconds},
      {"runs", r.info.runs},
      {"runs_per_second", r.info.wall_seconds > 0 ? r.info.runs / r.info.wall_seconds : 0.0},
      {"peak_resident_bytes", r.info.peak_resident_bytes},
      {"shards", r.info.shards},
      {"compute_seconds_total", compute_total},
      {"decision_seconds_per_robot_step", decision},
      {"host", HostName()},
      {"cpu", CpuModel()}};
  return j;
}

// `value`.dump(2) as it reads `depth` levels down a larger dump(2): every line after the first
// indented by 2 * depth more (dump() escapes newlines in strings: each '\n' is a line break).
std::string DumpAt(const nlohmann::json& value, int depth) {
  const std::string text = value.dump(2);
  const std::string indent(static_cast<size_t>(2 * depth), ' ');
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    out += c;
    if (c == '\n') out += indent;
  }
  return out;
}

// The value of a top-level key that is an array of `count` elements, as dump(2) writes it, each
// element made and dropped in turn.
template <typename Element>
void WriteArray(std::ostream& out, size_t count, Element element) {
  if (count == 0) {
    out << "[]";
    return;
  }
  out << "[\n";
  for (size_t e = 0; e < count; ++e) {
    out << "    " << DumpAt(element(e), 2) << (e + 1 < count ? ",\n" : "\n");
  }
  out << "  ]";
}

std::string SideLabel(const engine::Study& study, const engine::ComparisonSide& side) {
  return ComparisonSideLabel(PointLabel(study, side.point),
                             engine::AlgorithmName(study.algorithms[side.algorithm]), side.robot);
}

// The declared comparisons with the one-sided test of "a > b" that fits them: on the per-seed
// differences when paired, on the two samples otherwise (docs/statistics.md).
std::string ComparisonsMarkdown(const SweepReport& r) {
  if (r.comparisons.empty()) return "";
  std::string out =
      "\n## Comparisons (a - b)\n\n| metric | a | b | pairs | mean difference | test of a > b "
      "| p |\n|---|---|---|---:|---:|---|---:|\n";
  for (size_t c = 0; c < r.comparisons.size() && c < r.study.comparisons.size(); ++c) {
    const engine::Comparison& declared = r.study.comparisons[c];
    const engine::ComparisonResult& result = r.comparisons[c];
    const bool counts = engine::FindMetric(declared.metric, declared.a.robot >= 0)->counts;
    // The sides' samples are read only by the unpaired tests: a paired comparison's cell need
    // not record the metric (one that does not apply there leaves no pairs).
    static const engine::MetricStats kUnread;
    auto side = [&](const engine::ComparisonSide& at) -> const engine::MetricStats& {
      return result.paired ? kUnread
                           : *Cell(r, at.point, at.algorithm).Find(declared.metric, at.robot);
    };
    const engine::MetricStats& a = side(declared.a);
    const engine::MetricStats& b = side(declared.b);
    const engine::GreaterTestResult tested =
        engine::TestGreater({.paired = result.paired,
                             .counts = counts,
                             .differences = result.differences,
                             .difference = SummaryOf(result.difference),
                             .a_histogram = engine::HistogramOf(a.histogram),
                             .a_summary = SummaryOf(a.stats),
                             .b_histogram = engine::HistogramOf(b.histogram),
                             .b_summary = SummaryOf(b.stats)});
    out += "| " + declared.metric + " | " + SideLabel(r.study, declared.a) + " | " +
           SideLabel(r.study, declared.b) + " | " + std::to_string(result.pairs) + " | " +
           (result.pairs ? Fixed(result.difference.mean(), 4) : std::string("-")) + " | " +
           engine::GreaterTestName(tested.kind) + " | " + engine::FormatPValue(tested.p) + " |\n";
  }
  return out;
}

}  // namespace

nlohmann::json SummaryJson(const SweepReport& r) {
  nlohmann::json j = SummaryHead(r);
  for (size_t p = 0; p < r.study.points.size(); ++p) j["points"].push_back(PointJson(r.study, p));
  for (size_t p = 0; p < r.study.points.size(); ++p) {
    for (size_t a = 0; a < r.study.algorithms.size(); ++a) {
      j["results"].push_back(ResultJson(r, p, a));
    }
  }
  return j;
}

void WriteSummaryJson(std::ostream& out, const SweepReport& r) {
  // The keys in dump()'s (sorted) order; "points" and "results" element by element.
  const nlohmann::json head = SummaryHead(r);
  const size_t n_algorithms = r.study.algorithms.size();
  out << "{\n";
  size_t k = 0;
  for (const auto& [key, value] : head.items()) {
    out << "  " << nlohmann::json(key).dump() << ": ";
    if (key == "points") {
      WriteArray(out, r.study.points.size(), [&](size_t p) { return PointJson(r.study, p); });
    } else if (key == "results") {
      WriteArray(out, r.study.points.size() * n_algorithms,
                 [&](size_t c) { return ResultJson(r, c / n_algorithms, c % n_algorithms); });
    } else {
      out << DumpAt(value, 1);
    }
    out << (++k < head.size() ? ",\n" : "\n");
  }
  out << "}\n";
}

void WriteSummaryCsv(std::ostream& stream, const SweepReport& r) {
  stream << "point,label,algorithm,metric,robot,n,mean,sd,ci_low,ci_high,min,max,any_fraction,"
            "any_ci_low,any_ci_high\n";
  std::string out;  // one (point, algorithm) at a time
  for (size_t p = 0; p < r.study.points.size(); ++p) {
    for (size_t a = 0; a < r.study.algorithms.size(); ++a) {
      out.clear();
      for (const engine::MetricStats& m : Cell(r, p, a).metrics()) {
        const engine::RunningStats& s = m.stats;
        const engine::Interval ci = engine::MeanInterval(s, kConfidence);
        const bool any = s.count() > 0;
        auto value = [&](double v) { return any ? FormatDouble(v) : std::string(); };
        out += std::to_string(p) + "," + CsvField(PointLabel(r.study, p)) + "," +
               engine::AlgorithmName(r.study.algorithms[a]) + "," + m.name + "," +
               (m.robot >= 0 ? std::to_string(m.robot + 1) : std::string("total")) + "," +
               std::to_string(s.count()) + "," + value(s.mean()) + "," +
               value(s.standard_deviation()) + "," + value(ci.low) + "," + value(ci.high) + "," +
               value(s.min()) + "," + value(s.max());
        if (m.counts && any) {
          const engine::Interval f = engine::ClopperPearson(s.nonzero(), s.count(), kConfidence);
          out += "," + FormatDouble(s.nonzero() / static_cast<double>(s.count())) + "," +
                 FormatDouble(f.low) + "," + FormatDouble(f.high);
        } else {
          out += ",,,";
        }
        out += "\n";
      }
      stream << out;
    }
  }
}

std::string SummaryMarkdown(const SweepReport& r) {
  const engine::Study& study = r.study;
  const size_t n_points = study.points.size();
  const size_t n_algorithms = study.algorithms.size();
  std::string out = "# " + study.name + "\n\n";
  if (!study.description.empty()) out += study.description + "\n\n";
  out += std::to_string(study.seed_count) + " seeds per column (base seed " +
         std::to_string(study.base_seed) +
         "). Means ± 95% confidence half-widths (Student t); fractions with 95% exact "
         "(Clopper-Pearson) intervals.\n";
  auto header = [&](const std::string& first) {
    std::string h = "\n| " + first + " |";
    std::string rule = "\n|---|";
    for (size_t p = 0; p < n_points; ++p) {
      for (size_t a = 0; a < n_algorithms; ++a) {
        h += " " + ColumnLabel(r, p, a) + " |";
        rule += "---:|";
      }
    }
    return h + rule + "\n";
  };
  auto mean_cell = [](const engine::MetricStats* m, int decimals) {
    if (!m || m->stats.count() == 0) return std::string("-");
    const engine::Interval ci = engine::MeanInterval(m->stats, kConfidence);
    return Fixed(m->stats.mean(), decimals) + " ± " + Fixed(0.5 * (ci.high - ci.low), decimals);
  };
  auto fraction_cell = [](const engine::MetricStats* m) {
    if (!m || m->stats.count() == 0) return std::string("-");
    const engine::Interval f =
        engine::ClopperPearson(m->stats.nonzero(), m->stats.count(), kConfidence);
    return Fixed(m->stats.nonzero() / static_cast<double>(m->stats.count()), 3) + " [" +
           Fixed(f.low, 3) + ", " + Fixed(f.high, 3) + "]";
  };
  std::vector<engine::CollisionRow> rows =
      engine::CollisionRows(Cell(r, 0, 0).n_robots(), study.robot_metrics);
  rows.push_back({"Total", "total", "total_collisions", -1});  // the robots first, the total last
  auto robot_table = [&](const std::string& title, const std::vector<engine::CollisionRow>& shown,
                         auto cell) {
    out += "\n## " + title + "\n" + header("Robot");
    for (const engine::CollisionRow& row : shown) {
      out += "| " + row.label + " |";
      for (size_t p = 0; p < n_points; ++p) {
        for (size_t a = 0; a < n_algorithms; ++a) {
          out += " " + cell(Cell(r, p, a).Find(row.metric, row.robot)) + " |";
        }
      }
      out += "\n";
    }
  };
  robot_table(study.robot_metrics == engine::RobotMetrics::kPerRobot
                  ? "Collisions per robot (iterations in contact with an obstacle)"
                  : "Collisions over the robots of a run (iterations in contact with an obstacle)",
              rows, [&](const engine::MetricStats* m) { return mean_cell(m, 2); });
  // Over robots a fraction of runs for the total alone: the runs where any robot collided.
  robot_table("Runs with at least one collision (fraction)",
              study.robot_metrics == engine::RobotMetrics::kPerRobot
                  ? rows
                  : std::vector<engine::CollisionRow>{rows.back()},
              fraction_cell);

  out += "\n## Run metrics\n" + header("Metric");
  const struct {
    const char* label;
    const char* name;
    int decimals;
  } run_rows[] = {
      {"collision events (total)", "total_events", 2},
      {"robots in collision", "robots_in_collision", 2},
      {"min separation to an obstacle (surface gap)", "min_separation", 3},
      {"obstacle contact within a step (swept, steps, total)", "total_swept_collisions", 2},
      {"smallest gap between robots (capped at 2r)", "robot_min_gap", 3},
      {"robot contact within a step (swept, steps, total)", "total_swept_robot_contacts", 2},
      {"path length (all robots)", "path_length", 1},
      {"final position error", "final_position_error", 4},
      {"final objective H", "final_objective", 4},
      {"coverage complete (fraction)", "coverage_complete", 3},
      {"completion iteration (complete runs)", "completion_iteration", 1},
      {"every robot at its goal (fraction)", "success", 3},
      {"all there from iteration (successful runs)", "all_arrived_iteration", 1},
      {"tracking error (unicycles, mean over robots)", "tracking_error", 4},
      {"body across the wall (iterations, total)", "total_wall_contacts", 2},
      {"body over a static obstacle (iterations, total)", "total_static_overlaps", 2},
      {"min gap to a static obstacle (surface gap)", "min_static_gap", 3}};
  for (const auto& row : run_rows) {
    // A metric of the other task is in no cell: no row (absent, not zero).
    bool any = false;
    for (size_t p = 0; p < n_points && !any; ++p) {
      for (size_t a = 0; a < n_algorithms && !any; ++a) any = Cell(r, p, a).Find(row.name);
    }
    if (!any) continue;
    out += std::string("| ") + row.label + " |";
    for (size_t p = 0; p < n_points; ++p) {
      for (size_t a = 0; a < n_algorithms; ++a) {
        out += " " + mean_cell(Cell(r, p, a).Find(row.name), row.decimals) + " |";
      }
    }
    out += "\n";
  }
  out += ComparisonsMarkdown(r);
  return out;
}

void WriteSummaries(const std::string& folder, const SweepReport& report) {
  // Streamed: as one string or JSON tree, a study of thousands of points takes hundreds of MB.
  FileBatch files;
  WriteSummaryJson(files.Open(folder + "/summary.json"), report);
  WriteSummaryCsv(files.Open(folder + "/summary.csv"), report);
  files.Write(folder + "/summary.md", SummaryMarkdown(report));
  files.Commit();
}

}  // namespace mrcov::io
