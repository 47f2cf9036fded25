#include "roboflow/authoring/default_program.h"

#include <map>
#include <set>

#include <fmt/format.h>

#include "names.h"

namespace roboflow::authoring {
namespace {

constexpr const char* kRule = "demo";

bool ParamsMatch(lang::NodeKind kind, const lang::NodeParams& params) {
  switch (kind) {
    case lang::NodeKind::kLookAt:
      return std::holds_alternative<lang::LookAtParams>(params);
    case lang::NodeKind::kNavigate:
      return std::holds_alternative<lang::NavigateParams>(params);
    case lang::NodeKind::kManipulate:
      return std::holds_alternative<lang::ManipulateParams>(params);
    case lang::NodeKind::kCall:
      return std::holds_alternative<lang::CallParams>(params);
    case lang::NodeKind::kSuccess:
    case lang::NodeKind::kFailure:
      return std::holds_alternative<lang::TerminalParams>(params);
  }
  return false;
}

// `base`, or base_2, base_3, ... : the first not in `taken`.
std::string FreeName(const std::string& base, const std::set<std::string>& taken) {
  if (!taken.contains(base)) return base;
  for (int suffix = 2;; ++suffix) {
    std::string name = fmt::format("{}_{}", base, suffix);
    if (!taken.contains(name)) return name;
  }
}

// Merges the graphs of imported programs into `program` under the names the
// parser gives imported graphs ("<file name>.<graph>"), with their calls
// renamed to match.
class ImportMerger {
 public:
  ImportMerger(const DemoProgram& demo, lang::Program& program, core::DiagnosticSink& sink)
      : demo_(demo), program_(program), sink_(sink) {}

  void Merge() {
    for (const ProgramImport& import : demo_.imports) {
      const lang::Program& imported = import.program;
      if (imported.name == "main") {
        sink_.Error(
            "import",
            fmt::format("import '{}' has the name of the default program's graph 'main'", import.path),
            demo_.location);
        continue;
      }
      if (!by_name_.emplace(imported.name, &imported).second) {
        sink_.Error("import",
                    fmt::format("two imports are named '{}' (the second is {})", imported.name, import.path),
                    demo_.location);
        continue;
      }
      const std::filesystem::path file = (demo_.file.parent_path() / import.path).lexically_normal();
      program_.imported_files.push_back(file);
      for (const std::filesystem::path& nested : imported.imported_files)
        program_.imported_files.push_back(nested);

      std::map<std::string, std::string> renamed;
      for (const lang::Graph& graph : imported.graphs) renamed[graph.name] = Qualified(imported, graph);
      for (const lang::Graph& graph : imported.graphs) {
        const std::string name = renamed[graph.name];
        if (program_.FindGraph(name) != nullptr) continue;  // a library two imports share
        lang::Graph merged = graph;
        merged.name = name;
        if (graph.name == graph.local_name) merged.file = file;
        for (lang::Node& node : merged.nodes) {
          if (auto* call = std::get_if<lang::CallParams>(&node.params)) {
            if (auto it = renamed.find(call->graph); it != renamed.end()) call->graph = it->second;
          }
        }
        program_.graphs.push_back(std::move(merged));
      }
    }
  }

  // The qualified graph of a call target "<import>" or "<import>.<graph>",
  // or an error at the step.
  std::optional<std::string> Resolve(const std::string& target, const core::SourceLocation& where) {
    const size_t dot = target.find('.');
    const std::string import_name = target.substr(0, dot);
    auto it = by_name_.find(import_name);
    if (it == by_name_.end()) {
      std::string names;
      for (const auto& [name, program] : by_name_) names += (names.empty() ? "" : ", ") + name;
      sink_.Error("call",
                  fmt::format("call target '{}' names no imported program (imports: {})", target,
                              names.empty() ? "none" : names),
                  where);
      return std::nullopt;
    }
    const lang::Program& imported = *it->second;
    const std::string local = dot == std::string::npos ? imported.main_graph : target.substr(dot + 1);
    const lang::Graph* graph = imported.FindGraph(local);
    if (graph == nullptr || graph->name != graph->local_name) {
      sink_.Error("call", fmt::format("imported program '{}' has no graph '{}'", import_name, local), where);
      return std::nullopt;
    }
    return Qualified(imported, *graph);
  }

 private:
  static std::string Qualified(const lang::Program& imported, const lang::Graph& graph) {
    // The imported file's own graphs get its name as prefix; graphs it
    // imported itself are qualified already.
    return graph.name == graph.local_name ? fmt::format("{}.{}", imported.name, graph.local_name)
                                          : graph.name;
  }

