#pragma once

// Builds lang::Program values in memory for tests, as the parser would:
// edges in OutputsOf(kind) order, qualified graph names, resolved calls.

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "roboflow/lang/program.h"

namespace roboflow::testing {

inline lang::Node MakeNode(std::string name, lang::NodeKind kind, lang::NodeParams params,
                           std::vector<std::string> targets) {
  lang::Node node;
  node.name = std::move(name);
  node.kind = kind;
  node.params = std::move(params);
  auto outputs = lang::OutputsOf(kind);
  for (size_t i = 0; i < outputs.size() && i < targets.size(); ++i) {
    node.edges.push_back(lang::Edge{std::string(outputs[i]), targets[i], {}});
  }
  return node;
}

inline lang::Node LookAt(std::string name, double pan, double tilt, std::string next) {
  return MakeNode(std::move(name), lang::NodeKind::kLookAt, lang::LookAtParams{pan, tilt}, {std::move(next)});
}

inline lang::Node Navigate(std::string name, std::string location, std::string success, std::string failure) {
  lang::NavigateParams params;
  params.location = std::move(location);
  return MakeNode(std::move(name), lang::NodeKind::kNavigate, params,
                  {std::move(success), std::move(failure)});
}

// Targets in the order success, not_found, unreachable, failure.
inline lang::Node Manipulate(std::string name, std::string action, std::string success, std::string not_found,
                             std::string unreachable, std::string failure) {
  lang::ManipulateParams params;
  params.action = action;
  params.action_file = "actions/" + action + ".action.yaml";
  return MakeNode(std::move(name), lang::NodeKind::kManipulate, params,
                  {std::move(success), std::move(not_found), std::move(unreachable), std::move(failure)});
}

inline lang::Node Call(std::string name, std::string graph, std::string success, std::string failure) {
  return MakeNode(std::move(name), lang::NodeKind::kCall, lang::CallParams{graph, graph},
                  {std::move(success), std::move(failure)});
}

inline lang::Node SuccessNode(std::string name) {
  return MakeNode(std::move(name), lang::NodeKind::kSuccess, lang::TerminalParams{}, {});
}

inline lang::Node FailureNode(std::string name) {
  return MakeNode(std::move(name), lang::NodeKind::kFailure, lang::TerminalParams{}, {});
}

inline lang::Graph MakeGraph(std::string name, std::string start, std::vector<lang::Node> nodes,
                             std::string file_name = "test") {
  lang::Graph graph;
  graph.local_name = name;
  graph.name = std::move(name);
  graph.file_name = std::move(file_name);
  graph.start = std::move(start);
  graph.nodes = std::move(nodes);
  return graph;
}

inline lang::Program MakeProgram(std::vector<lang::Graph> graphs, std::string main = "main",
                                 std::string name = "test") {
  lang::Program program;
  program.name = std::move(name);
  program.main_graph = std::move(main);
  program.graphs = std::move(graphs);
  return program;
}

// The paper's program (language.md §2): look at the table, put a block into
// the box, repeat until no block is found.
inline lang::Program PaperLoop() {
  return MakeProgram(
      {MakeGraph("main", "look_down",
                 {LookAt("look_down", 0.0, 0.9, "put_block"),
                  Manipulate("put_block", "block_to_box", "look_down", "done", "stuck", "stuck"),
                  SuccessNode("done"), FailureNode("stuck")})},
      "main", "blocks_in_box");
}

}  // namespace roboflow::testing
