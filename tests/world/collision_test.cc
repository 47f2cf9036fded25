#include "roboflow/world/collision.h"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"

namespace roboflow::world {
namespace {

// The configuration found in a composed world where MuJoCo 2.2.2's box-box
// collider reported dist -0.42 and -0.73 m for a block resting exactly on a
// table top turned 90 degrees (and the block fell through the table).
std::string BlockOnTurnedTable() {
  const double table_yaw = 1.5708, block_yaw = 2.0708;
  return fmt::format(R"(<mujoco>
  <worldbody>
    <body pos="0 2 0" quat="{} 0 0 {}"><geom type="box" size="0.3 0.5 0.015" pos="0 0 0.685"/></body>
    <body pos="-0.1 1.9 0.725" quat="{} 0 0 {}"><freejoint/><geom type="box" size="0.025 0.025 0.025"/></body>
  </worldbody>
</mujoco>)",
                     std::cos(table_yaw / 2), std::sin(table_yaw / 2), std::cos(block_yaw / 2),
                     std::sin(block_yaw / 2));
}

TEST(CollisionTest, PhantomBoxBoxContactsAreDroppedAndRealOnesKept) {
  InstallCollisionFixes();
  InstallCollisionFixes();  // idempotent
  TakeDroppedPhantomContacts();
  const core::ModelPtr model = core::LoadModelFromXml(BlockOnTurnedTable());
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  EXPECT_GT(TakeDroppedPhantomContacts(), 0);
  ASSERT_GE(data->ncon, 4);  // the four real corner contacts
  for (int i = 0; i < data->ncon; ++i) EXPECT_GT(data->contact[i].dist, -1e-3) << i;
  for (int i = 0; i < 1000; ++i) mj_step(model.get(), data.get());
  EXPECT_NEAR(data->qpos[2], 0.725, 0.001);  // still resting on the table
  EXPECT_NEAR(data->qpos[0], -0.1, 0.001);
}

TEST(CollisionTest, DeepButRealContactsStay) {
  InstallCollisionFixes();
  // A 5 cm block sunk 1 cm into a 10 cm slab: deep, but less than either box
  // is thick along the normal, so it is a real contact.
  const core::ModelPtr model = core::LoadModelFromXml(R"(<mujoco>
  <worldbody>
    <geom type="box" size="0.5 0.5 0.05" pos="0 0 0.05"/>
    <body pos="0 0 0.115"><freejoint/><geom type="box" size="0.025 0.025 0.025"/></body>
  </worldbody>
</mujoco>)");
  core::DataPtr data = core::MakeData(model.get());
  TakeDroppedPhantomContacts();
  mj_forward(model.get(), data.get());
  EXPECT_EQ(TakeDroppedPhantomContacts(), 0);
  ASSERT_GE(data->ncon, 1);
  // (2.2's box-box collider reports half the overlap of such deep contacts.)
  for (int i = 0; i < data->ncon; ++i) EXPECT_LT(data->contact[i].dist, -0.004) << i;
}

}  // namespace
}  // namespace roboflow::world
