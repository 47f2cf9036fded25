// The navigator on the real PR2 model: tucking the arms, and every named
// location of the two-table room scenario.

#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "roboflow/control/robot.h"
#include "roboflow/control/stepper.h"
#include "roboflow/core/files.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"
#include "roboflow/nav/navigator.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

struct Pr2Run {
  NavReport report;
  double deepest_contact = std::numeric_limits<double>::infinity();  // robot vs world
  bool stable = true;
};

// Steps the PR2 through the control module's stepping loop (gravity
// compensation of the arms) until the navigator is done, then 0.5 s more.
Pr2Run Navigate(const mjModel* model, mjData* data, const control::RobotLayout& robot, const BaseLayout& base,
                const StaticMap& map, const Pose2d& goal, double timeout,
                const std::function<void(mjData*)>& event = {}) {
  Navigator navigator(model, map, base, goal);
  control::Stepper stepper(model, data, robot);
  stepper.AddController(&navigator);
  Pr2Run run;
  const double end = data->time + timeout;
  double settle_until = std::numeric_limits<double>::infinity();
  while (data->time < std::min(end, settle_until)) {
    if (event) event(data);
    if (stepper.Step() != control::SimStatus::kOk) {
      run.stable = false;
      ADD_FAILURE() << stepper.failure();
      break;
    }
    run.deepest_contact =
        std::min(run.deepest_contact, testing::RobotContactDistance(model, data, base.robot_body));
    if (navigator.done() && settle_until == std::numeric_limits<double>::infinity())
      settle_until = data->time + 0.5;
  }
  run.report = navigator.report();
  return run;
}

TEST(Pr2NavigationTest, TucksTheArmsBeforeDriving) {
  core::ModelPtr model = core::LoadModelFromFile(core::ModelPath("pr2/pr2_scene.xml").string());
  core::DataPtr data = core::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), mj_name2id(model.get(), mjOBJ_KEY, "untucked"));
  mj_forward(model.get(), data.get());
  const control::RobotLayout robot = control::ResolveRobot(model.get());
  const BaseLayout base = ResolveBase(model.get(), data.get());
  // An empty floor: the map is a 6 m square around the robot.
  StaticMapOptions options;
  options.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(-3, -3), Eigen::Vector2d(3, 3));
  const StaticMap map = BuildStaticMap(model.get(), data.get(), base.robot_body, options);
  const Pr2Run run = Navigate(model.get(), data.get(), robot, base, map, {1.0, 0.5, 1.0}, 20.0);
  ASSERT_EQ(run.report.outcome, NavOutcome::kSuccess) << run.report.message;
  EXPECT_TRUE(run.report.arms_tucked);
  EXPECT_LE(run.report.final_position_error, 0.05);
  EXPECT_LE(std::abs(run.report.final_yaw_error), 0.05);
  for (const control::Arm arm : {control::Arm::kRight, control::Arm::kLeft}) {
    const control::ArmJoints joints = control::ReadArmJoints(data.get(), robot.arm(arm));
    const control::ArmJoints tucked = TuckedArmJoints(arm);
    for (int j = 0; j < control::kArmDofs; ++j)
      EXPECT_NEAR(joints[j], tucked[j], 0.05) << control::ArmName(arm) << j;
  }
}

// The two-table room scenario, optionally with extra YAML appended (events).
world::ComposedWorld TwoTableRoom(const std::string& extra = "") {
  const auto path = core::DataDir() / "scenarios/examples/two_table_room.scenario.yaml";
  scenario::ScenarioLoadResult loaded = scenario::ParseScenario(core::ReadExistingFile(path) + extra, path);
  if (!loaded.scenario) throw std::runtime_error(loaded.diagnostics.FormatAll());
  world::ComposeResult composed = world::ComposeWorld(scenario::ApplyRandomization(*loaded.scenario, 0));
  if (!composed.world) throw std::runtime_error(composed.diagnostics.FormatAll());
  return std::move(*composed.world);
}

