// report.html: the batch at a glance (docs/batch.md "Reading the report").

#include "roboflow/batch/report.h"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "durable.h"
#include "report_parts.h"
#include "roboflow/batch/batch.h"
#include "roboflow/batch/rates.h"
#include "roboflow/interpreter/trace.h"
#include "roboflow/lang/parser.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

// Bounds that keep the report small however large the suite: images are
// linked, never embedded, but for one thumbnail per unexpected failure up
// to a total.
constexpr int kMaxFailedJobsShown = 200;
constexpr int kMaxThumbnails = 40;
constexpr std::size_t kMaxThumbnailBytes = 512u << 10;
constexpr int kThumbnailSize = 200;
constexpr int kLogTailLines = 12;
constexpr std::size_t kLogTailBytes = 4096;

using record::RunRecord;
using report::Outcome;
using report::OutcomeOf;

std::string Text(const RunRecord& record, std::string_view column, std::string_view absent = "null") {
  return report::FieldText(record, column, absent);
}

std::string SweepText(const scenario::SweepPoint& sweep) { return scenario::SweepPointText(sweep); }

std::string Rate(int part, int whole) { return HtmlEscape(RateText(WilsonInterval(part, whole))); }

// Tallies over a set of jobs.
struct Rates {
  int jobs = 0;
  int recorded = 0;
  int ok = 0;
  int success = 0;
  int goal_pass = 0;
  int with_expectation = 0;
  int as_expected = 0;
  std::map<Outcome, int> outcomes;

