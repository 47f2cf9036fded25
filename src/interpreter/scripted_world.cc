#include "roboflow/interpreter/scripted_world.h"

#include <fmt/format.h>

namespace roboflow::interpreter {

void ScriptedWorld::Add(const std::string& graph_node, OperationResult result) {
  script_[graph_node].push_back(std::move(result));
}

void ScriptedWorld::AddOutputs(const std::string& graph_node, const std::vector<std::string>& outputs) {
  for (const std::string& output : outputs) Add(graph_node, OperationResult::Output(output));
}

size_t ScriptedWorld::Remaining(const std::string& graph_node) const {
  auto it = script_.find(graph_node);
  return it == script_.end() ? 0 : it->second.size();
}

OperationResult ScriptedWorld::Execute(const lang::Graph& graph, const lang::Node& node) {
  const std::string key = graph.name + "/" + node.name;
  auto it = script_.find(key);
  if (it == script_.end() || it->second.empty()) {
    return OperationResult::End(RunStatus::kError, fmt::format("the script has no outcome left for {}", key));
  }
  OperationResult result = std::move(it->second.front());
  it->second.pop_front();
  return result;
}

}  // namespace roboflow::interpreter
