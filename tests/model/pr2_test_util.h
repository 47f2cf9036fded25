#pragma once

// Helpers shared by the PR2 model tests: composing test scenes around
// pr2.xml, stepping with gravity compensation, and a small arm IK. They are
// test code on purpose: the tests check the model, not the project's
// controllers, so they must not depend on them.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "roboflow/core/mujoco.h"

namespace roboflow::model_test {

inline constexpr std::array<std::string_view, 7> kArmJoints = {
    "shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint", "elbow_flex_joint",
    "forearm_roll_joint", "wrist_flex_joint",    "wrist_roll_joint"};

using ArmQ = std::array<double, 7>;

// S8 tuck_arms poses, order of kArmJoints.
inline constexpr ArmQ kRightUntucked = {-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
inline constexpr ArmQ kLeftUntucked = {0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};

// Indices of one arm ("r_" or "l_") in a compiled model. Throws
// std::runtime_error naming the first missing element.
struct ArmIndex {
  std::array<int, 7> joint{}, qpos{}, dof{}, actuator{};
  int tool_site = -1;
  int gripper = -1;  // actuator
  int l_finger_qpos = -1, r_finger_qpos = -1;
};
ArmIndex FindArm(const mjModel* model, std::string_view prefix);

// The text of models/pr2/pr2.xml.
std::string ReadPr2Xml();

// Compiles pr2.xml (through the in-memory VFS, as a scene composer does) with
// a floor, a light and `world_xml` added to the worldbody.
core::ModelPtr LoadPr2SceneWith(std::string_view world_xml);

// Robot DoFs held up by the stepping loop: every DoF of the robot's subtree
// except the three base joints.
std::vector<int> GravityCompensatedDofs(const mjModel* model);

// One step the way the project steps the PR2: mj_step1, qfrc_applied =
// qfrc_bias on `dofs` (the PR2's counterbalance plus the controller's gravity
// feed-forward), mj_step2.
void StepCompensated(const mjModel* model, mjData* data, const std::vector<int>& dofs);

// Puts an arm at `q` and makes its servos hold there.
void SetArm(mjData* data, const ArmIndex& arm, const ArmQ& q);

// Damped least squares on the tool site's position and orientation, from each
// seed in turn; returns the solution with the smallest residual. Joint limits
// are respected. Works on a copy of `data`.
struct IkSolution {
  ArmQ q{};
  double position_error = 0.0;  // m
  double rotation_error = 0.0;  // rad
};
IkSolution SolveIk(const mjModel* model, const mjData* data, const ArmIndex& arm, const Eigen::Vector3d& p_WT,
                   const Eigen::Quaterniond& q_WT, const std::vector<ArmQ>& seeds);

// Tool-frame pose in the world from data (after kinematics).
Eigen::Vector3d SitePosition(const mjData* data, int site);
Eigen::Matrix3d SiteRotation(const mjData* data, int site);

}  // namespace roboflow::model_test
