// navigate on the PR2 in an open room: the base gets to the goal, a goal
// inside furniture has no path (and the base stays), and arms tucked for
// the drive come back to where they were.

#include "roboflow/procedures/navigate.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/world/changes.h"

#include "sim_scene.h"

namespace roboflow::procedures {
namespace {

using nlohmann::json;

std::string Room(const char* arms) {
  return std::string(R"(roboflow_scenario: 1
name: room
robot: {base: [0.0, 0.0, 0.0], torso: 0.2, arms: )") +
         arms + R"(}
world:
  furniture:
    - {type: table, name: table_1, pos: [2.5, 0.0], size: [0.6, 1.2, 0.74]}
locations:
  near: [0.5, 0.3, 0.5]
)";
}

class NavigateTest : public ::testing::Test {
 protected:
  // Ground truth: the base joints.
  static std::array<double, 3> Base(const SimRobot& robot) {
    std::array<double, 3> pose{};
    const char* joints[3] = {"base_x", "base_y", "base_yaw"};
    for (int i = 0; i < 3; ++i) {
      const int id = mj_name2id(robot.model(), mjOBJ_JOINT, joints[i]);
      EXPECT_GE(id, 0);
      pose[static_cast<size_t>(i)] = robot.data()->qpos[robot.model()->jnt_qposadr[id]];
    }
    return pose;
  }

  static std::vector<Eigen::Vector2d> Locations(const scenario::Scenario& scenario) {
    std::vector<Eigen::Vector2d> places;
    for (const scenario::Location& location : scenario.locations)
      places.emplace_back(location.pose[0], location.pose[1]);
    return places;
  }

  testing::Scene scene_;
};

TEST_F(NavigateTest, DrivesTheBaseToTheGoal) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(Room("tucked")));
  SimRobot robot(*scene_.world);
  Navigation navigation(robot, Locations(scene_.scenario));
  json details = json::object();
  EXPECT_EQ(navigation.Navigate(0.5, 0.3, 0.5, details), "success") << details.dump(2);
  EXPECT_EQ(details["goal"], json({0.5, 0.3, 0.5}));
  EXPECT_EQ(details["navigation"]["outcome"], "success");
  EXPECT_GT(details["path_length"].get<double>(), 0.5);
  EXPECT_FALSE(details.contains("failed_check"));
  const std::array<double, 3> base = Base(robot);
  EXPECT_NEAR(base[0], 0.5, 0.05);
  EXPECT_NEAR(base[1], 0.3, 0.05);
  EXPECT_NEAR(base[2], 0.5, 0.1);
}

TEST_F(NavigateTest, AGoalInsideTheTableHasNoPathAndTheBaseStays) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(Room("tucked")));
  SimRobot robot(*scene_.world);
  Navigation navigation(robot, Locations(scene_.scenario));
  json details = json::object();
  EXPECT_EQ(navigation.Navigate(2.5, 0.0, 0.0, details), "failure");
  EXPECT_EQ(details["failed_check"], "no_path") << details.dump(2);
  EXPECT_FALSE(details["reason"].get<std::string>().empty());
  const std::array<double, 3> base = Base(robot);
  EXPECT_NEAR(std::hypot(base[0], base[1]), 0.0, 0.01);
}

TEST_F(NavigateTest, ArmsTuckedForTheDriveGoBackToWhereTheyWere) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(Room("untucked")));
  SimRobot robot(*scene_.world);
  const control::ArmJoints right = robot.ArmJoints(actions::Arm::kRight);
  const control::ArmJoints left = robot.ArmJoints(actions::Arm::kLeft);
  Navigation navigation(robot, Locations(scene_.scenario));
  json details = json::object();
  ASSERT_EQ(navigation.Navigate(-0.4, 0.0, 0.0, details), "success") << details.dump(2);
  EXPECT_TRUE(details["navigation"]["arms_tucked"].get<bool>());
  ASSERT_EQ(details["untuck"].size(), 6u) << details.dump(2);
  for (const json& stage : details["untuck"]) EXPECT_EQ(stage["outcome"], "reached") << stage;
  const control::ArmJoints right_after = robot.ArmJoints(actions::Arm::kRight);
  const control::ArmJoints left_after = robot.ArmJoints(actions::Arm::kLeft);
  for (size_t k = 0; k < right.size(); ++k) {
    EXPECT_NEAR(right_after[k], right[k], 0.05) << "right joint " << k;
    EXPECT_NEAR(left_after[k], left[k], 0.05) << "left joint " << k;
  }
  EXPECT_NEAR(Base(robot)[0], -0.4, 0.05);
}

