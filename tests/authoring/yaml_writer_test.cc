#include "roboflow/authoring/yaml_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../interpreter/program_builder.h"
#include "program_compare.h"
#include "roboflow/authoring/default_program.h"
#include "roboflow/lang/parser.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow::authoring {
namespace {

using ::testing::HasSubstr;

// Parses `text` as `file`, expecting no errors.
lang::Program Parse(const std::string& text, const std::filesystem::path& file) {
  lang::LoadResult loaded = lang::ParseProgram(text, file);
  EXPECT_FALSE(loaded.diagnostics.has_errors()) << loaded.diagnostics.FormatAll() << "\n" << text;
  return loaded.program.value_or(lang::Program{});
}

TEST(YamlWriterTest, WritesTheFileFormatOfTheSpec) {
  const WrittenProgram written = WriteProgramYaml(testing::PaperLoop());
  ASSERT_TRUE(written.ok()) << written.error;
  EXPECT_EQ(written.text,
            "roboflow: 1\n"
            "name: blocks_in_box\n"
            "main: main\n"
            "graphs:\n"
            "  main:\n"
            "    start: look_down\n"
            "    nodes:\n"
            "      look_down:\n"
            "        look_at: {pan: 0.0, tilt: 0.9}\n"
            "        next: put_block\n"
            "      put_block:\n"
            "        manipulate: {action: block_to_box}\n"
            "        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}\n"
            "      done: success\n"
            "      stuck: failure\n");
}

// The example of language.md §2, with a call into its import.
constexpr const char* kSpecExample = R"(roboflow: 1
name: blocks_in_box
description: Put every block on the table into the box.
main: main
actions: actions/
imports:
  - ../drawer/drawer.flow.yaml
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: open, unreachable: stuck, failure: stuck}
      open:
        call: drawer
        outputs: {success: done, failure: stuck}
      done: success
      stuck: failure
)";

constexpr const char* kDrawer = R"(roboflow: 1
name: drawer
main: main
graphs:
  main:
    start: pull
    nodes:
      pull:
        call: grip
        outputs: {success: ok, failure: bad}
      ok: success
      bad: failure
  grip:
    start: go
    nodes:
      go:
        navigate: {pose: [1.5, -0.25, 3.0]}
        outputs: {success: ok, failure: bad}
      ok: success
      bad: failure
)";

TEST(YamlWriterTest, SpecExampleRoundTrips) {
  test_support::TempDir dir;
  dir.Write("blocks/actions/block_to_box.action.yaml", test_support::ActionFileText("block_to_box"));
  dir.Write("drawer/drawer.flow.yaml", kDrawer);
  const std::filesystem::path file = dir / "blocks/blocks_in_box.flow.yaml";
  const lang::Program original = Parse(kSpecExample, file);
  ASSERT_EQ(original.graphs.size(), 3u);

  const WrittenProgram written = WriteProgramYaml(original);
  ASSERT_TRUE(written.ok()) << written.error;
  EXPECT_EQ(written.text,
            "roboflow: 1\n"
            "name: blocks_in_box\n"
            "description: \"Put every block on the table into the box.\"\n"
            "main: main\n"
            "imports:\n"
            "  - ../drawer/drawer.flow.yaml\n"
            "graphs:\n"
            "  main:\n"
            "    start: look_down\n"
            "    nodes:\n"
            "      look_down:\n"
            "        look_at: {pan: 0.0, tilt: 0.9}\n"
            "        next: put_block\n"
            "      put_block:\n"
            "        manipulate: {action: block_to_box}\n"
            "        outputs: {success: look_down, not_found: open, unreachable: stuck, failure: stuck}\n"
            "      open:\n"
            "        call: drawer\n"
            "        outputs: {success: done, failure: stuck}\n"
            "      done: success\n"
            "      stuck: failure\n");
  const lang::Program reparsed = Parse(written.text, file);
  testing::ExpectSamePrograms(original, reparsed);
  // Writing is a fixed point.
  EXPECT_EQ(WriteProgramYaml(reparsed).text, written.text);
}

TEST(YamlWriterTest, NumbersAndStringsRoundTripExactly) {
  test_support::TempDir dir;
  dir.Write("actions/pick.action.yaml", test_support::ActionFileText("pick"));
  lang::Program program = testing::MakeProgram(
      {testing::MakeGraph(
          "main", "a",
          {testing::LookAt("a", 0.1, 1e-7, "b"), testing::LookAt("b", -3.0, 1.3123456789012345, "c"),
           testing::Navigate("c", "table 1: \"left\" # side", "d", "d"),
           testing::Navigate("d", "yes", "e", "e"), testing::Navigate("e", "1.5", "f", "f"),
           testing::Navigate("f", "null", "g", "g"), testing::Manipulate("g", "pick", "h", "h", "h", "h"),
           testing::Navigate("h", "x", "i", "i"), testing::SuccessNode("i")})},
      "main", "numbers");
  program.description = "Ünïcode, colons: and 'quotes' \"too\"\nand a new line";
  program.file = dir / "numbers.flow.yaml";
  auto& g = program.graphs[0];
  std::get<lang::ManipulateParams>(g.nodes[6].params).similarity = 0.075;
  std::get<lang::ManipulateParams>(g.nodes[6].params).action_file = dir / "actions/pick.action.yaml";
  g.nodes[7].params =
      lang::NavigateParams{std::nullopt, std::array<double, 3>{1e10, -2.5, 3.141592653589793}, std::nullopt};

  const WrittenProgram written = WriteProgramYaml(program);
  ASSERT_TRUE(written.ok()) << written.error;
  EXPECT_THAT(written.text, HasSubstr("look_at: {pan: 0.1, tilt: 1e-07}"));
  EXPECT_THAT(written.text, HasSubstr("look_at: {pan: -3.0, tilt: 1.3123456789012344}"));
  EXPECT_THAT(written.text, HasSubstr("navigate: {to: \"yes\"}"));
  EXPECT_THAT(written.text, HasSubstr("navigate: {to: \"1.5\"}"));
  EXPECT_THAT(written.text, HasSubstr("navigate: {pose: [10000000000.0, -2.5, 3.141592653589793]}"));
  EXPECT_THAT(written.text, HasSubstr("manipulate: {action: pick, similarity: 0.075}"));
  testing::ExpectSamePrograms(program, Parse(written.text, program.file));
}

