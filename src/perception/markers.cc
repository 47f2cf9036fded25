#include "roboflow/perception/markers.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace roboflow::perception {

namespace {

// The marker's pose in the optical frame O from the depth image: a plane
// fitted to the depth points inside the (inset) marker quadrilateral, and
// the corners' viewing rays intersected with it.
std::optional<Eigen::Isometry3d> DepthPlanePose(const render::DepthImage& depth,
                                                const render::CameraIntrinsics& k,
                                                const std::vector<cv::Point2f>& corners,
                                                const MarkerParams& params) {
  cv::Point2f centre(0, 0);
  for (const cv::Point2f& c : corners) centre += c * 0.25f;
  const float keep = static_cast<float>(1.0 - 2.0 * params.depth_inset);
  std::vector<cv::Point> inset;
  for (const cv::Point2f& c : corners) {
    const cv::Point2f p = centre + (c - centre) * keep;
    inset.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  }
  const cv::Rect bounds = cv::boundingRect(inset) & cv::Rect(0, 0, depth.width, depth.height);
  if (bounds.empty()) return std::nullopt;
  cv::Mat mask = cv::Mat::zeros(bounds.size(), CV_8UC1);
  std::vector<cv::Point> local;
  for (const cv::Point& p : inset) local.push_back(p - bounds.tl());
  cv::fillConvexPoly(mask, local, cv::Scalar(255));
  auto ray = [&](double u, double v) { return Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0); };
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < bounds.height; ++y) {
    for (int x = 0; x < bounds.width; ++x) {
      if (mask.at<std::uint8_t>(y, x) == 0) continue;
      const int u = bounds.x + x, v = bounds.y + y;
      const float z = depth.At(u, v);
      if (z > 0) points.push_back(ray(u, v) * static_cast<double>(z));
    }
  }
  if (static_cast<int>(points.size()) < params.depth_min_points) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.dot(mean) > 0) normal = -normal;  // out of the marker, towards the camera
  const double rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / static_cast<double>(points.size()));
  if (rms > params.depth_max_rms) return std::nullopt;
  const double offset = normal.dot(mean);
  std::array<Eigen::Vector3d, 4> p_O;
  for (std::size_t c = 0; c < 4; ++c) {
    const Eigen::Vector3d r = ray(corners[c].x, corners[c].y);
    const double along = normal.dot(r);
    if (std::abs(along) < 1e-6) return std::nullopt;  // ray in the marker plane
    p_O[c] = r * (offset / along);
  }
  // Corners: top-left, top-right, bottom-right, bottom-left of the marker image.
  // x from the two horizontal edges and, turned by -90 degrees about the
  // normal, from the two vertical ones: four edges average the corner noise.
  const Eigen::Vector3d right = (p_O[1] - p_O[0]) + (p_O[2] - p_O[3]);
  const Eigen::Vector3d up = (p_O[0] - p_O[3]) + (p_O[1] - p_O[2]);
  const Eigen::Vector3d in_plane_right = right - right.dot(normal) * normal;
  const Eigen::Vector3d in_plane_up = up - up.dot(normal) * normal;
  if (in_plane_right.norm() < 1e-9 || in_plane_up.norm() < 1e-9) return std::nullopt;
  Eigen::Vector3d x = in_plane_right.normalized() + in_plane_up.normalized().cross(normal);
  if (x.norm() < 1e-9) return std::nullopt;
  x.normalize();
  Eigen::Isometry3d X_OM = Eigen::Isometry3d::Identity();
  X_OM.linear().col(0) = x;
  X_OM.linear().col(1) = normal.cross(x);
  X_OM.linear().col(2) = normal;
  X_OM.translation() = (p_O[0] + p_O[1] + p_O[2] + p_O[3]) / 4.0;
  return X_OM;
}

}  // namespace

double MarkerParams::SideOf(int id) const {
  const auto it = side_by_id.find(id);
  return it != side_by_id.end() ? it->second : default_side;
}

std::vector<PerceivedMarker> DetectMarkers(const render::RgbImage& rgb, const render::DepthImage* depth,
                                           const render::CameraView& camera, const Eigen::Isometry3d& X_WB,
                                           const MarkerParams& params) {
  const render::CameraIntrinsics& k = camera.intrinsics;
  if (rgb.width != k.width || rgb.height != k.height ||
      rgb.pixels.size() != static_cast<std::size_t>(rgb.width) * rgb.height * 3) {
    throw std::invalid_argument(fmt::format("colour image {}x{} does not match the camera's {}x{}", rgb.width,
                                            rgb.height, k.width, k.height));
  }
  if (depth != nullptr && (depth->width != k.width || depth->height != k.height ||
                           depth->metres.size() != static_cast<std::size_t>(k.width) * k.height)) {
    throw std::invalid_argument(fmt::format("depth image {}x{} does not match the camera's {}x{}",
                                            depth->width, depth->height, k.width, k.height));
  }
  cv::Mat gray;
  cv::cvtColor(rgb.AsMat(), gray, cv::COLOR_RGB2GRAY);
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const cv::Ptr<cv::aruco::DetectorParameters> detector = cv::aruco::DetectorParameters::create();
  if (params.refine_corners) detector->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dictionary, corners, ids, detector);

  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const Eigen::Isometry3d X_BO = X_WB.inverse() * camera.X_WO();
  std::vector<PerceivedMarker> markers;
  for (std::size_t m = 0; m < ids.size(); ++m) {
    const double side = params.SideOf(ids[m]);
    if (!(side > 0)) continue;
    const float half = static_cast<float>(side / 2);
    // The order cv::aruco reports corners in, and the one SOLVEPNP_IPPE_SQUARE
    // expects: the marker's top-left, top-right, bottom-right, bottom-left in
    // a frame with x right, y up and z out of the marker.
    const std::vector<cv::Point3f> object_points = {
        {-half, half, 0}, {half, half, 0}, {half, -half, 0}, {-half, -half, 0}};
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(object_points, corners[m], K, cv::noArray(), rvec, tvec, false,
                      cv::SOLVEPNP_IPPE_SQUARE)) {
      continue;
    }
    std::vector<cv::Point2f> reprojected;
    cv::projectPoints(object_points, rvec, tvec, K, cv::noArray(), reprojected);
    double squared = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
      const cv::Point2f d = reprojected[c] - corners[m][c];
      squared += d.x * d.x + d.y * d.y;
    }
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    Eigen::Isometry3d X_OM = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) X_OM.linear()(r, c) = R(r, c);
      X_OM.translation()(r) = tvec(r);
    }
    if (!X_OM.matrix().allFinite()) continue;
    PerceivedMarker marker;
    marker.id = ids[m];
    marker.side = side;
    if (depth != nullptr && params.use_depth) {
      if (const auto X_OM_depth = DepthPlanePose(*depth, k, corners[m], params)) {
        X_OM = *X_OM_depth;
        marker.source = PoseSource::kDepthPlane;
      }
    }
    marker.X_BM = X_BO * X_OM;
    for (std::size_t c = 0; c < 4; ++c)
      marker.corners_px[c] = Eigen::Vector2d(corners[m][c].x, corners[m][c].y);
    marker.reprojection_error_px = std::sqrt(squared / 4.0);
    marker.distance = X_OM.translation().norm();
    markers.push_back(marker);
  }
  std::sort(markers.begin(), markers.end(), [](const PerceivedMarker& a, const PerceivedMarker& b) {
    if (a.id != b.id) return a.id < b.id;
    return a.distance < b.distance;
  });
  return markers;
}

}  // namespace roboflow::perception
