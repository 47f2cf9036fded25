#include "roboflow/lang/analysis.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace roboflow::lang {
namespace {

using Adjacency = std::vector<std::vector<int>>;

// Strongly connected components (Tarjan's algorithm, iterative so that a long
// chain of nodes cannot overflow the stack). Returns the component of each vertex.
std::vector<int> Components(const Adjacency& adjacency) {
  const int n = static_cast<int>(adjacency.size());
  std::vector<int> index(n, -1), low(n, 0), component(n, -1);
  std::vector<bool> on_stack(n, false);
  std::vector<int> stack;
  std::vector<std::pair<int, size_t>> calls;  // vertex, next edge to visit
  int counter = 0;
  int components = 0;
  auto visit = [&](int v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = true;
    calls.emplace_back(v, 0);
  };
  for (int root = 0; root < n; ++root) {
    if (index[root] != -1) continue;
    visit(root);
    while (!calls.empty()) {
      const int v = calls.back().first;
      const size_t edge = calls.back().second;
      if (edge < adjacency[v].size()) {
        ++calls.back().second;
        const int w = adjacency[v][edge];
        if (index[w] == -1) {
          visit(w);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        int w = -1;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = components;
        } while (w != v);
        ++components;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[v]);
    }
  }
  return component;
}

// The members of each component that contains a cycle (more than one vertex,
// or one vertex with an edge to itself), each sorted, ordered by first member.
std::vector<std::vector<int>> Cycles(const Adjacency& adjacency) {
  const std::vector<int> component = Components(adjacency);
  std::map<int, std::vector<int>> members;
  for (int v = 0; v < static_cast<int>(adjacency.size()); ++v) members[component[v]].push_back(v);
  std::vector<std::vector<int>> cycles;
  for (auto& [id, vertices] : members) {
    const int v = vertices.front();
    const bool self_loop = std::find(adjacency[v].begin(), adjacency[v].end(), v) != adjacency[v].end();
    if (vertices.size() > 1 || self_loop) cycles.push_back(vertices);
  }
  std::sort(cycles.begin(), cycles.end());
  return cycles;
}

// A shortest cycle start -> ... -> start inside `members` (which contains one).
std::vector<int> CycleThrough(int start, const Adjacency& adjacency, const std::vector<int>& members) {
  std::map<int, int> parent;
  std::vector<int> queue = {start};
  for (size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    for (int w : adjacency[v]) {
      if (w == start) {
        std::vector<int> path = {v};
        while (path.back() != start) path.push_back(parent.at(path.back()));
        std::reverse(path.begin(), path.end());
        return path;
      }
      const bool member = std::binary_search(members.begin(), members.end(), w);
      if (member && !parent.contains(w)) {
        parent[w] = v;
        queue.push_back(w);
      }
    }
  }
  return {start};
}

template <typename NameOf>
std::string FormatCycle(const std::vector<int>& path, NameOf name_of) {
  std::string text;
  for (int v : path) text += fmt::format("{} -> ", name_of(v));
  return text + name_of(path.front());
}

class Analysis {
 public:
  Analysis(const Program& program, core::DiagnosticSink& sink) : program_(program), sink_(sink) {
    const int n = static_cast<int>(program.graphs.size());
    for (int g = 0; g < n; ++g) index_.emplace(program.graphs[g].name, g);
    calls_.resize(n);
    for (int g = 0; g < n; ++g) {
      for (const Node& node : program.graphs[g].nodes) {
        if (const int callee = Callee(node); callee >= 0) calls_[g].push_back(callee);
      }
    }
  }

  void Run() {
    const int n = static_cast<int>(program_.graphs.size());
    const std::vector<bool> used = Used();
    std::vector<bool> judged(n);
    for (int g = 0; g < n; ++g) judged[g] = used[g] || IsRootGraph(g);

    for (int g = 0; g < n; ++g) {
      if (!used[g] && IsRootGraph(g)) {
        Warn(kUnusedGraphRule, program_.graphs[g].location,
             fmt::format("graph '{}' is never called from main graph '{}'", program_.graphs[g].name,
                         program_.main_graph));
      }
    }
    const auto [can_succeed, can_fail] = Outcomes();
    for (int g = 0; g < n; ++g) {
      if (judged[g] && !can_succeed[g]) {
        Warn(kNoSuccessRule, program_.graphs[g].location,
             fmt::format("graph '{}' can never reach a success terminal", program_.graphs[g].name));
      }
    }
    const std::vector<bool> acting = Acting();
    for (int g = 0; g < n; ++g) {
      if (judged[g]) IdleCycles(g, acting);
    }
    Recursion(judged);
  }

 private:
  bool IsRootGraph(int g) const { return program_.graphs[g].name == program_.graphs[g].local_name; }

  int Callee(const Node& node) const {
    const auto* call = std::get_if<CallParams>(&node.params);
    if (call == nullptr) return -1;
    auto it = index_.find(call->graph);
    return it == index_.end() ? -1 : it->second;
  }

  void Warn(const char* rule, const core::SourceLocation& where, std::string message) {
    sink_.Warning(rule, std::move(message), where);
  }

