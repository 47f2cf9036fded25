#include "roboflow/render/offscreen_renderer.h"

#include <cmath>
#include <cstring>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/test_support/data_bytes.h"

namespace roboflow::render {
namespace {

using ::testing::HasSubstr;

// A floor, three coloured boxes and a camera at the origin, 0.1 m up,
// looking along +x. The red box's front face (x = 0.9) sits on the optical
// axis; the blue one floats above it. The offscreen buffer starts at 320x240
// so that 640x480 renders exercise buffer growth.
constexpr const char* kSceneXml = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="320" offheight="240"/>
  </visual>
  <worldbody>
    <light pos="0.5 -0.5 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="red" type="box" pos="1 0 0.1" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    <geom name="green" type="box" pos="1 0.45 0.1" size="0.1 0.1 0.1" rgba="0.1 0.9 0.1 1"/>
    <geom name="blue" type="box" pos="1.2 0 0.6" size="0.05 0.05 0.05" rgba="0.1 0.1 0.9 1"/>
    <camera name="front" pos="0 0 0.1" xyaxes="0 -1 0 0 0 1" fovy="60"/>
  </worldbody>
</mujoco>
)";

class OffscreenRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = core::LoadModelFromXml(kSceneXml);
    data_ = core::MakeData(model_.get());
    mj_forward(model_.get(), data_.get());
  }

  int GeomId(const char* name) const { return mj_name2id(model_.get(), mjOBJ_GEOM, name); }

  core::ModelPtr model_;
  core::DataPtr data_;
};

// The colour at a pixel is dominated by `channel` (0 = R, 1 = G, 2 = B).
void ExpectDominantChannel(const RgbImage& image, int u, int v, int channel) {
  const auto rgb = image.At(u, v);
  for (int other = 0; other < 3; ++other) {
    if (other == channel) continue;
    EXPECT_GT(static_cast<int>(rgb[static_cast<std::size_t>(channel)]),
              static_cast<int>(rgb[static_cast<std::size_t>(other)]) + 80)
        << "pixel (" << u << ", " << v << ") is (" << int(rgb[0]) << ", " << int(rgb[1]) << ", "
        << int(rgb[2]) << ")";
  }
}

TEST_F(OffscreenRendererTest, BoxOnTheOpticalAxisHasItsColourAndMetricDepth) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame = renderer.Render(*data_, NamedCamera{"front"}, {640, 480});
  ASSERT_EQ(frame.rgb.width, 640);
  ASSERT_EQ(frame.rgb.height, 480);
  ASSERT_EQ(frame.rgb.pixels.size(), 640u * 480u * 3u);
  ASSERT_EQ(frame.depth.metres.size(), 640u * 480u);

  // Project the centre of the red box's front face with the returned camera.
  const auto uvz = frame.camera.Project(Eigen::Vector3d(0.9, 0.0, 0.1));
  ASSERT_TRUE(uvz.has_value());
  EXPECT_NEAR(uvz->x(), 319.5, 1e-3);
  EXPECT_NEAR(uvz->y(), 239.5, 1e-3);
  EXPECT_NEAR(uvz->z(), 0.9, 1e-6);
  const int u = 320;
  const int v = 240;
  ExpectDominantChannel(frame.rgb, u, v, 0);
  EXPECT_NEAR(frame.depth.At(u, v), 0.9, 0.002);
}

TEST_F(OffscreenRendererTest, DepthIsAlongTheOpticalAxisAcrossTheFace) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame = renderer.Render(*data_, NamedCamera{"front"}, {640, 480});
  // Every pixel of the flat front face is 0.9 m away along the axis, though
  // farther along its ray.
  const auto corner = frame.camera.Project(Eigen::Vector3d(0.9, -0.09, 0.19));
  ASSERT_TRUE(corner.has_value());
  const int u = static_cast<int>(std::lround(corner->x()));
  const int v = static_cast<int>(std::lround(corner->y()));
  ExpectDominantChannel(frame.rgb, u, v, 0);
  EXPECT_NEAR(frame.depth.At(u, v), 0.9, 0.002);
}

