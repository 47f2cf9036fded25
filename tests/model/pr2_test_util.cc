#include "pr2_test_util.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "roboflow/core/files.h"
#include "roboflow/core/paths.h"

namespace roboflow::model_test {
namespace {

int Require(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0)
    throw std::runtime_error("pr2 model has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

}  // namespace

ArmIndex FindArm(const mjModel* model, std::string_view prefix) {
  ArmIndex arm;
  const std::string p(prefix);
  for (size_t i = 0; i < kArmJoints.size(); ++i) {
    const std::string name = p + std::string(kArmJoints[i]);
    arm.joint[i] = Require(model, mjOBJ_JOINT, name);
    arm.qpos[i] = model->jnt_qposadr[arm.joint[i]];
    arm.dof[i] = model->jnt_dofadr[arm.joint[i]];
    arm.actuator[i] = Require(model, mjOBJ_ACTUATOR, name);
  }
  arm.tool_site = Require(model, mjOBJ_SITE, p + "gripper_tool_frame");
  arm.gripper = Require(model, mjOBJ_ACTUATOR, p + "gripper");
  arm.l_finger_qpos = model->jnt_qposadr[Require(model, mjOBJ_JOINT, p + "gripper_l_finger_joint")];
  arm.r_finger_qpos = model->jnt_qposadr[Require(model, mjOBJ_JOINT, p + "gripper_r_finger_joint")];
  return arm;
}

std::string ReadPr2Xml() { return core::ReadExistingFile(core::ModelPath("pr2/pr2.xml")); }

core::ModelPtr LoadPr2SceneWith(std::string_view world_xml) {
  const std::string scene = std::string(R"(<mujoco model="pr2_test_scene">
  <include file="pr2.xml"/>
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="6 6 0.05"/>
)") + std::string(world_xml) +
                            "\n  </worldbody>\n</mujoco>\n";
  return core::LoadModelFromXml(scene, {{"pr2.xml", ReadPr2Xml()}}, "pr2_test_scene.xml");
}

std::vector<int> GravityCompensatedDofs(const mjModel* model) {
  const int root = Require(model, mjOBJ_BODY, "base_footprint");
  const std::array<int, 3> base = {Require(model, mjOBJ_JOINT, "base_x"),
                                   Require(model, mjOBJ_JOINT, "base_y"),
                                   Require(model, mjOBJ_JOINT, "base_yaw")};
  std::vector<int> dofs;
  for (int dof = 0; dof < model->nv; ++dof) {
    const int joint = model->dof_jntid[dof];
    if (model->body_rootid[model->dof_bodyid[dof]] != root) continue;
    if (std::find(base.begin(), base.end(), joint) != base.end()) continue;
    dofs.push_back(dof);
  }
  return dofs;
}

void StepCompensated(const mjModel* model, mjData* data, const std::vector<int>& dofs) {
  mj_step1(model, data);
  for (int dof : dofs) data->qfrc_applied[dof] = data->qfrc_bias[dof];
  mj_step2(model, data);
}

void SetArm(mjData* data, const ArmIndex& arm, const ArmQ& q) {
  for (size_t i = 0; i < q.size(); ++i) {
    data->qpos[arm.qpos[i]] = q[i];
    data->ctrl[arm.actuator[i]] = q[i];
  }
}

Eigen::Vector3d SitePosition(const mjData* data, int site) {
  return Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * site);
}

Eigen::Matrix3d SiteRotation(const mjData* data, int site) {
  // MuJoCo matrices are row-major.
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->site_xmat + 9 * site);
}

IkSolution SolveIk(const mjModel* model, const mjData* data, const ArmIndex& arm, const Eigen::Vector3d& p_WT,
                   const Eigen::Quaterniond& q_WT, const std::vector<ArmQ>& seeds) {
  core::DataPtr scratch = core::MakeData(model);
  IkSolution best;
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac_p(3, model->nv), jac_r(3, model->nv);
  for (const ArmQ& seed : seeds) {
    mj_copyData(scratch.get(), model, data);
    for (size_t i = 0; i < seed.size(); ++i) scratch->qpos[arm.qpos[i]] = seed[i];
    Eigen::Matrix<double, 6, 1> error;
    for (int iteration = 0; iteration < 300; ++iteration) {
      mj_kinematics(model, scratch.get());
      mj_comPos(model, scratch.get());
      error.head<3>() = p_WT - SitePosition(scratch.get(), arm.tool_site);
      const Eigen::Quaterniond q_WS(SiteRotation(scratch.get(), arm.tool_site));
      const Eigen::AngleAxisd R_err(q_WT * q_WS.conjugate());
      error.tail<3>() = R_err.angle() * R_err.axis();
      if (error.norm() < 1e-9) break;
      mj_jacSite(model, scratch.get(), jac_p.data(), jac_r.data(), arm.tool_site);
      Eigen::Matrix<double, 6, 7> J;
      for (int i = 0; i < 7; ++i) {
        J.block<3, 1>(0, i) = jac_p.col(arm.dof[static_cast<size_t>(i)]);
        J.block<3, 1>(3, i) = jac_r.col(arm.dof[static_cast<size_t>(i)]);
      }
      const Eigen::Matrix<double, 6, 6> A =
          J * J.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
      const Eigen::Matrix<double, 7, 1> dq = J.transpose() * A.ldlt().solve(error);
      for (size_t i = 0; i < 7; ++i) {
        const int joint = arm.joint[i];
        double& q = scratch->qpos[arm.qpos[i]];
        q += dq[static_cast<int>(i)];
        if (model->jnt_limited[joint])
          q = std::clamp(q, model->jnt_range[2 * joint], model->jnt_range[2 * joint + 1]);
      }
    }
    mj_kinematics(model, scratch.get());
    const double position_error = (p_WT - SitePosition(scratch.get(), arm.tool_site)).norm();
    const Eigen::Quaterniond q_WS(SiteRotation(scratch.get(), arm.tool_site));
    const double rotation_error = Eigen::AngleAxisd(q_WT * q_WS.conjugate()).angle();
    const double cost = position_error + 0.1 * rotation_error;
    if (cost < best_cost) {
      best_cost = cost;
      for (size_t i = 0; i < 7; ++i) best.q[i] = scratch->qpos[arm.qpos[i]];
      best.position_error = position_error;
      best.rotation_error = rotation_error;
    }
  }
  return best;
}

}  // namespace roboflow::model_test
