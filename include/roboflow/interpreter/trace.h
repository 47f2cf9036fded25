#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/interpreter/world.h"
#include "roboflow/lang/program.h"

namespace roboflow::interpreter {

// The program's result: which kind of terminal of the main graph ended it.
enum class RunResult { kNone, kSuccess, kFailure };

// "ok", "timeout", "error", "sim_error".
std::string_view RunStatusName(RunStatus status);
// "success", "failure", "none".
std::string_view RunResultName(RunResult result);

// One transition of the machine (language.md §4), as the trace records it.
// Every transition is one record: operations, calls, and terminals (a return
// from a callee, or the end of the program). A run that the world, an
// impossible output or the depth limit ends mid-step records that step too,
// with no output and no next node, so the trace shows where it stopped.
struct TraceRecord {
  int step = 0;       // 1-based
  std::string graph;  // qualified graph name of `node`
  std::string node;
  lang::NodeKind kind = lang::NodeKind::kSuccess;
  nlohmann::json params;  // the node's parameters, ParamsToJson
  // Operations: the output the world chose. Terminals: "success" or "failure",
  // the result the graph returns. Calls: none (a call's output is taken when
  // its callee returns, by the callee's terminal).
  std::optional<std::string> output;
  // The program edge this transition followed, "graph/node.output" (a
  // terminal in a callee follows the caller's call edge); none for calls, for
  // the main graph's terminals and for an aborted step.
  std::optional<std::string> edge;
  std::optional<std::string> next_graph;  // none: the run ended with this step
  std::optional<std::string> next_node;
  int depth = 0;                    // stack frames before the step; the main graph runs at 1
  int next_depth = 0;               // after it; 0 once the main frame is popped
  std::optional<double> sim_start;  // World::SimTime() before and after
  std::optional<double> sim_end;
  nlohmann::json details = nlohmann::json::object();  // OperationResult::details
};

// Everything a run produced.
struct RunOutcome {
  RunStatus status = RunStatus::kOk;
  RunResult result = RunResult::kNone;
  std::string error;  // set unless status is kOk
  int transitions = 0;
  std::vector<TraceRecord> trace;  // empty when RunOptions::keep_trace is false
  // Program edges taken, by "graph/node.output" (scenarios.md §4 `edges`);
  // only edges taken at least once appear.
  std::map<std::string, int> edges;
  // Procedure outcomes by "kind.output", e.g. "manipulate.not_found", for
  // operations and for calls (counted when the callee returns).
  std::map<std::string, int> outcomes;
  int final_depth = 0;  // stack frames left when the run ended
};

// "graph/node.output", the key of an edge in RunOutcome::edges.
std::string EdgeKey(std::string_view graph, std::string_view node, std::string_view output);

// A node's parameters as JSON: look_at {pan, tilt}; navigate {to} or
// {pose: [x, y, yaw]}; manipulate {action[, similarity]}; call {call, graph}
// (the target as written and the resolved graph); terminals {}.
nlohmann::json ParamsToJson(const lang::Node& node);

// The record as one JSON object (the fields above; absent optionals are null;
// `kind` is the node kind's name, `next` the next node).
nlohmann::json ToJson(const TraceRecord& record);
// ToJson(record) on one line, no trailing newline: a line of trace.jsonl.
std::string ToJsonLine(const TraceRecord& record);
// status, result (null for none), transitions, edges, outcomes, error (null
// when ok): the interpreter's part of a result record.
nlohmann::json ToJson(const RunOutcome& outcome);

}  // namespace roboflow::interpreter
