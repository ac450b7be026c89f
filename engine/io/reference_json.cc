#include "engine/io/reference_json.h"

#include <cmath>
#include <string>

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/scenario_json.h"
#include "engine/metrics.h"

namespace mrcov::io {

const ReferenceMetric* ReferenceCell::Find(const std::string& name, int robot) const {
  for (const ReferenceMetric& m : metrics) {
    if (m.name == name && m.robot == robot) return &m;
  }
  return nullptr;
}

const ReferenceCell* Reference::Find(size_t point, const std::string& algorithm) const {
  for (const ReferenceCell& c : cells) {
    if (c.point == point && c.algorithm == algorithm) return &c;
  }
  return nullptr;
}

engine::SampleSummary SummaryOf(const engine::RunningStats& stats) {
  return {stats.count(), stats.mean(), stats.standard_deviation()};
}

Reference LoadReference(const std::string& file) {
  return ParseReference(ParseJson(ReadFile(file, kMaxLargeInputBytes), file), file);
}

namespace {

// Runs `read`, turning a JSON error into an InputError naming `file`.
template <typename Read>
auto Guarded(const std::string& file, Read read) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": expected a summary.json written by mrcov sweep, found " +
                     "a file that is not one (" + e.what() + ")");
  }
}

// The fields of one metric of a reference, each read or refused naming it
// ("results[point P, ALG].metrics[i].FIELD").
struct MetricFields {
  const nlohmann::json& metric;
  const std::string& file;
  const std::string& where;

  const nlohmann::json& At(const char* key, const char* expected) const {
    if (!metric.is_object()) throw InputError(file, where, "an object", Describe(metric));
    if (!metric.contains(key)) throw InputError(file, where + "." + key, expected, "none");
    return metric.at(key);
  }
  bool Null(const char* key) const { return At(key, "null or a robot from 1").is_null(); }
  std::string String(const char* key) const {
    const nlohmann::json& v = At(key, "a string");
    if (!v.is_string()) throw InputError(file, where + "." + key, "a string", Describe(v));
    return v.get<std::string>();
  }
  double Number(const char* key) const {
    const nlohmann::json& v = At(key, "a number");
    if (!v.is_number()) throw InputError(file, where + "." + key, "a number", Describe(v));
    return v.get<double>();
  }
  template <typename T>
  T Int(const char* key) const {
    const nlohmann::json& v = At(key, "an integer");
    try {
      return Integer<T>(v);
    } catch (const nlohmann::json::exception&) {
      throw InputError(file, where + "." + key, "an integer that fits its field", Describe(v));
    }
  }
};

engine::Histogram ParseHistogram(const nlohmann::json& bins) {
  engine::Histogram histogram;
  for (const auto& bin : bins) {
    histogram.emplace_back(Integer<int64_t>(bin.at(0)), Integer<int64_t>(bin.at(1)));
  }
  return histogram;
}

ReferenceSide ParseSide(const nlohmann::json& side) {
  return {Integer<size_t>(side.at("point")), side.at("algorithm").get<std::string>(),
          side.at("robot").is_null() ? -1 : Integer<int>(side.at("robot")) - 1};
}

ReferenceComparison ParseComparison(const nlohmann::json& c) {
  ReferenceComparison r;
  r.metric = c.at("metric").get<std::string>();
  r.a = ParseSide(c.at("a"));
  r.b = ParseSide(c.at("b"));
  r.paired = c.at("paired").get<bool>();
  r.pairs = Integer<int64_t>(c.at("pairs"));
  const nlohmann::json& d = c.at("difference");
  r.difference.n = r.pairs;
  if (r.pairs > 0) {
    r.difference.mean = d.at("mean").get<double>();
    r.difference.sd = d.at("sd").get<double>();
  }
  r.positive = Integer<int64_t>(d.at("positive"));
  r.negative = Integer<int64_t>(d.at("negative"));
  r.zero = Integer<int64_t>(d.at("zero"));
  r.counts = c.contains("difference_histogram");
  if (r.counts) {
    r.differences = ParseHistogram(c.at("difference_histogram"));
    const nlohmann::json& any = c.at("any");
    r.a_only = Integer<int64_t>(any.at("a_only"));
    r.b_only = Integer<int64_t>(any.at("b_only"));
    r.both = Integer<int64_t>(any.at("both"));
    r.neither = Integer<int64_t>(any.at("neither"));
  }
  return r;
}

}  // namespace

