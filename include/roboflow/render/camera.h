#pragma once

#include <optional>
#include <string>
#include <variant>

#include <Eigen/Geometry>

namespace roboflow::render {

struct ImageSize {
  int width = 640;
  int height = 480;
};

// --- Which camera to render through -------------------------------------

// A camera of the model by MJCF name: the robot's head camera, or an observer
// camera a scenario added. Its fovy is the MJCF one (vertical, degrees).
struct NamedCamera {
  std::string name;
};

// A free camera at p_WEye looking at p_WTarget, with the world's +z as "up"
// (the image's horizontal axis stays level), vertical field of view fovy_deg.
struct LookAtCamera {
  Eigen::Vector3d p_WEye = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WTarget = Eigen::Vector3d::UnitX();
  double fovy_deg = 45.0;
};

// MuJoCo's default free camera (mjv_defaultFreeCamera: looking at the model's
// centre from its visual azimuth / elevation, fovy from <visual><global>).
struct DefaultFreeCamera {};

using CameraSpec = std::variant<NamedCamera, LookAtCamera, DefaultFreeCamera>;

// --- What a rendered camera is ------------------------------------------

// Pinhole intrinsics in pixels. Pixel (u, v) has its centre at integer
// coordinates (OpenCV convention), u rightwards, v downwards, so the image
// centre is at ((width - 1) / 2, (height - 1) / 2). Pixels are square.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // From a vertical field of view (MJCF fovy, degrees) and an image size.
  static CameraIntrinsics FromFovy(double fovy_deg, int width, int height);
  double fovy_deg() const;
};

// A camera as it was rendered: intrinsics plus its pose in the world.
struct CameraView {
  CameraIntrinsics intrinsics;
  // Pose of camera frame C in world W, in MuJoCo's camera convention:
  // x right, y up, looking along -z.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  // Pose of the optical frame O (OpenCV convention: x right, y down, looking
  // along +z); X_WO = X_WC * diag(1, -1, -1).
  Eigen::Isometry3d X_WO() const;

  // World point seen at pixel (u, v) with metric depth `depth` (metres along
  // the optical axis, as in DepthImage).
  Eigen::Vector3d BackProject(double u, double v, double depth) const;

  // Pixel coordinates (u, v) and depth of a world point, nullopt when the
  // point is not in front of the camera. The pixel may lie outside the image.
  std::optional<Eigen::Vector3d> Project(const Eigen::Vector3d& p_W) const;
};

}  // namespace roboflow::render
