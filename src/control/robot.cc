#include "roboflow/control/robot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace roboflow::control {
namespace {

int Find(const mjModel* model, mjtObj type, const std::string& name) {
  return mj_name2id(model, type, name.c_str());
}

// The joint `name` as a 1-DoF hinge/slide, or nullopt when the model has no
// such joint. `need_actuator`: a same-named actuator must drive it.
std::optional<JointInfo> ResolveJoint(const mjModel* model, const std::string& name, bool need_actuator) {
  const int joint = Find(model, mjOBJ_JOINT, name);
  if (joint < 0) return std::nullopt;
  const int type = model->jnt_type[joint];
  if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
    throw RobotModelError(fmt::format("joint '{}' must be a hinge or a slide", name));
  }
  JointInfo info;
  info.name = name;
  info.joint = joint;
  info.qpos = model->jnt_qposadr[joint];
  info.dof = model->jnt_dofadr[joint];
  info.limited = model->jnt_limited[joint] != 0;
  info.lower = model->jnt_range[2 * joint];
  info.upper = model->jnt_range[2 * joint + 1];
  const int actuator = Find(model, mjOBJ_ACTUATOR, name);
  if (actuator >= 0) {
    if (model->actuator_trntype[actuator] != mjTRN_JOINT || model->actuator_trnid[2 * actuator] != joint) {
      throw RobotModelError(fmt::format("actuator '{}' must drive joint '{}'", name, name));
    }
    info.actuator = actuator;
  } else if (need_actuator) {
    throw RobotModelError(fmt::format("joint '{}' has no same-named position actuator", name));
  }
  return info;
}

std::optional<ArmLayout> ResolveArm(const mjModel* model, Arm which) {
  const std::string prefix(ArmPrefix(which));
  ArmLayout arm;
  arm.arm = which;
  int found = 0;
  std::string missing;
  for (int i = 0; i < kArmDofs; ++i) {
    const std::string name = prefix + std::string(kArmJointSuffixes[static_cast<size_t>(i)]);
    std::optional<JointInfo> joint = ResolveJoint(model, name, /*need_actuator=*/true);
    if (joint) {
      arm.joints[static_cast<size_t>(i)] = *joint;
      ++found;
    } else {
      missing += (missing.empty() ? "" : ", ") + name;
    }
  }
  if (found == 0) return std::nullopt;
  if (found < kArmDofs)
    throw RobotModelError(fmt::format("{} arm is missing joints: {}", ArmName(which), missing));
  const std::string site_name = prefix + "gripper_tool_frame";
  arm.tool_site = Find(model, mjOBJ_SITE, site_name);
  if (arm.tool_site < 0)
    throw RobotModelError(fmt::format("{} arm has no site '{}'", ArmName(which), site_name));
  arm.tool_body = model->site_bodyid[arm.tool_site];
  return arm;
}

