#include "roboflow/nav/navigator.h"

#include <cmath>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/nav/collision.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

using ::testing::HasSubstr;

// A 6 m x 6 m room (inner faces at +-2.95) with a table and a cabinet.
std::string Room(bool furnished) {
  std::string world = testing::FloorBox("wall_e", 3.0, 0.0, 0.05, 3.05, 1.0) +
                      testing::FloorBox("wall_w", -3.0, 0.0, 0.05, 3.05, 1.0) +
                      testing::FloorBox("wall_n", 0.0, 3.0, 3.05, 0.05, 1.0) +
                      testing::FloorBox("wall_s", 0.0, -3.0, 3.05, 0.05, 1.0) +
                      testing::MocapObstacle("cart", 0.25, 0.25, 1.0);
  if (furnished) {
    world +=
        testing::Table("table", 1.5, 0.0, 0.4, 0.6) + testing::FloorBox("cabinet", -2.0, 2.2, 0.3, 0.5, 0.9);
  }
  return world;
}

class NavigatorTest : public ::testing::Test {
 protected:
  void Load(const std::string& world, const Pose2d& start, StaticMapOptions map_options = {}) {
    model = core::LoadModelFromXml(testing::Scene(world));
    data = core::MakeData(model.get());
    data->qpos[0] = start.x;
    data->qpos[1] = start.y;
    data->qpos[2] = start.yaw;
    mj_forward(model.get(), data.get());
    base = ResolveBase(model.get(), data.get());
    map = BuildStaticMap(model.get(), data.get(), base.robot_body, map_options);
  }
  // Runs one navigation to `goal`; `event` may change the world mid-run.
  NavReport Go(const Pose2d& goal, NavigatorOptions options = {},
               const std::function<void(mjData*)>& event = {}, double timeout = 40.0) {
    Navigator navigator(model.get(), map, base, goal, options);
    const CollisionChecker truth(map, Footprint{});
    const int cart = mj_name2id(model.get(), mjOBJ_BODY, "cart");
    auto observe = [&](const mjData* d) {
      // Ground truth: the base footprint's distance to the furniture and to
      // the cart (0.5 m or 0.4 m square) wherever it is.
      const Pose2d X_MB = base.Pose(d);
      double clearance = truth.Clearance(X_MB);
      if (cart >= 0 && d->mocap_pos[2] > -1.0) {
        const double h = model->geom_size[3 * model->body_geomadr[cart]];
        const ConvexPolygon box = AxisAlignedBox(d->mocap_pos[0] - h, d->mocap_pos[1] - h,
                                                 d->mocap_pos[0] + h, d->mocap_pos[1] + h);
        clearance = std::min(clearance, ConvexDistance(Footprint{}.At(X_MB), box));
      }
      min_clearance = std::min(min_clearance, clearance);
    };
    stats = testing::Run(
        model.get(), data.get(), {&navigator}, [&] { return navigator.done(); }, timeout, base.robot_body,
        event, observe);
    min_contact = std::min(min_contact, stats.min_distance);
    // Let it brake to a stop (a failed navigation keeps braking).
    const testing::RunStats after = testing::Run(
        model.get(), data.get(), {&navigator}, [] { return false; }, 0.6, base.robot_body, {}, observe);
    min_contact = std::min(min_contact, after.min_distance);
    return navigator.report();
  }
  void MoveCart(mjData* d, double x, double y) {
    d->mocap_pos[0] = x;
    d->mocap_pos[1] = y;
    d->mocap_pos[2] = 0.0;
  }

  core::ModelPtr model;
  core::DataPtr data;
  BaseLayout base;
  StaticMap map;
  testing::RunStats stats;
  // Deepest robot contact (negative: penetration; infinity: never touched)
  // and the base footprint's smallest clearance, over every step.
  double min_contact = std::numeric_limits<double>::infinity();
  double min_clearance = std::numeric_limits<double>::infinity();
};

TEST_F(NavigatorTest, ReachesNamedGoalsWithoutTouchingFurniture) {
  Load(Room(true), {-1.5, -1.5, 0.0});
  // Work poses 5 cm from the table's and the cabinet's front edges.
  const std::vector<std::pair<std::string, Pose2d>> goals = {
      {"table_front", {1.5 - 0.4 - 0.334 - 0.05, 0.0, 0.0}},
      {"table_back", {1.5 + 0.4 + 0.334 + 0.05, 0.3, M_PI}},
      {"cabinet", {-2.0, 1.7 - 0.334 - 0.05, M_PI / 2}},
  };
  for (const auto& [name, goal] : goals) {
    const NavReport report = Go(goal);
    ASSERT_EQ(report.outcome, NavOutcome::kSuccess) << name << ": " << report.message;
    EXPECT_LE(report.final_position_error, 0.05) << name;
    EXPECT_LE(std::abs(report.final_yaw_error), 0.05) << name;
    EXPECT_EQ(report.replans, 0) << name;  // nothing new to see
    EXPECT_GE(report.driven_length, (goal.position() - report.start.position()).norm() - 0.05) << name;
    EXPECT_LE(report.driven_length, report.planned_length * 1.1 + 0.05) << name;
    const Pose2d at = base.Pose(data.get());
    EXPECT_NEAR(at.x, goal.x, 0.01) << name;
    EXPECT_NEAR(at.y, goal.y, 0.01) << name;
    EXPECT_NEAR(WrapAngle(at.yaw - goal.yaw), 0.0, 0.01) << name;
  }
  // No contact at all (so no penetration, let alone 1 cm), and the footprint
  // kept clear of the furniture by more than the corner cuts.
  EXPECT_EQ(min_contact, std::numeric_limits<double>::infinity());
  EXPECT_GT(min_clearance, 0.02);
}

