#include "roboflow/lang/parser.h"

#include <gtest/gtest.h>

#include "memory_files.h"

namespace roboflow::lang {
namespace {

using testing::MemoryFiles;

const std::filesystem::path kValidDir = std::filesystem::path(ROBOFLOW_LANG_TEST_DIR) / "valid";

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

}  // namespace
}  // namespace roboflow::lang
