#include "roboflow/nav/laser.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/nav/local_layer.h"
#include "roboflow/nav/robot_base.h"
#include "roboflow/nav/static_map.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

// Walls at x = +-3 (inner faces at +-2.95; 6 and 12 m long), a visual-only panel in front of
// the robot, and a mocap box parked under the floor.
class LaserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = core::LoadModelFromXml(testing::Scene(
        testing::FloorBox("front_wall", 3.0, 0.0, 0.05, 3.0, 1.0) +
        testing::FloorBox("back_wall", -3.0, 0.0, 0.05, 6.0, 1.0) +
        R"(<body name="poster" pos="1.5 0 0.3"><geom type="box" size="0.01 0.5 0.3" contype="0" conaffinity="0"/></body>)" +
        testing::MocapObstacle("cart", 0.2, 0.2, 1.0)));
    data = core::MakeData(model.get());
    mj_forward(model.get(), data.get());
    base = ResolveBase(model.get(), data.get());
  }
  core::ModelPtr model;
  core::DataPtr data;
  BaseLayout base;
};

TEST_F(LaserTest, RangesToKnownWallsThroughTheRobotsOwnBody) {
  Laser laser(model.get(), base.robot_body);
  const LaserScan scan = laser.Cast(model.get(), data.get());
  ASSERT_EQ(scan.ranges.size(), 640u);
  EXPECT_DOUBLE_EQ(scan.angles.front(), -2.2689);
  EXPECT_DOUBLE_EQ(scan.angles.back(), 2.2689);
  EXPECT_NEAR(scan.p_WS.z(), 0.303, 1e-12);
  const int front = mj_name2id(model.get(), mjOBJ_GEOM, "front_wall");
  const int back = mj_name2id(model.get(), mjOBJ_GEOM, "back_wall");
  int checked = 0;
  for (int i = 0; i < 640; ++i) {
    const double a = scan.angles[i];
    // The laser sits at x = 0.275, inside the robot's box: only walls count.
    const double c = std::cos(a);
    const double expected = c > 0 ? (2.95 - 0.275) / c : (2.95 + 0.275) / -c;
    const double y = 0.0 + expected * std::sin(a);
    if (std::abs(y) > (c > 0 ? 2.9 : 5.9)) continue;  // past a wall's end
    ASSERT_TRUE(scan.Valid(i)) << i;
    EXPECT_NEAR(scan.ranges[i], expected, 1e-9) << "beam " << i;
    EXPECT_EQ(scan.geoms[i], c > 0 ? front : back);
    ++checked;
  }
  EXPECT_GT(checked, 280);
  // The outermost beams (+-130 deg) look back through the robot at the back wall.
  EXPECT_NEAR(scan.ranges[0], 3.225 / std::cos(M_PI - 2.2689), 1e-9);
}

TEST_F(LaserTest, MaxRangeRateAndObstacleAppearing) {
  LaserOptions options;
  options.range_max = 2.0;
  Laser laser(model.get(), base.robot_body, options);
  const LaserScan empty = laser.Cast(model.get(), data.get());
  for (int i = 0; i < 640; ++i) EXPECT_FALSE(empty.Valid(i)) << i;  // walls are beyond 2 m

  data->mocap_pos[0] = 1.2;  // the cart's near face at x = 1.0
  data->mocap_pos[2] = 0.0;
  mj_forward(model.get(), data.get());
  const LaserScan seen = laser.Cast(model.get(), data.get());
  EXPECT_NEAR(seen.ranges[320], 1.0 - 0.275, 1e-3);  // beam 320 is 0.0036 rad off axis
  EXPECT_EQ(seen.geoms[320], mj_name2id(model.get(), mjOBJ_GEOM, "cart"));

  // 20 Hz of simulated time, whatever the physics step.
  int scans = 0;
  for (int step = 0; step < 500; ++step) {
    if (laser.Due(data->time)) {
      laser.Scan(model.get(), data.get());
      ++scans;
    }
    mj_step(model.get(), data.get());
  }
  EXPECT_EQ(scans, 20);
  EXPECT_EQ(laser.scans(), 20);
}

TEST_F(LaserTest, LocalLayerMarksUnknownObstaclesAndClearsWhenTheyLeave) {
  const StaticMap map = BuildStaticMap(model.get(), data.get(), base.robot_body);
  Laser laser(model.get(), base.robot_body);
  LocalObstacleLayer local(map);
  EXPECT_EQ(local.Integrate(laser.Cast(model.get(), data.get())), 0);  // only known walls
  data->mocap_pos[0] = 1.2;
  data->mocap_pos[2] = 0.0;
  mj_forward(model.get(), data.get());
  const int added = local.Integrate(laser.Cast(model.get(), data.get()));
  EXPECT_GE(added, 8);  // the 0.4 m face, 5 cm cells
  const GridSpec& spec = local.grid().spec();
  for (const Cell& cell : local.grid().OccupiedCells()) {
    const Eigen::Vector2d p = spec.CellCentre(cell);
    EXPECT_NEAR(p.x(), 1.0, 0.05);
    EXPECT_LE(std::abs(p.y()), 0.25);
  }
  data->mocap_pos[2] = -5.0;
  mj_forward(model.get(), data.get());
  EXPECT_EQ(local.Integrate(laser.Cast(model.get(), data.get())), 0);
  EXPECT_EQ(local.marked(), 0);
  EXPECT_EQ(local.grid().OccupiedCount(), 0);
}

TEST_F(LaserTest, MissingSiteIsAConfigError) {
  LaserOptions options;
  options.site = "head_laser";
  try {
    Laser laser(model.get(), base.robot_body, options);
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_STREQ(error.what(), "the model has no laser site 'head_laser'");
  }
}

}  // namespace
}  // namespace roboflow::nav