TEST_F(NavigatorTest, DrivesAroundAnObstacleTheLaserSees) {
  Load(Room(false), {-2.0, 0.0, 0.0});
  const NavReport report = Go({2.0, 0.0, 0.0}, {}, [this](mjData* d) {
    if (d->time >= 1.0 && d->mocap_pos[2] < -1.0) MoveCart(d, 0.5, 0.0);
  });
  ASSERT_EQ(report.outcome, NavOutcome::kSuccess) << report.message;
  EXPECT_GE(report.replans, 1);
  EXPECT_GE(report.plans, 2);
  EXPECT_GT(report.laser_cells, 5);
  EXPECT_DOUBLE_EQ(report.planned_length, 4.0);  // straight line before the cart appeared
  EXPECT_GT(report.driven_length, 4.2);          // the detour
  EXPECT_LE(report.final_position_error, 0.05);
  EXPECT_EQ(min_contact, std::numeric_limits<double>::infinity());  // passed the cart without touching it
  EXPECT_GT(min_clearance, 0.03);
}

TEST_F(NavigatorTest, ReportsBlockedWhenTheCorridorCloses) {
  // A 1.1 m wide corridor, the only way: the map ends at the walls.
  StaticMapOptions options;
  options.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(-4.0, -0.65), Eigen::Vector2d(4.0, 0.65));
  Load(testing::FloorBox("wall_n", 0.0, 0.6, 4.0, 0.05, 1.0) +
           testing::FloorBox("wall_s", 0.0, -0.6, 4.0, 0.05, 1.0) +
           testing::MocapObstacle("cart", 0.2, 0.2, 1.0),
       {-3.0, 0.0, 0.0}, options);
  const double appears = 0.5;
  const NavReport report = Go({3.0, 0.0, 0.0}, {}, [&](mjData* d) {
    if (d->time >= appears && d->mocap_pos[2] < -1.0) MoveCart(d, 0.5, 0.0);
  });
  ASSERT_EQ(report.outcome, NavOutcome::kBlocked) << report.message;
  EXPECT_THAT(report.message,
              HasSubstr("the path to (3.000, 0.000, 0.000) is blocked by an obstacle the laser saw "
                        "and no other path remains: "));
  // Seen in the first scan after it appeared (20 Hz).
  EXPECT_LE(report.end_time - appears, 0.05 + 1e-9);
  EXPECT_EQ(report.replans, 1);
  // Braked to a stop well before the cart, centred in the corridor (the
  // walls are 0.216 m from the footprint's sides).
  EXPECT_EQ(min_contact, std::numeric_limits<double>::infinity());
  EXPECT_GT(min_clearance, 0.2);
  EXPECT_LT(base.Pose(data.get()).x, 0.5 - 0.2 - 0.334 - 0.3);
  EXPECT_NEAR(base.Velocity(data.get()).head<2>().norm(), 0.0, 1e-3);
}

TEST_F(NavigatorTest, ReportsNoPathAndTimeout) {
  Load(Room(false) + testing::FloorBox("pen_n", 2.0, 2.5, 0.9, 0.05, 1.0) +
           testing::FloorBox("pen_s", 2.0, 1.0, 0.9, 0.05, 1.0) +
           testing::FloorBox("pen_w", 1.1, 1.75, 0.05, 0.8, 1.0),
       {-2.0, -2.0, 0.0});
  // (2.2, 1.75) is inside a pen closed by the east wall.
  const NavReport no_path = Go({2.2, 1.75, 0.0});
  EXPECT_EQ(no_path.outcome, NavOutcome::kNoPath);
  EXPECT_THAT(no_path.message, HasSubstr("no path from (-2.000, -2.000, 0.000) to (2.200, 1.750, 0.000)"));
  EXPECT_EQ(no_path.plans, 1);
  EXPECT_DOUBLE_EQ(no_path.driven_length, 0.0);

  NavigatorOptions hurry;
  hurry.time_limit = 1.0;
  const NavReport late = Go({2.0, -2.0, 0.0}, hurry);
  EXPECT_EQ(late.outcome, NavOutcome::kTimeout);
  EXPECT_THAT(late.message,
              HasSubstr("the goal (2.000, -2.000, 0.000) was not reached within 1.0 s (still "));
  EXPECT_NEAR(late.duration(), 1.0, 0.005);
  const nlohmann::json json = ToJson(late);
  EXPECT_EQ(json["outcome"], "timeout");
  EXPECT_EQ(json["plans"], 1);
  EXPECT_TRUE(json.contains("planned_length"));
  EXPECT_TRUE(json.contains("driven_length"));
  EXPECT_TRUE(json.contains("final_position_error"));
}

