#include "roboflow/lang/parser.h"

#include <gtest/gtest.h>

#include "memory_files.h"

namespace roboflow::lang {
namespace {

using testing::MemoryFiles;

const std::filesystem::path kValidDir = std::filesystem::path(ROBOFLOW_LANG_TEST_DIR) / "valid";

// A program as large as a generated one may get: one graph, a chain of
// 10 000 procedures with a loop back to the start. It loads without a
// diagnostic (bench/parser_bench measures the time: BM_LoadGenerated/1/10000).
TEST(LoadProgramTest, TenThousandNodesLoad) {
  constexpr int kNodes = 10000;
  std::string text = "roboflow: 1\nname: big\nmain: g\ngraphs:\n  g:\n    start: n0\n    nodes:\n";
  for (int n = 0; n < kNodes; ++n) {
    const std::string next = n + 1 < kNodes ? "n" + std::to_string(n + 1) : "ok";
    if (n % 2 == 0) {
      text += "      n" + std::to_string(n) + ": {look_at: {pan: 0.1, tilt: 0.5}, next: " + next + "}\n";
    } else {
      text += "      n" + std::to_string(n) + ": {manipulate: {action: grab}, outputs: {success: " + next +
              ", not_found: n0, unreachable: bad, failure: bad}}\n";
    }
  }
  text += "      ok: success\n      bad: failure\n";
  MemoryFiles files;
  files.Add("big.flow.yaml", text).Add("actions/grab.action.yaml", "roboflow_action: 1\nname: grab\n");
  const LoadResult result = files.Load("big.flow.yaml");
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
  EXPECT_EQ(result.program->main().nodes.size(), static_cast<size_t>(kNodes + 2));
}

// The example of language.md §2, exactly as written there.
TEST(LoadProgramTest, SpecExampleCompiles) {
  const std::filesystem::path file = kValidDir / "blocks_in_box/blocks_in_box.flow.yaml";
  LoadResult result = LoadProgram(file);
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
  const Program& program = *result.program;
  EXPECT_EQ(program.name, "blocks_in_box");
  EXPECT_EQ(program.description, "Put every block on the table into the box.");
  EXPECT_EQ(program.main_graph, "main");
  EXPECT_EQ(program.file, file);
  ASSERT_EQ(program.imported_files.size(), 1u);
  EXPECT_EQ(program.imported_files[0], (kValidDir / "drawer/drawer.flow.yaml").lexically_normal());

  const Graph& main = program.main();
  EXPECT_EQ(main.start, "look_down");
  EXPECT_EQ(main.file_name, "blocks_in_box");
  ASSERT_EQ(main.nodes.size(), 4u);

  const Node& look = main.nodes[0];
  EXPECT_EQ(look.name, "look_down");
  EXPECT_EQ(look.kind, NodeKind::kLookAt);
  EXPECT_EQ(std::get<LookAtParams>(look.params).tilt, 0.9);
  ASSERT_EQ(look.edges.size(), 1u);
  EXPECT_EQ(look.edges[0].output, "done");
  EXPECT_EQ(look.edges[0].target, "put_block");
  EXPECT_EQ(look.location.line, 13);
  EXPECT_EQ(look.edges[0].location.line, 15);
  EXPECT_EQ(look.edges[0].location.column, 15);

  const Node& put = main.nodes[1];
  EXPECT_EQ(put.kind, NodeKind::kManipulate);
  const auto& manipulate = std::get<ManipulateParams>(put.params);
  EXPECT_EQ(manipulate.action, "block_to_box");
  EXPECT_EQ(manipulate.action_file, (kValidDir / "blocks_in_box/actions/block_to_box.action.yaml"));
  EXPECT_FALSE(manipulate.similarity.has_value());
  std::vector<std::string> outputs;
  for (const Edge& edge : put.edges) outputs.push_back(edge.output + "->" + edge.target);
  EXPECT_EQ(outputs, (std::vector<std::string>{"success->look_down", "not_found->done", "unreachable->stuck",
                                               "failure->stuck"}));
  EXPECT_EQ(main.nodes[2].kind, NodeKind::kSuccess);
  EXPECT_EQ(main.nodes[3].kind, NodeKind::kFailure);
  EXPECT_TRUE(main.nodes[3].edges.empty());

  // Imported graphs are qualified with the imported file's name.
  const Graph* drawer = program.FindGraph("drawer.open_and_return");
  ASSERT_NE(drawer, nullptr);
  EXPECT_EQ(drawer->local_name, "open_and_return");
  EXPECT_EQ(drawer->file_name, "drawer");
  const Node* open = drawer->FindNode("open");
  ASSERT_NE(open, nullptr);
  EXPECT_EQ(std::get<CallParams>(open->params).target, "open_drawer");
  EXPECT_EQ(std::get<CallParams>(open->params).graph, "drawer.open_drawer");
  const auto& back = std::get<NavigateParams>(drawer->FindNode("back")->params);
  ASSERT_TRUE(back.pose.has_value());
  EXPECT_FALSE(back.location.has_value());
  const auto& go = std::get<NavigateParams>(drawer->FindNode("go")->params);
  EXPECT_EQ(go.location, "cabinet");
  const Node* pull = program.FindGraph("drawer.open_drawer")->FindNode("pull");
  EXPECT_EQ(std::get<ManipulateParams>(pull->params).similarity, 0.05);
  EXPECT_EQ(std::get<ManipulateParams>(pull->params).action_file,
            kValidDir / "drawer/actions/pull_handle.action.yaml");
}

TEST(LoadProgramTest, CallsResolveToQualifiedGraphs) {
  MemoryFiles files;
  files.Add("lib/tools.flow.yaml", R"(roboflow: 1
name: tools
main: wave
graphs:
  wave:
    start: a
    nodes:
      a: {look_at: {pan: 0.5, tilt: 0.0}, next: b}
      b: {call: rest, outputs: {success: ok, failure: ok}}
      ok: success
  rest:
    start: a
    nodes:
      a: {navigate: {to: home}, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
)");
  files.Add("p.flow.yaml", R"(roboflow: 1
name: p
main: main
imports: [lib/tools.flow.yaml]
graphs:
  main:
    start: one
    nodes:
      one: {call: tools, outputs: {success: two, failure: bad}}
      two: {call: tools.rest, outputs: {success: three, failure: bad}}
      three: {call: helper, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
  helper:
    start: a
    nodes:
      a: {navigate: {pose: [1, 2, 0.5]}, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
)");
  LoadResult result = files.Load("p.flow.yaml");
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
  const Program& program = *result.program;
  std::vector<std::string> names;
  for (const Graph& graph : program.graphs) names.push_back(graph.name);
  EXPECT_EQ(names, (std::vector<std::string>{"main", "helper", "tools.wave", "tools.rest"}));
  auto callee = [&](std::string_view graph, std::string_view node) {
    return std::get<CallParams>(program.FindGraph(graph)->FindNode(node)->params).graph;
  };
  EXPECT_EQ(callee("main", "one"), "tools.wave");
  EXPECT_EQ(callee("main", "two"), "tools.rest");
  EXPECT_EQ(callee("main", "three"), "helper");
  EXPECT_EQ(callee("tools.wave", "b"), "tools.rest");
  EXPECT_EQ(program.FindGraph("tools.rest")->file, std::filesystem::path("lib/tools.flow.yaml"));
}

// A one-graph program whose main calls `target`, importing `imports`.
std::string Caller(const std::string& name, const std::string& imports, const std::string& target) {
  return "roboflow: 1\nname: " + name + "\nmain: main\nimports: [" + imports +
         "]\ngraphs:\n  main:\n    start: go\n    nodes:\n      go: {call: " + target +
         ", outputs: {success: ok, failure: ok}}\n      ok: success\n";
}

// A one-graph program that only navigates.
std::string Leaf(const std::string& name) {
  return "roboflow: 1\nname: " + name +
         "\nmain: main\ngraphs:\n  main:\n    start: go\n    nodes:\n      go: {navigate: {to: a}, outputs: "
         "{success: ok, failure: ok}}\n      ok: success\n";
}

TEST(CallRuleTest, UnknownTargets) {
  MemoryFiles files;
  files.Add("lib.flow.yaml", Leaf("lib"));
  files.Add("p.flow.yaml", R"(roboflow: 1
name: p
main: main
imports: [lib.flow.yaml]
graphs:
  main:
    start: a
    nodes:
      a: {call: mian, outputs: {success: b, failure: b}}
      b: {call: lib.other, outputs: {success: c, failure: c}}
      c: {call: libs.main, outputs: {success: d, failure: d}}
      d: {call: lib.main.x, outputs: {success: ok, failure: ok}}
      ok: success
)");
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:9:17: error[call]: call target 'mian' is neither a graph of this file (main) nor an "
            "import (lib)\n"
            "p.flow.yaml:10:17: error[call]: import 'lib' has no graph 'other' (its graphs: main)\n"
            "p.flow.yaml:11:17: error[call]: call target 'libs.main': 'libs' is not an import of this file "
            "(imports: lib)\n"
            "p.flow.yaml:12:17: error[call]: call target 'lib.main.x' must be <graph>, <import> or "
            "<import>.<graph>\n");
}

TEST(ImportRuleTest, MissingFile) {
  MemoryFiles files;
  files.Add("p.flow.yaml", Caller("p", "sub/gone.flow.yaml", "gone"));
  // The call into the unreadable import is not a second error.
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:4:11: error[import]: cannot read imported file 'sub/gone.flow.yaml' "
            "(sub/gone.flow.yaml: no such file)\n");
}

TEST(ImportRuleTest, InvalidImportReportsItsOwnErrorsToo) {
  MemoryFiles files;
  files.Add("lib/bad.flow.yaml", "roboflow: 1\nname: bad\nmain: nothing\ngraphs: {}\n");
  files.Add("p.flow.yaml", Caller("p", "lib/bad.flow.yaml", "bad"));
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:4:11: error[import]: imported file 'lib/bad.flow.yaml' is not valid\n"
            "lib/bad.flow.yaml:3:7: error[call]: main graph 'nothing' is not a graph of this file\n");
}

TEST(ImportRuleTest, ImportOfAnotherKindOfFile) {
  MemoryFiles files;
  files.Add("s.scenario.yaml", "roboflow_scenario: 1\nname: s\n");
  files.Add("p.flow.yaml", Caller("p", "s.scenario.yaml", "s"));
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:4:11: error[import]: imported file 's.scenario.yaml' is not valid\n"
            "s.scenario.yaml:1:1: error[version]: missing key 'roboflow' (the format version, 1)\n");
}

TEST(ImportRuleTest, CycleReportsItsFiles) {
  MemoryFiles files;
  files.Add("a.flow.yaml", Caller("a", "dir/b.flow.yaml", "b"));
  files.Add("dir/b.flow.yaml", Caller("b", "c.flow.yaml", "c"));
  files.Add("dir/c.flow.yaml", Caller("c", "../a.flow.yaml", "a"));
  EXPECT_EQ(files.Load("a.flow.yaml").diagnostics.FormatAll(),
            "a.flow.yaml:4:11: error[import]: imported file 'dir/b.flow.yaml' is not valid\n"
            "dir/b.flow.yaml:4:11: error[import]: imported file 'c.flow.yaml' is not valid\n"
            "dir/c.flow.yaml:4:11: error[import]: imports form a cycle: a.flow.yaml -> dir/b.flow.yaml -> "
            "dir/c.flow.yaml -> a.flow.yaml\n");
}

TEST(ImportRuleTest, FileImportingItself) {
  MemoryFiles files;
  files.Add("a.flow.yaml", Caller("a", "./a.flow.yaml", "main"));
  EXPECT_EQ(files.Load("a.flow.yaml").diagnostics.FormatAll(),
            "a.flow.yaml:4:11: error[import]: imports form a cycle: a.flow.yaml -> a.flow.yaml\n");
}

TEST(ImportRuleTest, DiamondIsLoadedOnce) {
  MemoryFiles files;
  files.Add("top.flow.yaml", R"(roboflow: 1
name: top
main: main
imports: [left.flow.yaml, right.flow.yaml]
graphs:
  main:
    start: a
    nodes:
      a: {call: left, outputs: {success: b, failure: b}}
      b: {call: right, outputs: {success: ok, failure: ok}}
      ok: success
)");
  files.Add("left.flow.yaml", Caller("left", "shared/base.flow.yaml", "base"));
  files.Add("right.flow.yaml", Caller("right", "shared/../shared/base.flow.yaml", "base"));
  files.Add("shared/base.flow.yaml", Leaf("base"));
  LoadResult result = files.Load("top.flow.yaml");
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  std::vector<std::string> names;
  for (const Graph& graph : result.program->graphs) names.push_back(graph.name);
  EXPECT_EQ(names, (std::vector<std::string>{"main", "left.main", "base.main", "right.main"}));
  EXPECT_EQ(
      result.program->imported_files,
      (std::vector<std::filesystem::path>{"left.flow.yaml", "shared/base.flow.yaml", "right.flow.yaml"}));
}

TEST(ImportRuleTest, NameBothALocalGraphAndAnImport) {
  MemoryFiles files;
  files.Add("lib.flow.yaml", Leaf("helper"));
  files.Add("p.flow.yaml", R"(roboflow: 1
name: p
main: main
imports: [lib.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: helper, outputs: {success: ok, failure: ok}}
      ok: success
  helper:
    start: go
    nodes:
      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}
      ok: success
)");
  EXPECT_EQ(
      files.Load("p.flow.yaml").diagnostics.FormatAll(),
      "p.flow.yaml:4:11: error[import]: import 'helper' (lib.flow.yaml) has the same name as a graph of "
      "this file\n");
}