// Arriving at a table with a 22 cm bottle 15 cm from its edge in front of
// the robot (issue 13 item 8: the left arm, swinging straight from tucked to
// its clear pose, swept it off while every stage was "reached"): the untuck
// keeps the arms out of the space over the table, planning around it, and
// the bottle stands where it stood (ground truth).
TEST_F(NavigateTest, TheUntuckOnArrivalKeepsTheArmsOutOfTheSpaceOverTheTable) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(R"(roboflow_scenario: 1
name: arrival
robot: {base: [-1.0, 0.0, 0.0], torso: 0.2, arms: untucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 0.8, 0.74]}
  objects:
    - {type: bottle, name: bottle, surface: table_1, at: [-0.15, 0.0], radius: 0.035, height: 0.22}
)"));
  SimRobot robot(*scene_.world);
  Navigation navigation(robot, Locations(scene_.scenario));
  const auto before = *world::GetObjectPose(*scene_.world, robot.data(), "bottle");
  json details = json::object();
  ASSERT_EQ(navigation.Navigate(0.0, 0.0, 0.0, details), "success") << details.dump(2);
  int planned = 0;
  for (const json& stage : details["untuck"]) {
    EXPECT_EQ(stage["outcome"], "reached") << stage;
    if (stage["path"] == "planned") ++planned;
  }
  EXPECT_GE(planned, 1) << details["untuck"].dump(2);
  const auto after = *world::GetObjectPose(*scene_.world, robot.data(), "bottle");
  EXPECT_LT(std::hypot(after.p_W[0] - before.p_W[0], after.p_W[1] - before.p_W[1]), 0.005);
  const Eigen::Quaterniond q(after.q_W[0], after.q_W[1], after.q_W[2], after.q_W[3]);
  EXPECT_GT((q * Eigen::Vector3d::UnitZ()).z(), std::cos(0.05));  // upright
}

// A post (a free block) standing on the floor where the left hand swings
// to its clear pose: nothing the robot knows (no furniture, no map entry
// the arms keep out of) says it is there, so the untuck goes straight and
// the hand hits it. Tucking and untucking touch nothing: the touch is an
// obstruction at once, and the navigation a failure that names it, although
// the base arrived (before, the hand "handled" a free body it touched and
// the stage was reached).
TEST_F(NavigateTest, AnUntuckThatTouchesAnObjectFailsAndNamesIt) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(R"(roboflow_scenario: 1
name: post
robot: {base: [-1.0, 0.0, 0.0], torso: 0.2, arms: untucked}
world:
  objects:
    - {type: block, name: post, pos: [0.6, 0.0, 0.0], size: [0.08, 0.08, 0.95]}
)"));
  SimRobot robot(*scene_.world);
  Navigation navigation(robot, Locations(scene_.scenario));
  json details = json::object();
  EXPECT_EQ(navigation.Navigate(0.0, 0.0, 0.0, details), "failure") << details.dump(2);
  EXPECT_EQ(details["failed_check"], "untuck");
  EXPECT_EQ(details["navigation"]["outcome"], "success") << details["navigation"].dump(2);
  EXPECT_THAT(details["reason"].get<std::string>(),
              ::testing::MatchesRegex("the left arm was obstructed untucking \\(l_[a-z_]+ touches post .*"));
}

