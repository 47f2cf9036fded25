#include "roboflow/perception/perception.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/perception/matching.h"
#include "roboflow/render/offscreen_renderer.h"
#include "scene.h"

namespace roboflow::perception::testing {
namespace {

using ::testing::HasSubstr;

Scene TabletopScene() {
  Scene scene;
  scene.base = {0.2, 0.1, -0.2};
  const double c = std::cos(-0.2), s = std::sin(-0.2);
  auto at = [&](double x, double y) { return Eigen::Vector2d(0.2 + c * x - s * y, 0.1 + s * x + c * y); };
  scene.table.xy_W = at(1.1, 0.0);
  scene.objects.push_back(
      {ObjectKind::kBlock, "block", {0.05, 0.05, 0.05}, at(0.85, 0.15), 0.3, 0.0, "0.8 0.1 0.1 1"});
  scene.objects.push_back(
      {ObjectKind::kOpenBox, "bin", {0.22, 0.30, 0.12}, at(1.0, -0.2), -0.2, 0.0, "0.1 0.2 0.85 1"});
  SceneMarker marker;
  marker.id = 7;
  marker.side = 0.06;
  marker.X_WM.translation() << at(0.8, -0.02), 0.751;
  marker.X_WM.linear() = Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  scene.markers.push_back(marker);
  return scene;
}

struct Shot {
  Loaded loaded;
  Eigen::Isometry3d X_WB;
  render::RgbdFrame rgbd;
};

Shot Take(const Scene& scene, const Eigen::Vector3d& p_BTarget) {
  Shot shot{Load(scene), Eigen::Isometry3d::Identity(), {}};
  shot.X_WB = BasePose(*shot.loaded.model, *shot.loaded.data);
  AimHead(*shot.loaded.model, *shot.loaded.data, shot.X_WB * p_BTarget);
  render::OffscreenRenderer renderer(*shot.loaded.model);
  shot.rgbd = renderer.Render(*shot.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  return shot;
}

PerceptionParams Params() {
  PerceptionParams params;
  params.markers.side_by_id[7] = 0.06;
  return params;
}

TEST(PerceiveTest, OneFrameGivesTheTableTheObjectsAndTheMarkerInTheBaseFrame) {
  const Shot shot = Take(TabletopScene(), {0.95, 0.0, 0.75});
  const Perception perception = Perceive(shot.rgbd, shot.X_WB, Params());
  ASSERT_EQ(perception.status, PerceptionStatus::kOk) << perception.message;
  EXPECT_STREQ(ToString(perception.status), "ok");
  ASSERT_TRUE(perception.surface.has_value());
  EXPECT_NEAR(perception.surface->height, 0.75, 0.002);
  ASSERT_EQ(perception.objects.size(), 2u);
  // Nearest first: the block, then the bin.
  EXPECT_NEAR(perception.objects[0].X_BL.translation().x(), 0.85, 0.015);
  EXPECT_NEAR(perception.objects[0].X_BL.translation().y(), 0.15, 0.015);
  EXPECT_TRUE(perception.objects[0].symmetric);
  EXPECT_GT(perception.objects[0].mean_rgb[0], 2 * perception.objects[0].mean_rgb[1]);
  EXPECT_NEAR(perception.objects[1].dims[1], 0.30, 0.015);
  EXPECT_GT(perception.objects[1].mean_rgb[2], 2 * perception.objects[1].mean_rgb[0]);
  ASSERT_EQ(perception.markers.size(), 1u);
  EXPECT_EQ(perception.markers[0].id, 7);
  EXPECT_LT((perception.markers[0].X_BM.translation() - Eigen::Vector3d(0.8, -0.02, 0.751)).norm(), 0.01);
  // Labels point at the objects.
  ASSERT_EQ(perception.object_labels.size(), 640u * 480u);
  std::vector<int> pixels(2, 0);
  for (int label : perception.object_labels) {
    if (label >= 0) ++pixels[static_cast<std::size_t>(label)];
  }
  EXPECT_EQ(pixels[0], perception.objects[0].pixel_count);
  EXPECT_EQ(pixels[1], perception.objects[1].pixel_count);

  // The action's landmarks match them.
  const auto assignment = MatchLandmarks({{"block", ObjectDims{{0.05, 0.05, 0.05}}},
                                          {"box", ObjectDims{{0.30, 0.22, 0.12}}},
                                          {"handle", MarkerId{7}}},
                                         perception.objects, perception.markers);
  ASSERT_EQ(assignment.status, MatchStatus::kMatched);
  EXPECT_EQ(assignment.matches[0].index, 0);
  EXPECT_EQ(assignment.matches[1].index, 1);
  EXPECT_EQ(assignment.matches[2].index, 0);
  EXPECT_LT(assignment.total_dissimilarity, 0.02);
}

// A low side table beside the table: the table is the support surface
// (bigger in view), the side table a further support, and each block is
// reported on its own support with its height; without further supports
// the side table's block is not seen, the rest is the same.
TEST(PerceiveTest, ObjectsOnALowerSideTableAreOnAFurtherSupport) {
  Scene scene;
  scene.table.xy_W = {1.25, 0.25};
  scene.table.size = {0.7, 0.9, 0.75};
  scene.extra_worldbody =
      R"(<body name="side_table" pos="0.95 -0.45 0"><geom type="box" size="0.25 0.25 0.225" pos="0 0 0.225"
           rgba="0.45 0.45 0.5 1"/></body>)";
  scene.objects.push_back(
      {ObjectKind::kBlock, "on_table", {0.05, 0.05, 0.05}, {1.05, 0.2}, 0.3, 0.0, "0.8 0.1 0.1 1"});
  scene.objects.push_back(
      {ObjectKind::kBlock, "on_side", {0.04, 0.08, 0.06}, {0.95, -0.42}, -0.4, 0.45, "0.1 0.7 0.15 1"});
  const Shot shot = Take(scene, {1.0, -0.1, 0.6});
  const Perception perception = Perceive(shot.rgbd, shot.X_WB, Params());
  ASSERT_EQ(perception.status, PerceptionStatus::kOk) << perception.message;
  EXPECT_NEAR(perception.surface->height, 0.75, 0.002);
  ASSERT_EQ(perception.supports.size(), 2u);
  EXPECT_NEAR(perception.supports[1].height, 0.45, 0.002);
  ASSERT_EQ(perception.objects.size(), 2u);
  const PerceivedObject &on_table = perception.objects[0], &on_side = perception.objects[1];
  EXPECT_EQ(on_table.support, 0);
  EXPECT_NEAR(on_table.support_height, 0.75, 0.002);
  EXPECT_LT((on_table.X_BL.translation() - Eigen::Vector3d(1.05, 0.2, 0.775)).norm(), 0.015);
  EXPECT_EQ(on_side.support, 1);
  EXPECT_NEAR(on_side.support_height, 0.45, 0.002);
  EXPECT_LT((on_side.X_BL.translation() - Eigen::Vector3d(0.95, -0.42, 0.48)).norm(), 0.015);
  EXPECT_NEAR(on_side.dims[0], 0.04, 0.015);
  EXPECT_NEAR(on_side.dims[1], 0.08, 0.015);
  EXPECT_NEAR(on_side.dims[2], 0.06, 0.015);
  EXPECT_TRUE(on_side.complete());
  // Labels: each object's own pixels.
  int side_pixels = 0;
  for (int label : perception.object_labels) side_pixels += label == 1 ? 1 : 0;
  EXPECT_EQ(side_pixels, on_side.pixel_count);

  PerceptionParams only_surface = Params();
  only_surface.further_supports = false;
  const Perception before = Perceive(shot.rgbd, shot.X_WB, only_surface);
  ASSERT_EQ(before.objects.size(), 1u);
  EXPECT_EQ(before.objects[0].dims, on_table.dims);
  EXPECT_EQ(before.supports.size(), 1u);
}

TEST(PerceiveTest, SameFrameSameResultBitForBit) {
  const Shot shot = Take(TabletopScene(), {0.95, 0.0, 0.75});
  const Perception a = Perceive(shot.rgbd, shot.X_WB, Params());
  const Perception b = Perceive(shot.rgbd, shot.X_WB, Params());
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].dims, b.objects[i].dims);
    EXPECT_EQ(a.objects[i].X_BL.matrix(), b.objects[i].X_BL.matrix());
  }
  ASSERT_EQ(a.markers.size(), b.markers.size());
  EXPECT_EQ(a.markers[0].X_BM.matrix(), b.markers[0].X_BM.matrix());
  EXPECT_EQ(a.object_labels, b.object_labels);
}

