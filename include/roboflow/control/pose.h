#pragma once

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

namespace roboflow::control {

// A rigid transform X_AB: the pose of frame B expressed in frame A. The
// quaternion is unit length, Eigen order (w, x, y, z) as in MuJoCo and the
// action files.
struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  // X_AC = X_AB * X_BC.
  Pose operator*(const Pose& X_BC) const;
  // p_A = X_AB * p_B.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const;
  // X_BA.
  Pose Inverse() const;
};

// The same transform as an Eigen isometry, and back (the quaternion
// normalised on both ways): perception and the trace pictures work with
// Eigen::Isometry3d, control with Pose.
Eigen::Isometry3d ToIsometry(const Pose& X_AB);
Pose ToPose(const Eigen::Isometry3d& X_AB);

// The angle (rad, in [0, pi]) of the rotation that takes a to b.
double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// Poses read from kinematics already computed in `data` (xpos/xquat,
// site_xpos/site_xmat, cam_xpos/cam_xmat), i.e. the state at the last
// mj_kinematics / mj_step1: the same snapshot the renderer draws.
Pose BodyPose(const mjData* data, int body);
Pose SitePose(const mjData* data, int site);
// MuJoCo camera frame: x right, y up, looking along -z.
Pose CameraPose(const mjData* data, int camera);

}  // namespace roboflow::control
