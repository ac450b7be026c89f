#pragma once
// The arguments shared by the commands that take a study: STUDY.json, PATH=VALUE changes,
// --seeds, --threads, --out, and each command's own valued options.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/io/study_json.h"
#include "engine/resources.h"
#include "engine/study.h"

namespace mrcov::cli {

struct StudyArguments {
  std::string file;
  io::StudyChanges changes;
  int threads = 0;                           // 0: all cores
  std::string out = "results/sweeps";        // git ignores it: the committed results/ is references
  std::map<std::string, std::string> extra;  // the command's own options, by name
  std::set<std::string> switches;            // the command's own switches given
  // --memory-limit, checked by LoadStudies for the commands that run the studies (not merge).
  engine::ResourceLimits limits;
  bool runs = true;
};

// --memory-limit's value: a byte count, optionally with a suffix K, M, G or T (powers of 1024),
// or "unlimited". Throws InputError otherwise.
uint64_t ParseMemoryLimit(const std::string& text);

StudyArguments ParseStudyArguments(const std::vector<std::string>& args, const char* command,
                                   const std::set<std::string>& extra_options = {},
                                   const std::set<std::string>& extra_switches = {});

// The studies of the file (several for a suite), each read and checked; for the commands that
// run them, also against the resource limits on the threads the sweep would use.
std::vector<engine::Study> LoadStudies(const StudyArguments& a);

}  // namespace mrcov::cli