// Issue 13 item 7: after a navigate, a pick's first move jammed the arm on
// the table ("obstructed (r_shoulder_lift_joint off by 0.231 rad)") although
// the same tool target was reached from the scenario's own untucked start.
// The cause: a tool target has many IK solutions (the upper arm rolled one
// way or the other), which one the solver returns depends on its seed and
// on the run's generator (random restarts), and for some of them the
// straight joint path from the untucked pose swings the elbow down through
// the table's near edge. Measured here with 24 random IK seeds for
// blocks_in_box's first pick pose (from_afar's block): all 24 solved; 4
// straight paths put r_elbow_flex_link on the table (66.7-72.0 N,
// obstructed), 20 reached. Before the arm planner every move went straight;
// now every move's straight path is checked against the furniture and
// planned around (docs/control.md "Planned moves"). This drives the robot to
// the table as go_and_put does, then sends the arm to one of those four
// solutions: straight it jams (ground truth: the elbow against the table),
// through SimRobot::MoveArm, as manipulate moves, it is planned around and
// reaches the target with nothing touched.
TEST_F(NavigateTest, AfterANavigateAnIkSolutionWhoseStraightPathHitsTheTableIsPlannedAround) {
  ASSERT_NO_FATAL_FAILURE(scene_.Parse(R"(roboflow_scenario: 1
name: from_afar
robot: {base: [-1.2, 0.6, -0.5], torso: 0.2, arms: untucked}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], yaw: 0.3, size: [0.05, 0.05, 0.05]}
)"));
  // The first pose of block_to_box over b1 (10 cm behind and 18 cm above
  // it), as the IK solution the run's trace holds, and another solution of
  // the same pose, its upper arm rolled the other way.
  const control::ArmJoints usual{0.57182, 0.48404, 0.19267, -1.67989, 2.6566, -2.15439, -3.10182};
  const control::ArmJoints rolled{0.047358, 0.281571, -0.810420, -1.644024, -2.570994, -2.124558, -2.115631};
  const actions::Arm right = actions::Arm::kRight;
  const mjModel* m = scene_.world->model.get();
  const int tool_site = mj_name2id(m, mjOBJ_SITE, "r_gripper_tool_frame");
  const int elbow = mj_name2id(m, mjOBJ_BODY, "r_elbow_flex_link");
  ASSERT_GE(tool_site, 0);
  ASSERT_GE(elbow, 0);
  // Ground truth: is the elbow link in contact with a geom of table_1?
  const auto elbow_on_table = [&](const mjData* d) {
    for (int i = 0; i < d->ncon; ++i) {
      const int b1 = m->geom_bodyid[d->contact[i].geom1];
      const int b2 = m->geom_bodyid[d->contact[i].geom2];
      const int other = b1 == elbow ? d->contact[i].geom2 : b2 == elbow ? d->contact[i].geom1 : -1;
      if (other < 0) continue;
      const char* name = mj_id2name(m, mjOBJ_GEOM, other);
      if (name != nullptr && std::string_view(name).starts_with("table_1")) return true;
    }
    return false;
  };
  for (const bool planned : {false, true}) {
    SCOPED_TRACE(planned ? "through MoveArm" : "straight");
    SimRobot robot(*scene_.world);
    Navigation navigation(robot, Locations(scene_.scenario));
    json details = json::object();
    ASSERT_EQ(navigation.Navigate(0.0, 0.0, 0.0, details), "success") << details.dump(2);
    for (const json& stage : details["untuck"]) ASSERT_EQ(stage["outcome"], "reached") << stage;
    control::IkSolver& solver = robot.Solver(right);
    const control::Pose X_WB = robot.BasePose();
    const control::Pose X_BT = X_WB.Inverse() * solver.ForwardKinematics(robot.data(), usual);
    // Both are solutions of the pose.
    const control::Pose X_BT_rolled = X_WB.Inverse() * solver.ForwardKinematics(robot.data(), rolled);
    ASSERT_LT(
        (control::ToIsometry(X_BT_rolled).translation() - control::ToIsometry(X_BT).translation()).norm(),
        1e-3);
    const auto before = *world::GetObjectPose(*scene_.world, robot.data(), "b1");
    if (!planned) {
      const control::MotionReport report = robot.MoveJoints(right, robot.ToolPoseInBase(right), X_BT, rolled);
      EXPECT_EQ(report.outcome, control::MotionOutcome::kObstructed);
      EXPECT_THAT(control::DescribeObstruction(report),
                  ::testing::HasSubstr("r_elbow_flex_link touches table_1"));
      EXPECT_TRUE(elbow_on_table(robot.data()));
      continue;
    }
    const SkillResult moved = robot.MoveArm(right, X_BT, rolled);
    ASSERT_TRUE(moved.ok) << moved.message << "\n" << moved.details.dump(2);
    EXPECT_EQ(moved.details["path"]["status"], "planned") << moved.details["path"];
    EXPECT_EQ(moved.details["path"]["collision"]["link"], "r_elbow_flex_link");
    EXPECT_FALSE(elbow_on_table(robot.data()));
    const Eigen::Vector3d p_WT(robot.data()->site_xpos + 3 * tool_site);
    const Eigen::Vector3d p_WT_target = (control::ToIsometry(X_WB) * control::ToIsometry(X_BT)).translation();
    EXPECT_LT((p_WT - p_WT_target).norm(), 0.01);
    const auto after = *world::GetObjectPose(*scene_.world, robot.data(), "b1");
    EXPECT_LT(std::hypot(after.p_W[0] - before.p_W[0], after.p_W[1] - before.p_W[1]), 0.002);
  }
}

}  // namespace
}  // namespace roboflow::procedures
