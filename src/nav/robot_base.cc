#include "roboflow/nav/robot_base.h"

#include <cmath>

#include <fmt/format.h>

namespace roboflow::nav {
namespace {

constexpr double kAxisTolerance = 1e-6;

std::string BodyName(const mjModel* model, int body) {
  const char* name = mj_id2name(model, mjOBJ_BODY, body);
  return name != nullptr ? name : fmt::format("body #{}", body);
}

BaseDrive ClassifyActuator(const mjModel* model, int actuator, const std::string& name) {
  const mjtNum* gain = model->actuator_gainprm + mjNGAIN * actuator;
  const mjtNum* bias = model->actuator_biasprm + mjNBIAS * actuator;
  const bool servo = model->actuator_dyntype[actuator] == mjDYN_NONE &&
                     model->actuator_gaintype[actuator] == mjGAIN_FIXED &&
                     model->actuator_biastype[actuator] == mjBIAS_AFFINE && bias[0] == 0.0;
  if (servo && bias[1] < 0.0 && bias[2] == 0.0 && gain[0] == -bias[1]) return BaseDrive::kPosition;
  if (servo && bias[1] == 0.0 && bias[2] < 0.0 && gain[0] == -bias[2]) return BaseDrive::kVelocity;
  throw NavConfigError(fmt::format(
      "actuator '{}' is neither a <velocity> nor a <position> servo; the base follower needs one of them",
      name));
}

}  // namespace

BaseLayout ResolveBase(const mjModel* model, const mjData* data, const BaseOptions& options) {
  BaseLayout base;
  static constexpr std::array<mjtJoint, 3> kTypes = {mjJNT_SLIDE, mjJNT_SLIDE, mjJNT_HINGE};
  static constexpr std::array<std::array<double, 3>, 3> kAxes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  static constexpr std::array<const char*, 3> kAxisWords = {"slide along world x", "slide along world y",
                                                            "hinge about world z"};
  for (int i = 0; i < 3; ++i) {
    BaseAxis& axis = base.axes[i];
    axis.name = options.joint_names[i];
    axis.joint = mj_name2id(model, mjOBJ_JOINT, axis.name.c_str());
    if (axis.joint < 0) {
      throw NavConfigError(
          fmt::format("the model has no joint '{}' (the navigation base moves on {}, {}, {})", axis.name,
                      options.joint_names[0], options.joint_names[1], options.joint_names[2]));
    }
  }
  for (int i = 0; i < 3; ++i) {
    BaseAxis& axis = base.axes[i];
    const mjtNum* world_axis = data->xaxis + 3 * axis.joint;
    const bool aligned = std::abs(world_axis[0] - kAxes[i][0]) < kAxisTolerance &&
                         std::abs(world_axis[1] - kAxes[i][1]) < kAxisTolerance &&
                         std::abs(world_axis[2] - kAxes[i][2]) < kAxisTolerance;
    if (model->jnt_type[axis.joint] != kTypes[i] || !aligned) {
      throw NavConfigError(fmt::format("joint '{}' must be a {}", axis.name, kAxisWords[i]));
    }
    axis.qpos = model->jnt_qposadr[axis.joint];
    axis.dof = model->jnt_dofadr[axis.joint];
    axis.actuator = mj_name2id(model, mjOBJ_ACTUATOR, axis.name.c_str());
    if (axis.actuator < 0 || model->actuator_trntype[axis.actuator] != mjTRN_JOINT ||
        model->actuator_trnid[2 * axis.actuator] != axis.joint) {
      throw NavConfigError(
          fmt::format("the model has no actuator '{}' driving joint '{}'", axis.name, axis.name));
    }
    if (model->actuator_gear[6 * axis.actuator] != 1.0) {
      throw NavConfigError(fmt::format("actuator '{}' must have gear 1", axis.name));
    }
    axis.drive = ClassifyActuator(model, axis.actuator, axis.name);
    if (model->actuator_ctrllimited[axis.actuator]) {
      axis.ctrl_min = model->actuator_ctrlrange[2 * axis.actuator];
      axis.ctrl_max = model->actuator_ctrlrange[2 * axis.actuator + 1];
    }
  }

  const BaseAxis& yaw = base.axes[2];
  base.base_body = model->jnt_bodyid[yaw.joint];
  const mjtNum* anchor = model->jnt_pos + 3 * yaw.joint;
  if (anchor[0] != 0.0 || anchor[1] != 0.0 || anchor[2] != 0.0) {
    throw NavConfigError(fmt::format("joint '{}' must turn about the origin of body '{}'", yaw.name,
                                     BodyName(model, base.base_body)));
  }
  // Every joint from the world down to the base body must be one of the
  // three, with both slides before the hinge, so that commanding a slide
  // moves the base along a fixed world axis whatever its heading.
  for (int body = base.base_body; body != 0; body = model->body_parentid[body]) {
    for (int j = model->body_jntadr[body]; j >= 0 && j < model->body_jntadr[body] + model->body_jntnum[body];
         ++j) {
      const bool is_base = j == base.axes[0].joint || j == base.axes[1].joint || j == yaw.joint;
      if (!is_base) {
        throw NavConfigError(
            fmt::format("joint '{}' lies between the world and the base body '{}'",
                        mj_id2name(model, mjOBJ_JOINT, j) ? mj_id2name(model, mjOBJ_JOINT, j) : "?",
                        BodyName(model, base.base_body)));
      }
    }
  }
  for (int i = 0; i < 2; ++i) {
    const int slide_body = model->jnt_bodyid[base.axes[i].joint];
    bool above = false;
    for (int body = base.base_body; body != 0; body = model->body_parentid[body]) {
      if (body == slide_body) above = true;
    }
    if (!above || (slide_body == base.base_body && base.axes[i].joint > yaw.joint)) {
      throw NavConfigError(fmt::format("joint '{}' must come before '{}' in the kinematic chain",
                                       base.axes[i].name, yaw.name));
    }
  }

  // Robot bodies: MuJoCo orders bodies parents first, so one pass suffices.
  if (options.robot_root.empty()) {
    int root = model->jnt_bodyid[base.axes[0].joint];
    while (model->body_parentid[root] != 0) root = model->body_parentid[root];
    base.root_body = root;
  } else {
    base.root_body = mj_name2id(model, mjOBJ_BODY, options.robot_root.c_str());
    if (base.root_body <= 0) {
      throw NavConfigError(fmt::format("robot root body '{}' is not in the model", options.robot_root));
    }
  }
  base.robot_body.assign(static_cast<size_t>(model->nbody), false);
  base.robot_body[base.root_body] = true;
  for (const std::string& name : options.extra_robot_bodies) {
    const int body = mj_name2id(model, mjOBJ_BODY, name.c_str());
    if (body <= 0) throw NavConfigError(fmt::format("robot body '{}' is not in the model", name));
    base.robot_body[body] = true;
  }
  for (int body = 1; body < model->nbody; ++body) {
    if (base.robot_body[model->body_parentid[body]]) base.robot_body[body] = true;
  }
  if (!base.robot_body[base.base_body]) {
    throw NavConfigError(fmt::format("the base body '{}' is not inside the robot subtree of '{}'",
                                     BodyName(model, base.base_body), BodyName(model, base.root_body)));
  }

  const mjtNum* R_WB = data->xmat + 9 * base.base_body;
  const double body_yaw = std::atan2(R_WB[3], R_WB[0]);
  const double hinge = data->qpos[yaw.qpos] - model->qpos0[yaw.qpos];
  base.yaw_offset = WrapAngle(body_yaw - hinge) - model->qpos0[yaw.qpos];
  return base;
}

Pose2d BaseLayout::Pose(const mjData* data) const {
  const mjtNum* p_WB = data->xpos + 3 * base_body;
  // qpos0 of a hinge is part of the compiled model; the stored offset already
  // folds it in, so only the live joint angle is needed here.
  return {p_WB[0], p_WB[1], data->qpos[axes[2].qpos] + yaw_offset};
}

Eigen::Vector3d BaseLayout::Velocity(const mjData* data) const {
  return {data->qvel[axes[0].dof], data->qvel[axes[1].dof], data->qvel[axes[2].dof]};
}

std::vector<int> BaseLayout::RobotGeoms(const mjModel* model) const {
  std::vector<int> geoms;
  for (int g = 0; g < model->ngeom; ++g) {
    if (robot_body[model->geom_bodyid[g]]) geoms.push_back(g);
  }
  return geoms;
}

}  // namespace roboflow::nav