TEST(ImportRuleTest, TwoFilesWithTheSameName) {
  MemoryFiles files;
  files.Add("a/tools.flow.yaml", Leaf("tools"));
  files.Add("b/tools.flow.yaml", Leaf("tools"));
  files.Add("mid.flow.yaml", Caller("mid", "b/tools.flow.yaml", "tools"));
  files.Add("p.flow.yaml", R"(roboflow: 1
name: p
main: main
imports: [a/tools.flow.yaml, mid.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: tools, outputs: {success: next, failure: next}}
      next: {call: mid, outputs: {success: ok, failure: ok}}
      ok: success
)");
  EXPECT_EQ(
      files.Load("p.flow.yaml").diagnostics.FormatAll(),
      "p.flow.yaml:4:30: error[import]: imported file 'mid.flow.yaml' is not valid\n"
      "mid.flow.yaml:4:11: error[import]: import name 'tools' of b/tools.flow.yaml is already the name of "
      "a/tools.flow.yaml\n");
}

TEST(ImportRuleTest, ImportedTwice) {
  MemoryFiles files;
  files.Add("lib.flow.yaml", Leaf("lib"));
  files.Add("p.flow.yaml", Caller("p", "lib.flow.yaml, ./lib.flow.yaml", "lib"));
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:4:26: error[import]: './lib.flow.yaml' is imported twice (also on line 4)\n");
}

