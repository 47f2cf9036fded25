#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/core/pr2.h"

namespace roboflow::control {

// The PR2's vocabulary (core/pr2.h): arms, their name prefixes, joint order.
using core::pr2::Arm;
using core::pr2::ArmJoints;
using core::pr2::ArmName;
using core::pr2::ArmPrefix;
using core::pr2::kArmDofs;
using core::pr2::kArmJointSuffixes;

// A model that does not have the joints, actuators or sites the controllers
// need; the message names what is missing.
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One 1-DoF joint (hinge or slide) and the position actuator that drives it.
struct JointInfo {
  std::string name;
  int joint = -1;
  int qpos = -1;         // address in qpos
  int dof = -1;          // address in qvel / qfrc_*
  int actuator = -1;     // same-named actuator, -1 when none
  bool limited = false;  // false: a continuous joint (any angle)
  double lower = 0.0;
  double upper = 0.0;

  // q clamped into [lower, upper]; unchanged for a continuous joint.
  double Clamp(double q) const;
  bool Within(double q, double slack = 0.0) const;
};

struct ArmLayout {
  Arm arm = Arm::kRight;
  std::array<JointInfo, kArmDofs> joints;
  int tool_site = -1;  // <p>gripper_tool_frame
  int tool_body = -1;  // the body that carries the tool site
};

// A parallel-jaw gripper: one actuator driving two finger slides. The
// actuator's ctrl must grow with the gap (ctrlrange upper end = open).
struct GripperLayout {
  Arm arm = Arm::kRight;
  int actuator = -1;  // <p>gripper
  std::array<JointInfo, 2> fingers;
  // Per finger: which way along its slide is "opening" (+1 or -1), read from
  // the actuator: opening is the direction of the upper end of ctrlrange.
  std::array<double, 2> opening_sign = {1.0, 1.0};
  // Collision geoms of each finger's body subtree: the pads whose contacts
  // are the gripper's touch sensing.
  std::array<std::vector<int>, 2> pad_geoms;
  // The gap is each finger's travel from its closed stop, summed (0 = fully
  // closed, pads touching); this is the gap with both fingers fully open.
  double max_gap = 0.0;
};

struct HeadLayout {
  JointInfo pan;
  JointInfo tilt;
  int camera = -1;  // "head_camera"
};

// Every part of the robot the controllers address, resolved by the PR2 names
// (docs/model.md). Parts that a model lacks entirely are absent (nullopt); a
// part that is present but incomplete (an arm joint without its actuator, a
// gripper with one finger) is a RobotModelError.
struct RobotLayout {
  int base_body = 0;                   // body of base_yaw; 0 (world) for a fixed-base model
  std::vector<JointInfo> base_joints;  // base_x, base_y, base_yaw when present
  std::optional<JointInfo> torso;
  std::optional<ArmLayout> right_arm;
  std::optional<ArmLayout> left_arm;
  std::optional<GripperLayout> right_gripper;
  std::optional<GripperLayout> left_gripper;
  std::optional<HeadLayout> head;

  // Throw RobotModelError when the model has no such arm / gripper.
  const ArmLayout& arm(Arm which) const;
  const GripperLayout& gripper(Arm which) const;
  // Arm, gripper, head and torso DoFs: what the stepping loop holds up
  // against gravity (the base is driven by its own controller).
  std::vector<int> GravityCompensatedDofs() const;
};

RobotLayout ResolveRobot(const mjModel* model);

// The arm's joint positions in `data`.
ArmJoints ReadArmJoints(const mjData* data, const ArmLayout& arm);
// Sets the servo targets (ctrl) of every robot joint that has a same-named
// position actuator to its current position, and the grippers to their
// current opening, so a freshly initialised robot holds still instead of
// springing towards ctrl = 0.
void HoldCurrentPosture(const mjModel* model, mjData* data, const RobotLayout& robot);

}  // namespace roboflow::control
