// jobs/<job>/replay.html: one run of a program, step by step. The program
// is drawn once; the step in the address (#step-N) has its node
// highlighted by CSS alone, so links work without the page's little script,
// which only adds keys (left/right, j/k) to go from step to step.

#include <unistd.h>

#include <fstream>

#include <fmt/format.h>

#include "durable.h"
#include "report_parts.h"
#include "roboflow/batch/report.h"
#include "roboflow/lang/parser.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// Bounds for a run that loops until its transition budget ends.
constexpr size_t kMaxSteps = 2000;
constexpr std::uintmax_t kMaxTraceBytes = 64u << 20;

const char* kReplayStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1em; color: #222; }
h1 { font-size: 1.3em; margin: 0.2em 0; }
table { border-collapse: collapse; margin: 0.4em 0; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.45em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
.replay { display: grid; grid-template-columns: minmax(0, 2fr) minmax(0, 3fr); gap: 1em; }
.program { position: sticky; top: 0; align-self: start; max-height: 100vh; overflow: auto; border: 1px solid #ddd; }
.program svg { max-width: 100%; height: auto; }
section.step { border: 1px solid #ddd; border-left: 5px solid #bbb; padding: 0.3em 0.8em; margin-bottom: 1em; }
section.step:target { border-left-color: #ff6f00; background: #fffaf3; }
section.step h2 { font-size: 1.05em; margin: 0.3em 0; }
.failed-check { color: #b00020; font-weight: bold; }
.frames { display: flex; flex-wrap: wrap; gap: 0.5em; }
.frames img { width: 320px; height: auto; border: 1px solid #ccc; }
figure { margin: 0; } figcaption { font-size: 0.75em; color: #555; }
nav.steps { font-size: 0.85em; margin: 0.5em 0; line-height: 1.8; }
nav.steps a { padding: 0.1em 0.3em; border: 1px solid #ccc; text-decoration: none; }
.meta { color: #555; }
)";

const char* kReplayScript = R"(
document.addEventListener('keydown', function (event) {
  var direction = {ArrowRight: 'next', j: 'next', ArrowLeft: 'prev', k: 'prev'}[event.key];
  if (!direction) return;
  var current = document.querySelector('section.step:target');
  if (!current) {
    var first = document.querySelector('section.step');
    if (first) location.hash = first.id;
    return;
  }
  var link = current.querySelector('a.' + direction);
  if (link) location.hash = link.getAttribute('href').slice(1);
});
)";

std::string Str(const ordered_json& object, std::string_view key) {
  if (!object.is_object()) return "";
  auto found = object.find(std::string(key));
  if (found == object.end() || found->is_null()) return "";
  return found->is_string() ? found->get<std::string>() : found->dump();
}

std::string Seconds(const ordered_json& value) {
  return value.is_number() ? fmt::format("{:.2f} s", value.get<double>()) : "&ndash;";
}

// A CSS string of a node name (quotes and backslashes escaped).
std::string CssString(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Frames(const std::vector<std::string>& images) {
  if (images.empty()) return "";
  std::string html = "<div class=\"frames\">\n";
  for (const std::string& image : images) {
    const std::string href = report::Href(image);
    html += fmt::format(
        "<figure><a href=\"{0}\"><img alt=\"{1}\" "
        "src=\"{0}\"></a><figcaption>{1}</figcaption>"
        "</figure>\n",
        href, HtmlEscape(fs::path(image).filename().string()));
  }
  return html + "</div>\n";
}

// What perception saw and how its boxes matched the action's landmarks.
std::string Perception(const ordered_json& details) {
  std::string html;
  const ordered_json& seen = details.contains("perception") ? details["perception"] : ordered_json();
  std::map<int, std::pair<std::string, std::string>> matched;  // object -> landmark, dissimilarity
  if (details.contains("assignment") && details["assignment"].is_array()) {
    html +=
        "<table><tr><th>landmark</th><th>matched</th><th>object</th><th>dissimilarity / reason</th></tr>\n";
    for (const ordered_json& match : details["assignment"]) {
      const bool is_matched = match.value("matched", false);
      const std::string object = match.contains("object")   ? "object " + Str(match, "object")
                                 : match.contains("marker") ? "marker " + Str(match, "marker")
                                                            : "";
      const std::string measure = is_matched ? Str(match, "dissimilarity") : Str(match, "reason");
      if (is_matched && match.contains("object") && match["object"].is_number_integer())
        matched[match["object"].get<int>()] = {Str(match, "landmark"), measure};
      html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                          HtmlEscape(Str(match, "landmark")), is_matched ? "yes" : "<b>no</b>",
                          HtmlEscape(object), HtmlEscape(measure));
    }
    html += "</table>\n";
    if (details.contains("total_dissimilarity"))
      html += "<p>Total dissimilarity " + HtmlEscape(Str(details, "total_dissimilarity")) + ".</p>\n";
  }
  if (seen.is_object() && seen.contains("objects") && seen["objects"].is_array()) {
    html += fmt::format("<p>Perception: {}, {} boxes, {} markers.</p>\n", HtmlEscape(Str(seen, "status")),
                        seen["objects"].size(), seen.contains("markers") ? seen["markers"].size() : 0);
    if (!seen["objects"].empty()) {
      html +=
          "<table><tr><th>object</th><th>size (m)</th><th>position in base (m)</th><th>yaw</th>"
          "<th>complete</th><th>landmark</th></tr>\n";
      for (const ordered_json& object : seen["objects"]) {
        const int index = object.value("index", -1);
        auto found = matched.find(index);
        html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                            index, HtmlEscape(Str(object, "dims")), HtmlEscape(Str(object, "position")),
                            HtmlEscape(Str(object, "yaw")), HtmlEscape(Str(object, "complete")),
                            found == matched.end()
                                ? std::string("&ndash;")
                                : HtmlEscape(found->second.first + " (" + found->second.second + ")"));
      }
      html += "</table>\n";
    }
  }
  return html;
}

}  // namespace

std::string ReplayHtml(const ReplayInput& input) {
  const Job& job = *input.job;
  const record::RunRecord record = record::FromJson(*input.record).record;
  std::vector<ordered_json> steps;
  int unreadable = 0;
  bool cut = false;
  {
    std::ifstream trace(input.folder / "trace.jsonl");
    std::string line;
    while (std::getline(trace, line)) {
      if (line.empty()) continue;
      if (steps.size() >= kMaxSteps) {
        cut = true;
        break;
      }
      ordered_json parsed = ordered_json::parse(line, nullptr, false);
      if (parsed.is_discarded() || !parsed.is_object()) {
        ++unreadable;
        continue;
      }
      steps.push_back(std::move(parsed));
    }
  }
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Replay of job " +
      job.id + "</title>\n<style>" + kReplayStyle;
  // The node of the step in the address, highlighted in the graph.
  for (const ordered_json& step : steps) {
    const std::string node = Str(step, "graph") + "/" + Str(step, "node");
    html += fmt::format(
        "body:has(#step-{0}:target) g[data-node={1}] > :is(polygon, ellipse, path) {{ stroke: #ff6f00; "
        "stroke-width: 5px; }}\n",
        Str(step, "step"), CssString(node));
  }
  html += "</style>\n</head>\n<body>\n";
  html += "<p><a href=\"../../report.html#job-" + job.id + "\">&larr; back to the report</a></p>\n";
  html += "<h1>Replay of job " + job.id + ": " + HtmlEscape(job.program) + " on " + HtmlEscape(job.scenario) +
          ", seed " + std::to_string(job.seed) +
          (job.sweep.empty() ? "" : ", " + scenario::SweepPointText(job.sweep)) + "</h1>\n";
  const report::Outcome outcome = report::OutcomeOf(&record);
  html += fmt::format(
      "<p id=\"verdict\" class=\"verdict\">status {}, result {}, goal {}, expected {} ({} transitions, {} "
      "simulated).</p>\n",
      record::RunStatusName(record.status), record.result ? record::ResultName(*record.result) : "none",
      record.goal ? record::GoalName(*record.goal) : "none",
      !record.expected ? "none" : (*record.expected ? "yes" : "no"),
      record.transitions ? std::to_string(*record.transitions) : "?",
      record.sim_time ? fmt::format("{:.2f} s", *record.sim_time) : "?");
  html += "<p class=\"meta\">Outcome: " + std::string(report::OutcomeClass(outcome)) +
          ". Keys: &rarr; or j next step, &larr; or k previous step.</p>\n";
  if (record.error) html += "<p>Error:</p><pre>" + HtmlEscape(*record.error) + "</pre>\n";
  if (record.goal_checks && record.goal_checks->is_array() && !record.goal_checks->empty()) {
    html += "<table id=\"goal\"><tr><th>goal check</th><th>pass</th><th>reason</th></tr>\n";
    for (const ordered_json& check : *record.goal_checks) {
      const bool pass = check.value("pass", false);
      html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", HtmlEscape(Str(check, "check")),
                          pass ? "yes" : "<span class=\"failed-check\">no</span>",
                          HtmlEscape(Str(check, "reason")));
    }
    html += "</table>\n";
  }
  html += "<nav class=\"steps\">Steps:";
  for (const ordered_json& step : steps) {
    html += fmt::format(" <a href=\"#step-{0}\" title=\"{1}\">{0}</a>", Str(step, "step"),
                        HtmlEscape(Str(step, "graph") + "/" + Str(step, "node") + " " + Str(step, "output")));
  }
  html += "</nav>\n";
  if (unreadable > 0) html += fmt::format("<p>{} lines of trace.jsonl could not be read.</p>\n", unreadable);
  if (cut) html += fmt::format("<p>Only the first {} steps are shown.</p>\n", kMaxSteps);
  html += "<div class=\"replay\">\n<div class=\"program\">\n";
  html += input.program_svg != nullptr && !input.program_svg->empty()
              ? *input.program_svg
              : std::string("<p>The program cannot be drawn.</p>");
  html += "\n</div>\n<div>\n";
  // The run's start: frames numbered 0000, which no trace line lists.
  std::vector<std::string> start;
  std::error_code error;
  if (fs::is_directory(input.folder / "images", error)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(input.folder / "images", error)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("0000_") && name.ends_with(".png")) start.push_back("images/" + name);
    }
  }
  std::sort(start.begin(), start.end());
  if (!start.empty()) {
    html += "<section class=\"step\" id=\"start\">\n<h2>Start</h2>\n";
    if (!steps.empty())
      html += "<p><a class=\"next\" href=\"#step-" + Str(steps.front(), "step") + "\">next &rarr;</a></p>\n";
    html += Frames(start) + "</section>\n";
  }
  for (size_t i = 0; i < steps.size(); ++i) {
    const ordered_json& step = steps[i];
    const std::string number = Str(step, "step");
    const std::string kind = Str(step, "kind");
    html += fmt::format("<section class=\"step\" id=\"step-{}\">\n<h2>Step {}: {}/{}{}</h2>\n", number,
                        number, HtmlEscape(Str(step, "graph")), HtmlEscape(Str(step, "node")),
                        kind.empty() ? "" : " <small>" + HtmlEscape(kind) + "</small>");
    html += "<p>";
    if (i > 0)
      html += "<a class=\"prev\" href=\"#step-" + Str(steps[i - 1], "step") + "\">&larr; previous</a> ";
    if (i + 1 < steps.size())
      html += "<a class=\"next\" href=\"#step-" + Str(steps[i + 1], "step") + "\">next &rarr;</a>";
    html += "</p>\n";
    html += fmt::format(
        "<table><tr><th>output</th><th>edge</th><th>next</th><th>sim time</th></tr><tr><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{} &rarr; {}</td></tr></table>\n",
        HtmlEscape(Str(step, "output")), HtmlEscape(Str(step, "edge")),
        HtmlEscape(Str(step, "next").empty()         ? "(end)"
                   : Str(step, "next_graph").empty() ? Str(step, "next")
                                                     : Str(step, "next_graph") + "/" + Str(step, "next")),
        Seconds(step.value("sim_start", ordered_json())), Seconds(step.value("sim_end", ordered_json())));
    const ordered_json details = step.value("details", ordered_json::object());
    if (const std::string check = Str(details, "failed_check"); !check.empty()) {
      html += "<p class=\"failed-check\">Failed check " + HtmlEscape(check) +
              (Str(details, "reason").empty() ? "" : ": " + HtmlEscape(Str(details, "reason"))) + "</p>\n";
    }
    html += Perception(details);
    std::vector<std::string> images;
    if (step.contains("images") && step["images"].is_array()) {
      for (const ordered_json& image : step["images"])
        if (image.is_string()) images.push_back(image.get<std::string>());
    }
    html += Frames(images);
    html += "</section>\n";
  }
  html += "</div>\n</div>\n<script>" + std::string(kReplayScript) + "</script>\n</body>\n</html>\n";
  return html;
}

int WriteReplayPages(const fs::path& dir, const std::vector<Job>& jobs,
                     const std::map<std::string, Record>& records) {
  std::map<fs::path, std::string> drawn;  // program file -> its SVG, drawn once per program
  int written = 0;
  for (const Job& job : jobs) {
    auto found = records.find(job.id);
    if (found == records.end()) continue;
    const fs::path folder = dir / "jobs" / job.id;
    std::error_code error;
    if (!fs::is_regular_file(folder / "trace.jsonl", error) || fs::exists(folder / "replay.html", error))
      continue;
    if (fs::file_size(folder / "trace.jsonl", error) > kMaxTraceBytes) continue;
    auto svg = drawn.find(job.program_path);
    if (svg == drawn.end()) {
      std::string drawing;
      lang::LoadResult loaded = lang::LoadProgram(job.program_path);
      if (loaded.program) {
        std::string ignored;
        drawing = report::ProgramSvg(*loaded.program, std::nullopt,
                                     dir / fmt::format(".replay-graph-{}.svg", ::getpid()), ignored);
      }
      svg = drawn.emplace(job.program_path, std::move(drawing)).first;
    }
    durable::WriteFile(folder / "replay.html", ReplayHtml({&job, &found->second, folder, &svg->second}));
    ++written;
  }
  return written;
}

}  // namespace roboflow::batch
