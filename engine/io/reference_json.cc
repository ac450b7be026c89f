#include "engine/io/reference_json.h"

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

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
  return ParseReference(ParseJson(ReadFile(file), file), file);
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
    ref.seed_count = root.at("seeds").at("count").get<int>();
    ref.base_seed = root.at("seeds").at("base").get<uint64_t>();
    for (const auto& a : root.at("algorithms")) ref.algorithms.push_back(a.get<std::string>());
    return ref;
  });
}

std::string ParseReferenceLabel(const nlohmann::json& point, const std::string& file) {
  return Guarded(file, [&] { return point.at("label").get<std::string>(); });
}

ReferenceCell ParseReferenceCell(const nlohmann::json& r, const std::string& file) {
  return Guarded(file, [&] {
    ReferenceCell cell;
    cell.point = r.at("point").get<size_t>();
    cell.algorithm = r.at("algorithm").get<std::string>();
    for (const auto& m : r.at("metrics")) {
      ReferenceMetric metric;
      metric.name = m.at("name").get<std::string>();
      metric.robot = m.at("robot").is_null() ? -1 : m.at("robot").get<int>() - 1;
      metric.sample.n = m.at("n").get<int64_t>();
      if (metric.sample.n > 0) {
        metric.sample.mean = m.at("mean").get<double>();
        metric.sample.sd = m.at("sd").get<double>();
      }
      if (m.contains("any_fraction")) {
        metric.nonzero = static_cast<int64_t>(std::llround(m.at("any_fraction").get<double>() *
                                                           static_cast<double>(metric.sample.n)));
      }
      cell.metrics.push_back(metric);
    }
    if (r.contains("total_collisions_histogram")) {
      for (const auto& bin : r.at("total_collisions_histogram")) {
        cell.total_collisions_histogram.emplace_back(bin.at(0).get<int>(),
                                                     bin.at(1).get<int64_t>());
      }
    }
    return cell;
  });
}

Reference ParseReference(const nlohmann::json& root, const std::string& file) {
  Reference ref = ParseReferenceHead(root, file);
  Guarded(file, [&] {
    for (const auto& p : root.at("points"))
      ref.point_labels.push_back(ParseReferenceLabel(p, file));
    for (const auto& r : root.at("results")) ref.cells.push_back(ParseReferenceCell(r, file));
  });
  return ref;
}

}  // namespace mrcov::io
