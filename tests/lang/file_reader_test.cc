// The rules that one file decides alone (syntax, version, names, params, R1-R5,
// reachable, main), each with its exact message and location. They run
// through the public ParseProgram on an in-memory file system.
#include <gtest/gtest.h>

#include "memory_files.h"
#include "roboflow/lang/parser.h"

namespace roboflow::lang {
namespace {

using testing::MemoryFiles;

// The diagnostics of `text` as p.flow.yaml, with actions/grab.action.yaml present.
std::string Diagnose(const std::string& text) {
  MemoryFiles files;
  files.AddAction("actions/grab.action.yaml");
  LoadResult result = ParseProgram(text, "p.flow.yaml", files.Options());
  EXPECT_EQ(result.program.has_value(), !result.diagnostics.has_errors());
  return result.diagnostics.FormatAll();
}

// A header for programs whose one graph is `main`.
const std::string kHead = "roboflow: 1\nname: p\nmain: main\ngraphs:\n  main:\n";

TEST(SyntaxRuleTest, NotYaml) {
  EXPECT_EQ(Diagnose("roboflow: 1\nname: [p\n"),
            "p.flow.yaml:3:1: error[syntax]: not valid YAML: end of sequence flow not found\n");
}

TEST(SyntaxRuleTest, DuplicateKeysAreRejected) {
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"
                             "      go: failure\n"),
            "p.flow.yaml:10:7: error[syntax]: duplicate key 'go'\n");
}

TEST(SyntaxRuleTest, UnknownAndMissingKeys) {
  EXPECT_EQ(
      Diagnose("roboflow: 1\nmain: main\nauthor: me\ngraphs:\n  main:\n"
               "    start: go\n"
               "    nodes:\n"
               "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
               "      ok: success\n"),
      "p.flow.yaml:1:1: error[syntax]: missing key 'name' in a program file\n"
      "p.flow.yaml:3:1: error[syntax]: unknown key 'author' in a program file (expected one of: actions, "
      "description, graphs, imports, main, name, roboflow)\n");
}

TEST(SyntaxRuleTest, UnknownNodeKindIsOneError) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {grasp: {object: a}, outputs: {success: ok}}\n"
                       "      ok: success\n"),
      "p.flow.yaml:8:12: error[syntax]: unknown node kind 'grasp' (expected look_at, navigate, manipulate or "
      "call)\n");
}

TEST(SyntaxRuleTest, NodeWithoutKindAndNodeWithTwoKinds) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {outputs: {success: two}}\n"
                       "      two: {navigate: {to: a}, call: main, outputs: {success: ok, failure: ok}}\n"
                       "      ok: success\n"),
      "p.flow.yaml:8:11: error[syntax]: node 'go' has no kind (expected look_at, navigate, manipulate or "
      "call)\n"
      "p.flow.yaml:9:32: error[syntax]: node 'two' has two kinds, 'navigate' and 'call'\n");
}

TEST(SyntaxRuleTest, UnknownKeyOfANode) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {navigate: {to: a}, retries: 3, outputs: {success: ok, failure: ok}}\n"
                       "      ok: success\n"),
      "p.flow.yaml:8:31: error[syntax]: unknown key 'retries' in node 'go' (expected one of: call, look_at, "
      "manipulate, navigate, next, outputs)\n");
}

TEST(SyntaxRuleTest, TerminalsAreTheScalarsSuccessAndFailure) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                       "      ok: done\n"),
      "p.flow.yaml:9:11: error[syntax]: node 'ok' of graph 'main' must be a procedure (a mapping) or the "
      "terminal 'success' or 'failure', not 'done'\n");
}

TEST(SyntaxRuleTest, WrongTypes) {
  EXPECT_EQ(
      Diagnose("roboflow: 1\nname: p\nmain: main\nimports: {a: b}\ngraphs:\n  main:\n"
               "    start: go\n"
               "    nodes: [go]\n"),
      "p.flow.yaml:4:10: error[syntax]: imports must be a list of program file paths, not a mapping\n"
      "p.flow.yaml:8:12: error[syntax]: nodes of graph 'main' must be a mapping of node names to nodes, not "
      "a sequence\n");
}

