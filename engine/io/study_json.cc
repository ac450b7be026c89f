#include "engine/io/study_json.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "engine/io/comparison_json.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_path.h"
#include "engine/io/json_reader.h"
#include "engine/io/scenario_json.h"
#include "engine/io/sha256.h"
#include "engine/resources.h"

namespace mrcov::io {
namespace {

using nlohmann::json;

constexpr const char* kCommandLine = "command line";

std::string Quoted(const std::string& key) { return "[\"" + key + "\"]"; }

// Re-reads a scenario after a change, reporting a failure at `where` (the place in the study
// that caused it) with the scenario field it broke.
engine::Scenario Reparse(const json& scenario, const std::string& file, const std::string& where,
                         const std::string& field) {
  try {
    return ScenarioFromJson(scenario, file);
  } catch (const InputError& e) {
    if (e.path().empty()) throw;
    const std::string path =
        e.path() == field ? where : where + " (scenario field " + e.path() + ")";
    throw InputError(file, path, e.expected(), e.found());
  }
}

json* FieldOrFail(json& scenario, const std::string& file, const std::string& where,
                  const std::string& field) {
  json* node = FindAtPath(scenario, field);
  if (!node) {
    throw InputError(file, where, "a path to a field of the scenario",
                     "\"" + field + "\", which is not one");
  }
  return node;
}

// The study's base scenario; `scenario_file` is set to the file it names, if any.
engine::Scenario BaseScenario(JsonReader& r, const std::string& file, std::string& scenario_file) {
  if (!r.Has("scenario")) return engine::Scenario{};
  const json& node = r.Raw("scenario");
  if (node.is_string()) {
    const std::filesystem::path base =
        std::filesystem::path(file).parent_path() / node.get<std::string>();
    std::error_code error;
    const bool missing = !std::filesystem::exists(base, error);
    if (missing || std::filesystem::is_directory(base, error)) {
      throw InputError(file, "scenario", "the name of a scenario file (beside the study)",
                       Describe(node) + ", but " + base.string() +
                           (missing ? " does not exist" : " is a directory"));
    }
    scenario_file = base.string();
    return LoadScenario(scenario_file);
  }
  if (node.is_object()) return ScenarioFromJson(node, file, "scenario");
  r.Fail("scenario", "a file name or an inline scenario object", node);
}

struct Axis {
  std::string path;
  std::vector<json> values;
  std::string where;  // for errors, e.g. grid["iterations"]
  std::string file;
};

std::vector<std::vector<Axis>> ReadGrid(JsonReader& r, const std::string& file) {
  std::vector<std::vector<Axis>> groups;
  if (!r.Has("grid")) return groups;
  const json& grid = r.Raw("grid");
  auto read_group = [&](const json& group, const std::string& where) {
    if (!group.is_object()) throw InputError(file, where, "an object of axes", Describe(group));
    std::vector<Axis> axes;
    for (auto it = group.begin(); it != group.end(); ++it) {
      const std::string at = where + Quoted(it.key());
      if (!it->is_array() || it->empty()) {
        throw InputError(file, at, "a non-empty array of values", Describe(*it));
      }
      if (!axes.empty() && it->size() != axes.front().values.size()) {
        throw InputError(file, at,
                         std::to_string(axes.front().values.size()) +
                             " values, as the other axes zipped with it",
                         std::to_string(it->size()));
      }
      axes.push_back({it.key(), std::vector<json>(it->begin(), it->end()), at, file});
    }
    return axes;
  };
  if (grid.is_object()) {
    // Each axis of a plain object is its own group: the product of all of them.
    for (auto it = grid.begin(); it != grid.end(); ++it) {
      json single = json::object();
      single[it.key()] = *it;
      for (Axis& a : read_group(single, "grid")) groups.push_back({std::move(a)});
    }
  } else if (grid.is_array()) {
    for (size_t g = 0; g < grid.size(); ++g) {
      std::vector<Axis> axes = read_group(grid[g], "grid[" + std::to_string(g) + "]");
      if (!axes.empty()) groups.push_back(std::move(axes));
    }
  } else {
    throw InputError(file, "grid", "an object of axes or an array of axis groups", Describe(grid));
  }
  return groups;
}

void ReadAlgorithms(JsonReader& r, const std::string& file, engine::Study& study) {
  if (!r.Has("algorithms")) {
    study.algorithms = {engine::Algorithm::kModified};
    return;
  }
  const json& list = r.Raw("algorithms");
  if (!list.is_array() || list.empty()) {
    throw InputError(file, "algorithms", "a non-empty array of \"existing\" and \"modified\"",
                     Describe(list));
  }
  for (size_t a = 0; a < list.size(); ++a) {
    engine::Algorithm algorithm;
    if (!list[a].is_string() || !engine::ParseAlgorithm(list[a].get<std::string>(), algorithm)) {
      throw InputError(file, "algorithms[" + std::to_string(a) + "]",
                       "\"existing\" or \"modified\"", Describe(list[a]));
    }
    for (engine::Algorithm seen : study.algorithms) {
      if (seen == algorithm) {
        throw InputError(file, "algorithms[" + std::to_string(a) + "]",
                         "each algorithm at most once", Describe(list[a]));
      }
    }
    study.algorithms.push_back(algorithm);
  }
}

// Whether one path is the other or lies inside it ("obstacles" and "obstacles[0].start").
bool Overlap(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  if (longer.compare(0, shorter.size(), shorter) != 0) return false;
  return longer.size() == shorter.size() || longer[shorter.size()] == '.' ||
         longer[shorter.size()] == '[';
}

bool ValidName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

}  // namespace

engine::Study LoadStudy(const std::string& file, const StudyChanges& changes) {
  return StudyFromText(ReadFile(file), file, changes);
}

engine::Study StudyFromText(const std::string& text, const std::string& file,
                            const StudyChanges& changes) {
  const json root = ParseJson(text, file);
  JsonReader r(root, file, "");
  if (r.Has("studies")) {
    throw InputError(file, "studies", "a single study here (a suite lists studies)", "a suite");
  }
  engine::Study study;
  study.file = file;
  study.file_sha256 = Sha256Hex(text);
  r.Read("name", study.name);
  if (!ValidName(study.name)) {
    throw InputError(file, "name", "a name of letters, digits, '_' or '-'",
                     r.Has("name") ? Describe(root["name"]) : "nothing");
  }
  r.Read("description", study.description);

  json scenario = ScenarioToJson(BaseScenario(r, file, study.scenario_file));
  if (r.Has("overrides")) {
    const json& overrides = r.Raw("overrides");
    if (!overrides.is_object()) r.Fail("overrides", "an object of field paths", overrides);
    for (auto it = overrides.begin(); it != overrides.end(); ++it) {
      const std::string where = "overrides" + Quoted(it.key());
      *FieldOrFail(scenario, file, where, it.key()) = *it;
      scenario = ScenarioToJson(Reparse(scenario, file, where, it.key()));
    }
  }
  std::vector<std::vector<Axis>> groups = ReadGrid(r, file);

  // Command-line assignments: one value overrides, several add an axis.
  std::vector<std::string> overridden;
  for (const std::string& assignment : changes.assignments) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(kCommandLine, assignment, "PATH=VALUE or PATH=V1,V2,...", "no '='");
    }
    const std::string path = assignment.substr(0, eq);
    std::vector<json> values;
    for (const std::string& part : SplitTopLevel(assignment.substr(eq + 1))) {
      values.push_back(ParseValueText(part, path));
    }
    if (values.size() == 1) {
      // A second assignment to a field (or inside it) would silently replace the first.
      for (const std::string& other : overridden) {
        if (Overlap(other, path)) {
          throw InputError(kCommandLine, path, "a field that no other PATH=VALUE sets",
                           other == path ? "a second assignment to it"
                                         : "a field that overlaps \"" + other + "\", set before");
        }
      }
      overridden.push_back(path);
      *FieldOrFail(scenario, kCommandLine, path, path) = values[0];
      scenario = ScenarioToJson(Reparse(scenario, kCommandLine, path, path));
    } else {
      groups.push_back({Axis{path, values, path, kCommandLine}});
    }
  }

  ReadAlgorithms(r, file, study);
  if (r.ReadChoice("robot_metrics", {"per_robot", "over_robots"}) == 1) {
    study.robot_metrics = engine::RobotMetrics::kOverRobots;
  }
  {
    JsonReader seeds = r.Object("seeds");
    int count = 1000;
    int base = 0;
    seeds.Read("count", count);
    seeds.Read("base", base);
    if (seeds.ReadChoice("streams", {"common", "independent"}) == 1) {
      study.streams = engine::Streams::kIndependent;
    }
    seeds.Finish();
    if (changes.seed_count) count = *changes.seed_count;
    if (count < 1 || count > engine::kMaxSeedCount) {
      throw InputError(changes.seed_count ? kCommandLine : file,
                       changes.seed_count ? "--seeds" : "seeds.count", "an integer in [1, 1e8]",
                       std::to_string(count));
    }
    if (base < 0) throw InputError(file, "seeds.base", "an integer >= 0", std::to_string(base));
    study.seed_count = count;
    study.base_seed = static_cast<uint64_t>(base);
  }
  // Read once the grid is expanded: a comparison names its points by axis values.
  const json* comparisons = r.Has("comparisons") ? &r.Raw("comparisons") : nullptr;
  r.Finish();

  // The grid's size before any of it is expanded: a product of axes can be astronomical.
  double points = 1.0;
  for (const std::vector<Axis>& group : groups) {
    points *= static_cast<double>(group.front().values.size());
  }
  if (points > engine::kMaxGridPoints) {
    char expected[128];
    std::snprintf(expected, sizeof expected,
                  "a grid of at most %.0f points (the product of its axes' lengths; split a "
                  "larger one into studies)",
                  engine::kMaxGridPoints);
    char found[64];
    std::snprintf(found, sizeof found, "%.4g points", points);
    throw InputError(file, "grid", expected, found);
  }
  // Every axis must name a field no other axis or command-line override covers, and each of
  // its values must make a valid scenario alone.
  std::vector<const Axis*> seen;
  for (const std::vector<Axis>& group : groups) {
    for (const Axis& axis : group) {
      FieldOrFail(scenario, axis.file, axis.where, axis.path);
      for (const Axis* other : seen) {
        if (Overlap(other->path, axis.path)) {
          throw InputError(axis.file, axis.where, "a field that no other axis varies",
                           "a field that overlaps the axis \"" + other->path + "\"");
        }
      }
      for (const std::string& path : overridden) {
        if (Overlap(path, axis.path)) {
          throw InputError(kCommandLine, path, "a field that the grid does not vary",
                           "a field that overlaps the axis \"" + axis.path + "\"");
        }
      }
      seen.push_back(&axis);
      study.axes.push_back(axis.path);
      for (size_t v = 0; v < axis.values.size(); ++v) {
        json single = scenario;
        *FindAtPath(single, axis.path) = axis.values[v];
        Reparse(single, axis.file, axis.where + "[" + std::to_string(v) + "]", axis.path);
      }
    }
  }

  // The product of the groups, first group outermost; inside a group the axes are zipped.
  std::vector<size_t> counter(groups.size(), 0);
  for (bool done = false; !done;) {
    json point = scenario;
    engine::StudyPoint expanded;
    std::string label;
    for (size_t g = 0; g < groups.size(); ++g) {
      for (const Axis& axis : groups[g]) {
        *FindAtPath(point, axis.path) = axis.values[counter[g]];
        expanded.axis_values.push_back(axis.values[counter[g]].dump());
        label += (label.empty() ? "" : ", ") + axis.path + "=" + expanded.axis_values.back();
      }
    }
    try {
      expanded.scenario = ScenarioFromJson(point, file);
    } catch (const InputError& e) {
      // Values valid alone can still clash, e.g. a start outside a changed bound.
      throw InputError(file,
                       "grid point " + std::to_string(study.points.size()) + " (" + label +
                           "), scenario field " + e.path(),
                       e.expected(), e.found());
    }
    study.points.push_back(std::move(expanded));
    done = true;
    for (size_t g = groups.size(); g-- > 0;) {
      if (++counter[g] < groups[g].front().values.size()) {
        done = false;
        break;
      }
      counter[g] = 0;
    }
  }
  if (comparisons && changes.comparisons) {
    study.comparisons = ReadComparisons(*comparisons, file, study);
  }
  return study;
}

