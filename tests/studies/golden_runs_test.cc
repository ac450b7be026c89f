// The golden hashes: runs.csv of every report study at 200 seeds, byte for byte what it was when
// tests/studies/golden_runs.txt recorded it for this build's instruction set. Any change of
// results fails here, however small (the sums of AVX-512, AVX2 and scalar builds differ in their
// last bits, so each instruction set has hashes of its own; one without is skipped).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "engine/io/provenance.h"
#include "engine/io/sha256.h"
#include "tests/cli/process.h"

namespace mrcov {
namespace {

namespace fs = std::filesystem;

// study -> SHA-256 of its runs.csv, for one instruction set.
std::map<std::string, std::string> RecordedHashes(const std::string& instruction_set) {
  std::ifstream in(fs::path(MRCOV_SOURCE_DIR) / "tests/studies/golden_runs.txt");
  std::map<std::string, std::string> hashes;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string isa, study, hash;
    fields >> isa >> study >> hash;
    if (isa == instruction_set) hashes[study] = hash;
  }
  return hashes;
}

TEST(GoldenRuns, ReportStudiesAndVariantsAreUnchanged) {
  const std::map<std::string, std::string> recorded = RecordedHashes(io::InstructionSet());
  if (recorded.empty()) {
    GTEST_SKIP() << "no golden hashes recorded for instruction set " << io::InstructionSet();
  }
  const fs::path dir = test::TestDirectory();
  const std::string source = MRCOV_SOURCE_DIR;
  const test::Process report = test::RunMrcov(
      {"sweep", source + "/studies/report.json", "--seeds", "200", "--out", dir.string()}, dir);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  for (const char* variant : {"robots_12", "robots_60", "uniform", "drift"}) {
    const test::Process p = test::RunMrcov(
        {"sweep", source + "/tests/studies/golden/" + variant + ".json", "--out", dir.string()},
        dir);
    ASSERT_EQ(p.exit_code, 0) << variant << ": " << p.err;
  }
  size_t studies = 0;
  for (const auto& [study, hash] : recorded) {
    if (study.rfind("trace_", 0) == 0) continue;
    ++studies;
    EXPECT_EQ(io::Sha256Hex(test::ReadText(dir / study / "runs.csv")), hash)
        << study << ": runs.csv differs from the recorded one";
  }
  EXPECT_EQ(studies, 9u);
}

// The trace of single runs, every iteration of every robot, obstacle and objective: the
// reference scenario with each algorithm at one seed with obstacle and sensing noise.
TEST(GoldenRuns, TracesOfFixedRunsAreUnchanged) {
  const std::map<std::string, std::string> recorded = RecordedHashes(io::InstructionSet());
  if (recorded.empty()) {
    GTEST_SKIP() << "no golden hashes recorded for instruction set " << io::InstructionSet();
  }
  const fs::path dir = test::TestDirectory();
  size_t traces = 0;
  for (const char* algorithm : {"existing", "modified"}) {
    const fs::path trace = dir / (std::string(algorithm) + ".csv");
    const test::Process p = test::RunMrcov(
        {"run", "--algorithm", algorithm, "--seed", "12345", "--trace", trace.string()}, dir);
    ASSERT_EQ(p.exit_code, 0) << p.err;
    const auto hash = recorded.find(std::string("trace_") + algorithm);
    ASSERT_NE(hash, recorded.end()) << "no hash recorded for trace_" << algorithm;
    EXPECT_EQ(io::Sha256Hex(test::ReadText(trace)), hash->second)
        << algorithm << ": the trace differs from the recorded one";
    ++traces;
  }
  EXPECT_EQ(traces, 2u);
}

}  // namespace
}  // namespace mrcov
