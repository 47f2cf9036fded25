#include "roboflow/scenario/scenario.h"

#include <random>

#include <gtest/gtest.h>

#include "roboflow/core/files.h"
#include "roboflow/scenario/demo.h"
#include "roboflow/scenario/suite.h"

namespace roboflow::scenario {
namespace {

const std::filesystem::path kData = SCENARIO_TEST_DATA;

// A small valid scenario; tests append to it or replace one of its lines.
// Line numbers: 1 version, 2 name, 3 world, 4 furniture, 5 table_1, 6 cab,
// 7 objects, 8 b1.
constexpr std::string_view kBase =
    "roboflow_scenario: 1\n"
    "name: t\n"
    "world:\n"
    "  furniture:\n"
    "    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}\n"
    "    - {type: cabinet, name: cab, pos: [0, 1.5], size: [0.5, 0.45, 0.75], drawers: 2}\n"
    "  objects:\n"
    "    - {type: block, name: b1, surface: table_1, at: [0, 0], size: [0.05, 0.05, 0.05], color: red}\n";

std::string Diagnose(std::string_view text) {
  ScenarioLoadResult result = ParseScenario(text, "bad.scenario.yaml");
  EXPECT_EQ(result.scenario.has_value(), !result.diagnostics.has_errors());
  return result.diagnostics.FormatAll();
}

std::string WithBase(std::string_view tail) { return std::string(kBase) + std::string(tail); }

TEST(LoadScenarioTest, SpecExampleIsAccepted) {
  ScenarioLoadResult result = LoadScenario(kData / "three_blocks.scenario.yaml");
  // The example's goal and move name objects it never declares (c2, b2, b3):
  // warnings, not errors, so the example is accepted as written.
  const std::string file = (kData / "three_blocks.scenario.yaml").string();
  EXPECT_EQ(result.diagnostics.FormatAll(),
            file +
                ":31:62: warning[scenario]: move names 'b3', which is neither an object of this scenario nor "
                "placed by an event\n" +
                file +
                ":35:16: warning[scenario]: goal check stacked names 'c2', which is neither an object of "
                "this scenario nor placed by an event\n" +
                file +
                ":36:19: warning[scenario]: goal check resting_on names 'b2', which is neither an object "
                "of this scenario nor placed by an event\n");
  ASSERT_TRUE(result.scenario.has_value());
  const Scenario& s = *result.scenario;
  EXPECT_EQ(s.name, "three_blocks");
  EXPECT_EQ(s.description, "Three small blocks scattered on the table, one box.");
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.robot.torso, 0.20);
  EXPECT_EQ(std::get<ArmPreset>(s.robot.arms), ArmPreset::kUntucked);
  ASSERT_EQ(s.furniture.size(), 5u);
  EXPECT_EQ(s.furniture[1].type(), FurnitureType::kCabinet);
  EXPECT_EQ(std::get<CabinetSpec>(s.furniture[1].spec).drawers, 1);
  EXPECT_EQ(s.furniture[1].yaw, -1.5708);
  EXPECT_EQ(s.furniture[1].location.line, 13);
  const Furniture& wall = s.furniture[4];
  EXPECT_EQ(wall.type(), FurnitureType::kWall);
  EXPECT_EQ(wall.pos, (std::array<double, 2>{0.0, 3.0}));
  EXPECT_EQ(wall.size, (std::array<double, 3>{6.0, 0.1, 1.0}));
  EXPECT_EQ(wall.yaw, 0.0);
  ASSERT_EQ(s.objects.size(), 6u);
  const Object& b1 = s.objects[0];
  EXPECT_EQ(b1.type(), ObjectType::kBlock);
  EXPECT_EQ(b1.yaw, 0.3);
  EXPECT_EQ(b1.color, *ColorByName("red"));
  EXPECT_EQ(std::get<OnSurface>(b1.placement).surface, "table_1");
  EXPECT_EQ(std::get<OnSurface>(b1.placement).at, (std::array<double, 2>{-0.10, 0.05}));
  EXPECT_EQ(std::get<BlockSpec>(b1.spec).size, (std::array<double, 3>{0.05, 0.05, 0.05}));
  EXPECT_EQ(std::get<CupSpec>(s.objects[2].spec).radius, 0.04);
  EXPECT_EQ(std::get<BottleSpec>(s.objects[3].spec).height, 0.22);
  EXPECT_EQ(std::get<MeshSpec>(s.objects[4].spec).file, kData / "meshes" / "sponge.ply");
  EXPECT_EQ(std::get<MarkerSpec>(s.objects[5].spec).id, 7);
  EXPECT_EQ(std::get<Attached>(s.objects[5].placement).part, "drawer_1");
  ASSERT_EQ(s.locations.size(), 2u);
  EXPECT_EQ(s.locations[1].name, "trash");
  EXPECT_EQ(s.locations[1].pose[2], 3.1416);
  ASSERT_EQ(s.randomize.size(), 1u);
  EXPECT_EQ(s.randomize[0].yaw, 0.5);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(std::get<AtTime>(s.events[0].trigger).seconds, 40.0);
  EXPECT_EQ(std::get<Object>(std::get<PlaceAction>(s.events[0].action).item).name, "c4");
  EXPECT_EQ(std::get<AfterNode>(s.events[1].trigger).node, "put_block");
  EXPECT_EQ(std::get<AfterNode>(s.events[1].trigger).count, 2);
  EXPECT_EQ(std::get<MoveAction>(s.events[1].action).object, "b3");
  EXPECT_EQ(std::get<Furniture>(std::get<PlaceAction>(s.events[2].action).item).type(),
            FurnitureType::kObstacle);
  ASSERT_EQ(s.goal.size(), 5u);
  EXPECT_EQ(std::get<InsideCheck>(s.goal[0].spec).container, "bin");
  EXPECT_EQ(std::get<DrawerCheck>(s.goal[3].spec).state, DrawerState::kClosed);
  EXPECT_EQ(std::get<NotPresentCheck>(s.goal[4].spec).surface, "table_1");
  ASSERT_TRUE(s.expect.has_value());
  EXPECT_EQ(s.expect->program, ProgramResult::kSuccess);
  EXPECT_EQ(s.expect->goal, GoalResult::kPass);
  EXPECT_EQ(s.limits.sim_time, 600.0);
  EXPECT_EQ(s.limits.transitions, 1000);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].lookat, (std::array<double, 3>{0.7, 0.0, 0.75}));
}