  // Graphs main can call, directly or through other graphs.
  std::vector<bool> Used() const {
    std::vector<bool> used(program_.graphs.size(), false);
    auto main = index_.find(program_.main_graph);
    if (main == index_.end()) return used;
    std::vector<int> frontier = {main->second};
    used[main->second] = true;
    while (!frontier.empty()) {
      const int g = frontier.back();
      frontier.pop_back();
      for (int callee : calls_[g]) {
        if (!used[callee]) {
          used[callee] = true;
          frontier.push_back(callee);
        }
      }
    }
    return used;
  }

  // Which graphs can end in a success / a failure terminal. A call's output
  // is possible only if its callee can end that way, so this is a least
  // fixpoint: a recursion that never bottoms out succeeds nowhere.
  std::pair<std::vector<bool>, std::vector<bool>> Outcomes() const {
    const size_t n = program_.graphs.size();
    std::vector<bool> can_succeed(n, false), can_fail(n, false);
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t g = 0; g < n; ++g) {
        const Graph& graph = program_.graphs[g];
        std::vector<std::string_view> frontier = {graph.start};
        std::map<std::string_view, bool> seen = {{graph.start, true}};
        bool succeeds = false, fails = false;
        while (!frontier.empty()) {
          const Node* node = graph.FindNode(frontier.back());
          frontier.pop_back();
          if (node == nullptr) continue;
          succeeds = succeeds || node->kind == NodeKind::kSuccess;
          fails = fails || node->kind == NodeKind::kFailure;
          const int callee = Callee(*node);
          for (const Edge& edge : node->edges) {
            if (callee >= 0 && edge.output == "success" && !can_succeed[callee]) continue;
            if (callee >= 0 && edge.output == "failure" && !can_fail[callee]) continue;
            if (seen.emplace(edge.target, true).second) frontier.push_back(edge.target);
          }
        }
        if (succeeds != can_succeed[g] || fails != can_fail[g]) {
          can_succeed[g] = can_succeed[g] || succeeds;
          can_fail[g] = can_fail[g] || fails;
          changed = true;
        }
      }
    }
    return {can_succeed, can_fail};
  }

  // Graphs that contain a manipulate or navigate node, directly or in a graph
  // they call: the only nodes whose output depends on the world.
  std::vector<bool> Acting() const {
    const size_t n = program_.graphs.size();
    std::vector<bool> acting(n, false);
    for (size_t g = 0; g < n; ++g) {
      for (const Node& node : program_.graphs[g].nodes) {
        acting[g] = acting[g] || node.kind == NodeKind::kManipulate || node.kind == NodeKind::kNavigate;
      }
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t g = 0; g < n; ++g) {
        if (acting[g]) continue;
        if (std::any_of(calls_[g].begin(), calls_[g].end(), [&](int callee) { return acting[callee]; })) {
          acting[g] = true;
          changed = true;
        }
      }
    }
    return acting;
  }

  void IdleCycles(int g, const std::vector<bool>& acting) {
    const Graph& graph = program_.graphs[g];
    std::map<std::string_view, int> node_index;
    for (size_t i = 0; i < graph.nodes.size(); ++i)
      node_index.emplace(graph.nodes[i].name, static_cast<int>(i));
    Adjacency adjacency(graph.nodes.size());
    for (size_t i = 0; i < graph.nodes.size(); ++i) {
      for (const Edge& edge : graph.nodes[i].edges) {
        if (auto it = node_index.find(edge.target); it != node_index.end())
          adjacency[i].push_back(it->second);
      }
    }
    auto acts = [&](int i) {
      const Node& node = graph.nodes[i];
      const int callee = Callee(node);
      return node.kind == NodeKind::kManipulate || node.kind == NodeKind::kNavigate ||
             (callee >= 0 && acting[callee]);
    };
    for (const std::vector<int>& members : Cycles(adjacency)) {
      if (std::any_of(members.begin(), members.end(), acts)) continue;
      const std::vector<int> path = CycleThrough(members.front(), adjacency, members);
      Warn(kIdleCycleRule, graph.nodes[members.front()].location,
           fmt::format("cycle {} in graph '{}' has no manipulate or navigate node; it can only end by the "
                       "transition limit",
                       FormatCycle(path, [&](int i) { return graph.nodes[i].name; }), graph.name));
    }
  }

  void Recursion(const std::vector<bool>& judged) {
    for (const std::vector<int>& members : Cycles(calls_)) {
      if (std::none_of(members.begin(), members.end(), [&](int g) { return judged[g]; })) continue;
      const std::vector<int> path = CycleThrough(members.front(), calls_, members);
      const Graph& first = program_.graphs[path.front()];
      const int next = path.size() > 1 ? path[1] : path.front();
      core::SourceLocation where = first.location;
      for (const Node& node : first.nodes) {
        if (Callee(node) == next) {
          where = node.location;
          break;
        }
      }
      Warn(kRecursionRule, where,
           fmt::format("recursion among graphs: {} (a run that calls deeper than 64 stops with an error)",
                       FormatCycle(path, [&](int g) { return program_.graphs[g].name; })));
    }
  }

  const Program& program_;
  core::DiagnosticSink& sink_;
  std::map<std::string, int, std::less<>> index_;
  Adjacency calls_;  // graph -> graphs it calls (once per call node)
};

}  // namespace

void AddProgramWarnings(const Program& program, core::DiagnosticSink& sink) { Analysis(program, sink).Run(); }

}  // namespace roboflow::lang
