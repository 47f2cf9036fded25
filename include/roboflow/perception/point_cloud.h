#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"

namespace roboflow::perception {

// A depth image turned into points in the robot base frame B, one per pixel
// (organised: pixel (u, v) is entry v * width + u), so image neighbourhoods
// stay available for clustering.
struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> p_B;                        // meaningful where depth > 0
  std::vector<float> depth;                                // metres along the optical axis, 0: no surface
  std::vector<std::uint8_t> valid;                         // 1: a surface within range and not masked out
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();  // camera (MuJoCo convention) in B
  double fx = 0.0;                                         // focal length, pixels

  std::size_t Index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
  bool Valid(int u, int v) const { return valid[Index(u, v)] != 0; }
  const Eigen::Vector3f& At(int u, int v) const { return p_B[Index(u, v)]; }
};

// Back-projects every pixel with a surface closer than max_range_m into B.
// X_WB is the robot base's pose in the world (from the robot's odometry and
// joint state); the camera's pose is `camera.X_WC`. `ignore_mask`, when not
// empty, is a CV_8UC1 image of the depth image's size whose non-zero pixels
// are left out (e.g. the robot's own body, see docs/perception.md). Throws
// std::invalid_argument when the sizes disagree.
OrganizedCloud MakeCloud(const render::DepthImage& depth, const render::CameraView& camera,
                         const Eigen::Isometry3d& X_WB, double max_range_m, const cv::Mat& ignore_mask = {});
// The same into an existing cloud, reusing its storage (no allocation when
// the image size stays the same).
void MakeCloud(const render::DepthImage& depth, const render::CameraView& camera,
               const Eigen::Isometry3d& X_WB, double max_range_m, const cv::Mat& ignore_mask,
               OrganizedCloud& cloud);

// Depth smoothing before back-projection: a real depth camera's frames are
// noisy (the Kinect's axial noise is ~2 mm at 1 m, ~6 mm at 2 m, in steps of
// its disparity), and the object and marker fits work on local shape. Each
// pixel's inverse depth (disparity, linear across a plane in the image, so
// planes stay exact) is averaged with the pairs of pixels symmetric about
// it in a (2 radius + 1)^2 window whose depths both lie within
// gate_abs + gate_quadratic * z^2 of its own: across a depth edge a pair is
// left out whole, so edges neither blur nor shift. Pixels without depth
// stay without. radius 0 copies the image.
struct DepthSmoothing {
  int radius = 2;
  double gate_abs = 0.015;       // m
  double gate_quadratic = 0.01;  // 1/m: the gate grows with the noise, as z^2
};

// Writes the smoothed `depth` into `smoothed` (reusing its storage).
// Throws std::invalid_argument for a negative radius or gate, or an image
// whose size disagrees with its pixel count.
void SmoothDepth(const render::DepthImage& depth, const DepthSmoothing& params, render::DepthImage& smoothed);

}  // namespace roboflow::perception