TEST(YamlWriterTest, ActionsOutsideTheDefaultFolderAreNamed) {
  test_support::TempDir dir;
  dir.Write("shared/pick.action.yaml", test_support::ActionFileText("pick"));
  lang::Program program = testing::MakeProgram({testing::MakeGraph(
      "main", "m", {testing::Manipulate("m", "pick", "ok", "ok", "ok", "ok"), testing::SuccessNode("ok")})});
  program.file = dir / "progs/p.flow.yaml";
  std::get<lang::ManipulateParams>(program.graphs[0].nodes[0].params).action_file =
      dir / "shared/pick.action.yaml";
  const WrittenProgram written = WriteProgramYaml(program);
  ASSERT_TRUE(written.ok()) << written.error;
  EXPECT_THAT(written.text, HasSubstr("\nactions: ../shared/\n"));
  testing::ExpectSamePrograms(program, Parse(written.text, program.file));

  // One file has one actions folder.
  lang::Program two = program;
  two.graphs[0].nodes.insert(two.graphs[0].nodes.begin(),
                             testing::Manipulate("first", "pick", "m", "m", "m", "m"));
  two.graphs[0].start = "first";
  std::get<lang::ManipulateParams>(two.graphs[0].nodes[0].params).action_file =
      dir / "progs/actions/pick.action.yaml";
  EXPECT_EQ(WriteProgramYaml(two).error,
            "the action files are in two folders, actions and ../shared; a program file names one");
}

TEST(YamlWriterTest, ProgramsThatCannotBeOneFileAreRefused) {
  lang::Program program = testing::MakeProgram({testing::MakeGraph(
      "main", "c", {testing::Call("c", "lib.main", "ok", "ok"), testing::SuccessNode("ok")})});
  EXPECT_EQ(WriteProgramYaml(program).error, "main/c calls 'lib.main', which is not a graph of the program");
  program.graphs.push_back(testing::MakeGraph("lib.main", "s", {testing::SuccessNode("s")}, "lib"));
  EXPECT_EQ(WriteProgramYaml(program).error,
            "main/c calls imported graph 'lib.main' whose file is not known");
}

TEST(YamlWriterTest, DefaultProgramWritesAndLoadsBack) {
  test_support::TempDir dir;
  dir.Write("out/actions/block_to_box.action.yaml", test_support::ActionFileText("block_to_box"));
  const std::filesystem::path drawer_file = dir.Write("lib/drawer.flow.yaml", kDrawer);
  lang::LoadResult drawer = lang::LoadProgram(drawer_file);
  ASSERT_TRUE(drawer.program.has_value()) << drawer.diagnostics.FormatAll();

  DemoProgram demo;
  demo.name = "recorded";
  demo.description = "from a demonstration";
  demo.file = dir / "out/recorded.flow.yaml";
  lang::NavigateParams to_trash;
  to_trash.location = "trash";
  lang::ManipulateParams put;
  put.action = "block_to_box";
  demo.steps = {{lang::NodeKind::kLookAt, lang::LookAtParams{0.0, 0.9}, "look_down", {}},
                {lang::NodeKind::kManipulate, put, "", {}},
                {lang::NodeKind::kNavigate, to_trash, "", {}},
                {lang::NodeKind::kCall, lang::CallParams{"drawer.grip", ""}, "", {}},
                {lang::NodeKind::kCall, lang::CallParams{"drawer", ""}, "", {}}};
  demo.imports.push_back({"../lib/drawer.flow.yaml", *drawer.program});
  const DefaultProgramResult built = BuildDefaultProgram(demo);
  ASSERT_TRUE(built.program.has_value()) << built.diagnostics.FormatAll();

  const WrittenProgram written = WriteProgramYaml(*built.program);
  ASSERT_TRUE(written.ok()) << written.error;
  EXPECT_THAT(written.text, HasSubstr("imports:\n  - ../lib/drawer.flow.yaml\n"));
  const lang::LoadResult loaded = lang::ParseProgram(written.text, demo.file);
  ASSERT_TRUE(loaded.program.has_value()) << loaded.diagnostics.FormatAll() << written.text;
  EXPECT_EQ(loaded.diagnostics.diagnostics().size(), 0u) << loaded.diagnostics.FormatAll();
  testing::ExpectSamePrograms(*built.program, *loaded.program);
}

}  // namespace
}  // namespace roboflow::authoring
