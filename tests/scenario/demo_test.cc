#include "roboflow/scenario/demo.h"

#include <gtest/gtest.h>

namespace roboflow::scenario {
namespace {

const std::filesystem::path kData = SCENARIO_TEST_DATA;
const std::filesystem::path kDemoFile = kData / "demos" / "x.demo.yaml";

constexpr std::string_view kHead =
    "roboflow_demo: 1\n"
    "name: d\n"
    "scenario: one_block.scenario.yaml\n"
    "steps:\n";

// Diagnostics for a demo in data/demos/ (so the scenario resolves), with the
// file's folder stripped for readability.
std::string Diagnose(std::string_view text) {
  DemoLoadResult result = ParseDemo(text, kDemoFile);
  EXPECT_EQ(result.demo.has_value(), !result.diagnostics.has_errors());
  std::string all = result.diagnostics.FormatAll();
  const std::string path = kDemoFile.string() + ":";
  for (size_t at = all.find(path); at != std::string::npos; at = all.find(path))
    all.replace(at, path.size(), "x.demo.yaml:");
  return all;
}

std::string Steps(std::string_view steps) { return std::string(kHead) + std::string(steps); }

TEST(LoadDemoTest, SpecExampleIsAccepted) {
  DemoLoadResult result = LoadDemo(kData / "demos" / "blocks_in_box.demo.yaml");
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
  ASSERT_TRUE(result.demo.has_value());
  const Demo& demo = *result.demo;
  EXPECT_EQ(demo.name, "blocks_in_box");
  EXPECT_EQ(demo.scenario, "one_block.scenario.yaml");
  EXPECT_EQ(demo.scenario_path, kData / "demos" / "one_block.scenario.yaml");
  ASSERT_EQ(demo.steps.size(), 4u);
  EXPECT_EQ(std::get<DemoLookAt>(demo.steps[0].spec).tilt, 0.9);
  EXPECT_EQ(demo.steps[0].node, "");
  const auto& taught = std::get<DemoDemonstrate>(demo.steps[1].spec);
  EXPECT_EQ(taught.action, "block_to_box");
  EXPECT_EQ(taught.arm, Arm::kRight);
  ASSERT_EQ(taught.poses.size(), 4u);
  EXPECT_EQ(taught.poses[1].relative_to, "b1");
  EXPECT_EQ(taught.poses[1].position, (std::array<double, 3>{0, 0, 0.01}));
  EXPECT_EQ(taught.poses[1].rpy, (std::array<double, 3>{0, 1.5708, 0}));
  EXPECT_EQ(taught.poses[1].gripper, GripperState::kClosed);
  EXPECT_EQ(taught.poses[3].gripper, GripperState::kOpen);
  EXPECT_EQ(taught.poses[2].location.line, 12);
  EXPECT_EQ(std::get<DemoNavigate>(demo.steps[2].spec).to, "trash");
  const auto& call = std::get<DemoCall>(demo.steps[3].spec);
  EXPECT_EQ(call.program, "../drawer/open_drawer.flow.yaml");
  EXPECT_EQ(call.program_path, kData / "drawer" / "open_drawer.flow.yaml");
}

TEST(LoadDemoTest, OptionalNodeNamesAndPose) {
  DemoLoadResult result = ParseDemo(Steps("  - {look_at: {tilt: 0.5}, node: look_down}\n"
                                          "  - {navigate: {pose: [1, 2, 0.5]}, node: go}\n"),
                                    kDemoFile);
  ASSERT_TRUE(result.demo.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.demo->steps[0].node, "look_down");
  EXPECT_EQ(std::get<DemoLookAt>(result.demo->steps[0].spec).pan, 0.0);
  EXPECT_EQ(std::get<DemoNavigate>(result.demo->steps[1].spec).pose, (std::array<double, 3>{1, 2, 0.5}));
}

TEST(InvalidDemoTest, UnknownObjectAndLocation) {
  EXPECT_EQ(
      Diagnose(Steps("  - demonstrate:\n"
                     "      action: grab\n"
                     "      poses:\n"
                     "        - {relative_to: b9, position: [0, 0, 0], rpy: [0, 0, 0], gripper: open}\n")),
      "x.demo.yaml:8:25: error[demo]: relative_to names 'b9', which is not an object of scenario "
      "'one_block' (nor a furniture item, a drawer, {marker: ID} or base)\n");
  EXPECT_EQ(Diagnose(Steps("  - navigate: {to: kitchen}\n")),
            "x.demo.yaml:5:20: error[demo]: navigate.to names 'kitchen', which is not a location of scenario "
            "'one_block'\n");
}

// What a pose can be relative to besides an object: a marker by id, a
// furniture item (or a drawer of a cabinet), the robot's base.
TEST(LoadDemoTest, PosesRelativeToMarkersFurnitureAndTheBase) {
  DemoLoadResult result = ParseDemo(
      Steps("  - demonstrate:\n"
            "      action: grab\n"
            "      poses:\n"
            "        - {relative_to: {marker: 7}, position: [0, 0, 0.1], rpy: [0, 0, 0], gripper: open}\n"
            "        - {relative_to: table_1, position: [0, 0, 0.9], rpy: [0, 0, 0], gripper: open}\n"
            "        - {relative_to: base, position: [0.5, 0, 0.9], rpy: [0, 0, 0], gripper: open}\n"
            "        - {relative_to: b1, position: [0, 0, 0.1], rpy: [0, 0, 0], gripper: open}\n"),
      kDemoFile);
  ASSERT_TRUE(result.demo.has_value()) << result.diagnostics.FormatAll();
  const auto& poses = std::get<DemoDemonstrate>(result.demo->steps[0].spec).poses;
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_EQ(poses[0].anchor, DemoAnchor::kMarker);
  EXPECT_EQ(poses[0].marker_id, 7);
  EXPECT_EQ(poses[0].relative_to, "marker 7");
  EXPECT_EQ(poses[1].anchor, DemoAnchor::kFurniture);
  EXPECT_EQ(poses[1].relative_to, "table_1");
  EXPECT_EQ(poses[2].anchor, DemoAnchor::kBase);
  EXPECT_EQ(poses[3].anchor, DemoAnchor::kObject);
  EXPECT_EQ(poses[3].marker_id, std::nullopt);
}

TEST(InvalidDemoTest, Anchors) {
  const auto pose = [](std::string_view relative_to) {
    return Steps("  - demonstrate:\n      action: grab\n      poses:\n        - {relative_to: " +
                 std::string(relative_to) + ", position: [0, 0, 0], rpy: [0, 0, 0], gripper: open}\n");
  };
  EXPECT_EQ(Diagnose(pose("{marker: 1024}")),
            "x.demo.yaml:8:34: error[demo]: marker id must be within 0..1023, not 1024\n");
  EXPECT_EQ(Diagnose(pose("{marker: 3, id: 4}")),
            "x.demo.yaml:8:37: error[demo]: unknown key 'id' in relative_to "
            "(expected one of: marker)\n");
  // A table has no drawers.
  EXPECT_EQ(Diagnose(pose("table_1.drawer_1")),
            "x.demo.yaml:8:25: error[demo]: relative_to names 'table_1.drawer_1', which is not an object of "
            "scenario 'one_block' (nor a furniture item, a drawer, {marker: ID} or base)\n");
}

TEST(InvalidDemoTest, StepShape) {
  EXPECT_EQ(
      Diagnose(Steps("  - {look_at: {pan: 0}, navigate: {to: trash}}\n")),
      "x.demo.yaml:5:25: error[demo]: a step does one thing; write look_at and navigate as two steps\n");
  EXPECT_EQ(Diagnose(Steps("  - {wave: {}}\n")),
            "x.demo.yaml:5:6: error[demo]: unknown key 'wave' in step (expected one of: call, demonstrate, "
            "look_at, navigate, node)\n");
  EXPECT_EQ(Diagnose(Steps("  - look_at: {pan: 0, tilt: 2}\n")),
            "x.demo.yaml:5:29: error[demo]: tilt must be within -0.471238..1.39626 rad, not 2\n");
  EXPECT_EQ(Diagnose(Steps("  - navigate: {to: trash, pose: [0, 0, 0]}\n")),
            "x.demo.yaml:5:27: error[demo]: navigate takes to or pose, not both\n");
  EXPECT_EQ(Diagnose(Steps("  - {look_at: {}, node: a}\n  - {look_at: {}, node: a}\n")),
            "x.demo.yaml:6:25: error[demo]: duplicate node name 'a': already used at 5:25\n");
  EXPECT_EQ(Diagnose(std::string(kHead)), "x.demo.yaml:4:1: error[demo]: steps must be a non-empty list\n");
}

TEST(InvalidDemoTest, Poses) {
  EXPECT_EQ(Diagnose(Steps("  - demonstrate:\n"
                           "      action: grab\n"
                           "      arm: middle\n"
                           "      poses:\n"
                           "        - {relative_to: b1, position: [0, 0], rpy: [0, 0, 0], gripper: shut}\n")),
            "x.demo.yaml:7:12: error[demo]: arm must be right | left, not 'middle'\n"
            "x.demo.yaml:9:39: error[demo]: position must be a list of 3 numbers, not a sequence\n"
            "x.demo.yaml:9:72: error[demo]: gripper must be open | closed, not 'shut'\n");
  EXPECT_EQ(Diagnose(Steps("  - demonstrate: {action: grab, poses: []}\n")),
            "x.demo.yaml:5:40: error[demo]: poses must be a non-empty list\n");
}

TEST(InvalidDemoTest, Files) {
  EXPECT_EQ(
      Diagnose(Steps("  - call: {program: ../drawer/missing.flow.yaml}\n")),
      "x.demo.yaml:5:21: error[demo]: program file '../drawer/missing.flow.yaml' not found (looked for " +
          (kData / "drawer" / "missing.flow.yaml").string() + ")\n");
  EXPECT_EQ(Diagnose("roboflow_demo: 1\nname: d\nscenario: none.scenario.yaml\nsteps:\n  - look_at: {}\n"),
            "x.demo.yaml:3:11: error[demo]: scenario file 'none.scenario.yaml' not found (looked for " +
                (kData / "demos" / "none.scenario.yaml").string() + ")\n");
  // An invalid scenario's own diagnostics are passed on after the pointer to it.
  EXPECT_EQ(Diagnose("roboflow_demo: 1\nname: d\nscenario: ../suite/bad/broken.scenario.yaml\nsteps:\n"
                     "  - look_at: {}\n"),
            "x.demo.yaml:3:11: error[demo]: scenario '../suite/bad/broken.scenario.yaml' is not valid:\n" +
                (kData / "suite" / "bad" / "broken.scenario.yaml").string() +
                ":3:16: error[scenario]: torso must be within 0..0.33 m, not 0.5\n");
}

TEST(InvalidDemoTest, Version) {
  EXPECT_EQ(Diagnose("roboflow_scenario: 1\nname: d\n"),
            "x.demo.yaml:1:1: error[version]: missing key 'roboflow_demo': a demonstration file starts with "
            "'roboflow_demo: 1' (this file starts with 'roboflow_scenario': it is a scenario file)\n");
}

}  // namespace
}  // namespace roboflow::scenario