TEST(SyntaxRuleTest, EmptyFile) {
  EXPECT_EQ(Diagnose(""),
            "p.flow.yaml:1:1: error[syntax]: the file is empty; a program file starts with "
            "'roboflow: 1'\n");
}

TEST(NameRuleTest, NamesMatchThePattern) {
  EXPECT_EQ(Diagnose("roboflow: 1\nname: P1\nmain: main\ngraphs:\n  main:\n"
                     "    start: Go\n"
                     "    nodes:\n"
                     "      Go: {navigate: {to: a}, outputs: {success: 2ok, failure: 2ok}}\n"
                     "      2ok: success\n"
                     "  the-other:\n"
                     "    start: go\n"
                     "    nodes:\n"
                     "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                     "      ok: success\n"),
            "p.flow.yaml:2:7: error[syntax]: program name 'P1' must match [a-z][a-z0-9_]*\n"
            "p.flow.yaml:8:7: error[syntax]: node name 'Go' must match [a-z][a-z0-9_]*\n"
            "p.flow.yaml:9:7: error[syntax]: node name '2ok' must match [a-z][a-z0-9_]*\n"
            "p.flow.yaml:10:3: error[syntax]: graph name 'the-other' must match [a-z][a-z0-9_]*\n");
}

TEST(NameRuleTest, Yaml11BooleanWordsAreNotNames) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {navigate: {to: a}, outputs: {success: off, failure: off}}\n"
                       "      off: success\n"),
      "p.flow.yaml:9:7: error[syntax]: node name 'off' is read as a boolean by YAML 1.1 libraries; choose "
      "another name\n");
}

TEST(VersionRuleTest, MissingVersion) {
  EXPECT_EQ(Diagnose("name: p\nmain: main\n"),
            "p.flow.yaml:1:1: error[version]: missing key 'roboflow' (the format version, 1)\n");
}

TEST(VersionRuleTest, UnsupportedVersionStopsTheCheck) {
  // Nothing else is judged: another version may mean anything by its keys.
  EXPECT_EQ(Diagnose("roboflow: 3\nwhatever: 1\n"),
            "p.flow.yaml:1:11: error[version]: unsupported format version 3; this build reads version 1\n");
  EXPECT_EQ(
      Diagnose("roboflow: one\n"),
      "p.flow.yaml:1:11: error[version]: roboflow (the format version) must be an integer, not 'one'\n");
}

TEST(StartRuleTest, MissingStart) {
  EXPECT_EQ(Diagnose(kHead + "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"),
            "p.flow.yaml:5:3: error[R1-start]: graph 'main' has no start\n");
}

TEST(StartRuleTest, StartNamesNoNode) {
  EXPECT_EQ(Diagnose(kHead + "    start: og\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"),
            "p.flow.yaml:6:12: error[R1-start]: start 'og' is not a node of graph 'main'\n");
}

TEST(SuccessRuleTest, GraphWithoutSuccessTerminal) {
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {success: bad, failure: bad}}\n"
                             "      bad: failure\n"),
            "p.flow.yaml:5:3: error[R2-success]: graph 'main' has no success terminal\n");
}

TEST(ProcedureRuleTest, GraphWithoutProcedure) {
  EXPECT_EQ(Diagnose(kHead + "    start: ok\n"
                             "    nodes:\n"
                             "      ok: success\n"),
            "p.flow.yaml:5:3: error[R3-procedure]: graph 'main' has no procedure node\n");
}

TEST(OutputsRuleTest, EveryOutputWiredOnceToAnExistingNode) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: grab\n"
                       "    nodes:\n"
                       "      grab:\n"
                       "        manipulate: {action: grab}\n"
                       "        outputs: {success: ok, not_found: nowhere, failure: ok, dropped: ok}\n"
                       "      ok: success\n"),
      "p.flow.yaml:10:18: error[R4-outputs]: output 'unreachable' of node 'grab' is not wired\n"
      "p.flow.yaml:10:43: error[R4-outputs]: output 'not_found' of node 'grab' goes to 'nowhere', which is "
      "not a node of graph 'main'\n"
      "p.flow.yaml:10:65: error[R4-outputs]: manipulate has no output 'dropped' (its outputs: success, "
      "not_found, unreachable, failure)\n");
}

