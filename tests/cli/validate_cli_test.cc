// Runs the built `roboflow validate` and checks exit codes, stderr and --json.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/test_support/process.h"

namespace {

namespace fs = std::filesystem;
const fs::path kTestDir = ROBOFLOW_LANG_TEST_DIR;

using Outcome = roboflow::test_support::Ran;

// A folder of this test's own: ctest runs tests in parallel processes.
fs::path Scratch() {
  const fs::path folder = fs::path(::testing::TempDir()) / "validate_cli" /
                          ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(folder);
  return folder;
}

// Runs `roboflow ARGS` in `folder` with stdout and stderr captured (not a
// terminal, as in CI).
Outcome Roboflow(const std::string& args, const fs::path& folder = kTestDir / "corpus") {
  return roboflow::test_support::RunRoboflow(args, roboflow::test_support::InDirectory(folder));
}

TEST(ValidateCommandTest, ValidProgramExitsZero) {
  Outcome run =
      Roboflow("validate blocks_in_box/blocks_in_box.flow.yaml drawer/drawer.flow.yaml", kTestDir / "valid");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.err, "validate: 2 of 2 files valid (0 errors, 0 warnings)\n");
  EXPECT_EQ(run.out, "");
}

TEST(ValidateCommandTest, InvalidProgramExitsOneAndPrintsEachDiagnostic) {
  Outcome run = Roboflow("validate output_missing.flow.yaml");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err,
      "output_missing.flow.yaml:10:18: error[R4-outputs]: output 'not_found' of node 'grab' is not wired\n"
      "output_missing.flow.yaml:10:18: error[R4-outputs]: output 'unreachable' of node 'grab' is not wired\n"
      "validate: 0 of 1 file valid (2 errors, 0 warnings)\n");
}

TEST(ValidateCommandTest, WarningsDoNotFail) {
  const fs::path folder = Scratch();
  std::ofstream(folder / "w.flow.yaml")
      << "roboflow: 1\nname: w\nmain: main\ngraphs:\n  main:\n    start: go\n"
         "    nodes:\n      go: {call: main, outputs: {success: ok, failure: ok}}\n"
         "      ok: success\n";
  Outcome run = Roboflow("validate w.flow.yaml", folder);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(
      run.err,
      "w.flow.yaml:5:3: warning[no-success]: graph 'main' can never reach a success terminal\n"
      "w.flow.yaml:8:7: warning[recursion]: recursion among graphs: main -> main (a run that calls deeper "
      "than 64 stops with an error)\n"
      "validate: 1 of 1 file valid (0 errors, 2 warnings)\n");
}

TEST(ValidateCommandTest, DispatchesOnTheFirstKey) {
  const fs::path folder = Scratch();
  std::ofstream(folder / "s.scenario.yaml") << "# a scenario\nroboflow_scenario: 1\nname: s\nworld: 3\n";
  std::ofstream(folder / "odd.yaml") << "name: odd\nroboflow: 1\n";
  std::ofstream(folder / "list.yaml") << "- roboflow: 1\n";
  std::ofstream(folder / "broken.yaml") << "roboflow: [1\n";
  Outcome run = Roboflow("validate s.scenario.yaml odd.yaml list.yaml broken.yaml missing.flow.yaml", folder);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err,
      "s.scenario.yaml:4:8: error[scenario]: world must be a mapping, not '3'\n"
      "odd.yaml:1:1: error[version]: the first key 'name' names no kind of file (expected roboflow, "
      "roboflow_action, roboflow_scenario, roboflow_demo or roboflow_suite)\n"
      "list.yaml:1:1: error[version]: cannot tell what kind of file this is: it must start with roboflow, "
      "roboflow_action, roboflow_scenario, roboflow_demo or roboflow_suite\n"
      "broken.yaml:2:1: error[syntax]: not valid YAML: end of sequence flow not found\n"
      "missing.flow.yaml: error[io]: cannot read file: no such file\n"
      "validate: 0 of 5 files valid (5 errors, 0 warnings)\n");
}

