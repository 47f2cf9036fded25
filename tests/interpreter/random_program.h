#pragma once

// Random valid programs for property tests: every rule of language.md §3
// holds by construction (one start naming a procedure, at least one success
// terminal and one procedure per graph, every output wired once, every node
// reachable from the start and so with an incoming edge, calls only to
// existing graphs). Graph i calls only graphs j > i, so calls never recurse.

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "roboflow/lang/program.h"

namespace roboflow::testing {

class RandomProgramGenerator {
 public:
  // Manipulate nodes name actions in `actions_dir` (action_file = dir/<name>.action.yaml).
  RandomProgramGenerator(uint64_t seed, std::filesystem::path actions_dir)
      : rng_(seed), actions_dir_(std::move(actions_dir)) {}

  static constexpr const char* kActions[] = {"pick", "place"};

  lang::Program Make(const std::string& name, const std::filesystem::path& file) {
    lang::Program program;
    program.name = name;
    program.file = file;
    program.main_graph = "main";
    const int graphs = Uniform(1, 4);
    std::vector<std::string> names = {"main"};
    for (int i = 1; i < graphs; ++i) names.push_back("sub" + std::to_string(i));
    for (int i = 0; i < graphs; ++i) {
      std::vector<std::string> callees(names.begin() + i + 1, names.end());
      program.graphs.push_back(MakeGraph(names[i], name, file, callees));
    }
    return program;
  }

 private:
  int Uniform(int low, int high) { return std::uniform_int_distribution<int>(low, high)(rng_); }
  double Real(double low, double high) { return std::uniform_real_distribution<double>(low, high)(rng_); }
  bool Chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  lang::Node MakeProcedure(const std::string& name, const std::vector<std::string>& callees) {
    lang::Node node;
    node.name = name;
    const int kind = Uniform(0, callees.empty() ? 2 : 3);
    switch (kind) {
      case 0:
        node.kind = lang::NodeKind::kLookAt;
        node.params = lang::LookAtParams{Real(-3.0, 3.0), Real(-0.47, 1.39)};
        break;
      case 1: {
        node.kind = lang::NodeKind::kNavigate;
        lang::NavigateParams params;
        if (Chance(0.5)) {
          params.location = "place_" + std::to_string(Uniform(0, 3));
        } else {
          params.pose = std::array<double, 3>{Real(-5, 5), Real(-5, 5), Real(-3.1, 3.1)};
        }
        node.params = params;
        break;
      }
      case 2: {
        node.kind = lang::NodeKind::kManipulate;
        lang::ManipulateParams params;
        params.action = kActions[Uniform(0, 1)];
        params.action_file = actions_dir_ / (params.action + ".action.yaml");
        if (Chance(0.3)) params.similarity = Real(0.01, 0.2);
        node.params = params;
        break;
      }
      default: {
        node.kind = lang::NodeKind::kCall;
        const std::string& callee = callees[Uniform(0, static_cast<int>(callees.size()) - 1)];
        node.params = lang::CallParams{callee, callee};
      }
    }
    for (std::string_view output : lang::OutputsOf(node.kind))
      node.edges.push_back({std::string(output), "", {}});
    return node;
  }

  lang::Graph MakeGraph(const std::string& name, const std::string& file_name,
                        const std::filesystem::path& file, const std::vector<std::string>& callees) {
    lang::Graph graph;
    graph.name = graph.local_name = name;
    graph.file_name = file_name;
    graph.file = file;
    const int procedures = Uniform(1, 7);
    for (int i = 0; i < procedures; ++i)
      graph.nodes.push_back(MakeProcedure("p" + std::to_string(i), callees));
    graph.start = "p0";

    // A spanning tree from the start: each new node takes one still unwired
    // output of an earlier node, so every node is reachable and has an input.
    std::vector<std::pair<size_t, size_t>> open;  // (node, edge)
    auto open_outputs = [&](size_t node) {
      for (size_t e = 0; e < graph.nodes[node].edges.size(); ++e) open.emplace_back(node, e);
    };
    auto take_slot = [&](const std::string& target) {
      const size_t pick = static_cast<size_t>(Uniform(0, static_cast<int>(open.size()) - 1));
      auto [node, edge] = open[pick];
      graph.nodes[node].edges[edge].target = target;
      open.erase(open.begin() + static_cast<long>(pick));
    };
    open_outputs(0);
    for (int i = 1; i < procedures; ++i) {
      take_slot(graph.nodes[i].name);  // a procedure takes one slot and opens at least one
      open_outputs(i);
    }
    const int successes = Uniform(1, 2);
    const int failures = Uniform(0, 2);
    for (int i = 0; i < successes + failures && !open.empty(); ++i) {
      lang::Node terminal;
      terminal.kind = i < successes ? lang::NodeKind::kSuccess : lang::NodeKind::kFailure;
      terminal.name = (i < successes ? "ok" : "bad") + std::to_string(i);
      terminal.params = lang::TerminalParams{};
      graph.nodes.push_back(terminal);
      take_slot(terminal.name);
    }
    // The remaining outputs go anywhere in the graph: loops, joins, shortcuts.
    for (auto [node, edge] : open) {
      graph.nodes[node].edges[edge].target =
          graph.nodes[Uniform(0, static_cast<int>(graph.nodes.size()) - 1)].name;
    }
    return graph;
  }

  std::mt19937_64 rng_;
  std::filesystem::path actions_dir_;
};

}  // namespace roboflow::testing
