// The demonstration recorder on the demo scene, a few poses each: what it
// stores (the pose as measured, relative to the nearest perceived landmark,
// else the base) and how a demonstration the robot cannot carry out is
// reported.

#include "roboflow/run/demo_recorder.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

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
  // The recorder says so: the second pose names the box but is stored
  // against the base (more than 0.3 m from every landmark), a warning at the
  // pose; each pose's storage is in its output and over the step in the file.
  EXPECT_EQ(
      report.diagnostics.FormatAll(),
      (dir_ / "hover.demo.yaml").string() +
          ":11:11: warning[demo]: action 'hover': pose 2 stored against the base: no perceived landmark "
          "within 0.3 m of the tool (x-y), although relative_to names 'bin'\n");
  ASSERT_EQ(report.storage.size(), 2u);
  EXPECT_THAT(
      report.storage[0],
      ::testing::MatchesRegex("hover pose 1 stored against landmark 'b1': the nearest perceived landmark "
                              "to the tool \\(0\\.0[0-9]+ m x-y\\), the one relative_to names"));
  std::ifstream file(dir_ / "actions" / "hover.action.yaml");
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  EXPECT_THAT(text,
              HasSubstr("steps:\n  # pose 1 stored against landmark 'b1': the nearest perceived landmark"));
  EXPECT_THAT(text, HasSubstr("\n  # pose 2 stored against the base: no perceived landmark within 0.3 m"));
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

// A pose relative to an object the robot does not see (the head turned away
// from the table) is refused: it was stored against the base before, silently.
TEST_F(DemoRecorderTest, APoseRelativeToAnObjectOutOfViewIsRefusedAtThePose) {
  const DemoReport report = RecordDemo(
      {dir_.Write(
           "hover.demo.yaml",
           "roboflow_demo: 1\nname: hover\nscenario: demo.scenario.yaml\nsteps:\n"
           "  - look_at: {pan: 1.2, tilt: 0.9}\n"
           "  - demonstrate:\n      action: hover\n      arm: right\n      poses:\n"
           "        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}\n"),
       std::nullopt});
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(
      report.diagnostics.FormatAll(),
      StartsWith((dir_ / "hover.demo.yaml").string() +
                 ":10:11: error[demo]: relative_to names 'b1', which the robot does not perceive at the "
                 "start of action 'hover' (it perceives: "));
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

// Markers, drawers and the base as anchors, in the drawer example: marker 7
// on the top drawer's front (object m7), the bottom drawer's own marker 0.
class DemoAnchorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "examples" / "drawer.scenario.yaml",
                  dir_ / "drawer.scenario.yaml");
  }

  DemoReport Record(const std::string& look, const std::string& poses) {
    return RecordDemo({dir_.Write("reach.demo.yaml",
                                  "roboflow_demo: 1\nname: reach\nscenario: drawer.scenario.yaml\nsteps:\n"
                                  "  - look_at: " +
                                      look +
                                      "\n  - demonstrate:\n      action: reach\n      arm: right\n      "
                                      "poses:\n" +
                                      poses),
                       std::nullopt});
  }

  test_support::TempDir dir_;
};

// In front of a marker, the hand pointing at it: marker frame z is out of
// the marker, so the tool's x (its approach) is -z: pitch +90 degrees.
TEST_F(DemoAnchorTest, MarkerDrawerAndBasePosesAreStoredAgainstWhatTheyName) {
  // Tilted so that both drawer fronts are in view.
  const DemoReport report = Record(
      "{pan: 0.0, tilt: 0.75}",
      "        - {relative_to: m7, position: [0.0, 0.0, 0.15], rpy: [0, 1.5708, 0], gripper: open}\n"
      "        - {relative_to: {marker: 0}, position: [0.0, 0.0, 0.15], rpy: [0, 1.5708, 0], gripper: open}\n"
      "        - {relative_to: cabinet.drawer_1, position: [0.15, 0.0, 0.0], rpy: [0, 0, 3.14159265], "
      "gripper: "
      "open}\n"
      "        - {relative_to: base, position: [0.5, -0.3, 0.9], rpy: [0, 0, 0], gripper: open}\n");
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  EXPECT_EQ(report.diagnostics.FormatAll(), "");
  ASSERT_EQ(report.actions.size(), 1u);
  const actions::Action& action = report.actions[0];
  ASSERT_EQ(action.landmarks.size(), 2u);
  EXPECT_EQ(action.landmarks[0].name, "m7");
  EXPECT_EQ(action.landmarks[0].marker, 7);
  EXPECT_EQ(action.landmarks[1].name, "marker_0");
  EXPECT_EQ(action.landmarks[1].marker, 0);
  ASSERT_EQ(action.steps.size(), 4u);
  EXPECT_EQ(action.steps[0].frame, "m7");
  EXPECT_EQ(action.steps[1].frame, "marker_0");
  // The top drawer is seen through its marker, m7.
  EXPECT_EQ(action.steps[2].frame, "m7");
  EXPECT_EQ(action.steps[3].frame, "base");
  // As measured relative to the perceived marker: 15 cm out of it, to within
  // the arm's tracking and the marker's perceived pose (1 cm, 3 degrees).
  for (int i : {0, 1}) {
    EXPECT_NEAR(action.steps[i].position[0], 0.0, 0.015) << i;
    EXPECT_NEAR(action.steps[i].position[1], 0.0, 0.015) << i;
    EXPECT_NEAR(action.steps[i].position[2], 0.15, 0.015) << i;
  }
  // 15 cm out of the top drawer's front, which is the plane of its marker
  // (the marker sits 4.8 cm above the drawer's middle).
  EXPECT_NEAR(action.steps[2].position[2], 0.15, 0.015);
  EXPECT_NEAR(action.steps[3].position[0], 0.5, 0.01);
  EXPECT_NEAR(action.steps[3].position[1], -0.3, 0.01);
  EXPECT_NEAR(action.steps[3].position[2], 0.9, 0.01);
  ASSERT_EQ(report.storage.size(), 4u);
  EXPECT_EQ(report.storage[0], "reach pose 1 stored against landmark 'm7': relative_to names marker 7");
  EXPECT_EQ(
      report.storage[2],
      "reach pose 3 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through "
      "its marker 7");
  EXPECT_EQ(report.storage[3], "reach pose 4 stored against the base: relative_to: base");
  const actions::ActionLoadResult written = actions::LoadAction(dir_ / "actions" / "reach.action.yaml");
  ASSERT_TRUE(written.action) << written.diagnostics.FormatAll();
  EXPECT_EQ(written.action->landmarks[0].marker, 7);
}

