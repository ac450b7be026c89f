#include "engine/io/shards.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/io/provenance.h"
#include "engine/io/runs_csv.h"
#include "engine/io/scenario_json.h"
#include "engine/io/sha256.h"

namespace mrcov::io {
namespace {

// "shard-I-of-K" as ShardFolder writes it -> (I, K); false for any other name.
bool ParseShardFolderName(const std::string& name, Shard& shard) {
  const std::string prefix = "shard-";
  const size_t of = name.find("-of-");
  if (name.rfind(prefix, 0) != 0 || of == std::string::npos) return false;
  if (!ParseWhole(name.substr(prefix.size(), of - prefix.size()), shard.index) ||
      !ParseWhole(name.substr(of + 4), shard.count) || shard.index < 1 ||
      shard.index > shard.count || shard.count > kMaxShards) {
    return false;
  }
  return ShardFolder("", shard) == "/" + name;  // no leading zeros, no signs
}

// A string of 64 lowercase hex digits.
bool IsSha256(const std::string& text) {
  return text.size() == 64 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

std::string RequiredString(JsonReader& reader, const char* key, bool sha256 = false) {
  const nlohmann::json& value = reader.Raw(key);
  if (!value.is_string() || (sha256 && !IsSha256(value.get<std::string>()))) {
    reader.Fail(key, sha256 ? "a SHA-256 (64 lowercase hex digits)" : "a string", value);
  }
  return value.get<std::string>();
}

size_t RequiredCount(JsonReader& reader, const char* key) {
  const nlohmann::json& value = reader.Raw(key);
  if (!value.is_number_unsigned()) reader.Fail(key, "a non-negative integer", value);
  return value.get<size_t>();
}

ShardManifest ReadManifest(const std::string& file) {
  const nlohmann::json j = ParseJson(ReadFile(file), file);
  JsonReader top(j, file, "");
  ShardManifest m;
  m.study = RequiredString(top, "study");
  m.fingerprint = RequiredString(top, "fingerprint", true);
  JsonReader files = top.Object("sha256");
  m.runs_sha256 = RequiredString(files, "runs.csv", true);
  m.timing_sha256 = RequiredString(files, "timing.csv", true);
  files.Finish();
  JsonReader build = top.Object("build");
  m.version = RequiredString(build, "version");
  m.commit = RequiredString(build, "commit");
  m.instruction_set = RequiredString(build, "instruction_set");
  build.Finish();
  JsonReader shard = top.Object("shard");
  m.shard.index = RequiredCount(shard, "index");
  m.shard.count = RequiredCount(shard, "count");
  shard.Finish();
  JsonReader jobs = top.Object("jobs");
  m.jobs.begin = RequiredCount(jobs, "begin");
  m.jobs.end = RequiredCount(jobs, "end");
  m.study_jobs = RequiredCount(jobs, "of");
  jobs.Finish();
  JsonReader info = top.Object("run_info");
  info.Read("threads", m.threads);
  info.Read("wall_seconds", m.wall_seconds);
  double peak = 0.0;
  info.Read("peak_resident_bytes", peak);
  m.peak_resident_bytes = static_cast<long long>(peak);
  info.Finish();
  top.Finish();
  return m;
}

std::string ShardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

std::string RangeText(const engine::JobRange& r) {
  return "jobs [" + std::to_string(r.begin) + ", " + std::to_string(r.end) + ")";
}

// Reads `path` line by line; a missing file is an InputError.
class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    RequireNotDirectory(path);
    if (!in_) throw InputError(path + ": cannot be read");
  }
  // The next line without its newline; false at the end.
  bool Next(std::string& line) {
    // std::getline, but refusing a line longer than kMaxInputBytes (a file of no newlines,
    // such as /dev/zero, would be read whole).
    line.clear();
    ++number_;
    std::streambuf& buffer = *in_.rdbuf();
    using Traits = std::char_traits<char>;
    Traits::int_type c = Traits::eof();
    while (!Traits::eq_int_type(c = buffer.sbumpc(), Traits::eof()) && c != '\n') {
      if (line.size() == kMaxInputBytes) {
        throw InputError(Where(), "(line)", "a line of at most " + BytesText(kMaxInputBytes),
                         "a longer one");
      }
      line += Traits::to_char_type(c);
    }
    const bool last = Traits::eq_int_type(c, Traits::eof());
    if (last && line.empty()) {
      --number_;
      return false;
    }
    hash_.Add(last ? line : line + "\n");
    return true;
  }
  std::string Where() const { return path_ + ":" + std::to_string(std::max<size_t>(number_, 1)); }
  // Reads to the end and checks the file's SHA-256 against its manifest's.
  void CheckHash(const std::string& expected, const std::string& manifest, const std::string& key) {
    std::string line;
    while (Next(line)) {
    }
    if (hash_.Hex() != expected) {
      throw InputError(manifest, key,
                       "the SHA-256 of " + path_ + " as the shard wrote it (\"" + expected + "\")",
                       "\"" + hash_.Hex() + "\": the file changed after the shard finished");
    }
  }

