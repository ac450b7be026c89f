#pragma once
// The study page: results/<study>/index.html (description, provenance, the summary tables,
// every sweep figure and an animated replay of one representative run per (point,
// algorithm)) and results/<study>/figures/*.svg, drawn from summary.json and the
// representative traces in replays/. `mrcov sweep` writes them at the end of a complete sweep;
// `mrcov plot results/<study>/` draws them again from the files, to the same bytes.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.h"
#include "engine/plot/sweep_figures.h"
#include "engine/run.h"
#include "engine/study.h"

namespace mrcov::cli {

using FileList = std::vector<std::pair<std::string, std::string>>;

// "replays/point<P>_<algorithm>.csv", relative to the study's folder.
std::string ReplayFileName(size_t point, const std::string& algorithm);

// summary.json's statistics as plot data. InputError naming `file` and what is missing.
plot::SweepData SweepDataFromSummary(const nlohmann::json& summary, const std::string& file);

// The representative run of every (point, algorithm), point-major: the compiled model of the
// point's scenario (from summary.json) and its trace.
struct StudyRuns {
  std::vector<engine::Model> models;
  std::vector<engine::Trace> traces;
};

// The models of summary.json's points (traces left empty). InputError on a bad scenario.
StudyRuns ModelsFromSummary(const nlohmann::json& summary, const std::string& file);

// figures/<name>.svg and index.html under `folder`, drawn from the summary (as read from
// `folder`/summary.json) and the runs. Deterministic.
FileList StudyPageFiles(const std::string& folder, const nlohmann::json& summary,
                        const StudyRuns& runs);

// The end of a complete sweep: reruns seed index 0 of every (point, algorithm) with a trace,
// then writes replays/*.csv, figures/*.svg and index.html, all or none. Returns the page's
// path.
std::string WriteStudyPage(const std::string& folder, const engine::Study& study,
                           const std::vector<engine::Model>& models);

// `mrcov plot <folder>`: the figures and page again from summary.json and replays/*.csv.
// Returns the files written.
FileList RedrawStudyPage(const std::string& folder);

}  // namespace mrcov::cli
