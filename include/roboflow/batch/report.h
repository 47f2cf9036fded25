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

// The columns of summary.csv. New ones go at the end, so that a reader that
// counts columns keeps reading the old ones where they were.
inline constexpr std::array<std::string_view, 18> kSummaryColumns = {
    "job",    "program", "scenario",   "seed",           "sweep_similarity", "status",
    "result", "goal",    "expected",   "transitions",    "sim_time",         "wall_time",
    "steps",  "error",   "max_rss_mb", "sweep_friction", "sweep_mass",       "sweep_sensor_noise"};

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

// report.html, written into the batch folder: inline CSS, charts and
// program graphs as inline SVG, no scripts, no external references; trace
// images are linked by relative path (jobs/<job>/images/...), so the page
// works from the folder, a copy of it or an unpacked zip. At most one small
// JPEG thumbnail per unexpected failure is embedded, at most kMaxThumbnails
// in all. Sections: a verdict line and legend; rates (k/n with a 95 %
// Wilson interval); per-scenario rate chart and wall/sim time histograms;
// per suite entry a table of scenarios (x sweep values) by seeds, coloured
// by outcome (report_parts.h Outcome), with rates per row, per entry and per
// sweep value and a rate-against-threshold chart; per program its graph
// with edge counts summed over the jobs (never-taken edges dashed and
// listed); failed jobs (unexpected and broken ones in full, expected
// failures one line each) with links to their replay page, last frames and
// contact sheet; missing jobs; every job in one table.
std::string ReportHtml(const ReportInput& input);

// jobs/<job>/replay.html: the run step by step (docs/batch.md "Reading the
// report"). `program_svg`: the program drawn once (report_parts.h
// ProgramSvg), or empty when it cannot be drawn.
struct ReplayInput {
  const Job* job = nullptr;
  const Record* record = nullptr;
  std::filesystem::path folder;  // the job's folder: trace.jsonl, images/
  const std::string* program_svg = nullptr;
};
std::string ReplayHtml(const ReplayInput& input);

// Writes replay.html into each recorded job's folder that has a trace.jsonl
// and no replay.html yet (a job's folder never changes once recorded);
// each program is drawn once. Returns how many pages it wrote.
int WriteReplayPages(const std::filesystem::path& dir, const std::vector<Job>& jobs,
                     const std::map<std::string, Record>& records);

// Helpers of the report, public for tests.
std::string HtmlEscape(std::string_view text);
std::string Base64(std::string_view bytes);

}  // namespace roboflow::batch
