// Sharded sweeps: `mrcov sweep --shard I/K` runs one part of a study, `mrcov merge` puts the K
// parts together. The merged outputs must be the unsharded sweep's byte for byte, for any shard
// count and any order the shards ran in; a missing, foreign or altered shard is refused with
// exit code 2 and nothing written.

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/io/shards.h"
#include "tests/cli/process.h"

namespace mrcov {
namespace {

using nlohmann::json;
using test::fs::path;

// The reference scenario shortened to 60 iterations, two obstacle starts (a quoted CSV
// column), both algorithms, 8 seeds: 32 runs.
constexpr const char* kStudy = R"({
  "name": "det",
  "description": "sharding check",
  "algorithms": ["existing", "modified"],
  "seeds": {"count": 8, "base": 3},
  "overrides": {"iterations": 60},
  "grid": {"obstacles[0].start": [[1, 4], [2, 3]]}
})";
constexpr size_t kJobs = 32;

// timing.csv without its times: which job each row is.
std::string JobColumns(const path& timing) {
  std::string jobs;
  const std::string text = test::ReadText(timing);
  for (size_t at = 0; at < text.size();) {
    const size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    // point, algorithm, seed: the timings after them differ from run to run.
    size_t cut = 0;
    for (int field = 0; field < 3 && cut != std::string::npos; ++field) {
      cut = line.find(',', cut == 0 ? 0 : cut + 1);
    }
    jobs += line.substr(0, cut) + "\n";
    at = end + 1;
  }
  return jobs;
}

json SummaryWithoutRunInfo(const path& folder) {
  json j = json::parse(test::ReadText(folder / "summary.json"));
  j.erase("run_info");
  return j;
}

test::Process Mrcov(const path& dir, std::vector<std::string> args) {
  return test::RunMrcov(args, dir);
}

// Runs every shard of a K-way split of the study into `out`, in the given order.
void RunShards(const path& dir, const path& out, size_t count, const std::vector<size_t>& order) {
  for (size_t index : order) {
    const std::string shard = std::to_string(index) + "/" + std::to_string(count);
    const test::Process p = Mrcov(dir, {"sweep", (dir / "det.json").string(), "--shard", shard,
                                        "--threads", index % 2 ? "1" : "2", "--out", out.string()});
    ASSERT_EQ(p.exit_code, 0) << shard << ": " << p.err;
  }
}

std::vector<size_t> AllShards(size_t count, bool reversed) {
  std::vector<size_t> order;
  for (size_t i = 1; i <= count; ++i) order.push_back(reversed ? count + 1 - i : i);
  return order;
}

TEST(ShardJobsTest, SplitsEveryJobOnceInOrder) {
  for (size_t jobs :
       {size_t{0}, size_t{1}, size_t{7}, size_t{32}, size_t{1000003}, size_t{1} << 62}) {
    for (size_t count : {size_t{1}, size_t{2}, size_t{3}, size_t{5}, size_t{40}, size_t{1000000}}) {
      size_t next = 0;
      const size_t small = jobs / count;
      for (size_t i = 1; i <= count; ++i) {
        const engine::JobRange r = io::ShardJobs(jobs, {i, count});
        ASSERT_EQ(r.begin, next) << jobs << " jobs, shard " << i << "/" << count;
        ASSERT_GE(r.end - r.begin, small);
        ASSERT_LE(r.end - r.begin, small + 1);
        next = r.end;
      }
      EXPECT_EQ(next, jobs) << jobs << " jobs in " << count << " shards";
    }
  }
}