TEST(OutputsRuleTest, NextOnlyWhereTheKindHasOneOutput) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {navigate: {to: a}, next: ok}\n"
                       "      ok: success\n"),
      "p.flow.yaml:8:31: error[R4-outputs]: 'next' is only for kinds with one output; navigate has outputs "
      "success, failure: use outputs: {...}\n");
}

TEST(OutputsRuleTest, NextAndDoneAreTheSameEdge) {
  const std::string next = Diagnose(kHead +
                                    "    start: look\n"
                                    "    nodes:\n"
                                    "      look: {look_at: {pan: 0, tilt: 0}, next: go}\n"
                                    "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                                    "      ok: success\n");
  const std::string done = Diagnose(kHead +
                                    "    start: look\n"
                                    "    nodes:\n"
                                    "      look: {look_at: {pan: 0, tilt: 0}, outputs: {done: go}}\n"
                                    "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                                    "      ok: success\n");
  EXPECT_EQ(next, "");
  EXPECT_EQ(done, "");
}

TEST(OutputsRuleTest, NoOutputsAndBothForms) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: look\n"
                       "    nodes:\n"
                       "      look: {look_at: {pan: 0, tilt: 0}, next: go, outputs: {done: go}}\n"
                       "      go: {navigate: {to: a}}\n"
                       "      ok: success\n"),
      "p.flow.yaml:8:42: error[R4-outputs]: node 'look' has both 'next' and 'outputs'; use one of them\n"
      "p.flow.yaml:9:7: error[R4-outputs]: node 'go' has no outputs; navigate needs an edge for each of: "
      "success, failure\n"
      "p.flow.yaml:10:7: error[R5-inputs]: node 'ok' has no incoming edge\n");
}

TEST(InputsRuleTest, NodeWithoutIncomingEdge) {
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"
                             "      spare: failure\n"),
            "p.flow.yaml:10:7: error[R5-inputs]: node 'spare' has no incoming edge\n");
}

TEST(ReachableRuleTest, IslandWithIncomingEdges) {
  EXPECT_EQ(
      Diagnose(kHead + "    start: go\n"
                       "    nodes:\n"
                       "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                       "      spin: {look_at: {pan: 0, tilt: 0}, next: spin}\n"
                       "      ok: success\n"),
      "p.flow.yaml:9:7: error[reachable]: node 'spin' cannot be reached from the start of graph 'main'\n");
}

TEST(ParamRuleTest, LookAtLimits) {
  EXPECT_EQ(Diagnose(kHead + "    start: a\n"
                             "    nodes:\n"
                             "      a: {look_at: {pan: -3.1, tilt: 1.5}, next: b}\n"
                             "      b: {look_at: {pan: 3.007, tilt: -0.4711}, next: c}\n"
                             "      c: {look_at: {pan: zero, tilt: 0}, next: go}\n"
                             "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"),
            "p.flow.yaml:8:26: error[param]: pan -3.1 is outside the PR2's range -3.007..3.007 rad\n"
            "p.flow.yaml:8:38: error[param]: tilt 1.5 is outside the PR2's range -0.471238..1.39626 rad\n"
            "p.flow.yaml:10:26: error[param]: pan must be a number, not 'zero'\n");
}

TEST(ParamRuleTest, NavigateNeedsExactlyOneGoal) {
  EXPECT_EQ(
      Diagnose(kHead +
               "    start: a\n"
               "    nodes:\n"
               "      a: {navigate: {to: a, pose: [0, 0, 0]}, outputs: {success: b, failure: b}}\n"
               "      b: {navigate: {pose: [0, 0, 0, 0]}, outputs: {success: c, failure: c}}\n"
               "      c: {navigate: {pose: [0, '1', 0]}, outputs: {success: d, failure: d}}\n"
               "      d: {navigate: {pose: [0, 0, 0], by: [0, 0, 0]}, outputs: {success: e, failure: e}}\n"
               "      e: {navigate: {by: [0.1, 0]}, outputs: {success: f, failure: f}}\n"
               "      f: {navigate: {by: [6, 0, 0]}, outputs: {success: g, failure: g}}\n"
               "      g: {navigate: {by: [0, 0, -3.5]}, outputs: {success: h, failure: h}}\n"
               "      h: {navigate: {by: [-0.2, .nan, 0]}, outputs: {success: ok, failure: ok}}\n"
               "      ok: success\n"),
      "p.flow.yaml:8:21: error[param]: navigate needs exactly one of 'to: <location>', 'pose: [x, y, yaw]' "
      "and 'by: [dx, dy, dyaw]'\n"
      "p.flow.yaml:9:28: error[param]: pose must be 3 numbers [x, y, yaw], not 4\n"
      "p.flow.yaml:10:32: error[param]: pose must be a number, not '1'\n"
      "p.flow.yaml:11:21: error[param]: navigate needs exactly one of 'to: <location>', 'pose: [x, y, yaw]' "
      "and 'by: [dx, dy, dyaw]'\n"
      "p.flow.yaml:12:26: error[param]: by must be 3 numbers [dx, dy, dyaw], not 2\n"
      "p.flow.yaml:13:26: error[param]: by moves at most 5 m along each axis, not [6, 0]\n"
      "p.flow.yaml:14:26: error[param]: by turns at most pi rad either way, not -3.5\n"
      "p.flow.yaml:15:33: error[param]: by must be a number, not '.nan'\n");
}

