#include "roboflow/interpreter/interpreter.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "program_builder.h"
#include "roboflow/interpreter/scripted_world.h"

namespace roboflow::interpreter {
namespace {

using testing::Call;
using ::testing::ElementsAre;
using testing::FailureNode;
using ::testing::HasSubstr;
using testing::LookAt;
using testing::MakeGraph;
using testing::MakeProgram;
using testing::Manipulate;
using testing::Navigate;
using ::testing::Pair;
using testing::SuccessNode;

// A world decided by a function, for scripts too long to write out.
class FunctionWorld : public World {
 public:
  using Function = std::function<OperationResult(const lang::Graph&, const lang::Node&)>;
  explicit FunctionWorld(Function function) : function_(std::move(function)) {}
  OperationResult Execute(const lang::Graph& graph, const lang::Node& node) override {
    return function_(graph, node);
  }

 private:
  Function function_;
};

// Advances a clock by 2.5 s per operation, as a simulator would.
class ClockWorld : public ScriptedWorld {
 public:
  OperationResult Execute(const lang::Graph& graph, const lang::Node& node) override {
    time_ += 2.5;
    return ScriptedWorld::Execute(graph, node);
  }
  std::optional<double> SimTime() const override { return time_; }

 private:
  double time_ = 0.0;
};

// Compact view of one record for exact trace comparisons.
std::string Line(const TraceRecord& r) {
  return std::to_string(r.step) + " " + r.graph + "/" + r.node + " " +
         std::string(lang::NodeKindName(r.kind)) + " out=" + r.output.value_or("-") +
         " edge=" + r.edge.value_or("-") + " next=" + r.next_graph.value_or("-") + "/" +
         r.next_node.value_or("-") + " depth=" + std::to_string(r.depth) + "->" +
         std::to_string(r.next_depth);
}

std::vector<std::string> Lines(const RunOutcome& outcome) {
  std::vector<std::string> lines;
  for (const TraceRecord& record : outcome.trace) lines.push_back(Line(record));
  return lines;
}

// The paper's loop with k blocks on the table: look_down always says done;
// put_block succeeds k times, then finds nothing. Each block costs two
// transitions (look_down, put_block.success); the last round costs three
// (look_down, put_block.not_found, the success terminal `done`), so a run
// takes exactly 2k + 3 transitions. The start is the initial state, not a
// transition.
TEST(InterpreterTest, PaperLoopTakesTwoTransitionsPerBlockPlusThree) {
  const lang::Program program = testing::PaperLoop();
  const Interpreter interpreter(program);
  ASSERT_EQ(interpreter.program_error(), "");
  for (int k = 0; k <= 5; ++k) {
    SCOPED_TRACE("k = " + std::to_string(k));
    ScriptedWorld world;
    world.AddOutputs("main/look_down", std::vector<std::string>(k + 1, "done"));
    std::vector<std::string> puts(k, "success");
    puts.push_back("not_found");
    world.AddOutputs("main/put_block", puts);

    const RunOutcome outcome = interpreter.Run(world);
    EXPECT_EQ(outcome.status, RunStatus::kOk);
    EXPECT_EQ(outcome.result, RunResult::kSuccess);
    EXPECT_EQ(outcome.error, "");
    EXPECT_EQ(outcome.transitions, 2 * k + 3);
    ASSERT_EQ(outcome.trace.size(), static_cast<size_t>(2 * k + 3));
    EXPECT_EQ(outcome.final_depth, 0);
    EXPECT_EQ(world.Remaining("main/look_down"), 0u);
    EXPECT_EQ(world.Remaining("main/put_block"), 0u);

    std::map<std::string, int> edges = {{"main/look_down.done", k + 1}, {"main/put_block.not_found", 1}};
    std::map<std::string, int> outcomes = {{"look_at.done", k + 1}, {"manipulate.not_found", 1}};
    if (k > 0) {
      edges["main/put_block.success"] = k;
      outcomes["manipulate.success"] = k;
    }
    EXPECT_EQ(outcome.edges, edges);
    EXPECT_EQ(outcome.outcomes, outcomes);

    const TraceRecord& last = outcome.trace.back();
    EXPECT_EQ(Line(last),
              std::to_string(2 * k + 3) + " main/done success out=success edge=- next=-/- depth=1->0");
    for (int i = 0; i < 2 * k + 3; ++i) EXPECT_EQ(outcome.trace[i].step, i + 1);
  }
}

TEST(InterpreterTest, PaperLoopTraceFollowsTheEdges) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.AddOutputs("main/look_down", {"done", "done"});
  world.AddOutputs("main/put_block", {"success", "unreachable"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kOk);
  EXPECT_EQ(outcome.result, RunResult::kFailure);
  EXPECT_THAT(
      Lines(outcome),
      ElementsAre("1 main/look_down look_at out=done edge=main/look_down.done next=main/put_block depth=1->1",
                  "2 main/put_block manipulate out=success edge=main/put_block.success "
                  "next=main/look_down depth=1->1",
                  "3 main/look_down look_at out=done edge=main/look_down.done next=main/put_block depth=1->1",
                  "4 main/put_block manipulate out=unreachable edge=main/put_block.unreachable "
                  "next=main/stuck depth=1->1",
                  "5 main/stuck failure out=failure edge=- next=-/- depth=1->0"));
  EXPECT_EQ(outcome.trace[0].params, (nlohmann::json{{"pan", 0.0}, {"tilt", 0.9}}));
  EXPECT_EQ(outcome.trace[1].params, (nlohmann::json{{"action", "block_to_box"}}));
  EXPECT_EQ(outcome.trace[4].params, nlohmann::json::object());
  EXPECT_THAT(outcome.outcomes, ElementsAre(Pair("look_at.done", 2), Pair("manipulate.success", 1),
                                            Pair("manipulate.unreachable", 1)));
}

// main calls a, a calls b: two nested calls.
lang::Program NestedCalls() {
  return MakeProgram({
      MakeGraph("main", "c1", {Call("c1", "a", "ok", "bad"), SuccessNode("ok"), FailureNode("bad")}),
      MakeGraph("a", "la",
                {LookAt("la", 0.5, 0.2, "c2"), Call("c2", "b", "a_ok", "a_bad"), SuccessNode("a_ok"),
                 FailureNode("a_bad")}),
      MakeGraph("b", "nb",
                {Navigate("nb", "table", "b_ok", "b_fail"), SuccessNode("b_ok"), FailureNode("b_fail")}),
  });
}

TEST(InterpreterTest, NestedCallsPushAndPopFrames) {
  const lang::Program program = NestedCalls();
  ScriptedWorld world;
  world.AddOutputs("a/la", {"done"});
  world.AddOutputs("b/nb", {"success"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kOk);
  EXPECT_EQ(outcome.result, RunResult::kSuccess);
  EXPECT_EQ(outcome.final_depth, 0);
  EXPECT_THAT(Lines(outcome),
              ElementsAre("1 main/c1 call out=- edge=- next=a/la depth=1->2",
                          "2 a/la look_at out=done edge=a/la.done next=a/c2 depth=2->2",
                          "3 a/c2 call out=- edge=- next=b/nb depth=2->3",
                          "4 b/nb navigate out=success edge=b/nb.success next=b/b_ok depth=3->3",
                          "5 b/b_ok success out=success edge=a/c2.success next=a/a_ok depth=3->2",
                          "6 a/a_ok success out=success edge=main/c1.success next=main/ok depth=2->1",
                          "7 main/ok success out=success edge=- next=-/- depth=1->0"));
  EXPECT_EQ(outcome.trace[0].params, (nlohmann::json{{"call", "a"}, {"graph", "a"}}));
  EXPECT_EQ(outcome.trace[3].params, (nlohmann::json{{"to", "table"}}));
  EXPECT_THAT(outcome.edges, ElementsAre(Pair("a/c2.success", 1), Pair("a/la.done", 1),
                                         Pair("b/nb.success", 1), Pair("main/c1.success", 1)));
  EXPECT_THAT(outcome.outcomes,
              ElementsAre(Pair("call.success", 2), Pair("look_at.done", 1), Pair("navigate.success", 1)));
}

TEST(InterpreterTest, FailingCalleeContinuesAtTheFailureOutput) {
  const lang::Program program = NestedCalls();
  ScriptedWorld world;
  world.AddOutputs("a/la", {"done"});
  world.AddOutputs("b/nb", {"failure"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kOk);
  EXPECT_EQ(outcome.result, RunResult::kFailure);
  EXPECT_THAT(Lines(outcome),
              ElementsAre("1 main/c1 call out=- edge=- next=a/la depth=1->2",
                          "2 a/la look_at out=done edge=a/la.done next=a/c2 depth=2->2",
                          "3 a/c2 call out=- edge=- next=b/nb depth=2->3",
                          "4 b/nb navigate out=failure edge=b/nb.failure next=b/b_fail depth=3->3",
                          "5 b/b_fail failure out=failure edge=a/c2.failure next=a/a_bad depth=3->2",
                          "6 a/a_bad failure out=failure edge=main/c1.failure next=main/bad depth=2->1",
                          "7 main/bad failure out=failure edge=- next=-/- depth=1->0"));
  EXPECT_THAT(outcome.outcomes,
              ElementsAre(Pair("call.failure", 2), Pair("look_at.done", 1), Pair("navigate.failure", 1)));
}

TEST(InterpreterTest, CalleeFailureCanBeRecoveredByTheCaller) {
  // The caller routes the callee's failure to a retry, then succeeds.
  const lang::Program program = MakeProgram({
      MakeGraph("main", "try",
                {Call("try", "grab", "ok", "try_again"), Call("try_again", "grab", "ok", "bad"),
                 SuccessNode("ok"), FailureNode("bad")}),
      MakeGraph("grab", "m",
                {Manipulate("m", "pick", "g_ok", "g_bad", "g_bad", "g_bad"), SuccessNode("g_ok"),
                 FailureNode("g_bad")}),
  });
  ScriptedWorld world;
  world.AddOutputs("grab/m", {"not_found", "success"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.result, RunResult::kSuccess);
  EXPECT_EQ(outcome.transitions, 7);
  EXPECT_THAT(outcome.edges, ElementsAre(Pair("grab/m.not_found", 1), Pair("grab/m.success", 1),
                                         Pair("main/try.failure", 1), Pair("main/try_again.success", 1)));
}

TEST(InterpreterTest, RecursionStopsAtTheDepthLimitNamingTheCall) {
  const lang::Program program = MakeProgram({MakeGraph(
      "main", "again", {Call("again", "main", "ok", "bad"), SuccessNode("ok"), FailureNode("bad")})});
  ScriptedWorld world;
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(outcome.result, RunResult::kNone);
  EXPECT_EQ(outcome.error, "recursive call main/again -> 'main' exceeds the call depth limit of 64");
  // 64 calls succeed (depth 1 -> 65); the 65th is the step that fails.
  EXPECT_EQ(outcome.transitions, 65);
  ASSERT_EQ(outcome.trace.size(), 65u);
  EXPECT_EQ(Line(outcome.trace[63]), "64 main/again call out=- edge=- next=main/again depth=64->65");
  EXPECT_EQ(Line(outcome.trace[64]), "65 main/again call out=- edge=- next=-/- depth=65->65");
  EXPECT_EQ(outcome.final_depth, 65);
  EXPECT_TRUE(outcome.edges.empty());
}

TEST(InterpreterTest, MutualRecursionIsNamedRecursive) {
  const lang::Program program = MakeProgram({
      MakeGraph("main", "to_a", {Call("to_a", "a", "ok", "ok"), SuccessNode("ok")}),
      MakeGraph("a", "to_b", {Call("to_b", "b", "ok", "ok"), SuccessNode("ok")}),
      MakeGraph("b", "to_a", {Call("to_a", "a", "ok", "ok"), SuccessNode("ok")}),
  });
  ScriptedWorld world;
  RunOptions options;
  options.limits.max_call_depth = 5;
  const RunOutcome outcome = Interpreter(program).Run(world, options);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  // main->a (1), a->b (2), b->a (3), a->b (4), b->a (5), then a->b fails.
  EXPECT_EQ(outcome.transitions, 6);
  EXPECT_EQ(outcome.error, "recursive call a/to_b -> 'b' exceeds the call depth limit of 5");
}

TEST(InterpreterTest, DeepNestingWithoutRecursionIsNamedNested) {
  const lang::Program program = NestedCalls();
  ScriptedWorld world;
  world.AddOutputs("a/la", {"done"});
  RunOptions options;
  options.limits.max_call_depth = 1;
  const RunOutcome outcome = Interpreter(program).Run(world, options);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(outcome.error, "nested call a/c2 -> 'b' exceeds the call depth limit of 1");
  EXPECT_EQ(outcome.transitions, 3);
}

lang::Program LookAround() {
  return MakeProgram({MakeGraph(
      "main", "left",
      {LookAt("left", 1.0, 0.3, "right"), LookAt("right", -1.0, 0.3, "left"), SuccessNode("never")})});
}

TEST(InterpreterTest, EndlessLoopRunsOutOfTransitions) {
  const lang::Program program = LookAround();
  int executions = 0;
  FunctionWorld world([&](const lang::Graph&, const lang::Node&) {
    ++executions;
    return OperationResult::Output("done");
  });
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kTimeout);
  EXPECT_EQ(outcome.result, RunResult::kNone);
  EXPECT_EQ(outcome.transitions, 1000);
  EXPECT_EQ(executions, 1000);
  EXPECT_EQ(outcome.trace.size(), 1000u);
  EXPECT_EQ(outcome.error, "transition budget of 1000 spent before main/left");
  EXPECT_THAT(outcome.edges, ElementsAre(Pair("main/left.done", 500), Pair("main/right.done", 500)));

  RunOptions options;
  options.limits.max_transitions = 7;
  const RunOutcome short_run = Interpreter(program).Run(world, options);
  EXPECT_EQ(short_run.status, RunStatus::kTimeout);
  EXPECT_EQ(short_run.transitions, 7);
  EXPECT_EQ(short_run.error, "transition budget of 7 spent before main/right");
}

TEST(InterpreterTest, BudgetIsExactlyTheNumberOfTransitionsAllowed) {
  // With two blocks the run needs 2 * 2 + 3 = 7 transitions.
  const lang::Program program = testing::PaperLoop();
  const Interpreter interpreter(program);
  for (int budget : {6, 7}) {
    ScriptedWorld world;
    world.AddOutputs("main/look_down", {"done", "done", "done"});
    world.AddOutputs("main/put_block", {"success", "success", "not_found"});
    RunOptions options;
    options.limits.max_transitions = budget;
    const RunOutcome outcome = interpreter.Run(world, options);
    EXPECT_EQ(outcome.status, budget == 7 ? RunStatus::kOk : RunStatus::kTimeout) << budget;
    EXPECT_EQ(outcome.transitions, budget);
  }
}

TEST(InterpreterTest, WorldEndsTheRunWhenSimulatedTimeRunsOut) {
  const lang::Program program = testing::PaperLoop();
  ClockWorld world;
  world.AddOutputs("main/look_down", {"done", "done"});
  world.Add("main/put_block", OperationResult::Output("success", {{"perceived", 3}}));
  world.Add(
      "main/put_block",
      OperationResult::End(RunStatus::kTimeout, "simulated-time budget of 600 s spent", {{"check", "time"}}));
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kTimeout);
  EXPECT_EQ(outcome.result, RunResult::kNone);
  EXPECT_EQ(outcome.error, "simulated-time budget of 600 s spent");
  EXPECT_EQ(outcome.transitions, 4);
  ASSERT_EQ(outcome.trace.size(), 4u);
  EXPECT_EQ(Line(outcome.trace[3]), "4 main/put_block manipulate out=- edge=- next=-/- depth=1->1");
  EXPECT_EQ(outcome.trace[3].details, (nlohmann::json{{"check", "time"}}));
  EXPECT_EQ(outcome.trace[1].details, (nlohmann::json{{"perceived", 3}}));
  // The clock is read before and after each step.
  EXPECT_EQ(outcome.trace[0].sim_start, 0.0);
  EXPECT_EQ(outcome.trace[0].sim_end, 2.5);
  EXPECT_EQ(outcome.trace[3].sim_start, 7.5);
  EXPECT_EQ(outcome.trace[3].sim_end, 10.0);
  // The step that ended the run took no edge.
  EXPECT_THAT(outcome.edges, ElementsAre(Pair("main/look_down.done", 2), Pair("main/put_block.success", 1)));
}

TEST(InterpreterTest, WorldReportsUnstablePhysics) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.Add("main/look_down",
            OperationResult::End(RunStatus::kSimError, "MuJoCo warning: bad acceleration at step 1200"));
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kSimError);
  EXPECT_EQ(outcome.result, RunResult::kNone);
  EXPECT_EQ(outcome.error, "MuJoCo warning: bad acceleration at step 1200");
  EXPECT_EQ(outcome.transitions, 1);
  EXPECT_TRUE(outcome.edges.empty());
}

TEST(InterpreterTest, UnknownOutputNameIsAnErrorNamingTheNode) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.AddOutputs("main/look_down", {"done"});
  world.Add("main/put_block", OperationResult::Output("dropped", {{"why", "test"}}));
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(
      outcome.error,
      "main/put_block (manipulate) has no output 'dropped' (its outputs: success, not_found, unreachable, "
      "failure)");
  EXPECT_EQ(outcome.transitions, 2);
  EXPECT_EQ(Line(outcome.trace[1]), "2 main/put_block manipulate out=- edge=- next=-/- depth=1->1");
  EXPECT_EQ(outcome.trace[1].details, (nlohmann::json{{"why", "test"}}));
}