bool InSubtree(const mjModel* model, int body, int root) {
  for (int b = body; b > 0; b = model->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

// The joints an actuator moves and the sign of its moment arm on each: its
// own joint (gear) and those tied to it by joint equalities (gear times the
// equality's slope), or the joints of its fixed tendon (gear times coef).
std::vector<std::pair<int, double>> ActuatedJoints(const mjModel* model, int actuator) {
  std::vector<std::pair<int, double>> joints;
  const int id = model->actuator_trnid[2 * actuator];
  const double gear = model->actuator_gear[6 * actuator];  // 6 gear entries per actuator
  switch (model->actuator_trntype[actuator]) {
    case mjTRN_JOINT:
      joints.emplace_back(id, gear);
      for (int eq = 0; eq < model->neq; ++eq) {
        if (model->eq_type[eq] != mjEQ_JOINT) continue;
        // joint1 = polycoef[0] + polycoef[1] joint2 + ...
        const int joint1 = model->eq_obj1id[eq];
        const int joint2 = model->eq_obj2id[eq];
        const double slope = model->eq_data[mjNEQDATA * eq + 1];
        if (joint1 == id && joint2 >= 0 && slope != 0.0) joints.emplace_back(joint2, gear / slope);
        if (joint2 == id && joint1 >= 0) joints.emplace_back(joint1, gear * slope);
      }
      break;
    case mjTRN_TENDON: {
      const int first = model->tendon_adr[id];
      for (int w = first; w < first + model->tendon_num[id]; ++w) {
        if (model->wrap_type[w] == mjWRAP_JOINT)
          joints.emplace_back(model->wrap_objid[w], gear * model->wrap_prm[w]);
      }
      break;
    }
    default:
      break;
  }
  return joints;
}

std::optional<GripperLayout> ResolveGripper(const mjModel* model, Arm which) {
  const std::string name = std::string(ArmPrefix(which)) + "gripper";
  const int actuator = Find(model, mjOBJ_ACTUATOR, name);
  if (actuator < 0) return std::nullopt;
  const std::vector<std::pair<int, double>> joints = ActuatedJoints(model, actuator);
  if (joints.size() != 2) {
    throw RobotModelError(fmt::format("gripper actuator '{}' must move exactly two finger joints (moves {})",
                                      name, joints.size()));
  }
  GripperLayout gripper;
  gripper.arm = which;
  gripper.actuator = actuator;
  for (size_t i = 0; i < 2; ++i) {
    const auto [joint, moment] = joints[i];
    if (model->jnt_type[joint] != mjJNT_SLIDE || model->jnt_limited[joint] == 0) {
      throw RobotModelError(fmt::format("finger joint '{}' of '{}' must be a limited slide",
                                        mj_id2name(model, mjOBJ_JOINT, joint), name));
    }
    JointInfo& finger = gripper.fingers[i];
    finger.name = mj_id2name(model, mjOBJ_JOINT, joint);
    finger.joint = joint;
    finger.qpos = model->jnt_qposadr[joint];
    finger.dof = model->jnt_dofadr[joint];
    finger.limited = true;
    finger.lower = model->jnt_range[2 * joint];
    finger.upper = model->jnt_range[2 * joint + 1];
    // Which way the finger opens: the actuator's length (ctrl) grows with
    // the gap, so the sign of its moment arm on the finger says.
    if (moment == 0.0) {
      throw RobotModelError(
          fmt::format("gripper actuator '{}' does not move finger '{}'", name, finger.name));
    }
    gripper.opening_sign[i] = moment > 0.0 ? 1.0 : -1.0;
    // The pads are the finger's collision geoms named "*pad*"; a finger
    // without named pads touches with all of its collision geoms.
    const int finger_body = model->jnt_bodyid[joint];
    std::vector<int> collision_geoms;
    for (int g = 0; g < model->ngeom; ++g) {
      const bool collides = model->geom_contype[g] != 0 || model->geom_conaffinity[g] != 0;
      if (!collides || !InSubtree(model, model->geom_bodyid[g], finger_body)) continue;
      collision_geoms.push_back(g);
      const char* geom_name = mj_id2name(model, mjOBJ_GEOM, g);
      if (geom_name != nullptr && std::string_view(geom_name).find("pad") != std::string_view::npos) {
        gripper.pad_geoms[i].push_back(g);
      }
    }
    if (gripper.pad_geoms[i].empty()) gripper.pad_geoms[i] = collision_geoms;
    if (gripper.pad_geoms[i].empty()) {
      throw RobotModelError(fmt::format("finger '{}' has no collision geom to touch with", finger.name));
    }
    gripper.max_gap += finger.upper - finger.lower;
  }
  return gripper;
}

}  // namespace

double JointInfo::Clamp(double q) const { return limited ? std::clamp(q, lower, upper) : q; }

bool JointInfo::Within(double q, double slack) const {
  return !limited || (q >= lower - slack && q <= upper + slack);
}

const ArmLayout& RobotLayout::arm(Arm which) const {
  const std::optional<ArmLayout>& layout = which == Arm::kRight ? right_arm : left_arm;
  if (!layout) throw RobotModelError(fmt::format("the model has no {} arm", ArmName(which)));
  return *layout;
}

const GripperLayout& RobotLayout::gripper(Arm which) const {
  const std::optional<GripperLayout>& layout = which == Arm::kRight ? right_gripper : left_gripper;
  if (!layout) throw RobotModelError(fmt::format("the model has no {} gripper", ArmName(which)));
  return *layout;
}

std::vector<int> RobotLayout::GravityCompensatedDofs() const {
  std::vector<int> dofs;
  if (torso) dofs.push_back(torso->dof);
  for (const std::optional<ArmLayout>* arm_layout : {&right_arm, &left_arm}) {
    if (!*arm_layout) continue;
    for (const JointInfo& joint : (*arm_layout)->joints) dofs.push_back(joint.dof);
  }
  for (const std::optional<GripperLayout>* gripper_layout : {&right_gripper, &left_gripper}) {
    if (!*gripper_layout) continue;
    for (const JointInfo& finger : (*gripper_layout)->fingers) dofs.push_back(finger.dof);
  }
  if (head) {
    dofs.push_back(head->pan.dof);
    dofs.push_back(head->tilt.dof);
  }
  std::sort(dofs.begin(), dofs.end());
  return dofs;
}

RobotLayout ResolveRobot(const mjModel* model) {
  RobotLayout robot;
  for (const char* name : {"base_x", "base_y", "base_yaw"}) {
    if (std::optional<JointInfo> joint = ResolveJoint(model, name, /*need_actuator=*/false)) {
      robot.base_joints.push_back(*joint);
    }
  }
  if (!robot.base_joints.empty()) {
    const int yaw = Find(model, mjOBJ_JOINT, "base_yaw");
    if (yaw < 0 || robot.base_joints.size() != 3) {
      throw RobotModelError("a mobile base needs all of base_x, base_y and base_yaw");
    }
    robot.base_body = model->jnt_bodyid[yaw];
  }
  robot.torso = ResolveJoint(model, "torso_lift_joint", /*need_actuator=*/true);
  robot.right_arm = ResolveArm(model, Arm::kRight);
  robot.left_arm = ResolveArm(model, Arm::kLeft);
  robot.right_gripper = ResolveGripper(model, Arm::kRight);
  robot.left_gripper = ResolveGripper(model, Arm::kLeft);
  std::optional<JointInfo> pan = ResolveJoint(model, "head_pan_joint", /*need_actuator=*/true);
  std::optional<JointInfo> tilt = ResolveJoint(model, "head_tilt_joint", /*need_actuator=*/true);
  if (pan.has_value() != tilt.has_value())
    throw RobotModelError("the head needs both head_pan_joint and head_tilt_joint");
  if (pan) {
    HeadLayout head;
    head.pan = *pan;
    head.tilt = *tilt;
    head.camera = Find(model, mjOBJ_CAMERA, "head_camera");
    if (head.camera < 0) throw RobotModelError("the head has no camera 'head_camera'");
    robot.head = head;
  }
  return robot;
}

ArmJoints ReadArmJoints(const mjData* data, const ArmLayout& arm) {
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) q[i] = data->qpos[arm.joints[i].qpos];
  return q;
}

void HoldCurrentPosture(const mjModel* model, mjData* data, const RobotLayout& robot) {
  auto hold = [&](const JointInfo& joint) {
    if (joint.actuator >= 0) data->ctrl[joint.actuator] = data->qpos[joint.qpos];
  };
  // The base is left alone: its actuators belong to the base follower.
  if (robot.torso) hold(*robot.torso);
  for (const std::optional<ArmLayout>* arm_layout : {&robot.right_arm, &robot.left_arm}) {
    if (*arm_layout) {
      for (const JointInfo& joint : (*arm_layout)->joints) hold(joint);
    }
  }
  if (robot.head) {
    hold(robot.head->pan);
    hold(robot.head->tilt);
  }
  // A gripper actuator's length is its transmission's (joint or tendon)
  // position; mj_kinematics + mj_transmission would do, but this runs once.
  mj_forward(model, data);
  for (const std::optional<GripperLayout>* gripper_layout : {&robot.right_gripper, &robot.left_gripper}) {
    if (*gripper_layout) {
      const int actuator = (*gripper_layout)->actuator;
      data->ctrl[actuator] = data->actuator_length[actuator];
    }
  }
}

}  // namespace roboflow::control
