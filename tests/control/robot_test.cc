#include "roboflow/control/robot.h"

#include <string>

#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/core/mujoco.h"
#include "test_models.h"

namespace roboflow::control {
namespace {

std::string ResolveError(const std::string& xml) {
  const core::ModelPtr model = core::LoadModelFromXml(xml);
  try {
    ResolveRobot(model.get());
  } catch (const RobotModelError& error) {
    return error.what();
  }
  return "no error";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(ResolveRobot, FindsEveryPartOfThePr2) {
  const core::ModelPtr model = fixtures::LoadPr2Scene();
  const RobotLayout robot = ResolveRobot(model.get());
  EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_BODY, robot.base_body)), "base_footprint");
  ASSERT_EQ(robot.base_joints.size(), 3u);
  ASSERT_TRUE(robot.torso.has_value());
  EXPECT_EQ(robot.torso->qpos, 3);
  for (Arm which : {Arm::kRight, Arm::kLeft}) {
    const ArmLayout& arm = robot.arm(which);
    const std::string prefix(ArmPrefix(which));
    for (size_t i = 0; i < kArmDofs; ++i) {
      EXPECT_EQ(arm.joints[i].name, prefix + std::string(kArmJointSuffixes[i]));
      EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_ACTUATOR, arm.joints[i].actuator)),
                arm.joints[i].name);
    }
    // Forearm and wrist roll are continuous, the rest limited.
    EXPECT_FALSE(arm.joints[4].limited);
    EXPECT_FALSE(arm.joints[6].limited);
    EXPECT_TRUE(arm.joints[3].limited);
    EXPECT_DOUBLE_EQ(arm.joints[3].lower, -2.3213);
    EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_SITE, arm.tool_site)), prefix + "gripper_tool_frame");

    const GripperLayout& gripper = robot.gripper(which);
    EXPECT_EQ(gripper.fingers[0].name, prefix + "gripper_l_finger_joint");
    EXPECT_EQ(gripper.fingers[1].name, prefix + "gripper_r_finger_joint");
    EXPECT_EQ(gripper.opening_sign, (std::array<double, 2>{1.0, 1.0}));
    EXPECT_DOUBLE_EQ(gripper.max_gap, 0.09);
    EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_GEOM, gripper.pad_geoms[0][0])),
              prefix + "gripper_l_pad_upper");
    EXPECT_EQ(gripper.pad_geoms[0].size(), 2u);
    EXPECT_EQ(gripper.pad_geoms[1].size(), 2u);
  }
  ASSERT_TRUE(robot.head.has_value());
  EXPECT_EQ(robot.head->pan.name, "head_pan_joint");
  EXPECT_DOUBLE_EQ(robot.head->tilt.upper, 1.39626);
  // Torso, 2 x 7 arm joints, 2 x 2 fingers, 2 head joints; not the base.
  EXPECT_EQ(robot.GravityCompensatedDofs().size(), 21u);
}

TEST(ResolveRobot, GripperOfASingleFingerJointActuatorWithAnEquality) {
  // The fingers coupled by a joint equality and driven through one of them.
  std::string xml = fixtures::SevenDofArmXml();
  xml = Replace(xml, R"(<position name="r_gripper" tendon="r_gripper_opening")",
                R"(<position name="r_gripper" joint="r_gripper_l_finger_joint")");
  const core::ModelPtr model = core::LoadModelFromXml(xml);
  const RobotLayout robot = ResolveRobot(model.get());
  EXPECT_EQ(robot.gripper(Arm::kRight).fingers[0].name, "r_gripper_l_finger_joint");
  EXPECT_EQ(robot.gripper(Arm::kRight).fingers[1].name, "r_gripper_r_finger_joint");
  EXPECT_FALSE(robot.left_arm.has_value());
  EXPECT_FALSE(robot.head.has_value());
}

TEST(ResolveRobot, NamesWhatIsMissing) {
  const std::string xml = fixtures::SevenDofArmXml();
  EXPECT_EQ(ResolveError(Replace(
                xml, R"(<position name="r_elbow_flex_joint" joint="r_elbow_flex_joint" kp="800"/>)", "")),
            "joint 'r_elbow_flex_joint' has no same-named position actuator");
  EXPECT_EQ(ResolveError(Replace(xml, R"(<site name="r_gripper_tool_frame" pos="0.18 0 0"/>)", "")),
            "right arm has no site 'r_gripper_tool_frame'");
  std::string renamed = xml;  // the joint and its actuator
  for (size_t at = renamed.find("r_wrist_roll_joint"); at != std::string::npos;
       at = renamed.find("r_wrist_roll_joint")) {
    renamed.replace(at, std::string("r_wrist_roll_joint").size(), "r_wrist_spin_joint");
  }
  EXPECT_EQ(ResolveError(renamed), "right arm is missing joints: r_wrist_roll_joint");
  EXPECT_EQ(
      ResolveError(Replace(xml, R"(name="base_y" type="slide")", R"(name="base_sideways" type="slide")")),
      "a mobile base needs all of base_x, base_y and base_yaw");
}

TEST(ResolveRobot, AbsentPartsAreRefusedWhenAskedFor) {
  const core::ModelPtr model = core::LoadModelFromXml(fixtures::SevenDofArmXml());
  const RobotLayout robot = ResolveRobot(model.get());
  try {
    robot.arm(Arm::kLeft);
    FAIL() << "expected RobotModelError";
  } catch (const RobotModelError& error) {
    EXPECT_EQ(std::string(error.what()), "the model has no left arm");
  }
}

TEST(HoldCurrentPosture, ServoTargetsAreTheCurrentJoints) {
  const core::ModelPtr model = fixtures::LoadPr2Scene();
  const core::DataPtr data = core::MakeData(model.get());
  const RobotLayout robot = ResolveRobot(model.get());
  data->qpos[robot.arm(Arm::kLeft).joints[1].qpos] = 0.7;
  data->qpos[robot.head->tilt.qpos] = 0.3;
  for (const JointInfo& finger : robot.gripper(Arm::kRight).fingers) data->qpos[finger.qpos] = 0.02;
  HoldCurrentPosture(model.get(), data.get(), robot);
  EXPECT_DOUBLE_EQ(data->ctrl[robot.arm(Arm::kLeft).joints[1].actuator], 0.7);
  EXPECT_DOUBLE_EQ(data->ctrl[robot.head->tilt.actuator], 0.3);
  EXPECT_NEAR(data->ctrl[robot.gripper(Arm::kRight).actuator], 0.04, 1e-12);
  // The base's velocity servos are not position targets: left alone.
  EXPECT_EQ(data->ctrl[robot.base_joints[0].actuator], 0.0);
}

}  // namespace
}  // namespace roboflow::control