std::vector<std::string> StudyFilesOf(const std::string& file) {
  const json root = ParseJson(ReadFile(file), file);
  if (!root.is_object() || !root.contains("studies")) return {file};
  JsonReader r(root, file, "");
  std::string name;
  std::string description;
  r.Read("name", name);
  r.Read("description", description);
  const json& list = r.Raw("studies");
  r.Finish();
  if (!list.is_array() || list.empty()) {
    throw InputError(file, "studies", "a non-empty array of study file names", Describe(list));
  }
  std::vector<std::string> files;
  for (size_t s = 0; s < list.size(); ++s) {
    if (!list[s].is_string()) {
      throw InputError(file, "studies[" + std::to_string(s) + "]", "a file name",
                       Describe(list[s]));
    }
    files.push_back(
        (std::filesystem::path(file).parent_path() / list[s].get<std::string>()).string());
  }
  return files;
}

std::vector<engine::Study> LoadSuite(const std::string& file, const StudyChanges& changes) {
  const std::vector<std::string> files = StudyFilesOf(file);
  std::vector<engine::Study> studies;
  for (size_t s = 0; s < files.size(); ++s) {
    engine::Study study = LoadStudy(files[s], changes);
    for (const engine::Study& other : studies) {
      if (other.name != study.name) continue;
      std::error_code error;
      const bool same_file = std::filesystem::equivalent(other.file, study.file, error);
      throw InputError(file, "studies[" + std::to_string(s) + "]",
                       "studies of different names (each writes the folder of its name)",
                       same_file ? "\"" + study.file + "\" a second time"
                                 : "\"" + study.file + "\", named \"" + study.name + "\" as \"" +
                                       other.file + "\" is");
    }
    studies.push_back(std::move(study));
  }
  return studies;
}

void RequireStudyFits(const engine::Study& study, int threads,
                      const engine::ResourceLimits& limits) {
  const auto found = engine::CheckStudyResources(study, threads, limits);
  if (!found) return;
  std::string label;
  for (size_t x = 0; x < study.axes.size(); ++x) {
    label += (label.empty() ? "" : ", ") + study.axes[x] + "=" +
             study.points[found->point].axis_values[x];
  }
  throw InputError(study.file,
                   "grid point " + std::to_string(found->point) +
                       (label.empty() ? "" : " (" + label + ")") + ", scenario field " +
                       found->problem.path,
                   found->problem.expected, found->problem.found);
}

}  // namespace mrcov::io
