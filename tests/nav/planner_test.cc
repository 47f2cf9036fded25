#include "roboflow/nav/planner.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenes.h"

namespace roboflow::nav {
namespace {

using ::testing::HasSubstr;

struct World {
  StaticMap map;
  ConfigurationSpace cspace;
  CollisionChecker checker;
  Planner planner;

  explicit World(StaticMap m)
      : map(std::move(m)), cspace(map.grid.spec(), Footprint{}, CSpaceOptions{}), checker(map, Footprint{}) {
    cspace.Rebuild(map.grid);
  }
  PlanResult Plan(const Pose2d& start, const Pose2d& goal) {
    return planner.Plan(cspace, checker, start, goal);
  }
};

void ExpectValid(const World& s, const PlanResult& plan) {
  const auto& w = plan.path.waypoints;
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    EXPECT_TRUE(s.checker.SegmentFree(w[i], w[i + 1], plan.margins)) << "segment " << i;
  }
}

TEST(PlannerTest, StraightLineOnAnEmptyMap) {
  World s(testing::BoxMap(5.0, 5.0, {}));
  const PlanResult plan = s.Plan({1.0, 1.0, 0.0}, {4.0, 1.0, 0.5});
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  ASSERT_EQ(plan.path.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.path.Length(), 3.0);
  EXPECT_DOUBLE_EQ(plan.path.waypoints.back().yaw, 0.5);
}

// A wall from the bottom edge of the map to y = 3 between start and goal:
// the base (0.668 m square at heading 0, 5 cm clearance) must pass above
// the wall's end. Its configuration obstacle is the wall grown by
// 0.334 + 0.05 m: corners (2.066, 3.384) and (2.934, 3.384), so the
// shortest path is 2 * |(1, 1) -> (2.066, 3.384)| + 0.868 = 6.091 m.
TEST(PlannerTest, DetourAroundAWallHasTheExpectedLength) {
  World s(testing::BoxMap(5.0, 5.0, {{2.45, 0.0, 2.55, 3.0}}));
  const PlanResult plan = s.Plan({1.0, 1.0, 0.0}, {4.0, 1.0, 0.0});
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  const double shortest = 2.0 * std::hypot(2.066 - 1.0, 3.384 - 1.0) + (2.934 - 2.066);
  EXPECT_GT(plan.path.Length(), shortest - 0.01);
  EXPECT_LT(plan.path.Length(), shortest * 1.04);
  EXPECT_LE(plan.path.Length(), plan.grid_path.Length() + 1e-9);
  EXPECT_LE(plan.path.waypoints.size(), 6u);  // smoothed to a few straight legs
  ExpectValid(s, plan);
  // Deterministic: the same query gives the same path bit for bit.
  const PlanResult again = s.Plan({1.0, 1.0, 0.0}, {4.0, 1.0, 0.0});
  ASSERT_EQ(again.path.waypoints.size(), plan.path.waypoints.size());
  for (size_t i = 0; i < plan.path.waypoints.size(); ++i) {
    EXPECT_EQ(again.path.waypoints[i].x, plan.path.waypoints[i].x);
    EXPECT_EQ(again.path.waypoints[i].y, plan.path.waypoints[i].y);
    EXPECT_EQ(again.path.waypoints[i].yaw, plan.path.waypoints[i].yaw);
  }
}

TEST(PlannerTest, ReportsNoPathWhenTheGoalIsWalledOff) {
  // A closed ring of walls around (4, 4).
  World s(testing::BoxMap(
      6.0, 6.0, {{3.0, 3.0, 5.0, 3.1}, {3.0, 4.9, 5.0, 5.0}, {3.0, 3.0, 3.1, 5.0}, {4.9, 3.0, 5.0, 5.0}}));
  const PlanResult plan = s.Plan({1.0, 1.0, 0.0}, {4.0, 4.0, 0.0});
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_THAT(plan.reason,
              HasSubstr("no path from (1.000, 1.000, 0.000) to (4.000, 4.000, 0.000): the goal is "
                        "not reachable ("));
  EXPECT_TRUE(plan.path.empty());
}

TEST(PlannerTest, ExplainsBadStartAndGoal) {
  World s(testing::BoxMap(5.0, 5.0, {{2.0, 2.0, 3.0, 3.0}}));
  EXPECT_EQ(s.Plan({1.0, 1.0, 0.0}, {2.5, 2.5, 0.0}).reason,
            "the goal pose (2.500, 2.500, 0.000) is within 0.01 m of box 0");
  EXPECT_EQ(s.Plan({2.5, 2.5, 0.0}, {1.0, 1.0, 0.0}).reason,
            "the start pose (2.500, 2.500, 0.000) collides with box 0");
  EXPECT_EQ(s.Plan({1.0, 1.0, 0.0}, {7.0, 1.0, 0.0}).reason,
            "the goal (7.000, 1.000, 0.000) is outside the map [0.00, 5.00] x [0.00, 5.00]");
  // Inside, but the base would stick out of the map: said so, not blamed on
  // the nearest box.
  EXPECT_EQ(s.Plan({1.0, 1.0, 0.0}, {4.9, 1.0, 0.0}).reason,
            "the robot's footprint at the goal (4.900, 1.000, 0.000) reaches outside the map [0.00, 5.00] x "
            "[0.00, 5.00]");
}

// Work poses close to furniture: the base's front 3 cm from a table edge
// (less than the 5 cm clearance) is reachable, and reached at the requested
// heading, turning the short way.
TEST(PlannerTest, ReachesAGoalCloseToFurnitureAndLeavesFromOne) {
  World s(testing::BoxMap(6.0, 6.0, {{4.0, 2.0, 4.8, 4.0}}));
  const Pose2d at_table{4.0 - 0.334 - 0.03, 3.0, 0.0};
  const PlanResult there = s.Plan({1.0, 1.0, 3.5}, at_table);
  ASSERT_EQ(there.status, PlanStatus::kFound) << there.reason;
  ExpectValid(s, there);
  EXPECT_NEAR(there.path.waypoints.back().yaw, 2.0 * M_PI, 1e-9);  // 3.5 -> 2 pi is the short way
  const PlanResult back = s.Plan(at_table, {1.0, 4.5, M_PI / 2});
  ASSERT_EQ(back.status, PlanStatus::kFound) << back.reason;
  ExpectValid(s, back);
  // Only near the ends may the path come closer than the full clearance.
  for (const Pose2d& p : back.path.waypoints) {
    if ((p.position() - at_table.position()).norm() > 0.3) {
      EXPECT_TRUE(s.checker.PoseFree(p, 0.05));
    }
  }
}

// A base stopped 3 mm from a box (closer than any margin: before, "no
// collision-free way to leave the start pose") leaves it along a straight
// move that never comes closer, then drives on with its full clearance.
TEST(PlannerTest, LeavesAStartTooCloseToAnObstacleByMovingAway) {
  World s(testing::BoxMap(6.0, 6.0, {{3.0, 2.0, 3.5, 4.0}}));
  const Pose2d against{3.0 - 0.334 - 0.003, 3.0, 0.0};
  ASSERT_NEAR(s.checker.Clearance(against), 0.003, 1e-9);
  // Towards the box or along it closer: refused; straight back: accepted.
  MarginPolicy margins = MarginPolicy::Uniform(0.05);
  EXPECT_FALSE(s.checker.EscapeFree(against, {against.x + 0.002, 3.0, 0.0}, margins));
  EXPECT_FALSE(s.checker.EscapeFree(against, {against.x + 0.001, 3.2, 0.0}, margins));
  EXPECT_TRUE(s.checker.EscapeFree(against, {against.x - 0.1, 3.0, 0.0}, margins));
  // Turning on the spot swings the front corners into the box.
  EXPECT_FALSE(s.checker.EscapeFree(against, {against.x, 3.0, 0.3}, margins));

  const PlanResult plan = s.Plan(against, {1.0, 3.0, M_PI});
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  EXPECT_TRUE(plan.escapes_start);
  const auto& w = plan.path.waypoints;
  ASSERT_GE(w.size(), 2u);
  EXPECT_TRUE(s.checker.EscapeFree(w[0], w[1], plan.margins));
  EXPECT_LT(w[1].x, against.x);  // away from the box
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    EXPECT_TRUE(s.checker.SegmentFree(w[i], w[i + 1], plan.margins)) << "segment " << i;
  }
  // Overlapping the box is still a collision, not a start to leave.
  EXPECT_EQ(s.Plan({against.x + 0.01, 3.0, 0.0}, {1.0, 3.0, 0.0}).reason,
            "the start pose (2.673, 3.000, 0.000) collides with box 0");
}

}  // namespace
}  // namespace roboflow::nav
