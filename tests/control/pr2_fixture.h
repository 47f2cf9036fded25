#pragma once

#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "roboflow/control/robot.h"
#include "roboflow/control/stepper.h"
#include "roboflow/core/files.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::control::fixtures {

inline std::string ReadPr2Xml() { return core::ReadExistingFile(core::ModelPath("pr2/pr2.xml")); }

// The PR2 (models/pr2/pr2.xml, included from memory) on a floor, plus
// `world_extra` in <worldbody>: a table, a block.
inline core::ModelPtr LoadPr2Scene(std::string_view world_extra = "") {
  std::string scene = R"(<mujoco model="control_test_scene">
  <include file="pr2.xml"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
)";
  scene += world_extra;
  scene += "\n  </worldbody>\n</mujoco>\n";
  return core::LoadModelFromXml(scene, {{"pr2.xml", ReadPr2Xml()}}, "control_test_scene.xml");
}

// S8 "untucked" arm joints (models/pr2/pr2_scene.xml keyframe), right arm.
inline constexpr ArmJoints kUntuckedRight = {-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
inline constexpr ArmJoints kUntuckedLeft = {0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};

// A PR2 scene with the robot untucked, grippers open, torso at `torso`, the
// servos holding that posture, and a stepper with gravity compensation.
class Pr2Test : public ::testing::Test {
 protected:
  void SetUpScene(std::string_view world_extra = "", double torso = 0.1) {
    model_ = LoadPr2Scene(world_extra);
    data_ = core::MakeData(model_.get());
    robot_ = ResolveRobot(model_.get());
    for (size_t i = 0; i < kArmDofs; ++i) {
      data_->qpos[robot_.arm(Arm::kRight).joints[i].qpos] = kUntuckedRight[i];
      data_->qpos[robot_.arm(Arm::kLeft).joints[i].qpos] = kUntuckedLeft[i];
    }
    for (Arm arm : {Arm::kRight, Arm::kLeft}) {
      for (const JointInfo& finger : robot_.gripper(arm).fingers) data_->qpos[finger.qpos] = finger.upper;
    }
    data_->qpos[robot_.torso->qpos] = torso;
    mj_forward(model_.get(), data_.get());
    HoldCurrentPosture(model_.get(), data_.get(), robot_);
    stepper_ = std::make_unique<Stepper>(model_.get(), data_.get(), robot_);
  }

  core::ModelPtr model_;
  core::DataPtr data_;
  RobotLayout robot_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace roboflow::control::fixtures
