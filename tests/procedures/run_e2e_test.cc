// End to end, on the real simulation (few and purposeful: each run costs
// seconds): the blocks_in_box loop on the one-block scenario, run twice for
// determinism, and a demonstration recorded and its program run.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/lang/parser.h"
#include "roboflow/procedures/demo_recorder.h"
#include "roboflow/procedures/job.h"

namespace roboflow::procedures {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

fs::path Scratch(const std::string& name) {
  const fs::path folder = fs::current_path() / "scratch_e2e" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<json> TraceLines(const fs::path& file) {
  std::vector<json> lines;
  std::istringstream in(ReadAll(file));
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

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

  // What the trace says about the successful manipulation.
  const std::vector<json> trace = TraceLines(folder / "a" / "trace.jsonl");
  ASSERT_EQ(trace.size(), 5u);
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
    EXPECT_LT(match["dissimilarity"].get<double>(), 0.01) << match;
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
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR((*action.action->landmarks[0].dims)[k], 0.05, 0.003);
    EXPECT_NEAR((*action.action->landmarks[1].dims)[k], (std::array<double, 3>{0.22, 0.30, 0.12})[k], 0.003);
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

  const lang::LoadResult program =
      lang::LoadProgram(folder / "put_block_in_box.flow.yaml", ProgramLoadOptions());
  ASSERT_TRUE(program.program) << program.diagnostics.FormatAll();
  EXPECT_EQ(program.diagnostics.diagnostics().size(), 0u) << program.diagnostics.FormatAll();

  RunRequest request;
  request.program = folder / "put_block_in_box.flow.yaml";
  request.scenario = folder / "demo.scenario.yaml";
  const RunReport run = RunJob(request);
  ASSERT_EQ(run.exit_code, core::kExitOk) << run.result.dump(2);
  EXPECT_EQ(run.result["result"], "success");
  EXPECT_EQ(run.result["goal"], "pass");
}

}  // namespace
}  // namespace roboflow::procedures