  const DemoProgram& demo_;
  lang::Program& program_;
  core::DiagnosticSink& sink_;
  std::map<std::string, const lang::Program*> by_name_;
};

}  // namespace

DefaultProgramResult BuildDefaultProgram(const DemoProgram& demo) {
  DefaultProgramResult result;
  core::DiagnosticSink& sink = result.diagnostics;
  if (!IsProgramName(demo.name)) {
    sink.Error(kRule,
               fmt::format("program name '{}' must match [a-z][a-z0-9_]* (and not be a YAML 1.1 boolean)",
                           demo.name),
               demo.location);
  }
  if (demo.steps.empty()) {
    sink.Error(kRule, "a demonstration must show at least one procedure to make a program", demo.location);
  }

  lang::Program program;
  program.name = demo.name;
  program.description = demo.description;
  program.file = demo.file;
  program.main_graph = "main";
  program.graphs.emplace_back();
  ImportMerger imports(demo, program, sink);
  imports.Merge();

  std::vector<std::string> names;
  std::set<std::string> taken;
  std::map<std::string, size_t> first_use;
  for (size_t i = 0; i < demo.steps.size(); ++i) {
    const ProcedureInstance& step = demo.steps[i];
    const std::string name = step.name.empty() ? fmt::format("step_{}", i + 1) : step.name;
    if (!step.name.empty() && !IsProgramName(step.name)) {
      sink.Error(
          kRule,
          fmt::format("step {} is named '{}'; node names must match [a-z][a-z0-9_]* (and not be a YAML "
                      "1.1 boolean)",
                      i + 1, step.name),
          step.location);
    }
    if (auto [it, inserted] = first_use.emplace(name, i); !inserted) {
      sink.Error(kRule, fmt::format("steps {} and {} are both named '{}'", it->second + 1, i + 1, name),
                 step.location);
    }
    names.push_back(name);
    taken.insert(name);
  }
  const std::string success_name = FreeName("done", taken);
  taken.insert(success_name);
  const std::string failure_name = FreeName("failed", taken);

  lang::Graph& main = program.graphs.front();
  main.name = main.local_name = "main";
  main.file_name = demo.name;
  main.file = demo.file;
  main.location = demo.location;
  main.start = names.empty() ? success_name : names.front();
  bool can_fail = false;
  for (size_t i = 0; i < demo.steps.size(); ++i) {
    const ProcedureInstance& step = demo.steps[i];
    if (lang::IsTerminal(step.kind)) {
      sink.Error(
          kRule,
          fmt::format("step {} ({}) is a {} terminal; a demonstration shows look_at, navigate, manipulate "
                      "or call",
                      i + 1, names[i], lang::NodeKindName(step.kind)),
          step.location);
      continue;
    }
    if (!ParamsMatch(step.kind, step.params)) {
      sink.Error(kRule,
                 fmt::format("step {} ({}) is a {} but carries the parameters of another kind", i + 1,
                             names[i], lang::NodeKindName(step.kind)),
                 step.location);
      continue;
    }
    lang::Node node;
    node.name = names[i];
    node.kind = step.kind;
    node.params = step.params;
    node.location = step.location;
    node.param_location = step.location;
    if (auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params)) {
      if (!IsProgramName(manipulate->action)) {
        sink.Error("action",
                   fmt::format("step {} ({}) names action '{}'; action names must match [a-z][a-z0-9_]*",
                               i + 1, names[i], manipulate->action),
                   step.location);
      }
      manipulate->action_file =
          (demo.file.parent_path() / "actions" / (manipulate->action + ".action.yaml")).lexically_normal();
    }
    if (auto* call = std::get_if<lang::CallParams>(&node.params)) {
      if (std::optional<std::string> graph = imports.Resolve(call->target, step.location))
        call->graph = *graph;
    }
    const std::string& next = i + 1 < demo.steps.size() ? names[i + 1] : success_name;
    for (std::string_view output : lang::OutputsOf(step.kind)) {
      const bool succeeded = output == "success" || output == "done";
      can_fail = can_fail || !succeeded;
      node.edges.push_back({std::string(output), succeeded ? next : failure_name, step.location});
    }
    main.nodes.push_back(std::move(node));
  }
  lang::Node success;
  success.name = success_name;
  success.kind = lang::NodeKind::kSuccess;
  success.params = lang::TerminalParams{};
  success.location = demo.location;
  main.nodes.push_back(success);
  if (can_fail) {
    lang::Node failure = success;
    failure.name = failure_name;
    failure.kind = lang::NodeKind::kFailure;
    main.nodes.push_back(std::move(failure));
  }

  if (!sink.has_errors()) result.program = std::move(program);
  return result;
}

}  // namespace roboflow::authoring