TEST_F(OffscreenRendererTest, BackProjectedPixelsLandOnTheSurfaces) {
  OffscreenRenderer renderer(*model_);
  // An oblique view from above and to the side, so that rotation, intrinsics
  // and depth all enter the back-projection.
  const RgbdFrame frame =
      renderer.Render(*data_, LookAtCamera{{0.3, -0.8, 1.1}, {1.0, 0.1, 0.1}, 50.0}, {640, 480});
  int red_top_pixels = 0;
  int floor_pixels = 0;
  for (int v = 0; v < 480; v += 7) {
    for (int u = 0; u < 640; u += 7) {
      if (!frame.depth.HasSurface(u, v)) continue;
      const Eigen::Vector3d p_W = frame.camera.BackProject(u, v, frame.depth.At(u, v));
      const auto rgb = frame.rgb.At(u, v);
      const bool reddish = rgb[0] > rgb[1] + 80 && rgb[0] > rgb[2] + 80;
      // The red box's top face: z = 0.2 over |x - 1| < 0.1, |y| < 0.1. Stay
      // clear of its edges, where a pixel may see a side face.
      if (std::abs(p_W.x() - 1.0) < 0.08 && std::abs(p_W.y()) < 0.08 && p_W.z() > 0.15) {
        EXPECT_TRUE(reddish);
        EXPECT_NEAR(p_W.z(), 0.2, 0.003) << "pixel (" << u << ", " << v << ")";
        ++red_top_pixels;
      }
      // Floor far from every box: z = 0.
      if (p_W.z() < 0.05 && (p_W - Eigen::Vector3d(1.0, 0.2, 0.0)).norm() > 0.5) {
        EXPECT_NEAR(p_W.z(), 0.0, 0.003) << "pixel (" << u << ", " << v << ")";
        ++floor_pixels;
      }
    }
  }
  EXPECT_GT(red_top_pixels, 10);
  EXPECT_GT(floor_pixels, 100);
}

TEST_F(OffscreenRendererTest, BackProjectedFacePixelLandsOnTheFace) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame = renderer.Render(*data_, NamedCamera{"front"}, {320, 240});
  const Eigen::Vector3d p_W = frame.camera.BackProject(170, 100, frame.depth.At(170, 100));
  EXPECT_NEAR(p_W.x(), 0.9, 0.003);
  EXPECT_LT(std::abs(p_W.y()), 0.1);
  EXPECT_GT(p_W.z(), 0.0);
  EXPECT_LT(p_W.z(), 0.2);
}

TEST_F(OffscreenRendererTest, TopRowComesFirst) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame = renderer.Render(*data_, NamedCamera{"front"}, {640, 480});
  const auto uvz = frame.camera.Project(Eigen::Vector3d(1.15, 0.0, 0.6));
  ASSERT_TRUE(uvz.has_value());
  const int u = static_cast<int>(std::lround(uvz->x()));
  const int v = static_cast<int>(std::lround(uvz->y()));
  EXPECT_LT(v, 240) << "the box above the optical axis must be in the upper half";
  ExpectDominantChannel(frame.rgb, u, v, 2);
  // And the mirrored row shows no blue box.
  const auto below = frame.rgb.At(u, 479 - v);
  EXPECT_FALSE(below[2] > below[0] + 80 && below[2] > below[1] + 80);
  // The green box (+y, i.e. to the camera's left) is in the left half.
  const auto green = frame.camera.Project(Eigen::Vector3d(0.9, 0.45, 0.1));
  ASSERT_TRUE(green.has_value());
  EXPECT_LT(green->x(), 320.0);
  ExpectDominantChannel(frame.rgb, static_cast<int>(std::lround(green->x())),
                        static_cast<int>(std::lround(green->y())), 1);
}

TEST_F(OffscreenRendererTest, LookAtCameraSitsAtItsEyeAndLooksAtItsTarget) {
  OffscreenRenderer renderer(*model_);
  const Eigen::Vector3d p_WEye(1.0, -1.5, 1.2);
  const Eigen::Vector3d p_WTarget(1.0, 0.0, 0.1);
  const RgbdFrame frame = renderer.Render(*data_, LookAtCamera{p_WEye, p_WTarget, 45.0}, {320, 240});
  EXPECT_LT((frame.camera.X_WC.translation() - p_WEye).norm(), 1e-5);
  const Eigen::Vector3d forward_W = -frame.camera.X_WC.linear().col(2);
  EXPECT_LT((forward_W - (p_WTarget - p_WEye).normalized()).norm(), 1e-5);
  // The horizon stays level: the camera's x axis is horizontal.
  EXPECT_NEAR(frame.camera.X_WC.linear().col(0).z(), 0.0, 1e-6);
  EXPECT_NEAR(frame.camera.intrinsics.fovy_deg(), 45.0, 1e-9);
  // The target is the red box's centre: the image centre shows the red box.
  ExpectDominantChannel(frame.rgb, 160, 120, 0);
  const Eigen::Vector3d p_WCentre = frame.camera.BackProject(159.5, 119.5, frame.depth.At(160, 120));
  // The ray to the target enters the box through its top or front face.
  EXPECT_LT((p_WCentre - p_WTarget).norm(), 0.2);
  EXPECT_TRUE(std::abs(p_WCentre.z() - 0.2) < 0.003 || std::abs(p_WCentre.y() + 0.1) < 0.003);
}