 private:
  std::string path_;
  std::ifstream in_;
  size_t number_ = 0;
  Sha256 hash_;
};

// The first line of `lines` must be `header` (with its newline); names the first column that
// differs otherwise.
void CheckHeader(Lines& lines, const std::string& header) {
  std::string line;
  const bool read = lines.Next(line);
  if (read && line + "\n" == header) return;
  const std::vector<std::string> want = SplitCsvLine(header.substr(0, header.size() - 1));
  const std::vector<std::string> got = read ? SplitCsvLine(line) : std::vector<std::string>{};
  size_t c = 0;
  while (c < want.size() && c < got.size() && want[c] == got[c]) ++c;
  throw InputError(lines.Where(), "(header)",
                   c < want.size() ? "column " + std::to_string(c + 1) + " \"" + want[c] + "\""
                                   : std::to_string(want.size()) + " columns",
                   !read            ? "an empty file"
                   : c < got.size() ? "\"" + got[c] + "\"" +
                                          (c < want.size() && got[c] == want[c] + "\r"
                                               ? " (Windows line endings: \\r\\n)"
                                               : "")
                                    : std::to_string(got.size()) + " columns");
}

}  // namespace

engine::JobRange ShardJobs(size_t jobs, const Shard& shard) {
  // Boundaries at floor(jobs * i / K), in a form that cannot overflow.
  auto boundary = [&](size_t i) {
    return jobs / shard.count * i + jobs % shard.count * i / shard.count;
  };
  return {boundary(shard.index - 1), boundary(shard.index)};
}

std::string ShardFolder(const std::string& study_folder, const Shard& shard) {
  return study_folder + "/shard-" + std::to_string(shard.index) + "-of-" +
         std::to_string(shard.count);
}

std::string StudyFingerprint(const engine::Study& study) {
  nlohmann::json j;
  j["name"] = study.name;
  j["algorithms"] = nlohmann::json::array();
  for (engine::Algorithm a : study.algorithms) j["algorithms"].push_back(engine::AlgorithmName(a));
  j["seeds"] = {{"count", study.seed_count}, {"base", study.base_seed}};
  j["axes"] = study.axes;
  j["points"] = nlohmann::json::array();
  for (const engine::StudyPoint& p : study.points) {
    j["points"].push_back({{"values", p.axis_values}, {"scenario", ScenarioToJson(p.scenario)}});
  }
  return Sha256Hex(j.dump());
}

void WriteShardManifest(const std::string& folder, const ShardManifest& m) {
  const nlohmann::json j = {
      {"study", m.study},
      {"fingerprint", m.fingerprint},
      {"sha256", {{"runs.csv", m.runs_sha256}, {"timing.csv", m.timing_sha256}}},
      {"build",
       {{"version", m.version}, {"commit", m.commit}, {"instruction_set", m.instruction_set}}},
      {"shard", {{"index", m.shard.index}, {"count", m.shard.count}}},
      {"jobs", {{"begin", m.jobs.begin}, {"end", m.jobs.end}, {"of", m.study_jobs}}},
      {"run_info",
       {{"threads", m.threads},
        {"wall_seconds", m.wall_seconds},
        {"peak_resident_bytes", m.peak_resident_bytes}}}};
  WriteFileAtomically(folder + "/shard.json", j.dump(2) + "\n");
}

ShardManifest ManifestOf(const engine::Study& study, const Shard& shard) {
  ShardManifest m;
  m.shard = shard;
  m.study_jobs = engine::JobCount(study);
  m.jobs = ShardJobs(m.study_jobs, shard);
  m.study = study.name;
  m.fingerprint = StudyFingerprint(study);
  m.version = MrcovVersion();
  m.commit = GitCommit();
  m.instruction_set = InstructionSet();
  return m;
}

void RemoveShardManifest(const std::string& folder) {
  std::filesystem::remove(folder + "/shard.json");
}

