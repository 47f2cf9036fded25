#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "roboflow/lang/program.h"

namespace roboflow::interpreter {

// How a run ended (scenarios.md §4 `status`; `crash` belongs to the batch
// runner, which sees worker processes die, not to the interpreter).
enum class RunStatus {
  kOk,        // the program reached a terminal of its main graph
  kTimeout,   // a budget ran out: transitions, or the world's simulated time
  kError,     // bad program or input, an impossible output, the call-depth limit
  kSimError,  // the world's physics became unstable
};

// What one operation (look_at / navigate / manipulate) did to the world: the
// output it took, or, when the world cannot go on, the status that ends the
// run. Both carry `details` (perceived objects, IK residuals, the check that
// failed, ...) that the trace records as they are.
struct OperationResult {
  std::string output;                     // valid when !ends_run()
  RunStatus end_status = RunStatus::kOk;  // kOk: the operation completed
  std::string message;                    // why the world ended the run
  nlohmann::json details = nlohmann::json::object();

  bool ends_run() const { return end_status != RunStatus::kOk; }

  static OperationResult Output(std::string output, nlohmann::json details = nlohmann::json::object()) {
    OperationResult result;
    result.output = std::move(output);
    result.details = std::move(details);
    return result;
  }
  // `status` must not be kOk: the world ends the run (simulated-time budget
  // spent -> kTimeout, unstable physics -> kSimError, its own failure -> kError).
  static OperationResult End(RunStatus status, std::string message,
                             nlohmann::json details = nlohmann::json::object()) {
    OperationResult result;
    result.end_status = status;
    result.message = std::move(message);
    result.details = std::move(details);
    return result;
  }
};

// The only way the interpreter reaches the robot: the denotation [[o]] of
// language.md §4. A simulator implements it for real runs, a scripted world in
// tests. Calls and terminals never reach the world (they do not change it).
class World {
 public:
  virtual ~World() = default;

  // Runs procedure `node` of `graph` (never a call or a terminal) and reports
  // the output taken. Must not throw: failures are OperationResult::End.
  virtual OperationResult Execute(const lang::Graph& graph, const lang::Node& node) = 0;

  // The world's simulated clock in seconds, recorded at the start and end of
  // every transition; worlds without a clock keep the default.
  virtual std::optional<double> SimTime() const { return std::nullopt; }
};

}  // namespace roboflow::interpreter
