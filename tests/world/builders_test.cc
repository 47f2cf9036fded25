// Physics of the built objects and furniture: what each type is for (cups
// nest, boxes hold, drawers open and stop, bottles slide) in MuJoCo 2.2.2 with
// the robot model's global settings. Numbers are printed for docs/world.md.
#include "roboflow/world/builders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "world_test_util.h"

namespace roboflow::world {
namespace {

using testing::ComposeOrFail;
using testing::Simulate;

constexpr const char* kTable = R"(
roboflow_scenario: 1
name: physics
world:
  furniture:
    - {type: table, name: table, pos: [0.0, 0.0], size: [0.8, 1.2, 0.74]}
)";

// Released 2 cm above the lower cup's rim: `offset` off its axis, turned by
// `yaw` (half a wall segment is the worst case for the polygon walls).
void ExpectNests(double offset, double yaw) {
  const std::string yaml = std::string(kTable) + fmt::format(R"(
  objects:
    - {{type: cup, name: lower, surface: table, at: [0.0, 0.0], radius: 0.04, height: 0.10, color: white}}
    - {{type: cup, name: upper, pos: [{}, 0.0, 0.86], yaw: {}, radius: 0.04, height: 0.10, color: red}}
)",
                                                             offset, yaw);
  ComposedWorld world = ComposeOrFail(yaml, false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  Simulate(m, data.get(), 3.0);
  const auto lower = *GetObjectPose(world, data.get(), "lower");
  const auto upper = *GetObjectPose(world, data.get(), "upper");
  const double height = 0.10;
  const double lower_bottom = lower.p_W[2] - height / 2, lower_rim = lower.p_W[2] + height / 2;
  const double upper_bottom = upper.p_W[2] - height / 2;
  const double axis_offset = std::hypot(upper.p_W[0] - lower.p_W[0], upper.p_W[1] - lower.p_W[1]);
  std::printf(
      "[ measure ] cup nesting (released %.3f m off axis, yaw %.3f): upper bottom %.4f m above the lower "
      "bottom, %.4f m below its rim, axis offset %.4f m\n",
      offset, yaw, upper_bottom - lower_bottom, lower_rim - upper_bottom, axis_offset);
  EXPECT_NEAR(lower_bottom, 0.74, 0.002);
  // Resting on the rim would leave its bottom at the rim or above.
  EXPECT_LT(upper_bottom, lower_rim - 0.05);
  EXPECT_GT(upper_bottom, lower_bottom + 0.005);
  EXPECT_LT(axis_offset, 0.01);
  // Upright: the cup's axis within a few degrees of vertical.
  mjtNum mat[9];
  mju_quat2Mat(mat, upper.q_W.data());
  EXPECT_GT(mat[8], std::cos(0.1));
}

TEST(CupTest, ReleasedAboveAnotherCupNestsInIt) { ExpectNests(0.0, 0.1); }

TEST(CupTest, NestsWhenReleasedOffAxisAndTurnedHalfASegment) { ExpectNests(0.008, M_PI / kCupSegments); }

// A real paper cup's rim is rolled: a ring of boxes whose outer faces make
// the rim's polygon at `radius` (so a 7 cm cup is 7 cm across its rim, as the
// gripper and perception see it), standing out from the wall's top and flush
// with it, so the top view shows a ~5 mm band (docs/world.md).
TEST(CupTest, RimIsARolledLipStandingOutFromTheWallAtTheRadius) {
  const std::string yaml = std::string(kTable) + R"(
  objects:
    - {type: cup, name: cup, surface: table, at: [0.0, 0.0], radius: 0.035, height: 0.10, color: white}
)";
  ComposedWorld world = ComposeOrFail(yaml, false);
  const mjModel* m = world.model.get();
  int lips = 0;
  double wall_outer_at_rim = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name == nullptr) continue;
    const std::string geom = name;
    const double* pos = m->geom_pos + 3 * g;
    const double* size = m->geom_size + 3 * g;
    if (geom.rfind("cup.lip_", 0) == 0) {
      ++lips;
      EXPECT_NEAR(std::hypot(pos[0], pos[1]) + size[0], 0.035, 1e-9) << geom;  // outer face at the radius
      EXPECT_NEAR(pos[2] + size[2], 0.05, 1e-9) << geom;                       // flush with the rim
      EXPECT_NEAR(2 * size[0], 0.0035 + 0.0025 / 2, 1e-9) << geom;             // overhang + half the wall
    } else if (geom.rfind("cup.wall_", 0) == 0) {
      // The wall's outer face at its top (the box is tilted by the taper).
      mjtNum mat[9];
      mju_quat2Mat(mat, m->geom_quat + 4 * g);
      const double top_outer_x = pos[0] + mat[0] * size[0] + mat[2] * size[2];
      const double top_outer_y = pos[1] + mat[3] * size[0] + mat[5] * size[2];
      wall_outer_at_rim = std::max(wall_outer_at_rim, std::hypot(top_outer_x, top_outer_y));
    }
  }
  EXPECT_EQ(lips, kCupSegments);
  // Under the lip the wall is 3.5 mm inside the rim (up to the polygon's corners).
  EXPECT_NEAR(wall_outer_at_rim, 0.035 - 0.0035, 0.002);
  const ObjectEntry* cup = world.index.FindObject("cup");
  ASSERT_NE(cup, nullptr);
  const auto& size = cup->geometry.size;
  EXPECT_EQ(size[0], 0.07);
  EXPECT_EQ(size[2], 0.10);
}

