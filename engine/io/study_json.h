#pragma once
// Study files (studies/*.json): loaded, validated and expanded into engine::Study.
//
//   {
//     "name": "aggressiveness",              // [A-Za-z0-9_-]+, names the output folder
//     "description": "...",
//     "scenario": "base.json" | { ... },      // optional: a path relative to this file, or
//                                             // inline; absent: the reference scenario
//     "overrides": {"avoidance.safety_margin": 3},
//     "algorithms": ["existing", "modified"],
//     "seeds": {"count": 1000, "base": 0,    // "streams": "common" (default: every algorithm
//               "streams": "common"},        // and point meets the same noise at a seed
//                                             // index) or "independent"
//     "comparisons": [...],                   // paired differences to keep: comparison_json.h
//     "grid": {"obstacles[0].aggressiveness": [1, 5, 9]}    // product of the axes, or
//     "grid": [{"a": [1, 2]}, {"b": [x, y], "c": [u, v]}]    // product of groups, each zipped
//   }
//
// A suite file {"name": ..., "description": ..., "studies": ["a.json", ...]} lists studies to
// run one after the other.

#include <optional>
#include <string>
#include <vector>

#include "engine/resources.h"
#include "engine/study.h"

namespace mrcov::io {

// Changes from the command line: "PATH=VALUE" overrides a base-scenario field after the
// file's overrides; "PATH=V1,V2,..." adds an axis after the file's grid.
struct StudyChanges {
  std::vector<std::string> assignments;
  std::optional<int> seed_count;  // --seeds
  // false: the study's comparisons are left out (a command that does not use them need not
  // keep them, nor meet their cap on comparisons x seeds).
  bool comparisons = true;
};

engine::Study LoadStudy(const std::string& file, const StudyChanges& changes = {});

// A study from its JSON text; `file` names it in errors and is the folder a scenario given by
// file name is found beside (a bare name: the working folder).
engine::Study StudyFromText(const std::string& text, const std::string& file,
                            const StudyChanges& changes = {});

// The study files a suite lists (paths resolved against the suite's folder), or just `file`
// when it is a plain study.
std::vector<std::string> StudyFilesOf(const std::string& file);

// LoadStudy of every study of StudyFilesOf(file), in order. Each study writes the folder of
// its name, so two of one name (the same file listed twice, or two files) are an InputError
// naming the suite, both study files and the name.
std::vector<engine::Study> LoadSuite(const std::string& file, const StudyChanges& changes = {});

// Throws InputError naming the study file, the grid point and the scenario field when a point's
// runs, `threads` at a time, would exceed `limits`.
void RequireStudyFits(const engine::Study& study, int threads,
                      const engine::ResourceLimits& limits);

}  // namespace mrcov::io
