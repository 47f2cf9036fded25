#pragma once

// Internal to the lang module: reading ONE program file. Everything that can
// be judged from the file alone is checked here (syntax, version, names,
// parameters, R1-R5, reachable, the main graph); what needs other files
// (imports, calls, action files) is left to the loader in parser.cc.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/program.h"

namespace roboflow::lang::detail {

struct ImportEntry {
  std::string text;  // the path as written
  core::SourceLocation location;
};

// One file's contents. Graph::name is the local name here; call targets are
// still as written and action files unresolved.
struct FileUnit {
  std::string name;
  std::string description;
  std::string main;
  std::string actions_dir = "actions/";
  std::vector<ImportEntry> imports;
  std::vector<Graph> graphs;             // only graphs and nodes that could be read
  std::vector<std::string> graph_names;  // every graph key, also of unreadable graphs

  bool HasGraph(std::string_view local_name) const;
  const Graph* FindGraph(std::string_view local_name) const;
};

// Reports every problem of `root` (the parsed document of `file`) into `sink`.
FileUnit ReadFileUnit(const YAML::Node& root, const std::string& file, core::DiagnosticSink& sink);

}  // namespace roboflow::lang::detail
