#include "roboflow/world/placement.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace roboflow::world {
namespace {

// A 0.6 x 1.0 m table top at 0.7 m, its frame at (1, 2) turned by 0.5 rad.
SurfaceGeometry Table() {
  SurfaceGeometry table;
  table.name = "table";
  table.body = "table";
  table.frame = {1.0, 2.0, 0.5};
  table.half = {0.3, 0.5};
  table.top_z = 0.7;
  return table;
}

PlacementRequest OnTable(const SurfaceGeometry& table, std::array<double, 2> at, double yaw,
                         std::array<double, 3> size) {
  PlacementRequest request;
  request.size = size;
  request.surface = &table;
  request.X_WS = table.frame;
  request.at = at;
  request.yaw = yaw;
  return request;
}

// An open box of 0.2 x 0.3 x 0.1 m with 5 mm walls standing on the table at `at`.
Occupant Bin(const SurfaceGeometry& table, std::array<double, 2> at) {
  const PlacementOutcome rest = Rest(OnTable(table, at, 0.0, {0.2, 0.3, 0.1}), {});
  Occupant bin;
  bin.name = "bin";
  bin.box = UprightBoxAt(rest.p_W, rest.yaw_W, {0.2, 0.3, 0.1});
  bin.container = true;
  bin.interior = {0.19, 0.29};
  bin.inner_floor = 0.005;
  return bin;
}

using Occupants = std::vector<Occupant>;

Occupant Block(const char* name, const std::array<double, 3>& p_W, double yaw) {
  return {name, UprightBoxAt(p_W, yaw, {0.05, 0.05, 0.05})};
}

TEST(PlacementTest, RestsOnTheSurfaceInItsFrame) {
  const SurfaceGeometry table = Table();
  const PlacementOutcome rest = Rest(OnTable(table, {0.1, -0.2}, 0.3, {0.05, 0.05, 0.08}), {});
  ASSERT_TRUE(rest.ok());
  EXPECT_NEAR(rest.p_W[0], 1.0 + std::cos(0.5) * 0.1 + std::sin(0.5) * 0.2, 1e-12);
  EXPECT_NEAR(rest.p_W[1], 2.0 + std::sin(0.5) * 0.1 - std::cos(0.5) * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(rest.p_W[2], 0.7 + 0.04);
  EXPECT_DOUBLE_EQ(rest.yaw_W, 0.8);
  EXPECT_EQ(rest.support, "table");
}

TEST(PlacementTest, BottomCentreAtAPositionStandsOnNothing) {
  PlacementRequest request;
  request.size = {0.05, 0.05, 0.08};
  request.bottom_W = {0.3, -0.2, 0.0};
  request.yaw = 0.2;
  const PlacementOutcome rest = Rest(request, {});
  ASSERT_TRUE(rest.ok());
  EXPECT_EQ(rest.p_W, (std::array<double, 3>{0.3, -0.2, 0.04}));
  EXPECT_EQ(rest.yaw_W, 0.2);
  EXPECT_EQ(rest.support, "");
}

TEST(PlacementTest, ReachingPastTheEdgeDoesNotFit) {
  const SurfaceGeometry table = Table();
  // A 5 cm square 3 cm from the edge of the table's x reaches 2.5 cm: it
  // fits; turned by 45 degrees it reaches 3.54 cm, 5.4 mm past the edge.
  EXPECT_TRUE(Rest(OnTable(table, {0.27, 0.0}, 0.0, {0.05, 0.05, 0.05}), {}).ok());
  const PlacementOutcome turned = Rest(OnTable(table, {0.27, 0.0}, M_PI / 4, {0.05, 0.05, 0.05}), {});
  EXPECT_EQ(turned.status, PlacementStatus::kDoesNotFit);
  EXPECT_NEAR(turned.overhang, 0.27 + 0.025 * std::sqrt(2.0) - 0.3, 1e-12);
}

TEST(PlacementTest, AnotherObjectInTheWayBlocksButTouchingDoesNot) {
  const SurfaceGeometry table = Table();
  const PlacementOutcome first = Rest(OnTable(table, {0.0, 0.0}, 0.0, {0.05, 0.05, 0.05}), {});
  const std::vector<Occupant> occupants = {Block("b1", first.p_W, first.yaw_W)};
  // 4 cm apart along the table's x: 1 cm into each other.
  const PlacementOutcome overlapping = Rest(OnTable(table, {0.04, 0.0}, 0.0, {0.05, 0.05, 0.05}), occupants);
  EXPECT_EQ(overlapping.status, PlacementStatus::kBlocked);
  EXPECT_EQ(overlapping.blocker, "b1");
  EXPECT_FALSE(overlapping.blocker_is_container);
  EXPECT_EQ(overlapping.inside, "");
  // 4.95 cm apart: 0.5 mm of interpenetration is touching.
  EXPECT_TRUE(Rest(OnTable(table, {0.0495, 0.0}, 0.0, {0.05, 0.05, 0.05}), occupants).ok());
  // Above it (a shelf's worth higher) is free.
  PlacementRequest above;
  above.size = {0.05, 0.05, 0.05};
  above.bottom_W = {first.p_W[0], first.p_W[1], 0.7 + 0.05};
  EXPECT_TRUE(Rest(above, occupants).ok());
}

TEST(PlacementTest, AnOpenContainerTakesWhatFitsInsideOntoItsFloor) {
  const SurfaceGeometry table = Table();
  const std::vector<Occupant> occupants = {Bin(table, {0.0, 0.1})};
  const PlacementOutcome inside = Rest(OnTable(table, {0.03, 0.15}, 0.4, {0.05, 0.05, 0.05}), occupants);
  ASSERT_TRUE(inside.ok());
  EXPECT_EQ(inside.support, "bin");
  EXPECT_DOUBLE_EQ(inside.p_W[2], 0.7 + 0.005 + 0.025);
  // Across its wall: the walls are in the way.
  const PlacementOutcome across = Rest(OnTable(table, {0.1, 0.1}, 0.0, {0.05, 0.05, 0.05}), occupants);
  EXPECT_EQ(across.status, PlacementStatus::kBlocked);
  EXPECT_EQ(across.blocker, "bin");
  EXPECT_TRUE(across.blocker_is_container);
}

TEST(PlacementTest, RaisedIntoAContainerItMustNotOverlapWhatIsInThere) {
  const SurfaceGeometry table = Table();
  const Occupant bin = Bin(table, {0.0, 0.1});
  const PlacementOutcome first = Rest(OnTable(table, {0.0, 0.05}, 0.0, {0.05, 0.05, 0.05}), Occupants{bin});
  ASSERT_EQ(first.support, "bin");
  const std::vector<Occupant> occupants = {bin, Block("b1", first.p_W, first.yaw_W)};
  const PlacementOutcome second = Rest(OnTable(table, {0.02, 0.05}, 0.0, {0.05, 0.05, 0.05}), occupants);
  EXPECT_EQ(second.status, PlacementStatus::kBlocked);
  EXPECT_EQ(second.blocker, "b1");
  const PlacementOutcome beside = Rest(OnTable(table, {0.0, 0.17}, 0.0, {0.05, 0.05, 0.05}), occupants);
  ASSERT_TRUE(beside.ok());
  EXPECT_EQ(beside.support, "bin");
  // Something held just above that spot: clear of the object standing on
  // the table top, in the way once the object is raised onto the bin's floor.
  const Occupant held = Block("held", {beside.p_W[0], beside.p_W[1], 0.75 + 0.025}, beside.yaw_W);
  const PlacementOutcome under =
      Rest(OnTable(table, {0.0, 0.17}, 0.0, {0.05, 0.05, 0.05}), Occupants{held, bin});
  EXPECT_EQ(under.status, PlacementStatus::kBlocked);
  EXPECT_EQ(under.blocker, "held");
  EXPECT_EQ(under.inside, "bin");
}

TEST(PlacementTest, OnlyAnUprightContainerStandingThereTakesObjects) {
  const SurfaceGeometry table = Table();
  const PlacementRequest request = OnTable(table, {0.0, 0.1}, 0.0, {0.05, 0.05, 0.05});
  Occupant tipped = Bin(table, {0.0, 0.1});
  tipped.upright = false;
  EXPECT_EQ(Rest(request, Occupants{tipped}).status, PlacementStatus::kBlocked);
  // A container whose bottom is 0.5 mm below the spot's surface stands
  // there only when that is its settling in a running world.
  Occupant lower = Bin(table, {0.0, 0.1});
  lower.box.z_low -= 0.0005;
  lower.box.z_high -= 0.0005;
  EXPECT_EQ(Rest(request, Occupants{lower}).status, PlacementStatus::kBlocked);
  lower.height_tolerance = kSettledHeightTolerance;
  const PlacementOutcome settled = Rest(request, Occupants{lower});
  ASSERT_TRUE(settled.ok());
  EXPECT_DOUBLE_EQ(settled.p_W[2], 0.7 - 0.0005 + 0.005 + 0.025);  // on its floor as it stands
}

TEST(PlacementTest, OverlapIsInterpenetrationOfTurnedBoxes) {
  // Two 10 cm squares, one turned 45 degrees: its corner reaches 7.07 cm.
  const UprightBox square = UprightBoxAt({0, 0, 0.05}, 0.0, {0.1, 0.1, 0.1});
  EXPECT_TRUE(BoxesOverlap(square, UprightBoxAt({0.115, 0, 0.05}, M_PI / 4, {0.1, 0.1, 0.1})));
  EXPECT_FALSE(BoxesOverlap(square, UprightBoxAt({0.125, 0, 0.05}, M_PI / 4, {0.1, 0.1, 0.1})));
  // Stacked: touching faces are not an overlap.
  EXPECT_FALSE(BoxesOverlap(square, UprightBoxAt({0, 0, 0.15}, 0.3, {0.1, 0.1, 0.1})));
}

}  // namespace
}  // namespace roboflow::world