TEST_F(OffscreenRendererTest, LookAtStraightDownWorks) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame =
      renderer.Render(*data_, LookAtCamera{{1.0, 0.0, 1.2}, {1.0, 0.0, 0.0}, 45.0}, {320, 240});
  ExpectDominantChannel(frame.rgb, 160, 120, 0);
  EXPECT_NEAR(frame.depth.At(160, 120), 1.0, 0.002);
}

TEST_F(OffscreenRendererTest, DefaultFreeCameraRendersTheScene) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame frame = renderer.Render(*data_, DefaultFreeCamera{}, {320, 240});
  EXPECT_NEAR(frame.camera.intrinsics.fovy_deg(), model_->vis.global.fovy, 1e-4);
  const Eigen::Vector3d p_WCentre(model_->stat.center[0], model_->stat.center[1], model_->stat.center[2]);
  const Eigen::Vector3d forward_W = -frame.camera.X_WC.linear().col(2);
  const Eigen::Vector3d p_CentreFromCamera = p_WCentre - frame.camera.X_WC.translation();
  EXPECT_NEAR(p_CentreFromCamera.normalized().dot(forward_W), 1.0, 1e-5);
  int surface_pixels = 0;
  for (float z : frame.depth.metres) surface_pixels += z != DepthImage::kNoSurface;
  EXPECT_GT(surface_pixels, 320 * 240 / 4);
}

TEST_F(OffscreenRendererTest, BothResolutionsRenderTheSameView) {
  OffscreenRenderer renderer(*model_);
  EXPECT_EQ(renderer.buffer_size().width, 320);
  EXPECT_EQ(renderer.buffer_size().height, 240);
  const RgbdFrame small = renderer.Render(*data_, NamedCamera{"front"}, {320, 240});
  const RgbdFrame large = renderer.Render(*data_, NamedCamera{"front"}, {640, 480});
  EXPECT_EQ(renderer.buffer_size().width, 640);
  EXPECT_EQ(renderer.buffer_size().height, 480);
  const RgbdFrame small_again = renderer.Render(*data_, NamedCamera{"front"}, {320, 240});
  EXPECT_EQ(small.rgb.pixels, small_again.rgb.pixels) << "a larger buffer must not change smaller renders";
  EXPECT_NEAR(small.camera.intrinsics.fy * 2.0, large.camera.intrinsics.fy, 1e-9);
  ExpectDominantChannel(small.rgb, 160, 120, 0);
  ExpectDominantChannel(large.rgb, 320, 240, 0);
  EXPECT_NEAR(small.depth.At(160, 120), 0.9, 0.002);
  EXPECT_NEAR(large.depth.At(320, 240), 0.9, 0.002);
  // A non-4:3 size keeps square pixels.
  const RgbdFrame wide = renderer.Render(*data_, NamedCamera{"front"}, {800, 200});
  EXPECT_EQ(wide.rgb.width, 800);
  EXPECT_DOUBLE_EQ(wide.camera.intrinsics.fx, wide.camera.intrinsics.fy);
  const auto uvz = wide.camera.Project(Eigen::Vector3d(0.9, 0.45, 0.1));
  ASSERT_TRUE(uvz.has_value());
  ExpectDominantChannel(wide.rgb, static_cast<int>(std::lround(uvz->x())),
                        static_cast<int>(std::lround(uvz->y())), 1);
}

TEST_F(OffscreenRendererTest, RenderingTwiceGivesIdenticalBytes) {
  OffscreenRenderer renderer(*model_);
  const RgbdFrame first = renderer.Render(*data_, NamedCamera{"front"}, {320, 240});
  const RgbdFrame second = renderer.Render(*data_, NamedCamera{"front"}, {320, 240});
  EXPECT_EQ(first.rgb.pixels, second.rgb.pixels);
  ASSERT_EQ(first.depth.metres.size(), second.depth.metres.size());
  EXPECT_EQ(std::memcmp(first.depth.metres.data(), second.depth.metres.data(),
                        first.depth.metres.size() * sizeof(float)),
            0);
  // A second renderer of the same model draws the same bytes.
  OffscreenRenderer other(*model_);
  EXPECT_EQ(other.Render(*data_, NamedCamera{"front"}, {320, 240}).rgb.pixels, first.rgb.pixels);
  EXPECT_EQ(renderer.RenderRgb(*data_, NamedCamera{"front"}, {320, 240}).pixels, first.rgb.pixels);
}