TEST(LoadScenarioTest, DefaultsAreFilledIn) {
  ScenarioLoadResult result = ParseScenario("roboflow_scenario: 1\nname: empty\n", "e.scenario.yaml");
  ASSERT_TRUE(result.scenario.has_value()) << result.diagnostics.FormatAll();
  const Scenario& s = *result.scenario;
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.robot.base, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(s.robot.torso, 0.0);
  EXPECT_EQ(std::get<ArmPreset>(s.robot.arms), ArmPreset::kTucked);
  EXPECT_EQ(s.limits.sim_time, 600.0);
  EXPECT_EQ(s.limits.transitions, 1000);
  EXPECT_FALSE(s.expect.has_value());
}

TEST(LoadScenarioTest, UnreadableFile) {
  ScenarioLoadResult result = LoadScenario("/nonexistent/x.scenario.yaml");
  EXPECT_FALSE(result.scenario.has_value());
  EXPECT_EQ(result.diagnostics.FormatAll(),
            "/nonexistent/x.scenario.yaml: error[scenario]: cannot read file\n");
}

TEST(InvalidScenarioTest, UnknownKey) {
  EXPECT_EQ(
      Diagnose(WithBase(
          "    - {type: cup, name: c1, surface: table_1, radius: 0.04, height: 0.1, colour: red}\n")),
      "bad.scenario.yaml:9:74: error[scenario]: unknown key 'colour' in object 'c1' (expected one of: at, "
      "color, density, fixed, height, mass, name, pos, radius, surface, type, yaw)\n");
  EXPECT_EQ(Diagnose(WithBase("robots: {}\n")),
            "bad.scenario.yaml:9:1: error[scenario]: unknown key 'robots' in the scenario (expected one of: "
            "cameras, "
            "description, events, expect, goal, limits, locations, name, randomize, roboflow_scenario, "
            "robot, seed, "
            "world)\n");
}

TEST(InvalidScenarioTest, WrongType) {
  EXPECT_EQ(Diagnose(WithBase("robot: {torso: high}\n")),
            "bad.scenario.yaml:9:16: error[scenario]: torso must be a number, not 'high'\n");
  EXPECT_EQ(Diagnose(WithBase("robot: {base: [0, 0]}\n")),
            "bad.scenario.yaml:9:15: error[scenario]: base must be a list of 3 numbers, not a sequence\n");
  EXPECT_EQ(Diagnose(WithBase("seed: -3\n")),
            "bad.scenario.yaml:9:7: error[scenario]: seed must be a non-negative integer, not -3\n");
}

TEST(InvalidScenarioTest, BadColor) {
  EXPECT_EQ(
      Diagnose(WithBase(
          "    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], color: pink}\n")),
      "bad.scenario.yaml:9:82: error[scenario]: unknown color 'pink' (expected one of: red, green, blue, "
      "yellow, white, black, orange, purple, gray; or [r, g, b] in 0..1)\n");
  EXPECT_EQ(
      Diagnose(WithBase(
          "    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], color: [1.5, 0, 0]}\n")),
      "bad.scenario.yaml:9:82: error[scenario]: color components must be within 0..1, not [1.5, 0, 0]\n");
}

