#include "roboflow/world/changes.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/world/compose.h"
#include "roboflow/world/placement.h"
#include "world_test_util.h"

namespace roboflow::world {
namespace {

using testing::ComposeOrFail;
using testing::kTabletop;
using testing::Simulate;

// The object's centre in the container's frame (x, y) and its height above
// the container's bottom.
std::array<double, 3> InContainer(const ObjectPose& object, const ObjectPose& container, double half_height) {
  const double yaw = 2 * std::atan2(container.q_W[3], container.q_W[0]);
  const double dx = object.p_W[0] - container.p_W[0], dy = object.p_W[1] - container.p_W[1];
  return {std::cos(yaw) * dx + std::sin(yaw) * dy, -std::sin(yaw) * dx + std::cos(yaw) * dy,
          object.p_W[2] - (container.p_W[2] - half_height)};
}

TEST(ChangesTest, MoveIntoAnOpenBoxRestsInside) {
  ComposedWorld world = ComposeOrFail(kTabletop, false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  // The event fires in a settled world: the bin has sunk into the table by
  // the contact's softness, so its bottom is no longer exactly the top.
  Simulate(m, data.get(), 1.0);
  const ObjectEntry& bin = *world.index.FindObject("bin");
  const ObjectPose bin_before = *GetObjectPose(world, data.get(), "bin");
  const double sink = 0.74 - (bin_before.p_W[2] - bin.geometry.size[2] / 2);
  std::printf("the bin rests %.4f mm deep in the table\n", sink * 1000);
  EXPECT_GT(std::abs(sink), kComposedHeightTolerance);
  EXPECT_LT(std::abs(sink), kSettledHeightTolerance);

  const scenario::MoveAction move{"b1", scenario::OnSurface{"table_1", {0.03, -0.30}, {}}, 0.4, {}};
  const ChangeResult result = ApplyEventAction(world, data.get(), move);
  ASSERT_TRUE(result.ok()) << result.message;
  mj_forward(m, data.get());
  // Put on the bin's floor, not on the table inside the bin's floor.
  const ObjectPose placed = *GetObjectPose(world, data.get(), "b1");
  EXPECT_NEAR(InContainer(placed, bin_before, 0.06)[2], bin.geometry.inner_floor + 0.025, 1e-9);
  Simulate(m, data.get(), 1.0);
  const ObjectPose bin_after = *GetObjectPose(world, data.get(), "bin");
  const std::array<double, 3> local = InContainer(*GetObjectPose(world, data.get(), "b1"), bin_after, 0.06);
  const double reach = 0.025 * (std::cos(0.4) + std::sin(0.4));  // half the turned block's footprint
  EXPECT_LT(std::abs(local[0]), bin.geometry.interior[0] / 2 - reach + 0.002);
  EXPECT_LT(std::abs(local[1]), bin.geometry.interior[1] / 2 - reach + 0.002);
  EXPECT_NEAR(local[2], bin.geometry.inner_floor + 0.025, 0.002);  // resting on the bin's floor
  EXPECT_NEAR(bin_after.p_W[0], bin_before.p_W[0], 0.002);         // and the bin stayed put
  EXPECT_NEAR(bin_after.p_W[1], bin_before.p_W[1], 0.002);

  // What is in the bin takes its spot there.
  const ChangeResult second =
      MoveObject(world, data.get(), "c1", scenario::OnSurface{"table_1", {0.03, -0.30}, {}}, 0.0);
  EXPECT_EQ(second.status, ChangeStatus::kOccupied);
  EXPECT_EQ(second.message, "the spot for 'c1' is taken by 'b1'");
  const ChangeResult beside =
      MoveObject(world, data.get(), "c1", scenario::OnSurface{"table_1", {-0.04, -0.40}, {}}, 0.0);
  EXPECT_TRUE(beside.ok()) << beside.message;
}

// One scenario composes four objects where the other scenario's events put
// them (`move`s into a turned box, onto a turned table and 5 mm beside the
// box's wall, a `place` on the floor): the same requests give the same
// poses, bit for bit. (Beside the wall is inside the box's world-aligned
// bounding box, which events used to test against.)
TEST(ChangesTest, EventsPlaceAsCompositionDoes) {
  constexpr const char* kFurniture = R"(roboflow_scenario: 1
name: same_rule
world:
  furniture:
    - {type: table, name: table, pos: [1.0, 0.2], yaw: 0.3, size: [0.7, 1.2, 0.72]}
  objects:
    - {type: box, name: bin, surface: table, at: [0.1, -0.3], yaw: 0.4, size: [0.24, 0.32, 0.12]}
)";
  const std::string composed = std::string(kFurniture) + R"(
    - {type: block, name: inside, surface: table, at: [0.12, -0.26], yaw: 0.5, size: [0.05, 0.06, 0.04]}
    - {type: cup, name: cup, surface: table, at: [-0.1, 0.25], yaw: 0.2, radius: 0.04, height: 0.1}
    - {type: block, name: beside, surface: table, at: [0.2382, -0.2416], yaw: 0.4, size: [0.05, 0.05, 0.05]}
)";
  const std::string evented = std::string(kFurniture) + R"(
    - {type: block, name: inside, pos: [3.0, 3.0, 0.0], size: [0.05, 0.06, 0.04]}
    - {type: cup, name: cup, pos: [3.0, 3.5, 0.0], radius: 0.04, height: 0.1}
    - {type: block, name: beside, pos: [3.0, 4.0, 0.0], size: [0.05, 0.05, 0.05]}
events:
  - {at_time: 1.0, move: {object: inside, surface: table, at: [0.12, -0.26], yaw: 0.5}}
  - {at_time: 1.0, move: {object: cup, surface: table, at: [-0.1, 0.25], yaw: 0.2}}
  - {at_time: 1.0, move: {object: beside, surface: table, at: [0.2382, -0.2416], yaw: 0.4}}
  - {at_time: 1.0, place: {type: block, name: floor_block, pos: [0.2, -0.6, 0.0], yaw: 0.7, size: [0.05, 0.05, 0.05]}}
)";
  ComposedWorld reference = ComposeOrFail(composed + R"(
    - {type: block, name: floor_block, pos: [0.2, -0.6, 0.0], yaw: 0.7, size: [0.05, 0.05, 0.05]}
)",
                                          false);
  EXPECT_EQ(reference.index.FindObject("inside")->support, "bin");
  const scenario::Scenario scenario = testing::ParseScenarioOrFail(evented);
  ComposeOptions options;
  options.include_robot = false;
  ComposeResult result = ComposeWorld(scenario, options);
  ASSERT_TRUE(result.world) << result.diagnostics.FormatAll();
  const ComposedWorld& world = *result.world;
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  for (const scenario::Event& event : scenario.events) {
    const ChangeResult change = ApplyEventAction(world, data.get(), event.action);
    ASSERT_TRUE(change.ok()) << change.message;
  }
  for (const char* name : {"inside", "cup", "beside", "floor_block"}) {
    const ObjectEntry& expected = *reference.index.FindObject(name);
    const ObjectPose pose = *GetObjectPose(world, data.get(), name);
    const std::array<double, 4> q_W = YawQuat(expected.yaw);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(pose.p_W[i], expected.p_W[i]) << name << " " << i;
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(pose.q_W[i], q_W[i]) << name << " " << i;
  }
  // And a spot the composer refuses, the event refuses.
  EXPECT_NE(testing::ComposeErrors(composed + R"(
    - {type: block, name: floor_block, surface: table, at: [-0.1, 0.27], size: [0.05, 0.05, 0.05]}
)")
                .find("'floor_block' overlaps 'cup'"),
            std::string::npos);
  const ChangeResult refused =
      MoveObject(world, data.get(), "floor_block", scenario::OnSurface{"table", {-0.1, 0.27}, {}}, 0.0);
  EXPECT_EQ(refused.message, "the spot for 'floor_block' is taken by 'cup'");
}

