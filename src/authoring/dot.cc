#include "roboflow/authoring/dot.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

namespace roboflow::authoring {
namespace {

// A DOT double-quoted string.
std::string Quote(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (c == '\n') {
      quoted += "\\n";
      continue;
    }
    quoted += c;
  }
  return quoted + "\"";
}

std::string NodeId(const lang::Graph& graph, std::string_view node) {
  return Quote(fmt::format("{}/{}", graph.name, node));
}
// '@' cannot occur in node names, so the start never collides with a node.
std::string StartId(const lang::Graph& graph) { return Quote(graph.name + "@start"); }

std::string Number(double value) { return fmt::format("{}", value); }

// Name, kind and parameters, one per line.
std::string ProcedureLabel(const lang::Node& node) {
  std::string label = fmt::format("{}\n{}", node.name, lang::NodeKindName(node.kind));
  if (const auto* look = std::get_if<lang::LookAtParams>(&node.params)) {
    label += fmt::format("\npan {}  tilt {}", Number(look->pan), Number(look->tilt));
  } else if (const auto* navigate = std::get_if<lang::NavigateParams>(&node.params)) {
    if (navigate->location) label += "\nto " + *navigate->location;
    if (navigate->pose) {
      const auto& pose = *navigate->pose;
      label += fmt::format("\npose [{}, {}, {}]", Number(pose[0]), Number(pose[1]), Number(pose[2]));
    }
    if (navigate->by) {
      const auto& by = *navigate->by;
      label += fmt::format("\nby [{}, {}, {}]", Number(by[0]), Number(by[1]), Number(by[2]));
    }
  } else if (const auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params)) {
    label += "\naction " + manipulate->action;
    if (manipulate->similarity) label += fmt::format("\nsimilarity {}", Number(*manipulate->similarity));
  } else if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
    label += "\n" + call->target;
  }
  return label;
}

std::string_view FillOf(lang::NodeKind kind) {
  switch (kind) {
    case lang::NodeKind::kLookAt:
      return "lightyellow";
    case lang::NodeKind::kNavigate:
      return "lightblue";
    case lang::NodeKind::kManipulate:
      return "thistle";
    default:
      return "white";
  }
}

std::string EdgeAttributes(const std::string& key, const std::string& output, const DotOptions& options) {
  if (!options.edge_counts) return fmt::format("label={}", Quote(output));
  auto it = options.edge_counts->find(key);
  const int count = it == options.edge_counts->end() ? 0 : it->second;
  if (count <= 0) {
    return fmt::format("label={}, style=dashed, color=gray60, fontcolor=gray50", Quote(output + " (0)"));
  }
  const double width = 1.0 + std::min(4.0, std::log2(1.0 + count));
  return fmt::format("label={}, color=royalblue3, fontcolor=royalblue4, penwidth={:.2f}",
                     Quote(fmt::format("{} ({})", output, count)), width);
}

// Graphviz reports through a process-wide error level; this keeps its
// messages for us during one render and restores the level afterwards.
class GraphvizErrors {
 public:
  GraphvizErrors() : previous_(agseterr(AGMAX)) { agreseterrors(); }
  ~GraphvizErrors() { agseterr(previous_); }
  GraphvizErrors(const GraphvizErrors&) = delete;
  GraphvizErrors& operator=(const GraphvizErrors&) = delete;

  std::string Last(std::string_view fallback) const {
    std::unique_ptr<char, decltype(&std::free)> text(aglasterr(), &std::free);
    std::string message = text ? std::string(text.get()) : std::string();
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    return message.empty() ? std::string(fallback) : message;
  }

 private:
  agerrlevel_t previous_;
};

// The one Graphviz context of the process, created on first use and never
// freed. Graphviz 2.42's pango text-layout plugin caches the name of the
// last font it loaded as a pointer into the context's font dictionary, and
// gvFreeContext frees that dictionary: with a context per render, the next
// render's first label compares against freed memory (Graphviz fixed this
// in 2.46 by caching a copy of the name). With one context for the process
// the dictionary, and so the cached name, lives as long as the plugin. A
// context serves any number of graphs; Graphviz keeps more process-wide
// state besides (error level, plugin caches), so renders are serialised
// under `mutex`.
struct Graphviz {
  GVC_t* context = gvContext();
  std::mutex mutex;
};

Graphviz& SharedGraphviz() {
  static Graphviz* shared = new Graphviz();  // reachable until exit: not a leak
  return *shared;
}

}  // namespace

