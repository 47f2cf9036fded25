#include "roboflow/control/pose.h"

#include <algorithm>
#include <cmath>

namespace roboflow::control {
namespace {

Eigen::Quaterniond FromMat(const mjtNum* xmat) {
  mjtNum quat[4];
  mju_mat2Quat(quat, xmat);
  return Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized();
}

}  // namespace

Pose Pose::operator*(const Pose& X_BC) const {
  Pose X_AC;
  X_AC.p = p + q * X_BC.p;
  X_AC.q = (q * X_BC.q).normalized();
  return X_AC;
}

Eigen::Vector3d Pose::operator*(const Eigen::Vector3d& p_B) const { return p + q * p_B; }

Pose Pose::Inverse() const {
  Pose X_BA;
  X_BA.q = q.conjugate();
  X_BA.p = -(X_BA.q * p);
  return X_BA;
}

Eigen::Isometry3d ToIsometry(const Pose& X_AB) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = X_AB.q.normalized().toRotationMatrix();
  X.translation() = X_AB.p;
  return X;
}

Pose ToPose(const Eigen::Isometry3d& X_AB) {
  Pose pose;
  pose.p = X_AB.translation();
  pose.q = Eigen::Quaterniond(X_AB.linear()).normalized();
  return pose;
}

double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // |a·b| = cos(theta / 2), whichever of the two signs each quaternion has.
  const double dot = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(dot);
}

Pose BodyPose(const mjData* data, int body) {
  Pose X;
  X.p = Eigen::Vector3d(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
  const mjtNum* quat = data->xquat + 4 * body;
  X.q = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized();
  return X;
}

Pose SitePose(const mjData* data, int site) {
  Pose X;
  X.p = Eigen::Vector3d(data->site_xpos[3 * site], data->site_xpos[3 * site + 1],
                        data->site_xpos[3 * site + 2]);
  X.q = FromMat(data->site_xmat + 9 * site);
  return X;
}

Pose CameraPose(const mjData* data, int camera) {
  Pose X;
  X.p = Eigen::Vector3d(data->cam_xpos[3 * camera], data->cam_xpos[3 * camera + 1],
                        data->cam_xpos[3 * camera + 2]);
  X.q = FromMat(data->cam_xmat + 9 * camera);
  return X;
}

}  // namespace roboflow::control
