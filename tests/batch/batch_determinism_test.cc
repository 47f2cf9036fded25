// How a batch is split over workers does not change what it records
// (docs/determinism.md): the same small suite run by the built `roboflow
// batch` with real `roboflow run` workers, with --jobs 1, with --jobs 2, and
// as two --shard runs merged, and with fork + exec workers instead of forked
// ones, gives the same records (apart from wall_time, started, host and
// max_rss_mb),
// the same traces and the same trace images, bit for bit.

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fixture.h"
#include "roboflow/test_support/process.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Lines;
using testing::ReadText;
using testing::Scratch;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

// Four short jobs of the paper's loop (one look each, ~1 s simulated).
std::string SmallSuite() {
  const std::string folder = kScenarios.string();
  return "roboflow_suite: 1\nname: split\nentries:\n  - program: " + folder +
         "/blocks_in_box.flow.yaml\n    scenarios: [" + folder + "/zero_blocks.scenario.yaml, " + folder +
         "/big_block.scenario.yaml]\n    seeds: 2\n";
}

// `roboflow ARGS` in `dir` with the real worker; its exit code (-1 when it
// did not exit). What it printed is appended to dir/log.txt. `exec` is the
// value of ROBOFLOW_BATCH_EXEC ("1": fork + exec workers).
int Roboflow(const Scratch& dir, const std::string& args, const std::string& exec = "") {
  const test_support::Ran ran = test_support::RunRoboflow(
      args, {.directory = dir.path(),
             .environment = {{"LP_NUM_THREADS", "1"}, {"ROBOFLOW_BATCH_EXEC", exec}},
             .unset = {"ROBOFLOW_BATCH_WORKER"}});
  std::ofstream(dir.path() / "log.txt", std::ios::app) << ran.out << ran.err;
  return ran.exit_code;
}

// A batch folder's records by job id, without the wall-clock time and peak memory.
std::map<std::string, json> Records(const fs::path& batch) {
  std::map<std::string, json> records;
  for (const std::string& line : Lines(ReadText(batch / "results.jsonl"))) {
    json record = json::parse(line);
    record.erase("wall_time");
    record.erase("started");  // when and where the batch started the worker
    record.erase("host");
    record.erase("max_rss_mb");  // measured, like wall_time
    records[record["job"].get<std::string>()] = record;
  }
  return records;
}

// Every file a job wrote apart from result.json (which holds wall_time; its
// record is compared instead): the trace, the worker's log, the images.
std::map<std::string, std::string> JobFiles(const fs::path& batch, const std::string& job) {
  std::map<std::string, std::string> files;
  const fs::path folder = batch / "jobs" / job;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().filename() == "result.json") continue;
    files[entry.path().lexically_relative(folder).string()] = ReadText(entry.path());
  }
  return files;
}

TEST(BatchDeterminism, JobsOneJobsTwoMergedShardsAndExecWorkersRecordTheSame) {
  Scratch dir;
  dir.Write("split.suite.yaml", SmallSuite());
  ASSERT_EQ(Roboflow(dir, "batch split.suite.yaml --jobs 1 --out one"), 0) << ReadText(dir / "log.txt");
  ASSERT_EQ(Roboflow(dir, "batch split.suite.yaml --jobs 2 --out two"), 0) << ReadText(dir / "log.txt");
  ASSERT_EQ(Roboflow(dir, "batch split.suite.yaml --jobs 1 --shard 1/2 --out shard1"), 0)
      << ReadText(dir / "log.txt");
  ASSERT_EQ(Roboflow(dir, "batch split.suite.yaml --jobs 1 --shard 2/2 --out shard2"), 0)
      << ReadText(dir / "log.txt");
  ASSERT_EQ(Roboflow(dir, "merge shard1 shard2 -o merged"), 0) << ReadText(dir / "log.txt");
  // Workers forked from the coordinator (the default, above) and fork +
  // exec of `roboflow run` (docs/batch.md "The worker") record the same.
  ASSERT_EQ(Roboflow(dir, "batch split.suite.yaml --jobs 2 --out exec", "1"), 0) << ReadText(dir / "log.txt");

  const std::map<std::string, json> one = Records(dir / "one");
  ASSERT_EQ(one.size(), 4u);
  // Each shard ran half of the jobs.
  EXPECT_EQ(Records(dir / "shard1").size(), 2u);
  EXPECT_EQ(Records(dir / "shard2").size(), 2u);
  for (const char* other : {"two", "merged", "exec"}) {
    const std::map<std::string, json> records = Records(dir / other);
    ASSERT_EQ(records.size(), one.size()) << other;
    for (const auto& [job, record] : one) {
      ASSERT_TRUE(records.contains(job)) << other << " has no record of " << job;
      EXPECT_EQ(records.at(job), record) << other << " " << job;
      const std::map<std::string, std::string> files = JobFiles(dir / other, job);
      const std::map<std::string, std::string> expected = JobFiles(dir / "one", job);
      ASSERT_EQ(files.size(), expected.size()) << other << " " << job;
      for (const auto& [name, bytes] : expected) {
        ASSERT_TRUE(files.contains(name)) << other << " " << job << " has no " << name;
        EXPECT_TRUE(files.at(name) == bytes) << other << " " << job << ": " << name << " differs";
      }
    }
  }
  // The comparison is of real runs with pictures.
  for (const auto& [job, record] : one) {
    EXPECT_EQ(record["status"], "ok") << job;
    EXPECT_EQ(record["images"], "images/") << job;
    EXPECT_GE(JobFiles(dir / "one", job).size(), 3u + 2u * 4u) << job;  // trace, log, sheet, 2 per frame
  }
}

}  // namespace
}  // namespace roboflow::batch