TEST(InvalidScenarioTest, RobotRanges) {
  EXPECT_EQ(Diagnose(WithBase("robot: {torso: 0.4}\n")),
            "bad.scenario.yaml:9:16: error[scenario]: torso must be within 0..0.33 m, not 0.4\n");
  EXPECT_EQ(
      Diagnose(WithBase("robot: {head: [3.2, -0.6]}\n")),
      "bad.scenario.yaml:9:16: error[scenario]: head pan must be within -3.007..3.007 rad, not 3.2\n"
      "bad.scenario.yaml:9:21: error[scenario]: head tilt must be within -0.471238..1.39626 rad, not -0.6\n");
  EXPECT_EQ(
      Diagnose(WithBase("robot:\n  arms: {left: [0, 0, 0, 0.5, 0, 0, 0], right: [0, 0, 0, -1, 0, 0, 0]}\n")),
      "bad.scenario.yaml:10:26: error[scenario]: arms.left joint 4 (elbow_flex) must be within -2.3213..0 "
      "rad, not 0.5\n");
  EXPECT_EQ(Diagnose(WithBase("robot: {arms: folded}\n")),
            "bad.scenario.yaml:9:15: error[scenario]: arms must be tucked | untucked, not 'folded'\n");
}

TEST(InvalidScenarioTest, UnknownSurface) {
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: shelf, size: [0.05, 0.05, 0.05]}\n")),
      "bad.scenario.yaml:9:40: error[scenario]: surface 'shelf' is not a furniture item of this scenario\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: b1, size: [0.05, 0.05, 0.05]}\n")),
      "bad.scenario.yaml:9:40: error[scenario]: surface 'b1' is a block; objects rest on furniture (a table, "
      "cabinet or obstacle)\n");
}

TEST(InvalidScenarioTest, OffTheSurface) {
  EXPECT_EQ(
      Diagnose(WithBase(
          "    - {type: block, name: b2, surface: table_1, at: [0.4, 0], size: [0.05, 0.05, 0.05]}\n")),
      "bad.scenario.yaml:9:40: error[scenario]: at [0.4, 0] is off the top of table 'table_1' (|dx| <= 0.3, "
      "|dy| <= 0.6)\n");
}

TEST(InvalidScenarioTest, DuplicateName) {
  EXPECT_EQ(Diagnose(WithBase("    - {type: box, name: table_1, surface: table_1, size: [0.2, 0.3, 0.1]}\n")),
            "bad.scenario.yaml:9:25: error[scenario]: duplicate name 'table_1': already used by the table at "
            "5:27\n");
}

TEST(InvalidScenarioTest, DuplicateKey) {
  EXPECT_EQ(Diagnose(WithBase("locations:\n  table_1: [0, 0, 0]\n  table_1: [1, 0, 0]\n")),
            "bad.scenario.yaml:11:3: error[scenario]: duplicate key 'table_1'\n");
}

TEST(InvalidScenarioTest, MissingOrUnsupportedVersion) {
  EXPECT_EQ(
      Diagnose("name: t\n"),
      "bad.scenario.yaml:1:1: error[version]: missing key 'roboflow_scenario': a scenario file starts with "
      "'roboflow_scenario: 1'\n");
  EXPECT_EQ(
      Diagnose("roboflow_demo: 1\nname: d\n"),
      "bad.scenario.yaml:1:1: error[version]: missing key 'roboflow_scenario': a scenario file starts with "
      "'roboflow_scenario: 1' (this file starts with 'roboflow_demo': it is a demonstration file)\n");
  EXPECT_EQ(Diagnose("roboflow_scenario: 2\nname: t\n"),
            "bad.scenario.yaml:1:20: error[version]: unsupported scenario version 2 (this build reads "
            "version 1)\n");
  EXPECT_EQ(Diagnose("name: t\nroboflow_scenario: 1\n"),
            "bad.scenario.yaml:1:1: error[version]: 'roboflow_scenario' must be the first key of a scenario "
            "file\n");
}

TEST(InvalidScenarioTest, BadEventTrigger) {
  EXPECT_EQ(Diagnose(WithBase("events:\n  - {move: {object: b1, surface: table_1}}\n")),
            "bad.scenario.yaml:10:5: error[scenario]: an event needs a trigger: at_time or after_node\n");
  EXPECT_EQ(Diagnose(WithBase(
                "events:\n  - {at_time: 1, after_node: {node: a}, move: {object: b1, pos: [0, 0, 0]}}\n")),
            "bad.scenario.yaml:10:18: error[scenario]: an event has one trigger: at_time or after_node, not "
            "both\n");
  EXPECT_EQ(Diagnose(WithBase("events:\n  - {at_time: -1, move: {object: b1, pos: [0, 0, 0]}}\n")),
            "bad.scenario.yaml:10:15: error[scenario]: at_time must be >= 0 s, not -1\n");
  EXPECT_EQ(Diagnose(WithBase("events:\n  - {after_node: put_block, move: {object: b1, pos: [0, 0, 0]}}\n")),
            "bad.scenario.yaml:10:18: error[scenario]: after_node must be a mapping, not 'put_block'\n");
  EXPECT_EQ(
      Diagnose(
          WithBase("events:\n  - {after_node: {node: Put, count: 0}, move: {object: b1, pos: [0, 0, 0]}}\n")),
      "bad.scenario.yaml:10:25: error[scenario]: node must be a node name, graph/node or import.graph/node, "
      "not 'Put'\n"
      "bad.scenario.yaml:10:37: error[scenario]: count must be within 1..1000000, not 0\n");
  EXPECT_EQ(Diagnose(WithBase("events:\n  - {at_time: 3}\n")),
            "bad.scenario.yaml:10:5: error[scenario]: an event needs an action: place, move or set_drawer\n");
  EXPECT_EQ(
      Diagnose(WithBase("events:\n  - {at_time: 3, move: {object: b1, pos: [0, 0, 0]}, set_drawer: {drawer: "
                        "cab.drawer_1, opening: 0.1}}\n")),
      "bad.scenario.yaml:10:54: error[scenario]: an event has one action: place, move or set_drawer, not "
      "two\n");
}

