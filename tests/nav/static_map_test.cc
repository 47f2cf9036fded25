#include "roboflow/nav/static_map.h"

#include <algorithm>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/nav/robot_base.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

using ::testing::HasSubstr;

struct Loaded {
  core::ModelPtr model;
  core::DataPtr data;
  BaseLayout base;
};

Loaded Load(const std::string& world) {
  Loaded loaded;
  loaded.model = core::LoadModelFromXml(testing::Scene(world));
  loaded.data = core::MakeData(loaded.model.get());
  mj_forward(loaded.model.get(), loaded.data.get());
  loaded.base = ResolveBase(loaded.model.get(), loaded.data.get());
  return loaded;
}

StaticMapOptions Bounded(double x0, double y0, double x1, double y1) {
  StaticMapOptions options;
  options.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
  return options;
}

std::set<std::pair<int, int>> CellSet(const OccupancyGrid& grid) {
  std::set<std::pair<int, int>> cells;
  for (const Cell& c : grid.OccupiedCells()) cells.insert({c.ix, c.iy});
  return cells;
}

TEST(StaticMapTest, AlignedBoxOccupiesExactlyTheCellsItCovers) {
  // x in [1.0, 1.2], y in [0.5, 0.6]; origin (-1, -1), 5 cm cells.
  Loaded s = Load(testing::FloorBox("crate", 1.1, 0.55, 0.1, 0.05, 0.5));
  const StaticMap map = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, Bounded(-1, -1, 3, 3));
  EXPECT_EQ(map.grid.spec().width, 80);
  EXPECT_EQ(map.grid.spec().height, 80);
  EXPECT_DOUBLE_EQ(map.grid.spec().origin_x, -1.0);
  std::set<std::pair<int, int>> expected;
  for (int ix = 40; ix <= 43; ++ix) {
    for (int iy = 30; iy <= 31; ++iy) expected.insert({ix, iy});
  }
  EXPECT_EQ(CellSet(map.grid), expected);
  ASSERT_EQ(map.obstacles.size(), 1u);
  EXPECT_EQ(map.obstacles[0].name, "geom 'crate'");
}

TEST(StaticMapTest, RotatedBoxMarksCellsItsDiamondTouches) {
  // A 0.2 m square turned 45 degrees about (0, 0): |x| + |y| <= 0.1414.
  Loaded s = Load(testing::FloorBox("crate", 0.0, 0.0, 0.1, 0.1, 0.5, M_PI / 4.0));
  const StaticMap map = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, Bounded(-1, -1, 1, 1));
  const GridSpec& spec = map.grid.spec();
  auto occupied_at = [&](double x, double y) { return map.grid.Occupied(spec.CellOf({x, y})); };
  EXPECT_TRUE(occupied_at(0.01, 0.01));
  EXPECT_TRUE(occupied_at(0.12, 0.02));   // cell [0.10, 0.15] x [0, 0.05]: corner (0.1, 0) inside
  EXPECT_FALSE(occupied_at(0.12, 0.12));  // cell [0.10, 0.15]^2: nearest corner sum 0.2 > 0.1414
  EXPECT_TRUE(occupied_at(-0.12, -0.02));
  EXPECT_FALSE(occupied_at(0.16, 0.01));  // beyond the tip at 0.1414
  // Per quadrant the cells whose nearest corner (i, j) * 5 cm has i + j <= 2.
  EXPECT_EQ(map.grid.OccupiedCount(), 24);
}