const std::string kGrabProgram = R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: grab
    nodes:
      grab:
        manipulate: {action: grab}
        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}
      ok: success
)";

TEST(ActionRuleTest, ActionFileMustExist) {
  MemoryFiles files;
  files.Add("dir/p.flow.yaml", kGrabProgram);
  EXPECT_EQ(files.Load("dir/p.flow.yaml").diagnostics.FormatAll(),
            "dir/p.flow.yaml:9:30: error[action]: action 'grab' has no action file "
            "dir/actions/grab.action.yaml (no such file)\n");
}

TEST(ActionRuleTest, ActionsFolderIsRelativeToTheFile) {
  MemoryFiles files;
  files.Add("dir/p.flow.yaml", "actions: ../moves\n" + kGrabProgram);
  files.AddAction("moves/grab.action.yaml");
  LoadResult result = files.Load("dir/p.flow.yaml");
  ASSERT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(std::get<ManipulateParams>(result.program->main().nodes[0].params).action_file,
            std::filesystem::path("moves/grab.action.yaml"));
}

TEST(ActionRuleTest, ActionFileMustStartWithItsKind) {
  MemoryFiles files;
  files.Add("p.flow.yaml", kGrabProgram);
  files.Add("actions/grab.action.yaml", "name: grab\nroboflow_action: 1\n");
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:9:30: error[action]: action file actions/grab.action.yaml is not valid\n"
            "actions/grab.action.yaml:1:1: error[action]: an action file must start with the key "
            "'roboflow_action'\n");
}

