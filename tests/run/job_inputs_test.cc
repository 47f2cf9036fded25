// Bad inputs of `roboflow run` (run::RunJob): each is a clear,
// located error with exit code 3, found before any simulation starts, and
// still leaves a result.json with status "error".

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/core/exit_codes.h"
#include "roboflow/run/job.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path Scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::current_path() / "scratch" / info->name();
  fs::remove_all(folder);
  fs::create_directories(folder / "actions");
  return folder;
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

constexpr const char* kScenario = R"(roboflow_scenario: 1
name: small
robot: {base: [0, 0, 0], torso: 0.2, arms: untucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.0], size: [0.05, 0.05, 0.05], color: red}
locations:
  table_1: [0.0, 0.0, 0.0]
  door: [-1.0, 0.0, 3.14]
)";

constexpr const char* kAction = R"(roboflow_action: 1
name: grab
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.1], orientation: [1, 0, 0, 0], gripper: open}
)";

std::string Program(const std::string& first_node) {
  return "roboflow: 1\nname: p\nmain: main\ngraphs:\n  main:\n    start: first\n    nodes:\n      first: " +
         first_node +
         "\n      grab_it:\n        manipulate: {action: grab}\n"
         "        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}\n"
         "      done: success\n      failed: failure\n";
}

constexpr const char* kGoesToKitchen =
    "{navigate: {to: kitchen}, outputs: {success: grab_it, failure: failed}}";
constexpr const char* kLooks = "{look_at: {pan: 0, tilt: 0.9}, next: grab_it}";

RunReport RunIn(const fs::path& folder, const std::string& program, const std::string& scenario,
                bool with_out = true) {
  RunRequest request;
  request.program = folder / program;
  request.scenario = folder / scenario;
  if (with_out) request.out = folder / "out";
  return RunJob(request);
}

nlohmann::json ResultJson(const fs::path& folder) {
  std::ifstream in(folder / "out" / "result.json");
  return nlohmann::json::parse(in);
}

TEST(RunJobInputs, MissingProgramFile) {
  const fs::path folder = Scratch();
  Write(folder / "s.scenario.yaml", kScenario);
  const RunReport report = RunIn(folder, "missing.flow.yaml", "s.scenario.yaml");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.diagnostics.FormatAll(),
            (folder / "missing.flow.yaml").string() + ": error[io]: cannot read file: no such file\n");
  EXPECT_EQ(report.verdict, "error: the program is not valid (see the diagnostics above)");
  const nlohmann::json result = ResultJson(folder);
  EXPECT_EQ(result["status"], "error");
  EXPECT_TRUE(result["result"].is_null());
  EXPECT_THAT(result["error"].get<std::string>(), HasSubstr("cannot read file: no such file"));
}

TEST(RunJobInputs, MissingScenarioFile) {
  const fs::path folder = Scratch();
  Write(folder / "p.flow.yaml", Program(kLooks));
  Write(folder / "actions" / "grab.action.yaml", kAction);
  const RunReport report = RunIn(folder, "p.flow.yaml", "missing.scenario.yaml");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), HasSubstr((folder / "missing.scenario.yaml").string()));
  EXPECT_THAT(report.diagnostics.FormatAll(), HasSubstr("error["));
  EXPECT_EQ(report.verdict, "error: the scenario is not valid (see the diagnostics above)");
}

TEST(RunJobInputs, ProgramNamesALocationTheScenarioLacks) {
  const fs::path folder = Scratch();
  Write(folder / "p.flow.yaml", Program(kGoesToKitchen));
  Write(folder / "actions" / "grab.action.yaml", kAction);
  Write(folder / "s.scenario.yaml", kScenario);
  const RunReport report = RunIn(folder, "p.flow.yaml", "s.scenario.yaml");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.diagnostics.FormatAll(),
            (folder / "p.flow.yaml").string() +
                ":8:25: error[run]: navigate node 'main/first' goes to location 'kitchen', which scenario "
                "'small' (" +
                (folder / "s.scenario.yaml").string() + ") does not have (its locations: table_1, door)\n");
  EXPECT_EQ(ResultJson(folder)["status"], "error");
}

