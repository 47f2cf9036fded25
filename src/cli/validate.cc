// `roboflow validate FILE...`: checks each file as the kind its first key
// names and prints every diagnostic. Exit 0 when every file is valid
// (warnings allowed), 1 otherwise, also when a file cannot be read: the check
// of that file failed (cli.md gives validate only 0 and 1 for its verdict).

#include <array>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "roboflow/actions/action.h"
#include "roboflow/batch/job.h"
#include "roboflow/core/diagnostics.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/lang/parser.h"
#include "roboflow/scenario/demo.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"
#include "roboflow/world/layout_check.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::cli {
namespace {

namespace fs = std::filesystem;

// Checks one file whose text has been read, reporting into `sink`.
using Validator = void (*)(const fs::path& file, std::string_view text, core::DiagnosticSink& sink);

void ValidateProgram(const fs::path& file, std::string_view text, core::DiagnosticSink& sink) {
  // Rule `action` checks the whole action file a manipulate node names.
  lang::LoadOptions options;
  options.check_action = actions::CheckActionFile;
  sink.Append(lang::ParseProgram(text, file, options).diagnostics);
}

// A scenario is also composed into its world, without stepping it, so that
// everything `run` and `scene` refuse before the first step is refused here
// (meshes that do not load, sizes MuJoCo cannot take, objects that overlap
// or do not fit), plus what only some seeds would break: a randomized object
// whose footprint can leave its surface.
void ValidateScenario(const fs::path& file, std::string_view text, core::DiagnosticSink& sink) {
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(text, file);
  sink.Append(loaded.diagnostics);
  if (!loaded.scenario) return;
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario);
  sink.Append(composed.diagnostics);
  if (!composed.world) return;
  sink.Append(world::CheckRandomizedExtents(*loaded.scenario, *composed.world));
}

// The demonstration and the scenario it names (names it uses are checked
// against that scenario's objects and locations).
void ValidateDemo(const fs::path& file, std::string_view text, core::DiagnosticSink& sink) {
  sink.Append(scenario::ParseDemo(text, file).diagnostics);
}

// A suite is checked the way `roboflow batch` plans it: the suite file, then
// every program (with its imports and action files) and every scenario its
// entries name or match, so a suite that validates can be run.
void ValidateSuite(const fs::path& file, std::string_view, core::DiagnosticSink& sink) {
  sink.Append(batch::PlanSuite(file).diagnostics);
}

struct FileKind {
  std::string_view first_key;
  std::string_view name;
  Validator validate;  // nullptr: this build has no loader for the kind yet
};

// The kinds of input file, by the key each starts with (docs/language.md,
// docs/actions.md, docs/scenarios.md). A new loader is one line here.
constexpr std::array<FileKind, 5> kFileKinds = {{
    {"roboflow", "program", ValidateProgram},
    {"roboflow_action", "action", actions::ValidateActionFile},
    {"roboflow_scenario", "scenario", ValidateScenario},
    {"roboflow_demo", "demonstration", ValidateDemo},
    {"roboflow_suite", "suite", ValidateSuite},
}};

std::string KindList() {
  std::string text;
  for (size_t i = 0; i < kFileKinds.size(); ++i) {
    text += i == 0 ? "" : (i + 1 == kFileKinds.size() ? " or " : ", ");
    text += kFileKinds[i].first_key;
  }
  return text;
}

struct FileReport {
  std::string file;
  std::string_view kind;  // empty when it could not be told
  core::DiagnosticSink diagnostics;
};

// Finds the file's kind from its first key and runs that kind's validator.
FileReport ValidateFile(const fs::path& file) {
  FileReport report{file.string(), {}, {}};
  core::DiagnosticSink& sink = report.diagnostics;
  lang::FileText text = lang::ReadTextFile(file);
  if (!text.text) {
    sink.Error("io", fmt::format("cannot read file: {}", text.error), {file.string(), 0, 0});
    return report;
  }
  YAML::Node root;
  try {
    root = YAML::Load(*text.text);
  } catch (const YAML::Exception&) {
    yaml::ParseText(*text.text, file.string(), sink);  // reports the located syntax error
    return report;
  }
  if (!root.IsMap() || root.begin() == root.end() || !root.begin()->first.IsScalar()) {
    sink.Error("version",
               fmt::format("cannot tell what kind of file this is: it must start with {}", KindList()),
               {file.string(), 1, 1});
    return report;
  }
  const YAML::Node key = root.begin()->first;
  const YAML::Mark mark = key.Mark();
  const core::SourceLocation where{file.string(), mark.line + 1, mark.column + 1};
  for (const FileKind& kind : kFileKinds) {
    if (key.Scalar() != kind.first_key) continue;
    report.kind = kind.name;
    if (kind.validate == nullptr) {
      sink.Error("version",
                 fmt::format("{} files ({}) cannot be validated by this build", kind.name, kind.first_key),
                 where);
    } else {
      kind.validate(file, *text.text, sink);
    }
    return report;
  }
  sink.Error("version",
             fmt::format("the first key '{}' names no kind of file (expected {})", key.Scalar(), KindList()),
             where);
  return report;
}

nlohmann::ordered_json ToJson(const std::vector<FileReport>& reports) {
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  bool all_valid = true;
  for (const FileReport& report : reports) {
    nlohmann::ordered_json diagnostics = nlohmann::ordered_json::array();
    for (const core::Diagnostic& d : report.diagnostics.diagnostics()) {
      diagnostics.push_back({{"severity", d.severity == core::Severity::kError ? "error" : "warning"},
                             {"rule", d.rule},
                             {"message", d.message},
                             {"file", d.location.file},
                             {"line", d.location.line},
                             {"column", d.location.column}});
    }
    const bool valid = !report.diagnostics.has_errors();
    all_valid = all_valid && valid;
    files.push_back({{"file", report.file},
                     {"kind", report.kind.empty() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(report.kind)},
                     {"valid", valid},
                     {"errors", report.diagnostics.error_count()},
                     {"warnings", report.diagnostics.warning_count()},
                     {"diagnostics", diagnostics}});
  }
  return {{"valid", all_valid}, {"files", files}};
}

std::string Plural(int count, std::string_view word) {
  return fmt::format("{} {}{}", count, word, count == 1 ? "" : "s");
}

struct Options {
  std::vector<std::string> files;
  bool json = false;
};

int Run(const Options& options) {
  std::vector<FileReport> reports;
  int valid = 0, errors = 0, warnings = 0;
  for (const std::string& file : options.files) {
    FileReport report = ValidateFile(file);
    std::cerr << report.diagnostics.FormatAll();
    valid += report.diagnostics.has_errors() ? 0 : 1;
    errors += report.diagnostics.error_count();
    warnings += report.diagnostics.warning_count();
    reports.push_back(std::move(report));
  }
  // File names are bytes and may be in another encoding: JSON holds UTF-8
  // only, so such bytes show as U+FFFD rather than failing the command.
  if (options.json)
    std::cout << ToJson(reports).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << '\n';
  std::cerr << fmt::format("validate: {} of {} valid ({}, {})\n", valid,
                           Plural(static_cast<int>(reports.size()), "file"), Plural(errors, "error"),
                           Plural(warnings, "warning"));
  return valid == static_cast<int>(reports.size()) ? core::kExitOk : core::kExitCheckFailed;
}

}  // namespace

void AddValidateCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "validate", "Check programs, actions, scenarios, demonstrations and suites (kind from the first key)");
  command->add_option("FILE", options->files, "files to check")->required();
  command->add_flag("--json", options->json, "also print the diagnostics as JSON on stdout");
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
