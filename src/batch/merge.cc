// Combining shard outputs into one batch folder.

#include "roboflow/batch/merge.h"

#include <unistd.h>

#include <map>
#include <set>

#include <fmt/format.h>

#include "durable.h"
#include "roboflow/batch/output.h"
#include "roboflow/core/exit_codes.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

bool SameEntries(const Plan& a, const Plan& b) {
  if (a.suite_file != b.suite_file || a.entries.size() != b.entries.size()) return false;
  for (size_t i = 0; i < a.entries.size(); ++i) {
    if (a.entries[i].program != b.entries[i].program || a.entries[i].scenarios != b.entries[i].scenarios)
      return false;
  }
  return true;
}

// Copies a job's folder next to its final place, then renames it there, so
// a killed merge never leaves a half-copied job folder under its id.
void CopyJobFolder(const fs::path& from, const fs::path& jobs, const std::string& id) {
  const fs::path temporary = jobs / fmt::format(".tmp-{}-{}", id, ::getpid());
  fs::remove_all(temporary);
  fs::copy(from, temporary, fs::copy_options::recursive);
  durable::SyncTree(temporary);
  fs::remove_all(jobs / id);
  fs::rename(temporary, jobs / id);
}

MergeSummary Merge(const std::vector<fs::path>& inputs, const fs::path& out) {
  MergeSummary summary;
  std::vector<BatchDir> batches;
  for (const fs::path& input : inputs) {
    std::string error;
    std::optional<BatchDir> batch = LoadBatchDir(input, error);
    if (!batch) {
      summary.exit_code = core::kExitBadInput;
      summary.error = error;
      return summary;
    }
    std::error_code code;
    if (fs::exists(out, code) && fs::equivalent(out, input, code)) {
      summary.exit_code = core::kExitBadCommandLine;
      summary.error = fmt::format("-o {} is one of the inputs; merge into a new folder", out.string());
      return summary;
    }
    for (const std::string& problem : batch->problems) summary.warnings.push_back(problem);
    batches.push_back(std::move(*batch));
  }
  if (batches.empty()) {
    summary.exit_code = core::kExitBadCommandLine;
    summary.error = "merge needs at least one batch folder";
    return summary;
  }

  // The union of the job lists; a different suite (or the same one after
  // its files changed) adds its entries after the first one's.
  Manifest merged;
  merged.plan = batches.front().manifest.plan;
  merged.plan.jobs.clear();
  merged.plan.entries.clear();
  std::set<std::string> ids;
  for (const BatchDir& batch : batches) {
    const Plan& plan = batch.manifest.plan;
    merged.merged_from.push_back(fs::absolute(batch.dir).lexically_normal().string());
    int offset = static_cast<int>(merged.plan.entries.size());
    if (&batch != &batches.front() && SameEntries(batches.front().manifest.plan, plan)) {
      offset = 0;
    } else {
      merged.plan.entries.insert(merged.plan.entries.end(), plan.entries.begin(), plan.entries.end());
    }
    for (Job job : plan.jobs) {
      if (!ids.insert(job.id).second) continue;
      job.entry += offset;
      job.index = static_cast<int>(merged.plan.jobs.size());
      merged.plan.jobs.push_back(std::move(job));
    }
  }
  summary.jobs = static_cast<int>(merged.plan.jobs.size());

  fs::create_directories(out / "jobs");
  std::map<std::string, Record> records;
  std::string lines;
  for (const Job& job : merged.plan.jobs) {
    for (const BatchDir& batch : batches) {
      auto found = batch.records.find(job.id);
      if (found == batch.records.end()) continue;
      if (records.contains(job.id)) {
        ++summary.duplicates;
        continue;
      }
      const fs::path folder = batch.dir / "jobs" / job.id;
      std::error_code error;
      if (fs::is_directory(folder, error)) {
        CopyJobFolder(folder, out / "jobs", job.id);
      } else {
        summary.warnings.push_back(fmt::format("{}: no folder for job {}", batch.dir.string(), job.id));
      }
      records.emplace(job.id, found->second);
      lines += RecordLine(found->second) + "\n";
    }
    if (!records.contains(job.id)) summary.missing.push_back(job);
  }
  summary.records = static_cast<int>(records.size());
  durable::WriteFile(out / "results.jsonl", lines);
  durable::WriteFile(out / "suite.yaml", ManifestYaml(merged));
  WriteOutputs(out, merged, merged.plan.jobs, records);
  summary.exit_code = summary.missing.empty() ? core::kExitOk : core::kExitCheckFailed;
  return summary;
}

}  // namespace

MergeSummary MergeBatches(const std::vector<fs::path>& inputs, const fs::path& out) {
  try {
    return Merge(inputs, out);
  } catch (const std::exception& exception) {
    MergeSummary summary;
    summary.exit_code = core::kExitInternalError;
    summary.error = exception.what();
    return summary;
  }
}

}  // namespace roboflow::batch