// Scenarios, demonstrations and suites go through their loaders; a suite is
// checked as `roboflow batch` plans it, down to the files its entries name.
TEST(ValidateCommandTest, ScenariosDemonstrationsAndSuites) {
  const fs::path scenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios";
  Outcome run = Roboflow(
      "validate default.suite.yaml blocks_in_box/demo.demo.yaml blocks_in_box/one_block.scenario.yaml",
      scenarios);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.err, "validate: 3 of 3 files valid (0 errors, 0 warnings)\n");

  const fs::path folder = Scratch();
  std::ofstream(folder / "p.flow.yaml")
      << "roboflow: 1\nname: p\nmain: main\ngraphs:\n  main:\n    start: ok\n"
         "    nodes:\n      ok: success\n";
  std::ofstream(folder / "s.scenario.yaml")
      << "roboflow_scenario: 1\nname: s\nworld:\n  objects:\n"
         "    - {type: block, name: b1, surface: table_1, at: [0, 0]}\n";
  std::ofstream(folder / "x.suite.yaml")
      << "roboflow_suite: 1\nname: x\nentries:\n"
         "  - program: p.flow.yaml\n    scenarios: [s.scenario.yaml]\n"
         "  - program: gone.flow.yaml\n    scenarios: [none_*.scenario.yaml]\n";
  std::ofstream(folder / "d.demo.yaml")
      << "roboflow_demo: 1\nname: d\nscenario: s.scenario.yaml\nsteps: []\n";
  run = Roboflow("validate x.suite.yaml d.demo.yaml", folder);
  EXPECT_EQ(run.exit_code, 1);
  const std::string at = folder.string() + "/";
  const std::string scenario_error =
      at + "s.scenario.yaml:5:7: error[scenario]: missing key 'size' in object 'b1'\n";
  EXPECT_EQ(run.err,
            "x.suite.yaml:5:17: error[suite]: scenario 's.scenario.yaml' (matched by 's.scenario.yaml') "
            "is not valid:\n" +
                scenario_error +
                "x.suite.yaml:6:14: error[suite]: program file 'gone.flow.yaml' not found (looked for " + at +
                "gone.flow.yaml)\n"
                "x.suite.yaml:7:17: error[suite]: scenario pattern 'none_*.scenario.yaml' matches no file "
                "(looked for " +
                at +
                "none_*.scenario.yaml)\n"
                "d.demo.yaml:3:11: error[demo]: scenario 's.scenario.yaml' is not valid:\n" +
                scenario_error +
                "d.demo.yaml:4:8: error[demo]: steps must be a non-empty list\n"
                "validate: 0 of 2 files valid (7 errors, 0 warnings)\n");
}

// A scenario is composed into its world as `run` would before its first
// step: what the composer refuses, validate refuses, located in the file.
TEST(ValidateCommandTest, ScenariosAreComposedIntoTheirWorld) {
  const fs::path folder = Scratch();
  const std::string head =
      "roboflow_scenario: 1\nname: s\nworld:\n  furniture:\n"
      "    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}\n  objects:\n";
  std::ofstream(folder / "empty.ply").flush();
  std::ofstream(folder / "missing_mesh.scenario.yaml")
      << head << "    - {type: mesh, name: m1, file: gone.ply, surface: table_1, at: [0, 0]}\n";
  std::ofstream(folder / "empty_mesh.scenario.yaml")
      << head << "    - {type: mesh, name: m1, file: empty.ply, surface: table_1, at: [0, 0]}\n";
  std::ofstream(folder / "huge.scenario.yaml")
      << head << "    - {type: block, name: b1, surface: table_1, at: [0, 0], size: [0.05, 0.05, 1e308]}\n";
  std::ofstream(folder / "overlap.scenario.yaml")
      << head << "    - {type: block, name: b1, surface: table_1, at: [0, 0], size: [0.05, 0.05, 0.05]}\n"
      << "    - {type: block, name: b2, surface: table_1, at: [0.02, 0], size: [0.05, 0.05, 0.05]}\n";
  // The cup's centre stays on the table for every draw (0.25 + 0.02 < 0.3),
  // its rim does not.
  std::ofstream(folder / "edge.scenario.yaml")
      << head << "    - {type: cup, name: c1, surface: table_1, at: [0.25, 0], radius: 0.04, height: 0.1}\n"
      << "randomize:\n  c1: {at: [0.02, 0.0]}\n";
  std::ofstream(folder / "inside.scenario.yaml")
      << head << "    - {type: cup, name: c1, surface: table_1, at: [0.2, 0], radius: 0.04, height: 0.1}\n"
      << "randomize:\n  c1: {at: [0.02, 0.0], yaw: 3.14}\n";
  Outcome run = Roboflow(
      "validate missing_mesh.scenario.yaml empty_mesh.scenario.yaml huge.scenario.yaml overlap.scenario.yaml "
      "edge.scenario.yaml inside.scenario.yaml",
      folder);
  EXPECT_EQ(run.exit_code, 1);
  const std::string at = folder.string() + "/";
  EXPECT_EQ(
      run.err,
      "missing_mesh.scenario.yaml:7:36: error[scenario]: mesh file 'gone.ply' not found (looked for " + at +
          "gone.ply)\n"
          "empty_mesh.scenario.yaml:7:7: error[world]: mesh object 'm1': cannot read mesh " +
          at +
          "empty.ply: Invalid parameters passed to ReadFileFromMemory()\n"
          "huge.scenario.yaml:7:67: error[scenario]: size must be at most 50 m in every dimension, not "
          "[0.05, 0.05, 1e+308]\n"
          "overlap.scenario.yaml:8:7: error[world]: 'b2' overlaps 'b1'\n"
          "edge.scenario.yaml:9:3: error[world]: randomize can put 'c1' (0.08 x 0.08 m) 0.01 m past the "
          "edge of 'table_1': at [0.27, 0], turned 0 rad; narrow the range or move it inwards\n"
          "validate: 1 of 6 files valid (5 errors, 0 warnings)\n");
  // What validate refused, run refuses before its first step (exit 3).
  std::ofstream(folder / "p.flow.yaml")
      << "roboflow: 1\nname: p\nmain: main\ngraphs:\n  main:\n    start: ok\n    nodes:\n      ok: success\n";
  for (const char* scenario : {"empty_mesh.scenario.yaml", "overlap.scenario.yaml", "huge.scenario.yaml"}) {
    EXPECT_EQ(Roboflow(std::string("run p.flow.yaml ") + scenario, folder).exit_code, 3) << scenario;
  }
}

