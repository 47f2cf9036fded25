// summary.csv and the self-contained report.html.

#include "roboflow/batch/report.h"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "durable.h"
#include "roboflow/authoring/dot.h"
#include "roboflow/interpreter/trace.h"
#include "roboflow/lang/parser.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

// Bounds that keep the one-file report loadable in a browser.
constexpr int kMaxImagesPerJob = 24;
constexpr std::uintmax_t kMaxImageBytes = 8u << 20;
constexpr int kMaxFailedJobsShown = 200;
constexpr int kLogTailLines = 30;

using record::RunRecord;

// A record field as the summary and the report show it: numbers in their
// shortest exact form, booleans true/false; nullopt for null.
using FieldText = std::optional<std::string> (*)(const RunRecord&);

template <typename T>
std::optional<std::string> Decimal(const std::optional<T>& value) {
  return value ? std::optional<std::string>(std::to_string(*value)) : std::nullopt;
}
std::optional<std::string> Number(const std::optional<double>& value) {
  return value ? std::optional<std::string>(record::FormatNumber(*value)) : std::nullopt;
}

struct Column {
  std::string_view name;
  FieldText text;
};

// The columns of summary.csv (kSummaryColumns), which the report's tables
// show too.
constexpr std::array<Column, kSummaryColumns.size()> kColumns = {{
    {"job", [](const RunRecord& r) -> std::optional<std::string> { return r.job; }},
    {"program", [](const RunRecord& r) -> std::optional<std::string> { return r.program; }},
    {"scenario", [](const RunRecord& r) -> std::optional<std::string> { return r.scenario; }},
    {"seed", [](const RunRecord& r) -> std::optional<std::string> { return std::to_string(r.seed); }},
    {"sweep_similarity", [](const RunRecord& r) { return Number(r.similarity); }},
    {"status",
     [](const RunRecord& r) -> std::optional<std::string> {
       return std::string(record::RunStatusName(r.status));
     }},
    {"result",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.result) return std::nullopt;
       return std::string(record::ResultName(*r.result));
     }},
    {"goal",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.goal) return std::nullopt;
       return std::string(record::GoalName(*r.goal));
     }},
    {"expected",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.expected) return std::nullopt;
       return *r.expected ? "true" : "false";
     }},
    {"transitions", [](const RunRecord& r) { return Decimal(r.transitions); }},
    {"sim_time", [](const RunRecord& r) { return Number(r.sim_time); }},
    {"wall_time", [](const RunRecord& r) { return Number(r.wall_time); }},
    {"steps", [](const RunRecord& r) { return Decimal(r.steps); }},
    {"error", [](const RunRecord& r) { return r.error; }},
    {"max_rss_mb", [](const RunRecord& r) { return Number(r.max_rss_mb); }},
}};

constexpr bool ColumnsAreTheSummarys() {
  for (size_t i = 0; i < kColumns.size(); ++i) {
    if (kColumns[i].name != kSummaryColumns[i]) return false;
  }
  return true;
}
static_assert(ColumnsAreTheSummarys(), "kColumns must list kSummaryColumns in order");

// The record's `column` as text, `absent` for null.
std::string Text(const RunRecord& record, std::string_view column, std::string_view absent = "null") {
  for (const Column& known : kColumns) {
    if (known.name == column) return known.text(record).value_or(std::string(absent));
  }
  return std::string(absent);
}

std::string SweepText(const std::optional<double>& similarity) {
  return similarity ? "similarity " + record::FormatNumber(*similarity) : "";
}

std::string Percent(int part, int whole) {
  if (whole == 0) return "&ndash;";
  return fmt::format("{}/{} ({:.0f}%)", part, whole, 100.0 * part / whole);
}

// Tallies over a set of jobs.
struct Rates {
  int jobs = 0;
  int recorded = 0;
  int ok = 0;
  int success = 0;
  int goal_pass = 0;
  int with_expectation = 0;
  int as_expected = 0;