TEST_F(OffscreenRendererTest, UnknownCameraNameIsAClearError) {
  OffscreenRenderer renderer(*model_);
  try {
    renderer.Render(*data_, NamedCamera{"head_camera"}, {320, 240});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "unknown camera \"head_camera\"; the model's cameras are: \"front\"");
  }
}

TEST_F(OffscreenRendererTest, ZeroOrHugeSizeIsAClearError) {
  OffscreenRenderer renderer(*model_);
  try {
    renderer.Render(*data_, NamedCamera{"front"}, {0, 240});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "image size must be positive in both dimensions, got 0x240");
  }
  try {
    renderer.RenderRgb(*data_, NamedCamera{"front"}, {320, -1});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "image size must be positive in both dimensions, got 320x-1");
  }
  try {
    renderer.Render(*data_, NamedCamera{"front"}, {1'000'000, 10});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("image size 1000000x10 exceeds the GL limit of"));
  }
  // The renderer still works afterwards.
  ExpectDominantChannel(renderer.RenderRgb(*data_, NamedCamera{"front"}, {320, 240}), 160, 120, 0);
}

TEST_F(OffscreenRendererTest, BadLookAtCameraIsAClearError) {
  OffscreenRenderer renderer(*model_);
  try {
    renderer.Render(*data_, LookAtCamera{{1, 2, 3}, {1, 2, 3}, 45.0}, {320, 240});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(),
                 "look-at camera: eye and target are the same point; the view direction is undefined");
  }
  try {
    renderer.Render(*data_, LookAtCamera{{0, 0, 1}, {1, 0, 0}, 180.0}, {320, 240});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "look-at camera: fovy must be in (0, 180) degrees, got 180");
  }
}

TEST_F(OffscreenRendererTest, SettingsTheContextCannotHaveAreAClearError) {
  RenderSettings settings;
  settings.shadow_map_size = 0;
  try {
    OffscreenRenderer renderer(*model_, settings);
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "shadow_map_size must be positive, got 0");
  }
  settings = RenderSettings{};
  settings.multisamples = 4096;
  try {
    OffscreenRenderer renderer(*model_, settings);
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("multisamples 4096 exceeds the GL context's maximum of "));
  }
  settings.multisamples = -1;
  try {
    OffscreenRenderer renderer(*model_, settings);
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(), "multisamples must be >= 0, got -1");
  }
}

TEST_F(OffscreenRendererTest, SegmentationNamesTheModelGeoms) {
  OffscreenRenderer renderer(*model_);
  const SegmentationImage segmentation =
      renderer.RenderSegmentation(*data_, NamedCamera{"front"}, {320, 240});
  ASSERT_EQ(segmentation.geom_ids.size(), 320u * 240u);
  const CameraView view = renderer.View(*data_, NamedCamera{"front"}, {320, 240});
  auto id_at = [&](const Eigen::Vector3d& p_W) {
    const auto uvz = view.Project(p_W);
    return segmentation.At(static_cast<int>(std::lround(uvz->x())), static_cast<int>(std::lround(uvz->y())));
  };
  EXPECT_EQ(id_at({0.9, 0.0, 0.1}), GeomId("red"));
  EXPECT_EQ(id_at({0.9, 0.45, 0.1}), GeomId("green"));
  EXPECT_EQ(id_at({1.15, 0.0, 0.6}), GeomId("blue"));
  EXPECT_EQ(id_at({2.0, -1.0, 0.0}), GeomId("floor"));
  EXPECT_EQ(segmentation.At(160, 0), SegmentationImage::kNoGeom) << "the sky is no geom";
  // The colour render after a segmentation render is unaffected.
  ExpectDominantChannel(renderer.RenderRgb(*data_, NamedCamera{"front"}, {320, 240}), 160, 120, 0);
}