TEST_F(DemoAnchorTest, ANamedLandmarkThatIsNotPerceivedIsRefusedAtThePose) {
  const std::string where = (dir_ / "reach.demo.yaml").string() + ":10:11: error[demo]: ";
  // The head turned away from the cabinet.
  DemoReport report = Record("{pan: 1.2, tilt: 0.6}",
                             "        - {relative_to: {marker: 7}, position: [0.0, 0.0, 0.15], rpy: [0, "
                             "1.5708, 0], gripper: open}\n");
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(
      report.diagnostics.FormatAll(),
      StartsWith(where + "relative_to names marker 7, which the robot does not perceive at the start of "
                         "action 'reach' (it perceives: "));
  EXPECT_TRUE(report.written.empty());
  report = Record("{pan: 0.0, tilt: 0.6}",
                  "        - {relative_to: {marker: 9}, position: [0.0, 0.0, 0.15], rpy: [0, 1.5708, 0], "
                  "gripper: open}\n");
  EXPECT_EQ(
      report.diagnostics.FormatAll(),
      where + "relative_to names marker 9, but the scenario has no marker with id 9 (its markers: 0, 7)\n");
  // The cabinet itself carries no marker (a drawer's moves with the drawer).
  report = Record("{pan: 0.0, tilt: 0.6}",
                  "        - {relative_to: cabinet, position: [0.4, 0.0, 0.8], rpy: [0, 0, 3.14159265], "
                  "gripper: open}\n");
  EXPECT_EQ(
      report.diagnostics.FormatAll(),
      where +
          "relative_to names 'cabinet': the robot perceives furniture only through the markers fixed to "
          "it, and none is (attach one to a drawer, or put a marker card on its top)\n");
}

TEST(DemoRecorder, AMissingDemonstrationIsBadInput) {
  test_support::TempDir dir;
  const DemoReport report = RecordDemo({dir / "missing.demo.yaml", std::nullopt});
  EXPECT_EQ(report.exit_code, core::kExitBadInput);
  EXPECT_THAT(report.diagnostics.FormatAll(), StartsWith((dir / "missing.demo.yaml").string()));
}

// A program the teacher calls twice (open the drawer, then open it
// further) is imported once by the recorded program, and both call nodes
// name it; before, the second import made the default program invalid
// ("two imports are named ...").
TEST_F(DemoRecorderTest, AProgramCalledTwiceIsImportedOnce) {
  dir_.Write(
      "look_down.flow.yaml",
      "roboflow: 1\nname: look_down\nmain: main\ngraphs:\n  main:\n    start: look\n    nodes:\n"
      "      look:\n        look_at: {pan: 0.0, tilt: 0.9}\n        next: done\n      done: success\n");
  const fs::path demo = dir_.Write("twice.demo.yaml",
                                   "roboflow_demo: 1\nname: twice\nscenario: demo.scenario.yaml\nsteps:\n"
                                   "  - call: {program: look_down.flow.yaml}\n"
                                   "  - call: {program: look_down.flow.yaml}\n");
  const DemoReport report = RecordDemo({demo, std::nullopt});
  ASSERT_EQ(report.exit_code, core::kExitOk) << report.diagnostics.FormatAll();
  const lang::LoadResult program = lang::LoadProgram(dir_ / "twice.flow.yaml");
  ASSERT_TRUE(program.program) << program.diagnostics.FormatAll();
  std::ifstream in(dir_ / "twice.flow.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t imports = 0;
  for (size_t at = text.find("look_down.flow.yaml"); at != std::string::npos;
       at = text.find("look_down.flow.yaml", at + 1))
    ++imports;
  EXPECT_EQ(imports, 1u) << text;
  size_t calls = 0;
  for (size_t at = text.find("call: look_down"); at != std::string::npos;
       at = text.find("call: look_down", at + 1))
    ++calls;
  EXPECT_EQ(calls, 2u) << text;
}

}  // namespace
}  // namespace roboflow::run
