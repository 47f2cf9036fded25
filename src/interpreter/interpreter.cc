#include "roboflow/interpreter/interpreter.h"

#include <algorithm>
#include <exception>
#include <utility>

#include <fmt/format.h>

namespace roboflow::interpreter {
namespace {

struct CompiledGraph;

// A node with everything a step needs resolved to pointers and indices.
struct CompiledNode {
  const lang::Graph* graph = nullptr;
  const lang::Node* node = nullptr;
  std::vector<const CompiledNode*> targets;  // per node->edges entry
  std::vector<std::string> edge_keys;        // "graph/node.output" per edge
  int first_edge = 0;                        // index of edges[0] in the run's counters
  const CompiledGraph* callee = nullptr;     // calls only
  int success_edge = -1;                     // calls: indices into edges
  int failure_edge = -1;
  nlohmann::json params;

  std::string Name() const { return graph->name + "/" + node->name; }
};

struct CompiledGraph {
  const lang::Graph* graph = nullptr;
  std::vector<CompiledNode> nodes;
  const CompiledNode* start = nullptr;
};

int EdgeIndex(const lang::Node& node, std::string_view output) {
  for (size_t i = 0; i < node.edges.size(); ++i) {
    if (node.edges[i].output == output) return static_cast<int>(i);
  }
  return -1;
}

std::string OutputList(const lang::Node& node) {
  std::string list;
  for (const lang::Edge& edge : node.edges) list += (list.empty() ? "" : ", ") + edge.output;
  return list;
}

}  // namespace

struct Interpreter::Compiled {
  std::vector<CompiledGraph> graphs;
  const CompiledGraph* main = nullptr;
  int edge_count = 0;
  std::string error;

  const CompiledGraph* Find(std::string_view name) const {
    for (const CompiledGraph& graph : graphs) {
      if (graph.graph->name == name) return &graph;
    }
    return nullptr;
  }
  const CompiledNode* Find(const CompiledGraph& graph, std::string_view node) const {
    for (const CompiledNode& compiled : graph.nodes) {
      if (compiled.node->name == node) return &compiled;
    }
    return nullptr;
  }

  // Resolves names to pointers; the first inconsistency found becomes
  // `error`. Programs from the parser are validated and never have one.
  void Build(const lang::Program& program) {
    graphs.resize(program.graphs.size());
    for (size_t g = 0; g < program.graphs.size(); ++g) {
      graphs[g].graph = &program.graphs[g];
      for (const lang::Node& node : program.graphs[g].nodes) {
        CompiledNode compiled;
        compiled.graph = &program.graphs[g];
        compiled.node = &node;
        compiled.params = ParamsToJson(node);
        graphs[g].nodes.push_back(std::move(compiled));
      }
    }
    main = Find(program.main_graph);
    if (main == nullptr) {
      error = fmt::format("program '{}' has no main graph '{}'", program.name, program.main_graph);
      return;
    }
    for (CompiledGraph& graph : graphs) {
      graph.start = Find(graph, graph.graph->start);
      if (graph.start == nullptr) {
        error = fmt::format("graph '{}' starts at unknown node '{}'", graph.graph->name, graph.graph->start);
        return;
      }
      for (CompiledNode& compiled : graph.nodes) {
        if (!Resolve(graph, compiled)) return;
      }
    }
  }

