#include "roboflow/perception/markers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/perception/perception.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/render/offscreen_renderer.h"
#include "scene.h"

namespace roboflow::perception::testing {
namespace {

using ::testing::HasSubstr;

constexpr double kPositionTolerance = 0.01;
constexpr double kAngleToleranceDeg = 3.0;

double AngleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / std::numbers::pi;
}

// Lying on the table top (1 mm above it), its image's "up" turned by yaw
// from the base's +x.
SceneMarker OnTable(int id, double side, double x, double y, double yaw, double table_top = 0.75) {
  SceneMarker marker;
  marker.id = id;
  marker.side = side;
  marker.X_WM.translation() = Eigen::Vector3d(x, y, table_top + 0.001);
  marker.X_WM.linear() =
      Eigen::AngleAxisd(yaw - std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return marker;
}

// Upright on a vertical face whose outward normal points along yaw + pi
// (towards the robot for yaw 0), centre at height z.
SceneMarker Upright(int id, double side, double x, double y, double z, double yaw) {
  SceneMarker marker;
  marker.id = id;
  marker.side = side;
  marker.X_WM.translation() = Eigen::Vector3d(x, y, z);
  Eigen::Matrix3d R;
  // x right (as seen facing the marker), y up, z out of the face.
  R.col(2) = Eigen::Vector3d(-std::cos(yaw), -std::sin(yaw), 0);
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(0) = R.col(1).cross(R.col(2));
  marker.X_WM.linear() = R;
  return marker;
}

struct MarkerFrame {
  Loaded loaded;
  Eigen::Isometry3d X_WB;
  render::RgbdFrame rgbd;
};

// The head camera frame as the Kinect model reports it (`noise_seed`), or
// exact with nullopt.
MarkerFrame Shoot(const Scene& scene, const Eigen::Vector3d& p_WTarget,
                  std::optional<std::uint64_t> noise_seed = 1) {
  MarkerFrame frame{Load(scene), Eigen::Isometry3d::Identity(), {}};
  frame.X_WB = BasePose(*frame.loaded.model, *frame.loaded.data);
  AimHead(*frame.loaded.model, *frame.loaded.data, p_WTarget);
  render::OffscreenRenderer renderer(*frame.loaded.model);
  frame.rgbd = renderer.Render(*frame.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  if (noise_seed) KinectNoise(*noise_seed).Apply(frame.rgbd);
  return frame;
}

MarkerParams SidesOf(const Scene& scene) {
  MarkerParams params;
  for (const SceneMarker& marker : scene.markers) params.side_by_id[marker.id] = marker.side;
  return params;
}

// A block that carries upright markers on its robot-facing side.
SceneObject Stand(const std::string& name, double x, double y, double yaw) {
  SceneObject stand;
  stand.kind = ObjectKind::kBlock;
  stand.name = name;
  stand.size = {0.10, 0.16, 0.20};
  stand.xy_W = {x, y};
  stand.yaw = yaw;
  stand.rgba = "0.6 0.6 0.62 1";
  return stand;
}

struct Placement {
  Scene scene;
  Eigen::Vector3d target;
};

std::vector<Placement> Placements() {
  std::vector<Placement> placements;
  // Flat on the table, 0.7 to 1.2 m from the camera, several yaws, three
  // per frame.
  const double rows[] = {0.55, 0.75, 0.95};
  int id = 0;
  for (std::size_t r = 0; r < std::size(rows); ++r) {
    Placement p;
    p.scene.table.xy_W = {1.1, 0.0};
    p.scene.table.size = {1.2, 1.6, 0.75};
    const double x = 0.05 + rows[r];
    for (int k = 0; k < 3; ++k) {
      const double yaw = 0.7 * static_cast<double>(id) - 1.0;
      p.scene.markers.push_back(OnTable(id, 0.05 + 0.01 * static_cast<double>(k), x, 0.22 * (k - 1), yaw));
      ++id;
    }
    p.target = {x, 0.0, 0.75};
    placements.push_back(p);
  }
  // Upright on stands facing the robot, turned by up to 35 degrees.
  const double distances[] = {0.7, 1.0, 1.3};
  for (std::size_t r = 0; r < std::size(distances); ++r) {
    Placement p;
    p.scene.table.xy_W = {1.1, 0.0};
    p.scene.table.size = {1.2, 1.6, 0.75};
    const double x = 0.05 + distances[r];
    for (int k = 0; k < 2; ++k) {
      const double y = 0.25 * (k == 0 ? 1 : -1);
      const double yaw = (k == 0 ? 0.6 : -0.35) * (r % 2 == 0 ? 1 : -1);
      p.scene.objects.push_back(Stand(fmt::format("stand_{}", id), x, y, yaw));
      // The stand's front face centre, 1 mm out.
      const Eigen::Vector2d normal(-std::cos(yaw), -std::sin(yaw));
      const Eigen::Vector2d face = Eigen::Vector2d(x, y) + (0.05 + 0.001) * normal;
      p.scene.markers.push_back(Upright(id, 0.07, face.x(), face.y(), 0.75 + 0.12, yaw));
      ++id;
    }
    p.target = {x, 0.0, 0.85};
    placements.push_back(p);
  }
  return placements;
}

// Mean and max of one error over the placements.
struct ErrorStats {
  int count = 0;
  double sum = 0.0, max = 0.0;
  void Add(double value) {
    ++count;
    sum += value;
    max = std::max(max, value);
  }
  double Mean() const { return count > 0 ? sum / count : 0.0; }
};

// Each frame as the Kinect model reports it (the bounds: 1 cm and 3 degrees,
// what a tabletop pipeline with a Kinect v1 at 0.7-1.5 m meets) and exactly
// as rendered (the method's own error, printed for the docs).
TEST(MarkerAccuracyTest, PosesFromDepthAreWithinACentimetreAndThreeDegrees) {
  ErrorStats position, angle, pnp_position, pnp_angle, ideal_position, ideal_angle;
  double nearest = 1e9, farthest = 0;
  std::uint64_t noise_seed = 2000;
  for (const Placement& placement : Placements()) {
    const MarkerFrame ideal = Shoot(placement.scene, placement.target, std::nullopt);
    render::RgbdFrame noisy = ideal.rgbd;
    KinectNoise(noise_seed++).Apply(noisy);
    const MarkerParams params = SidesOf(placement.scene);
    MarkerParams pnp_only = params;
    pnp_only.use_depth = false;
    // The depth as Perceive hands it to the marker stage: smoothed.
    render::DepthImage smoothed, exact_smoothed;
    SmoothDepth(noisy.depth, {}, smoothed);
    SmoothDepth(ideal.rgbd.depth, {}, exact_smoothed);
    const auto markers = DetectMarkers(noisy.rgb, &smoothed, noisy.camera, ideal.X_WB, params);
    const auto pnp = DetectMarkers(noisy.rgb, nullptr, noisy.camera, ideal.X_WB, pnp_only);
    const auto exact = DetectMarkers(ideal.rgbd.rgb, &exact_smoothed, ideal.rgbd.camera, ideal.X_WB, params);
    ASSERT_EQ(markers.size(), placement.scene.markers.size());
    ASSERT_EQ(pnp.size(), markers.size());
    ASSERT_EQ(exact.size(), markers.size());
    auto find = [](const std::vector<PerceivedMarker>& found, int id) {
      return std::find_if(found.begin(), found.end(), [&](const PerceivedMarker& m) { return m.id == id; });
    };
    for (const SceneMarker& truth : placement.scene.markers) {
      SCOPED_TRACE(fmt::format("marker {}", truth.id));
      const auto it = find(markers, truth.id);
      const auto pnp_it = find(pnp, truth.id);
      const auto exact_it = find(exact, truth.id);
      ASSERT_NE(it, markers.end());
      ASSERT_NE(pnp_it, pnp.end());
      ASSERT_NE(exact_it, exact.end());
      EXPECT_EQ(it->source, PoseSource::kDepthPlane);
      EXPECT_EQ(pnp_it->source, PoseSource::kPnp);
      EXPECT_EQ(exact_it->source, PoseSource::kDepthPlane);
      EXPECT_DOUBLE_EQ(it->side, truth.side);
      const Eigen::Isometry3d X_BM_true = ideal.X_WB.inverse() * truth.X_WM;
      auto position_error = [&](const PerceivedMarker& m) {
        return (m.X_BM.translation() - X_BM_true.translation()).norm();
      };
      auto angle_error = [&](const PerceivedMarker& m) {
        return AngleDeg(m.X_BM.linear(), X_BM_true.linear());
      };
      EXPECT_LT(position_error(*it), kPositionTolerance);
      EXPECT_LT(angle_error(*it), kAngleToleranceDeg);
      EXPECT_LT(it->reprojection_error_px, 1.5);
      position.Add(position_error(*it));
      angle.Add(angle_error(*it));
      pnp_position.Add(position_error(*pnp_it));
      pnp_angle.Add(angle_error(*pnp_it));
      ideal_position.Add(position_error(*exact_it));
      ideal_angle.Add(angle_error(*exact_it));
      nearest = std::min(nearest, it->distance);
      farthest = std::max(farthest, it->distance);
    }
  }
  EXPECT_GE(position.count, 15);
  // The method on exact depth stays at the millimetre level it was built for.
  EXPECT_LT(ideal_position.max, 0.003);
  EXPECT_LT(ideal_angle.max, 2.0);
  std::printf(
      "Kinect model: marker accuracy over %d placements, %.2f-%.2f m: depth-plane pose position mean %.1f mm "
      "max %.1f mm, angle mean %.2f deg max %.2f deg; PnP only: position mean %.1f mm max %.1f mm, angle "
      "mean "
      "%.2f deg max %.2f deg\nideal sensor: depth-plane pose position mean %.1f mm max %.1f mm, angle mean "
      "%.2f "
      "deg max %.2f deg\n",
      position.count, nearest, farthest, 1000 * position.Mean(), 1000 * position.max, angle.Mean(), angle.max,
      1000 * pnp_position.Mean(), 1000 * pnp_position.max, pnp_angle.Mean(), pnp_angle.max,
      1000 * ideal_position.Mean(), 1000 * ideal_position.max, ideal_angle.Mean(), ideal_angle.max);
}

TEST(MarkerDetectionTest, IdsSidesAndOrderFollowTheParameters) {
  Scene scene;
  scene.table.xy_W = {1.1, 0.0};
  scene.markers.push_back(OnTable(9, 0.06, 0.75, 0.15, 0.0));
  scene.markers.push_back(OnTable(2, 0.06, 0.75, -0.15, 0.0));
  const MarkerFrame frame = Shoot(scene, {0.75, 0.0, 0.75});
  MarkerParams params;
  params.default_side = 0.06;
  const auto markers =
      DetectMarkers(frame.rgbd.rgb, &frame.rgbd.depth, frame.rgbd.camera, frame.X_WB, params);
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(markers[0].id, 2);
  EXPECT_EQ(markers[1].id, 9);
  // A wrong side scales the PnP pose, not the depth-plane one.
  params.default_side = 0.03;
  params.use_depth = false;
  const auto halved = DetectMarkers(frame.rgbd.rgb, nullptr, frame.rgbd.camera, frame.X_WB, params);
  ASSERT_EQ(halved.size(), 2u);
  const Eigen::Vector3d p_BC = (frame.X_WB.inverse() * frame.rgbd.camera.X_WC).translation();
  const double ratio =
      (halved[0].X_BM.translation() - p_BC).norm() / (markers[0].X_BM.translation() - p_BC).norm();
  EXPECT_NEAR(ratio, 0.5, 0.02);
}

TEST(MarkerDetectionTest, MismatchedImagesAreRejectedWithTheSizes) {
  render::RgbImage rgb{4, 3, std::vector<std::uint8_t>(4 * 3 * 3, 0)};
  render::CameraView camera;
  camera.intrinsics = render::CameraIntrinsics::FromFovy(45, 8, 6);
  try {
    DetectMarkers(rgb, nullptr, camera, Eigen::Isometry3d::Identity());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "colour image 4x3 does not match the camera's 8x6");
  }
}

}  // namespace
}  // namespace roboflow::perception::testing