std::string ProgramToDot(const lang::Program& program, const DotOptions& options) {
  std::string out = fmt::format("digraph {} {{\n", Quote(program.name.empty() ? "program" : program.name));
  out += fmt::format("  graph [label={}, labelloc=t, fontname=Helvetica, fontsize=16, compound=true];\n",
                     Quote(program.name));
  out += "  node [fontname=Helvetica, fontsize=11];\n";
  out += "  edge [fontname=Helvetica, fontsize=10];\n";

  std::string edges;
  for (const lang::Graph& graph : program.graphs) {
    const bool is_main = graph.name == program.main_graph;
    out += fmt::format("  subgraph {} {{\n", Quote("cluster_" + graph.name));
    out += fmt::format("    label={}; style=rounded; color={}; penwidth={};\n",
                       Quote(is_main ? graph.name + " (main)" : graph.name), is_main ? "gray20" : "gray55",
                       is_main ? 2 : 1);
    out += fmt::format(
        "    {} [label=\"start\", shape=circle, style=filled, fillcolor=gray20, fontcolor=white, "
        "fontsize=9, width=0.5, fixedsize=true];\n",
        StartId(graph));
    edges += fmt::format("  {} -> {} [color=gray20];\n", StartId(graph), NodeId(graph, graph.start));

    for (const lang::Node& node : graph.nodes) {
      const std::string id = NodeId(graph, node.name);
      switch (node.kind) {
        case lang::NodeKind::kSuccess:
          out += fmt::format(
              "    {} [label={}, shape=doublecircle, style=filled, fillcolor=palegreen, color=darkgreen];\n",
              id, Quote(node.name));
          break;
        case lang::NodeKind::kFailure:
          out += fmt::format(
              "    {} [label={}, shape=doubleoctagon, style=filled, fillcolor=lightcoral, color=red3];\n", id,
              Quote(node.name));
          break;
        default:
          out += fmt::format("    {} [label={}, shape=box, style=\"rounded,filled\", fillcolor={}{}];\n", id,
                             Quote(ProcedureLabel(node)), FillOf(node.kind),
                             node.kind == lang::NodeKind::kCall ? ", peripheries=2" : "");
      }
      for (const lang::Edge& edge : node.edges) {
        const std::string key = fmt::format("{}/{}.{}", graph.name, node.name, edge.output);
        edges += fmt::format("  {} -> {} [{}];\n", id, NodeId(graph, edge.target),
                             EdgeAttributes(key, edge.output, options));
      }
      if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
        if (const lang::Graph* callee = program.FindGraph(call->graph)) {
          edges += fmt::format(
              "  {} -> {} [label=\"calls\", style=dashed, color=darkorange, fontcolor=darkorange3, "
              "arrowhead=empty, constraint=false];\n",
              id, StartId(*callee));
        }
      }
    }
    out += "  }\n";
  }
  out += edges;
  out += "}\n";
  return out;
}

std::optional<DotFormat> DotFormatOf(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".dot" || extension == ".gv") return DotFormat::kDot;
  if (extension == ".svg") return DotFormat::kSvg;
  if (extension == ".png") return DotFormat::kPng;
  return std::nullopt;
}

RenderStatus RenderDot(std::string_view dot, const std::filesystem::path& file, DotFormat format) {
  if (format == DotFormat::kDot) {
    std::ofstream stream(file, std::ios::binary);
    stream << dot;
    stream.close();
    if (!stream) return {fmt::format("cannot write {}", file.string())};
    return {};
  }
  Graphviz& graphviz = SharedGraphviz();
  const std::lock_guard<std::mutex> lock(graphviz.mutex);
  GVC_t* context = graphviz.context;
  if (context == nullptr) return {"cannot start Graphviz (gvContext failed)"};
  GraphvizErrors errors;
  // cgraph's reader counts lines in a process-wide counter that agmemread
  // does not reset, and a newline after the previous graph's closing brace
  // is counted into the next read: without both measures a syntax error
  // names a later line than its own once the process has read a graph.
  std::string text(dot);
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  agreadline(1);
  std::unique_ptr<Agraph_t, decltype(&agclose)> graph(agmemread(text.c_str()), &agclose);
  if (!graph) return {"Graphviz cannot read the DOT text: " + errors.Last("syntax error")};
  // The layout's data hang off the graph: free them before the graph, also
  // when the layout or the rendering failed half-way.
  struct LayoutGuard {
    GVC_t* context;
    Agraph_t* graph;
    ~LayoutGuard() { gvFreeLayout(context, graph); }
  };
  const LayoutGuard layout{context, graph.get()};
  if (gvLayout(context, graph.get(), "dot") != 0) {
    return {"Graphviz layout failed: " + errors.Last("no message")};
  }
  const char* name = format == DotFormat::kSvg ? "svg" : "png";
  const int rendered = gvRenderFilename(context, graph.get(), name, file.c_str());
  // An output file that cannot be opened is reported as an error but not
  // always through the return code.
  if (rendered != 0 || agerrors() > 0 || !std::filesystem::exists(file)) {
    return {
        fmt::format("Graphviz cannot render {} as {}: {}", file.string(), name, errors.Last("no message"))};
  }
  return {};
}

}  // namespace roboflow::authoring
