// Properties of the interpreter over many random valid programs run against
// random outcomes: it always terminates within the budget, every transition
// follows an edge of the program or is a call or a return, and an ok run ends
// with an empty stack. The validator accepts every generated program as
// written by authoring::WriteProgramYaml, and loads it back unchanged.

#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../authoring/program_compare.h"
#include "random_program.h"
#include "roboflow/authoring/yaml_writer.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/lang/parser.h"

namespace roboflow::interpreter {
namespace {

constexpr int kPrograms = 1200;

// Chooses every output uniformly from a seeded generator.
class RandomWorld : public World {
 public:
  explicit RandomWorld(uint64_t seed) : rng_(seed) {}
  OperationResult Execute(const lang::Graph&, const lang::Node& node) override {
    const auto outputs = lang::OutputsOf(node.kind);
    const size_t pick = std::uniform_int_distribution<size_t>(0, outputs.size() - 1)(rng_);
    return OperationResult::Output(std::string(outputs[pick]));
  }

 private:
  std::mt19937_64 rng_;
};

// Replays the trace on the program with a stack of its own and checks each
// step against the semantics of language.md §4.
void CheckTrace(const lang::Program& program, const RunOutcome& outcome) {
  ASSERT_EQ(outcome.trace.size(), static_cast<size_t>(outcome.transitions));
  ASSERT_FALSE(outcome.trace.empty());
  std::vector<const lang::Node*> stack;  // the call nodes of the frames above main
  std::vector<const lang::Graph*> graphs = {&program.main()};
  std::map<std::string, int> edges;
  const lang::Graph* graph = &program.main();
  std::string node_name = graph->start;
  for (size_t i = 0; i < outcome.trace.size(); ++i) {
    const TraceRecord& r = outcome.trace[i];
    SCOPED_TRACE("step " + std::to_string(r.step) + " " + r.graph + "/" + r.node);
    ASSERT_EQ(r.step, static_cast<int>(i) + 1);
    ASSERT_EQ(r.graph, graph->name);
    ASSERT_EQ(r.node, node_name);
    ASSERT_EQ(r.depth, static_cast<int>(stack.size()) + 1);
    const lang::Node* node = graph->FindNode(r.node);
    ASSERT_NE(node, nullptr);
    ASSERT_EQ(r.kind, node->kind);
    const bool last = i + 1 == outcome.trace.size();

    if (lang::IsTerminal(node->kind)) {
      const std::string result = node->kind == lang::NodeKind::kSuccess ? "success" : "failure";
      ASSERT_EQ(r.output, result);
      if (stack.empty()) {
        // Only the main graph's terminal ends the program.
        ASSERT_TRUE(last);
        ASSERT_EQ(r.next_depth, 0);
        ASSERT_FALSE(r.next_node.has_value());
        ASSERT_FALSE(r.edge.has_value());
        EXPECT_EQ(outcome.status, RunStatus::kOk);
        EXPECT_EQ(outcome.result, result == "success" ? RunResult::kSuccess : RunResult::kFailure);
        EXPECT_EQ(outcome.final_depth, 0);
        continue;
      }
      const lang::Node* call = stack.back();
      stack.pop_back();
      graphs.pop_back();
      graph = graphs.back();
      const lang::Edge* edge = call->FindEdge(result);
      ASSERT_NE(edge, nullptr);
      ASSERT_EQ(r.edge, graph->name + "/" + call->name + "." + result);
      ++edges[*r.edge];
      node_name = edge->target;
    } else if (node->kind == lang::NodeKind::kCall) {
      const auto& params = std::get<lang::CallParams>(node->params);
      ASSERT_FALSE(r.output.has_value());
      ASSERT_FALSE(r.edge.has_value());
      stack.push_back(node);
      graph = program.FindGraph(params.graph);
      ASSERT_NE(graph, nullptr);
      graphs.push_back(graph);
      node_name = graph->start;
    } else {
      ASSERT_TRUE(r.output.has_value());
      const lang::Edge* edge = node->FindEdge(*r.output);
      ASSERT_NE(edge, nullptr) << "output " << *r.output;
      ASSERT_EQ(r.edge, graph->name + "/" + node->name + "." + *r.output);
      ++edges[*r.edge];
      node_name = edge->target;
    }
    ASSERT_EQ(r.next_graph, graph->name);
    ASSERT_EQ(r.next_node, node_name);
    ASSERT_EQ(r.next_depth, static_cast<int>(stack.size()) + 1);
    if (last) {
      // The run did not end at a terminal: only the budget may stop it.
      EXPECT_EQ(outcome.status, RunStatus::kTimeout);
      EXPECT_EQ(outcome.transitions, 1000);
      EXPECT_EQ(outcome.error, "transition budget of 1000 spent before " + graph->name + "/" + node_name);
      EXPECT_EQ(outcome.final_depth, static_cast<int>(stack.size()) + 1);
    }
  }
  EXPECT_EQ(outcome.edges, edges);
}

TEST(InterpreterPropertyTest, RandomProgramsTerminateAndFollowTheirEdges) {
  const std::filesystem::path root = "/virtual/programs";
  const std::filesystem::path actions = root / "actions";
  std::map<std::string, std::string> files;
  for (const char* action : testing::RandomProgramGenerator::kActions) {
    files[(actions / (std::string(action) + ".action.yaml")).string()] =
        "roboflow_action: 1\nname: " + std::string(action) +
        "\narm: right\nlandmarks:\n  block: {dims: [0.05, 0.05, 0.05]}\nsteps:\n"
        "  - {frame: block, position: [0, 0, 0.1], orientation: [1, 0, 0, 0], gripper: open}\n";
  }
  lang::LoadOptions load;
  load.read_file = [&files](const std::filesystem::path& file) -> lang::FileText {
    auto it = files.find(file.string());
    if (it == files.end()) return {std::nullopt, "no such file"};
    return {it->second, {}};
  };

  testing::RandomProgramGenerator generator(20150526, actions);
  std::map<RunStatus, int> statuses;
  int with_calls = 0;
  for (int i = 0; i < kPrograms; ++i) {
    SCOPED_TRACE("program " + std::to_string(i));
    const std::filesystem::path file = root / ("random_" + std::to_string(i) + ".flow.yaml");
    const lang::Program program = generator.Make("random_" + std::to_string(i), file);
    with_calls += program.graphs.size() > 1 ? 1 : 0;

    const Interpreter machine(program);
    ASSERT_EQ(machine.program_error(), "");
    RandomWorld world(static_cast<uint64_t>(i) * 7919u + 1u);
    const RunOutcome outcome = machine.Run(world);
    ASSERT_TRUE(outcome.status == RunStatus::kOk || outcome.status == RunStatus::kTimeout)
        << RunStatusName(outcome.status) << ": " << outcome.error;
    ASSERT_LE(outcome.transitions, 1000);
    ++statuses[outcome.status];
    CheckTrace(program, outcome);
    if (::testing::Test::HasFatalFailure()) return;

    // What the writer makes of it is a valid file meaning the same program.
    const authoring::WrittenProgram written = authoring::WriteProgramYaml(program);
    ASSERT_TRUE(written.ok()) << written.error;
    const lang::LoadResult loaded = lang::ParseProgram(written.text, file, load);
    ASSERT_EQ(loaded.diagnostics.error_count(), 0) << loaded.diagnostics.FormatAll() << written.text;
    ASSERT_TRUE(loaded.program.has_value());
    testing::ExpectSamePrograms(program, *loaded.program);
    if (::testing::Test::HasFailure()) return;
  }
  // The generator exercises both endings and calls (guards against a
  // degenerate generator passing vacuously).
  EXPECT_GT(statuses[RunStatus::kOk], kPrograms / 2);
  EXPECT_GT(statuses[RunStatus::kTimeout], 0);
  EXPECT_GT(with_calls, kPrograms / 2);
}

}  // namespace
}  // namespace roboflow::interpreter
