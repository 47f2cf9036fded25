#pragma once

#include <array>
#include <map>
#include <vector>

#include <Eigen/Geometry>

#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"

namespace roboflow::perception {

// Fiducials are OpenCV ArUco DICT_4X4_50 markers, as the world draws them
// (include/roboflow/world/marker.h).
struct MarkerParams {
  // Side of the black square (m) per id, and for ids not listed. solvePnP
  // needs it: a marker's size is known to the robot like its id.
  double default_side = 0.05;
  std::map<int, double> side_by_id;
  // Sub-pixel corner refinement; pose accuracy depends on it.
  bool refine_corners = true;
  // Pose from the depth image (see PoseSource): the marker plane is fitted
  // to the depth inside the marker, shrunk by depth_inset (fraction of the
  // side) to stay off its edges; accepted with at least depth_min_points
  // points whose RMS distance from the plane is below depth_max_rms (m).
  bool use_depth = true;
  double depth_inset = 0.15;
  int depth_min_points = 12;
  double depth_max_rms = 0.002;

  double SideOf(int id) const;
};

// How a marker's pose was found.
enum class PoseSource {
  // The plane fitted to the depth inside the marker, with the four image
  // corners' rays cut by it: the corners in 3-D give position and axes.
  // Millimetre-accurate where PnP on a small, foreshortened square flips
  // between its two solutions.
  kDepthPlane,
  // cv::solvePnP (IPPE_SQUARE) on the four corners: without usable depth.
  kPnp,
};

struct PerceivedMarker {
  int id = 0;
  double side = 0.0;  // m, the side used for the pose
  // Marker frame in the base frame: origin at the marker's centre, x right
  // and y up in the marker image, z out of the marker.
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();
  // Image corners (pixels): the marker image's top-left, top-right,
  // bottom-right, bottom-left.
  std::array<Eigen::Vector2d, 4> corners_px{};
  double reprojection_error_px = 0.0;  // of the PnP solution, RMS over the four corners
  double distance = 0.0;               // m, camera to marker centre
  PoseSource source = PoseSource::kPnp;
};

// Detects the markers in the colour image (cv::aruco::detectMarkers), solves
// each one's pose with cv::solvePnP (IPPE_SQUARE, the camera's pinhole
// intrinsics, no distortion) and, when `depth` is given and params.use_depth,
// replaces it by the depth-plane pose. Expressed in B; sorted by id, then
// distance. Throws std::invalid_argument when the image sizes disagree.
std::vector<PerceivedMarker> DetectMarkers(const render::RgbImage& rgb, const render::DepthImage* depth,
                                           const render::CameraView& camera, const Eigen::Isometry3d& X_WB,
                                           const MarkerParams& params = {});

}  // namespace roboflow::perception