TEST(StaticMapTest, LeavesOutRobotFreeMocapVisualAndOutOfBandGeometry) {
  const std::string world = testing::Table("table", 2.0, 0.0, 0.4, 0.6) +
                            testing::MocapObstacle("cart", 0.2, 0.2, 1.0) +
                            R"(<body name="lamp" pos="0 2 1.9"><geom type="box" size="0.2 0.2 0.1"/></body>
                               <body name="rug" pos="0 -2 0"><geom type="box" size="0.5 0.5 0.005" pos="0 0 0.005"/></body>
                               <body name="ball" pos="-2 0 0.5"><freejoint/><geom type="sphere" size="0.1"/></body>
                               <body name="picture" pos="-2 2 0.5"><geom type="box" size="0.3 0.3 0.3" contype="0" conaffinity="0"/></body>
                               <body name="post" pos="2 2 0"><geom name="post" type="cylinder" size="0.2 0.5" pos="0 0 0.5"/></body>)";
  Loaded s = Load(world);
  const StaticMap map = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body);
  std::vector<std::string> names;
  for (const auto& obstacle : map.obstacles) names.push_back(obstacle.name);
  EXPECT_THAT(names, ::testing::UnorderedElementsAre("geom 'table_top'", "geom #2 of body 'table'",
                                                     "geom #3 of body 'table'", "geom #4 of body 'table'",
                                                     "geom #5 of body 'table'", "geom 'post'"));
  // The robot stands at the origin: nothing of it is in the map.
  const GridSpec& spec = map.grid.spec();
  EXPECT_FALSE(map.grid.Occupied(spec.CellOf({0.0, 0.0})));
  // The cylinder's projection is bounded by a circumscribed 16-gon: it holds
  // the 0.2 m circle and not much more.
  const auto post = std::find_if(map.obstacles.begin(), map.obstacles.end(),
                                 [](const StaticObstacle& o) { return o.name == "geom 'post'"; });
  ASSERT_NE(post, map.obstacles.end());
  EXPECT_DOUBLE_EQ(ConvexDistance(post->shape, ConvexPolygon{{{2.2, 2.0}}}), 0.0);
  EXPECT_GT(ConvexDistance(post->shape, ConvexPolygon{{{2.21, 2.0}}}), 0.0);
  EXPECT_DOUBLE_EQ(post->z_min, 0.0);
  EXPECT_DOUBLE_EQ(post->z_max, 1.0);
  // Auto bounds: obstacles and robot padded by 1 m.
  EXPECT_LE(spec.origin_x, -1.0);
  EXPECT_GE(spec.origin_x + spec.width * spec.resolution, 3.2);
}

// Navigation goals out in the open are covered (padded like the geometry),
// so a goal far from all furniture is on the map.
TEST(StaticMapTest, AutoBoundsCoverTheGivenPoints) {
  Loaded s = Load(testing::Table("table", 2.0, 0.0, 0.4, 0.6));
  StaticMapOptions options;
  const GridSpec plain = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).grid.spec();
  EXPECT_FALSE(plain.Contains(plain.CellOf({-3.0, 4.0})));
  options.cover = {{-3.0, 4.0}};
  const GridSpec spec = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).grid.spec();
  EXPECT_LE(spec.origin_x, -4.0);
  EXPECT_GE(spec.origin_y + spec.height * spec.resolution, 5.0);
  EXPECT_GE(spec.origin_x + spec.width * spec.resolution, 3.4);  // the table's side still padded
}

// A run's map grows when a pose goal lies off it (docs/procedures.md), so a
// later navigation plans on a map shaped by earlier goals. The cells sit on
// one lattice of the resolution (up to rounding of the origin): the grown
// map holds every cell of the smaller one, at the same place, occupied or
// free as before.
TEST(StaticMapTest, AMapGrownToCoverMoreKeepsTheCellsItHad) {
  Loaded s =
      Load(testing::Table("table", 2.0, 0.3, 0.4, 0.6) + testing::Table("shelf", -1.2, -0.8, 0.3, 0.9));
  StaticMapOptions options;
  const OccupancyGrid small = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).grid;
  options.cover = {{-3.05, 4.12}, {5.3, -2.7}};
  const OccupancyGrid grown = BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).grid;
  ASSERT_GT(grown.spec().size(), small.spec().size());
  int occupied = 0;
  for (int iy = 0; iy < small.spec().height; ++iy) {
    for (int ix = 0; ix < small.spec().width; ++ix) {
      const Eigen::Vector2d centre = small.spec().CellCentre({ix, iy});
      const Cell there = grown.spec().CellOf(centre);
      ASSERT_TRUE(grown.spec().Contains(there));
      EXPECT_LT((grown.spec().CellCentre(there) - centre).norm(), 1e-9);
      EXPECT_EQ(grown.At(there), small.At({ix, iy})) << ix << ", " << iy;
      occupied += small.At({ix, iy}) != 0;
    }
  }
  EXPECT_GT(occupied, 0);
  EXPECT_EQ(grown.OccupiedCount(), small.OccupiedCount());
}

