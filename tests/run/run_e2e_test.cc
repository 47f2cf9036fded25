// End to end, on the real simulation (few and purposeful: each run costs
// seconds): the blocks_in_box loop on the one-block scenario, run twice for
// determinism; every scenario of scenarios/blocks_in_box ending the way the
// issue asks (and its `expect` says); a demonstration recorded and its
// program run; and the navigation retry of scenarios/nav_retry.

#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/lang/parser.h"
#include "roboflow/run/demo_recorder.h"
#include "roboflow/run/inputs.h"
#include "roboflow/run/job.h"
#include "run_files.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

using testing::ReadAll;
using testing::TraceLines;

fs::path Scratch(const std::string& name) { return testing::FreshFolder("scratch_e2e", name); }

// The paper's loop on one block: look, put it into the box, look, nothing
// left (the block in the box is the box's content), success; the goal agrees.
// The same job twice writes the same trace and record, bit for bit, apart
// from the wall-clock time.
TEST(RunEndToEnd, OneBlockIntoTheBoxAndTheSameRunTwiceIsIdentical) {
  const fs::path folder = Scratch("one_block");
  RunRequest request;
  request.program = kScenarios / "blocks_in_box.flow.yaml";
  request.scenario = kScenarios / "one_block.scenario.yaml";
  request.seed = 1;
  request.out = folder / "a";
  request.images = true;
  request.video = true;
  const RunReport first = RunJob(request);
  ASSERT_EQ(first.exit_code, core::kExitOk) << first.diagnostics.FormatAll() << first.result.dump(2);
  request.out = folder / "b";
  const RunReport second = RunJob(request);
  ASSERT_EQ(second.exit_code, core::kExitOk) << second.result.dump(2);

  const json result = json::parse(ReadAll(folder / "a" / "result.json"));
  EXPECT_EQ(result["status"], "ok");
  EXPECT_EQ(result["result"], "success");
  EXPECT_EQ(result["goal"], "pass");
  EXPECT_EQ(result["expected"], true);
  EXPECT_EQ(result["transitions"], 5);
  EXPECT_EQ(
      result["edges"],
      json({{"main/look_down.done", 2}, {"main/put_block.success", 1}, {"main/put_block.not_found", 1}}));
  EXPECT_GT(result["sim_time"].get<double>(), 5.0);
  EXPECT_EQ(result["steps"].get<double>(), std::round(result["sim_time"].get<double>() / 0.002));
  EXPECT_EQ(result["versions"]["mujoco"], "2.2.2");
  EXPECT_EQ(first.verdict.rfind(
                "blocks_in_box: status ok, program success, goal pass, expected yes (5 transitions", 0),
            0u)
      << first.verdict;

  // Determinism.
  EXPECT_EQ(ReadAll(folder / "a" / "trace.jsonl"), ReadAll(folder / "b" / "trace.jsonl"));
  EXPECT_EQ(WithoutWallClock(first.result).dump(), WithoutWallClock(second.result).dump());
  json a = json::parse(ReadAll(folder / "a" / "result.json"));
  json b = json::parse(ReadAll(folder / "b" / "result.json"));
  a.erase("wall_time");
  b.erase("wall_time");
  EXPECT_EQ(a, b);

  // The head camera goes through the Kinect model by default; `--sensor
  // ideal` runs the same job on the renderer's exact frames: a different job
  // id, the same outcome, other perceived numbers.
  EXPECT_EQ(result["sensor"], "kinect");
  request.out = folder / "ideal";
  request.images = request.video = false;
  request.sensor = perception::SensorModel::kIdeal;
  const RunReport ideal = RunJob(request);
  ASSERT_EQ(ideal.exit_code, core::kExitOk) << ideal.result.dump(2);
  EXPECT_EQ(ideal.result["sensor"], "ideal");
  EXPECT_NE(ideal.result["job"], result["job"]);
  EXPECT_EQ(ideal.result["result"], "success");
  EXPECT_EQ(ideal.result["goal"], "pass");
  const std::vector<json> ideal_trace = TraceLines(folder / "ideal" / "trace.jsonl");
  const std::vector<json> kinect_trace = TraceLines(folder / "a" / "trace.jsonl");
  ASSERT_GE(ideal_trace.size(), 2u);
  EXPECT_NE(ideal_trace[1]["details"]["perception"]["objects"],
            kinect_trace[1]["details"]["perception"]["objects"]);

  // Trace images: observer and head frames of the start and of every
  // transition, listed in the trace, a contact sheet and a video; the same
  // job draws the same pictures.
  EXPECT_EQ(result["images"], "images/");
  ASSERT_TRUE(result.contains("video")) << result.dump(2);
  EXPECT_GT(fs::file_size(folder / "a" / result["video"].get<std::string>()), 10000u);
  EXPECT_TRUE(fs::exists(folder / "a" / "images" / "contact_sheet.png"));
  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(folder / "a" / "images")) {
    if (entry.path().extension() != ".png") continue;
    ++pngs;
    EXPECT_EQ(ReadAll(entry.path()), ReadAll(folder / "b" / "images" / entry.path().filename()))
        << entry.path().filename();
  }
  EXPECT_EQ(pngs, 2 * 6 + 1);  // (overview + head) x (start + 5 transitions) + the sheet

  // What the trace says about the successful manipulation.
  const std::vector<json> trace = TraceLines(folder / "a" / "trace.jsonl");
  ASSERT_EQ(trace.size(), 5u);
  for (const json& line : trace) EXPECT_EQ(line["images"].size(), 2u) << line.dump();
  EXPECT_TRUE(fs::exists(folder / "a" / trace[1]["images"][0].get<std::string>())) << trace[1]["images"];
  const json& put = trace[1];
  EXPECT_EQ(put["node"], "put_block");
  EXPECT_EQ(put["output"], "success");
  EXPECT_LT(put["sim_start"].get<double>(), put["sim_end"].get<double>());
  const json& details = put["details"];
  EXPECT_TRUE(details["failed_check"].is_null());
  EXPECT_EQ(details["perception"]["status"], "ok");
  ASSERT_EQ(details["perception"]["objects"].size(), 2u);  // the block and the box
  ASSERT_EQ(details["assignment"].size(), 2u);
  for (const json& match : details["assignment"]) {
    EXPECT_TRUE(match["matched"].get<bool>()) << match;
    // Through the Kinect model (11 mm measured for the bin; the threshold is 75 mm).
    EXPECT_LT(match["dissimilarity"].get<double>(), 0.02) << match;
  }
  ASSERT_EQ(details["ik"].size(), 6u);
  for (const json& ik : details["ik"]) EXPECT_TRUE(ik["reachable"].get<bool>()) << ik;
  ASSERT_EQ(details["moves"].size(), 6u);
  EXPECT_EQ(details["moves"][1]["grasp"]["outcome"], "object");
  EXPECT_EQ(details["moves"][4]["gripper"], "open");
  // The last look finds the block inside the box: a content, not a landmark.
  const json& last = trace[3]["details"];
  EXPECT_EQ(trace[3]["output"], "not_found");
  EXPECT_EQ(last["failed_check"], "landmarks_present");
  EXPECT_EQ(last["contained"].size(), 1u);
}