// Everything two perceptions give, compared exactly.
void ExpectSamePerception(const Perception& a, const Perception& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.surface.has_value(), b.surface.has_value());
  if (a.surface) {
    EXPECT_EQ(a.surface->normal_B, b.surface->normal_B);
    EXPECT_EQ(a.surface->offset, b.surface->offset);
    EXPECT_EQ(a.surface->height, b.surface->height);
    EXPECT_EQ(a.surface->inlier_samples, b.surface->inlier_samples);
    EXPECT_EQ(a.surface->hull_B, b.surface->hull_B);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const PerceivedObject& x = a.objects[i];
    const PerceivedObject& y = b.objects[i];
    EXPECT_EQ(x.dims, y.dims) << i;
    EXPECT_EQ(x.X_BL.matrix(), y.X_BL.matrix()) << i;
    EXPECT_EQ(x.symmetric, y.symmetric) << i;
    EXPECT_EQ(x.mean_rgb, y.mean_rgb) << i;
    EXPECT_EQ(x.pixel_count, y.pixel_count) << i;
    EXPECT_EQ(x.image_box, y.image_box) << i;
    EXPECT_EQ(x.cut_by_border, y.cut_by_border) << i;
    EXPECT_EQ(x.occluded, y.occluded) << i;
    EXPECT_EQ(x.occluded_fraction, y.occluded_fraction) << i;
    EXPECT_EQ(x.on_support, y.on_support) << i;
  }
  ASSERT_EQ(a.markers.size(), b.markers.size());
  for (std::size_t i = 0; i < a.markers.size(); ++i) {
    EXPECT_EQ(a.markers[i].id, b.markers[i].id);
    EXPECT_EQ(a.markers[i].X_BM.matrix(), b.markers[i].X_BM.matrix());
    EXPECT_EQ(a.markers[i].corners_px, b.markers[i].corners_px);
    EXPECT_EQ(a.markers[i].distance, b.markers[i].distance);
  }
  EXPECT_EQ(a.object_labels, b.object_labels);
}

