#pragma once

#include <array>
#include <optional>
#include <string_view>

// The PR2's vocabulary, in one place: which arms and gripper states there are,
// what they are called in files and in the model, and the joint limits every
// reader of user files checks against. The limits are the hard limits of the
// PR2 URDF as models/pr2/pr2.xml states them (tests/core/pr2_test.cc checks
// this table against the model, so the two cannot drift apart).
namespace roboflow::core::pr2 {

enum class Arm { kRight, kLeft };
enum class Gripper { kOpen, kClosed };

inline constexpr std::array<Arm, 2> kArms = {Arm::kRight, Arm::kLeft};

// "right" / "left", "open" / "closed": the words of the files.
std::string_view ArmName(Arm arm);
std::string_view GripperName(Gripper gripper);
std::optional<Arm> ArmFromName(std::string_view name);
std::optional<Gripper> GripperFromName(std::string_view name);
// "r_" / "l_": the prefix of the arm's joints, actuators, bodies and sites.
std::string_view ArmPrefix(Arm arm);

inline constexpr int kArmDofs = 7;
// Joint positions in the PR2 order shoulder_pan, shoulder_lift,
// upper_arm_roll, elbow_flex, forearm_roll, wrist_flex, wrist_roll (rad).
using ArmJoints = std::array<double, kArmDofs>;
// Joint names without the arm prefix, from the shoulder out.
inline constexpr std::array<std::string_view, kArmDofs> kArmJointSuffixes = {
    "shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint", "elbow_flex_joint",
    "forearm_roll_joint", "wrist_flex_joint",    "wrist_roll_joint"};

// One joint's range. `limited` false: a continuous joint (any angle); then
// lower and upper are 0.
struct JointRange {
  std::string_view joint;  // the model's joint name (arm joints: without prefix)
  bool limited = true;
  double lower = 0.0;
  double upper = 0.0;

  constexpr bool Contains(double q) const { return !limited || (q >= lower && q <= upper); }
};

inline constexpr JointRange kTorsoLift{"torso_lift_joint", true, 0.0, 0.33};  // m
inline constexpr JointRange kHeadPan{"head_pan_joint", true, -3.007, 3.007};
// Positive tilt looks down.
inline constexpr JointRange kHeadTilt{"head_tilt_joint", true, -0.471238, 1.39626};

// The arm's joint ranges in ArmJoints order. The arms mirror each other: the
// shoulder pan and upper-arm roll ranges swap sign between them.
inline constexpr std::array<JointRange, kArmDofs> kRightArmRanges{{
    {"shoulder_pan_joint", true, -2.2853981634, 0.714601836603},
    {"shoulder_lift_joint", true, -0.5236, 1.3963},
    {"upper_arm_roll_joint", true, -3.9, 0.8},
    {"elbow_flex_joint", true, -2.3213, 0.0},
    {"forearm_roll_joint", false, 0.0, 0.0},
    {"wrist_flex_joint", true, -2.18, 0.0},
    {"wrist_roll_joint", false, 0.0, 0.0},
}};
inline constexpr std::array<JointRange, kArmDofs> kLeftArmRanges{{
    {"shoulder_pan_joint", true, -0.714601836603, 2.2853981634},
    {"shoulder_lift_joint", true, -0.5236, 1.3963},
    {"upper_arm_roll_joint", true, -0.8, 3.9},
    {"elbow_flex_joint", true, -2.3213, 0.0},
    {"forearm_roll_joint", false, 0.0, 0.0},
    {"wrist_flex_joint", true, -2.18, 0.0},
    {"wrist_roll_joint", false, 0.0, 0.0},
}};
constexpr const std::array<JointRange, kArmDofs>& ArmRanges(Arm arm) {
  return arm == Arm::kRight ? kRightArmRanges : kLeftArmRanges;
}

}  // namespace roboflow::core::pr2