  void Add(const Job& job, const RunRecord* record) {
    ++jobs;
    ++outcomes[OutcomeOf(record)];
    if (job.has_expectation) ++with_expectation;
    if (record == nullptr) return;
    ++recorded;
    ok += record->status == record::RunStatus::kOk;
    success += record->result == scenario::ProgramResult::kSuccess;
    goal_pass += record->goal == scenario::GoalResult::kPass;
    as_expected += record->expected == true;
  }
  int Count(Outcome outcome) const {
    auto found = outcomes.find(outcome);
    return found == outcomes.end() ? 0 : found->second;
  }
};

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; max-width: 90em; }
h1 { font-size: 1.5em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; } h3 { font-size: 1.05em; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.cell { text-align: center; white-space: nowrap; }
td.cell a { color: inherit; text-decoration: none; display: block; }
tr.total td { font-weight: bold; background: #fafafa; }
.meta { color: #555; }
p.verdict { font-size: 1.2em; padding: 0.4em 0.6em; border-left: 6px solid #888; }
p.verdict.good { border-color: #2e7d32; background: #eef7ee; } p.verdict.bad { border-color: #c62828; background: #fbeaea; }
ul.legend { list-style: none; padding: 0; display: flex; flex-wrap: wrap; gap: 0.4em 1.5em; font-size: 0.9em; }
span.swatch { display: inline-block; width: 1.2em; height: 1em; border: 1px solid #999; vertical-align: middle; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; font-size: 0.85em; }
.graph { overflow-x: auto; border: 1px solid #ddd; padding: 0.5em; }
.graph svg { max-width: 100%; height: auto; }
.charts { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
svg.chart { border: 1px solid #ddd; background: #fff; max-width: 100%; height: auto; }
.unexpected-tag { color: #b00020; font-weight: bold; }
figure { margin: 0; } figure img { border: 1px solid #ccc; } figcaption { font-size: 0.8em; color: #555; }
section.job { border-left: 4px solid #c62828; padding-left: 0.8em; margin-bottom: 1.5em; }
section.job.broken { border-left-color: #e0a800; }
)";

// Trace images of a job's folder (sorted file names, contact sheet apart).
struct JobImages {
  std::vector<std::string> frames;  // images/NNNN_..., sorted
  bool contact_sheet = false;
  std::string last_head;   // the last head frame: where a perceiving step failed
  std::string last_other;  // the last frame of another camera
};

JobImages ListImages(const fs::path& folder) {
  JobImages images;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return images;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    if (!entry.is_regular_file(error) || entry.path().extension() != ".png") continue;
    const std::string name = entry.path().filename().string();
    if (name == "contact_sheet.png") {
      images.contact_sheet = true;
    } else {
      images.frames.push_back(name);
    }
  }
  std::sort(images.frames.begin(), images.frames.end());
  for (const std::string& name : images.frames) {
    (name.ends_with("_head.png") ? images.last_head : images.last_other) = name;
  }
  return images;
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
      program_numbers_.emplace(job.program, 0);
    }
    int number = 0;
    for (auto& [name, value] : program_numbers_) value = number++;
  }

  std::string Write() {
    const Plan& plan = input_.manifest->plan;
    out_ << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>RoboFlow batch: "
         << HtmlEscape(plan.suite) << "</title>\n<style>" << kStyle << report::OutcomeCss()
         << "</style>\n</head>\n<body>\n";
    out_ << "<h1>RoboFlow batch: suite " << HtmlEscape(plan.suite) << "</h1>\n";
    Overview();
    Charts();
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

  static bool Shown(Outcome outcome) {
    return outcome == Outcome::kUnexpected || outcome == Outcome::kBroken ||
           outcome == Outcome::kFailedAsExpected;
  }

  // Where a job's cell links: its section among the failures when it has
  // one, its row in the table of all jobs otherwise.
  std::string Anchor(const Job& job) const {
    return (Shown(OutcomeOf(RecordOf(job))) ? "#fail-" : "#job-") + job.id;
  }

  std::string JobFolder(const Job& job) const { return "jobs/" + job.id; }
  bool HasReplay(const Job& job) const {
    std::error_code error;
    return fs::is_regular_file(input_.dir / "jobs" / job.id / "replay.html", error);
  }
  std::string ReplayLink(const Job& job, std::string_view text = "replay") const {
    if (!HasReplay(job)) return "";
    return "<a href=\"" + report::Href(JobFolder(job) + "/replay.html") + "\">" + std::string(text) + "</a>";
  }

  void Overview() {
    const Manifest& manifest = *input_.manifest;
    Rates rates;
    for (const Job& job : input_.jobs) rates.Add(job, RecordOf(job));
    const int unexpected = rates.Count(Outcome::kUnexpected);
    const int broken = rates.Count(Outcome::kBroken);
    const int missing = rates.Count(Outcome::kMissing);
    const bool good = unexpected == 0 && broken == 0 && missing == 0;
    out_ << "<p class=\"verdict " << (good ? "good" : "bad") << "\" id=\"verdict\">";
    if (good) {
      out_ << "All " << rates.jobs << " jobs ended as expected";
    } else {
      out_ << rates.jobs - unexpected - broken - missing << " of " << rates.jobs
           << " jobs ended as expected; " << unexpected << " unexpected, " << broken
           << " crash/timeout/error, " << missing << " without a record";
    }
    out_ << " (" << rates.Count(Outcome::kFailedAsExpected)
         << " of them failed, as their scenario expects).</p>\n";
    out_ << report::LegendHtml();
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
    out_ << ".</p>\n<table id=\"rates\">\n<tr><th>jobs</th><th>recorded</th><th>status ok</th>"
            "<th>program success</th><th>goal pass</th><th>as expected</th></tr>\n";
    out_ << "<tr><td>" << rates.jobs << "</td><td>" << rates.recorded << "</td><td>"
         << Rate(rates.ok, rates.recorded) << "</td><td>" << Rate(rates.success, rates.recorded)
         << "</td><td>" << Rate(rates.goal_pass, rates.recorded) << "</td><td>"
         << Rate(rates.as_expected, rates.with_expectation) << "</td></tr>\n</table>\n";
    std::vector<std::pair<std::string, double>> memory;
    for (const Job& job : input_.jobs) {
      const RunRecord* record = RecordOf(job);
      if (record != nullptr && record->max_rss_mb) memory.emplace_back(job.id, *record->max_rss_mb);
    }
    if (const std::optional<PeakMemory> peak = PeakMemoryOf(memory)) {
      out_ << "<p id=\"memory\">Workers' peak resident memory (<code>max_rss_mb</code>) over " << peak->jobs
           << " jobs: median " << fmt::format("{:.1f}", peak->median_mb) << " MB, largest "
           << fmt::format("{:.1f}", peak->max_mb) << " MB (job " << HtmlEscape(peak->max_job) << ").</p>\n";
    }
    out_ << "<p>Rates are k/n with a 95 % Wilson interval. Sections: <a href=\"#charts\">charts</a>, "
            "<a href=\"#programs\">program graphs</a>, <a href=\"#failures\">failed jobs</a>, "
            "<a href=\"#missing\">missing jobs</a>, <a href=\"#jobs\">all jobs</a>.</p>\n";
  }

  // Success rate per scenario, and the wall-time and sim-time histograms.
  void Charts() {
    std::map<std::string, Rates> by_scenario;
    std::vector<double> wall, sim;
    for (const Job& job : input_.jobs) {
      const RunRecord* record = RecordOf(job);
      by_scenario[job.scenario].Add(job, record);
      if (record != nullptr && record->wall_time) wall.push_back(*record->wall_time);
      if (record != nullptr && record->sim_time) sim.push_back(*record->sim_time);
    }
    std::vector<report::RateBar> bars;
    out_ << "<h2 id=\"charts\">Charts</h2>\n<table>\n<tr><th>scenario</th><th>jobs</th><th>program "
            "success</th>"
            "<th>goal pass</th><th>as expected</th></tr>\n";
    for (const auto& [scenario, rates] : by_scenario) {
      bars.push_back({scenario, WilsonInterval(rates.success, rates.recorded)});
      out_ << "<tr><td>" << HtmlEscape(scenario) << "</td><td>" << rates.jobs << "</td><td>"
           << Rate(rates.success, rates.recorded) << "</td><td>" << Rate(rates.goal_pass, rates.recorded)
           << "</td><td>" << Rate(rates.as_expected, rates.with_expectation) << "</td></tr>\n";
    }
    out_ << "</table>\n<div class=\"charts\">\n"
         << report::RateBarsSvg(bars, "Program success rate per scenario") << "\n"
         << report::HistogramSvg(wall, "Wall time per job", "s") << "\n"
         << report::HistogramSvg(sim, "Simulated time per job", "s") << "\n</div>\n";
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
    if (auto number = program_numbers_.find(entry.program); number != program_numbers_.end())
      out_ << "<p><a href=\"#program-" << number->second
           << "\">The program's graph, coloured by edge coverage</a>.</p>\n";
    // Sweep points in Sweep::Points order; one empty point without a sweep.
    const std::vector<scenario::SweepPoint> sweep = entry.sweep.Points();
    const bool swept = !sweep.front().empty();
    std::vector<std::uint64_t> seeds;
    for (const Job* job : jobs) {
      if (std::find(seeds.begin(), seeds.end(), job->seed) == seeds.end()) seeds.push_back(job->seed);
    }
    std::sort(seeds.begin(), seeds.end());

    out_ << "<table>\n<tr><th>scenario</th>";
    if (swept) out_ << "<th>sweep</th>";
    for (std::uint64_t seed : seeds) out_ << "<th>seed " << seed << "</th>";
    out_ << "<th>program success</th><th>goal pass</th><th>as expected</th></tr>\n";
    Rates total;
    std::map<size_t, Rates> by_sweep;
    // By swept quantity and value, pooled over the other quantities' values.
    std::map<scenario::SweepQuantity, std::map<double, Rates>> by_value;
    for (const std::string& scenario : entry.scenarios) {
      for (size_t s = 0; s < sweep.size(); ++s) {
        std::map<std::uint64_t, const Job*> row;
        for (const Job* job : jobs) {
          if (job->scenario == scenario && job->sweep == sweep[s]) row[job->seed] = job;
        }
        if (row.empty()) continue;
        Rates rates;
        out_ << "<tr><td>" << HtmlEscape(scenario) << "</td>";
        if (swept) out_ << "<td>" << HtmlEscape(SweepText(sweep[s])) << "</td>";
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
          for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
            if (job.sweep[quantity]) by_value[quantity][*job.sweep[quantity]].Add(job, record);
          }
          out_ << "<td class=\"cell " << report::OutcomeClass(OutcomeOf(record)) << "\" title=\"job "
               << job.id << "\"><a href=\"" << Anchor(job) << "\">";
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
        out_ << "<td>" << Rate(rates.success, rates.recorded) << "</td><td>"
             << Rate(rates.goal_pass, rates.recorded) << "</td><td>"
             << Rate(rates.as_expected, rates.with_expectation) << "</td></tr>\n";
      }
    }
    out_ << "<tr class=\"total\"><td colspan=\"" << seeds.size() + 1 + (swept ? 1 : 0) << "\">all "
         << total.jobs << " jobs</td><td>" << Rate(total.success, total.recorded) << "</td><td>"
         << Rate(total.goal_pass, total.recorded) << "</td><td>"
         << Rate(total.as_expected, total.with_expectation) << "</td></tr>\n</table>\n";
    if (!swept) return;
    auto rate_row = [&](const std::string& label, const Rates& rates) {
      out_ << "<tr><td>" << HtmlEscape(label) << "</td><td>" << rates.jobs << "</td><td>"
           << Rate(rates.success, rates.recorded) << "</td><td>" << Rate(rates.goal_pass, rates.recorded)
           << "</td><td>" << Rate(rates.as_expected, rates.with_expectation) << "</td></tr>\n";
    };
    int quantities = 0;
    for (scenario::SweepQuantity quantity : scenario::kSweepQuantities)
      quantities += !entry.sweep[quantity].empty();
    if (quantities > 1) {
      // Several quantities: their combinations first, then each one alone.
      out_ << "<table>\n<tr><th>sweep</th><th>jobs</th><th>program success</th><th>goal pass</th>"
              "<th>as expected</th></tr>\n";
      for (const auto& [s, rates] : by_sweep) rate_row(SweepText(sweep[s]), rates);
      out_ << "</table>\n";
    }
    for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
      if (entry.sweep[quantity].empty()) continue;
      const std::string key(scenario::SweepKey(quantity));
      out_ << "<table>\n<tr><th>" << key << "</th><th>jobs</th><th>program success</th><th>goal pass</th>"
           << "<th>as expected</th></tr>\n";
      std::vector<report::SweepPoint> points;
      for (double value : entry.sweep[quantity]) {
        auto found = by_value[quantity].find(value);
        if (found == by_value[quantity].end()) continue;
        rate_row(key + " " + record::FormatNumber(value), found->second);
        points.push_back({value, WilsonInterval(found->second.success, found->second.recorded)});
      }
      const std::string axis(scenario::SweepAxis(quantity));
      out_ << "</table>\n";
      if (quantities > 1)
        out_ << "<p>Rates by " << HtmlEscape(key)
             << " are over every value of the other swept quantities.</p>\n";
      out_ << "<div class=\"charts\">\n"
           << report::SweepChartSvg(points, "Program success rate against the " + axis, axis) << "\n</div>\n";
    }
  }

  void Programs() {
    out_ << "<h2 id=\"programs\">Program graphs</h2>\n<p>Edge labels count how often each edge was taken, "
            "summed over this report's jobs; edges never taken are dashed grey.</p>\n";
    std::map<std::string, fs::path> programs;
    for (const Job& job : input_.jobs) programs.emplace(job.program, job.program_path);
    for (const auto& [name, path] : programs) {
      const int number = program_numbers_.at(name);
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
      const std::string svg = report::ProgramSvg(*loaded.program, counts, scratch, error);
      if (svg.empty()) {
        out_ << "<p>The graph could not be drawn:</p><pre>" << HtmlEscape(error) << "</pre>\n";
      } else {
        out_ << "<div class=\"graph\">\n" << svg << "\n</div>\n";
      }
      out_ << "</section>\n";
    }
  }

  void Failures() {
    out_ << "<h2 id=\"failures\">Failed jobs</h2>\n";
    // What a regression run is after comes first: jobs that did not end as
    // their scenario's `expect` says (or failed without one) and jobs that
    // could not be checked; those that failed as expected (a scenario built
    // to fail) come last, one line each.
    std::vector<const Job*> attention, as_expected;
    for (const Job& job : input_.jobs) {
      const Outcome outcome = OutcomeOf(RecordOf(job));
      if (outcome == Outcome::kUnexpected || outcome == Outcome::kBroken) attention.push_back(&job);
      if (outcome == Outcome::kFailedAsExpected) as_expected.push_back(&job);
    }
    out_ << "<p>" << attention.size()
         << " not as expected (or failed without an expectation, or could not be "
         << "checked), " << as_expected.size() << " as their scenario expects.</p>\n";
    int shown = 0;
    for (const Job* job : attention) {
      if (shown >= kMaxFailedJobsShown) break;
      ++shown;
      Failure(*job);
    }
    if (static_cast<int>(attention.size()) > shown) {
      out_ << "<p>" << attention.size() - static_cast<size_t>(shown)
           << " more such jobs are not shown here; see the table of all jobs.</p>\n";
    }
    if (as_expected.empty()) return;
    out_ << "<h3>Failed as their scenario "
            "expects</h3>\n<table>\n<tr><th>job</th><th>scenario</th><th>seed</th>"
            "<th>sweep</th><th>result</th><th>goal</th><th>images</th></tr>\n";
    for (const Job* job : as_expected) {
      const RunRecord& record = *RecordOf(*job);
      out_ << "<tr id=\"fail-" << job->id << "\" class=\"xfail\"><td>" << job->id << "</td><td>"
           << HtmlEscape(job->scenario) << "</td><td>" << job->seed << "</td><td>"
           << HtmlEscape(SweepText(job->sweep)) << "</td><td>" << HtmlEscape(Text(record, "result"))
           << "</td><td>" << HtmlEscape(Text(record, "goal", "no goal")) << "</td><td>" << ImageLinks(*job)
           << "</td></tr>\n";
    }
    out_ << "</table>\n";
  }

  // Links to a job's replay page, its last frames and its contact sheet.
  std::string ImageLinks(const Job& job) const {
    const JobImages images = ListImages(input_.dir / "jobs" / job.id / "images");
    std::vector<std::string> links;
    if (std::string replay = ReplayLink(job); !replay.empty()) links.push_back(replay);
    const std::string base = JobFolder(job) + "/images/";
    if (!images.last_head.empty())
      links.push_back("<a href=\"" + report::Href(base + images.last_head) + "\">last head frame</a>");
    if (!images.last_other.empty())
      links.push_back("<a href=\"" + report::Href(base + images.last_other) + "\">last " +
                      (images.last_head.empty() ? "frame" : "overview frame") + "</a>");
    if (images.contact_sheet)
      links.push_back("<a href=\"" + report::Href(base + "contact_sheet.png") + "\">contact sheet</a>");
    if (!images.frames.empty()) links.push_back(fmt::format("{} frames", images.frames.size()));
    std::string html;
    for (size_t i = 0; i < links.size(); ++i) html += (i == 0 ? "" : ", ") + links[i];
    return html;
  }

  void Failure(const Job& job) {
    const RunRecord* record = RecordOf(job);
    const Outcome outcome = OutcomeOf(record);
    out_ << "<section class=\"job " << report::OutcomeClass(outcome) << "-job\" id=\"fail-" << job.id
         << "\">\n<h3>Job " << job.id << ": " << HtmlEscape(job.program) << " on " << HtmlEscape(job.scenario)
         << ", seed " << job.seed;
    if (!job.sweep.empty()) out_ << ", " << HtmlEscape(SweepText(job.sweep));
    out_ << (outcome == Outcome::kBroken
                 ? " <span class=\"unexpected-tag\">(" + Text(*record, "status") + ")</span>"
                 : std::string(" <span class=\"unexpected-tag\">(not as expected)</span>"));
    out_ << "</h3>\n<table><tr>";
    static constexpr std::string_view kKeys[] = {"status",      "result",   "goal",      "expected",
                                                 "transitions", "sim_time", "wall_time", "steps"};
    for (std::string_view key : kKeys) out_ << "<th>" << key << "</th>";
    out_ << "</tr><tr>";
    for (std::string_view key : kKeys) out_ << "<td>" << HtmlEscape(Text(*record, key)) << "</td>";
    out_ << "</tr></table>\n";
    if (record->error) out_ << "<p>Error:</p><pre>" << HtmlEscape(*record->error) << "</pre>\n";
    const fs::path folder = input_.dir / "jobs" / job.id;
    const JobImages images = ListImages(folder / "images");
    const std::string& frame = images.last_head.empty() ? images.last_other : images.last_head;
    if (!frame.empty()) {
      const std::string href = report::Href(JobFolder(job) + "/images/" + frame);
      std::optional<std::string> thumbnail;
      if (thumbnails_ < kMaxThumbnails && thumbnail_bytes_ < kMaxThumbnailBytes)
        thumbnail = report::ThumbnailDataUri(folder / "images" / frame, kThumbnailSize);
      if (thumbnail) {
        ++thumbnails_;
        thumbnail_bytes_ += thumbnail->size();
        out_ << "<figure><a href=\"" << href << "\"><img alt=\"" << HtmlEscape(frame) << "\" src=\""
             << *thumbnail << "\"></a><figcaption>" << HtmlEscape(frame)
             << " (click for full size)</figcaption></figure>\n";
      }
    }
    std::string links = ImageLinks(job);
    std::error_code error;
    if (fs::is_regular_file(folder / "worker.log", error)) {
      links += (links.empty() ? "" : ", ") + std::string("<a href=\"") +
               report::Href(JobFolder(job) + "/worker.log") + "\">worker.log</a>";
    }
    if (!links.empty()) out_ << "<p>" << links << ".</p>\n";
    const std::string log = durable::ReadTail(folder / "worker.log", kLogTailLines, kLogTailBytes);
    if (!log.empty()) {
      out_ << "<details><summary>worker.log (last lines)</summary><pre>" << HtmlEscape(log)
           << "</pre></details>\n";
    }
    out_ << "</section>\n";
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
      if (!job->sweep.empty()) out_ << ", " << HtmlEscape(SweepText(job->sweep));
      out_ << "</li>\n";
    }
    out_ << "</ul>\n";
  }

  void AllJobs() {
    out_ << "<h2 id=\"jobs\">All jobs</h2>\n<table>\n<tr><th>job</th><th>program</th><th>scenario</th>"
            "<th>seed</th><th>sweep</th><th>status</th><th>result</th><th>goal</th><th>expected</th>"
            "<th>transitions</th><th>sim_time</th><th>wall_time</th><th>replay</th></tr>\n";
    for (const Job& job : input_.jobs) {
      const RunRecord* record = RecordOf(job);
      const Outcome outcome = OutcomeOf(record);
      out_ << "<tr id=\"job-" << job.id << "\" class=\"" << report::OutcomeClass(outcome) << "\"><td>";
      if (Shown(outcome)) {
        out_ << "<a href=\"#fail-" << job.id << "\">" << job.id << "</a>";
      } else {
        out_ << job.id;
      }
      out_ << "</td><td>" << HtmlEscape(job.program) << "</td><td>" << HtmlEscape(job.scenario) << "</td><td>"
           << job.seed << "</td><td>" << HtmlEscape(SweepText(job.sweep)) << "</td>";
      for (std::string_view key :
           {"status", "result", "goal", "expected", "transitions", "sim_time", "wall_time"}) {
        out_ << "<td>" << (record == nullptr ? "" : HtmlEscape(Text(*record, key, ""))) << "</td>";
      }
      out_ << "<td>" << ReplayLink(job) << "</td></tr>\n";
    }
    out_ << "</table>\n";
  }

  const ReportInput& input_;
  std::map<std::string, RunRecord> parsed_;          // the records of the report's jobs, read
  std::map<std::string, const RunRecord*> records_;  // by job id; nullptr: no record
  std::map<std::string, int> program_numbers_;       // program -> its section's number
  int thumbnails_ = 0;
  std::size_t thumbnail_bytes_ = 0;
  std::ostringstream out_;
};

}  // namespace

std::string ReportHtml(const ReportInput& input) { return ReportWriter(input).Write(); }

}  // namespace roboflow::batch