TEST_F(OffscreenRendererTest, SegmentationRefusesMultisampling) {
  OffscreenRenderer renderer(*model_, RenderPreset::kReport);
  try {
    renderer.RenderSegmentation(*data_, NamedCamera{"front"}, {320, 240});
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(),
                 "segmentation needs a renderer without multisampling (this one has 4 samples, which blend "
                 "the id colours of neighbouring geoms); use the perception preset");
  }
}

TEST_F(OffscreenRendererTest, ReportPresetRendersTheSameGeometry) {
  OffscreenRenderer report(*model_, RenderPreset::kReport);
  EXPECT_EQ(report.settings().multisamples, 4);
  EXPECT_TRUE(report.settings().shadows);
  const RgbdFrame frame = report.Render(*data_, NamedCamera{"front"}, {320, 240});
  ExpectDominantChannel(frame.rgb, 160, 120, 0);
  EXPECT_NEAR(frame.depth.At(160, 120), 0.9, 0.002);
  EXPECT_EQ(report.Render(*data_, NamedCamera{"front"}, {320, 240}).rgb.pixels, frame.rgb.pixels);
}

TEST_F(OffscreenRendererTest, FollowsTheSimulationState) {
  // A free box that falls onto the floor: the renderer draws data's pose.
  const char* xml = R"(
<mujoco>
  <worldbody>
    <geom type="plane" size="2 2 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="box" pos="1 0 0.5">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    </body>
    <camera name="front" pos="0 0 0.1" xyaxes="0 -1 0 0 0 1"/>
  </worldbody>
</mujoco>)";
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(*model);
  const CameraView view = renderer.View(*data, NamedCamera{"front"}, {320, 240});
  const auto uvz = view.Project({0.9, 0.0, 0.1});
  const int u = static_cast<int>(std::lround(uvz->x()));
  const int v = static_cast<int>(std::lround(uvz->y()));
  const auto before = renderer.RenderRgb(*data, NamedCamera{"front"}, {320, 240}).At(u, v);
  EXPECT_FALSE(before[0] > before[1] + 80) << "the box is still up in the air";
  for (int i = 0; i < 1000; ++i) mj_step(model.get(), data.get());
  ExpectDominantChannel(renderer.RenderRgb(*data, NamedCamera{"front"}, {320, 240}), u, v, 0);
}

TEST_F(OffscreenRendererTest, CameraOnAMovingBodyFollowsIt) {
  // A pan joint carrying the camera, as the robot's head carries head_camera.
  const char* xml = R"(
<mujoco>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom type="box" pos="1 0 0.5" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    <geom type="box" pos="0 1 0.5" size="0.1 0.1 0.1" rgba="0.1 0.9 0.1 1"/>
    <body name="head" pos="0 0 0.5">
      <joint name="pan" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.01" group="3"/>
      <camera name="eye" pos="0 0 0" xyaxes="0 -1 0 0 0 1"/>
    </body>
  </worldbody>
</mujoco>)";
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(*model);
  RgbdFrame frame = renderer.Render(*data, NamedCamera{"eye"}, {160, 120});
  ExpectDominantChannel(frame.rgb, 80, 60, 0);
  EXPECT_NEAR(frame.depth.At(80, 60), 0.9, 0.002);
  data->qpos[0] = std::numbers::pi / 2;
  mj_forward(model.get(), data.get());
  frame = renderer.Render(*data, NamedCamera{"eye"}, {160, 120});
  ExpectDominantChannel(frame.rgb, 80, 60, 1);
  EXPECT_NEAR(frame.depth.At(80, 60), 0.9, 0.002);
  EXPECT_LT((-frame.camera.X_WC.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-6);
  const CameraView view = renderer.View(*data, NamedCamera{"eye"}, {160, 120});
  EXPECT_TRUE(view.X_WC.isApprox(frame.camera.X_WC, 1e-12));
  EXPECT_EQ(view.intrinsics.fy, frame.camera.intrinsics.fy);
}

TEST_F(OffscreenRendererTest, SitesAreHiddenUnlessAsked) {
  // A marker site right in front of the lens, as the robot has at its camera.
  const char* xml = R"(
<mujoco>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom type="box" pos="1 0 0.1" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    <site name="marker" pos="0.3 0 0.1" size="0.05" rgba="0.1 0.1 0.9 1"/>
    <camera name="front" pos="0 0 0.1" xyaxes="0 -1 0 0 0 1"/>
  </worldbody>
</mujoco>)";
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer perception(*model);
  const RgbdFrame frame = perception.Render(*data, NamedCamera{"front"}, {160, 120});
  ExpectDominantChannel(frame.rgb, 80, 60, 0);
  EXPECT_NEAR(frame.depth.At(80, 60), 0.9, 0.002);
  RenderSettings with_sites = RenderSettings::For(RenderPreset::kPerception);
  with_sites.site_groups[0] = true;
  OffscreenRenderer markers(*model, with_sites);
  const RgbdFrame marked = markers.Render(*data, NamedCamera{"front"}, {160, 120});
  ExpectDominantChannel(marked.rgb, 80, 60, 2);
  EXPECT_NEAR(marked.depth.At(80, 60), 0.25, 0.002);
}

