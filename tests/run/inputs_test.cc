// Loading a job's actions and checking a program against its scenario,
// before any simulation.

#include "roboflow/run/inputs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/test_support/temp_dir.h"

namespace roboflow::run {
namespace {

using ::testing::HasSubstr;

constexpr const char* kProgram = R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: kitchen}
        outputs: {success: grab, failure: done}
      grab:
        manipulate: {action: grab}
        outputs: {success: again, not_found: done, unreachable: done, failure: done}
      again:
        manipulate: {action: grab}
        outputs: {success: done, not_found: done, unreachable: done, failure: done}
      done: success
)";

constexpr const char* kScenario = R"(roboflow_scenario: 1
name: small
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
locations:
  table_1: [0.0, 0.0, 0.0]
events:
  - {after_node: {node: put}, move: {object: b1, surface: table_1, at: [0.1, 0.1]}}
  - {after_node: {node: main/grab, count: 2}, move: {object: b1, surface: table_1, at: [0.1, 0.1]}}
)";

class InputsTest : public ::testing::Test {
 protected:
  lang::Program Program(const std::string& action_text) {
    dir_.Write("actions/grab.action.yaml", action_text);
    // The header check only: LoadProgramActions checks the actions in full.
    lang::LoadResult loaded = lang::LoadProgram(dir_.Write("p.flow.yaml", kProgram));
    EXPECT_TRUE(loaded.program) << loaded.diagnostics.FormatAll();
    return loaded.program ? std::move(*loaded.program) : lang::Program{};
  }

  test_support::TempDir dir_;
};

TEST_F(InputsTest, LoadsEachActionOnceByItsFile) {
  const lang::Program program = Program(test_support::ActionFileText("grab"));
  core::DiagnosticSink sink;
  const procedures::ActionLibrary library = LoadProgramActions(program, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.FormatAll();
  ASSERT_EQ(library.size(), 1u);
  EXPECT_EQ(library.begin()->first, (dir_ / "actions" / "grab.action.yaml").lexically_normal());
  EXPECT_EQ(library.begin()->second.name, "grab");
  EXPECT_EQ(library.begin()->second.steps.size(), 2u);
}

TEST_F(InputsTest, AnInvalidActionIsReportedOnceAtTheFirstNodeNamingIt) {
  std::string action = test_support::ActionFileText("grab");
  action.replace(action.find("{dims: [0.05, 0.05, 0.05]}"), 26, "{}");
  const lang::Program program = Program(action);
  core::DiagnosticSink sink;
  EXPECT_TRUE(LoadProgramActions(program, sink).empty());
  const std::string text = sink.FormatAll();
  EXPECT_THAT(text, HasSubstr((dir_ / "p.flow.yaml").string() +
                              ":12:30: error[action]: manipulate node "
                              "'main/grab' names action 'grab', whose file " +
                              (dir_ / "actions" / "grab.action.yaml").string() + " is not valid\n"));
  EXPECT_EQ(text.find("main/again"), std::string::npos);
}

TEST_F(InputsTest, LocationsAndEventNodesMustBeTheOtherFilesOnes) {
  const lang::Program program = Program(test_support::ActionFileText("grab"));
  const scenario::ScenarioLoadResult scene = scenario::ParseScenario(kScenario, dir_ / "s.scenario.yaml");
  ASSERT_TRUE(scene.scenario) << scene.diagnostics.FormatAll();
  core::DiagnosticSink sink;
  CheckProgramAgainstScenario(program, *scene.scenario, sink);
  EXPECT_EQ(sink.FormatAll(), (dir_ / "p.flow.yaml").string() +
                                  ":9:19: error[run]: navigate node 'main/go' goes to location "
                                  "'kitchen', which scenario 'small' (" +
                                  (dir_ / "s.scenario.yaml").string() +
                                  ") does not have (its locations: table_1)\n" +
                                  (dir_ / "s.scenario.yaml").string() +
                                  ":11:5: error[run]: after_node event names node 'put', which "
                                  "program 'p' (" +
                                  (dir_ / "p.flow.yaml").string() + ") does not have\n");
}

}  // namespace
}  // namespace roboflow::run
