// The ways a run ends other than the blocks_in_box scenarios' (those are in
// run_e2e_test.cc): budgets give `timeout`, unstable physics `sim_error`, a
// block taken away before the grasp a `failure` of the grasp check, a
// navigation goal inside the table a `failure` of the planner. Each on a
// copy of the one-block scenario with one change, short horizons.

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/core/exit_codes.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/lang/parser.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/run/inputs.h"
#include "roboflow/run/job.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/test_support/mujoco_warnings.h"
#include "roboflow/world/compose.h"
#include "run_files.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using procedures::SimOptions;
using procedures::SimWorld;
using ::testing::HasSubstr;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

using testing::ReadAll;

fs::path Scratch() {
  return testing::FreshFolder("scratch_outcomes",
                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

// A blocks_in_box scenario with `from` replaced by `to` (which must occur).
fs::path EditedScenario(const fs::path& folder, const std::string& from, const std::string& to,
                        const std::string& scenario = "one_block.scenario.yaml") {
  std::string text = ReadAll(kScenarios / scenario);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path file = folder / "edited.scenario.yaml";
  std::ofstream(file) << text;
  return file;
}

RunReport RunIn(const fs::path& folder, const fs::path& program, const fs::path& scenario) {
  RunRequest request;
  request.program = program;
  request.scenario = scenario;
  request.out = folder / "out";
  return RunJob(request);
}

std::vector<json> Trace(const fs::path& folder) {
  return testing::TraceLines(folder / "out" / "trace.jsonl");
}

TEST(RunOutcomes, TransitionBudgetIsATimeout) {
  const fs::path folder = Scratch();
  const RunReport run = RunIn(folder, kScenarios / "blocks_in_box.flow.yaml",
                              EditedScenario(folder, "transitions: 100", "transitions: 2"));
  EXPECT_EQ(run.exit_code, core::kExitCheckFailed) << run.result.dump(2);
  EXPECT_EQ(run.result["status"], "timeout");
  EXPECT_TRUE(run.result["result"].is_null());
  EXPECT_EQ(run.result["transitions"], 2);
  EXPECT_EQ(run.result["expected"], false);
  EXPECT_THAT(run.result["error"].get<std::string>(), HasSubstr("2"));
  EXPECT_THAT(run.verdict, HasSubstr("status timeout"));
  EXPECT_EQ(Trace(folder).size(), 2u);
}

TEST(RunOutcomes, SimulatedTimeBudgetIsATimeoutDuringTheProcedure) {
  const fs::path folder = Scratch();
  const RunReport run = RunIn(folder, kScenarios / "blocks_in_box.flow.yaml",
                              EditedScenario(folder, "sim_time: 300", "sim_time: 3"));
  EXPECT_EQ(run.exit_code, core::kExitCheckFailed) << run.result.dump(2);
  EXPECT_EQ(run.result["status"], "timeout");
  EXPECT_THAT(run.result["error"].get<std::string>(),
              HasSubstr("simulated-time budget of 3 s spent (during main/put_block)"));
  EXPECT_NEAR(run.result["sim_time"].get<double>(), 3.0, 0.01);
}

// issue 17 item 5: an event that would put an object inside another (here
// b1 into the box's wall) cannot drive the physics unstable: the placement
// is refused before the state is touched, and the run ends at once as an
// `error` naming the event's line and the item in the way, at the time it
// fired; no reset, no hang. (Physics that does go unstable is
// UnstablePhysicsIsASimError below.)
TEST(RunOutcomes, AnEventPuttingAnObjectInsideAnotherEndsTheRunAtTheEvent) {
  const fs::path folder = Scratch();
  const fs::path scenario = EditedScenario(
      folder, "goal:", "events:\n  - {at_time: 0.5, move: {object: b1, pos: [0.86, -0.35, 0.8]}}\ngoal:");
  const RunReport run = RunIn(folder, kScenarios / "blocks_in_box.flow.yaml", scenario);
  EXPECT_EQ(run.exit_code, core::kExitInternalError) << run.result.dump(2);
  EXPECT_EQ(run.result["status"], "error");
  EXPECT_EQ(run.result["error"],
            "the scenario's event at " + scenario.string() +
                ":21:5 (at_time 0.5: move b1) could not be applied: the spot for 'b1' is "
                "taken by 'bin' (during main/look_down)");
  EXPECT_NEAR(run.result["sim_time"].get<double>(), 0.5, 0.003);
  EXPECT_EQ(run.result["transitions"], 1);
}

// The block is moved away (a scenario event at 3 s) after the robot perceived
// it and while the hand approaches: the gripper closes on nothing, the
// grasp check fails, the program takes the failure edge.
TEST(RunOutcomes, BlockTakenAwayBeforeTheGraspIsAFailedGrasp) {
  const fs::path folder = Scratch();
  const RunReport run = RunIn(
      folder, kScenarios / "blocks_in_box.flow.yaml",
      EditedScenario(folder, "goal:",
                     "events:\n  - {at_time: 3.0, move: {object: b1, surface: table_1, at: [-0.15, 0.3]}}\n"
                     "goal:"));
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.diagnostics.FormatAll() << run.result.dump(2);
  EXPECT_EQ(run.result["result"], "failure");
  EXPECT_EQ(run.result["goal"], "fail");
  ASSERT_EQ(run.result["events"].size(), 1u) << run.result.dump(2);
  const std::vector<json> trace = Trace(folder);
  ASSERT_EQ(trace.size(), 3u);
  const json& put = trace[1];
  EXPECT_EQ(put["output"], "failure");
  EXPECT_EQ(put["details"]["failed_check"], "grasp") << put["details"].dump(2);
  EXPECT_EQ(put["details"]["events"].size(), 1u);
  EXPECT_EQ(put["details"]["moves"].back()["grasp"]["outcome"], "empty") << put["details"].dump(2);
}

// From afar, a location inside the table: the planner finds no path,
// navigate fails before the base moves, and go_and_put takes its failure
// edge.
TEST(RunOutcomes, NavigationGoalInsideTheTableHasNoPath) {
  const fs::path folder = Scratch();
  const RunReport run = RunIn(folder, kScenarios / "go_and_put.flow.yaml",
                              EditedScenario(folder, "table_1: [0.0, 0.0, 0.0]", "table_1: [0.75, 0.0, 0.0]",
                                             "from_afar.scenario.yaml"));
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.diagnostics.FormatAll() << run.result.dump(2);
  EXPECT_EQ(run.result["result"], "failure");
  const std::vector<json> trace = Trace(folder);
  ASSERT_EQ(trace.size(), 2u);
  EXPECT_EQ(trace[0]["kind"], "navigate");
  EXPECT_EQ(trace[0]["output"], "failure");
  EXPECT_EQ(trace[0]["details"]["failed_check"], "no_path") << trace[0]["details"].dump(2);
  EXPECT_FALSE(trace[0]["details"]["reason"].get<std::string>().empty());
}

// Standing at the table as the standard layout has it (11.6 cm between the
// base and the table's edge), the left arm's tuck sweeps into the table: the
// navigator undoes the tuck moves, backs off 0.3 m, tucks, drives to a goal
// 0.8 m behind the start (out in the open, away from all furniture: still on
// the map) and untucks.
TEST(RunOutcomes, NavigatingAwayFromTheTableBacksOffToTuck) {
  const fs::path folder = Scratch();
  std::ofstream(folder / "away.flow.yaml") << "roboflow: 1\nname: away\nmain: main\ngraphs:\n  main:\n"
                                              "    start: go\n    nodes:\n      go:\n"
                                              "        navigate: {to: away}\n"
                                              "        outputs: {success: ok, failure: bad}\n"
                                              "      ok: success\n      bad: failure\n";
  const RunReport run =
      RunIn(folder, folder / "away.flow.yaml",
            EditedScenario(folder, "locations:\n", "locations:\n  away: [-0.8, 0.0, 0.0]\n"));
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.diagnostics.FormatAll() << run.result.dump(2);
  EXPECT_EQ(run.result["result"], "success");
  const std::vector<json> trace = Trace(folder);
  ASSERT_EQ(trace.size(), 2u);
  const json& navigation = trace[0]["details"]["navigation"];
  EXPECT_EQ(navigation["outcome"], "success") << navigation.dump(2);
  EXPECT_TRUE(navigation["arms_tucked"].get<bool>());
  EXPECT_NEAR(navigation["backed_off"].get<double>(), 0.3, 0.01);
  EXPECT_THAT(navigation["back_off_reason"].get<std::string>(),
              HasSubstr("the left arm was obstructed tucking (stage 3 of 6, to its tucked pose;"));
  EXPECT_LT(navigation["final_position_error"].get<double>(), 0.05);
  for (const json& stage : trace[0]["details"]["untuck"]) EXPECT_EQ(stage["outcome"], "reached") << stage;
}

// MuJoCo's own instability check (a NaN in the state, as a blow-up leaves
// it) ends the run with sim_error and the stepper's message; the world
// stops at the step it happened.
TEST(RunOutcomes, UnstablePhysicsIsASimError) {
  scenario::ScenarioLoadResult loaded = scenario::LoadScenario(kScenarios / "one_block.scenario.yaml");
  ASSERT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  world::ComposeResult composed = world::ComposeWorld(*loaded.scenario);
  ASSERT_TRUE(composed.world) << composed.diagnostics.FormatAll();
  lang::LoadResult program = lang::LoadProgram(kScenarios / "blocks_in_box.flow.yaml", ProgramLoadOptions());
  ASSERT_TRUE(program.program) << program.diagnostics.FormatAll();
  core::DiagnosticSink sink;
  const SimOptions options;
  SimWorld sim(*composed.world, *loaded.scenario, LoadProgramActions(*program.program, sink), options);
  ASSERT_FALSE(sink.has_errors()) << sink.FormatAll();

  const int block_joint = mj_name2id(sim.model(), mjOBJ_JOINT, "b1");
  ASSERT_GE(block_joint, 0);
  sim.data()->qvel[sim.model()->jnt_dofadr[block_joint]] = std::numeric_limits<double>::quiet_NaN();
  const test_support::AllowMujocoWarnings expected_warning;
  const interpreter::RunOutcome outcome = interpreter::Interpreter(*program.program).Run(sim, {});
  EXPECT_EQ(outcome.status, interpreter::RunStatus::kSimError);
  EXPECT_THAT(outcome.error, HasSubstr("simulation unstable at t="));
  EXPECT_EQ(outcome.transitions, 1);
}

}  // namespace
}  // namespace roboflow::run