TEST(ValidateCommandTest, JsonOnStdout) {
  Outcome run = Roboflow("validate --json start_unknown.flow.yaml ../valid/drawer/drawer.flow.yaml");
  EXPECT_EQ(run.exit_code, 1);
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["valid"], false);
  ASSERT_EQ(json["files"].size(), 2u);
  const nlohmann::json& bad = json["files"][0];
  EXPECT_EQ(bad["file"], "start_unknown.flow.yaml");
  EXPECT_EQ(bad["kind"], "program");
  EXPECT_EQ(bad["valid"], false);
  EXPECT_EQ(bad["errors"], 1);
  ASSERT_EQ(bad["diagnostics"].size(), 1u);
  EXPECT_EQ(bad["diagnostics"][0], nlohmann::json({{"severity", "error"},
                                                   {"rule", "R1-start"},
                                                   {"message", "start 'gone' is not a node of graph 'main'"},
                                                   {"file", "start_unknown.flow.yaml"},
                                                   {"line", 6},
                                                   {"column", 12}}));
  EXPECT_EQ(json["files"][1]["valid"], true);
  EXPECT_EQ(json["files"][1]["diagnostics"].size(), 0u);
  // Diagnostics still go to stderr.
  EXPECT_EQ(run.err,
            "start_unknown.flow.yaml:6:12: error[R1-start]: start 'gone' is not a node of graph 'main'\n"
            "validate: 1 of 2 files valid (1 error, 0 warnings)\n");
}

// File names are bytes on Linux and texts are read as UTF-8: JSON (UTF-8
// only) shows a name in another encoding with U+FFFD instead of failing,
// and a first key in another encoding is an error of the file.
TEST(ValidateCommandTest, JsonOfNamesThatAreNotUtf8) {
  const fs::path folder = Scratch();
  std::ofstream(folder / "caf\xe9.flow.yaml") << "roboflow: 1\n";
  std::ofstream(folder / "k.yaml") << "k\xe9y: 1\n";
  // The name's bytes as they are (a shell would pass them the same).
  Outcome run = roboflow::test_support::RunRoboflow(
      std::vector<std::string>{"validate", "--json", "caf\xe9.flow.yaml", "k.yaml"},
      roboflow::test_support::InDirectory(folder));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json["files"].size(), 2u);
  EXPECT_EQ(json["files"][0]["file"], "caf\xef\xbf\xbd.flow.yaml");
  EXPECT_EQ(json["files"][1]["diagnostics"][0]["message"],
            "the first key 'k\xef\xbf\xbdy' names no kind of file (expected roboflow, roboflow_action, "
            "roboflow_scenario, roboflow_demo or roboflow_suite)");
}

TEST(ValidateCommandTest, NoFileIsABadCommandLine) {
  Outcome run = Roboflow("validate");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("FILE is required"), std::string::npos) << run.err;
}

TEST(ValidateCommandTest, UnknownOptionIsABadCommandLine) {
  EXPECT_EQ(Roboflow("validate --frobnicate x.flow.yaml").exit_code, 2);
}

}  // namespace