// Perception and pictures share the process's one GL context (issue 16): a
// perception frame must not depend on what any renderer drew before it, with
// whichever effects, sizes, cameras or segmentation flags. The same state
// through the same camera gives the same bytes as a fresh renderer's.
TEST_F(OffscreenRendererTest, FramesDoNotDependOnWhatAnyRendererDrewBefore) {
  const ImageSize size{320, 240};
  OffscreenRenderer fresh(*model_);
  const RgbdFrame reference = fresh.Render(*data_, NamedCamera{"front"}, size);

  OffscreenRenderer perception(*model_);
  OffscreenRenderer report(*model_, RenderPreset::kReport);
  report.RenderRgb(*data_, LookAtCamera{{2.0, -1.6, 1.9}, {1.0, 0.0, 0.1}, 45.0}, {1024, 768});
  perception.RenderSegmentation(*data_, NamedCamera{"front"}, size);
  perception.Render(*data_, DefaultFreeCamera{}, {800, 600});  // grows the buffer
  report.Render(*data_, NamedCamera{"front"}, size);
  const RgbdFrame after = perception.Render(*data_, NamedCamera{"front"}, size);
  EXPECT_EQ(after.rgb.pixels, reference.rgb.pixels);
  EXPECT_EQ(after.depth.metres, reference.depth.metres);
  EXPECT_TRUE(after.camera.X_WC.isApprox(reference.camera.X_WC, 0.0));
  EXPECT_EQ(after.camera.intrinsics.fy, reference.camera.intrinsics.fy);
  EXPECT_EQ(fresh.Render(*data_, NamedCamera{"front"}, size).rgb.pixels, reference.rgb.pixels);
}

// Every way of drawing only reads the data: the arena (state, warm start,
// derived quantities) and its counters are the same bytes afterwards.
TEST_F(OffscreenRendererTest, DrawingWritesNothingIntoTheData) {
  const test_support::DataBytes before(*model_, *data_);
  OffscreenRenderer perception(*model_);
  OffscreenRenderer report(*model_, RenderPreset::kReport);
  perception.Render(*data_, NamedCamera{"front"}, {640, 480});
  perception.RenderRgb(*data_, DefaultFreeCamera{}, {320, 240});
  perception.RenderSegmentation(*data_, NamedCamera{"front"}, {320, 240});
  perception.View(*data_, NamedCamera{"front"}, {320, 240});
  report.RenderRgb(*data_, LookAtCamera{{2.0, -1.6, 1.9}, {1.0, 0.0, 0.1}, 45.0}, {640, 480});
  EXPECT_EQ(before.ChangesIn(*data_), "");
}

// The sky is a backdrop for pictures only: it has a colour and no depth, so
// the perception preset can draw it without giving the depth camera a
// surface where there is none.
TEST(OffscreenRendererSkyTest, SkyHasItsColourAndNoDepth) {
  const char* xml = R"(
<mujoco>
  <visual><global offwidth="320" offheight="240"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.8" rgb2="0.3 0.5 0.8" width="16" height="96"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="red" type="box" pos="1 0 0" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    <camera name="front" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
  </worldbody>
</mujoco>
)";
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(*model, RenderPreset::kPerception);
  const RgbdFrame frame = renderer.Render(*data, NamedCamera{"front"}, {320, 240});
  ExpectDominantChannel(frame.rgb, 160, 120, 0);
  EXPECT_NEAR(frame.depth.At(160, 120), 0.9, 0.002);
  const auto sky = frame.rgb.At(10, 10);
  EXPECT_GT(static_cast<int>(sky[2]), 150) << int(sky[0]) << " " << int(sky[1]) << " " << int(sky[2]);
  EXPECT_EQ(frame.depth.At(10, 10), DepthImage::kNoSurface);
  EXPECT_EQ(frame.depth.At(310, 230), DepthImage::kNoSurface);
}

}  // namespace
}  // namespace roboflow::render