TEST(Pr2NavigationTest, ReachesEveryLocationOfTheTwoTableRoom) {
  const world::ComposedWorld world = TwoTableRoom();
  const mjModel* model = world.model.get();
  core::DataPtr data = core::MakeData(model);
  world::ResetToInitialState(world, data.get());
  const control::RobotLayout robot = control::ResolveRobot(model);
  const BaseLayout base = ResolveBase(model, data.get());
  const StaticMap map = BuildStaticMap(model, data.get(), base.robot_body);
  // Every wall, both tables and the chair are in the map; nothing parked
  // off-stage stretches it.
  EXPECT_LT(map.grid.spec().width * map.grid.spec().resolution, 11.0);

  // In the order a tour would visit them, and back to the start.
  const std::vector<std::string> tour = {"table_1", "corridor_west", "corridor_east", "table_2", "start"};
  for (const std::string& name : tour) {
    const world::LocationEntry* location = world.index.FindLocation(name);
    ASSERT_NE(location, nullptr) << name;
    const Pose2d goal{location->pose.x, location->pose.y, location->pose.yaw};
    const Pr2Run run = Navigate(model, data.get(), robot, base, map, goal, 60.0);
    ASSERT_TRUE(run.stable);
    ASSERT_EQ(run.report.outcome, NavOutcome::kSuccess) << name << ": " << run.report.message;
    EXPECT_LE(run.report.final_position_error, 0.05) << name;
    EXPECT_LE(std::abs(run.report.final_yaw_error), 0.05) << name;
    // The robot touched nothing (contacts would show penetration as < 0).
    EXPECT_EQ(run.deepest_contact, std::numeric_limits<double>::infinity()) << name;
    EXPECT_GT(run.deepest_contact, -0.01) << name;
  }
}

}  // namespace
}  // namespace roboflow::nav

namespace roboflow::nav {
namespace {

// A cart rolled into the corridor (a scenario `place` event) while the PR2
// drives from the west room to the east room: the laser sees it, no way
// around remains, and the navigation fails as blocked.
TEST(Pr2NavigationTest, ACartInTheCorridorBlocksThePath) {
  const world::ComposedWorld world = TwoTableRoom(
      "events:\n  - {at_time: 1.0, place: {type: obstacle, name: cart, pos: [3.0, 0.0], size: [0.5, 0.5, "
      "1.0]}}\n");
  const mjModel* model = world.model.get();
  core::DataPtr data = core::MakeData(model);
  world::ResetToInitialState(world, data.get());
  const control::RobotLayout robot = control::ResolveRobot(model);
  const BaseLayout base = ResolveBase(model, data.get());
  const StaticMap map = BuildStaticMap(model, data.get(), base.robot_body);
  bool placed = false;
  const Pr2Run run = Navigate(model, data.get(), robot, base, map, {4.6, 0.0, 0.0}, 30.0, [&](mjData* d) {
    if (!placed && d->time >= 1.0) {
      scenario::Furniture cart;
      cart.name = "cart";
      cart.spec = scenario::ObstacleSpec{};
      cart.pos = {3.0, 0.0};
      cart.size = {0.5, 0.5, 1.0};
      const world::ChangeResult change = world::ApplyEventAction(world, d, scenario::PlaceAction{cart});
      ASSERT_TRUE(change.ok()) << change.message;
      mj_forward(model, d);
      placed = true;
    }
  });
  ASSERT_TRUE(placed);
  EXPECT_EQ(run.report.outcome, NavOutcome::kBlocked) << run.report.message;
  EXPECT_LE(run.report.end_time, 1.0 + 0.05 + 1e-9);  // the first scan after it appeared
  EXPECT_EQ(run.deepest_contact, std::numeric_limits<double>::infinity());
  EXPECT_LT(base.Pose(data.get()).x, 3.0 - 0.25 - 0.334);
}

}  // namespace
}  // namespace roboflow::nav
