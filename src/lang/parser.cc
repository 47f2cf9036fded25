#include "roboflow/lang/parser.h"

#include <algorithm>
#include <exception>
#include <map>

#include <fmt/format.h>

#include "file_reader.h"
#include "roboflow/core/files.h"
#include "roboflow/lang/analysis.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::lang {
namespace {

namespace fs = std::filesystem;
using core::SourceLocation;

// YAML aliases share nodes, so a tiny file can describe a huge tree ("billion
// laughs"); every walk over it, the strict reader's duplicate-key check
// included, would take exponential time. Such a file is refused before it is
// walked.
constexpr long kMaxExpandedNodes = 200'000;

bool ExpandsBeyond(const YAML::Node& node, long& budget) {
  if (--budget < 0) return true;
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (ExpandsBeyond(it->first, budget) || ExpandsBeyond(it->second, budget)) return true;
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& child : node) {
      if (ExpandsBeyond(child, budget)) return true;
    }
  }
  return false;
}

// Strict parse (yaml::ParseText) guarded against alias expansion.
std::optional<YAML::Node> ParseDocument(std::string_view text, const std::string& file,
                                        core::DiagnosticSink& sink, std::string_view rule) {
  // Without a '*' there is no alias, and the extra parse (yaml-cpp takes
  // about a millisecond for a page of YAML) is skipped.
  if (text.find('*') == std::string_view::npos) return yaml::ParseText(text, file, sink, rule);
  try {
    long budget = kMaxExpandedNodes;
    if (ExpandsBeyond(YAML::Load(std::string(text)), budget)) {
      sink.Error(
          std::string(rule),
          fmt::format("the document has more than {} nodes once its aliases are expanded", kMaxExpandedNodes),
          {file, 1, 1});
      return std::nullopt;
    }
  } catch (const YAML::Exception&) {
    // ParseText reports the syntax error with its location.
  }
  return yaml::ParseText(text, file, sink, rule);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += fmt::format("{}{}", text.empty() ? "" : ", ", name);
  return text.empty() ? std::string("none") : text;
}

class Loader {
 public:
  explicit Loader(const LoadOptions& options) : options_(options) {
    if (!options_.read_file) options_.read_file = ReadTextFile;
    if (!options_.check_action) options_.check_action = CheckActionHeader;
  }

  LoadResult Run(std::string_view text, const fs::path& file);

 private:
  struct Import {
    std::optional<size_t> unit;  // the imported unit, when it could be read
    bool ok = false;             // read and valid: calls into it are checked
  };
  struct Unit {
    fs::path path;    // as shown in diagnostics
    std::string key;  // identity of the file
    detail::FileUnit content;
    std::vector<Import> imports;  // one per content.imports entry
    bool valid = false;
  };

  size_t LoadUnit(std::string_view text, const fs::path& path, const std::string& key);
  void LoadImport(size_t unit, size_t entry);
  void ResolveCalls(size_t unit);
  void ResolveActions(size_t unit);
  Program Build() const;

  std::string Qualify(size_t unit, std::string_view local) const {
    return unit == 0 ? std::string(local) : fmt::format("{}.{}", units_[unit].content.name, local);
  }
  static std::string KeyOf(const fs::path& path) { return fs::absolute(path).lexically_normal().string(); }
  void RankFile(const std::string& file) { rank_.emplace(file, rank_.size()); }
  core::DiagnosticSink Sorted() const;

  LoadOptions options_;
  core::DiagnosticSink sink_;
  std::vector<Unit> units_;
  std::map<std::string, size_t> by_key_;
  std::vector<size_t> stack_;              // units being loaded: an import of one of them is a cycle
  std::map<std::string, size_t> by_name_;  // imported units by their import name
  std::map<std::string, bool> actions_;    // action file key -> valid
  std::map<std::string, size_t> rank_;     // diagnostics are grouped by file in this order
};

