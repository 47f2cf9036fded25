#include "roboflow/authoring/default_program.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/interpreter/interpreter.h"
#include "roboflow/interpreter/scripted_world.h"

namespace roboflow::authoring {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

ProcedureInstance LookAtStep(double pan, double tilt, std::string name = "") {
  return {lang::NodeKind::kLookAt, lang::LookAtParams{pan, tilt}, std::move(name), {"demo.yaml", 4, 5}};
}
ProcedureInstance ManipulateStep(std::string action, std::string name = "") {
  lang::ManipulateParams params;
  params.action = std::move(action);
  return {lang::NodeKind::kManipulate, params, std::move(name), {"demo.yaml", 5, 5}};
}
ProcedureInstance NavigateStep(std::string to, std::string name = "") {
  lang::NavigateParams params;
  params.location = std::move(to);
  return {lang::NodeKind::kNavigate, params, std::move(name), {"demo.yaml", 6, 5}};
}
ProcedureInstance CallStep(std::string target, std::string name = "") {
  return {
      lang::NodeKind::kCall, lang::CallParams{std::move(target), ""}, std::move(name), {"demo.yaml", 7, 5}};
}

// "name: output->target ..." for one node, edges in canonical order.
std::string Wiring(const lang::Node& node) {
  std::string text = node.name + " " + std::string(lang::NodeKindName(node.kind)) + ":";
  for (const lang::Edge& edge : node.edges) text += " " + edge.output + "->" + edge.target;
  return text;
}

std::vector<std::string> Wirings(const lang::Graph& graph) {
  std::vector<std::string> wirings;
  for (const lang::Node& node : graph.nodes) wirings.push_back(Wiring(node));
  return wirings;
}

// An already loaded program file "open_drawer" with a helper graph.
lang::Program OpenDrawer() {
  lang::Program program;
  program.name = "open_drawer";
  program.file = "/lib/drawer/open_drawer.flow.yaml";
  program.main_graph = "main";
  auto graph = [](std::string name, std::vector<lang::Node> nodes) {
    lang::Graph g;
    g.name = g.local_name = std::move(name);
    g.file_name = "open_drawer";
    g.file = "/lib/drawer/open_drawer.flow.yaml";
    g.start = nodes.front().name;
    g.nodes = std::move(nodes);
    return g;
  };
  lang::Node pull;
  pull.name = "pull";
  pull.kind = lang::NodeKind::kCall;
  pull.params = lang::CallParams{"pull_handle", "pull_handle"};
  pull.edges = {{"success", "opened", {}}, {"failure", "stuck", {}}};
  lang::Node opened;
  opened.name = "opened";
  opened.kind = lang::NodeKind::kSuccess;
  lang::Node stuck;
  stuck.name = "stuck";
  stuck.kind = lang::NodeKind::kFailure;
  lang::Node grab;
  grab.name = "grab";
  grab.kind = lang::NodeKind::kManipulate;
  grab.params = lang::ManipulateParams{"pull", "/lib/drawer/actions/pull.action.yaml", std::nullopt};
  grab.edges = {{"success", "opened", {}},
                {"not_found", "stuck", {}},
                {"unreachable", "stuck", {}},
                {"failure", "stuck", {}}};
  program.graphs.push_back(graph("main", {pull, opened, stuck}));
  program.graphs.push_back(graph("pull_handle", {grab, opened, stuck}));
  return program;
}

DemoProgram BlocksDemo() {
  DemoProgram demo;
  demo.name = "blocks_in_box";
  demo.description = "Recorded from blocks_in_box.demo.yaml";
  demo.file = "/work/out/blocks_in_box.flow.yaml";
  demo.location = {"demo.yaml", 1, 1};
  demo.steps = {LookAtStep(0.0, 0.9), ManipulateStep("block_to_box"), NavigateStep("trash"),
                CallStep("open_drawer")};
  demo.imports.push_back({"../lib/open_drawer.flow.yaml", OpenDrawer()});
  return demo;
}

TEST(DefaultProgramTest, LinearProgramOfTheSpecDemonstration) {
  const DefaultProgramResult result = BuildDefaultProgram(BlocksDemo());
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.diagnostics.diagnostics().size(), 0u);
  const lang::Program& program = *result.program;
  EXPECT_EQ(program.name, "blocks_in_box");
  EXPECT_EQ(program.description, "Recorded from blocks_in_box.demo.yaml");
  EXPECT_EQ(program.main_graph, "main");
  const lang::Graph& main = program.main();
  EXPECT_EQ(main.start, "step_1");
  EXPECT_THAT(Wirings(main),
              ElementsAre("step_1 look_at: done->step_2",
                          "step_2 manipulate: success->step_3 not_found->failed "
                          "unreachable->failed failure->failed",
                          "step_3 navigate: success->step_4 failure->failed",
                          "step_4 call: success->done failure->failed", "done success:", "failed failure:"));
  const auto& manipulate = std::get<lang::ManipulateParams>(main.nodes[1].params);
  EXPECT_EQ(manipulate.action_file, "/work/out/actions/block_to_box.action.yaml");
  const auto& call = std::get<lang::CallParams>(main.nodes[3].params);
  EXPECT_EQ(call.target, "open_drawer");
  EXPECT_EQ(call.graph, "open_drawer.main");
  EXPECT_EQ(main.nodes[0].location.line, 4);

