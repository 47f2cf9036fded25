// The demonstration recorder on the demo scene, a few poses each: what it
// stores (the pose as measured, relative to the nearest perceived landmark,
// else the base) and how a demonstration the robot cannot carry out is
// reported.

#include "roboflow/run/demo_recorder.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/actions/action.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/lang/parser.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kBlocksInBox = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

std::string Demo(const std::string& poses) {
  return "roboflow_demo: 1\nname: hover\nscenario: demo.scenario.yaml\nsteps:\n"
         "  - look_at: {pan: 0.0, tilt: 0.9}\n"
         "  - demonstrate:\n      action: hover\n      arm: right\n      "
         "poses:\n" +
         poses;
}

class DemoRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::copy_file(kBlocksInBox / "demo.scenario.yaml", dir_ / "demo.scenario.yaml"); }

  DemoReport Record(const std::string& poses) {
    return RecordDemo({dir_.Write("hover.demo.yaml", Demo(poses)), std::nullopt});
  }

  test_support::TempDir dir_;
};

TEST_F(DemoRecorderTest, StoresEachPoseRelativeToTheNearestPerceivedLandmarkOrTheBase) {
  const DemoReport report = Record(
      "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: "
      "[0, 1.0, 0], gripper: open}\n"
      "        - {relative_to: bin, position: [-0.3, -0.15, 0.35], rpy: "
      "[0, 1.0, 0], gripper: open}\n");
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  ASSERT_EQ(report.actions.size(), 1u);
  const actions::Action& action = report.actions[0];
  EXPECT_EQ(action.name, "hover");
  // The landmark is named after the scenario object nearest to where it was
  // perceived, with its perceived dims.
  ASSERT_EQ(action.landmarks.size(), 1u);
  EXPECT_EQ(action.landmarks[0].name, "b1");
  ASSERT_TRUE(action.landmarks[0].dims);
  // Perceived through the Kinect model (docs/perception.md: dims within a few
  // mm at this range; 3.6 mm measured here).
  for (double side : *action.landmarks[0].dims) EXPECT_NEAR(side, 0.05, 0.006);
  ASSERT_EQ(action.steps.size(), 2u);
  EXPECT_EQ(action.steps[0].frame, "b1");
  EXPECT_EQ(action.steps[1].frame, "base");
  // The first pose as measured: 8 cm behind and 18 cm above the block, to
  // within the arm's tracking and the perceived frame.
  EXPECT_NEAR(action.steps[0].position[0], -0.08, 0.01);
  EXPECT_NEAR(action.steps[0].position[2], 0.18, 0.01);
  for (const actions::Step& step : action.steps) {
    EXPECT_TRUE(step.joints) << step.frame;
    EXPECT_EQ(step.gripper, actions::Gripper::kOpen);
  }
  EXPECT_EQ(report.written,
            (std::vector<fs::path>{dir_ / "actions" / "hover.action.yaml", dir_ / "hover.flow.yaml"}));
  EXPECT_EQ(report.program_file, dir_ / "hover.flow.yaml");
  const lang::LoadResult program = lang::LoadProgram(report.program_file);
  ASSERT_TRUE(program.program) << program.diagnostics.FormatAll();
  EXPECT_GT(report.sim_time, 1.0);
}

// What each close did is stored with the step: a close on the block is a
// grasp, a close of the empty hand (to push with, say) is not; a step that
// stays closed is no close.
TEST_F(DemoRecorderTest, StoresWhetherEachCloseGraspedSomething) {
  const DemoReport report = Record(
      "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: closed, "
      "grasp: none}\n"
      "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}\n"
      "        - {relative_to: b1, position: [0.0, 0.0, 0.015], rpy: [0, 1.0, 0], gripper: closed}\n"
      "        - {relative_to: b1, position: [0.0, 0.0, 0.15], rpy: [0, 1.0, 0], gripper: closed}\n");
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  ASSERT_EQ(report.actions.size(), 1u);
  const std::vector<actions::Step>& steps = report.actions[0].steps;
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0].grasp, actions::Grasp::kNone);
  EXPECT_FALSE(steps[1].grasp.has_value());
  EXPECT_EQ(steps[2].grasp, actions::Grasp::kObject);
  EXPECT_FALSE(steps[3].grasp.has_value());
  // And it is in the file.
  const actions::ActionLoadResult written = actions::LoadAction(dir_ / "actions" / "hover.action.yaml");
  ASSERT_TRUE(written.action) << written.diagnostics.FormatAll();
  EXPECT_EQ(written.action->steps[0].grasp, actions::Grasp::kNone);
  EXPECT_EQ(written.action->steps[2].grasp, actions::Grasp::kObject);
}