Reference ParseReferenceHead(const nlohmann::json& root, const std::string& file) {
  return Guarded(file, [&] {
    Reference ref;
    ref.file = file;
    if (!root.value("complete", false)) {
      throw InputError(file, "complete", "true (a complete sweep's summary.json)", "not true");
    }
    ref.study = root.at("study").at("name").get<std::string>();
    ref.commit = root.at("mrcov").at("commit").get<std::string>();
    ref.seed_count = Integer<int>(root.at("seeds").at("count"));
    ref.base_seed = Integer<uint64_t>(root.at("seeds").at("base"));
    ref.streams = root.at("seeds").value("streams", "independent");
    if (root.contains("comparisons")) {
      for (const auto& c : root.at("comparisons")) ref.comparisons.push_back(ParseComparison(c));
    }
    for (const auto& a : root.at("algorithms")) ref.algorithms.push_back(a.get<std::string>());
    return ref;
  });
}

std::string ParseReferenceLabel(const nlohmann::json& point, const std::string& file) {
  return Guarded(file, [&] { return point.at("label").get<std::string>(); });
}

namespace {

// Throws InputError naming the field unless a metric's values are ones a sweep can write: a
// count of runs >= 0, a finite mean, a finite sd >= 0, a robot numbered from 1, bins of
// counts >= 0. A changed file would otherwise give a check its verdict from impossible numbers.
void RequireWritable(const ReferenceMetric& metric, const nlohmann::json& m,
                     const std::string& file, const std::string& where) {
  auto fail = [&](const char* field, const std::string& expected) {
    throw InputError(file, where + "." + field, expected, m.at(field).dump());
  };
  if (metric.sample.n < 0) fail("n", "a count of runs >= 0");
  if (!m.at("robot").is_null() && metric.robot < 0) fail("robot", "null or a robot from 1");
  if (metric.sample.n > 0 && !std::isfinite(metric.sample.mean)) fail("mean", "a finite mean");
  if (metric.sample.n > 0 && !(metric.sample.sd >= 0.0 && std::isfinite(metric.sample.sd))) {
    fail("sd", "a finite standard deviation >= 0");
  }
  for (const auto& [value, count] : metric.histogram) {
    if (count < 0) fail("histogram", "bins [value, count] with counts >= 0");
  }
}

}  // namespace

ReferenceCell ParseReferenceCell(const nlohmann::json& r, const std::string& file) {
  return Guarded(file, [&] {
    ReferenceCell cell;
    cell.point = Integer<size_t>(r.at("point"));
    cell.algorithm = r.at("algorithm").get<std::string>();
    size_t index = 0;
    for (const auto& m : r.at("metrics")) {
      const std::string where = "results[point " + std::to_string(cell.point) + ", " +
                                cell.algorithm + "].metrics[" + std::to_string(index++) + "]";
      ReferenceMetric metric;
      const MetricFields fields{m, file, where};
      metric.name = fields.String("name");
      metric.robot = fields.Null("robot") ? -1 : fields.Int<int>("robot") - 1;
      metric.sample.n = fields.Int<int64_t>("n");
      if (metric.sample.n > 0) {
        metric.sample.mean = fields.Number("mean");
        metric.sample.sd = fields.Number("sd");
      }
      try {
        if (m.contains("histogram")) metric.histogram = ParseHistogram(m.at("histogram"));
      } catch (const nlohmann::json::exception&) {
        throw InputError(file, where + ".histogram", "bins [value, count] of integers",
                         Describe(m.at("histogram")));
      }
      if (m.contains("any_fraction")) {
        metric.nonzero = static_cast<int64_t>(
            std::llround(fields.Number("any_fraction") * static_cast<double>(metric.sample.n)));
      }
      RequireWritable(metric, m, file, where);
      // A name check never looks up would leave its statistics untested without a word.
      if (!engine::FindMetric(metric.name, metric.robot >= 0)) {
        throw InputError(file, where + ".name",
                         metric.robot >= 0 ? "a per-robot metric of mrcov's metric table"
                                           : "a whole-run metric of mrcov's metric table",
                         m.at("name").dump());
      }
      cell.metrics.push_back(metric);
    }
    if (r.contains("total_collisions_histogram")) {
      for (const auto& bin : r.at("total_collisions_histogram")) {
        cell.total_collisions_histogram.emplace_back(Integer<int>(bin.at(0)),
                                                     Integer<int64_t>(bin.at(1)));
      }
    }
    return cell;
  });
}

Reference ParseReference(const nlohmann::json& root, const std::string& file) {
  Reference ref = ParseReferenceHead(root, file);
  Guarded(file, [&] {
    for (const auto& p : root.at("points")) {
      ref.point_labels.push_back(ParseReferenceLabel(p, file));
      ref.point_values.push_back(p.at("values"));
      // Read and written again: a reference written before a field existed and one written
      // after compare equal when they describe the same scenario.
      ref.point_scenarios.push_back(
          ScenarioToJson(ScenarioFromJson(p.at("scenario"), file, "points[].scenario")).dump());
    }
    for (const auto& r : root.at("results")) ref.cells.push_back(ParseReferenceCell(r, file));
  });
  return ref;
}

}  // namespace mrcov::io
