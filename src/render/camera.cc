#include "roboflow/render/camera.h"

#include <cmath>
#include <numbers>

namespace roboflow::render {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Rotation from the optical frame O (x right, y down, z forward) to MuJoCo's
// camera frame C (x right, y up, z backward).
Eigen::Matrix3d R_CO() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

}  // namespace

CameraIntrinsics CameraIntrinsics::FromFovy(double fovy_deg, int width, int height) {
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  // MuJoCo's projection spans the full image height with fovy and keeps
  // pixels square (the horizontal extent follows the aspect ratio).
  intrinsics.fy = 0.5 * height / std::tan(0.5 * fovy_deg * kDegToRad);
  intrinsics.fx = intrinsics.fy;
  // Pixel centres sit at integers: the image edge is at -0.5.
  intrinsics.cx = 0.5 * width - 0.5;
  intrinsics.cy = 0.5 * height - 0.5;
  return intrinsics;
}

double CameraIntrinsics::fovy_deg() const { return 2.0 * std::atan(0.5 * height / fy) / kDegToRad; }

Eigen::Isometry3d CameraView::X_WO() const {
  Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();
  X_CO.linear() = R_CO();
  return X_WC * X_CO;
}

Eigen::Vector3d CameraView::BackProject(double u, double v, double depth) const {
  const Eigen::Vector3d p_OP((u - intrinsics.cx) / intrinsics.fx * depth,
                             (v - intrinsics.cy) / intrinsics.fy * depth, depth);
  return X_WO() * p_OP;
}

std::optional<Eigen::Vector3d> CameraView::Project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_OP = X_WO().inverse() * p_W;
  if (p_OP.z() <= 0.0) return std::nullopt;
  return Eigen::Vector3d(intrinsics.fx * p_OP.x() / p_OP.z() + intrinsics.cx,
                         intrinsics.fy * p_OP.y() / p_OP.z() + intrinsics.cy, p_OP.z());
}

}  // namespace roboflow::render
