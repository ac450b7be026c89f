// mrcov._core: the engine for the Python package mrcov (engine/python/mrcov/__init__.py), which
// turns what these functions return (JSON text, rows, arrays) into dicts and numpy columns.
// Scenarios and studies cross the boundary as JSON text and are read by the same readers as the
// CLI's files, so a bad one is refused with the CLI's message.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "engine/batch.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/run_json.h"
#include "engine/io/scenario_json.h"
#include "engine/io/study_json.h"
#include "engine/model.h"
#include "engine/python/in_process_sweep.h"
#include "engine/resources.h"
#include "engine/run.h"

namespace mrcov::python {
namespace {
namespace py = pybind11;

engine::ResourceLimits LimitsOf(std::optional<uint64_t> memory_limit) {
  engine::ResourceLimits limits;
  if (memory_limit) limits.memory_bytes = *memory_limit;
  return limits;
}

// Reads and validates a scenario, and checks one run of it (with its trace) against the limits.
engine::Scenario ReadScenario(const std::string& text, const std::string& source, bool trace,
                              std::optional<uint64_t> memory_limit) {
  const engine::Scenario scenario = io::ScenarioFromJson(io::ParseJson(text, source), source);
  if (const auto problem = engine::CheckResources(scenario, trace, 1, LimitsOf(memory_limit))) {
    throw io::InputError(source, problem->path, problem->expected, problem->found);
  }
  return scenario;
}

// Per-element x and y (rows * width entries, row-major) as a rows x width x 2 array.
py::array_t<double> Points(const std::vector<double>& x, const std::vector<double>& y,
                           py::ssize_t rows, py::ssize_t width) {
  py::array_t<double> out({rows, width, py::ssize_t{2}});
  double* data = out.mutable_data();
  for (size_t e = 0; e < x.size(); ++e) {
    data[2 * e] = x[e];
    data[2 * e + 1] = y[e];
  }
  return out;
}

py::array_t<bool> Flags(const std::vector<unsigned char>& values, py::ssize_t rows,
                        py::ssize_t width) {
  py::array_t<bool> out({rows, width});
  std::transform(values.begin(), values.end(), out.mutable_data(),
                 [](unsigned char v) { return v != 0; });
  return out;
}

py::dict TraceArrays(const engine::Trace& t) {
  const auto rows = static_cast<py::ssize_t>(t.iteration.size());
  const auto robots = static_cast<py::ssize_t>(t.n_robots);
  const auto obstacles = static_cast<py::ssize_t>(t.n_obstacles);
  py::dict d;
  d["iteration"] = py::array_t<int>(rows, t.iteration.data());
  d["positions"] = Points(t.robot_x, t.robot_y, rows, robots);
  d["goals"] = Points(t.goal_x, t.goal_y, rows, robots);
  d["in_collision"] = Flags(t.in_collision, rows, robots);
  d["obstacle_positions"] = Points(t.obstacle_x, t.obstacle_y, rows, obstacles);
  d["observed_obstacle_positions"] = Points(t.observed_x, t.observed_y, rows, obstacles);
  d["obstacle_active"] = Flags(t.obstacle_active, rows, obstacles);
  d["position_error"] = py::array_t<double>(rows, t.position_error.data());
  d["objective"] = py::array_t<double>(rows, t.objective.data());
  // Unicycle runs only: (rows, robots) headings in radians.
  if (!t.heading.empty()) d["heading"] = py::array_t<double>({rows, robots}, t.heading.data());
  return d;
}

// The JSON text itself, or the file it names read with the CLI's caps.
std::string TextOf(const std::string& text_or_file, bool is_file) {
  return is_file ? io::ReadFile(text_or_file) : text_or_file;
}

std::string DefaultScenario() { return io::ScenarioToJson(engine::Scenario{}).dump(); }

void Validate(const std::string& scenario, bool is_file, const std::string& source,
              std::optional<uint64_t> memory_limit) {
  ReadScenario(TextOf(scenario, is_file), source, false, memory_limit);
}

// What `mrcov run --json` writes, as JSON text, and the trace's arrays (None without).
py::tuple Run(const std::string& scenario_text_or_file, bool is_file, const std::string& source,
              uint64_t seed, const std::string& algorithm_name, bool trace,
              std::optional<uint64_t> memory_limit) {
  engine::Algorithm algorithm = engine::Algorithm::kModified;
  if (!engine::ParseAlgorithm(algorithm_name, algorithm)) {
    throw io::InputError("algorithm: expected \"existing\" or \"modified\", found \"" +
                         algorithm_name + "\"");
  }
  const engine::Scenario scenario =
      ReadScenario(TextOf(scenario_text_or_file, is_file), source, trace, memory_limit);
  engine::Trace recorded;
  engine::RunSummary summary;
  {
    const py::gil_scoped_release unlocked;
    try {
      summary =
          engine::Run(engine::Compile(scenario, algorithm), seed, trace ? &recorded : nullptr);
    } catch (const engine::RunError& e) {
      throw io::InputError(source + ": " + e.what());
    }
  }
  return py::make_tuple(io::RunJson(summary, algorithm, scenario).dump(),
                        trace ? py::object(TraceArrays(recorded)) : py::none());
}

// A study (its file, or its JSON text named `source`) swept in process: runs.csv's header and
// rows, and summary.json's text.
py::tuple Sweep(const std::string& study_text_or_file, bool is_file, const std::string& source,
                std::optional<int> seeds, int threads, const std::vector<std::string>& assignments,
                std::optional<uint64_t> memory_limit, const py::object& progress) {
  io::StudyChanges changes;
  changes.assignments = assignments;
  changes.seed_count = seeds;
  const engine::Study study = is_file ? io::LoadStudy(study_text_or_file, changes)
                                      : io::StudyFromText(study_text_or_file, source, changes);
  io::RequireStudyFits(study, engine::EffectiveThreadCount(threads), LimitsOf(memory_limit));
  SweepRows rows = SweepInProcess(study, threads, progress);
  return py::make_tuple(std::move(rows.header), std::move(rows.rows), std::move(rows.summary_json));
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The mrcov engine; use the package mrcov, which wraps it.";
  // Bad input is the caller's to fix: ValueError, with the message the CLI prints.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const engine::RunError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("default_scenario", &DefaultScenario);
  m.def("validate", &Validate, py::arg("scenario"), py::arg("is_file"), py::arg("source"),
        py::arg("memory_limit"));
  m.def("run", &Run, py::arg("scenario"), py::arg("is_file"), py::arg("source"), py::arg("seed"),
        py::arg("algorithm"), py::arg("trace"), py::arg("memory_limit"));
  m.def("sweep", &Sweep, py::arg("study"), py::arg("is_file"), py::arg("source"), py::arg("seeds"),
        py::arg("threads"), py::arg("assignments"), py::arg("memory_limit"), py::arg("progress"));
  m.attr("max_threads") = engine::EffectiveThreadCount(0);
}

}  // namespace mrcov::python