// A Perceiver keeps its cloud and segmentation buffers from one frame to the
// next; what it perceived before must not show in what it perceives now.
// Earlier frames of another size, of another view (no table: the early
// return), and masked ones, then the frame: the result of a fresh one-off.
TEST(PerceiveTest, PerceiverBuffersKeptBetweenFramesDoNotChangeResults) {
  Shot shot = Take(TabletopScene(), {0.95, 0.0, 0.75});
  const Perception fresh = Perceive(shot.rgbd, shot.X_WB, Params());
  ASSERT_EQ(fresh.status, PerceptionStatus::kOk);
  ASSERT_EQ(fresh.objects.size(), 2u);

  render::OffscreenRenderer renderer(*shot.loaded.model);
  const render::CameraSpec head = render::NamedCamera{"head_camera"};
  const render::RgbdFrame small = renderer.Render(*shot.loaded.data, head, {320, 240});
  // The table and objects elsewhere in the image, then no table at all.
  AimHead(*shot.loaded.model, *shot.loaded.data, shot.X_WB * Eigen::Vector3d(0.8, 0.3, 0.6));
  const render::RgbdFrame shifted = renderer.Render(*shot.loaded.data, head, {640, 480});
  AimHead(*shot.loaded.model, *shot.loaded.data, shot.X_WB * Eigen::Vector3d(0.3, 1.5, 0.0));
  const render::RgbdFrame away = renderer.Render(*shot.loaded.data, head, {640, 480});
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  mask(cv::Rect(200, 100, 240, 300)).setTo(255);

  Perceiver perceiver(Params());
  EXPECT_EQ(perceiver.Perceive(small, shot.X_WB).status, PerceptionStatus::kOk);
  const Perception elsewhere = perceiver.Perceive(shifted, shot.X_WB);
  EXPECT_EQ(elsewhere.status, PerceptionStatus::kOk);
  EXPECT_NE(elsewhere.object_labels, fresh.object_labels);
  perceiver.Perceive(shot.rgbd, shot.X_WB, mask);
  EXPECT_EQ(perceiver.Perceive(away, shot.X_WB).status, PerceptionStatus::kNoSupportSurface);
  ExpectSamePerception(perceiver.Perceive(shot.rgbd, shot.X_WB), fresh);
  ExpectSamePerception(perceiver.Perceive(shot.rgbd, shot.X_WB), fresh);
}

