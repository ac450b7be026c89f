#include "engine/cli/study_arguments.h"

#include <filesystem>

#include "engine/batch.h"
#include "engine/cli/arguments.h"
#include "engine/io/input_error.h"
#include "engine/study.h"

namespace mrcov::cli {

namespace {

// Throws InputError unless `out` is a folder or can be made one: it, or the nearest of its
// parents that exists, is a folder.
void RequireFolderOrNew(const std::string& out) {
  namespace fs = std::filesystem;
  if (out.empty()) throw io::InputError("command line: --out: expected a folder, found \"\"");
  std::error_code error;
  fs::path existing = out;
  while (!existing.empty() && !fs::exists(existing, error)) existing = existing.parent_path();
  if (existing.empty() || fs::is_directory(existing, error)) return;
  throw io::InputError("command line: --out: expected a folder or a new one, found \"" + out +
                       "\"" +
                       (existing == fs::path(out) ? "" : ", under \"" + existing.string() + "\"") +
                       ", which is not a folder");
}

}  // namespace

StudyArguments ParseStudyArguments(const std::vector<std::string>& args, const char* command,
                                   const std::set<std::string>& extra_options,
                                   const std::set<std::string>& extra_switches) {
  std::set<std::string> valued = {"--seeds", "--threads", "--out"};
  const bool runs = std::string(command) != "merge";
  if (runs) valued.insert("--memory-limit");
  valued.insert(extra_options.begin(), extra_options.end());
  const Arguments a(args, valued, extra_switches);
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
    if (*seeds < 1 || *seeds > static_cast<uint64_t>(engine::kMaxSeedCount)) {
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
  if (const auto out = a.Value("--out")) {
    parsed.out = *out;
    RequireFolderOrNew(parsed.out);
  }
  parsed.runs = runs;
  if (const auto limit = runs ? a.Value("--memory-limit") : std::nullopt) {
    parsed.limits.memory_bytes = ParseMemoryLimit(*limit);
  }
  for (const std::string& option : extra_switches) {
    if (a.Has(option)) parsed.switches.insert(option);
  }
  for (const std::string& option : extra_options) {
    if (const auto value = a.Value(option)) parsed.extra[option] = *value;
  }
  return parsed;
}

uint64_t ParseMemoryLimit(const std::string& text) {
  if (text == "unlimited") return engine::kUnlimitedMemory;
  const io::InputError bad(
      "command line: --memory-limit: expected a byte count >= 1 (suffix K, M, G or T allowed) "
      "or \"unlimited\", found \"" +
      text + "\"");
  size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const std::string suffix = text.substr(digits);
  int shift = 0;
  if (suffix == "K") {
    shift = 10;
  } else if (suffix == "M") {
    shift = 20;
  } else if (suffix == "G") {
    shift = 30;
  } else if (suffix == "T") {
    shift = 40;
  } else if (!suffix.empty()) {
    throw bad;
  }
  if (digits == 0 || digits > 15) throw bad;
  const uint64_t value = std::stoull(text.substr(0, digits));
  if (value == 0) throw bad;
  return value << shift;
}

namespace {

// Whether `file` lies inside `folder` (both as they resolve, through links).
bool Inside(const std::string& file, const std::string& folder) {
  std::error_code error_file, error_folder;
  const std::filesystem::path f = std::filesystem::weakly_canonical(file, error_file);
  const std::filesystem::path d = std::filesystem::weakly_canonical(folder, error_folder);
  if (error_file || error_folder) return false;
  auto it = f.begin();
  for (auto part = d.begin(); part != d.end(); ++part, ++it) {
    if (part->empty()) continue;  // a trailing separator
    if (it == f.end() || *it != *part) return false;
  }
  return it != f.end();
}

// A study's results replace the folder <out>/<study>: an input inside it would go with them.
void RefuseInputsInResults(const StudyArguments& a, const std::vector<engine::Study>& studies) {
  for (const engine::Study& study : studies) {
    const std::string folder = a.out + "/" + study.name;
    for (const std::string& input : {a.file, study.file, study.scenario_file}) {
      if (input.empty() || !Inside(input, folder)) continue;
      throw io::InputError(
          "command line: --out: expected a folder whose study folders hold "
          "none of the files read, found \"" +
          input + "\" inside \"" + folder + "\", which the results of " + study.name + " replace");
    }
  }
}

}  // namespace

std::vector<engine::Study> LoadStudies(const StudyArguments& a) {
  std::vector<engine::Study> studies = io::LoadSuite(a.file, a.changes);
  RefuseInputsInResults(a, studies);
  for (const engine::Study& study : studies) {
    if (a.runs) io::RequireStudyFits(study, engine::EffectiveThreadCount(a.threads), a.limits);
  }
  return studies;
}

}  // namespace mrcov::cli
