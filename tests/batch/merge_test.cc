#include "roboflow/batch/merge.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch_dirs.h"
#include "csv.h"
#include "roboflow/batch/output.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Scratch;

// Shards 1/2 and 2/2 of the fixture suite; shard 2 also holds a second,
// different record of job 0 (e.g. from an overlapping rerun).
class MergeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Manifest manifest = testing::SuiteManifest(dir_);
    jobs_ = manifest.plan.jobs;
    for (int k = 1; k <= 2; ++k) {
      manifest.shard = {k, 2};
      std::vector<Record> records;
      for (const Job& job : JobsOfShard(jobs_, manifest.shard)) records.push_back(testing::OkRecord(job));
      if (k == 2) {
        Record again = testing::OkRecord(jobs_[0]);
        again["status"] = "crash";
        records.push_back(again);
      }
      testing::WriteBatchDir(dir_ / ("shard" + std::to_string(k)), manifest, records);
    }
  }
  Scratch dir_;
  std::vector<Job> jobs_;
};

TEST_F(MergeTest, CombinesShardsIntoTheFullSuite) {
  const MergeSummary summary = MergeBatches({dir_ / "shard1", dir_ / "shard2"}, dir_ / "merged");
  ASSERT_EQ(summary.exit_code, 0) << summary.error;
  EXPECT_EQ(summary.jobs, testing::kSuiteJobs);
  EXPECT_EQ(summary.records, testing::kSuiteJobs);
  EXPECT_EQ(summary.duplicates, 1);
  EXPECT_TRUE(summary.missing.empty());

  std::string error;
  const std::optional<BatchDir> merged = LoadBatchDir(dir_ / "merged", error);
  ASSERT_TRUE(merged) << error;
  EXPECT_EQ(merged->manifest.shard.count, 1);
  EXPECT_EQ(merged->manifest.merged_from.size(), 2u);
  ASSERT_EQ(merged->records.size(), static_cast<size_t>(testing::kSuiteJobs));
  EXPECT_EQ(merged->records.at(jobs_[0].id)["status"], "ok");  // the first input's record wins
  EXPECT_EQ(merged->duplicates, 0);
  // results.jsonl in suite order, job folders copied, derived outputs written.
  const std::vector<std::string> lines = testing::Lines(testing::ReadText(dir_ / "merged/results.jsonl"));
  ASSERT_EQ(lines.size(), static_cast<size_t>(testing::kSuiteJobs));
  for (size_t i = 0; i < jobs_.size(); ++i) {
    EXPECT_THAT(lines[i], HasSubstr("\"job\":\"" + jobs_[i].id + "\""));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "merged/jobs" / jobs_[i].id / "result.json"));
  }
  EXPECT_EQ(testing::ParseCsv(testing::ReadText(dir_ / "merged/summary.csv")).size(), jobs_.size() + 1);
  EXPECT_THAT(testing::ReadText(dir_ / "merged/report.html"), HasSubstr("None: every job has a record."));
}

TEST_F(MergeTest, ListsTheJobsNoInputRecorded) {
  const MergeSummary summary = MergeBatches({dir_ / "shard1"}, dir_ / "merged");
  EXPECT_EQ(summary.exit_code, 1);
  ASSERT_EQ(summary.missing.size(), 4u);
  for (size_t i = 0; i < summary.missing.size(); ++i) EXPECT_EQ(summary.missing[i].id, jobs_[2 * i + 1].id);
  EXPECT_THAT(testing::ReadText(dir_ / "merged/report.html"), HasSubstr("4 jobs have no record"));
}

TEST_F(MergeTest, RefusesToMergeIntoAnInput) {
  const MergeSummary summary = MergeBatches({dir_ / "shard1", dir_ / "shard2"}, dir_ / "shard2");
  EXPECT_EQ(summary.exit_code, 2);
  EXPECT_EQ(summary.error,
            "-o " + (dir_ / "shard2").string() + " is one of the inputs; merge into a new folder");
}

TEST_F(MergeTest, AnInputThatIsNotABatchFolderIsBadInput) {
  std::filesystem::create_directories(dir_ / "empty");
  const MergeSummary summary = MergeBatches({dir_ / "shard1", dir_ / "empty"}, dir_ / "merged");
  EXPECT_EQ(summary.exit_code, 3);
  EXPECT_THAT(summary.error,
              HasSubstr((dir_ / "empty/suite.yaml").string() + ": cannot read the batch's suite.yaml"));
}

// Found while writing the batch-folder fuzz target: merge used a
// hand-edited job id as a path under jobs/ (copied from, removed, renamed
// to) and the report wrote it into its HTML unescaped. An id that is not
// what the batch writes is bad input, and nothing outside the folders is
// read or touched.
TEST_F(MergeTest, AJobIdThatIsAPathIsBadInput) {
  std::filesystem::create_directories(dir_ / "victim");
  std::ofstream(dir_ / "victim/keep.txt") << "kept\n";
  const std::string id = jobs_[0].id;
  for (const char* file : {"suite.yaml", "results.jsonl"}) {
    std::string text = testing::ReadText(dir_ / "shard1" / file);
    for (size_t at = text.find(id); at != std::string::npos; at = text.find(id))
      text.replace(at, id.size(), "../../victim");
    std::ofstream(dir_ / "shard1" / file) << text;
  }
  const MergeSummary summary = MergeBatches({dir_ / "shard1"}, dir_ / "merged");
  EXPECT_EQ(summary.exit_code, 3);
  EXPECT_THAT(summary.error,
              HasSubstr((dir_ / "shard1/suite.yaml").string() +
                        ": cannot read the batch's suite.yaml: job 1: the id '../../victim' is not "
                        "12 lower-case hex digits (as roboflow batch writes it)"));
  EXPECT_EQ(testing::ReadText(dir_ / "victim/keep.txt"), "kept\n");
}

}  // namespace
}  // namespace roboflow::batch