// Each blocks_in_box scenario ends as the issue asks, for the reason it asks:
// the test names the program result, the goal, and the output and failed
// check of the last manipulation itself (not only the scenario's `expect`,
// which it checks too), so a scenario that drifts into passing for another
// reason fails here.
struct ScenarioCase {
  const char* program;
  const char* scenario;
  const char* result;
  const char* goal;
  const char* last_manipulation;  // output of the last put_block
  const char* failed_check;       // of that manipulation; "" for none
  // Whether the run meets the scenario's `expect`: false for a known
  // failure of the program that the scenario's task states (named here).
  bool expected = true;
};

void PrintTo(const ScenarioCase& c, std::ostream* out) { *out << c.scenario; }

class BlocksInBoxScenario : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(BlocksInBoxScenario, EndsAsItsExpectSays) {
  const ScenarioCase& c = GetParam();
  RunRequest request;
  request.program = kScenarios / c.program;
  request.scenario = kScenarios / c.scenario;
  request.seed = 0;
  // One folder per case: ctest runs the cases in parallel.
  request.out = Scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const RunReport run = RunJob(request);
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.diagnostics.FormatAll() << run.result.dump(2);
  EXPECT_EQ(run.result["status"], "ok");
  EXPECT_EQ(run.result["result"], c.result) << run.verdict;
  EXPECT_EQ(run.result["goal"], c.goal) << run.result["goal_checks"].dump(2);
  EXPECT_EQ(run.result["expected"], c.expected) << run.verdict;