  bool Resolve(const CompiledGraph& graph, CompiledNode& compiled) {
    const lang::Node& node = *compiled.node;
    for (std::string_view output : lang::OutputsOf(node.kind)) {
      if (node.FindEdge(output) == nullptr) {
        error = fmt::format("{} ({}) has no edge for output '{}'", compiled.Name(),
                            lang::NodeKindName(node.kind), output);
        return false;
      }
    }
    compiled.first_edge = edge_count;
    edge_count += static_cast<int>(node.edges.size());
    for (const lang::Edge& edge : node.edges) {
      const CompiledNode* target = Find(graph, edge.target);
      if (target == nullptr) {
        error = fmt::format("{}.{} leads to unknown node '{}'", compiled.Name(), edge.output, edge.target);
        return false;
      }
      compiled.targets.push_back(target);
      compiled.edge_keys.push_back(EdgeKey(graph.graph->name, node.name, edge.output));
    }
    if (node.kind == lang::NodeKind::kCall) {
      const auto* call = std::get_if<lang::CallParams>(&node.params);
      compiled.callee = call == nullptr ? nullptr : Find(call->graph);
      if (compiled.callee == nullptr) {
        error =
            fmt::format("{} calls unknown graph '{}'", compiled.Name(), call == nullptr ? "" : call->graph);
        return false;
      }
      compiled.success_edge = EdgeIndex(node, "success");
      compiled.failure_edge = EdgeIndex(node, "failure");
    }
    return true;
  }
};

Interpreter::Interpreter(const lang::Program& program) : compiled_(std::make_unique<Compiled>()) {
  compiled_->Build(program);
}
Interpreter::~Interpreter() = default;
Interpreter::Interpreter(Interpreter&&) noexcept = default;
Interpreter& Interpreter::operator=(Interpreter&&) noexcept = default;

const std::string& Interpreter::program_error() const { return compiled_->error; }

RunOutcome Interpreter::Run(World& world, const RunOptions& options) const {
  RunOutcome outcome;
  const Compiled& compiled = *compiled_;
  if (!compiled.error.empty()) {
    outcome.status = RunStatus::kError;
    outcome.error = "malformed program: " + compiled.error;
    return outcome;
  }

  const bool recording = options.keep_trace || static_cast<bool>(options.observer);
  std::vector<int> edge_counts(compiled.edge_count, 0);
  // Γ: each frame is the call node that pushed it; the frame's graph is that
  // call's callee and its n_s / n_f are the call's success / failure
  // targets. The main frame has no call.
  std::vector<const CompiledNode*> stack = {nullptr};
  const CompiledNode* current = compiled.main->start;
  bool running = true;

  while (running) {
    if (outcome.transitions >= options.limits.max_transitions) {
      outcome.status = RunStatus::kTimeout;
      outcome.error = fmt::format("transition budget of {} spent before {}", options.limits.max_transitions,
                                  current->Name());
      break;
    }
    const lang::Node& node = *current->node;
    const int depth = static_cast<int>(stack.size());
    TraceRecord record;
    if (recording) {
      record.step = outcome.transitions + 1;
      record.graph = current->graph->name;
      record.node = node.name;
      record.kind = node.kind;
      record.params = current->params;
      record.depth = depth;
      record.sim_start = world.SimTime();
    }
    const CompiledNode* next = nullptr;  // stays null when the run ends here
    int taken_edge = -1;                 // counter index of the edge followed
    const std::string* edge_key = nullptr;

    switch (node.kind) {
      case lang::NodeKind::kLookAt:
      case lang::NodeKind::kNavigate:
      case lang::NodeKind::kManipulate: {
        OperationResult result;
        try {
          result = world.Execute(*current->graph, node);
        } catch (const std::exception& exception) {
          result = OperationResult::End(RunStatus::kError, fmt::format("the world failed at {}: {}",
                                                                       current->Name(), exception.what()));
        }
        if (recording) record.details = std::move(result.details);
        if (result.ends_run()) {
          outcome.status = result.end_status;
          outcome.error = result.message.empty()
                              ? fmt::format("the world ended the run at {}", current->Name())
                              : result.message;
          running = false;
          break;
        }
        const int index = EdgeIndex(node, result.output);
        if (index < 0) {
          outcome.status = RunStatus::kError;
          outcome.error = fmt::format("{} ({}) has no output '{}' (its outputs: {})", current->Name(),
                                      lang::NodeKindName(node.kind), result.output, OutputList(node));
          running = false;
          break;
        }
        next = current->targets[index];
        taken_edge = current->first_edge + index;
        edge_key = &current->edge_keys[index];
        if (recording) record.output = std::move(result.output);
        break;
      }
      case lang::NodeKind::kCall: {
        if (depth - 1 >= options.limits.max_call_depth) {
          const bool recursive = current->callee == compiled.main ||
                                 std::any_of(stack.begin() + 1, stack.end(), [&](const CompiledNode* call) {
                                   return call->callee == current->callee;
                                 });
          outcome.status = RunStatus::kError;
          outcome.error = fmt::format("{} call {} -> '{}' exceeds the call depth limit of {}",
                                      recursive ? "recursive" : "nested", current->Name(),
                                      current->callee->graph->name, options.limits.max_call_depth);
          running = false;
          break;
        }
        stack.push_back(current);
        next = current->callee->start;
        break;
      }
      case lang::NodeKind::kSuccess:
      case lang::NodeKind::kFailure: {
        const bool success = node.kind == lang::NodeKind::kSuccess;
        if (recording) record.output = success ? "success" : "failure";
        const CompiledNode* call = stack.back();
        stack.pop_back();
        if (call == nullptr) {
          outcome.status = RunStatus::kOk;
          outcome.result = success ? RunResult::kSuccess : RunResult::kFailure;
          running = false;
          break;
        }
        const int index = success ? call->success_edge : call->failure_edge;
        next = call->targets[index];
        taken_edge = call->first_edge + index;
        edge_key = &call->edge_keys[index];
        break;
      }
    }

    ++outcome.transitions;
    if (taken_edge >= 0) ++edge_counts[taken_edge];
    if (recording) {
      if (edge_key != nullptr) record.edge = *edge_key;
      if (next != nullptr) {
        record.next_graph = next->graph->name;
        record.next_node = next->node->name;
      }
      record.next_depth = static_cast<int>(stack.size());
      record.sim_end = world.SimTime();
      if (options.observer) {
        try {
          options.observer(record);
        } catch (const std::exception& exception) {
          outcome.status = RunStatus::kError;
          outcome.result = RunResult::kNone;
          outcome.error =
              fmt::format("the transition observer failed at step {}: {}", record.step, exception.what());
          running = false;
        }
      }
      if (options.keep_trace) outcome.trace.push_back(std::move(record));
    }
    current = next;
  }

  outcome.final_depth = static_cast<int>(stack.size());
  for (const CompiledGraph& graph : compiled.graphs) {
    for (const CompiledNode& node : graph.nodes) {
      for (size_t i = 0; i < node.edge_keys.size(); ++i) {
        const int count = edge_counts[node.first_edge + i];
        if (count == 0) continue;
        outcome.edges[node.edge_keys[i]] = count;
        outcome.outcomes[fmt::format("{}.{}", lang::NodeKindName(node.node->kind),
                                     node.node->edges[i].output)] += count;
      }
    }
  }
  return outcome;
}

}  // namespace roboflow::interpreter
