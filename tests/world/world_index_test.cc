#include "roboflow/world/world_index.h"

#include <cmath>

#include <gtest/gtest.h>

#include "world_test_util.h"

namespace roboflow::world {
namespace {

using testing::ComposeOrFail;
using testing::kTabletop;
using testing::SurfaceTop;

TEST(WorldIndexTest, IndexNamesEveryThing) {
  ComposedWorld world = ComposeOrFail(kTabletop, true);
  const mjModel* m = world.model.get();
  const WorldIndex& index = world.index;
  ASSERT_NE(index.FindFurniture("table_1"), nullptr);
  EXPECT_EQ(index.FindFurniture("table_1")->body_id, mj_name2id(m, mjOBJ_BODY, "table_1"));
  EXPECT_NEAR(SurfaceTop(world, "table_1"), 0.74, 1e-12);
  const ObjectEntry* bin = index.FindObject("bin");
  ASSERT_NE(bin, nullptr);
  EXPECT_EQ(bin->qpos_adr, m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "bin")]);
  EXPECT_TRUE(bin->geometry.container);
  EXPECT_EQ(bin->type, scenario::ObjectType::kBox);
  EXPECT_EQ(bin->color, *scenario::ColorByName("blue"));
  ASSERT_NE(index.FindLocation("table_1"), nullptr);
  ASSERT_NE(index.FindCamera("overview"), nullptr);
  EXPECT_EQ(index.FindCamera("overview")->camera_id, mj_name2id(m, mjOBJ_CAMERA, "overview"));
  EXPECT_EQ(index.FindObject("nothing"), nullptr);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "head_camera"), 0);
  // Observer camera looks at its target: -z of the camera frame points there.
  core::DataPtr data = core::MakeData(m);
  mj_forward(m, data.get());
  const int camera = index.FindCamera("overview")->camera_id;
  const mjtNum* R = data->cam_xmat + 9 * camera;
  const double to_target[3] = {0.7 - 2.0, 0.0 + 1.6, 0.75 - 1.9};
  const double norm =
      std::sqrt(to_target[0] * to_target[0] + to_target[1] * to_target[1] + to_target[2] * to_target[2]);
  EXPECT_NEAR(-(R[2] * to_target[0] + R[5] * to_target[1] + R[8] * to_target[2]) / norm, 1.0, 1e-9);
}

TEST(WorldIndexTest, PartsAreFoundByTheirDottedNames) {
  ComposedWorld world = ComposeOrFail(R"(roboflow_scenario: 1
name: parts
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.0, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
)",
                                      false);
  const WorldIndex& index = world.index;
  const SurfaceEntry* drawer_floor = index.FindSurface("cabinet.drawer_2");
  ASSERT_NE(drawer_floor, nullptr);
  EXPECT_EQ(drawer_floor->furniture, "cabinet");
  ASSERT_NE(index.FindSurface("cabinet"), nullptr);  // its top
  const DrawerEntry* drawer = index.FindDrawer("cabinet.drawer_2");
  ASSERT_NE(drawer, nullptr);
  EXPECT_EQ(drawer->part, "drawer_2");
  EXPECT_EQ(drawer->body_id, drawer_floor->body_id);
  const MarkerEntry* marker = index.FindMarker("cabinet.drawer_2.marker");
  ASSERT_NE(marker, nullptr);
  EXPECT_EQ(marker->id, drawer->marker_id);
  EXPECT_EQ(marker->attached_to, "cabinet.drawer_2");
  EXPECT_EQ(index.FindSurface("cabinet.drawer_3"), nullptr);
  EXPECT_EQ(index.FindDrawer("cabinet"), nullptr);
  EXPECT_EQ(index.FindFurniture("cabinet.drawer_1"), nullptr);
}

}  // namespace
}  // namespace roboflow::world