TEST(BoxTest, BlockDroppedIntoTheBoxStaysInside) {
  const std::string yaml = std::string(kTable) + R"(
  objects:
    - {type: box, name: bin, surface: table, at: [0.0, 0.0], yaw: 0.4, size: [0.22, 0.30, 0.12], color: blue}
    - {type: block, name: b1, pos: [0.02, 0.03, 0.95], yaw: 0.7, size: [0.05, 0.05, 0.05], color: red}
)";
  ComposedWorld world = ComposeOrFail(yaml, false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  Simulate(m, data.get(), 3.0);
  const auto bin = *GetObjectPose(world, data.get(), "bin");
  const auto block = *GetObjectPose(world, data.get(), "b1");
  // The block's centre in the bin's frame.
  const double yaw = 2 * std::atan2(bin.q_W[3], bin.q_W[0]);
  const double dx = block.p_W[0] - bin.p_W[0], dy = block.p_W[1] - bin.p_W[1];
  const double local_x = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double local_y = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  scenario::Object bin_spec;
  bin_spec.name = "bin";
  bin_spec.spec = scenario::BoxSpec{{0.22, 0.30, 0.12}};
  const double floor = bin.p_W[2] - 0.06 + DescribeObject(bin_spec, nullptr).inner_floor;
  EXPECT_LT(std::abs(local_x), 0.11 - 0.025);
  EXPECT_LT(std::abs(local_y), 0.15 - 0.025);
  EXPECT_NEAR(block.p_W[2], floor + 0.025, 0.002);
  // The bin itself did not move off its spot on the table.
  EXPECT_NEAR(bin.p_W[2], 0.74 + 0.06, 0.002);
}

constexpr const char* kCabinet = R"(
roboflow_scenario: 1
name: drawer
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [0.5, 0.3], yaw: 0.6, size: [0.5, 0.45, 0.75], drawers: 2}
)";