TEST_F(DemoRecorderTest, APoseRelativeToNoObjectIsReportedAtThePose) {
  const DemoReport report = Record(
      "        - {relative_to: ghost, position: [0.0, 0.0, 0.2], rpy: "
      "[0, 1.0, 0], gripper: open}\n");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), HasSubstr("ghost"));
  EXPECT_TRUE(report.written.empty());
}

TEST_F(DemoRecorderTest, APoseOutOfReachIsReportedAtThePose) {
  const DemoReport report = Record(
      "        - {relative_to: b1, position: [0.0, 0.0, 1.5], rpy: [0, "
      "1.0, 0], gripper: open}\n");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), HasSubstr((dir_ / "hover.demo.yaml").string() +
                                                        ":10:11: error[demo]: the teacher's pose relative to "
                                                        "'b1' cannot be reached: no IK "
                                                        "solution for the right arm: "));
  EXPECT_TRUE(report.written.empty());
}

// The teacher pushes the hand down into the table beside the block: the
// pose is inside the table, so the arm cannot hold it. The planner's check
// of the goal refuses it before any motion (without it the arm stalled on
// the table's top, obstructed, and was refused for that); with allow_offset
// the arm is driven there anyway and stops on the table, as a teacher's
// would, and that is what is recorded.
const std::string kIntoTheTable =
    "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}\n"
    "        - {relative_to: b1, position: [0.0, 0.12, -0.06], rpy: [0, 1.0, 0], gripper: open";

TEST_F(DemoRecorderTest, APoseTheArmStalledShortOfIsRefusedAtThePose) {
  // With --images: the refused demonstration can be looked at.
  DemoRequest request{dir_.Write("hover.demo.yaml", Demo(kIntoTheTable + "}\n")), std::nullopt};
  request.images = true;
  const DemoReport report = RecordDemo(request);
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(),
              ::testing::MatchesRegex(
                  (dir_ / "hover.demo.yaml").string() +
                  ":11:11: error\\[demo\\]: the teacher's pose relative to 'b1' cannot be "
                  "reached: no collision-free path for the right arm: the goal collides: "
                  "r_gripper_[lr]_finger_link penetrates table_1 by [0-9.]+ m, and none of 8 other IK "
                  "solutions is free\n"));
  EXPECT_TRUE(report.written.empty());
  std::ifstream trace(dir_ / "trace.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(trace, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[1]["output"].is_null());
  EXPECT_THAT(lines[1]["details"]["error"].get<std::string>(),
              StartsWith("the teacher's pose relative to 'b1' cannot be reached"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "images" / "0002_main_step_2_overview.png"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "images" / "contact_sheet.png"));
}

// The check of every recorded pose against the teacher's, on poses: the
// arm's own reached check (control.md) judges against the IK target, this
// one against the pose the teacher asked for.
TEST(TeacherPoseOffset, MoreThanACentimetreOrFiveHundredthsOfARadianIsRefused) {
  control::Pose asked;
  asked.p = Eigen::Vector3d(0.6, -0.2, 0.9);
  control::Pose reached = asked;
  EXPECT_EQ(TeacherPoseOffset(asked, reached, "b1"), std::nullopt);
  reached.p.z() += 0.009;
  reached.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.049, Eigen::Vector3d::UnitY()));
  EXPECT_EQ(TeacherPoseOffset(asked, reached, "b1"), std::nullopt);
  reached.p.z() += 0.017;
  EXPECT_EQ(TeacherPoseOffset(asked, reached, "b1"),
            "the arm reached the teacher's pose relative to 'b1' only to within 0.026 m / 0.049 rad (at most "
            "0.01 m / 0.05 rad): the recorded pose would not be the one shown (did the arm stall?); move the "
            "pose, or say allow_offset: true to record where the arm got to");
  reached.p = asked.p;
  reached.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.06, Eigen::Vector3d::UnitX()));
  EXPECT_THAT(
      TeacherPoseOffset(asked, reached, "bin").value_or(""),
      StartsWith("the arm reached the teacher's pose relative to 'bin' only to within 0.000 m / 0.060 rad"));
}

