#include "roboflow/render/camera.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace roboflow::render {
namespace {

TEST(CameraIntrinsicsTest, FromVerticalFieldOfView) {
  const CameraIntrinsics intrinsics = CameraIntrinsics::FromFovy(90.0, 640, 480);
  EXPECT_EQ(intrinsics.width, 640);
  EXPECT_EQ(intrinsics.height, 480);
  // tan(45 deg) = 1: half the height is one focal length.
  EXPECT_NEAR(intrinsics.fy, 240.0, 1e-9);
  EXPECT_NEAR(intrinsics.fx, 240.0, 1e-9);
  EXPECT_DOUBLE_EQ(intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(intrinsics.cy, 239.5);
  EXPECT_NEAR(intrinsics.fovy_deg(), 90.0, 1e-9);
  EXPECT_NEAR(CameraIntrinsics::FromFovy(45.0, 320, 240).fovy_deg(), 45.0, 1e-9);
}

CameraView TiltedView() {
  CameraView view;
  view.intrinsics = CameraIntrinsics::FromFovy(60.0, 320, 240);
  view.X_WC = Eigen::Translation3d(0.5, -1.0, 1.2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX());
  return view;
}

TEST(CameraViewTest, OpticalFrameFlipsYAndZ) {
  const CameraView view = TiltedView();
  const Eigen::Isometry3d X_WO = view.X_WO();
  EXPECT_TRUE(X_WO.translation().isApprox(view.X_WC.translation()));
  EXPECT_TRUE(X_WO.linear().col(0).isApprox(view.X_WC.linear().col(0)));
  EXPECT_TRUE(X_WO.linear().col(1).isApprox(-view.X_WC.linear().col(1)));
  EXPECT_TRUE(X_WO.linear().col(2).isApprox(-view.X_WC.linear().col(2)));
}

TEST(CameraViewTest, PrincipalPointLooksAlongMinusZOfTheCamera) {
  const CameraView view = TiltedView();
  const Eigen::Vector3d p_W = view.BackProject(view.intrinsics.cx, view.intrinsics.cy, 2.0);
  const Eigen::Vector3d expected = view.X_WC * Eigen::Vector3d(0.0, 0.0, -2.0);
  EXPECT_LT((p_W - expected).norm(), 1e-12);
}

TEST(CameraViewTest, ImageUpIsCameraYAndImageRightIsCameraX) {
  CameraView view;
  view.intrinsics = CameraIntrinsics::FromFovy(60.0, 320, 240);
  // Pixel row 0 is the top of the image: camera +y.
  const Eigen::Vector3d p_C_top = view.X_WC.inverse() * view.BackProject(159.5, 0.0, 1.0);
  EXPECT_GT(p_C_top.y(), 0.0);
  const Eigen::Vector3d p_C_right = view.X_WC.inverse() * view.BackProject(319.0, 119.5, 1.0);
  EXPECT_GT(p_C_right.x(), 0.0);
}

TEST(CameraViewTest, ProjectInvertsBackProject) {
  const CameraView view = TiltedView();
  for (const auto& [u, v, z] :
       {std::tuple{0.0, 0.0, 0.5}, std::tuple{100.25, 37.5, 1.7}, std::tuple{319.0, 239.0, 3.0}}) {
    const auto uvz = view.Project(view.BackProject(u, v, z));
    ASSERT_TRUE(uvz.has_value());
    EXPECT_NEAR(uvz->x(), u, 1e-9);
    EXPECT_NEAR(uvz->y(), v, 1e-9);
    EXPECT_NEAR(uvz->z(), z, 1e-12);
  }
}

TEST(CameraViewTest, PointsBehindTheCameraDoNotProject) {
  const CameraView view = TiltedView();
  EXPECT_FALSE(view.Project(view.X_WC * Eigen::Vector3d(0.1, 0.2, 1.0)).has_value());
  EXPECT_FALSE(view.Project(view.X_WC.translation()).has_value());
}

}  // namespace
}  // namespace roboflow::render
