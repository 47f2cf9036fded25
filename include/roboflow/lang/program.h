#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "roboflow/core/diagnostics.h"

namespace roboflow::lang {

using core::SourceLocation;

// The kinds of node of language.md §2. Terminals are nodes too.
enum class NodeKind { kLookAt, kNavigate, kManipulate, kCall, kSuccess, kFailure };

// "look_at", "navigate", "manipulate", "call", "success", "failure".
std::string_view NodeKindName(NodeKind kind);
// The kind's output names in canonical order (empty for terminals), e.g.
// manipulate: success, not_found, unreachable, failure.
std::span<const std::string_view> OutputsOf(NodeKind kind);
bool IsTerminal(NodeKind kind);

struct LookAtParams {
  double pan = 0.0;   // rad
  double tilt = 0.0;  // rad, positive looks down
};

struct NavigateParams {
  // Exactly one of the three is set.
  std::optional<std::string> location;        // a scenario location name
  std::optional<std::array<double, 3>> pose;  // x, y, yaw in the map frame
  // dx, dy, dyaw in the base frame where the move starts (a relative move:
  // "back off a little and try again").
  std::optional<std::array<double, 3>> by;
};

struct ManipulateParams {
  std::string action;                 // action name as written
  std::filesystem::path action_file;  // resolved <actions dir>/<action>.action.yaml
  std::optional<double> similarity;   // overrides the action's threshold, m
};

struct CallParams {
  std::string target;  // as written: "graph", "import" or "import.graph"
  std::string graph;   // resolved qualified graph name (see Graph::name)
};

struct TerminalParams {};

using NodeParams = std::variant<TerminalParams, LookAtParams, NavigateParams, ManipulateParams, CallParams>;

// One edge: leaving `output` of its node, entering node `target` of the same graph.
struct Edge {
  std::string output;
  std::string target;
  SourceLocation location;  // of the target name in the file
};

struct Node {
  std::string name;
  NodeKind kind = NodeKind::kSuccess;
  NodeParams params;
  std::vector<Edge> edges;  // one per output, in OutputsOf(kind) order
  SourceLocation location;  // of the node's key
  // Of the node's parameters: the called graph's name for `call`, the action
  // name for `manipulate`, the parameter mapping otherwise (none for terminals).
  SourceLocation param_location;

  const Edge* FindEdge(std::string_view output) const;
};

struct Graph {
  // Qualified name, unique in the program: the root file's graphs keep their
  // own names ("main"); an imported file's graphs are "<file name>.<graph>".
  std::string name;
  std::string local_name;      // the name inside its own file
  std::string file_name;       // the `name` of the file it came from
  std::string start;           // the start terminal's one output: a node name
  std::vector<Node> nodes;     // in file order
  SourceLocation location;     // of the graph's key
  std::filesystem::path file;  // the file it was read from

  const Node* FindNode(std::string_view node_name) const;
};

// A compiled, validated program: the root file with every import resolved.
// Immutable once built; runs keep their own state (lang/interpreter.h).
struct Program {
  std::string name;
  std::string description;
  std::filesystem::path file;  // the root file
  std::string main_graph;      // qualified name of the entry graph
  std::vector<Graph> graphs;   // root file's graphs first, in file order, then imports'
  std::vector<std::filesystem::path> imported_files;

  const Graph* FindGraph(std::string_view qualified_name) const;
  const Graph& main() const;
};

}  // namespace roboflow::lang