TEST(ChangesTest, MovingOntoAnOccupiedSpotOrUnknownSurfaceIsRefused) {
  ComposedWorld world = ComposeOrFail(kTabletop, false);
  core::DataPtr data = core::MakeData(world.model.get());
  ResetToInitialState(world, data.get());
  // Onto the cup (onto the bin's spot is into the bin: MoveIntoAnOpenBoxRestsInside).
  ChangeResult result =
      MoveObject(world, data.get(), "b1", scenario::OnSurface{"table_1", {0.1, 0.35}, {}}, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kOccupied);
  EXPECT_EQ(result.message, "the spot for 'b1' is taken by 'c1'");
  // Onto the bin's wall: it would have to fit inside the walls.
  result = MoveObject(world, data.get(), "b1", scenario::OnSurface{"table_1", {0.1, -0.35}, {}}, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kOccupied);
  EXPECT_EQ(result.message, "the spot for 'b1' is taken by 'bin'");
  const scenario::OnSurface onto_bin{"table_1", {0.0, -0.35}, {}};
  result = MoveObject(world, data.get(), "b1", scenario::OnSurface{"sofa", {0, 0}, {}}, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kUnknownSurface);
  EXPECT_EQ(result.message, "no surface 'sofa' in the world");
  result = MoveObject(world, data.get(), "b1", scenario::OnSurface{"table_1", {0.29, 0}, {}}, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kDoesNotFit);
  result = MoveObject(world, data.get(), "ghost", onto_bin, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kUnknownItem);
  // A surface of furniture that has not arrived yet.
  scenario::Object cup;
  cup.name = "c4";
  result = MoveObject(world, data.get(), "c4", scenario::OnSurface{"cart", {0, 0}, {}}, 0.0);
  EXPECT_EQ(result.status, ChangeStatus::kUnknownSurface);
  EXPECT_EQ(result.message, "surface 'cart' is not in the world yet (its place event has not fired)");
}

