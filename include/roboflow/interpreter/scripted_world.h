#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "roboflow/interpreter/world.h"

namespace roboflow::interpreter {

// A world that replays a script instead of acting: each procedure node,
// keyed "graph/node", has a queue of results that its executions consume in
// order. For tests and for dry runs of a program's control flow. A node whose
// queue is empty ends the run with kError naming the node, so a test never
// runs on an outcome it did not write down.
class ScriptedWorld : public World {
 public:
  // Appends one result to the node's queue.
  void Add(const std::string& graph_node, OperationResult result);
  // Appends one plain output per entry.
  void AddOutputs(const std::string& graph_node, const std::vector<std::string>& outputs);
  // The results still queued for the node.
  size_t Remaining(const std::string& graph_node) const;

  OperationResult Execute(const lang::Graph& graph, const lang::Node& node) override;

 private:
  std::map<std::string, std::deque<OperationResult>, std::less<>> script_;
};

}  // namespace roboflow::interpreter
