#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "roboflow/batch/job.h"
#include "roboflow/batch/record.h"

// A batch output folder (docs/batch.md): suite.yaml, results.jsonl,
// summary.csv, report.html, jobs/<job>/.
namespace roboflow::batch {

// What suite.yaml records: the suite as run, with its resolved job list.
struct Manifest {
  Plan plan;
  Shard shard;
  std::vector<std::string> merged_from;  // for a merge: its input folders
};

// suite.yaml: the suite's keys with every glob expanded and every seed
// listed, plus `batch:` {suite_file, shard, jobs: [{job, index, entry,
// program, scenario, seed, sweep, expect}]}.
std::string ManifestYaml(const Manifest& manifest);
// Reads DIR/suite.yaml; nullopt and `error` when it is missing or malformed.
std::optional<Manifest> ReadManifest(const std::filesystem::path& dir, std::string& error);

// A batch folder as read back: its manifest and the records of its jobs.
struct BatchDir {
  std::filesystem::path dir;
  Manifest manifest;
  // Records of the manifest's jobs, by job id: the first line for each id.
  std::map<std::string, Record> records;
  int stale = 0;                      // lines of jobs no longer in the suite (ids changed with the files)
  int duplicates = 0;                 // further lines for an id already read
  std::vector<std::string> problems;  // unreadable lines
};

// Loads DIR (no repair: read-only). nullopt and `error` when DIR is not a
// batch folder.
std::optional<BatchDir> LoadBatchDir(const std::filesystem::path& dir, std::string& error);

// The jobs of the manifest that belong to it (its shard, or every job for a merge).
std::vector<Job> ScopeJobs(const Manifest& manifest);

// Writes summary.csv and report.html for `jobs` from `records` (jobs
// without a record are listed as missing in the report).
void WriteOutputs(const std::filesystem::path& dir, const Manifest& manifest, const std::vector<Job>& jobs,
                  const std::map<std::string, Record>& records);

}  // namespace roboflow::batch