TEST(InterpreterTest, ExhaustedScriptEndsTheRunWithAnError) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.AddOutputs("main/look_down", {"done"});
  world.AddOutputs("main/put_block", {"success"});
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(outcome.error, "the script has no outcome left for main/look_down");
  EXPECT_EQ(outcome.transitions, 3);
}

TEST(InterpreterTest, ThrowingWorldBecomesAnError) {
  const lang::Program program = testing::PaperLoop();
  FunctionWorld world([](const lang::Graph&, const lang::Node&) -> OperationResult {
    throw std::runtime_error("camera lost");
  });
  const RunOutcome outcome = Interpreter(program).Run(world);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(outcome.error, "the world failed at main/look_down: camera lost");
  EXPECT_EQ(outcome.transitions, 1);
}

TEST(InterpreterTest, ObserverSeesEveryTransitionInOrder) {
  const lang::Program program = NestedCalls();
  ScriptedWorld world;
  world.AddOutputs("a/la", {"done"});
  world.AddOutputs("b/nb", {"success"});
  std::vector<std::string> seen;
  RunOptions options;
  options.keep_trace = false;
  options.observer = [&](const TraceRecord& record) { seen.push_back(Line(record)); };
  const RunOutcome outcome = Interpreter(program).Run(world, options);
  EXPECT_EQ(outcome.status, RunStatus::kOk);
  EXPECT_TRUE(outcome.trace.empty());
  ASSERT_EQ(seen.size(), 7u);
  EXPECT_EQ(seen[2], "3 a/c2 call out=- edge=- next=b/nb depth=2->3");
  EXPECT_EQ(seen[6], "7 main/ok success out=success edge=- next=-/- depth=1->0");
  // Counters do not depend on recording.
  EXPECT_EQ(outcome.edges.size(), 4u);
}

