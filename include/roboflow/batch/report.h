#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/batch/job.h"
#include "roboflow/batch/output.h"
#include "roboflow/batch/record.h"

// summary.csv and report.html of a batch folder.
namespace roboflow::batch {

inline constexpr std::array<std::string_view, 15> kSummaryColumns = {
    "job",      "program",   "scenario", "seed",     "sweep_similarity",
    "status",   "result",    "goal",     "expected", "transitions",
    "sim_time", "wall_time", "steps",    "error",    "max_rss_mb"};

// One CSV field per RFC 4180: quoted (with quotes doubled) when it holds a
// comma, a quote, CR or LF, or leading or trailing blanks; as is otherwise.
std::string CsvField(std::string_view text);

// A header row of kSummaryColumns, then one row per job that has a record,
// in job order; CRLF line ends (RFC 4180). Null values are empty fields,
// booleans true/false, numbers in their shortest exact form.
std::string SummaryCsv(const std::vector<Job>& jobs, const std::map<std::string, Record>& records);

struct ReportInput {
  const Manifest* manifest = nullptr;
  std::vector<Job> jobs;  // the jobs to report on
  const std::map<std::string, Record>* records = nullptr;
  std::filesystem::path dir;  // the batch folder: jobs/<job>/images, worker.log
};

// One self-contained HTML page: inline CSS, program graphs as inline SVG,
// trace images as base64 data URIs; no scripts, no external references.
// Per suite entry a table of scenarios (x sweep values) by seeds with the
// result and goal of each job and pass rates per row and per sweep value;
// per program its graph with edge counts summed over the jobs (never-taken
// edges dashed and listed); each failed job with its error, log tail and
// images; missing jobs; every job in one table.
std::string ReportHtml(const ReportInput& input);

// Helpers of the report, public for tests.
std::string HtmlEscape(std::string_view text);
std::string Base64(std::string_view bytes);

}  // namespace roboflow::batch