TEST(ActionRuleTest, ActionFileWithDuplicateKeys) {
  MemoryFiles files;
  files.Add("p.flow.yaml", kGrabProgram);
  files.Add("actions/grab.action.yaml", "roboflow_action: 1\nname: grab\nname: grip\n");
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:9:30: error[action]: action file actions/grab.action.yaml is not valid\n"
            "actions/grab.action.yaml:3:1: error[action]: duplicate key 'name'\n");
}

TEST(ActionRuleTest, ActionNameMustBeAName) {
  MemoryFiles files;
  std::string text = kGrabProgram;
  text.replace(text.find("action: grab"), 12, "action: ../grab");
  files.Add("p.flow.yaml", text);
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:9:30: error[action]: action name '../grab' must match [a-z][a-z0-9_]*\n");
}

TEST(ActionRuleTest, CustomCheckerReplacesTheHeaderCheck) {
  MemoryFiles files;
  files.Add("p.flow.yaml", kGrabProgram);
  files.AddAction("actions/grab.action.yaml");
  LoadOptions options = files.Options();
  int calls = 0;
  options.check_action = [&](const std::filesystem::path& file, std::string_view,
                             core::DiagnosticSink& sink) {
    ++calls;
    sink.Error("action", "arm 'middle' is not right or left", {file.string(), 3, 6});
  };
  LoadResult result = LoadProgram("p.flow.yaml", options);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(result.diagnostics.FormatAll(),
            "p.flow.yaml:9:30: error[action]: action file actions/grab.action.yaml is not valid\n"
            "actions/grab.action.yaml:3:6: error[action]: arm 'middle' is not right or left\n");
}

