// Fuzz target of a batch folder as `merge` and `compare` read it back: the
// batch's suite.yaml, results.jsonl (a line torn by a kill, a hand-edited
// record) and the workers' jobs/<id>/result.json, through the public reader
// API (batch::ReadResults, LoadBatchDir, MakeRecord) and what the commands
// do with the records (CompareBatches, its table and JSON, summary.csv,
// report.html, MergeBatches).
//
// The input's files are written to a scratch folder: the root file is the
// batch folder's suite.yaml, "#file results.jsonl" and "#file
// jobs/ID/result.json" sections give the rest.
//
// Checks: nothing throws; ReadResults keeps exactly the complete lines that
// are records and counts the torn tail; a folder compared with itself has
// no job added or removed; report.html holds no markup from the files (no
// <script>); merge never ends with an internal error and its
// output reads back with every record it reports; a worker's result.json
// becomes a record of one line that reads back as that job's record.

#include <cctype>
#include <fstream>
#include <optional>
#include <string>

#include "fuzz_input.h"
#include "roboflow/batch/compare.h"
#include "roboflow/batch/merge.h"
#include "roboflow/batch/output.h"
#include "roboflow/batch/record.h"
#include "roboflow/batch/report.h"
#include "roboflow/core/exit_codes.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

// A record's field when it is a string (records are read as JSON objects).
std::optional<std::string> StringOf(const batch::Record& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_string()) return std::nullopt;
  return it->get<std::string>();
}

namespace fs = std::filesystem;

// More jobs than the seeds have add nothing but time.
constexpr size_t kMaxJobsToRecord = 8;

void CheckResultsFile(const fs::path& file, const std::string* text) {
  batch::ResultsFile results;
  try {
    results = batch::ReadResults(file, false);
  } catch (const std::system_error&) {
    return;  // documented: the path exists but cannot be read (e.g. a folder)
  }
  const size_t torn = text == nullptr ? 0 : text->size() - (text->rfind('\n') + 1);
  if (text != nullptr && text->rfind('\n') == std::string::npos && results.torn_bytes != text->size())
    Fail("torn bytes of a file without a newline", std::to_string(results.torn_bytes));
  if (text != nullptr && text->rfind('\n') != std::string::npos && results.torn_bytes != torn)
    Fail("torn bytes are not the bytes after the last newline", std::to_string(results.torn_bytes));
  for (const batch::Record& record : results.records) {
    if (!record.is_object() || !StringOf(record, "job")) Fail("a record without a job id", record.dump());
  }
}

void CheckWorkerResults(const batch::Manifest& manifest, const fs::path& dir) {
  size_t done = 0;
  for (const batch::Job& job : manifest.plan.jobs) {
    if (done++ == kMaxJobsToRecord) break;
    const fs::path file = dir / "jobs" / job.id / "result.json";
    std::error_code error;
    if (!fs::is_regular_file(file, error)) continue;
    // As the coordinator reads a worker's result.json.
    std::ifstream stream(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    batch::WorkerOutcome outcome;
    outcome.exit_code = 0;
    batch::Record parsed = batch::Record::parse(text, nullptr, false);
    if (!parsed.is_discarded() && parsed.is_object()) outcome.result = std::move(parsed);
    const std::string line = batch::RecordLine(batch::MakeRecord(job, manifest.plan.suite, outcome));
    if (line.find('\n') != std::string::npos) Fail("a record of more than one line", line);
    const batch::Record back = batch::Record::parse(line, nullptr, false);
    if (back.is_discarded() || StringOf(back, "job") != job.id ||
        !batch::IsStatus(StringOf(back, "status").value_or("")))
      Fail("a record that does not read back as its job's", line);
  }
}

}  // namespace

void RecordInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "suite.yaml");
  if (!split.usable) return;
  const fs::path folder = ScratchFolder("record");
  WriteFiles(split, folder);
  const fs::path dir = (folder / split.root).parent_path();

  const fs::path results_name = (fs::path(split.root).parent_path() / "results.jsonl").string();
  auto results_text = split.files.find(results_name.string());
  CheckResultsFile(dir / "results.jsonl",
                   results_text == split.files.end() ? nullptr : &results_text->second);

  std::string error;
  const std::optional<batch::BatchDir> batch = batch::LoadBatchDir(dir, error);
  if (!batch) {
    if (error.empty()) Fail("a folder rejected without a reason", "");
    return;
  }
  CheckWorkerResults(batch->manifest, dir);

  const std::optional<batch::Comparison> comparison = batch::CompareBatches(dir, dir, error);
  if (!comparison) Fail("a folder that loads cannot be compared with itself", error);
  if (comparison->added != 0 || comparison->removed != 0)
    Fail("comparing a folder with itself adds or removes jobs", batch::ComparisonTable(*comparison, true));
  (void)batch::ComparisonTable(*comparison, true);
  (void)batch::ComparisonJson(*comparison).dump(2);  // as `compare --json` prints it

  const std::vector<batch::Job> jobs = batch::ScopeJobs(batch->manifest);
  (void)batch::SummaryCsv(jobs, batch->records);
  std::string report = batch::ReportHtml({&batch->manifest, jobs, &batch->records, dir});
  for (char& c : report) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // The report promises no scripts: every text from the files is escaped.
  if (report.find("<script") != std::string::npos) Fail("report.html holds a script", "");

  const fs::path merged = folder / "merged";
  const batch::MergeSummary summary = batch::MergeBatches({dir}, merged);
  if (summary.exit_code == core::kExitInternalError)
    Fail("merge ended with an internal error", summary.error);
  if (summary.exit_code == core::kExitOk || summary.exit_code == core::kExitCheckFailed) {
    const std::optional<batch::BatchDir> back = batch::LoadBatchDir(merged, error);
    if (!back) Fail("merge's output does not read back", error);
    if (static_cast<int>(back->records.size()) != summary.records)
      Fail("merge's output lost records", std::to_string(summary.records));
  }
}

}  // namespace roboflow::fuzz