TEST(LoadScenarioTest, SetDrawerEvent) {
  const ScenarioLoadResult result = ParseScenario(
      WithBase("events:\n  - {at_time: 2, set_drawer: {drawer: cab.drawer_2, opening: 0.15}}\n"),
      "ok.scenario.yaml");
  ASSERT_TRUE(result.scenario) << result.diagnostics.FormatAll();
  ASSERT_EQ(result.scenario->events.size(), 1u);
  const auto& drawer = std::get<SetDrawerAction>(result.scenario->events[0].action);
  EXPECT_EQ(drawer.furniture, "cab");
  EXPECT_EQ(drawer.part, "drawer_2");
  EXPECT_DOUBLE_EQ(drawer.opening, 0.15);
  EXPECT_EQ(drawer.drawer_location.line, 10);
  EXPECT_EQ(drawer.drawer_location.column, 39);
}

TEST(InvalidScenarioTest, SetDrawerEvent) {
  auto event = [](std::string_view action) {
    return WithBase(std::string("events:\n  - {at_time: 2, set_drawer: ") + std::string(action) + "}\n");
  };
  EXPECT_EQ(Diagnose(event("{drawer: cab.drawer_3, opening: 0.1}")),
            "bad.scenario.yaml:10:39: error[scenario]: cabinet 'cab' has no drawer 'drawer_3' (its drawers: "
            "drawer_1, drawer_2)\n");
  EXPECT_EQ(Diagnose(event("{drawer: table_1.drawer_1, opening: 0.1}")),
            "bad.scenario.yaml:10:39: error[scenario]: table 'table_1' has no drawer 'drawer_1' (it has no "
            "drawers)\n");
  EXPECT_EQ(
      Diagnose(event("{drawer: shelf.drawer_1, opening: 0.1}")),
      "bad.scenario.yaml:10:39: error[scenario]: set_drawer names 'shelf', which is not a furniture item "
      "of this scenario\n");
  EXPECT_EQ(Diagnose(event("{drawer: cab, opening: 0.1}")),
            "bad.scenario.yaml:10:39: error[scenario]: drawer must be 'cabinet.drawer_N', not 'cab'\n");
  EXPECT_EQ(
      Diagnose(event("{drawer: cab.drawer_1, opening: -0.1}")),
      "bad.scenario.yaml:10:62: error[scenario]: opening must be within 0..1 m (0 = closed), not -0.1\n");
  EXPECT_EQ(Diagnose(event("{drawer: cab.drawer_1}")),
            "bad.scenario.yaml:10:30: error[scenario]: missing key 'opening' in set_drawer\n");
  EXPECT_EQ(Diagnose(event("{drawer: cab.drawer_1, opening: 0.1, speed: 2}")),
            "bad.scenario.yaml:10:67: error[scenario]: unknown key 'speed' in set_drawer (expected one of: "
            "drawer, opening)\n");
}