TEST(RunJobInputs, ActionLandmarkWithoutDims) {
  const fs::path folder = Scratch();
  Write(folder / "p.flow.yaml", Program(kLooks));
  std::string action = kAction;
  action.replace(action.find("{dims: [0.05, 0.05, 0.05]}"), 26, "{}");
  Write(folder / "actions" / "grab.action.yaml", action);
  Write(folder / "s.scenario.yaml", kScenario);
  const RunReport report = RunIn(folder, "p.flow.yaml", "s.scenario.yaml");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  const std::string text = report.diagnostics.FormatAll();
  EXPECT_THAT(text, HasSubstr((folder / "actions" / "grab.action.yaml").string() +
                              ":4:3: error[action]: landmark 'block' needs dims: [a, b, height] (a perceived "
                              "object's bounding box, m) or marker: ID (a fiducial)\n"));
  EXPECT_THAT(text, HasSubstr("error[action]: action file"));
  EXPECT_THAT(text, HasSubstr("is not valid"));
}

TEST(RunJobInputs, AfterNodeEventNamingNoNode) {
  const fs::path folder = Scratch();
  Write(folder / "p.flow.yaml", Program(kLooks));
  Write(folder / "actions" / "grab.action.yaml", kAction);
  Write(folder / "s.scenario.yaml", std::string(kScenario) +
                                        "events:\n  - {after_node: {node: put_block}, move: {object: b1, "
                                        "surface: table_1, at: [0.1, 0.1]}}\n");
  const RunReport report = RunIn(folder, "p.flow.yaml", "s.scenario.yaml");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(),
              HasSubstr(":13:5: error[run]: after_node event names node 'put_block', which program 'p' (" +
                        (folder / "p.flow.yaml").string() + ") does not have\n"));
}

TEST(RunJobInputs, BadSweepScalesAreRefusedBeforeAnyFileIsRead) {
  const fs::path folder = Scratch();
  auto refused = [&](scenario::SweepPoint sweep,
                     perception::SensorModel sensor = perception::SensorModel::kKinect) {
    RunRequest request;
    request.program = folder / "missing.flow.yaml";
    request.scenario = folder / "missing.scenario.yaml";
    request.sweep = sweep;
    request.sensor = sensor;
    const RunReport report = RunJob(request);
    EXPECT_EQ(report.exit_code, core::kExitBadInput);
    // result.json says so too, and names the value.
    EXPECT_EQ(report.result["sweep"].dump(), record::SweepJson(sweep).dump());
    return report.diagnostics.FormatAll();
  };
  scenario::SweepPoint point;
  point.friction = -1;
  EXPECT_EQ(refused(point), "--friction-scale: error[run]: must be in [0, 100], not -1\n");
  point = {};
  point.mass = 0;
  EXPECT_EQ(refused(point), "--mass-scale: error[run]: must be in (0, 100], not 0\n");
  point.mass = std::nan("");
  EXPECT_EQ(refused(point), "--mass-scale: error[run]: must be in (0, 100], not nan\n");
  point = {};
  point.sensor_noise = -0.5;
  EXPECT_EQ(refused(point), "--sensor-noise: error[run]: must be in [0, 100], not -0.5\n");
  point.sensor_noise = 2;
  EXPECT_EQ(refused(point, perception::SensorModel::kIdeal),
            "--sensor-noise: error[run]: scales the kinect sensor's noise; --sensor ideal has none\n");
}

TEST(RunJobInputs, NonPositiveSimilarityOrVideoIntervalAndImagesWithoutOut) {
  const fs::path folder = Scratch();
  RunRequest request;
  request.program = folder / "p.flow.yaml";
  request.scenario = folder / "s.scenario.yaml";
  request.sweep.similarity = -0.1;
  RunReport report = RunJob(request);
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.diagnostics.FormatAll(),
            "--similarity: error[run]: must be a positive distance in m, not -0.1\n");
  request.sweep.similarity.reset();
  request.images = true;
  report = RunJob(request);
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.diagnostics.FormatAll(), "--images: error[run]: needs --out DIR to write into\n");
  request.images = false;
  request.video_interval = 0.0;
  report = RunJob(request);
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_EQ(report.diagnostics.FormatAll(),
            "--video-interval: error[run]: must be a positive time in s, not 0\n");
}

}  // namespace
}  // namespace roboflow::run