LoadResult Loader::Run(std::string_view text, const fs::path& file) {
  LoadUnit(text, file, KeyOf(file));
  LoadResult result;
  if (!sink_.has_errors()) {
    Program program = Build();
    AddProgramWarnings(program, sink_);
    result.program = std::move(program);
  }
  result.diagnostics = Sorted();
  return result;
}

size_t Loader::LoadUnit(std::string_view text, const fs::path& path, const std::string& key) {
  const size_t index = units_.size();
  units_.push_back({path, key, {}, {}, false});
  by_key_.emplace(key, index);
  RankFile(path.string());
  const int errors_before = sink_.error_count();

  if (std::optional<YAML::Node> root = ParseDocument(text, path.string(), sink_, "syntax")) {
    units_[index].content = detail::ReadFileUnit(*root, path.string(), sink_);
  }
  units_[index].imports.resize(units_[index].content.imports.size());
  stack_.push_back(index);
  for (size_t entry = 0; entry < units_[index].content.imports.size(); ++entry) LoadImport(index, entry);
  stack_.pop_back();
  ResolveCalls(index);
  ResolveActions(index);
  units_[index].valid = sink_.error_count() == errors_before;
  return index;
}

void Loader::LoadImport(size_t unit, size_t entry) {
  const detail::ImportEntry import = units_[unit].content.imports[entry];
  const fs::path path = (units_[unit].path.parent_path() / import.text).lexically_normal();
  const std::string key = KeyOf(path);
  auto error = [&](std::string message) { sink_.Error("import", std::move(message), import.location); };

  for (size_t earlier = 0; earlier < entry; ++earlier) {
    const detail::ImportEntry& other = units_[unit].content.imports[earlier];
    if (KeyOf((units_[unit].path.parent_path() / other.text).lexically_normal()) == key) {
      error(fmt::format("'{}' is imported twice (also on line {})", import.text, other.location.line));
      units_[unit].imports[entry].unit = units_[unit].imports[earlier].unit;
      return;
    }
  }
  if (auto on_stack =
          std::find_if(stack_.begin(), stack_.end(), [&](size_t u) { return units_[u].key == key; });
      on_stack != stack_.end()) {
    std::string cycle;
    for (auto it = on_stack; it != stack_.end(); ++it) cycle += units_[*it].path.string() + " -> ";
    error(fmt::format("imports form a cycle: {}{}", cycle, units_[*on_stack].path.string()));
    units_[unit].imports[entry].unit = *on_stack;
    return;
  }

  size_t child = 0;
  if (auto known = by_key_.find(key); known != by_key_.end()) {
    child = known->second;
  } else {
    FileText file = options_.read_file(path);
    if (!file.text) {
      error(fmt::format("cannot read imported file '{}' ({}: {})", import.text, path.string(), file.error));
      return;
    }
    child = LoadUnit(*file.text, path, key);
  }
  units_[unit].imports[entry].unit = child;
  const Unit& imported = units_[child];
  if (!imported.valid) {
    error(fmt::format("imported file '{}' is not valid", import.text));
    return;
  }
  const std::string& name = imported.content.name;
  if (units_[unit].content.HasGraph(name)) {
    error(fmt::format("import '{}' ({}) has the same name as a graph of this file", name, import.text));
    return;
  }
  if (auto [it, inserted] = by_name_.emplace(name, child); !inserted && it->second != child) {
    error(fmt::format("import name '{}' of {} is already the name of {}", name, path.string(),
                      units_[it->second].path.string()));
    return;
  }
  units_[unit].imports[entry].ok = true;
}

