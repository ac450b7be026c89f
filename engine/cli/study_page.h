#pragma once
// The study page: results/sweeps/<study>/index.html (description, provenance, the summary tables,
// every sweep figure and an animated replay of one representative run per (point,
// algorithm)) and results/sweeps/<study>/figures/*.svg, drawn from summary.json and the
// representative traces in replays/. `mrcov sweep` writes them at the end of a complete sweep;
// `mrcov plot results/sweeps/<study>/` draws them again from the files, to the same bytes. Both
// read summary.json element by element and write the page as it is drawn, one figure and one replay
// at a time: a study of thousands of points holds its statistics, not its JSON, traces and
// pages.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/plot/sweep_figures.h"
#include "engine/study.h"

namespace mrcov::cli {

// "replays/point<P>_<algorithm>.csv", relative to the study's folder.
std::string ReplayFileName(size_t point, const std::string& algorithm);

// What the page draws from a summary.json.
struct StudySummary {
  nlohmann::json head;                 // summary.json without its results and points' scenarios
  std::vector<std::string> scenarios;  // (n_points) each point's scenario as JSON text, or ""
  plot::SweepData data;                // its statistics as plot data
};

// Reads summary.json `file` element by element. InputError naming the file and what is missing.
StudySummary ReadStudySummary(const std::string& file);

// The end of a complete sweep: reruns seed index 0 of every (point, algorithm) with a trace,
// then writes replays/*.csv, figures/*.svg and index.html, all or none. Returns the page's
// path.
std::string WriteStudyPage(const std::string& folder, const engine::Study& study,
                           const std::vector<engine::Model>& models);

// `mrcov plot <folder>`: the figures and page again from summary.json and replays/*.csv.
// Returns the files written.
std::vector<std::string> RedrawStudyPage(const std::string& folder);

}  // namespace mrcov::cli