TEST(InvalidScenarioTest, GoalReferences) {
  // An undeclared object in a goal is a warning (the scenarios.md example has
  // them); naming the wrong kind of item is an error.
  ScenarioLoadResult warned = ParseScenario(
      WithBase("    - {type: box, name: bin, surface: table_1, at: [0, -0.3], size: [0.2, 0.3, 0.1]}\n"
               "goal:\n  - {inside: [b9, bin]}\n"),
      "bad.scenario.yaml");
  EXPECT_TRUE(warned.scenario.has_value());
  EXPECT_EQ(
      warned.diagnostics.FormatAll(),
      "bad.scenario.yaml:11:15: warning[scenario]: goal check inside names 'b9', which is neither an object "
      "of this scenario nor placed by an event\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {inside: [b1, b1]}\n")),
      "bad.scenario.yaml:10:19: error[scenario]: inside needs a container (a box, cup, trash_can or drawer), "
      "but 'b1' "
      "is a block\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {stacked: [table_1, b1]}\n")),
      "bad.scenario.yaml:10:16: error[scenario]: stacked needs an object first, but 'table_1' is a table\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {drawer: cab.drawer_3, state: open}\n")),
            "bad.scenario.yaml:10:14: error[scenario]: cabinet 'cab' has no drawer 'drawer_3' (its drawers: "
            "drawer_1, drawer_2)\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {drawer: cab.drawer_1, state: ajar}\n")),
            "bad.scenario.yaml:10:35: error[scenario]: state must be open | closed, not 'ajar'\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {inside: [b1, cab], stacked: [b1, b1]}\n")),
      "bad.scenario.yaml:10:25: error[scenario]: a goal check has one kind; write inside and stacked as two "
      "list items\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {insde: [b1, cab]}\n")),
      "bad.scenario.yaml:10:6: error[scenario]: unknown key 'insde' in goal check (expected one of: drawer, "
      "held, inside, not_moved, not_present, on_floor, resting_on, robot_at, stack, stacked, upright)\n");
  // The checks of one object's state and of a whole stack.
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {held: table_1}\n")),
            "bad.scenario.yaml:10:12: error[scenario]: held needs an object, but 'table_1' is a table\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {upright: [b1]}\n")),
            "bad.scenario.yaml:10:15: error[scenario]: upright must be a string, not a sequence\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {stack: [b1]}\n")),
      "bad.scenario.yaml:10:13: error[scenario]: stack must be a list of two or more object names, bottom "
      "to top in any order\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {stack: [b1, table_1]}\n")),
            "bad.scenario.yaml:10:18: error[scenario]: stack needs objects, but 'table_1' is a table\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {stack: [b1, b1]}\n")),
            "bad.scenario.yaml:10:18: error[scenario]: stack names 'b1' twice\n");
  // Drawers as places: named cabinet.drawer_N as containers, supports and
  // surfaces; opened at the start by `drawers: {drawer_1: m, ...}`.
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {inside: [b1, cab.drawer_2]}\n  - {resting_on: [b1, cab.drawer_1]}\n"
                        "  - {not_present: [b1, cab.drawer_1]}\n")),
      "");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {inside: [b1, cab.drawer_3]}\n")),
            "bad.scenario.yaml:10:19: error[scenario]: cabinet 'cab' has no drawer 'drawer_3' (its drawers: "
            "drawer_1, drawer_2)\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {inside: [b1, shelf.drawer_1]}\n")),
      "bad.scenario.yaml:10:19: error[scenario]: 'shelf.drawer_1' names 'shelf', which is not a furniture "
      "item of this scenario\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {inside: [b1, cab]}\n")),
            "bad.scenario.yaml:10:19: error[scenario]: inside needs a container: name one of the drawers of "
            "cabinet 'cab', e.g. cab.drawer_1\n");
  EXPECT_EQ(Diagnose(WithBase(
                "    - {type: block, name: b2, surface: table_1.drawer_1, size: [0.05, 0.05, 0.05]}\n")),
            "bad.scenario.yaml:9:40: error[scenario]: table 'table_1' has no drawer 'drawer_1' (it has no "
            "drawers)\n");
  {
    std::string opened =
        WithBase("    - {type: block, name: b2, surface: cab.drawer_1, size: [0.05, 0.05, 0.05]}\n");
    opened.replace(opened.find("drawers: 2"), 10, "drawers: {drawer_1: 0.12, drawer_2: 0}");
    const ScenarioLoadResult result = ParseScenario(opened, "ok.scenario.yaml");
    ASSERT_TRUE(result.scenario) << result.diagnostics.FormatAll();
    const auto& cabinet = std::get<CabinetSpec>(result.scenario->furniture[1].spec);
    EXPECT_EQ(cabinet.drawers, 2);
    EXPECT_EQ(cabinet.openings, (std::vector<double>{0.12, 0.0}));
  }
  auto with_drawers = [](std::string_view drawers) {
    std::string text(kBase);
    text.replace(text.find("drawers: 2"), 10, "drawers: " + std::string(drawers));
    return Diagnose(text);
  };
  EXPECT_EQ(
      with_drawers("{drawer_2: 0.1}"),
      "bad.scenario.yaml:6:83: error[scenario]: drawers lists drawer_2 but not drawer_1: name every drawer "
      "from drawer_1\n");
  EXPECT_EQ(
      with_drawers("{drawer_1: -0.1}"),
      "bad.scenario.yaml:6:94: error[scenario]: drawer_1 opening must be within 0..1 m (0 = closed), not "
      "-0.1\n");
  EXPECT_EQ(with_drawers("{top: 0.1}"),
            "bad.scenario.yaml:6:84: error[scenario]: drawers are drawer_1 .. drawer_8, not 'top'\n");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {not_moved: cab}\n")),
            "bad.scenario.yaml:10:17: error[scenario]: not_moved needs an object, but 'cab' is a cabinet\n");
  // Where the robot ends: a location of the scenario, tolerances in range.
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {robot_at: kitchen}\n")),
            "bad.scenario.yaml:10:16: error[scenario]: goal check robot_at names 'kitchen', which is not a "
            "location of this scenario (it has none)\n");
  EXPECT_EQ(Diagnose(WithBase("locations:\n  here: [0, 0, 0]\ngoal:\n  - {robot_at: there}\n")),
            "bad.scenario.yaml:12:16: error[scenario]: goal check robot_at names 'there', which is not a "
            "location of this scenario (its locations: here)\n");
  EXPECT_EQ(Diagnose(WithBase("locations:\n  here: [0, 0, 0]\ngoal:\n  - {robot_at: here, within: 0}\n")),
            "bad.scenario.yaml:12:30: error[scenario]: within must be in (0, 2], not 0\n");
  EXPECT_EQ(
      Diagnose(WithBase("locations:\n  here: [0, 0, 0]\ngoal:\n  - {robot_at: here, yaw_within: 4}\n")),
      "bad.scenario.yaml:12:34: error[scenario]: yaw_within must be in (0, 3.141592653589793], not 4\n");
  EXPECT_EQ(Diagnose(WithBase("locations:\n  here: [0, 0, 0]\ngoal:\n  - {robot_at: here, within: 0.05}\n")),
            "");
  EXPECT_EQ(Diagnose(WithBase("goal:\n  - {not_present: [b1, table_1], allow_floor: maybe}\n")),
            "bad.scenario.yaml:10:47: error[scenario]: allow_floor must be true or false, not 'maybe'\n");
  EXPECT_EQ(
      Diagnose(WithBase("goal:\n  - {inside: [b1, cab], allow_floor: true}\n")),
      "bad.scenario.yaml:10:25: error[scenario]: unknown key 'allow_floor' in goal check (expected one of: "
      "inside)\n");
  EXPECT_EQ(
      Diagnose(WithBase("expect: {goal: pass}\n")),
      "bad.scenario.yaml:9:9: error[scenario]: expect.goal is set but the scenario has no goal checks\n");
}