void Loader::ResolveCalls(size_t unit) {
  const detail::FileUnit& content = units_[unit].content;
  // Import names of this file, for calls; an import that failed is known but
  // unchecked, so a call into it is not a second error.
  std::map<std::string, const Import*, std::less<>> imports;
  std::vector<std::string> import_names;
  bool unknown_imports = false;  // an import could not be read: its name is unknown
  for (const Import& import : units_[unit].imports) {
    const bool named = import.unit && !units_[*import.unit].content.name.empty();
    unknown_imports = unknown_imports || !named;
    if (!named) continue;
    const std::string& name = units_[*import.unit].content.name;
    imports.emplace(name, &import);
    import_names.push_back(name);
  }

  for (Graph& graph : units_[unit].content.graphs) {
    for (Node& node : graph.nodes) {
      auto* call = std::get_if<CallParams>(&node.params);
      if (call == nullptr || call->target.empty()) continue;  // empty: its parameter error is reported
      auto error = [&](std::string message) { sink_.Error("call", std::move(message), node.param_location); };
      const std::string& target = call->target;
      const size_t dot = target.find('.');
      const std::string first = target.substr(0, dot);
      const std::string second = dot == std::string::npos ? std::string() : target.substr(dot + 1);
      const bool well_formed =
          yaml::IsIdentifier(first) && (dot == std::string::npos || yaml::IsIdentifier(second));
      if (!well_formed) {
        error(fmt::format("call target '{}' must be <graph>, <import> or <import>.<graph>", target));
        continue;
      }
      if (dot == std::string::npos && content.HasGraph(first)) {
        call->graph = Qualify(unit, first);
        continue;
      }
      auto import = imports.find(first);
      if (import == imports.end()) {
        if (unknown_imports) continue;
        if (dot == std::string::npos) {
          error(fmt::format("call target '{}' is neither a graph of this file ({}) nor an import ({})",
                            target, JoinNames(content.graph_names), JoinNames(import_names)));
        } else {
          error(fmt::format("call target '{}': '{}' is not an import of this file (imports: {})", target,
                            first, JoinNames(import_names)));
        }
        continue;
      }
      if (!import->second->ok) continue;
      const size_t callee = *import->second->unit;
      const std::string local = dot == std::string::npos ? units_[callee].content.main : second;
      if (!units_[callee].content.HasGraph(local)) {
        error(fmt::format("import '{}' has no graph '{}' (its graphs: {})", first, local,
                          JoinNames(units_[callee].content.graph_names)));
        continue;
      }
      call->graph = Qualify(callee, local);
    }
  }
}

void Loader::ResolveActions(size_t unit) {
  const fs::path folder = units_[unit].path.parent_path() / units_[unit].content.actions_dir;
  for (Graph& graph : units_[unit].content.graphs) {
    for (Node& node : graph.nodes) {
      auto* manipulate = std::get_if<ManipulateParams>(&node.params);
      if (manipulate == nullptr || manipulate->action.empty()) continue;
      auto error = [&](std::string message) {
        sink_.Error("action", std::move(message), node.param_location);
      };
      if (!yaml::IsIdentifier(manipulate->action)) {
        error(fmt::format("action name '{}' must match [a-z][a-z0-9_]*", manipulate->action));
        continue;
      }
      manipulate->action_file = (folder / (manipulate->action + ".action.yaml")).lexically_normal();
      const std::string shown = manipulate->action_file.string();
      const std::string key = KeyOf(manipulate->action_file);
      auto known = actions_.find(key);
      if (known == actions_.end()) {
        FileText file = options_.read_file(manipulate->action_file);
        if (!file.text) {
          error(fmt::format("action '{}' has no action file {} ({})", manipulate->action, shown, file.error));
          continue;
        }
        core::DiagnosticSink action_sink;
        options_.check_action(manipulate->action_file, *file.text, action_sink);
        RankFile(shown);
        sink_.Append(action_sink);
        known = actions_.emplace(key, !action_sink.has_errors()).first;
      }
      if (!known->second) error(fmt::format("action file {} is not valid", shown));
    }
  }
}

