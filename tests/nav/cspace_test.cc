#include "roboflow/nav/cspace.h"

#include <random>

#include <gtest/gtest.h>

#include "roboflow/nav/collision.h"
#include "roboflow/nav/robot_base.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

// One occupied cell in the middle of a 4 m x 4 m map: cell (40, 40) covers
// [2.00, 2.05]^2.
class SingleCellTest : public ::testing::Test {
 protected:
  StaticMap map = testing::BoxMap(4.0, 4.0, {{2.0, 2.0, 2.05, 2.05}});
  ConfigurationSpace cspace{map.grid.spec(), Footprint{}, CSpaceOptions{}};
  void SetUp() override {
    ASSERT_EQ(map.grid.OccupiedCount(), 1);
    cspace.Rebuild(map.grid);
  }
};

TEST_F(SingleCellTest, InflationDependsOnHeading) {
  const int facing_x = 0;  // footprint sides face the obstacle
  const int diagonal = 8;  // 45 degrees: a corner points at it
  // 0.35 m away (centre to centre): inside the inscribed radius plus
  // clearance, blocked for every heading.
  for (int b = 0; b < cspace.buckets(); ++b) EXPECT_FALSE(cspace.Free({47, 40}, b)) << b;
  // 0.5 m away: the face is 0.475 - 0.334 = 0.14 m off at heading 0, but a
  // corner reaches 0.472 m at 45 degrees.
  EXPECT_TRUE(cspace.Free({50, 40}, facing_x));
  EXPECT_TRUE(cspace.Free({40, 30}, facing_x));
  EXPECT_FALSE(cspace.Free({50, 40}, diagonal));
  EXPECT_TRUE(cspace.FreeForSomeHeading({50, 40}));
  // 0.7 m away: free at every heading.
  for (int b = 0; b < cspace.buckets(); ++b) EXPECT_TRUE(cspace.Free({54, 40}, b)) << b;
  // A square repeats every quarter turn.
  EXPECT_EQ(cspace.KernelSize(3), cspace.KernelSize(3 + cspace.buckets() / 4));
}

TEST_F(SingleCellTest, MapEdgeCountsAsOccupied) {
  for (int b = 0; b < cspace.buckets(); ++b) EXPECT_FALSE(cspace.Free({3, 20}, b));
  EXPECT_TRUE(cspace.Free({20, 20}, 0));
  EXPECT_FALSE(cspace.Free({-1, 20}, 0));
}

TEST(CSpaceTest, BucketsAreValidatedAndRounded) {
  const StaticMap map = testing::BoxMap(2.0, 2.0, {});
  try {
    ConfigurationSpace bad(map.grid.spec(), Footprint{}, CSpaceOptions{30, 0.05});
    FAIL() << "expected NavConfigError";
  } catch (const NavConfigError& error) {
    EXPECT_STREQ(error.what(), "yaw_buckets must be a positive multiple of 4, got 30");
  }
  ConfigurationSpace cspace(map.grid.spec(), Footprint{}, CSpaceOptions{});
  EXPECT_EQ(cspace.BucketOf(0.0), 0);
  EXPECT_EQ(cspace.BucketOf(-cspace.bucket_width()), cspace.buckets() - 1);
  EXPECT_EQ(cspace.BucketOf(2.0 * M_PI + 0.4 * cspace.bucket_width()), 0);
  EXPECT_EQ(cspace.BucketOf(M_PI), cspace.buckets() / 2);
}

// Soundness: every grid state the configuration space calls free is free
// with the full clearance in the exact check, at every heading of its bucket.
TEST(CSpaceTest, FreeStatesAreExactlyCollisionFree) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(0.0, 6.0);
  std::uniform_real_distribution<double> extent(0.05, 0.6);
  std::vector<std::array<double, 4>> boxes;
  for (int i = 0; i < 12; ++i) {
    const double x = where(rng);
    const double y = where(rng);
    boxes.push_back({x, y, x + extent(rng), y + extent(rng)});
  }
  const StaticMap map = testing::BoxMap(6.0, 6.0, boxes);
  ConfigurationSpace cspace(map.grid.spec(), Footprint{}, CSpaceOptions{});
  cspace.Rebuild(map.grid);
  const CollisionChecker checker(map, Footprint{});
  std::uniform_int_distribution<int> cell(0, map.grid.spec().width - 1);
  std::uniform_int_distribution<int> bucket(0, cspace.buckets() - 1);
  std::uniform_real_distribution<double> within(-0.5, 0.5);
  int free_states = 0;
  for (int i = 0; i < 4000; ++i) {
    const Cell c{cell(rng), cell(rng)};
    const int b = bucket(rng);
    if (!cspace.Free(c, b)) continue;
    ++free_states;
    const Eigen::Vector2d p = map.grid.spec().CellCentre(c);
    const double yaw = cspace.BucketYaw(b) + within(rng) * cspace.bucket_width();
    EXPECT_TRUE(checker.PoseFree({p.x(), p.y(), yaw}, cspace.clearance())) << c.ix << " " << c.iy << " " << b;
  }
  EXPECT_GT(free_states, 500);
}

}  // namespace
}  // namespace roboflow::nav