TEST(InvalidScenarioTest, MarkerAttachedToMissingDrawer) {
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: marker, name: m1, id: 1, size: 0.05, attach: cab.drawer_3}\n")),
      "bad.scenario.yaml:9:59: error[scenario]: cabinet 'cab' has no part 'drawer_3' (its parts: drawer_1, "
      "drawer_2)\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: marker, name: m1, id: 1, size: 0.05, attach: table_1.drawer_1}\n")),
      "bad.scenario.yaml:9:59: error[scenario]: table 'table_1' has no part 'drawer_1' (it has no parts)\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: marker, name: m1, id: 1, size: 0.05, attach: shelf.drawer_1}\n")),
      "bad.scenario.yaml:9:59: error[scenario]: marker 'm1' is attached to 'shelf', which is not a furniture "
      "item of this scenario\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: marker, name: m1, id: 1, size: 0.05, attach: cab.drawer_1, yaw: 1}\n")),
      "bad.scenario.yaml:9:73: error[scenario]: yaw does not apply to a marker attached to a furniture "
      "part\n");
  EXPECT_EQ(Diagnose(WithBase("    - {type: marker, name: m1, id: 4, size: 0.05, attach: cab.drawer_1}\n"
                              "    - {type: marker, name: m2, id: 4, size: 0.05, attach: cab.drawer_2}\n")),
            "bad.scenario.yaml:10:36: error[scenario]: marker id 4 is already used by the marker at 9:36\n");
}

TEST(InvalidScenarioTest, Randomize) {
  EXPECT_EQ(
      Diagnose(WithBase("randomize:\n  b9: {at: [0.05, 0.05]}\n")),
      "bad.scenario.yaml:10:3: error[scenario]: randomize names 'b9', which is neither an object of this "
      "scenario nor placed by an event\n");
  EXPECT_EQ(Diagnose(WithBase("randomize:\n  table_1: {yaw: 0.1}\n")),
            "bad.scenario.yaml:10:3: error[scenario]: randomize names 'table_1', which is a table; only "
            "objects can "
            "be randomized\n");
  EXPECT_EQ(
      Diagnose(WithBase("randomize:\n  b1: {at: [0.35, 0.05]}\n")),
      "bad.scenario.yaml:10:3: error[scenario]: randomize range [0.35, 0.05] can move 'b1' off the top of "
      "table 'table_1' (|dx| <= 0.3, |dy| <= 0.6)\n");
  EXPECT_EQ(
      Diagnose(WithBase("randomize:\n  b1: {at: [0.05, -0.05]}\n")),
      "bad.scenario.yaml:10:12: error[scenario]: randomize ranges must be non-negative, not [0.05, -0.05]\n");
}

