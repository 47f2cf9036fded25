// Fuzz target of the program parser (lang::ParseProgram).
//
// The root program is fuzz/root/root.flow.yaml and every "#file" section a
// file beside it, so imports and action files are fuzzed too. The loader
// reads only these in-memory files, never the disk.
//
// Beyond "no crash, no hang, no sanitizer report", every run checks that the
// parser is deterministic, never reports an internal error, and that a
// program it accepts is well formed.

#include <string>

#include "fuzz_input.h"
#include "roboflow/lang/parser.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

std::string KeyOf(const std::filesystem::path& path) { return path.lexically_normal().string(); }

void CheckProgram(const lang::Program& program, const std::string& diagnostics) {
  if (program.FindGraph(program.main_graph) == nullptr) Fail("main graph missing", diagnostics);
  for (const lang::Graph& graph : program.graphs) {
    if (graph.FindNode(graph.start) == nullptr) Fail("start node missing", graph.name);
    for (const lang::Node& node : graph.nodes) {
      const auto outputs = lang::OutputsOf(node.kind);
      if (node.edges.size() != outputs.size()) Fail("edge count differs from the kind's outputs", node.name);
      for (size_t i = 0; i < outputs.size(); ++i) {
        if (node.edges[i].output != outputs[i]) Fail("edges out of OutputsOf order", node.name);
        if (graph.FindNode(node.edges[i].target) == nullptr) Fail("edge target missing", node.name);
      }
      if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
        if (program.FindGraph(call->graph) == nullptr) Fail("call not resolved", call->target);
      }
    }
  }
}

}  // namespace

void ProgramInput(std::string_view input) {
  const InputFiles split = SplitFiles(input, "root.flow.yaml");
  if (!split.usable) return;
  // In memory, under a folder that exists nowhere.
  std::map<std::string, std::string> files;
  for (const auto& [name, text] : split.files) files[KeyOf(std::filesystem::path("fuzz") / name)] = text;
  const std::filesystem::path root = std::filesystem::path("fuzz") / split.root;
  lang::LoadOptions options;
  options.read_file = [&files](const std::filesystem::path& file) -> lang::FileText {
    auto it = files.find(KeyOf(file));
    if (it == files.end()) return {std::nullopt, "no such file"};
    return {it->second, {}};
  };
  const std::string& text = files.at(KeyOf(root));
  lang::LoadResult first = lang::ParseProgram(text, root, options);
  const std::string diagnostics = first.diagnostics.FormatAll();
  if (CheckDeterminism(input) &&
      diagnostics != lang::ParseProgram(text, root, options).diagnostics.FormatAll()) {
    Fail("diagnostics differ between two runs", diagnostics);
  }
  CheckDiagnostics(first.diagnostics, first.program.has_value());
  if (first.program) CheckProgram(*first.program, diagnostics);
}

}  // namespace roboflow::fuzz