TEST(InterpreterTest, ObserverFailureEndsTheRun) {
  const lang::Program program = testing::PaperLoop();
  ScriptedWorld world;
  world.AddOutputs("main/look_down", {"done"});
  world.AddOutputs("main/put_block", {"success"});
  RunOptions options;
  options.observer = [](const TraceRecord& record) {
    if (record.step == 2) throw std::runtime_error("disk full");
  };
  const RunOutcome outcome = Interpreter(program).Run(world, options);
  EXPECT_EQ(outcome.status, RunStatus::kError);
  EXPECT_EQ(outcome.error, "the transition observer failed at step 2: disk full");
  EXPECT_EQ(outcome.transitions, 2);
}

TEST(InterpreterTest, OneInterpreterRunsManyTimesIndependently) {
  const lang::Program program = testing::PaperLoop();
  const Interpreter interpreter(program);
  for (int run = 0; run < 3; ++run) {
    ScriptedWorld world;
    world.AddOutputs("main/look_down", {"done"});
    world.AddOutputs("main/put_block", {"not_found"});
    const RunOutcome outcome = interpreter.Run(world);
    EXPECT_EQ(outcome.transitions, 3);
    EXPECT_THAT(outcome.edges,
                ElementsAre(Pair("main/look_down.done", 1), Pair("main/put_block.not_found", 1)));
  }
}