TEST(InvalidScenarioTest, MeshFile) {
  const std::string text =
      WithBase("    - {type: mesh, name: s, file: meshes/missing.ply, surface: table_1}\n");
  ScenarioLoadResult result = ParseScenario(text, kData / "x.scenario.yaml");
  EXPECT_EQ(result.diagnostics.FormatAll(),
            (kData / "x.scenario.yaml").string() +
                ":9:35: error[scenario]: mesh file 'meshes/missing.ply' not found (looked for " +
                (kData / "meshes/missing.ply").string() + ")\n");
  const std::string wrong_format =
      WithBase("    - {type: mesh, name: s, file: ../scenario_test.cc, surface: table_1}\n");
  result = ParseScenario(wrong_format, kData / "x.scenario.yaml");
  EXPECT_EQ(
      result.diagnostics.FormatAll(),
      (kData / "x.scenario.yaml").string() +
          ":9:35: error[scenario]: mesh file '../scenario_test.cc' has a format the importer does not read "
          "('.cc')\n");
}

TEST(InvalidScenarioTest, Placement) {
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, size: [0.05, 0.05, 0.05]}\n")),
      "bad.scenario.yaml:9:7: error[scenario]: block 'b2' needs a placement: surface (with at) or pos\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, pos: [1, 1, 0], size: [0.05, 0.05, "
                        "0.05]}\n")),
      "bad.scenario.yaml:9:49: error[scenario]: block 'b2' has both surface and pos; give one placement\n");
  EXPECT_EQ(
      Diagnose(
          WithBase("    - {type: block, name: b2, at: [0, 0], pos: [1, 1, 0], size: [0.05, 0.05, 0.05]}\n")),
      "bad.scenario.yaml:9:31: error[scenario]: at is an offset on a surface: give surface too, or use pos "
      "alone\n");
}

TEST(InvalidScenarioTest, ItemTypesAndSizes) {
  EXPECT_EQ(Diagnose(WithBase("    - {type: sofa, name: s}\n")),
            "bad.scenario.yaml:9:14: error[scenario]: unknown object type 'sofa' (expected one of: block, "
            "box, cup, "
            "bottle, mesh, marker)\n");
  EXPECT_EQ(Diagnose(WithBase("    - {type: table, name: s}\n")),
            "bad.scenario.yaml:9:14: error[scenario]: unknown object type 'table' (expected one of: block, "
            "box, cup, "
            "bottle, mesh, marker) (furniture goes under world.furniture)\n");
  EXPECT_EQ(Diagnose(WithBase("    - {type: box, name: s, surface: table_1, size: [0.2, 0, 0.1]}\n")),
            "bad.scenario.yaml:9:52: error[scenario]: size must be positive in every dimension, not [0.2, 0, "
            "0.1]\n");
  EXPECT_EQ(Diagnose(WithBase("    - {type: bottle, name: s, surface: table_1, radius: 0.03}\n")),
            "bad.scenario.yaml:9:7: error[scenario]: missing key 'height' in object 's'\n");
  EXPECT_EQ(Diagnose(WithBase("    - {type: block, name: B2, surface: table_1, size: [0.05, 0.05, 0.05]}\n")),
            "bad.scenario.yaml:9:27: error[scenario]: name 'B2' must match [a-z][a-z0-9_]*\n");
}

TEST(LoadScenarioTest, FixedHeavyAndDenseObjects) {
  ScenarioLoadResult result = ParseScenario(
      WithBase("    - {type: block, name: b2, surface: table_1, at: [0.2, 0], size: [0.05, 0.05, 0.05], "
               "fixed: true}\n"
               "    - {type: cup, name: c1, surface: table_1, at: [-0.2, 0], radius: 0.04, height: 0.1, "
               "mass: 0.5}\n"
               "    - {type: block, name: b3, surface: table_1, at: [0, 0.3], size: [0.05, 0.05, 0.05], "
               "density: 2700}\n"),
      "ok.scenario.yaml");
  ASSERT_TRUE(result.scenario.has_value()) << result.diagnostics.FormatAll();
  const Scenario& s = *result.scenario;
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_FALSE(s.objects[0].fixed);  // the default: free, the type's own mass
  EXPECT_FALSE(s.objects[0].mass.has_value());
  EXPECT_FALSE(s.objects[0].density.has_value());
  EXPECT_TRUE(s.objects[1].fixed);
  EXPECT_EQ(s.objects[2].mass, 0.5);
  EXPECT_EQ(s.objects[3].density, 2700.0);
}

TEST(InvalidScenarioTest, FixedMassAndDensity) {
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], mass: 2, "
                        "density: 900}\n")),
      "bad.scenario.yaml:9:84: error[scenario]: give either mass or density, not both\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: cup, name: c2, surface: table_1, radius: 0.04, height: 0.1, density: "
                        "900}\n")),
      "bad.scenario.yaml:9:74: error[scenario]: density applies to solid objects (block, mesh); a cup is "
      "hollow or filled: give it a mass\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], fixed: "
                        "true, mass: 2}\n")),
      "bad.scenario.yaml:9:88: error[scenario]: a fixed object does not move, so its mass would have no "
      "effect; remove one\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], mass: "
                        "2000}\n")),
      "bad.scenario.yaml:9:81: error[scenario]: mass must be within 0.001..1000 kg, not 2000\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], density: "
                        "-3}\n")),
      "bad.scenario.yaml:9:84: error[scenario]: density must be positive, not -3\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05, 0.05], fixed: "
                        "yes please}\n")),
      "bad.scenario.yaml:9:82: error[scenario]: fixed must be true or false, not 'yes please'\n");
  EXPECT_EQ(
      Diagnose(WithBase("    - {type: marker, name: m1, id: 3, size: 0.04, attach: cab.drawer_1, fixed: "
                        "true}\n")),
      "bad.scenario.yaml:9:73: error[scenario]: fixed does not apply to a marker attached to a furniture "
      "part (it moves with the part)\n");
}

