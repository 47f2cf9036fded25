#include "roboflow/interpreter/trace.h"

#include <stdexcept>

namespace roboflow::interpreter {
namespace {

template <typename T>
nlohmann::json OrNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

std::string_view RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kTimeout:
      return "timeout";
    case RunStatus::kError:
      return "error";
    case RunStatus::kSimError:
      return "sim_error";
  }
  throw std::logic_error("unknown RunStatus");
}

std::string_view RunResultName(RunResult result) {
  switch (result) {
    case RunResult::kNone:
      return "none";
    case RunResult::kSuccess:
      return "success";
    case RunResult::kFailure:
      return "failure";
  }
  throw std::logic_error("unknown RunResult");
}

std::string EdgeKey(std::string_view graph, std::string_view node, std::string_view output) {
  std::string key;
  key.reserve(graph.size() + node.size() + output.size() + 2);
  key.append(graph).append("/").append(node).append(".").append(output);
  return key;
}

nlohmann::json ParamsToJson(const lang::Node& node) {
  nlohmann::json params = nlohmann::json::object();
  if (const auto* look = std::get_if<lang::LookAtParams>(&node.params)) {
    params["pan"] = look->pan;
    params["tilt"] = look->tilt;
  } else if (const auto* navigate = std::get_if<lang::NavigateParams>(&node.params)) {
    if (navigate->location) params["to"] = *navigate->location;
    if (navigate->pose) params["pose"] = *navigate->pose;
    if (navigate->by) params["by"] = *navigate->by;
  } else if (const auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params)) {
    params["action"] = manipulate->action;
    if (manipulate->similarity) params["similarity"] = *manipulate->similarity;
  } else if (const auto* call = std::get_if<lang::CallParams>(&node.params)) {
    params["call"] = call->target;
    params["graph"] = call->graph;
  }
  return params;
}

nlohmann::json ToJson(const TraceRecord& record) {
  return {
      {"step", record.step},
      {"graph", record.graph},
      {"node", record.node},
      {"kind", lang::NodeKindName(record.kind)},
      {"params", record.params},
      {"output", OrNull(record.output)},
      {"edge", OrNull(record.edge)},
      {"next_graph", OrNull(record.next_graph)},
      {"next", OrNull(record.next_node)},
      {"depth", record.depth},
      {"next_depth", record.next_depth},
      {"sim_start", OrNull(record.sim_start)},
      {"sim_end", OrNull(record.sim_end)},
      {"details", record.details},
  };
}

std::string ToJsonLine(const TraceRecord& record) { return ToJson(record).dump(); }

nlohmann::json ToJson(const RunOutcome& outcome) {
  return {
      {"status", RunStatusName(outcome.status)},
      {"result", outcome.result == RunResult::kNone ? nlohmann::json(nullptr)
                                                    : nlohmann::json(RunResultName(outcome.result))},
      {"transitions", outcome.transitions},
      {"edges", outcome.edges},
      {"outcomes", outcome.outcomes},
      {"error", outcome.status == RunStatus::kOk ? nlohmann::json(nullptr) : nlohmann::json(outcome.error)},
  };
}

}  // namespace roboflow::interpreter