TEST(ParamRuleTest, NavigateByIsARelativeMove) {
  MemoryFiles files;
  LoadResult result = ParseProgram(kHead +
                                       "    start: back\n"
                                       "    nodes:\n"
                                       "      back: {navigate: {by: [-0.2, 0.05, 0.3]}, "
                                       "outputs: {success: ok, failure: ok}}\n"
                                       "      ok: success\n",
                                   "p.flow.yaml", files.Options());
  ASSERT_TRUE(result.program) << result.diagnostics.FormatAll();
  const auto& params = std::get<NavigateParams>(result.program->graphs[0].FindNode("back")->params);
  EXPECT_FALSE(params.location);
  EXPECT_FALSE(params.pose);
  EXPECT_EQ(params.by, (std::array<double, 3>{-0.2, 0.05, 0.3}));
}

TEST(ParamRuleTest, SimilarityMustBePositive) {
  EXPECT_EQ(Diagnose(kHead + "    start: grab\n"
                             "    nodes:\n"
                             "      grab:\n"
                             "        manipulate: {action: grab, similarity: -0.01}\n"
                             "        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}\n"
                             "      ok: success\n"),
            "p.flow.yaml:9:48: error[param]: similarity must be greater than 0 m, not -0.01\n");
}

TEST(ParamRuleTest, CallTargetMustBeAName) {
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {call: {graph: main}, outputs: {success: ok, failure: ok}}\n"
                             "      ok: success\n"),
            "p.flow.yaml:8:18: error[param]: call must name a graph, an import or <import>.<graph>, not a "
            "mapping\n");
}

TEST(MainRuleTest, MainNamesAGraphOfTheFile) {
  EXPECT_EQ(Diagnose("roboflow: 1\nname: p\nmain: start\ngraphs:\n  main:\n"
                     "    start: go\n"
                     "    nodes:\n"
                     "      go: {navigate: {to: a}, outputs: {success: ok, failure: ok}}\n"
                     "      ok: success\n"),
            "p.flow.yaml:3:7: error[call]: main graph 'start' is not a graph of this file\n");
}

TEST(NoCascadeTest, BrokenNodeDoesNotMakeOthersUnreachable) {
  // `go`'s outputs cannot be read, so whether `ok` has an incoming edge is
  // unknown: only the one syntax error is reported.
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: [ok]}\n"
                             "      ok: success\n"),
            "p.flow.yaml:8:40: error[syntax]: outputs of node 'go' must be a mapping of output names to node "
            "names, not a sequence\n");
}

TEST(NoCascadeTest, MisspeltOutputStillCountsAsAnEdge) {
  EXPECT_EQ(Diagnose(kHead + "    start: go\n"
                             "    nodes:\n"
                             "      go: {navigate: {to: a}, outputs: {sucess: ok, failure: bad}}\n"
                             "      ok: success\n"
                             "      bad: failure\n"),
            "p.flow.yaml:8:40: error[R4-outputs]: output 'success' of node 'go' is not wired\n"
            "p.flow.yaml:8:41: error[R4-outputs]: navigate has no output 'sucess' (its outputs: success, "
            "failure)\n");
}

}  // namespace
}  // namespace roboflow::lang
