#pragma once
// The arguments shared by the commands that take a study: STUDY.json, PATH=VALUE changes,
// --seeds, --threads, --out, and each command's own valued options.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/io/study_json.h"
#include "engine/study.h"

namespace mrcov::cli {

struct StudyArguments {
  std::string file;
  io::StudyChanges changes;
  int threads = 0;  // 0: all cores
  std::string out = "results";
  std::map<std::string, std::string> extra;  // the command's own options, by name
};

StudyArguments ParseStudyArguments(const std::vector<std::string>& args, const char* command,
                                   const std::set<std::string>& extra_options = {});

// The studies of the file (several for a suite), each read and checked.
std::vector<engine::Study> LoadStudies(const StudyArguments& a);

}  // namespace mrcov::cli