  void Add(const Job& job, const RunRecord* record) {
    ++jobs;
    if (job.has_expectation) ++with_expectation;
    if (record == nullptr) return;
    ++recorded;
    ok += record->status == record::RunStatus::kOk;
    success += record->result == scenario::ProgramResult::kSuccess;
    goal_pass += record->goal == scenario::GoalResult::kPass;
    as_expected += record->expected == true;
  }
};

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.5em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; } h3 { font-size: 1.05em; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.cell { text-align: center; white-space: nowrap; }
td.cell a { color: inherit; text-decoration: none; display: block; }
.pass { background: #d9f2d9; } .fail { background: #f9d6d5; } .other { background: #fff2cc; } .missing { background: #eee; color: #888; }
tr.total td { font-weight: bold; background: #fafafa; }
.meta { color: #555; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; font-size: 0.85em; }
.graph { overflow-x: auto; border: 1px solid #ddd; padding: 0.5em; }
.graph svg { max-width: 100%; height: auto; }
.images { display: flex; flex-wrap: wrap; gap: 0.5em; }
.unexpected { color: #b00020; font-weight: bold; }
.expected { color: #555; font-weight: normal; }
figure { margin: 0; } figure img { max-width: 320px; border: 1px solid #ccc; } figcaption { font-size: 0.8em; color: #555; }
section.job { border-left: 4px solid #d9534f; padding-left: 0.8em; margin-bottom: 1.5em; }
)";

// The CSS class of a job's cell: green when it did what was asked.
bool ShowAsFailed(const RunRecord& record) {
  return record::Failed(record) || record.goal == scenario::GoalResult::kFail;
}

std::string CellClass(const RunRecord* record) {
  if (record == nullptr) return "missing";
  if (ShowAsFailed(*record)) return "fail";
  if (record->goal == scenario::GoalResult::kPass || record->expected == true) return "pass";
  return "other";
}

// Graphviz writes SVG only to files; the report wants the element itself,
// without the XML prolog and DOCTYPE (which would name an external DTD).
std::string ProgramSvg(const lang::Program& program, const std::map<std::string, int>& counts,
                       const fs::path& scratch, std::string& error) {
  authoring::DotOptions options;
  options.edge_counts = counts;
  const std::string dot = authoring::ProgramToDot(program, options);
  const authoring::RenderStatus status = authoring::RenderDot(dot, scratch, authoring::DotFormat::kSvg);
  if (!status.ok()) {
    error = status.error;
    return "";
  }
  std::string svg;
  try {
    svg = durable::ReadFile(scratch);
  } catch (const std::exception& exception) {
    error = exception.what();
  }
  std::error_code ignored;
  fs::remove(scratch, ignored);
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) {
    if (error.empty()) error = "Graphviz wrote no <svg> element";
    return "";
  }
  svg = svg.substr(start);
  // Comments carry Graphviz's version and the graph's title only.
  for (size_t open = svg.find("<!--"); open != std::string::npos; open = svg.find("<!--", open)) {
    const size_t close = svg.find("-->", open);
    if (close == std::string::npos) break;
    svg.erase(open, close + 3 - open);
  }
  return svg;
}

class ReportWriter {
 public:
  explicit ReportWriter(const ReportInput& input) : input_(input) {
    for (const Job& job : input.jobs) {
      auto found = input.records->find(job.id);
      if (found == input.records->end()) {
        records_[job.id] = nullptr;
      } else {
        const RunRecord& read = parsed_.emplace(job.id, record::FromJson(found->second).record).first->second;
        records_[job.id] = &read;
      }
    }
  }

  std::string Write() {
    const Plan& plan = input_.manifest->plan;
    out_ << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>RoboFlow batch: "
         << HtmlEscape(plan.suite) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
    out_ << "<h1>RoboFlow batch: suite " << HtmlEscape(plan.suite) << "</h1>\n";
    Overview();
    for (size_t e = 0; e < plan.entries.size(); ++e) Entry(static_cast<int>(e));
    Programs();
    Failures();
    Missing();
    AllJobs();
    out_ << "</body>\n</html>\n";
    return out_.str();
  }

 private:
  const RunRecord* RecordOf(const Job& job) const { return records_.at(job.id); }

  // Where a job's cell links: its failure section when it failed, its row
  // in the table of all jobs otherwise.
  std::string Anchor(const Job& job) const {
    const RunRecord* record = RecordOf(job);
    return (record != nullptr && ShowAsFailed(*record) ? "#fail-" : "#job-") + job.id;
  }

  void Overview() {
    const Manifest& manifest = *input_.manifest;
    Rates rates;
    for (const Job& job : input_.jobs) rates.Add(job, RecordOf(job));
    out_ << "<p class=\"meta\">Suite file " << HtmlEscape(manifest.plan.suite_file.string());
    if (manifest.shard.count > 1) out_ << ", shard " << manifest.shard.index << "/" << manifest.shard.count;
    if (!manifest.merged_from.empty()) {
      out_ << ", merged from";
      for (const std::string& dir : manifest.merged_from) out_ << " " << HtmlEscape(dir);
    }
    std::set<std::string> versions;
    for (const auto& [id, record] : records_) {
      if (record != nullptr && record->versions) {
        versions.insert(RecordLine(
            Record{{"roboflow", record->versions->roboflow}, {"mujoco", record->versions->mujoco}}));
      }
    }
    for (const std::string& version : versions) out_ << ", versions " << HtmlEscape(version);
    out_ << ".</p>\n<table>\n<tr><th>jobs</th><th>recorded</th><th>status ok</th><th>program success</th>"
            "<th>goal pass</th><th>as expected</th></tr>\n";
    out_ << "<tr><td>" << rates.jobs << "</td><td>" << rates.recorded << "</td><td>"
         << Percent(rates.ok, rates.recorded) << "</td><td>" << Percent(rates.success, rates.recorded)
         << "</td><td>" << Percent(rates.goal_pass, rates.recorded) << "</td><td>"
         << Percent(rates.as_expected, rates.with_expectation) << "</td></tr>\n</table>\n";
    out_ << "<p>Sections: <a href=\"#programs\">program graphs</a>, <a href=\"#failures\">failed jobs</a>, "
            "<a href=\"#missing\">missing jobs</a>, <a href=\"#jobs\">all jobs</a>.</p>\n";
  }

  void Entry(int entry_index) {
    const PlanEntry& entry = input_.manifest->plan.entries[static_cast<size_t>(entry_index)];
    std::vector<const Job*> jobs;
    for (const Job& job : input_.jobs) {
      if (job.entry == entry_index) jobs.push_back(&job);
    }
    if (jobs.empty()) return;
    out_ << "<h2 id=\"entry-" << entry_index << "\">Entry " << entry_index + 1 << ": "
         << HtmlEscape(entry.program) << "</h2>\n";
    std::vector<std::optional<double>> sweep;
    if (entry.similarity.empty()) sweep.push_back(std::nullopt);
    for (double value : entry.similarity) sweep.push_back(value);
    std::vector<std::uint64_t> seeds;
    for (const Job* job : jobs) {
      if (std::find(seeds.begin(), seeds.end(), job->seed) == seeds.end()) seeds.push_back(job->seed);
    }
    std::sort(seeds.begin(), seeds.end());

    out_ << "<table>\n<tr><th>scenario</th>";
    if (!entry.similarity.empty()) out_ << "<th>sweep</th>";
    for (std::uint64_t seed : seeds) out_ << "<th>seed " << seed << "</th>";
    out_ << "<th>program success</th><th>goal pass</th><th>as expected</th></tr>\n";
    Rates total;
    std::map<size_t, Rates> by_sweep;
    for (const std::string& scenario : entry.scenarios) {
      for (size_t s = 0; s < sweep.size(); ++s) {
        std::map<std::uint64_t, const Job*> row;
        for (const Job* job : jobs) {
          if (job->scenario == scenario && job->similarity == sweep[s]) row[job->seed] = job;
        }
        if (row.empty()) continue;
        Rates rates;
        out_ << "<tr><td>" << HtmlEscape(scenario) << "</td>";
        if (!entry.similarity.empty()) out_ << "<td>" << HtmlEscape(SweepText(sweep[s])) << "</td>";
        for (std::uint64_t seed : seeds) {
          auto found = row.find(seed);
          if (found == row.end()) {
            out_ << "<td class=\"cell missing\"></td>";
            continue;
          }
          const Job& job = *found->second;
          const RunRecord* record = RecordOf(job);
          rates.Add(job, record);
          total.Add(job, record);
          by_sweep[s].Add(job, record);
          out_ << "<td class=\"cell " << CellClass(record) << "\" title=\"job " << job.id << "\"><a href=\""
               << Anchor(job) << "\">";
          if (record == nullptr) {
            out_ << "missing";
          } else if (record->status != record::RunStatus::kOk) {
            out_ << HtmlEscape(Text(*record, "status"));
          } else {
            out_ << HtmlEscape(Text(*record, "result")) << "<br>"
                 << HtmlEscape(Text(*record, "goal", "no goal"));
          }
          out_ << "</a></td>";
        }
        out_ << "<td>" << Percent(rates.success, rates.recorded) << "</td><td>"
             << Percent(rates.goal_pass, rates.recorded) << "</td><td>"
             << Percent(rates.as_expected, rates.with_expectation) << "</td></tr>\n";
      }
    }
    out_ << "<tr class=\"total\"><td colspan=\"" << seeds.size() + 1 + (entry.similarity.empty() ? 0 : 1)
         << "\">all " << total.jobs << " jobs</td><td>" << Percent(total.success, total.recorded)
         << "</td><td>" << Percent(total.goal_pass, total.recorded) << "</td><td>"
         << Percent(total.as_expected, total.with_expectation) << "</td></tr>\n</table>\n";
    if (!entry.similarity.empty()) {
      out_ << "<table>\n<tr><th>sweep</th><th>jobs</th><th>program success</th><th>goal pass</th>"
              "<th>as expected</th></tr>\n";
      for (const auto& [s, rates] : by_sweep) {
        out_ << "<tr><td>" << HtmlEscape(SweepText(sweep[s])) << "</td><td>" << rates.jobs << "</td><td>"
             << Percent(rates.success, rates.recorded) << "</td><td>"
             << Percent(rates.goal_pass, rates.recorded) << "</td><td>"
             << Percent(rates.as_expected, rates.with_expectation) << "</td></tr>\n";
      }
      out_ << "</table>\n";
    }
  }

  void Programs() {
    out_ << "<h2 id=\"programs\">Program graphs</h2>\n<p>Edge labels count how often each edge was taken, "
            "summed over this report's jobs; edges never taken are dashed grey.</p>\n";
    std::map<std::string, fs::path> programs;
    for (const Job& job : input_.jobs) programs.emplace(job.program, job.program_path);
    int number = 0;
    for (const auto& [name, path] : programs) {
      std::map<std::string, long long> sums;
      int jobs = 0;
      for (const Job& job : input_.jobs) {
        const RunRecord* record = RecordOf(job);
        if (job.program != name || record == nullptr) continue;
        ++jobs;
        for (const auto& [edge, count] : record->edges) sums[edge] += count;
      }
      std::map<std::string, int> counts;
      for (const auto& [edge, sum] : sums) counts[edge] = static_cast<int>(std::min<long long>(sum, INT_MAX));

      out_ << "<section id=\"program-" << number << "\">\n<h3>" << HtmlEscape(name) << "</h3>\n";
      lang::LoadResult loaded = lang::LoadProgram(path);
      if (!loaded.program) {
        out_ << "<p>The program cannot be drawn: it no longer loads.</p>\n<pre>"
             << HtmlEscape(loaded.diagnostics.FormatAll()) << "</pre>\n</section>\n";
        ++number;
        continue;
      }
      std::vector<std::string> never;
      int edge_total = 0;
      for (const lang::Graph& graph : loaded.program->graphs) {
        for (const lang::Node& node : graph.nodes) {
          for (const lang::Edge& edge : node.edges) {
            const std::string key = interpreter::EdgeKey(graph.name, node.name, edge.output);
            ++edge_total;
            if (counts[key] == 0) never.push_back(key);
          }
        }
      }
      out_ << "<p>" << edge_total - static_cast<int>(never.size()) << " of " << edge_total
           << " edges taken over " << jobs << " recorded jobs.";
      if (!never.empty()) {
        out_ << " Never taken:";
        for (size_t i = 0; i < never.size(); ++i)
          out_ << (i == 0 ? " " : ", ") << "<code>" << HtmlEscape(never[i]) << "</code>";
        out_ << ".";
      }
      out_ << "</p>\n";
      std::string error;
      const fs::path scratch = input_.dir / fmt::format(".report-graph-{}-{}.svg", ::getpid(), number);
      const std::string svg = ProgramSvg(*loaded.program, counts, scratch, error);
      if (svg.empty()) {
        out_ << "<p>The graph could not be drawn:</p><pre>" << HtmlEscape(error) << "</pre>\n";
      } else {
        out_ << "<div class=\"graph\">\n" << svg << "\n</div>\n";
      }
      out_ << "</section>\n";
      ++number;
    }
  }

  void Failures() {
    out_ << "<h2 id=\"failures\">Failed jobs</h2>\n";
    int shown = 0;
    int failed = 0;
    // What a regression run is after comes first: jobs that did not end as
    // their scenario's `expect` says (or have no expectation), then those
    // that failed as expected (a scenario built to fail).
    std::vector<std::pair<const Job*, const RunRecord*>> unexpected, as_expected;
    for (const Job& job : input_.jobs) {
      const RunRecord* record = RecordOf(job);
      if (record == nullptr || !ShowAsFailed(*record)) continue;
      (record->expected == true ? as_expected : unexpected).emplace_back(&job, record);
    }
    std::vector<std::pair<const Job*, const RunRecord*>> ordered = unexpected;
    ordered.insert(ordered.end(), as_expected.begin(), as_expected.end());
    if (!ordered.empty()) {
      out_ << "<p>" << unexpected.size() << " not as expected (or without an expectation), "
           << as_expected.size() << " as their scenario expects.</p>\n";
    }
    for (const auto& [job_pointer, record_pointer] : ordered) {
      const Job& job = *job_pointer;
      const RunRecord* record = record_pointer;
      ++failed;
      if (shown >= kMaxFailedJobsShown) continue;
      ++shown;
      const bool expected = record->expected == true;
      out_ << "<section class=\"job\" id=\"fail-" << job.id << "\">\n<h3>Job " << job.id << ": "
           << HtmlEscape(job.program) << " on " << HtmlEscape(job.scenario) << ", seed " << job.seed;
      if (job.similarity) out_ << ", " << HtmlEscape(SweepText(job.similarity));
      out_ << (expected ? " <span class=\"expected\">(as expected)</span>"
                        : " <span class=\"unexpected\">(not as expected)</span>");
      out_ << "</h3>\n<table><tr>";
      for (std::string_view key :
           {"status", "result", "goal", "expected", "transitions", "sim_time", "wall_time", "steps"}) {
        out_ << "<th>" << key << "</th>";
      }
      out_ << "</tr><tr>";
      for (std::string_view key :
           {"status", "result", "goal", "expected", "transitions", "sim_time", "wall_time", "steps"}) {
        out_ << "<td>" << HtmlEscape(Text(*record, key)) << "</td>";
      }
      out_ << "</tr></table>\n";
      if (record->error) out_ << "<p>Error:</p><pre>" << HtmlEscape(*record->error) << "</pre>\n";
      const fs::path folder = input_.dir / "jobs" / job.id;
      const std::string log = durable::ReadTail(folder / "worker.log", kLogTailLines, 16384);
      if (!log.empty()) {
        out_ << "<details><summary>worker.log (last lines)</summary><pre>" << HtmlEscape(log)
             << "</pre></details>\n";
      }
      Images(folder / "images");
      out_ << "</section>\n";
    }
    if (failed == 0) out_ << "<p>None.</p>\n";
    if (failed > shown) {
      out_ << "<p>" << failed - shown
           << " more failed jobs are not shown here; see the table of all jobs.</p>\n";
    }
  }

  void Images(const fs::path& folder) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) return;
    std::vector<fs::path> images;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
      if (entry.is_regular_file() && entry.path().extension() == ".png") images.push_back(entry.path());
    }
    std::sort(images.begin(), images.end());
    if (images.empty()) return;
    out_ << "<div class=\"images\">\n";
    int shown = 0;
    for (const fs::path& image : images) {
      if (shown >= kMaxImagesPerJob) break;
      if (fs::file_size(image, error) > kMaxImageBytes) continue;
      std::string bytes;
      try {
        bytes = durable::ReadFile(image);
      } catch (const std::exception&) {
        continue;
      }
      ++shown;
      out_ << "<figure><img alt=\"" << HtmlEscape(image.filename().string())
           << "\" src=\"data:image/png;base64," << Base64(bytes) << "\"><figcaption>"
           << HtmlEscape(image.filename().string()) << "</figcaption></figure>\n";
    }
    out_ << "</div>\n";
    if (static_cast<int>(images.size()) > shown)
      out_ << "<p>" << images.size() - static_cast<size_t>(shown)
           << " more images in the job's folder.</p>\n";
  }

  void Missing() {
    out_ << "<h2 id=\"missing\">Missing jobs</h2>\n";
    std::vector<const Job*> missing;
    for (const Job& job : input_.jobs) {
      if (RecordOf(job) == nullptr) missing.push_back(&job);
    }
    if (missing.empty()) {
      out_ << "<p>None: every job has a record.</p>\n";
      return;
    }
    out_ << "<p>" << missing.size() << " jobs have no record (not run yet, or in another shard).</p>\n<ul>\n";
    for (const Job* job : missing) {
      out_ << "<li>" << job->id << ": " << HtmlEscape(job->program) << " on " << HtmlEscape(job->scenario)
           << ", seed " << job->seed;
      if (job->similarity) out_ << ", " << HtmlEscape(SweepText(job->similarity));
      out_ << "</li>\n";
    }
    out_ << "</ul>\n";
  }

  void AllJobs() {
    out_ << "<h2 id=\"jobs\">All jobs</h2>\n<table>\n<tr><th>job</th><th>program</th><th>scenario</th>"
            "<th>seed</th><th>sweep</th><th>status</th><th>result</th><th>goal</th><th>expected</th>"
            "<th>transitions</th><th>sim_time</th><th>wall_time</th></tr>\n";
    for (const Job& job : input_.jobs) {
      const RunRecord* record = RecordOf(job);
      out_ << "<tr id=\"job-" << job.id << "\" class=\"" << CellClass(record) << "\"><td>";
      if (record != nullptr && ShowAsFailed(*record)) {
        out_ << "<a href=\"#fail-" << job.id << "\">" << job.id << "</a>";
      } else {
        out_ << job.id;
      }
      out_ << "</td><td>" << HtmlEscape(job.program) << "</td><td>" << HtmlEscape(job.scenario) << "</td><td>"
           << job.seed << "</td><td>" << HtmlEscape(SweepText(job.similarity)) << "</td>";
      for (std::string_view key :
           {"status", "result", "goal", "expected", "transitions", "sim_time", "wall_time"}) {
        out_ << "<td>" << (record == nullptr ? "" : HtmlEscape(Text(*record, key, ""))) << "</td>";
      }
      out_ << "</tr>\n";
    }
    out_ << "</table>\n";
  }

  const ReportInput& input_;
  std::map<std::string, RunRecord> parsed_;          // the records of the report's jobs, read
  std::map<std::string, const RunRecord*> records_;  // by job id; nullptr: no record
  std::ostringstream out_;
};

}  // namespace

std::string CsvField(std::string_view text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' ' || text.front() == '\t' ||
                                        text.back() == '\t'));
  if (!quote) return std::string(text);
  std::string field = "\"";
  for (char c : text) {
    if (c == '"') field += '"';
    field += c;
  }
  field += '"';
  return field;
}

std::string SummaryCsv(const std::vector<Job>& jobs, const std::map<std::string, Record>& records) {
  std::string csv;
  for (size_t i = 0; i < kSummaryColumns.size(); ++i) {
    csv += (i == 0 ? "" : ",") + std::string(kSummaryColumns[i]);
  }
  csv += "\r\n";
  for (const Job& job : jobs) {
    auto found = records.find(job.id);
    if (found == records.end()) continue;
    const RunRecord record = record::FromJson(found->second).record;
    for (size_t i = 0; i < kColumns.size(); ++i) {
      csv += (i == 0 ? "" : ",") + CsvField(kColumns[i].text(record).value_or(""));
    }
    csv += "\r\n";
  }
  return csv;
}

std::string ReportHtml(const ReportInput& input) { return ReportWriter(input).Write(); }

std::string HtmlEscape(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string Base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string encoded;
  encoded.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned value = static_cast<unsigned char>(bytes[i]) << 16 |
                           static_cast<unsigned char>(bytes[i + 1]) << 8 |
                           static_cast<unsigned char>(bytes[i + 2]);
    encoded += kAlphabet[value >> 18 & 63];
    encoded += kAlphabet[value >> 12 & 63];
    encoded += kAlphabet[value >> 6 & 63];
    encoded += kAlphabet[value & 63];
  }
  if (i < bytes.size()) {
    unsigned value = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) value |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    encoded += kAlphabet[value >> 18 & 63];
    encoded += kAlphabet[value >> 12 & 63];
    encoded += i + 1 < bytes.size() ? kAlphabet[value >> 6 & 63] : '=';
    encoded += '=';
  }
  return encoded;
}

}  // namespace roboflow::batch
