// Transitions per second of interpreter::Interpreter on a 100-node looping
// program (98 procedures in a ring: look_at, navigate and manipulate in turn,
// plus a success and a failure terminal) with a world that answers at once,
// against a baseline measured in the same loop: the same ring walked as a
// plain vector of nodes (next-index tables) behind the same virtual world
// call. Each run is 100000 transitions and ends by the transition budget.
//
//   build-interp/bench/interpreter_bench
//
// Counters (thread CPU time): transitions_per_s of the interpreter,
// baseline_per_s of the plain walk (timed alternately in the same iterations), x_slower =
// baseline_per_s / transitions_per_s. Modes: full trace kept (what a run
// stores), counters only, and an observer that formats each record as a
// trace.jsonl line (what the run harness streams).

#include <benchmark/benchmark.h>

#include <time.h>

#include <string>
#include <vector>

#include "roboflow/interpreter/interpreter.h"

namespace {

using namespace roboflow;

constexpr int kProcedures = 98;
constexpr int kTransitions = 100000;

lang::Node Procedure(int i) {
  lang::Node node;
  node.name = "p" + std::to_string(i);
  const std::string next = "p" + std::to_string((i + 1) % kProcedures);
  switch (i % 3) {
    case 0:
      node.kind = lang::NodeKind::kLookAt;
      node.params = lang::LookAtParams{0.1 * (i % 7), 0.5};
      node.edges = {{"done", next, {}}};
      break;
    case 1: {
      node.kind = lang::NodeKind::kNavigate;
      lang::NavigateParams params;
      params.location = "table";
      node.params = params;
      node.edges = {{"success", next, {}}, {"failure", "failed", {}}};
      break;
    }
    default:
      node.kind = lang::NodeKind::kManipulate;
      node.params = lang::ManipulateParams{"pick", "actions/pick.action.yaml", std::nullopt};
      node.edges = {{"success", next, {}},
                    {"not_found", "done", {}},
                    {"unreachable", "failed", {}},
                    {"failure", "failed", {}}};
  }
  return node;
}

lang::Program Ring() {
  lang::Graph graph;
  graph.name = graph.local_name = "main";
  graph.start = "p0";
  for (int i = 0; i < kProcedures; ++i) graph.nodes.push_back(Procedure(i));
  lang::Node done;
  done.name = "done";
  done.kind = lang::NodeKind::kSuccess;
  lang::Node failed;
  failed.name = "failed";
  failed.kind = lang::NodeKind::kFailure;
  graph.nodes.push_back(done);
  graph.nodes.push_back(failed);
  lang::Program program;
  program.name = "ring";
  program.main_graph = "main";
  program.graphs.push_back(std::move(graph));
  return program;
}

// Always takes the first output (done / success): the ring never ends.
class ImmediateWorld : public interpreter::World {
 public:
  interpreter::OperationResult Execute(const lang::Graph&, const lang::Node& node) override {
    return interpreter::OperationResult::Output(node.edges.front().output);
  }
};

// The baseline's world: the same virtual call, answering an output index.
class PlainWorld {
 public:
  virtual ~PlainWorld() = default;
  virtual int Choose(int node) = 0;
};
class ImmediatePlainWorld : public PlainWorld {
 public:
  int Choose(int) override { return 0; }
};

struct PlainNode {
  int next[4] = {0, 0, 0, 0};
};

// CPU time of this thread: the machine is shared, and wall-clock time of a
// descheduled thread would measure the other jobs.
double ThreadSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

enum class Mode { kTrace, kCounters, kJsonLines };

void BM_Interpreter(benchmark::State& state, Mode mode) {
  const lang::Program program = Ring();
  const interpreter::Interpreter machine(program);
  ImmediateWorld world;
  std::string lines;
  interpreter::RunOptions options;
  options.limits.max_transitions = kTransitions;
  options.keep_trace = mode == Mode::kTrace;
  if (mode == Mode::kJsonLines) {
    options.observer = [&lines](const interpreter::TraceRecord& record) {
      lines += interpreter::ToJsonLine(record);
      lines += '\n';
    };
  }

  std::vector<PlainNode> plain(kProcedures);
  for (int i = 0; i < kProcedures; ++i) plain[i].next[0] = (i + 1) % kProcedures;
  ImmediatePlainWorld plain_world;
  PlainWorld* plain_ref = &plain_world;
  benchmark::DoNotOptimize(plain_ref);  // a real virtual call, as the interpreter's

  double machine_seconds = 0.0;
  double plain_seconds = 0.0;
  for (auto _ : state) {
    lines.clear();
    const double t0 = ThreadSeconds();
    const interpreter::RunOutcome outcome = machine.Run(world, options);
    const double t1 = ThreadSeconds();
    benchmark::DoNotOptimize(outcome.transitions);
    if (outcome.status != interpreter::RunStatus::kTimeout || outcome.transitions != kTransitions) {
      state.SkipWithError("the ring did not run to the budget");
      break;
    }
    int node = 0;
    long visits = 0;
    for (int step = 0; step < kTransitions; ++step) {
      node = plain[node].next[plain_ref->Choose(node)];
      ++visits;
      benchmark::DoNotOptimize(node);
    }
    const double t2 = ThreadSeconds();
    benchmark::DoNotOptimize(visits);
    machine_seconds += t1 - t0;
    plain_seconds += t2 - t1;
    state.SetIterationTime(t1 - t0);
  }
  const double runs = static_cast<double>(state.iterations());
  const double rate = kTransitions * runs / machine_seconds;
  const double baseline = kTransitions * runs / plain_seconds;
  state.counters["transitions_per_s"] = rate;
  state.counters["baseline_per_s"] = baseline;
  state.counters["x_slower"] = baseline / rate;
}

BENCHMARK_CAPTURE(BM_Interpreter, trace, Mode::kTrace)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Interpreter, counters_only, Mode::kCounters)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Interpreter, json_lines, Mode::kJsonLines)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