TEST(InterpreterTest, MalformedProgramsAreReportedNotRun) {
  struct Case {
    lang::Program program;
    std::string error;
  };
  std::vector<Case> cases;
  cases.push_back({MakeProgram({MakeGraph("main", "x", {LookAt("x", 0, 0, "y"), SuccessNode("y")})}, "other"),
                   "program 'test' has no main graph 'other'"});
  cases.push_back({MakeProgram({MakeGraph("main", "nowhere", {LookAt("x", 0, 0, "y"), SuccessNode("y")})}),
                   "graph 'main' starts at unknown node 'nowhere'"});
  cases.push_back({MakeProgram({MakeGraph("main", "x", {LookAt("x", 0, 0, "gone"), SuccessNode("y")})}),
                   "main/x.done leads to unknown node 'gone'"});
  cases.push_back({MakeProgram({MakeGraph("main", "c", {Call("c", "ghost", "y", "y"), SuccessNode("y")})}),
                   "main/c calls unknown graph 'ghost'"});
  lang::Node partial = Navigate("n", "table", "y", "y");
  partial.edges.pop_back();
  cases.push_back({MakeProgram({MakeGraph("main", "n", {partial, SuccessNode("y")})}),
                   "main/n (navigate) has no edge for output 'failure'"});
  for (const Case& c : cases) {
    const Interpreter interpreter(c.program);
    EXPECT_EQ(interpreter.program_error(), c.error);
    ScriptedWorld world;
    const RunOutcome outcome = interpreter.Run(world);
    EXPECT_EQ(outcome.status, RunStatus::kError);
    EXPECT_EQ(outcome.error, "malformed program: " + c.error);
    EXPECT_EQ(outcome.transitions, 0);
  }
}

}  // namespace
}  // namespace roboflow::interpreter