TEST(StaticMapTest, ExcludedBodiesAndArticulatedFurniture) {
  const std::string world =
      testing::FloorBox("parked", 1.0, 1.0, 0.2, 0.2, 0.5) +
      R"(<body name="cabinet" pos="-1 1 0"><geom name="cabinet" type="box" size="0.3 0.3 0.4" pos="0 0 0.4"/>
                                 <body name="drawer" pos="0.35 0 0.5"><joint name="drawer" type="slide" axis="1 0 0"/>
                                   <geom name="drawer" type="box" size="0.05 0.25 0.08"/></body></body>)";
  Loaded s = Load(world);
  StaticMapOptions options;
  options.exclude_bodies = {"parked"};
  std::vector<std::string> names;
  for (const auto& o : BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).obstacles) {
    names.push_back(o.name);
  }
  EXPECT_THAT(names, ::testing::UnorderedElementsAre("geom 'cabinet'", "geom 'drawer'"));
  options.include_articulated = false;
  names.clear();
  for (const auto& o : BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options).obstacles) {
    names.push_back(o.name);
  }
  EXPECT_THAT(names, ::testing::ElementsAre("geom 'cabinet'"));
  options.exclude_bodies = {"nosuch"};
  try {
    BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body, options);
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_STREQ(error.what(), "excluded body 'nosuch' is not in the model");
  }
}

TEST(StaticMapTest, RejectsPlanesOtherThanTheFloor) {
  Loaded s = Load(R"(<geom name="wall_plane" type="plane" size="2 2 0.1" pos="3 0 1" zaxis="-1 0 0"/>)");
  try {
    BuildStaticMap(s.model.get(), s.data.get(), s.base.robot_body);
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_THAT(error.what(), HasSubstr("geom 'wall_plane' is a plane that is not the floor"));
  }
}

TEST(RobotBaseTest, ResolvesTheBoxRobotAndReadsOdometry) {
  Loaded s = Load("");
  EXPECT_EQ(s.base.axes[0].drive, BaseDrive::kVelocity);
  EXPECT_EQ(s.base.axes[2].ctrl_max, 2.0);
  EXPECT_EQ(s.base.root_body, mj_name2id(s.model.get(), mjOBJ_BODY, "base_footprint"));
  EXPECT_TRUE(s.base.robot_body[mj_name2id(s.model.get(), mjOBJ_BODY, "robot_mast")]);
  EXPECT_EQ(s.base.RobotGeoms(s.model.get()).size(), 2u);
  s.data->qpos[0] = 1.5;
  s.data->qpos[1] = -0.5;
  s.data->qpos[2] = 7.0;  // more than a turn: odometry yaw stays continuous
  mj_forward(s.model.get(), s.data.get());
  const Pose2d X_MB = s.base.Pose(s.data.get());
  EXPECT_DOUBLE_EQ(X_MB.x, 1.5);
  EXPECT_DOUBLE_EQ(X_MB.y, -0.5);
  EXPECT_DOUBLE_EQ(X_MB.yaw, 7.0);
}

TEST(RobotBaseTest, ExplainsWhatIsMissing) {
  core::ModelPtr model = core::LoadModelFromXml(R"(
<mujoco><worldbody><body name="b"><joint name="base_x" type="slide" axis="1 0 0"/>
  <joint name="base_y" type="slide" axis="0 1 0"/><geom type="box" size="0.1 0.1 0.1"/></body></worldbody></mujoco>)");
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  try {
    ResolveBase(model.get(), data.get());
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "the model has no joint 'base_yaw' (the navigation base moves on base_x, base_y, base_yaw)");
  }
  core::ModelPtr wrong_order = core::LoadModelFromXml(R"(
<mujoco><worldbody><body name="b"><joint name="base_yaw" type="hinge" axis="0 0 1"/>
  <joint name="base_x" type="slide" axis="1 0 0"/><joint name="base_y" type="slide" axis="0 1 0"/>
  <geom type="box" size="0.1 0.1 0.1"/></body></worldbody>
  <actuator><velocity name="base_x" joint="base_x" kv="10"/><velocity name="base_y" joint="base_y" kv="10"/>
  <velocity name="base_yaw" joint="base_yaw" kv="10"/></actuator></mujoco>)");
  core::DataPtr wrong_data = core::MakeData(wrong_order.get());
  mj_forward(wrong_order.get(), wrong_data.get());
  try {
    ResolveBase(wrong_order.get(), wrong_data.get());
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_STREQ(error.what(), "joint 'base_x' must come before 'base_yaw' in the kinematic chain");
  }
}

}  // namespace
}  // namespace roboflow::nav