  const std::vector<json> trace = TraceLines(*request.out / "trace.jsonl");
  const json* last = nullptr;
  for (const json& line : trace)
    if (line["node"] == "put_block") last = &line;
  ASSERT_NE(last, nullptr);
  EXPECT_EQ((*last)["output"], c.last_manipulation) << (*last)["details"].dump(2);
  if (std::string(c.failed_check).empty()) {
    EXPECT_TRUE((*last)["details"]["failed_check"].is_null()) << (*last)["details"].dump(2);
  } else {
    EXPECT_EQ((*last)["details"]["failed_check"], c.failed_check) << (*last)["details"].dump(2);
  }
  // three_blocks: the straight joint-space approach to the first block
  // would press the right elbow on the table's edge; it is planned around
  // (docs/control.md "Planned moves") and all three blocks go into the box
  // (the goal's `inside` checks, above).
  if (std::string(c.scenario) == "three_blocks.scenario.yaml") {
    EXPECT_EQ(run.result["edges"]["main/put_block.success"], 3) << run.result.dump(2);
    const json* first = nullptr;
    for (const json& line : trace)
      if (line["node"] == "put_block" && first == nullptr) first = &line;
    ASSERT_NE(first, nullptr);
    const json& approach = (*first)["details"]["moves"][0];
    EXPECT_EQ(approach["path"]["status"], "planned") << approach.dump(2);
    EXPECT_EQ(approach["path"]["collision"]["other"], "table_1") << approach.dump(2);
  }
  // The grasp taught for a 5 cm block would bring the forearm within the
  // planner's clearance of the 15 cm one: known before any motion.
  if (std::string(c.scenario) == "raised_similarity/big_block.scenario.yaml") {
    EXPECT_THAT(
        (*last)["details"]["reason"].get<std::string>(),
        ::testing::MatchesRegex("step 2: no collision-free path for the right arm: the goal collides: "
                                "r_forearm_link is 0\\.0[0-9]+ m from perceived object [0-9]+ \\(b1\\).*"));
  }
  // A navigation drives with the arms tucked and brings them back before
  // the manipulation: every untucking stage reached its pose.
  if (std::string(c.failed_check) == "reachable") {
    EXPECT_THAT(
        (*last)["details"]["reason"].get<std::string>(),
        ::testing::HasSubstr("step 4 (relative to bin) is out of the right arm's reach: the target at ["));
  }
  // The cart rolled into the way is seen by the laser and driven around.
  if (std::string(c.scenario) == "cart_in_the_way.scenario.yaml") {
    const json& navigation = trace.front()["details"]["navigation"];
    EXPECT_GT(navigation["laser_cells"].get<int>(), 0) << navigation.dump(2);
    EXPECT_GT(navigation["driven_length"].get<double>(), 2.3) << navigation.dump(2);  // 2 m straight
  }
  if (std::string(c.scenario) == "block_added_mid_run.scenario.yaml") {
    EXPECT_EQ(run.result["events"].size(), 1u) << run.result.dump(2);
    EXPECT_EQ(run.result["edges"]["main/put_block.success"], 2) << run.result.dump(2);
  }
  for (const json& line : trace) {
    if (line["kind"] != "navigate") continue;
    EXPECT_EQ(line["output"], "success") << line["details"].dump(2);
    ASSERT_EQ(line["details"]["untuck"].size(), 6u) << line["details"].dump(2);
    for (const json& stage : line["details"]["untuck"]) EXPECT_EQ(stage["outcome"], "reached") << stage;
  }
}

