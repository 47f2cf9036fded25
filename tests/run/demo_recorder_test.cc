// The demonstration recorder on the demo scene, a few poses each: what it
// stores (the pose as measured, relative to the nearest perceived landmark,
// else the base) and how a demonstration the robot cannot carry out is
// reported.

#include "roboflow/run/demo_recorder.h"

#include <filesystem>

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
      "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: closed}\n"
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

TEST(DemoRecorder, AMissingDemonstrationIsBadInput) {
  test_support::TempDir dir;
  const DemoReport report = RecordDemo({dir / "missing.demo.yaml", std::nullopt});
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), StartsWith((dir / "missing.demo.yaml").string()));
}

}  // namespace
}  // namespace roboflow::run