TEST(LoadProgramTest, UnreadableRootFile) {
  EXPECT_EQ(LoadProgram("/nonexistent/p.flow.yaml").diagnostics.FormatAll(),
            "/nonexistent/p.flow.yaml: error[io]: cannot read file: no such file\n");
  EXPECT_EQ(LoadProgram("/").diagnostics.FormatAll(), "/: error[io]: cannot read file: not a regular file\n");
}

TEST(ReadTextFileTest, RefusesDevices) {
  // /dev/zero never ends: reading it would hang validation.
  EXPECT_EQ(ReadTextFile("/dev/zero").error, "not a regular file");
  EXPECT_FALSE(ReadTextFile("/dev/zero").text.has_value());
}

TEST(LoadProgramTest, DiagnosticsAreGroupedByFileAndSorted) {
  MemoryFiles files;
  files.Add("lib.flow.yaml", "roboflow: 1\nname: lib\nmain: main\ngraphs:\n  main:\n    nodes: {}\n");
  files.Add("p.flow.yaml",
            "roboflow: 1\nname: p\nmain: main\nimports: [lib.flow.yaml]\ngraphs:\n  main:\n"
            "    start: go\n    nodes:\n      go: {look_at: {pan: 9, tilt: 0}, next: ok}\n"
            "      ok: success\n");
  EXPECT_EQ(files.Load("p.flow.yaml").diagnostics.FormatAll(),
            "p.flow.yaml:4:11: error[import]: imported file 'lib.flow.yaml' is not valid\n"
            "p.flow.yaml:9:27: error[param]: pan 9 is outside the PR2's range -3.007..3.007 rad\n"
            "lib.flow.yaml:5:3: error[R1-start]: graph 'main' has no start\n"
            "lib.flow.yaml:5:3: error[R2-success]: graph 'main' has no success terminal\n"
            "lib.flow.yaml:5:3: error[R3-procedure]: graph 'main' has no procedure node\n");
}

}  // namespace
}  // namespace roboflow::lang
