// navigate on the PR2 in an open room: the base gets to the goal, a goal
// inside furniture has no path (and the base stays), and arms tucked for
// the drive come back to where they were.

#include "roboflow/procedures/navigate.h"

#include <cmath>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace roboflow::procedures