TEST(ChangesTest, ObjectInADrawerTravelsWithIt) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: drawer_contents
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.0, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 1}
  objects:
    - {type: block, name: b1, surface: cabinet, at: [0.0, 0.0], size: [0.05, 0.05, 0.05]}
)",
                                      false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  // Into the closed drawer (drawer floors are surfaces of the world index).
  const ChangeResult moved =
      MoveObject(world, data.get(), "b1", scenario::OnSurface{"cabinet.drawer_1", {0.1, 0.05}, {}}, 0.0);
  ASSERT_TRUE(moved.ok()) << moved.message;
  mj_forward(m, data.get());
  Simulate(m, data.get(), 0.5);
  const double floor = world.index.FindSurface("cabinet.drawer_1")->geometry.top_z;
  const auto before = *GetObjectPose(world, data.get(), "b1");
  EXPECT_NEAR(before.p_W[2], floor + 0.025, 0.002);
  // Pull the drawer open (front faces -x in W): the block rides along.
  const DrawerEntry* drawer = world.index.FindDrawer("cabinet.drawer_1");
  for (int i = 0; i < 1500; ++i) {
    data->xfrc_applied[6 * drawer->body_id] = -20.0;
    mj_step(m, data.get());
  }
  const double opening = data->qpos[drawer->qpos_adr];
  const auto after = *GetObjectPose(world, data.get(), "b1");
  EXPECT_NEAR(opening, drawer->travel, 0.005);
  // Along, give or take the slip when the drawer hits its stop at ~0.5 m/s.
  EXPECT_NEAR(before.p_W[0] - after.p_W[0], opening, 0.02);
  EXPECT_NEAR(after.p_W[2], floor + 0.025, 0.002);
  // Moving onto the open drawer uses where it is now.
  const ChangeResult again =
      MoveObject(world, data.get(), "b1", scenario::OnSurface{"cabinet.drawer_1", {0.1, 0.05}, {}}, 0.0);
  ASSERT_TRUE(again.ok()) << again.message;
  EXPECT_NEAR(GetObjectPose(world, data.get(), "b1")->p_W[0], before.p_W[0] - opening, 0.001);
}