TEST(InvalidScenarioTest, Cameras) {
  EXPECT_EQ(Diagnose(WithBase("cameras:\n  - {name: head, pos: [1, 0, 1], lookat: [0, 0, 0]}\n")),
            "bad.scenario.yaml:10:12: error[scenario]: camera name 'head' is reserved for the robot's head "
            "camera\n");
}

TEST(InvalidScenarioTest, SyntaxError) {
  EXPECT_EQ(Diagnose("roboflow_scenario: 1\nname: [t\n"),
            "bad.scenario.yaml:3:1: error[scenario]: not valid YAML: end of sequence flow not found\n");
}

TEST(InvalidScenarioTest, ReportsEveryErrorInFileOrder) {
  // randomize is read after events (it may name placed objects); the
  // diagnostics still come out in file order.
  EXPECT_EQ(
      Diagnose(WithBase("randomize:\n  b1: {yaw: -1}\nevents:\n  - {at_time: -1, move: {object: b1, pos: [0, "
                        "0, 0]}}\nrobot: {torso: 0.4}\n")),
      "bad.scenario.yaml:10:13: error[scenario]: randomize ranges must be non-negative, not -1\n"
      "bad.scenario.yaml:12:15: error[scenario]: at_time must be >= 0 s, not -1\n"
      "bad.scenario.yaml:13:16: error[scenario]: torso must be within 0..0.33 m, not 0.4\n");
  // Cross references are checked once the file is otherwise well formed, so
  // one bad item does not cause a cascade of "unknown name" errors.
  EXPECT_EQ(Diagnose(WithBase(
                "    - {type: block, name: b2, surface: table_1, size: [0.05, 0.05]}\nrandomize:\n  b2: "
                "{yaw: 0.1}\n")),
            "bad.scenario.yaml:9:55: error[scenario]: size must be a list of 3 numbers, not a sequence\n");
}

// Seeded random edits of valid files: every result must come back as
// diagnostics (or a scenario), never as an exception or a crash.
std::string Mutate(std::string text, std::mt19937_64& generator) {
  constexpr std::string_view kAlphabet = ":[]{},-# \n'\"ax0.9&*!|>";
  const int edits = 1 + static_cast<int>(generator() % 4);
  for (int i = 0; i < edits && !text.empty(); ++i) {
    const size_t at = generator() % text.size();
    switch (generator() % 3) {
      case 0:
        text.erase(at, 1 + generator() % 8);
        break;
      case 1:
        text.insert(at, 1, kAlphabet[generator() % kAlphabet.size()]);
        break;
      default:
        text.insert(at, text.substr(generator() % text.size(), 1 + generator() % 40));
        break;
    }
  }
  return text;
}

TEST(RobustnessTest, MutatedFilesNeverThrow) {
  const std::string scenario = core::ReadExistingFile(kData / "three_blocks.scenario.yaml");
  const std::string demo = core::ReadExistingFile(kData / "demos" / "blocks_in_box.demo.yaml");
  const std::string suite = core::ReadExistingFile(kData / "suite" / "paper.suite.yaml");
  std::mt19937_64 generator(2015);
  int rejected = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::string text = Mutate(scenario, generator);
    ASSERT_NO_THROW({
      ScenarioLoadResult result = ParseScenario(text, kData / "m.scenario.yaml");
      if (!result.scenario) ++rejected;
      if (result.scenario) ToYaml(*result.scenario);
    }) << text;
  }
  EXPECT_GT(rejected, 500);  // the edits do break most files
  for (int i = 0; i < 300; ++i) {
    const std::string demo_text = Mutate(demo, generator);
    ASSERT_NO_THROW(ParseDemo(demo_text, kData / "demos" / "m.demo.yaml")) << demo_text;
    const std::string suite_text = Mutate(suite, generator);
    ASSERT_NO_THROW(ParseSuite(suite_text, kData / "suite" / "m.suite.yaml")) << suite_text;
  }
  for (std::string_view text : {"", "{}", "[]", "~", "roboflow_scenario: 1", "roboflow_scenario:\n"}) {
    ScenarioLoadResult result = ParseScenario(text, "e.scenario.yaml");
    EXPECT_FALSE(result.scenario.has_value()) << text;
    EXPECT_TRUE(result.diagnostics.has_errors()) << text;
  }
}

}  // namespace
}  // namespace roboflow::scenario