TEST(PlanTuckTest, OrdersTheArmMovesLikeTheTuckAction) {
  using control::Arm;
  const control::ArmJoints right_tucked = TuckedArmJoints(Arm::kRight);
  const control::ArmJoints left_tucked = TuckedArmJoints(Arm::kLeft);
  const control::ArmJoints out = {0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
  EXPECT_TRUE(PlanTuck(true, true, right_tucked, left_tucked).empty());
  // Within 0.03 rad counts as tucked.
  control::ArmJoints almost = left_tucked;
  almost[3] += 0.02;
  EXPECT_TRUE(PlanTuck(true, true, right_tucked, almost).empty());
  // Both out: right up, left clear and tucked, right clear, through, tucked.
  const std::vector<TuckStage> both = PlanTuck(true, true, out, out);
  ASSERT_EQ(both.size(), 6u);
  const std::vector<Arm> order = {Arm::kRight, Arm::kLeft, Arm::kLeft, Arm::kRight, Arm::kRight, Arm::kRight};
  for (size_t i = 0; i < both.size(); ++i) EXPECT_EQ(both[i].arm, order[i]) << i;
  EXPECT_EQ(both[2].goal, left_tucked);
  EXPECT_EQ(both[5].goal, right_tucked);
  // Left already tucked: only the right arm moves (clear, through, tucked).
  const std::vector<TuckStage> right_only = PlanTuck(true, true, out, left_tucked);
  ASSERT_EQ(right_only.size(), 3u);
  for (const TuckStage& stage : right_only) EXPECT_EQ(stage.arm, Arm::kRight);
  // A one-armed model tucks that arm directly.
  const std::vector<TuckStage> one = PlanTuck(false, true, {}, out);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].arm, Arm::kLeft);
}

// Undoing a tuck retraces it: each arm back to its previous goal, last move
// first, ending where the arms started; a prefix is undone the same way.
TEST(PlanTuckTest, ReverseTuckRetracesTheMovesToTheStart) {
  using control::Arm;
  const control::ArmJoints right_out = {-0.5, 0.8, 0.0, -1.5, 0.0, -0.2, 0.0};
  const control::ArmJoints left_out = {0.5, 0.8, 0.0, -1.5, 0.0, -0.2, 0.0};
  const std::vector<TuckStage> tuck = PlanTuck(true, true, right_out, left_out);
  ASSERT_EQ(tuck.size(), 6u);
  const std::vector<TuckStage> back = ReverseTuck(tuck, right_out, left_out);
  ASSERT_EQ(back.size(), 6u);
  // tuck: R up, L clear, L tucked, R clear, R approach, R tucked.
  EXPECT_EQ(back[0].arm, Arm::kRight);
  EXPECT_EQ(back[0].goal, tuck[4].goal);  // to the approach pose
  EXPECT_EQ(back[1].goal, tuck[3].goal);  // clear
  EXPECT_EQ(back[2].goal, tuck[0].goal);  // up
  EXPECT_EQ(back[3].arm, Arm::kLeft);
  EXPECT_EQ(back[3].goal, tuck[1].goal);  // left clear
  EXPECT_EQ(back[4].goal, left_out);
  EXPECT_EQ(back[5].goal, right_out);
  const std::vector<TuckStage> prefix = ReverseTuck({tuck.begin(), tuck.begin() + 2}, right_out, left_out);
  ASSERT_EQ(prefix.size(), 2u);
  EXPECT_EQ(prefix[0].arm, Arm::kLeft);
  EXPECT_EQ(prefix[0].goal, left_out);
  EXPECT_EQ(prefix[1].goal, right_out);
  EXPECT_TRUE(ReverseTuck({}, right_out, left_out).empty());
}

// Same inputs, same run, bit for bit.
TEST_F(NavigatorTest, IsDeterministic) {
  std::vector<double> finals;
  for (int run = 0; run < 2; ++run) {
    Load(Room(true), {-1.5, -1.5, 0.3});
    const NavReport report = Go({0.7, 0.4, 0.0}, {}, [this](mjData* d) {
      if (d->time >= 0.5 && d->mocap_pos[2] < -1.0) MoveCart(d, -0.5, -0.6);
    });
    ASSERT_EQ(report.outcome, NavOutcome::kSuccess) << report.message;
    finals.push_back(data->qpos[0]);
    finals.push_back(data->qpos[1]);
    finals.push_back(data->qpos[2]);
    finals.push_back(report.driven_length);
  }
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(finals[i], finals[i + 4]) << i;
}

}  // namespace
}  // namespace roboflow::nav
