#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "roboflow/batch/job.h"

// `roboflow merge DIR... -o DIR`: the shards of a suite combined into one
// batch folder.
namespace roboflow::batch {

struct MergeSummary {
  int exit_code = 0;  // 0 every job recorded, 1 jobs missing, 3 an input is not a batch folder, 4 internal
  std::string error;
  int jobs = 0;              // jobs of the suites (union by id)
  int records = 0;           // in the merged results.jsonl
  int duplicates = 0;        // records of a job already taken from an earlier input
  std::vector<Job> missing;  // jobs without a record in any input
  std::vector<std::string> warnings;
};

// Combines the inputs' job lists (union by id, first input first) and
// records (first record per id wins, inputs in the order given), copies each
// recorded job's folder, and writes suite.yaml, results.jsonl, summary.csv
// and report.html into `out`, which must not be one of the inputs.
MergeSummary MergeBatches(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

}  // namespace roboflow::batch
