#include "roboflow/perception/support_surface.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/render/offscreen_renderer.h"
#include "scene.h"

namespace roboflow::perception::testing {
namespace {

OrganizedCloud Shoot(const Scene& scene, const Eigen::Vector3d& p_WTarget) {
  Loaded loaded = Load(scene);
  const Eigen::Isometry3d X_WB = BasePose(*loaded.model, *loaded.data);
  AimHead(*loaded.model, *loaded.data, p_WTarget);
  render::OffscreenRenderer renderer(*loaded.model);
  const render::RgbdFrame frame =
      renderer.Render(*loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  return MakeCloud(frame.depth, frame.camera, X_WB, 3.5);
}

double TiltDeg(const SupportSurface& plane) {
  return std::acos(std::clamp(plane.normal_B.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

TEST(FindSupportSurfaceTest, PicksTheTableTopNotTheLargerFloor) {
  Scene scene;
  // A small table far ahead: the floor fills most of the image.
  scene.table.xy_W = {1.6, 0.0};
  scene.table.size = {0.5, 0.6, 0.72};
  scene.objects.push_back(
      {ObjectKind::kBlock, "block", {0.05, 0.05, 0.05}, {1.6, 0.0}, 0.0, 0.0, "0.8 0.1 0.1 1"});
  const OrganizedCloud cloud = Shoot(scene, {1.4, 0.0, 0.3});
  const SurfaceSearch search = FindSupportSurface(cloud);
  ASSERT_GE(search.chosen, 0);
  const SupportSurface& table = search.planes[static_cast<std::size_t>(search.chosen)];
  EXPECT_NEAR(table.height, 0.72, 0.002);
  EXPECT_NEAR(table.offset, 0.72, 0.002);
  EXPECT_LT(TiltDeg(table), 0.5);
  // The floor was found too, and it is bigger.
  const auto floor = std::find_if(search.planes.begin(), search.planes.end(),
                                  [](const SupportSurface& p) { return std::abs(p.height) < 0.01; });
  ASSERT_NE(floor, search.planes.end());
  EXPECT_GT(floor->inlier_samples, table.inlier_samples);
  // The footprint hull covers the table top and nothing far beyond it.
  ASSERT_GE(table.hull_B.size(), 3u);
  EXPECT_GT(table.InsideDistance({1.6, 0.0}), 0.2);
  EXPECT_LT(table.InsideDistance({1.6, 0.45}), -0.1);
  EXPECT_LT(table.InsideDistance({1.1, 0.0}), -0.1);
  for (const Eigen::Vector2d& corner : table.hull_B) {
    EXPECT_LT(std::abs(corner.x() - 1.6), 0.25 + 0.01);
    EXPECT_LT(std::abs(corner.y()), 0.30 + 0.01);
  }
}

TEST(FindSupportSurfaceTest, OnlyTheFloorInViewIsNoSupportSurface) {
  Scene scene;
  scene.table.xy_W = {1.5, 3.0};  // off to the left, out of view
  const OrganizedCloud cloud = Shoot(scene, {1.5, 0.0, 0.0});
  const SurfaceSearch search = FindSupportSurface(cloud);
  EXPECT_EQ(search.chosen, -1);
  ASSERT_FALSE(search.planes.empty());
  EXPECT_NEAR(search.planes[0].height, 0.0, 0.002);
}

TEST(FindSupportSurfaceTest, FindsAHighTableWithTheBaseTurnedAndIsDeterministic) {
  Scene scene;
  scene.base = {-0.4, 0.5, 0.6};
  const double c = std::cos(0.6), s = std::sin(0.6);
  scene.table.xy_W = {-0.4 + 1.3 * c, 0.5 + 1.3 * s};
  scene.table.size = {1.0, 1.0, 0.95};
  const OrganizedCloud cloud = Shoot(scene, {-0.4 + 1.1 * c, 0.5 + 1.1 * s, 0.95});
  const SurfaceSearch first = FindSupportSurface(cloud);
  ASSERT_GE(first.chosen, 0);
  const SupportSurface& table = first.planes[static_cast<std::size_t>(first.chosen)];
  EXPECT_NEAR(table.height, 0.95, 0.002);
  EXPECT_LT(TiltDeg(table), 0.5);
  // In B the table is straight ahead.
  EXPECT_GT(table.InsideDistance({1.1, 0.0}), 0.2);
  const SurfaceSearch second = FindSupportSurface(cloud);
  ASSERT_EQ(second.planes.size(), first.planes.size());
  for (std::size_t i = 0; i < first.planes.size(); ++i) {
    EXPECT_EQ(second.planes[i].offset, first.planes[i].offset);
    EXPECT_EQ(second.planes[i].inlier_samples, first.planes[i].inlier_samples);
    EXPECT_EQ(second.planes[i].hull_B, first.planes[i].hull_B);
  }
}

TEST(FindSupportSurfaceTest, AnEmptyCloudHasNoPlanes) {
  OrganizedCloud cloud;
  cloud.width = 4;
  cloud.height = 3;
  cloud.p_B.assign(12, Eigen::Vector3f::Zero());
  cloud.depth.assign(12, 0.0f);
  cloud.valid.assign(12, 0);
  const SurfaceSearch search = FindSupportSurface(cloud);
  EXPECT_TRUE(search.planes.empty());
  EXPECT_EQ(search.chosen, -1);
}

}  // namespace
}  // namespace roboflow::perception::testing
