#include "file_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "roboflow/core/pr2.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::lang::detail {
namespace {

using core::SourceLocation;

// PR2 head limits (models/pr2/pr2_kinematics.yaml: head_pan_joint, head_tilt_joint).
using core::pr2::kHeadPan;
using core::pr2::kHeadTilt;

// The longest relative move along either axis (navigate by:), m.
constexpr double kMaxRelativeMove = 5.0;

constexpr std::array<std::string_view, 4> kProcedureKeys = {"look_at", "navigate", "manipulate", "call"};
constexpr std::array<NodeKind, 4> kProcedureKinds = {NodeKind::kLookAt, NodeKind::kNavigate,
                                                     NodeKind::kManipulate, NodeKind::kCall};
constexpr std::string_view kKindList = "look_at, navigate, manipulate or call";

std::string Join(std::span<const std::string_view> words) {
  std::string text;
  for (std::string_view word : words) text += fmt::format("{}{}", text.empty() ? "" : ", ", word);
  return text;
}

bool Contains(std::span<const std::string_view> words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// One edge as written: `output` is the output name, or empty for a `next:`
// that the node's kind does not allow (it still counts as an incoming edge of
// its target, so that one mistake does not also make the target unreachable).
struct StatedEdge {
  std::string output;
  std::string target;
  YAML::Node target_node;
};

// A node as far as it could be read.
struct RawNode {
  std::string name;
  SourceLocation location;
  std::optional<NodeKind> kind;  // nullopt: not a readable node
  NodeParams params;
  SourceLocation param_location;
  std::vector<StatedEdge> edges;
  bool edges_known = true;  // false when some edge could not be read
};

class Reader {
 public:
  Reader(const std::string& file, core::DiagnosticSink& sink)
      : syntax_{file, &sink, "syntax"}, param_{file, &sink, "param"} {}

  FileUnit Read(const YAML::Node& root);

 private:
  std::optional<std::string> ReadName(const YAML::Node& node, std::string_view what);
  void ReadGraph(const std::string& name, const YAML::Node& key, const YAML::Node& value, FileUnit& unit);
  RawNode ReadNode(const std::string& graph, const YAML::Node& key, const YAML::Node& value);
  void ReadProcedure(const YAML::Node& value, RawNode& node);
  void ReadParams(NodeKind kind, const YAML::Node& value, RawNode& node);
  void ReadEdges(yaml::MapReader& map, RawNode& node);
  void CheckGraph(const std::string& name, const YAML::Node& key, const std::optional<YAML::Node>& start,
                  std::vector<RawNode>& nodes, bool nodes_complete);
  std::optional<double> ReadBounded(const YAML::Node& node, std::string_view what, double low, double high);

  void Error(const YAML::Node& node, std::string_view rule, std::string message) {
    syntax_.Error(node, std::string(rule), std::move(message));
  }
  core::DiagnosticSink& sink() { return *syntax_.sink; }

  yaml::Context syntax_;
  yaml::Context param_;
};

std::optional<std::string> Reader::ReadName(const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) {
    Error(node, "syntax", fmt::format("{} must be a name, not {}", what, yaml::Describe(node)));
    return std::nullopt;
  }
  const std::string& name = node.Scalar();
  if (!yaml::IsIdentifier(name)) {
    Error(node, "syntax", fmt::format("{} '{}' must match [a-z][a-z0-9_]*", what, name));
    return std::nullopt;
  }
  if (yaml::IsYaml11Boolean(name)) {
    Error(node, "syntax",
          fmt::format("{} '{}' is read as a boolean by YAML 1.1 libraries; choose another name", what, name));
    return std::nullopt;
  }
  return name;
}

FileUnit Reader::Read(const YAML::Node& root) {
  FileUnit unit;
  if (root.IsNull() || !root.IsDefined()) {
    sink().Error("syntax", "the file is empty; a program file starts with 'roboflow: 1'",
                 {syntax_.file, 1, 1});
    return unit;
  }
  yaml::MapReader top(root, syntax_, "a program file");
  if (!top.ok()) return unit;

  // The version comes first: a file of another version may mean anything by
  // its other keys, so nothing else is judged.
  std::optional<YAML::Node> version = top.Optional("roboflow");
  if (!version) {
    Error(root, "version", "missing key 'roboflow' (the format version, 1)");
    return unit;
  }
  yaml::Context version_context{syntax_.file, syntax_.sink, "version"};
  std::optional<long long> number = yaml::ReadInt(*version, version_context, "roboflow (the format version)");
  if (!number) return unit;
  if (*number != 1) {
    Error(*version, "version",
          fmt::format("unsupported format version {}; this build reads version 1", *number));
    return unit;
  }

  if (std::optional<YAML::Node> name = top.Required("name")) {
    if (auto text = ReadName(*name, "program name")) unit.name = *text;
  }
  if (std::optional<YAML::Node> description = top.Optional("description")) {
    if (auto text = yaml::ReadString(*description, syntax_, "description")) unit.description = *text;
  }
  std::optional<YAML::Node> main = top.Required("main");
  if (std::optional<YAML::Node> actions = top.Optional("actions")) {
    std::optional<std::string> text = yaml::ReadString(*actions, syntax_, "actions");
    if (text && text->empty()) {
      Error(*actions, "syntax", "actions must name a folder, not ''");
    } else if (text) {
      unit.actions_dir = *text;
    }
  }
  if (std::optional<YAML::Node> imports = top.Optional("imports")) {
    if (!imports->IsSequence()) {
      Error(*imports, "syntax",
            fmt::format("imports must be a list of program file paths, not {}", yaml::Describe(*imports)));
    } else {
      for (const YAML::Node& entry : *imports) {
        std::optional<std::string> text = yaml::ReadString(entry, syntax_, "an import");
        if (text && text->empty()) {
          Error(entry, "syntax", "an import must be a file path, not ''");
        } else if (text) {
          unit.imports.push_back({*text, syntax_.Where(entry)});
        }
      }
    }
  }
  std::optional<YAML::Node> graphs = top.Required("graphs");
  top.Finish();

  bool graph_names_known = graphs.has_value();
  if (graphs && !graphs->IsMap()) {
    Error(*graphs, "syntax",
          fmt::format("graphs must be a mapping of graph names to graphs, not {}", yaml::Describe(*graphs)));
    graph_names_known = false;
  } else if (graphs) {
    for (auto it = graphs->begin(); it != graphs->end(); ++it) {
      if (it->first.IsScalar()) unit.graph_names.push_back(it->first.Scalar());
      // A badly spelt graph name is reported, and the graph is still read so
      // that its own mistakes are found in the same pass.
      ReadName(it->first, "graph name");
      if (!it->first.IsScalar()) {
        graph_names_known = false;
        continue;
      }
      ReadGraph(it->first.Scalar(), it->first, it->second, unit);
    }
  }

  if (main) {
    std::optional<std::string> name = yaml::ReadString(*main, syntax_, "main");
    if (name) {
      unit.main = *name;
      if (graph_names_known && !unit.HasGraph(*name)) {
        Error(*main, "call", fmt::format("main graph '{}' is not a graph of this file", *name));
      }
    }
  }
  return unit;
}

void Reader::ReadGraph(const std::string& name, const YAML::Node& key, const YAML::Node& value,
                       FileUnit& unit) {
  yaml::MapReader map(value, syntax_, fmt::format("graph '{}'", name));
  std::optional<YAML::Node> start = map.Optional("start");
  std::optional<YAML::Node> nodes_value = map.Required("nodes");
  map.Finish();
  if (!map.ok() || !nodes_value) return;
  if (!nodes_value->IsMap()) {
    Error(*nodes_value, "syntax",
          fmt::format("nodes of graph '{}' must be a mapping of node names to nodes, not {}", name,
                      yaml::Describe(*nodes_value)));
    return;
  }

  std::vector<RawNode> nodes;
  bool complete = true;  // every node's name could be read
  for (auto it = nodes_value->begin(); it != nodes_value->end(); ++it) {
    if (!it->first.IsScalar()) {
      complete = false;
      ReadName(it->first, "node name");
      continue;
    }
    // A badly spelt name is reported but the node is still read, so edges to
    // it are not reported as missing targets as well.
    ReadName(it->first, "node name");
    nodes.push_back(ReadNode(name, it->first, it->second));
  }
  CheckGraph(name, key, start, nodes, complete);

  Graph graph;
  graph.name = name;
  graph.local_name = name;
  graph.location = syntax_.Where(key);
  graph.file = syntax_.file;
  if (start && start->IsScalar()) graph.start = start->Scalar();
  for (RawNode& raw : nodes) {
    if (!raw.kind) continue;
    Node node;
    node.name = raw.name;
    node.kind = *raw.kind;
    node.params = std::move(raw.params);
    node.location = raw.location;
    node.param_location = raw.param_location;
    for (std::string_view output : OutputsOf(node.kind)) {
      auto edge = std::find_if(raw.edges.begin(), raw.edges.end(),
                               [&](const StatedEdge& stated) { return stated.output == output; });
      if (edge != raw.edges.end()) {
        node.edges.push_back({edge->output, edge->target, syntax_.Where(edge->target_node)});
      }
    }
    graph.nodes.push_back(std::move(node));
  }
  unit.graphs.push_back(std::move(graph));
}

RawNode Reader::ReadNode(const std::string& graph, const YAML::Node& key, const YAML::Node& value) {
  RawNode node;
  node.name = key.Scalar();
  node.location = syntax_.Where(key);
  if (value.IsScalar() && (value.Scalar() == "success" || value.Scalar() == "failure")) {
    node.kind = value.Scalar() == "success" ? NodeKind::kSuccess : NodeKind::kFailure;
    node.params = TerminalParams{};
    return node;
  }
  if (!value.IsMap()) {
    Error(value, "syntax",
          fmt::format("node '{}' of graph '{}' must be a procedure (a mapping) or the terminal 'success' "
                      "or 'failure', not {}",
                      node.name, graph, yaml::Describe(value)));
    return node;
  }
  ReadProcedure(value, node);
  return node;
}

void Reader::ReadProcedure(const YAML::Node& value, RawNode& node) {
  yaml::MapReader map(value, syntax_, fmt::format("node '{}'", node.name));
  std::vector<size_t> kinds;
  for (size_t i = 0; i < kProcedureKeys.size(); ++i) {
    if (map.Has(kProcedureKeys[i])) kinds.push_back(i);
  }
  auto is_known_key = [](const std::string& key) {
    return key == "outputs" || key == "next" || Contains(kProcedureKeys, key);
  };
  // With no kind, the first unexpected key is most likely a misspelt or
  // invented kind: say so instead of calling it an unknown key.
  std::optional<YAML::Node> unknown_kind;
  if (kinds.empty()) {
    for (auto it = value.begin(); it != value.end() && !unknown_kind; ++it) {
      if (it->first.IsScalar() && !is_known_key(it->first.Scalar())) unknown_kind = it->first;
    }
    if (unknown_kind) {
      Error(*unknown_kind, "syntax",
            fmt::format("unknown node kind '{}' (expected {})", unknown_kind->Scalar(), kKindList));
    } else {
      Error(value, "syntax", fmt::format("node '{}' has no kind (expected {})", node.name, kKindList));
    }
  } else if (kinds.size() > 1) {
    Error(*map.KeyNode(kProcedureKeys[kinds[1]]), "syntax",
          fmt::format("node '{}' has two kinds, '{}' and '{}'", node.name, kProcedureKeys[kinds[0]],
                      kProcedureKeys[kinds[1]]));
  } else {
    node.kind = kProcedureKinds[kinds[0]];
    ReadParams(*node.kind, *map.Optional(kProcedureKeys[kinds[0]]), node);
  }
  ReadEdges(map, node);
  for (auto it = value.begin(); it != value.end(); ++it) {
    const bool reported = unknown_kind && it->first.Mark().pos == unknown_kind->Mark().pos;
    if (reported) continue;
    if (!it->first.IsScalar()) {
      Error(it->first, "syntax",
            fmt::format("a key of node '{}' must be a name, not {}", node.name, yaml::Describe(it->first)));
    } else if (!is_known_key(it->first.Scalar())) {
      Error(
          it->first, "syntax",
          fmt::format("unknown key '{}' in node '{}' (expected one of: call, look_at, manipulate, navigate, "
                      "next, outputs)",
                      it->first.Scalar(), node.name));
    }
  }
}

std::optional<double> Reader::ReadBounded(const YAML::Node& node, std::string_view what, double low,
                                          double high) {
  std::optional<double> value = yaml::ReadDouble(node, param_, what);
  if (!value) return std::nullopt;
  if (*value < low || *value > high) {
    Error(node, "param", fmt::format("{} {} is outside the PR2's range {}..{} rad", what, *value, low, high));
    return std::nullopt;
  }
  return value;
}

void Reader::ReadParams(NodeKind kind, const YAML::Node& value, RawNode& node) {
  node.param_location = syntax_.Where(value);
  switch (kind) {
    case NodeKind::kLookAt: {
      yaml::MapReader map(value, syntax_, "look_at parameters");
      LookAtParams params;
      std::optional<YAML::Node> pan = map.Required("pan");
      std::optional<YAML::Node> tilt = map.Required("tilt");
      map.Finish();
      std::optional<double> pan_value =
          pan ? ReadBounded(*pan, "pan", kHeadPan.lower, kHeadPan.upper) : std::nullopt;
      std::optional<double> tilt_value =
          tilt ? ReadBounded(*tilt, "tilt", kHeadTilt.lower, kHeadTilt.upper) : std::nullopt;
      if (pan_value) params.pan = *pan_value;
      if (tilt_value) params.tilt = *tilt_value;
      node.params = params;
      return;
    }
    case NodeKind::kNavigate: {
      yaml::MapReader map(value, syntax_, "navigate parameters");
      NavigateParams params;
      std::optional<YAML::Node> to = map.Optional("to");
      std::optional<YAML::Node> pose = map.Optional("pose");
      std::optional<YAML::Node> by = map.Optional("by");
      map.Finish();
      const int given = int{to.has_value()} + int{pose.has_value()} + int{by.has_value()};
      if (!map.ok()) {
        // Reported by the reader; there is nothing to take apart.
      } else if (given != 1) {
        Error(value, "param",
              "navigate needs exactly one of 'to: <location>', 'pose: [x, y, yaw]' and 'by: [dx, dy, dyaw]'");
      } else if (by) {
        if (by->IsSequence() && by->size() != 3) {
          Error(*by, "param", fmt::format("by must be 3 numbers [dx, dy, dyaw], not {}", by->size()));
        } else if (auto delta = yaml::ReadArray<3>(*by, param_, "by")) {
          // A relative move is a short one: further than the map reaches
          // or more than half a turn is a slip of the pen.
          if (std::abs((*delta)[0]) > kMaxRelativeMove || std::abs((*delta)[1]) > kMaxRelativeMove) {
            Error(*by, "param",
                  fmt::format("by moves at most {} m along each axis, not [{}, {}]", kMaxRelativeMove,
                              (*delta)[0], (*delta)[1]));
          } else if (std::abs((*delta)[2]) > std::numbers::pi) {
            Error(*by, "param", fmt::format("by turns at most pi rad either way, not {}", (*delta)[2]));
          } else {
            params.by = *delta;
          }
        }
      } else if (to) {
        std::optional<std::string> location = yaml::ReadString(*to, param_, "to");
        if (location && location->empty()) {
          Error(*to, "param", "to must name a location, not ''");
        } else if (location) {
          params.location = *location;
        }
      } else if (pose->IsSequence() && pose->size() != 3) {
        Error(*pose, "param", fmt::format("pose must be 3 numbers [x, y, yaw], not {}", pose->size()));
      } else if (auto xyz = yaml::ReadArray<3>(*pose, param_, "pose")) {
        params.pose = *xyz;
      }
      node.params = params;
      return;
    }
    case NodeKind::kManipulate: {
      yaml::MapReader map(value, syntax_, "manipulate parameters");
      ManipulateParams params;
      std::optional<YAML::Node> action = map.Required("action");
      std::optional<YAML::Node> similarity = map.Optional("similarity");
      map.Finish();
      if (action) {
        node.param_location = syntax_.Where(*action);
        std::optional<std::string> name = yaml::ReadString(*action, param_, "action");
        if (name && name->empty()) {
          Error(*action, "param", "action must name an action, not ''");
          name.reset();
        }
        if (name) params.action = *name;
      }
      if (similarity) {
        std::optional<double> threshold = yaml::ReadDouble(*similarity, param_, "similarity");
        if (threshold && *threshold <= 0.0) {
          Error(*similarity, "param", fmt::format("similarity must be greater than 0 m, not {}", *threshold));
          threshold.reset();
        }
        params.similarity = threshold;
      }
      node.params = params;
      return;
    }
    case NodeKind::kCall: {
      CallParams params;
      if (value.IsScalar() && !value.Scalar().empty()) {
        params.target = value.Scalar();
      } else {
        Error(value, "param",
              fmt::format("call must name a graph, an import or <import>.<graph>, not {}",
                          yaml::Describe(value)));
      }
      node.params = params;
      return;
    }
    case NodeKind::kSuccess:
    case NodeKind::kFailure:
      break;
  }
  node.params = TerminalParams{};
}

void Reader::ReadEdges(yaml::MapReader& map, RawNode& node) {
  std::optional<YAML::Node> next = map.Optional("next");
  std::optional<YAML::Node> outputs = map.Optional("outputs");
  const std::span<const std::string_view> expected =
      node.kind ? OutputsOf(*node.kind) : std::span<const std::string_view>();
  const std::string kind_name = node.kind ? std::string(NodeKindName(*node.kind)) : std::string();
  bool misused_next = false;

  if (next && outputs) {
    Error(*map.KeyNode("next"), "R4-outputs",
          fmt::format("node '{}' has both 'next' and 'outputs'; use one of them", node.name));
  }
  if (next) {
    std::string output = "next";
    if (node.kind && expected.size() == 1) {
      output = std::string(expected.front());
    } else if (node.kind) {
      Error(*map.KeyNode("next"), "R4-outputs",
            fmt::format("'next' is only for kinds with one output; {} has outputs {}: use outputs: {{...}}",
                        kind_name, Join(expected)));
      output.clear();
      // The outputs this node lacks are what that error is about.
      misused_next = !outputs;
    }
    if (!next->IsScalar()) {
      Error(*next, "syntax", fmt::format("next must be a node name, not {}", yaml::Describe(*next)));
      node.edges_known = false;
    } else if (!outputs) {
      node.edges.push_back({output, next->Scalar(), *next});
    } else {
      node.edges.push_back({"", next->Scalar(), *next});
    }
  }
  if (outputs) {
    if (!outputs->IsMap()) {
      Error(*outputs, "syntax",
            fmt::format("outputs of node '{}' must be a mapping of output names to node names, not {}",
                        node.name, yaml::Describe(*outputs)));
      node.edges_known = false;
      return;
    }
    for (auto it = outputs->begin(); it != outputs->end(); ++it) {
      if (!it->first.IsScalar()) {
        Error(it->first, "syntax",
              fmt::format("an output name must be a name, not {}", yaml::Describe(it->first)));
        node.edges_known = false;
        continue;
      }
      const std::string& output = it->first.Scalar();
      std::string known_output = output;
      if (node.kind && !Contains(expected, output)) {
        Error(it->first, "R4-outputs",
              fmt::format("{} has no output '{}' (its outputs: {})", kind_name, output, Join(expected)));
        known_output.clear();
      }
      if (!it->second.IsScalar()) {
        Error(it->second, "syntax",
              fmt::format("the target of output '{}' must be a node name, not {}", output,
                          yaml::Describe(it->second)));
        node.edges_known = false;
        continue;
      }
      node.edges.push_back({known_output, it->second.Scalar(), it->second});
    }
  }
  if (!node.kind) return;
  if (!next && !outputs) {
    sink().Error("R4-outputs",
                 fmt::format("node '{}' has no outputs; {} needs an edge for each of: {}", node.name,
                             kind_name, Join(expected)),
                 node.location);
    return;
  }
  if (!node.edges_known || misused_next) return;
  const YAML::Node& where = outputs ? *outputs : *next;
  for (std::string_view output : expected) {
    const bool wired = std::any_of(node.edges.begin(), node.edges.end(),
                                   [&](const StatedEdge& edge) { return edge.output == output; });
    if (!wired) {
      Error(where, "R4-outputs", fmt::format("output '{}' of node '{}' is not wired", output, node.name));
    }
  }
}

void Reader::CheckGraph(const std::string& name, const YAML::Node& key,
                        const std::optional<YAML::Node>& start, std::vector<RawNode>& nodes,
                        bool nodes_complete) {
  std::map<std::string, size_t, std::less<>> index;
  for (size_t i = 0; i < nodes.size(); ++i) index.emplace(nodes[i].name, i);

  // Edge targets (R4): a missing target is dropped so that later checks see
  // only real edges.
  bool edges_known = nodes_complete;
  for (RawNode& node : nodes) {
    edges_known = edges_known && node.edges_known;
    for (const StatedEdge& edge : node.edges) {
      if (!index.contains(edge.target)) {
        const std::string output = edge.output.empty() ? std::string("next") : edge.output;
        Error(edge.target_node, "R4-outputs",
              fmt::format("output '{}' of node '{}' goes to '{}', which is not a node of graph '{}'", output,
                          node.name, edge.target, name));
      }
    }
    std::erase_if(node.edges, [&](const StatedEdge& edge) { return !index.contains(edge.target); });
  }

  std::optional<size_t> start_index;
  if (!start) {
    Error(key, "R1-start", fmt::format("graph '{}' has no start", name));
  } else if (!start->IsScalar()) {
    Error(*start, "syntax", fmt::format("start must be a node name, not {}", yaml::Describe(*start)));
  } else if (auto it = index.find(start->Scalar()); it == index.end()) {
    Error(*start, "R1-start", fmt::format("start '{}' is not a node of graph '{}'", start->Scalar(), name));
  } else {
    start_index = it->second;
  }

  // A node of unknown kind might have been meant as a terminal or a
  // procedure; judging R2/R3 then would only repeat its syntax error.
  const bool kinds_known = nodes_complete && std::all_of(nodes.begin(), nodes.end(), [](const RawNode& node) {
                             return node.kind.has_value();
                           });
  if (kinds_known) {
    if (std::none_of(nodes.begin(), nodes.end(),
                     [](const RawNode& n) { return n.kind == NodeKind::kSuccess; })) {
      Error(key, "R2-success", fmt::format("graph '{}' has no success terminal", name));
    }
    if (std::all_of(nodes.begin(), nodes.end(), [](const RawNode& n) { return IsTerminal(*n.kind); })) {
      Error(key, "R3-procedure", fmt::format("graph '{}' has no procedure node", name));
    }
  }

  // Incoming edges and reachability need every edge and the start.
  if (!edges_known || !start_index) return;
  std::vector<bool> has_input(nodes.size(), false);
  has_input[*start_index] = true;
  for (const RawNode& node : nodes) {
    for (const StatedEdge& edge : node.edges) has_input[index.at(edge.target)] = true;
  }
  std::vector<bool> reached(nodes.size(), false);
  std::vector<size_t> frontier = {*start_index};
  reached[*start_index] = true;
  while (!frontier.empty()) {
    const size_t current = frontier.back();
    frontier.pop_back();
    for (const StatedEdge& edge : nodes[current].edges) {
      const size_t next = index.at(edge.target);
      if (!reached[next]) {
        reached[next] = true;
        frontier.push_back(next);
      }
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!has_input[i]) {
      sink().Error("R5-inputs", fmt::format("node '{}' has no incoming edge", nodes[i].name),
                   nodes[i].location);
    } else if (!reached[i]) {
      sink().Error(
          "reachable",
          fmt::format("node '{}' cannot be reached from the start of graph '{}'", nodes[i].name, name),
          nodes[i].location);
    }
  }
}

}  // namespace

bool FileUnit::HasGraph(std::string_view local_name) const {
  return std::find(graph_names.begin(), graph_names.end(), local_name) != graph_names.end();
}

const Graph* FileUnit::FindGraph(std::string_view local_name) const {
  auto it =
      std::find_if(graphs.begin(), graphs.end(), [&](const Graph& g) { return g.local_name == local_name; });
  return it == graphs.end() ? nullptr : &*it;
}

FileUnit ReadFileUnit(const YAML::Node& root, const std::string& file, core::DiagnosticSink& sink) {
  return Reader(file, sink).Read(root);
}

}  // namespace roboflow::lang::detail
