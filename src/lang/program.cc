#include "roboflow/lang/program.h"

#include <algorithm>
#include <stdexcept>

namespace roboflow::lang {
namespace {

constexpr std::array<std::string_view, 1> kLookAtOutputs = {"done"};
constexpr std::array<std::string_view, 2> kNavigateOutputs = {"success", "failure"};
constexpr std::array<std::string_view, 4> kManipulateOutputs = {"success", "not_found", "unreachable",
                                                                "failure"};
constexpr std::array<std::string_view, 2> kCallOutputs = {"success", "failure"};

}  // namespace

std::string_view NodeKindName(NodeKind kind) {
  switch (kind) {
    case NodeKind::kLookAt:
      return "look_at";
    case NodeKind::kNavigate:
      return "navigate";
    case NodeKind::kManipulate:
      return "manipulate";
    case NodeKind::kCall:
      return "call";
    case NodeKind::kSuccess:
      return "success";
    case NodeKind::kFailure:
      return "failure";
  }
  throw std::logic_error("unknown NodeKind");
}

std::span<const std::string_view> OutputsOf(NodeKind kind) {
  switch (kind) {
    case NodeKind::kLookAt:
      return kLookAtOutputs;
    case NodeKind::kNavigate:
      return kNavigateOutputs;
    case NodeKind::kManipulate:
      return kManipulateOutputs;
    case NodeKind::kCall:
      return kCallOutputs;
    case NodeKind::kSuccess:
    case NodeKind::kFailure:
      return {};
  }
  throw std::logic_error("unknown NodeKind");
}

bool IsTerminal(NodeKind kind) { return kind == NodeKind::kSuccess || kind == NodeKind::kFailure; }

const Edge* Node::FindEdge(std::string_view output) const {
  auto it = std::find_if(edges.begin(), edges.end(), [&](const Edge& edge) { return edge.output == output; });
  return it == edges.end() ? nullptr : &*it;
}

const Node* Graph::FindNode(std::string_view node_name) const {
  auto it =
      std::find_if(nodes.begin(), nodes.end(), [&](const Node& node) { return node.name == node_name; });
  return it == nodes.end() ? nullptr : &*it;
}

const Graph* Program::FindGraph(std::string_view qualified_name) const {
  auto it = std::find_if(graphs.begin(), graphs.end(),
                         [&](const Graph& graph) { return graph.name == qualified_name; });
  return it == graphs.end() ? nullptr : &*it;
}

const Graph& Program::main() const {
  const Graph* graph = FindGraph(main_graph);
  if (graph == nullptr) throw std::logic_error("program has no main graph '" + main_graph + "'");
  return *graph;
}

}  // namespace roboflow::lang