TEST(DrawerTest, OpensUnderATwentyNewtonPullAndStopsAtItsLimit) {
  ComposedWorld world = ComposeOrFail(kCabinet, false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  const DrawerEntry* drawer = world.index.FindDrawer("cabinet.drawer_1");
  ASSERT_NE(drawer, nullptr);
  EXPECT_NEAR(drawer->travel, 0.3, 1e-9);
  EXPECT_GE(drawer->handle_site_id, 0);
  // Left alone it stays shut.
  Simulate(m, data.get(), 1.0);
  EXPECT_LT(std::abs(data->qpos[drawer->qpos_adr]), 1e-4);
  // 20 N along the cabinet's front direction, at the handle body.
  const double yaw = 0.6;
  double time_to_02 = -1;
  double max_opening = 0;
  const int steps = static_cast<int>(4.0 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    data->xfrc_applied[6 * drawer->body_id + 0] = 20.0 * std::cos(yaw);
    data->xfrc_applied[6 * drawer->body_id + 1] = 20.0 * std::sin(yaw);
    mj_step(m, data.get());
    const double opening = data->qpos[drawer->qpos_adr];
    max_opening = std::max(max_opening, opening);
    if (time_to_02 < 0 && opening >= 0.2) time_to_02 = (i + 1) * m->opt.timestep;
  }
  EXPECT_FALSE(core::DescribeDataWarnings(data.get()).has_value());
  const double final_opening = data->qpos[drawer->qpos_adr];
  std::printf("[ measure ] drawer: 0.2 m after %.2f s at 20 N, final %.4f m, max %.4f m (limit %.3f m)\n",
              time_to_02, final_opening, max_opening, drawer->travel);
  EXPECT_GT(time_to_02, 0.0);
  EXPECT_LT(time_to_02, 2.0);
  EXPECT_NEAR(final_opening, drawer->travel, 0.005);
  EXPECT_LT(max_opening, drawer->travel + 0.01);
  // The other drawer did not move with it.
  EXPECT_LT(std::abs(data->qpos[world.index.FindDrawer("cabinet.drawer_2")->qpos_adr]), 1e-3);
  // The handle site moved out along the cabinet's front direction.
  mj_forward(m, data.get());
  const mjtNum* handle = data->site_xpos + 3 * drawer->handle_site_id;
  const double along = (handle[0] - 0.5) * std::cos(yaw) + (handle[1] - 0.3) * std::sin(yaw);
  EXPECT_NEAR(along, 0.25 + 0.035 + drawer->travel, 0.01);
}

TEST(BottleTest, SlidesWhenPushedSidewaysNearItsBase) {
  const std::string yaml = std::string(kTable) + R"(
  objects:
    - {type: bottle, name: bottle, surface: table, at: [0.0, 0.0], radius: 0.033, height: 0.22, color: green}
)";
  ComposedWorld world = ComposeOrFail(yaml, false);
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  Simulate(m, data.get(), 0.5);
  const auto start = *GetObjectPose(world, data.get(), "bottle");
  const ObjectEntry* bottle = world.index.FindObject("bottle");
  std::printf("[ measure ] bottle mass %.3f kg, COM %.3f m above its bottom\n", m->body_mass[bottle->body_id],
              data->xipos[3 * bottle->body_id + 2] - 0.74);
  // A pusher 3 cm above the table moving along +x at 0.1 m/s for 1 s, as a
  // kinematic pusher (or a gripper) would: the force at that point keeps the
  // bottle at the pusher's speed, up to 6 N.
  const int push_steps = static_cast<int>(1.0 / m->opt.timestep);
  double max_force = 0;
  for (int i = 0; i < push_steps; ++i) {
    mju_zero(data->qfrc_applied, m->nv);
    const double speed = data->qvel[bottle->dof_adr];
    const mjtNum force[3] = {std::clamp(200.0 * (0.1 - speed), 0.0, 6.0), 0, 0};
    max_force = std::max(max_force, force[0]);
    const mjtNum torque[3] = {0, 0, 0};
    const mjtNum point[3] = {data->xpos[3 * bottle->body_id], data->xpos[3 * bottle->body_id + 1], 0.77};
    mj_applyFT(m, data.get(), force, torque, point, bottle->body_id, data->qfrc_applied);
    mj_step(m, data.get());
  }
  mju_zero(data->qfrc_applied, m->nv);
  Simulate(m, data.get(), 1.0);
  const auto end = *GetObjectPose(world, data.get(), "bottle");
  mjtNum mat[9];
  mju_quat2Mat(mat, end.q_W.data());
  std::printf("[ measure ] bottle slid %.4f m along x, %.4f m across, tilt %.2f deg, peak push %.2f N\n",
              end.p_W[0] - start.p_W[0], end.p_W[1] - start.p_W[1],
              std::acos(std::min(1.0, mat[8])) * 180 / M_PI, max_force);
  EXPECT_NEAR(end.p_W[0] - start.p_W[0], 0.1, 0.02);
  EXPECT_LT(std::abs(end.p_W[1] - start.p_W[1]), 0.01);
  EXPECT_GT(mat[8], std::cos(0.05));            // still upright
  EXPECT_NEAR(end.p_W[2], 0.74 + 0.11, 0.002);  // still standing on the table
}

}  // namespace
}  // namespace roboflow::world