TEST(ShardCliTest, MergedShardsAreTheUnshardedSweepByteForByte) {
  const path dir = test::TestDirectory();
  test::WriteText(dir / "det.json", kStudy);
  const test::Process whole =
      Mrcov(dir, {"sweep", (dir / "det.json").string(), "--out", (dir / "whole").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const path expected = dir / "whole" / "det";

  // One shard, three shards run backwards, five of unequal sizes, more shards than jobs.
  for (size_t count : {size_t{1}, size_t{3}, size_t{5}, size_t{40}}) {
    SCOPED_TRACE("shards: " + std::to_string(count));
    const path out = dir / ("k" + std::to_string(count));
    RunShards(dir, out, count, AllShards(count, count == 3));
    EXPECT_FALSE(test::fs::exists(out / "det" / "summary.json"));  // a shard writes no summary
    const test::Process merge =
        Mrcov(dir, {"merge", (dir / "det.json").string(), "--out", out.string()});
    ASSERT_EQ(merge.exit_code, 0) << merge.err;
    const path merged = out / "det";
    EXPECT_EQ(test::ReadText(merged / "runs.csv"), test::ReadText(expected / "runs.csv"));
    EXPECT_EQ(test::ReadText(merged / "summary.csv"), test::ReadText(expected / "summary.csv"));
    EXPECT_EQ(test::ReadText(merged / "summary.md"), test::ReadText(expected / "summary.md"));
    EXPECT_EQ(merge.out, whole.out);  // the tables printed
    EXPECT_EQ(SummaryWithoutRunInfo(merged).dump(), SummaryWithoutRunInfo(expected).dump());
    const json info = json::parse(test::ReadText(merged / "summary.json"))["run_info"];
    EXPECT_EQ(info["shards"], count);
    EXPECT_EQ(info["runs"], kJobs);
    EXPECT_TRUE(test::fs::exists(merged / "index.html"));
    // timing.csv: the same rows, only the times differ.
    EXPECT_EQ(JobColumns(merged / "timing.csv"), JobColumns(expected / "timing.csv"));
  }
}

// A study that keeps its per-robot metrics only over robots merges byte for byte too, and its
// whole-run metrics are those of the same study keeping every robot's values.
TEST(ShardCliTest, OverRobotsMergesAndKeepsEveryWholeRunMetric) {
  const path base = test::TestDirectory();
  const path each_dir = base / "each";
  const path dir = base / "over";
  test::fs::create_directories(each_dir);
  test::fs::create_directories(dir);
  test::WriteText(each_dir / "det.json", kStudy);
  json over = json::parse(kStudy);
  over["robot_metrics"] = "over_robots";
  test::WriteText(dir / "det.json", over.dump());
  const test::Process each = Mrcov(each_dir, {"sweep", (each_dir / "det.json").string(), "--out",
                                              (each_dir / "whole").string()});
  ASSERT_EQ(each.exit_code, 0) << each.err;
  const test::Process whole =
      Mrcov(dir, {"sweep", (dir / "det.json").string(), "--out", (dir / "whole").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const path expected = dir / "whole" / "det";
  const std::string runs = test::ReadText(expected / "runs.csv");
  EXPECT_EQ(runs.find("collisions_1"), std::string::npos);
  EXPECT_NE(runs.find(",collisions_robots_p90,"), std::string::npos);
  EXPECT_TRUE(test::fs::exists(expected / "figures" / "collisions_over_robots.svg"));
  EXPECT_FALSE(test::fs::exists(expected / "figures" / "collisions_per_robot.svg"));

  RunShards(dir, dir / "k3", 3, AllShards(3, true));
  const test::Process merge =
      Mrcov(dir, {"merge", (dir / "det.json").string(), "--out", (dir / "k3").string()});
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(test::ReadText(dir / "k3" / "det" / "runs.csv"), runs);
  EXPECT_EQ(test::ReadText(dir / "k3" / "det" / "summary.md"),
            test::ReadText(expected / "summary.md"));
  EXPECT_EQ(SummaryWithoutRunInfo(dir / "k3" / "det").dump(),
            SummaryWithoutRunInfo(expected).dump());

  // Whole-run entries: the same in both, cell by cell.
  const json a = SummaryWithoutRunInfo(each_dir / "whole" / "det");
  const json b = SummaryWithoutRunInfo(expected);
  ASSERT_EQ(a["results"].size(), b["results"].size());
  size_t compared = 0;
  for (size_t c = 0; c < a["results"].size(); ++c) {
    std::vector<json> whole_run_a, whole_run_b;
    for (const json& m : a["results"][c]["metrics"]) {
      if (m["robot"].is_null()) whole_run_a.push_back(m);
    }
    for (const json& m : b["results"][c]["metrics"]) {
      EXPECT_TRUE(m["robot"].is_null());
      if (m["name"].get<std::string>().find("_robots_") == std::string::npos) {
        whole_run_b.push_back(m);
      }
    }
    EXPECT_EQ(json(whole_run_a).dump(), json(whole_run_b).dump()) << "cell " << c;
    compared += whole_run_a.size();
  }
  EXPECT_GT(compared, 40u);
}

// The study folder holds nothing but the shards: no runs.csv, no summary, no page.
void ExpectOnlyShards(const path& folder) {
  for (const std::string& name : test::Listing(folder)) {
    EXPECT_EQ(name.rfind("shard-", 0), 0u) << folder << " holds " << name;
  }
}

TEST(ShardCliTest, MergeRefusesMissingForeignOrAlteredShardsAndWritesNothing) {
  const path dir = test::TestDirectory();
  test::WriteText(dir / "det.json", kStudy);
  const std::string study = (dir / "det.json").string();
  auto merge = [&](const path& out) { return Mrcov(dir, {"merge", study, "--out", out.string()}); };

  // No shards at all.
  test::Process p = merge(dir / "none");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-I-of-K"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("found none"), std::string::npos) << p.err;
  EXPECT_FALSE(test::fs::exists(dir / "none"));

  // Shard 2 of 2 never ran; then it ran with other --seeds (another study).
  const path out = dir / "out";
  RunShards(dir, out, 2, {1});
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("missing 2/2"), std::string::npos) << p.err;
  ExpectOnlyShards(out / "det");
  ASSERT_EQ(Mrcov(dir, {"sweep", study, "--shard", "2/2", "--seeds", "4", "--out", out.string()})
                .exit_code,
            0);
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-2-of-2/shard.json: fingerprint: expected"), std::string::npos)
      << p.err;
  ExpectOnlyShards(out / "det");

  // The right shard 2, then one value of one of its rows changed after it finished.
  RunShards(dir, out, 2, {2});
  const path runs = out / "det" / "shard-2-of-2" / "runs.csv";
  const std::string original = test::ReadText(runs);
  std::string altered = original;
  const size_t second_row = altered.find('\n', altered.find('\n') + 1) + 1;
  const size_t row_end = altered.find('\n', second_row);
  const size_t last_comma = altered.rfind(',', row_end);
  // That run's obstacle_exit_iteration, another valid integer: only the hash can tell.
  const std::string exit = altered.substr(last_comma + 1, row_end - last_comma - 1);
  altered.replace(last_comma + 1, exit.size(), exit == "5" ? "6" : "5");
  test::WriteText(runs, altered);
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-2-of-2/shard.json: sha256.runs.csv: expected the SHA-256 of"),
            std::string::npos)
      << p.err;
  ExpectOnlyShards(out / "det");

  // A row cut short is named by file and line.
  test::WriteText(runs, original.substr(0, second_row) + "1,x\n" +
                            original.substr(original.find('\n', second_row) + 1));
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-2-of-2/runs.csv:3: (row): expected"), std::string::npos) << p.err;
  ExpectOnlyShards(out / "det");

  // Windows line endings: the header differs from mrcov's by a carriage return, shown as one
  // (it once read as two identical strings).
  const size_t header_end = original.find('\n');
  test::WriteText(runs, original.substr(0, header_end) + "\r" + original.substr(header_end));
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-2-of-2/runs.csv:1: (header): expected column "), std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find(" \"obstacle_exit_iteration\", found \"obstacle_exit_iteration\\r\" "
                       "(Windows line endings: \\r\\n)\n"),
            std::string::npos)
      << p.err;
  ExpectOnlyShards(out / "det");

  // A shard that did not finish has no manifest.
  test::WriteText(runs, original);
  test::fs::remove(out / "det" / "shard-2-of-2" / "shard.json");
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("missing 2/2 (unfinished)"), std::string::npos) << p.err;

  // Shards of two different splits.
  RunShards(dir, out, 2, {2});
  RunShards(dir, out, 3, {1});
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("found shards of 2, 3"), std::string::npos) << p.err;
  ExpectOnlyShards(out / "det");

  // A shard of another build, and a manifest without a key.
  test::fs::remove_all(out / "det" / "shard-1-of-3");
  const path manifest = out / "det" / "shard-2-of-2" / "shard.json";
  const std::string written = test::ReadText(manifest);
  json other = json::parse(written);
  other["build"]["instruction_set"] = "elsewhere";
  test::WriteText(manifest, other.dump(2));
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard-2-of-2/shard.json: build: expected a shard run by this binary"),
            std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find("found mrcov"), std::string::npos) << p.err;
  other = json::parse(written);
  other.erase("fingerprint");
  test::WriteText(manifest, other.dump(2));
  p = merge(out);
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("shard.json: fingerprint: expected a value, found nothing"),
            std::string::npos)
      << p.err;
  ExpectOnlyShards(out / "det");

  // Once the manifest is back, the same folder merges.
  test::WriteText(manifest, written);
  p = merge(out);
  EXPECT_EQ(p.exit_code, 0) << p.err;

  // Re-running a shard into a merged folder leaves the merged results, a complete set, as they
  // are until the next merge replaces them.
  const std::string merged = test::ReadText(out / "det" / "summary.json");
  ASSERT_FALSE(merged.empty());
  RunShards(dir, out, 2, {1});
  EXPECT_EQ(test::ReadText(out / "det" / "summary.json"), merged);
  EXPECT_TRUE(test::fs::exists(out / "det" / "shard-1-of-2" / "shard.json"));
}

