// `roboflow dot` end to end: runs the built binary.

#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/files.h"
#include "roboflow/test_support/process.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

using test_support::Ran;

// The file's bytes, "" when it is missing.
std::string ReadAll(const std::filesystem::path& file) { return roboflow::core::ReadFile(file).value_or(""); }

Ran RunRoboflow(const test_support::TempDir& dir, const std::string& arguments) {
  return test_support::RunRoboflow(arguments, test_support::InDirectory(dir.path()));
}

constexpr const char* kProgram = R"(roboflow: 1
name: blocks_in_box
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
)";

void WriteProgram(const test_support::TempDir& dir) {
  dir.Write("blocks.flow.yaml", kProgram);
  dir.Write("actions/block_to_box.action.yaml", test_support::ActionFileText("block_to_box"));
}

TEST(DotCommandTest, PrintsDotOnStdout) {
  test_support::TempDir dir;
  WriteProgram(dir);
  const Ran ran = RunRoboflow(dir, "dot blocks.flow.yaml");
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_THAT(ran.out, StartsWith("digraph \"blocks_in_box\" {"));
  EXPECT_THAT(ran.out, HasSubstr("subgraph \"cluster_main\""));
  EXPECT_THAT(ran.out, HasSubstr("\"main/put_block\" -> \"main/done\" [label=\"not_found\"];"));
  EXPECT_EQ(ran.err, "");
}

TEST(DotCommandTest, WritesDotSvgAndPngFiles) {
  test_support::TempDir dir;
  WriteProgram(dir);
  const Ran text = RunRoboflow(dir, "dot blocks.flow.yaml -o out.dot");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out, "");
  EXPECT_EQ(ReadAll(dir / "out.dot"), RunRoboflow(dir, "dot blocks.flow.yaml").out);

  const Ran svg = RunRoboflow(dir, "dot blocks.flow.yaml -o out.svg");
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  const std::string image = ReadAll(dir / "out.svg");
  EXPECT_THAT(image, StartsWith("<?xml"));
  EXPECT_THAT(image, HasSubstr("<title>main/put_block</title>"));
  EXPECT_THAT(image, HasSubstr("</svg>"));

  const Ran png = RunRoboflow(dir, "dot blocks.flow.yaml --output out.png");
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_THAT(ReadAll(dir / "out.png"), StartsWith("\x89PNG"));
}

TEST(DotCommandTest, OutAndItsOlderSpellingsWriteTheSameFile) {
  test_support::TempDir dir;
  WriteProgram(dir);
  for (const char* spelling : {"-o", "--out", "--output"}) {
    const Ran ran =
        RunRoboflow(dir, std::string("dot blocks.flow.yaml ") + spelling + " out" + spelling + ".dot");
    ASSERT_EQ(ran.exit_code, 0) << spelling << ": " << ran.err;
    EXPECT_EQ(ran.out, "") << spelling;
  }
  const std::string dot = RunRoboflow(dir, "dot blocks.flow.yaml").out;
  ASSERT_THAT(dot, StartsWith("digraph"));
  EXPECT_EQ(ReadAll(dir / "out-o.dot"), dot);
  EXPECT_EQ(ReadAll(dir / "out--out.dot"), dot);
  EXPECT_EQ(ReadAll(dir / "out--output.dot"), dot);
}

TEST(DotCommandTest, EdgeCoverageFromAResultRecord) {
  test_support::TempDir dir;
  WriteProgram(dir);
  dir.Write("result.json",
            R"({"status": "ok", "edges": {"main/look_down.done": 2, "main/put_block.success": 1,
                "main/put_block.not_found": 1}})");
  const Ran ran = RunRoboflow(dir, "dot blocks.flow.yaml --edges result.json");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_THAT(ran.out, HasSubstr("label=\"done (2)\""));
  EXPECT_THAT(
      ran.out,
      HasSubstr("\"main/put_block\" -> \"main/stuck\" [label=\"failure (0)\", style=dashed, color=gray60"));

  dir.Write("bad.json", R"({"edges": {"main/look_down.done": "two"}})");
  const Ran bad = RunRoboflow(dir, "dot blocks.flow.yaml --edges bad.json");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_EQ(bad.err, "bad.json: the count of edge 'main/look_down.done' must be a whole number >= 0\n");
  const Ran missing = RunRoboflow(dir, "dot blocks.flow.yaml --edges none.json");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_EQ(missing.err, "none.json: cannot read file: no such file\n");
}

TEST(DotCommandTest, BadProgramPrintsItsDiagnosticsAndExits3) {
  test_support::TempDir dir;
  dir.Write("bad.flow.yaml",
            "roboflow: 1\nname: bad\nmain: main\ngraphs:\n  main:\n    start: go\n    nodes:\n"
            "      go:\n        look_at: {pan: 0.0, tilt: 0.5}\n        next: nowhere\n"
            "      done: success\n");
  const Ran ran = RunRoboflow(dir, "dot bad.flow.yaml");
  EXPECT_EQ(ran.exit_code, 3);
  EXPECT_EQ(ran.out, "");
  EXPECT_THAT(ran.err, HasSubstr("bad.flow.yaml:10:15: error[R4-outputs]:"));
}

TEST(DotCommandTest, BadCommandLinesExit2) {
  test_support::TempDir dir;
  WriteProgram(dir);
  const Ran format = RunRoboflow(dir, "dot blocks.flow.yaml -o out.pdf");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_EQ(format.err, "roboflow dot: cannot tell the format of 'out.pdf': use .dot, .gv, .svg or .png\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.pdf"));

  const Ran folder = RunRoboflow(dir, "dot blocks.flow.yaml -o missing/out.svg");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_EQ(folder.err, "roboflow dot: cannot write 'missing/out.svg': no folder missing\n");

  EXPECT_EQ(RunRoboflow(dir, "dot").exit_code, 2);
  EXPECT_EQ(RunRoboflow(dir, "dot blocks.flow.yaml --bogus").exit_code, 2);
  const Ran help = RunRoboflow(dir, "dot --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("PROGRAM"));
}

}  // namespace
}  // namespace roboflow