std::vector<ShardManifest> FindShards(const std::string& study_folder, const engine::Study& study) {
  std::map<size_t, std::vector<size_t>> indices_by_count;
  if (std::filesystem::is_directory(study_folder)) {
    for (const auto& entry : std::filesystem::directory_iterator(study_folder)) {
      Shard s;
      if (entry.is_directory() && ParseShardFolderName(entry.path().filename().string(), s)) {
        indices_by_count[s.count].push_back(s.index);
      }
    }
  }
  if (indices_by_count.empty()) {
    throw InputError(study_folder + ": expected shard folders shard-I-of-K (from `mrcov sweep " +
                     "--shard I/K`), found none");
  }
  if (indices_by_count.size() > 1) {
    std::string counts;
    for (const auto& [count, indices] : indices_by_count) {
      counts += (counts.empty() ? "" : ", ") + std::to_string(count);
    }
    throw InputError(study_folder + ": expected the shards of one split, found shards of " +
                     counts + ": remove the folders of the others");
  }
  const size_t count = indices_by_count.begin()->first;
  const size_t jobs = engine::JobCount(study);
  const ShardManifest own = ManifestOf(study, {1, count});
  std::vector<ShardManifest> shards;
  constexpr size_t kMissingNamed = 10;
  size_t n_missing = 0;
  std::string missing;
  for (size_t i = 1; i <= count; ++i) {
    const Shard shard{i, count};
    const std::string folder = ShardFolder(study_folder, shard);
    const std::string file = folder + "/shard.json";
    if (!std::filesystem::exists(file)) {
      if (++n_missing <= kMissingNamed) {
        missing += (missing.empty() ? "" : ", ") + ShardText(shard) +
                   (std::filesystem::exists(folder) ? " (unfinished)" : "");
      }
      continue;
    }
    ShardManifest m = ReadManifest(file);
    if (m.fingerprint != own.fingerprint) {
      throw InputError(file, "fingerprint",
                       "the fingerprint of study \"" + study.name + "\" as given (" +
                           own.fingerprint + "): the same study file, changes and --seeds",
                       "\"" + m.fingerprint + "\" (study \"" + m.study + "\")");
    }
    if (m.version != own.version || m.commit != own.commit ||
        m.instruction_set != own.instruction_set) {
      throw InputError(file, "build",
                       "a shard run by this binary (mrcov " + own.version + ", commit " +
                           own.commit + ", " + own.instruction_set +
                           "): other builds differ in the last bits of the results",
                       "mrcov " + m.version + ", commit " + m.commit + ", " + m.instruction_set);
    }
    if (m.shard.index != i || m.shard.count != count) {
      throw InputError(file, "shard", "shard " + ShardText(shard) + " (its folder's name)",
                       "shard " + ShardText(m.shard));
    }
    const engine::JobRange expected = ShardJobs(jobs, shard);
    if (m.study_jobs != jobs || m.jobs.begin != expected.begin || m.jobs.end != expected.end) {
      throw InputError(file, "jobs",
                       "shard " + ShardText(shard) + " of " + std::to_string(jobs) + " jobs, " +
                           RangeText(expected),
                       "shard " + ShardText(m.shard) + " of " + std::to_string(m.study_jobs) +
                           " jobs, " + RangeText(m.jobs));
    }
    shards.push_back(m);
  }
  if (!missing.empty()) {
    if (n_missing > kMissingNamed) {
      missing += " and " + std::to_string(n_missing - kMissingNamed) + " more";
    }
    throw InputError(study_folder + ": expected all " + std::to_string(count) +
                     " shards finished, missing " + missing + ": run `mrcov sweep --shard I/" +
                     std::to_string(count) + "` for each");
  }
  return shards;
}

void ReadShardRuns(const std::string& study_folder, const engine::Study& study,
                   const std::vector<ShardManifest>& shards,
                   const std::function<void(const engine::JobResult&)>& on_result) {
  const RunsCsv csv(study);
  for (const ShardManifest& m : shards) {
    const std::string folder = ShardFolder(study_folder, m.shard);
    Lines runs(folder + "/runs.csv");
    Lines timing(folder + "/timing.csv");
    std::string runs_line, timing_line;
    CheckHeader(runs, csv.Header());
    CheckHeader(timing, RunsCsv::TimingHeader());
    for (size_t job = m.jobs.begin; job < m.jobs.end; ++job) {
      if (!runs.Next(runs_line)) {
        throw InputError(
            runs.Where(), "(rows)",
            std::to_string(m.jobs.end - m.jobs.begin) + " rows, one per job of the shard",
            std::to_string(job - m.jobs.begin));
      }
      if (!timing.Next(timing_line)) {
        throw InputError(
            timing.Where(), "(rows)",
            std::to_string(m.jobs.end - m.jobs.begin) + " rows, one per job of the shard",
            std::to_string(job - m.jobs.begin));
      }
      on_result(csv.Parse(job, runs_line, runs.Where(), timing_line, timing.Where()));
    }
    if (runs.Next(runs_line)) {
      throw InputError(
          runs.Where(), "(rows)",
          "the end of the file after " + std::to_string(m.jobs.end - m.jobs.begin) + " rows",
          "\"" + runs_line.substr(0, 60) + "\"");
    }
    const std::string manifest = folder + "/shard.json";
    runs.CheckHash(m.runs_sha256, manifest, "sha256.runs.csv");
    timing.CheckHash(m.timing_sha256, manifest, "sha256.timing.csv");
  }
}

}  // namespace mrcov::io