TEST(ShardCliTest, ASuiteMergesOnlyWhenEveryStudysShardsAreSound) {
  const path dir = test::TestDirectory();
  test::WriteText(dir / "det.json", kStudy);
  std::string second = kStudy;
  second.replace(second.find("\"det\""), 5, "\"det2\"");
  test::WriteText(dir / "det2.json", second);
  test::WriteText(dir / "suite.json", R"({"name": "suite", "studies": ["det.json", "det2.json"]})");
  const path out = dir / "out";
  for (const char* shard : {"1/2", "2/2"}) {
    const test::Process p = Mrcov(
        dir, {"sweep", (dir / "suite.json").string(), "--shard", shard, "--out", out.string()});
    ASSERT_EQ(p.exit_code, 0) << p.err;
  }
  // The second study's last shard altered: nothing is merged, not even the first study.
  const path runs = out / "det2" / "shard-2-of-2" / "runs.csv";
  std::string text = test::ReadText(runs);
  text.insert(text.size() - 1, "0");
  test::WriteText(runs, text);
  test::Process p = Mrcov(dir, {"merge", (dir / "suite.json").string(), "--out", out.string()});
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("det2/shard-2-of-2/"), std::string::npos) << p.err;
  ExpectOnlyShards(out / "det");
  ExpectOnlyShards(out / "det2");
}

TEST(ShardCliTest, BadShardOptionExitsTwoAndWritesNothing) {
  const path dir = test::TestDirectory();
  test::WriteText(dir / "det.json", kStudy);
  for (const char* shard : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x", "", "1/20000", "-1/3"}) {
    SCOPED_TRACE(shard);
    const test::Process p = Mrcov(dir, {"sweep", (dir / "det.json").string(), "--shard", shard,
                                        "--out", (dir / "out").string()});
    EXPECT_EQ(p.exit_code, 2);
    EXPECT_NE(p.err.find("command line: --shard: expected I/K with 1 <= I <= K"), std::string::npos)
        << p.err;
    EXPECT_FALSE(test::fs::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace mrcov