  // The import's graphs are merged under qualified names with calls renamed.
  ASSERT_EQ(program.graphs.size(), 3u);
  EXPECT_EQ(program.graphs[1].name, "open_drawer.main");
  EXPECT_EQ(program.graphs[1].local_name, "main");
  EXPECT_EQ(program.graphs[1].file, "/work/lib/open_drawer.flow.yaml");
  EXPECT_EQ(program.graphs[2].name, "open_drawer.pull_handle");
  EXPECT_EQ(std::get<lang::CallParams>(program.graphs[1].nodes[0].params).graph, "open_drawer.pull_handle");
  EXPECT_THAT(program.imported_files, ElementsAre("/work/lib/open_drawer.flow.yaml"));
}

TEST(DefaultProgramTest, DefaultProgramRunsStepByStep) {
  const DefaultProgramResult result = BuildDefaultProgram(BlocksDemo());
  ASSERT_TRUE(result.program.has_value());
  const interpreter::Interpreter machine(*result.program);
  ASSERT_EQ(machine.program_error(), "");

  interpreter::ScriptedWorld world;
  world.AddOutputs("main/step_1", {"done"});
  world.AddOutputs("main/step_2", {"success"});
  world.AddOutputs("main/step_3", {"success"});
  world.AddOutputs("open_drawer.pull_handle/grab", {"success"});
  const interpreter::RunOutcome success = machine.Run(world);
  EXPECT_EQ(success.status, interpreter::RunStatus::kOk);
  EXPECT_EQ(success.result, interpreter::RunResult::kSuccess);
  // 3 operations, 2 calls, grab, 3 terminals (two returns and `done`).
  EXPECT_EQ(success.transitions, 9);

  interpreter::ScriptedWorld failing;
  failing.AddOutputs("main/step_1", {"done"});
  failing.AddOutputs("main/step_2", {"unreachable"});
  const interpreter::RunOutcome failure = machine.Run(failing);
  EXPECT_EQ(failure.result, interpreter::RunResult::kFailure);
  EXPECT_EQ(failure.transitions, 3);
  EXPECT_EQ(failure.trace.back().node, "failed");
}

TEST(DefaultProgramTest, NamedStepsAndTerminalNamesThatAreTaken) {
  DemoProgram demo;
  demo.name = "named";
  demo.file = "named.flow.yaml";
  demo.steps = {LookAtStep(0.1, 0.2, "done"), ManipulateStep("pick", "failed"), NavigateStep("home")};
  const DefaultProgramResult result = BuildDefaultProgram(demo);
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_THAT(Wirings(result.program->main()),
              ElementsAre("done look_at: done->failed",
                          "failed manipulate: success->step_3 not_found->failed_2 "
                          "unreachable->failed_2 failure->failed_2",
                          "step_3 navigate: success->done_2 failure->failed_2",
                          "done_2 success:", "failed_2 failure:"));
  EXPECT_EQ(std::get<lang::ManipulateParams>(result.program->main().nodes[1].params).action_file,
            "actions/pick.action.yaml");
}

