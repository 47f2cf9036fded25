#include "roboflow/perception/point_cloud.h"

#include <cmath>

#include <fmt/format.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/render/offscreen_renderer.h"
#include "scene.h"

namespace roboflow::perception::testing {
namespace {

struct TableFrame {
  Loaded loaded;
  Eigen::Isometry3d X_WB;
  render::RgbdFrame rgbd;
  render::SegmentationImage segmentation;  // ground truth, tests only
};

TableFrame ShootTable() {
  Scene scene;
  scene.base = {0.3, -0.2, 0.4};
  scene.table.xy_W = {1.2, 0.3};
  TableFrame frame{Load(scene), Eigen::Isometry3d::Identity(), {}, {}};
  frame.X_WB = BasePose(*frame.loaded.model, *frame.loaded.data);
  AimHead(*frame.loaded.model, *frame.loaded.data, {1.1, 0.3, 0.75});
  render::OffscreenRenderer renderer(*frame.loaded.model);
  frame.rgbd = renderer.Render(*frame.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  frame.segmentation =
      renderer.RenderSegmentation(*frame.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  return frame;
}

TEST(MakeCloudTest, TableTopPixelsLandOnTheTableTopInTheBaseFrame) {
  const TableFrame frame = ShootTable();
  const int table_top = mj_name2id(frame.loaded.model.get(), mjOBJ_GEOM, "table_top");
  const OrganizedCloud cloud = MakeCloud(frame.rgbd.depth, frame.rgbd.camera, frame.X_WB, 3.5);
  ASSERT_EQ(cloud.width, 640);
  ASSERT_EQ(cloud.height, 480);
  EXPECT_TRUE(cloud.X_BC.isApprox(frame.X_WB.inverse() * frame.rgbd.camera.X_WC));
  int on_table = 0;
  double worst = 0;
  for (int v = 0; v < cloud.height; ++v) {
    for (int u = 0; u < cloud.width; ++u) {
      if (frame.segmentation.At(u, v) != table_top || !cloud.Valid(u, v)) continue;
      // Back to W: the same point the renderer's camera gives.
      const Eigen::Vector3d p_W = frame.X_WB * cloud.At(u, v).cast<double>();
      // Off the slab's edges (its sides are the same geom), a point is on
      // the top; the base stands level on the floor, so B's z is the height.
      if (std::abs(p_W.x() - 1.2) < 0.4 - 0.005 && std::abs(p_W.y() - 0.3) < 0.7 - 0.005) {
        worst = std::max(worst, std::abs(cloud.At(u, v).z() - 0.75));
      }
      EXPECT_LT((p_W - frame.rgbd.camera.BackProject(u, v, frame.rgbd.depth.At(u, v))).norm(), 1e-5);
      ++on_table;
    }
  }
  EXPECT_GT(on_table, 10000);
  EXPECT_LT(worst, 0.001);
}

TEST(MakeCloudTest, MaskedAndFarPixelsAreInvalidButKeepTheirPoints) {
  const TableFrame frame = ShootTable();
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  mask(cv::Rect(300, 200, 40, 40)).setTo(255);
  const OrganizedCloud cloud = MakeCloud(frame.rgbd.depth, frame.rgbd.camera, frame.X_WB, 1.2, mask);
  EXPECT_FALSE(cloud.Valid(320, 220));
  EXPECT_GT(cloud.depth[cloud.Index(320, 220)], 0.0f);
  int far = 0;
  for (std::size_t i = 0; i < cloud.depth.size(); ++i) {
    if (cloud.depth[i] > 1.2f) {
      EXPECT_FALSE(cloud.valid[i]);
      ++far;
    }
    if (cloud.depth[i] == 0.0f) {
      EXPECT_FALSE(cloud.valid[i]);
    }
  }
  EXPECT_GT(far, 1000);
}

TEST(MakeCloudTest, InconsistentInputsAreRejectedWithTheSizes) {
  render::DepthImage depth{8, 6, std::vector<float>(48, 1.0f)};
  render::CameraView camera;
  camera.intrinsics = render::CameraIntrinsics::FromFovy(45, 8, 6);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  auto message = [&](const render::DepthImage& d, const render::CameraView& c,
                     const cv::Mat& mask) -> std::string {
    try {
      MakeCloud(d, c, I, 3.0, mask);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "no exception";
  };
  EXPECT_EQ(message(depth, camera, {}), "no exception");
  render::CameraView other = camera;
  other.intrinsics = render::CameraIntrinsics::FromFovy(45, 16, 12);
  EXPECT_EQ(message(depth, other, {}), "camera intrinsics are for 16x12 but the depth image is 8x6");
  render::DepthImage short_depth{8, 6, std::vector<float>(40, 1.0f)};
  EXPECT_EQ(message(short_depth, camera, {}), "depth image 8x6 holds 40 values");
  EXPECT_EQ(message(depth, camera, cv::Mat::zeros(6, 7, CV_8UC1)),
            "ignore mask must be CV_8UC1 8x6, got type 0 7x6");
  render::CameraView flat = camera;
  flat.intrinsics.fx = 0;
  EXPECT_EQ(message(depth, flat, {}),
            "focal lengths must be positive, got fx 0 fy " + fmt::format("{}", camera.intrinsics.fy));
}

}  // namespace
}  // namespace roboflow::perception::testing
