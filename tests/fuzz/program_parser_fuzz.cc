// libFuzzer target for the program parser (lang::ParseProgram).
//
// The input is one or more files: the text before the first line
// "#file NAME" is the root program fuzz/root/root.flow.yaml, and each such
// line starts the file NAME relative to the root's folder, so imports and
// action files are fuzzed too. The loader reads only these in-memory files,
// never the disk.
//
// Beyond "no crash, no hang, no sanitizer report", every run checks that the
// parser is deterministic, never reports an internal error, and that a
// program it accepts is well formed.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>

#include "roboflow/lang/parser.h"

namespace {

using namespace roboflow;

const std::filesystem::path kRoot = "fuzz/root/root.flow.yaml";

std::string KeyOf(const std::filesystem::path& path) { return path.lexically_normal().string(); }

std::map<std::string, std::string> SplitFiles(std::string_view input) {
  constexpr std::string_view kMarker = "#file ";
  std::map<std::string, std::string> files;
  std::string name = KeyOf(kRoot);
  std::string text;
  size_t at = 0;
  while (at <= input.size()) {
    size_t end = input.find('\n', at);
    if (end == std::string_view::npos) end = input.size();
    const std::string_view line = input.substr(at, end - at);
    if (line.starts_with(kMarker)) {
      files[name] += text;
      name = KeyOf(kRoot.parent_path() / std::string(line.substr(kMarker.size())));
      text.clear();
    } else {
      text.append(line);
      if (end < input.size()) text.push_back('\n');
    }
    at = end + 1;
  }
  files[name] += text;
  return files;
}

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "invariant violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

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

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::map<std::string, std::string> files =
      SplitFiles(std::string_view(reinterpret_cast<const char*>(data), size));
  lang::LoadOptions options;
  options.read_file = [&files](const std::filesystem::path& file) -> lang::FileText {
    auto it = files.find(KeyOf(file));
    if (it == files.end()) return {std::nullopt, "no such file"};
    return {it->second, {}};
  };
  const std::string& root = files.at(KeyOf(kRoot));
  lang::LoadResult first = lang::ParseProgram(root, kRoot, options);
  const std::string diagnostics = first.diagnostics.FormatAll();
  // Determinism is checked on one input in eight: a second parse of every
  // input would halve the executions for a property that fails wholesale.
  if (size % 8 == 0 && diagnostics != lang::ParseProgram(root, kRoot, options).diagnostics.FormatAll()) {
    Fail("diagnostics differ between two runs", diagnostics);
  }
  for (const core::Diagnostic& d : first.diagnostics.diagnostics()) {
    if (d.rule == "internal") Fail("internal error", diagnostics);
    if (d.rule.empty() || d.message.empty()) Fail("empty rule or message", diagnostics);
  }
  if (first.program.has_value() == first.diagnostics.has_errors()) Fail("program iff no errors", diagnostics);
  if (first.program) CheckProgram(*first.program, diagnostics);
  return 0;
}
