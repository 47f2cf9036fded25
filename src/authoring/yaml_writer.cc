#include "roboflow/authoring/yaml_writer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "roboflow/yaml/writer.h"

namespace roboflow::authoring {
namespace {

namespace fs = std::filesystem;

bool IsRootGraph(const lang::Graph& graph) { return graph.name.find('.') == std::string::npos; }

// The shortest text that reads back as exactly `value`, always a float.
std::string Number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::string text = fmt::format("{}", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string Params(const lang::Node& node) {
  if (const auto* look = std::get_if<lang::LookAtParams>(&node.params)) {
    return fmt::format("look_at: {{pan: {}, tilt: {}}}", Number(look->pan), Number(look->tilt));
  }
  if (const auto* navigate = std::get_if<lang::NavigateParams>(&node.params)) {
    if (navigate->location)
      return fmt::format("navigate: {{to: {}}}", yaml::PlainScalar(*navigate->location));
    if (navigate->by) {
      const auto& by = *navigate->by;
      return fmt::format("navigate: {{by: [{}, {}, {}]}}", Number(by[0]), Number(by[1]), Number(by[2]));
    }
    const auto& pose = navigate->pose.value_or(std::array<double, 3>{});
    return fmt::format("navigate: {{pose: [{}, {}, {}]}}", Number(pose[0]), Number(pose[1]), Number(pose[2]));
  }
  if (const auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params)) {
    if (manipulate->similarity) {
      return fmt::format("manipulate: {{action: {}, similarity: {}}}", yaml::PlainScalar(manipulate->action),
                         Number(*manipulate->similarity));
    }
    return fmt::format("manipulate: {{action: {}}}", yaml::PlainScalar(manipulate->action));
  }
  if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
    return fmt::format("call: {}", yaml::PlainScalar(call->target));
  }
  return "";
}

// `path` as written in a file at `file`: relative to its folder.
std::string RelativeTo(const fs::path& path, const fs::path& file) {
  const fs::path base = file.parent_path();
  if (base.empty() || path.is_absolute() != base.is_absolute())
    return path.lexically_normal().generic_string();
  return path.lexically_relative(base).generic_string();
}

}  // namespace

WrittenProgram WriteProgramYaml(const lang::Program& program) {
  WrittenProgram written;
  std::vector<const lang::Graph*> roots;
  for (const lang::Graph& graph : program.graphs) {
    if (IsRootGraph(graph)) roots.push_back(&graph);
  }

  // The folder of the actions, and the files the root graphs call into.
  std::optional<std::string> actions;
  std::vector<std::string> imports;
  for (const lang::Graph* graph : roots) {
    for (const lang::Node& node : graph->nodes) {
      if (const auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params)) {
        const std::string folder = RelativeTo(manipulate->action_file.parent_path(), program.file);
        if (actions && *actions != folder) {
          written.error = fmt::format(
              "the action files are in two folders, {} and {}; a program file names one", *actions, folder);
          return written;
        }
        actions = folder;
      }
      if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
        const lang::Graph* callee = program.FindGraph(call->graph);
        if (callee == nullptr) {
          written.error = fmt::format("{}/{} calls '{}', which is not a graph of the program", graph->name,
                                      node.name, call->graph);
          return written;
        }
        if (IsRootGraph(*callee)) continue;
        if (callee->file.empty()) {
          written.error = fmt::format("{}/{} calls imported graph '{}' whose file is not known", graph->name,
                                      node.name, call->graph);
          return written;
        }
        const std::string path = RelativeTo(callee->file, program.file);
        if (std::find(imports.begin(), imports.end(), path) == imports.end()) imports.push_back(path);
      }
    }
  }

  std::string& out = written.text;
  out += "roboflow: 1\n";
  out += fmt::format("name: {}\n", yaml::PlainScalar(program.name));
  if (!program.description.empty())
    out += fmt::format("description: {}\n", yaml::PlainScalar(program.description));
  out += fmt::format("main: {}\n", yaml::PlainScalar(program.main_graph));
  if (actions && *actions != "actions")
    out += fmt::format("actions: {}\n", yaml::PlainScalar(*actions + "/"));
  if (!imports.empty()) {
    out += "imports:\n";
    for (const std::string& path : imports) out += fmt::format("  - {}\n", yaml::PlainScalar(path));
  }
  out += "graphs:\n";
  for (const lang::Graph* graph : roots) {
    out += fmt::format("  {}:\n    start: {}\n    nodes:\n", graph->name, yaml::PlainScalar(graph->start));
    for (const lang::Node& node : graph->nodes) {
      if (lang::IsTerminal(node.kind)) {
        out += fmt::format("      {}: {}\n", node.name, lang::NodeKindName(node.kind));
        continue;
      }
      out += fmt::format("      {}:\n        {}\n", node.name, Params(node));
      if (node.edges.size() == 1 && node.kind == lang::NodeKind::kLookAt) {
        out += fmt::format("        next: {}\n", yaml::PlainScalar(node.edges.front().target));
        continue;
      }
      std::string outputs;
      for (const lang::Edge& edge : node.edges) {
        outputs +=
            fmt::format("{}{}: {}", outputs.empty() ? "" : ", ", edge.output, yaml::PlainScalar(edge.target));
      }
      out += fmt::format("        outputs: {{{}}}\n", outputs);
    }
  }
  return written;
}

}  // namespace roboflow::authoring