TEST(DefaultProgramTest, OnlyLookAtStepsNeedNoFailureTerminal) {
  DemoProgram demo;
  demo.name = "look_around";
  demo.steps = {LookAtStep(1.0, 0.3), LookAtStep(-1.0, 0.3)};
  const DefaultProgramResult result = BuildDefaultProgram(demo);
  ASSERT_TRUE(result.program.has_value());
  // A failure terminal nothing leads to would break rule R5-inputs.
  EXPECT_THAT(Wirings(result.program->main()),
              ElementsAre("step_1 look_at: done->step_2", "step_2 look_at: done->done", "done success:"));
}

TEST(DefaultProgramTest, BadDemonstrationsAreReportedWithTheirLocation) {
  DemoProgram demo;
  demo.name = "Bad";
  demo.location = {"bad.demo.yaml", 1, 1};
  const DefaultProgramResult empty = BuildDefaultProgram(demo);
  EXPECT_FALSE(empty.program.has_value());
  EXPECT_EQ(
      empty.diagnostics.FormatAll(),
      "bad.demo.yaml:1:1: error[demo]: program name 'Bad' must match [a-z][a-z0-9_]* (and not be a YAML "
      "1.1 boolean)\n"
      "bad.demo.yaml:1:1: error[demo]: a demonstration must show at least one procedure to make a program\n");

  demo.name = "bad";
  ProcedureInstance wrong = NavigateStep("x");
  wrong.kind = lang::NodeKind::kLookAt;
  ProcedureInstance terminal{lang::NodeKind::kSuccess, lang::TerminalParams{}, "", {"bad.demo.yaml", 9, 3}};
  demo.steps = {LookAtStep(0, 0, "step_2"),
                LookAtStep(0, 0),
                LookAtStep(0, 0, "yes"),
                ManipulateStep("Pick Up"),
                CallStep("nowhere"),
                wrong,
                terminal};
  const DefaultProgramResult bad = BuildDefaultProgram(demo);
  EXPECT_FALSE(bad.program.has_value());
  EXPECT_EQ(
      bad.diagnostics.FormatAll(),
      "demo.yaml:4:5: error[demo]: steps 1 and 2 are both named 'step_2'\n"
      "demo.yaml:4:5: error[demo]: step 3 is named 'yes'; node names must match [a-z][a-z0-9_]* (and not be "
      "a YAML 1.1 boolean)\n"
      "demo.yaml:5:5: error[action]: step 4 (step_4) names action 'Pick Up'; action names must match "
      "[a-z][a-z0-9_]*\n"
      "demo.yaml:7:5: error[call]: call target 'nowhere' names no imported program (imports: none)\n"
      "demo.yaml:6:5: error[demo]: step 6 (step_6) is a look_at but carries the parameters of another kind\n"
      "bad.demo.yaml:9:3: error[demo]: step 7 (step_7) is a success terminal; a demonstration shows look_at, "
      "navigate, manipulate or call\n");
}

TEST(DefaultProgramTest, CallsNameAnImportedGraph) {
  DemoProgram demo = BlocksDemo();
  demo.steps = {CallStep("open_drawer.pull_handle"), CallStep("open_drawer.missing")};
  const DefaultProgramResult result = BuildDefaultProgram(demo);
  EXPECT_EQ(result.diagnostics.FormatAll(),
            "demo.yaml:7:5: error[call]: imported program 'open_drawer' has no graph 'missing'\n");
  demo.steps.pop_back();
  const DefaultProgramResult ok = BuildDefaultProgram(demo);
  ASSERT_TRUE(ok.program.has_value());
  EXPECT_EQ(std::get<lang::CallParams>(ok.program->main().nodes[0].params).graph, "open_drawer.pull_handle");

  demo.imports.push_back(demo.imports.front());
  const DefaultProgramResult twice = BuildDefaultProgram(demo);
  EXPECT_THAT(twice.diagnostics.FormatAll(),
              HasSubstr("error[import]: two imports are named 'open_drawer' (the second is "
                        "../lib/open_drawer.flow.yaml)"));
}

}  // namespace
}  // namespace roboflow::authoring
