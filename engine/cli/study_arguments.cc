#include "engine/cli/study_arguments.h"

#include "engine/cli/arguments.h"
#include "engine/io/input_error.h"

namespace mrcov::cli {

StudyArguments ParseStudyArguments(const std::vector<std::string>& args, const char* command,
                                   const std::set<std::string>& extra_options) {
  std::set<std::string> valued = {"--seeds", "--threads", "--out"};
  valued.insert(extra_options.begin(), extra_options.end());
  const Arguments a(args, valued, {});
  StudyArguments parsed;
  const std::string where = std::string("command line: ") + command;
  for (const std::string& p : a.positional()) {
    if (p.find('=') != std::string::npos) {
      parsed.changes.assignments.push_back(p);
    } else if (parsed.file.empty()) {
      parsed.file = p;
    } else {
      throw io::InputError(where +
                           ": expected one study file and PATH=VALUE changes, found a second "
                           "file \"" +
                           p + "\"");
    }
  }
  if (parsed.file.empty()) throw io::InputError(where + ": expected a study file, found nothing");
  if (const auto seeds = a.Unsigned("--seeds")) {
    if (*seeds < 1 || *seeds > 100000000) {
      throw io::InputError("command line: --seeds: expected an integer in [1, 1e8], found " +
                           std::to_string(*seeds));
    }
    parsed.changes.seed_count = static_cast<int>(*seeds);
  }
  if (const auto threads = a.Unsigned("--threads")) {
    if (*threads < 1 || *threads > 1024) {
      throw io::InputError("command line: --threads: expected an integer in [1, 1024], found " +
                           std::to_string(*threads));
    }
    parsed.threads = static_cast<int>(*threads);
  }
  if (const auto out = a.Value("--out")) parsed.out = *out;
  for (const std::string& option : extra_options) {
    if (const auto value = a.Value(option)) parsed.extra[option] = *value;
  }
  return parsed;
}

std::vector<engine::Study> LoadStudies(const StudyArguments& a) {
  return io::LoadSuite(a.file, a.changes);
}

}  // namespace mrcov::cli