TEST(ChangesTest, SetDrawerEventCarriesWhatLiesInIt) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: drawer_event
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.0, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: block, name: in_drawer, surface: cabinet.drawer_1, at: [0.05, 0.05], size: [0.05, 0.05, 0.05]}
    - {type: block, name: on_top, surface: cabinet, at: [0.0, 0.0], size: [0.05, 0.05, 0.05]}
    - {type: block, name: below, surface: cabinet.drawer_2, at: [0.0, 0.0], size: [0.05, 0.05, 0.05]}
)",
                                      false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  Simulate(m, data.get(), 0.3);
  const DrawerEntry* drawer = world.index.FindDrawer("cabinet.drawer_1");
  const auto in_before = *GetObjectPose(world, data.get(), "in_drawer");
  const auto top_before = *GetObjectPose(world, data.get(), "on_top");
  const auto below_before = *GetObjectPose(world, data.get(), "below");
  const scenario::SetDrawerAction open{"cabinet", "drawer_1", 0.2, {}};
  const ChangeResult result = ApplyEventAction(world, data.get(), open);
  ASSERT_TRUE(result.ok()) << result.message;
  mj_forward(m, data.get());
  EXPECT_DOUBLE_EQ(data->qpos[drawer->qpos_adr], 0.2);
  // The drawer's front faces -x in W: what lies in it moved 0.2 m that way,
  // what lies on the cabinet and in the drawer below did not.
  const auto in_after = *GetObjectPose(world, data.get(), "in_drawer");
  EXPECT_NEAR(in_after.p_W[0], in_before.p_W[0] - 0.2, 1e-9);
  EXPECT_NEAR(in_after.p_W[1], in_before.p_W[1], 1e-9);
  EXPECT_EQ(GetObjectPose(world, data.get(), "on_top")->p_W, top_before.p_W);
  EXPECT_EQ(GetObjectPose(world, data.get(), "below")->p_W, below_before.p_W);
  // And it stays there: the drawer holds its opening, the block its floor.
  Simulate(m, data.get(), 0.5);
  EXPECT_NEAR(data->qpos[drawer->qpos_adr], 0.2, 0.002);
  const auto settled = *GetObjectPose(world, data.get(), "in_drawer");
  EXPECT_NEAR(settled.p_W[0], in_after.p_W[0], 0.002);
  EXPECT_NEAR(settled.p_W[2], in_before.p_W[2], 0.002);
  // Closing it again brings the block back.
  ASSERT_TRUE(SetDrawerOpening(world, data.get(), "cabinet.drawer_1", 0.0).ok());
  EXPECT_NEAR(GetObjectPose(world, data.get(), "in_drawer")->p_W[0], settled.p_W[0] + 0.2, 1e-9);
  // Past the slide, or a drawer that is not there: refused, nothing changed.
  ChangeResult refused = SetDrawerOpening(world, data.get(), "cabinet.drawer_1", drawer->travel + 0.01);
  EXPECT_EQ(refused.status, ChangeStatus::kDoesNotFit);
  EXPECT_EQ(refused.message,
            fmt::format("cabinet.drawer_1 opens 0..{:.3f} m, not {}", drawer->travel, drawer->travel + 0.01));
  refused = SetDrawerOpening(world, data.get(), "cabinet.drawer_7", 0.1);
  EXPECT_EQ(refused.status, ChangeStatus::kUnknownItem);
  EXPECT_EQ(refused.message, "no drawer 'cabinet.drawer_7' in the world");
  EXPECT_DOUBLE_EQ(data->qpos[drawer->qpos_adr], 0.0);
}