INSTANTIATE_TEST_SUITE_P(
    DefaultSuite, BlocksInBoxScenario,
    ::testing::Values(ScenarioCase{"blocks_in_box.flow.yaml", "zero_blocks.scenario.yaml", "success", "pass",
                                   "not_found", "landmarks_present"},
                      ScenarioCase{"blocks_in_box.flow.yaml", "three_blocks.scenario.yaml", "success", "pass",
                                   "not_found", "landmarks_present"},
                      ScenarioCase{"blocks_in_box.flow.yaml", "five_blocks.scenario.yaml", "success", "pass",
                                   "not_found", "landmarks_present"},
                      // The 15 cm block is no match for the 5 cm landmark: left on the table.
                      ScenarioCase{"blocks_in_box.flow.yaml", "big_block.scenario.yaml", "success", "fail",
                                   "not_found", "landmarks_present"},
                      // Matched with the raised threshold, it is too big to grasp: the arm
                      // cannot get there without touching it.
                      ScenarioCase{"blocks_in_box_similar.flow.yaml",
                                   "raised_similarity/big_block.scenario.yaml", "failure", "fail",
                                   "unreachable", "collision_free"},
                      ScenarioCase{"blocks_in_box.flow.yaml", "bin_out_of_reach.scenario.yaml", "failure",
                                   "fail", "unreachable", "reachable"},
                      ScenarioCase{"blocks_in_box.flow.yaml", "block_out_of_view.scenario.yaml", "success",
                                   "fail", "not_found", "landmarks_present"},
                      // A block put down mid-run is taken too: the loop looks again.
                      ScenarioCase{"blocks_in_box.flow.yaml", "block_added_mid_run.scenario.yaml", "success",
                                   "pass", "not_found", "landmarks_present"},
                      ScenarioCase{"go_and_put.flow.yaml", "from_afar.scenario.yaml", "success", "pass",
                                   "not_found", "landmarks_present"},
                      ScenarioCase{"go_and_put.flow.yaml", "cart_in_the_way.scenario.yaml", "success", "pass",
                                   "not_found", "landmarks_present"}),
    [](const ::testing::TestParamInfo<ScenarioCase>& info) {
      std::string name = fs::path(info.param.scenario).stem().stem().string() + "_" +
                         fs::path(info.param.program).stem().stem().string();
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

// `roboflow demo`: the demonstration is recorded into an action relative to
// the perceived block and box (and the base for the last pose, far from
// both), and a default program that validates; that program, run on the demo
// scenario, puts the block into the box.
TEST(RunEndToEnd, ARecordedDemonstrationValidatesAndRuns) {
  const fs::path folder = Scratch("demo");
  for (const char* file : {"demo.demo.yaml", "demo.scenario.yaml"})
    fs::copy_file(kScenarios / file, folder / file);
  const DemoReport demo = RecordDemo({folder / "demo.demo.yaml", std::nullopt});
  ASSERT_EQ(demo.exit_code, 0) << demo.diagnostics.FormatAll();
  ASSERT_EQ(demo.actions.size(), 1u);

  const actions::ActionLoadResult action =
      actions::LoadAction(folder / "actions" / "block_to_box.action.yaml");
  ASSERT_TRUE(action.action) << action.diagnostics.FormatAll();
  EXPECT_EQ(action.diagnostics.diagnostics().size(), 0u) << action.diagnostics.FormatAll();
  ASSERT_EQ(action.action->landmarks.size(), 2u);
  EXPECT_EQ(action.action->landmarks[0].name, "b1");
  EXPECT_EQ(action.action->landmarks[1].name, "bin");
  // The recorder perceives through the Kinect model: its landmark dims are
  // a few mm off (3.6 mm measured; docs/perception.md gives the accuracy).
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR((*action.action->landmarks[0].dims)[k], 0.05, 0.006);
    EXPECT_NEAR((*action.action->landmarks[1].dims)[k], (std::array<double, 3>{0.22, 0.30, 0.12})[k], 0.006);
  }
  std::vector<std::string> frames;
  for (const actions::Step& step : action.action->steps) {
    frames.push_back(step.frame);
    EXPECT_TRUE(step.joints.has_value());
  }
  EXPECT_EQ(frames, (std::vector<std::string>{"b1", "b1", "b1", "bin", "bin", "base"}));
  // The grasp pose, measured: 15 mm above the block's centre as taught, to
  // within what the arm's tracking and the perceived frame allow.
  EXPECT_NEAR(action.action->steps[1].position[2], 0.015, 0.005);
  // The end relation, for verify: the block b1 in the box bin, as perceived
  // after the last pose (in the box: within its footprint, below its rim).
  ASSERT_TRUE(action.action->effect);
  EXPECT_EQ(action.action->effect->object, "b1");
  EXPECT_EQ(action.action->effect->relative_to, "bin");
  EXPECT_LT(std::abs(action.action->effect->position[0]), 0.15 - 0.025);
  EXPECT_LT(std::abs(action.action->effect->position[1]), 0.11 - 0.025);
  EXPECT_LT(action.action->effect->position[2], 0.0);

  const lang::LoadResult program =
      lang::LoadProgram(folder / "put_block_in_box.flow.yaml", ProgramLoadOptions());
  ASSERT_TRUE(program.program) << program.diagnostics.FormatAll();
  EXPECT_EQ(program.diagnostics.diagnostics().size(), 0u) << program.diagnostics.FormatAll();

  // Replayed with the effect check on: the block lands where the
  // demonstration's did, and the goal (ground truth) agrees.
  actions::Action verified = *action.action;
  verified.verify = true;
  {
    std::ofstream out(folder / "actions" / "block_to_box.action.yaml", std::ios::trunc);
    out << actions::WriteActionYaml(verified);
  }
  RunRequest request;
  request.program = folder / "put_block_in_box.flow.yaml";
  request.scenario = folder / "demo.scenario.yaml";
  request.out = folder / "run";
  const RunReport run = RunJob(request);
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.result.dump(2);
  EXPECT_EQ(run.result["result"], "success");
  EXPECT_EQ(run.result["goal"], "pass");
  std::ifstream trace(folder / "run" / "trace.jsonl");
  bool checked = false;
  for (std::string line; std::getline(trace, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    if (record["kind"] != "manipulate") continue;
    ASSERT_TRUE(record["details"].contains("effect")) << line;
    EXPECT_LE(record["details"]["effect"]["distance"].get<double>(), actions::kEffectTolerance);
    checked = true;
  }
  EXPECT_TRUE(checked);
}

// scenarios/nav_retry: a crate the static map does not have blocks the only
// corridor to the table. The program backs off (`navigate: {by: ...}`) and
// tries again, at most twice. Cleared while it backs off: the retry
// arrives; blocked for good: it gives up where it stands. The goal reads the
// base's true pose (robot_at) and that nothing was pushed (not_moved).
struct NavRetryCase {
  const char* scenario;
  const char* result;
  const char* goal;
  std::vector<std::string> outputs;  // of the navigate nodes, in order
};

class NavRetryScenario : public ::testing::TestWithParam<NavRetryCase> {};

void PrintTo(const NavRetryCase& c, std::ostream* out) { *out << c.scenario; }

TEST_P(NavRetryScenario, BacksOffAndTriesAgain) {
  const NavRetryCase& c = GetParam();
  const fs::path folder = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "nav_retry";
  RunRequest request;
  request.program = folder / "nav_retry.flow.yaml";
  request.scenario = folder / c.scenario;
  request.seed = 0;
  request.out = Scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const RunReport run = RunJob(request);
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.diagnostics.FormatAll() << run.result.dump(2);
  EXPECT_EQ(run.result["result"], c.result) << run.verdict;
  EXPECT_EQ(run.result["goal"], c.goal) << run.result["goal_checks"].dump(2);
  EXPECT_EQ(run.result["expected"], true) << run.verdict;
  const std::vector<json> trace = TraceLines(*request.out / "trace.jsonl");
  std::vector<std::string> outputs;
  std::optional<std::array<double, 3>> start;
  for (const json& line : trace) {
    if (line["kind"] != "navigate") continue;
    outputs.push_back(line["output"]);
    const json& d = line["details"];
    if (line["output"] == "failure") {
      EXPECT_EQ(d["failed_check"], "no_path") << d.dump(2);
      EXPECT_THAT(d["reason"].get<std::string>(), ::testing::HasSubstr("the goal is not reachable"));
    }
    const std::array<double, 3> was = d["navigation"]["start"].get<std::array<double, 3>>();
    if (!d.contains("by")) continue;
    // 30 cm straight back from where the base stood, in its own frame.
    EXPECT_EQ(d["by"], json({-0.3, 0.0, 0.0}));
    EXPECT_NEAR(d["goal"][0].get<double>(), was[0] - 0.3 * std::cos(was[2]), 1e-5) << d.dump(2);
    EXPECT_NEAR(d["goal"][1].get<double>(), was[1] - 0.3 * std::sin(was[2]), 1e-5) << d.dump(2);
    EXPECT_EQ(line["output"], "success") << d.dump(2);
    start = was;
  }
  EXPECT_EQ(outputs, c.outputs);
  ASSERT_TRUE(start.has_value());
  const json& robot_at = run.result["goal_checks"][0];
  EXPECT_EQ(robot_at["check"], "robot_at table_1");
  EXPECT_EQ(robot_at["pass"], std::string(c.goal) == "pass") << robot_at.dump();
}

INSTANTIATE_TEST_SUITE_P(NavRetry, NavRetryScenario,
                         ::testing::Values(NavRetryCase{"blocked_then_cleared.scenario.yaml",
                                                        "success",
                                                        "pass",
                                                        {"failure", "success", "success"}},
                                           NavRetryCase{
                                               "blocked_for_good.scenario.yaml",
                                               "failure",
                                               "fail",
                                               {"failure", "success", "failure", "success", "failure"}}),
                         [](const ::testing::TestParamInfo<NavRetryCase>& info) {
                           return fs::path(info.param.scenario).stem().stem().string();
                         });

}  // namespace
}  // namespace roboflow::run