Program Loader::Build() const {
  Program program;
  const detail::FileUnit& root = units_.front().content;
  program.name = root.name;
  program.description = root.description;
  program.file = units_.front().path;
  program.main_graph = root.main;
  for (size_t unit = 0; unit < units_.size(); ++unit) {
    if (unit > 0) program.imported_files.push_back(units_[unit].path);
    for (const Graph& graph : units_[unit].content.graphs) {
      Graph qualified = graph;
      qualified.name = Qualify(unit, graph.local_name);
      qualified.file_name = units_[unit].content.name;
      qualified.file = units_[unit].path;
      program.graphs.push_back(std::move(qualified));
    }
  }
  return program;
}

core::DiagnosticSink Loader::Sorted() const {
  std::vector<core::Diagnostic> diagnostics = sink_.diagnostics();
  auto rank = [&](const core::Diagnostic& d) {
    auto it = rank_.find(d.location.file);
    return it == rank_.end() ? rank_.size() : it->second;
  };
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [&](const core::Diagnostic& a, const core::Diagnostic& b) {
                     return std::tuple(rank(a), a.location.line, a.location.column) <
                            std::tuple(rank(b), b.location.line, b.location.column);
                   });
  core::DiagnosticSink sorted;
  for (core::Diagnostic& diagnostic : diagnostics) sorted.Add(std::move(diagnostic));
  return sorted;
}

LoadResult Guarded(const std::filesystem::path& file, const LoadOptions& options,
                   const std::function<LoadResult(Loader&)>& run) {
  // The loader reports bad input as diagnostics; an exception here is a bug,
  // reported as such rather than unwinding through the caller.
  try {
    Loader loader(options);
    return run(loader);
  } catch (const std::exception& error) {
    LoadResult result;
    result.diagnostics.Error("internal",
                             fmt::format("internal error while reading the program: {}", error.what()),
                             {file.string(), 0, 0});
    return result;
  }
}

}  // namespace

FileText ReadTextFile(const std::filesystem::path& file) {
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (!fs::exists(status)) return {std::nullopt, "no such file"};
  if (!fs::is_regular_file(status)) return {std::nullopt, "not a regular file"};
  const std::uintmax_t size = fs::file_size(file, error);
  if (error) return {std::nullopt, error.message()};
  if (size > kMaxFileBytes) return {std::nullopt, fmt::format("larger than {} bytes", kMaxFileBytes)};
  std::optional<std::string> text = core::ReadFile(file);
  if (!text) return {std::nullopt, "cannot open it"};
  return {std::move(text), {}};
}

void CheckActionHeader(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink) {
  std::optional<YAML::Node> root = ParseDocument(text, file.string(), sink, "action");
  if (!root) return;
  const bool starts_right = root->IsMap() && root->begin() != root->end() &&
                            root->begin()->first.IsScalar() &&
                            root->begin()->first.Scalar() == "roboflow_action";
  if (!starts_right) {
    SourceLocation where{file.string(), 1, 1};
    if (root->IsMap() && root->begin() != root->end()) {
      const YAML::Mark mark = root->begin()->first.Mark();
      where = {file.string(), mark.line + 1, mark.column + 1};
    }
    sink.Error("action", "an action file must start with the key 'roboflow_action'", where);
  }
}

LoadResult LoadProgram(const std::filesystem::path& file) { return LoadProgram(file, LoadOptions{}); }

LoadResult LoadProgram(const std::filesystem::path& file, const LoadOptions& options) {
  const FileReader read = options.read_file ? options.read_file : FileReader(ReadTextFile);
  FileText text = read(file);
  if (!text.text) {
    LoadResult result;
    result.diagnostics.Error("io", fmt::format("cannot read file: {}", text.error), {file.string(), 0, 0});
    return result;
  }
  return ParseProgram(*text.text, file, options);
}

LoadResult ParseProgram(std::string_view text, const std::filesystem::path& file) {
  return ParseProgram(text, file, LoadOptions{});
}

LoadResult ParseProgram(std::string_view text, const std::filesystem::path& file,
                        const LoadOptions& options) {
  return Guarded(file, options, [&](Loader& loader) { return loader.Run(text, file); });
}

}  // namespace roboflow::lang