TEST(ChangesTest, SetDrawerEventIsRefusedWhenSomethingStandsInFront) {
  // A crate stands on the floor in front of the drawers of `side`; the
  // robot stands 0.55 m from the front of `cabinet`.
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: drawer_blocked
robot: {base: [0.0, 0.0, 0.0]}
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [0.8, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 1}
    - {type: cabinet, name: side, pos: [0.8, 1.5], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: block, name: crate, pos: [0.35, 1.5, 0.0], size: [0.1, 0.1, 0.5]}
)",
                                      true);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  const DrawerEntry* side = world.index.FindDrawer("side.drawer_2");
  ChangeResult refused = SetDrawerOpening(world, data.get(), "side.drawer_2", 0.2);
  EXPECT_EQ(refused.status, ChangeStatus::kOccupied);
  EXPECT_THAT(refused.message,
              ::testing::MatchesRegex("side.drawer_2 cannot open to 0.2 m: crate \\(0.0[0-9]+ m "
                                      "deep\\) is in the way"));
  EXPECT_DOUBLE_EQ(data->qpos[side->qpos_adr], 0.0);
  ChangeResult opened = SetDrawerOpening(world, data.get(), "side.drawer_2", 0.03);
  EXPECT_TRUE(opened.ok()) << opened.message;
  // Into the robot: refused, the drawer left as it was.
  const DrawerEntry* front = world.index.FindDrawer("cabinet.drawer_1");
  refused = SetDrawerOpening(world, data.get(), "cabinet.drawer_1", front->travel);
  EXPECT_EQ(refused.status, ChangeStatus::kOccupied);
  EXPECT_THAT(refused.message, ::testing::MatchesRegex(fmt::format(
                                   "cabinet.drawer_1 cannot open to {} m: the robot is in the way, "
                                   "its r_[a-z_]+ \\(0.0[0-9]+ m deep\\) would be inside it",
                                   front->travel)));
  EXPECT_DOUBLE_EQ(data->qpos[front->qpos_adr], 0.0);
  opened = SetDrawerOpening(world, data.get(), "cabinet.drawer_1", 0.1);
  EXPECT_TRUE(opened.ok()) << opened.message;
}

TEST(ChangesTest, StandaloneFilesLoadFromDisk) {
  ComposedWorld world = ComposeOrFail(kTabletop, true);
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "roboflow_world_standalone_test";
  std::filesystem::remove_all(folder);
  WriteStandalone(world, folder / "tabletop.xml");
  const core::ModelPtr model = core::LoadModelFromFile((folder / "tabletop.xml").string());
  EXPECT_EQ(model->nbody, world.model->nbody);
  EXPECT_EQ(model->ngeom, world.model->ngeom);
  EXPECT_EQ(model->nq, world.model->nq);
  EXPECT_THROW(WriteStandalone(world, folder / "pr2.xml"), std::runtime_error);
  std::filesystem::remove_all(folder);
}

TEST(ChangesTest, StandaloneKeyframeHoldsTheInitialState) {
  ComposedWorld world = ComposeOrFail(kTabletop, true);
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "roboflow_world_keyframe_test";
  std::filesystem::remove_all(folder);
  WriteStandalone(world, folder / "tabletop.xml");
  const core::ModelPtr model = core::LoadModelFromFile((folder / "tabletop.xml").string());
  core::DataPtr data = core::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), mj_name2id(model.get(), mjOBJ_KEY, "initial"));
  for (int i = 0; i < model->nq; ++i)
    EXPECT_DOUBLE_EQ(data->qpos[i], world.initial_qpos[static_cast<size_t>(i)]);
  for (int i = 0; i < model->nu; ++i)
    EXPECT_DOUBLE_EQ(data->ctrl[i], world.initial_ctrl[static_cast<size_t>(i)]);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace roboflow::world
