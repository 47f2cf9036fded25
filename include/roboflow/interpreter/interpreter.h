#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "roboflow/interpreter/trace.h"
#include "roboflow/interpreter/world.h"
#include "roboflow/lang/program.h"

namespace roboflow::interpreter {

// Limits that end a run as an outcome (language.md §4), never as a crash.
struct Limits {
  int max_transitions = 1000;  // more -> kTimeout
  int max_call_depth = 64;     // nested calls beyond this -> kError
};

// Called after every transition with its record, e.g. to stream trace.jsonl
// or to fire `after_node` scenario events before the next step runs.
using TransitionObserver = std::function<void(const TraceRecord&)>;

struct RunOptions {
  Limits limits;
  bool keep_trace = true;  // collect RunOutcome::trace
  TransitionObserver observer;
};

// The small-step machine of language.md §4 over a compiled program. Building
// it resolves every edge target and call once, so a step costs no lookups by
// name; the program must outlive the interpreter. One interpreter can run
// many times (each Run owns its own state (n, Γ), the world owns σ).
class Interpreter {
 public:
  explicit Interpreter(const lang::Program& program);
  ~Interpreter();
  Interpreter(Interpreter&&) noexcept;
  Interpreter& operator=(Interpreter&&) noexcept;

  // Empty when the program is well formed; otherwise why it cannot run (a
  // missing main graph, edge target, callee, or an output without an edge).
  // The parser's validation guarantees none of these for loaded programs.
  const std::string& program_error() const;

  // Runs the main graph from its start until a terminal of the main graph or
  // a limit. Never throws: every way a run ends is in the outcome.
  RunOutcome Run(World& world, const RunOptions& options = {}) const;

 private:
  struct Compiled;
  std::unique_ptr<Compiled> compiled_;
};

}  // namespace roboflow::interpreter