TEST(PerceiveTest, LookingAwayFromTheTableFindsNoSupportButStillSeesMarkers) {
  Scene scene = TabletopScene();
  // A marker on the floor to the robot's left, the head turned to it.
  SceneMarker floor_marker;
  floor_marker.id = 3;
  floor_marker.side = 0.12;
  floor_marker.X_WM.translation() = Eigen::Vector3d(0.0, 1.3, 0.001);
  scene.markers.push_back(floor_marker);
  PerceptionParams params = Params();
  params.markers.side_by_id[3] = 0.12;
  Shot shot{Load(scene), Eigen::Isometry3d::Identity(), {}};
  shot.X_WB = BasePose(*shot.loaded.model, *shot.loaded.data);
  AimHead(*shot.loaded.model, *shot.loaded.data, {0.0, 1.3, 0.0});
  render::OffscreenRenderer renderer(*shot.loaded.model);
  shot.rgbd = renderer.Render(*shot.loaded.data, render::NamedCamera{"head_camera"}, {640, 480});
  const Perception perception = Perceive(shot.rgbd, shot.X_WB, params);
  EXPECT_EQ(perception.status, PerceptionStatus::kNoSupportSurface);
  EXPECT_THAT(perception.message,
              HasSubstr("no horizontal surface at least 0.15 m above the floor is in view"));
  EXPECT_TRUE(perception.objects.empty());
  ASSERT_EQ(perception.markers.size(), 1u);
  EXPECT_EQ(perception.markers[0].id, 3);
  const auto assignment = MatchLandmarks({{"block", ObjectDims{{0.05, 0.05, 0.05}}}}, perception.objects, {});
  EXPECT_EQ(assignment.status, MatchStatus::kNotFound);
}

TEST(PerceiveTest, MaskedPixelsAreNotPerceived) {
  const Shot shot = Take(TabletopScene(), {0.95, 0.0, 0.75});
  const Perception all = Perceive(shot.rgbd, shot.X_WB, Params());
  ASSERT_EQ(all.objects.size(), 2u);
  // Mask the block's pixels, as a self-filter would mask the robot's hand.
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8UC1);
  for (int i = 0; i < 640 * 480; ++i) {
    if (all.object_labels[static_cast<std::size_t>(i)] == 0) mask.at<std::uint8_t>(i / 640, i % 640) = 255;
  }
  const Perception masked = Perceive(shot.rgbd, shot.X_WB, Params(), mask);
  ASSERT_EQ(masked.objects.size(), 1u);
  EXPECT_EQ(masked.objects[0].dims, all.objects[1].dims);
}

TEST(PerceiveTest, InconsistentFramesAndRenderErrorsAreStatusesWithMessages) {
  const Shot shot = Take(TabletopScene(), {0.95, 0.0, 0.75});
  render::RgbdFrame bad = shot.rgbd;
  bad.rgb.width = 320;
  const Perception invalid = Perceive(bad, shot.X_WB);
  EXPECT_EQ(invalid.status, PerceptionStatus::kInvalidInput);
  EXPECT_EQ(invalid.message, "colour image 320x480 and depth image 640x480 differ in size");
  EXPECT_TRUE(invalid.objects.empty());

  const Perception bad_mask = Perceive(shot.rgbd, shot.X_WB, {}, cv::Mat::zeros(10, 10, CV_8UC1));
  EXPECT_EQ(bad_mask.status, PerceptionStatus::kInvalidInput);
  EXPECT_EQ(bad_mask.message, "ignore mask must be CV_8UC1 640x480, got type 0 10x10");

  render::OffscreenRenderer renderer(*shot.loaded.model);
  const Perception failed =
      PerceiveFrom(renderer, *shot.loaded.data, render::NamedCamera{"no_such_camera"}, {640, 480}, shot.X_WB);
  EXPECT_EQ(failed.status, PerceptionStatus::kRenderFailed);
  EXPECT_THAT(failed.message, HasSubstr("unknown camera \"no_such_camera\""));
  EXPECT_STREQ(ToString(failed.status), "render_failed");

  const Perception rendered = PerceiveFrom(renderer, *shot.loaded.data, render::NamedCamera{"head_camera"},
                                           {640, 480}, shot.X_WB, Params());
  EXPECT_EQ(rendered.status, PerceptionStatus::kOk);
  EXPECT_EQ(rendered.objects.size(), 2u);
}

}  // namespace
}  // namespace roboflow::perception::testing
