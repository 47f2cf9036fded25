#pragma once

// The parts report.html and the replay pages share: what a job's outcome
// is called and coloured, the program graph as inline SVG, charts, images.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/batch/rates.h"
#include "roboflow/lang/program.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch::report {

// The record's field `column` (a kSummaryColumns name) as summary.csv and
// the report show it: numbers in their shortest exact form, booleans
// true/false; `absent` for null.
std::string FieldText(const record::RunRecord& record, std::string_view column, std::string_view absent);

// What happened to a job, as the report colours it.
enum class Outcome {
  kOk,                // ended as its scenario expects, or succeeded without an `expect`
  kFailedAsExpected,  // failed, as its scenario (built to fail) expects
  kUnexpected,        // not as expected, or failed without an `expect`
  kBroken,            // status crash, timeout, sim_error or error
  kMissing,           // no record
};
Outcome OutcomeOf(const record::RunRecord* record);
// The CSS class of the outcome: "ok", "xfail", "unexpected", "broken", "missing".
std::string_view OutcomeClass(Outcome outcome);
// The legend: one swatch per outcome with what it means.
std::string LegendHtml();
// The CSS rules of the outcome classes.
std::string_view OutcomeCss();

// The program drawn by Graphviz as an <svg> element (no prolog, no
// comments), each node's group tagged data-node="graph/node". Edge labels
// carry `counts` when given. Empty with `error` set when it cannot be drawn.
std::string ProgramSvg(const lang::Program& program, const std::optional<std::map<std::string, int>>& counts,
                       const std::filesystem::path& scratch, std::string& error);

// Charts as inline SVG: no scripts, no external references; each has a
// <title> and the numbers as text, so they read without colour too.
struct RateBar {
  std::string label;
  RateInterval rate;
};
std::string RateBarsSvg(const std::vector<RateBar>& bars, std::string_view title);
struct SweepPoint {
  double value = 0.0;
  RateInterval rate;
};
std::string SweepChartSvg(const std::vector<SweepPoint>& points, std::string_view title,
                          std::string_view axis);
std::string HistogramSvg(const std::vector<double>& values, std::string_view title, std::string_view unit);

// A small JPEG of an image file as a data: URI (longest side `size` px),
// or nullopt when it cannot be read.
std::optional<std::string> ThumbnailDataUri(const std::filesystem::path& image, int size);

// A path relative to the batch folder as an href: each component
// percent-encoded where a URL needs it, '/' between them.
std::string Href(std::string_view relative);

}  // namespace roboflow::batch::report