TEST_F(DemoRecorderTest, AllowOffsetRecordsWhereTheArmGotTo) {
  const DemoReport report = Record(kIntoTheTable + ", allow_offset: true}\n");
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  ASSERT_EQ(report.actions.size(), 1u);
  const actions::Step& stalled = report.actions[0].steps[1];
  EXPECT_EQ(stalled.frame, "b1");
  // Recorded where the arm stopped, above the table: more than 1 cm above
  // the teacher's pose 6 cm below the block's centre (the table's top is
  // 2.5 cm below it).
  EXPECT_GT(stalled.position[2], -0.05);
  ASSERT_EQ(report.log.size(), 2u);
  EXPECT_GT(report.log[1]["poses"][1]["offset"]["position"].get<double>(), kTeacherPositionTolerance);
  EXPECT_EQ(report.log[1]["poses"][1]["allow_offset"], true);
}

TEST_F(DemoRecorderTest, ACloseOnNothingIsRefusedUnlessThePoseSaysGraspNone) {
  const std::string pose =
      "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: closed";
  const DemoReport refused = Record(pose + "}\n");
  EXPECT_EQ(refused.exit_code, core::kExitBadInput);
  EXPECT_THAT(refused.diagnostics.FormatAll(),
              ::testing::MatchesRegex((dir_ / "hover.demo.yaml").string() +
                                      ":10:11: error\\[demo\\]: the close at the teacher's pose relative to "
                                      "'b1' grasped nothing \\(gap 0\\.0[0-9]+ m\\); say grasp: none for a "
                                      "close on nothing on purpose \\(a closed hand to push with\\)\n"));
  EXPECT_TRUE(refused.written.empty());
  EXPECT_EQ(Record(pose + ", grasp: none}\n").exit_code, core::kExitOk);
  EXPECT_EQ(Record(pose + ", allow_offset: true}\n").exit_code, core::kExitOk);
}

// `--images`: the trace and the pictures of `run --images`, one transition
// per step, so that a demonstration can be looked at.
TEST_F(DemoRecorderTest, ImagesWriteATraceAndThePicturesOfRun) {
  DemoRequest request{
      dir_.Write("hover.demo.yaml", Demo("        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: "
                                         "[0, 1.0, 0], gripper: open}\n")),
      std::nullopt};
  request.images = true;
  const DemoReport report = RecordDemo(request);
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  ASSERT_EQ(report.trace, dir_ / "trace.jsonl");
  std::ifstream trace(dir_ / "trace.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(trace, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["node"], "step_1");
  EXPECT_EQ(lines[0]["kind"], "look_at");
  EXPECT_EQ(lines[1]["node"], "step_2");
  EXPECT_EQ(lines[1]["kind"], "manipulate");
  EXPECT_EQ(lines[1]["output"], "success");
  EXPECT_EQ(lines[1]["details"]["action"], "hover");
  std::vector<std::string> images;
  for (const auto& entry : fs::directory_iterator(dir_ / "images")) images.push_back(entry.path().filename());
  std::sort(images.begin(), images.end());
  EXPECT_EQ(images, (std::vector<std::string>{"0000_run_start_head.png", "0000_run_start_overview.png",
                                              "0001_main_step_1_head.png", "0001_main_step_1_overview.png",
                                              "0002_main_step_2_head.png", "0002_main_step_2_overview.png",
                                              "contact_sheet.png"}));
  for (const nlohmann::json& line : lines) {
    for (const nlohmann::json& image : line["images"])
      EXPECT_TRUE(fs::is_regular_file(dir_ / image.get<std::string>())) << image;
  }
}

TEST(DemoRecorder, AMissingDemonstrationIsBadInput) {
  test_support::TempDir dir;
  const DemoReport report = RecordDemo({dir / "missing.demo.yaml", std::nullopt});
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), StartsWith((dir / "missing.demo.yaml").string()));
}

}  // namespace
}  // namespace roboflow::run
